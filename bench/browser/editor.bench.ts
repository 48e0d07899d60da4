// `npm run bench:browser`: the editor itself, in Chromium, on a 1000-node,
// 1000-keyframe scene (scene.ts): opening it through the file input, 3 s of
// playback, scrubbing 300 frames with the keyboard, the outliner and the
// keyframe list. Prints tables and PASS / MISS per target like `npm run
// bench`; it fails only when the app breaks (a page error, a missing
// measure), never on a missed target. See bench/browser/README.md.

import os from 'node:os';
import { expect, test } from '@playwright/test';
import { REVISION } from 'three';
import {
  countRole,
  keySteps,
  machineInfo,
  type OpenResult,
  openScene,
  play,
  pokeOutliner,
} from './phases.ts';
import { installProbe, type MutationCount } from './probe.ts';
import { profiled } from './profile.ts';
import { fmt, formatTable, section, statCells, stats, stepRows, Targets } from './report.ts';
import {
  benchSceneText,
  FPS,
  GROUPS,
  KEY_SPACING,
  KEYS_PER_NODE,
  MESHES_PER_GROUP,
  NODE_COUNT,
} from './scene.ts';
import type { StepCost } from './trace.ts';

const TREE = '[role="tree"][aria-label="Scene"]';
const SLIDER = '[role="slider"][aria-label="Frame"]';
const KEYFRAMES = '[role="listbox"][aria-label="Keyframes"]';

const PLAY_SECONDS = 3;
const SCRUB_STEPS = 300;
const OUTLINER_ROUNDS = 12;
const KEYFRAME_LIST_STEPS = 40;
/** Opening the small variant: where the fixed cost of 1000 nodes ends and the keys' begins. */
const SMALL_KEYS_PER_NODE = 10;
/** WebGL calls that create or upload resources: none should happen during playback. */
const GL_RESOURCE_CALLS = /^(create|delete|bufferData|bufferSubData|tex|compile|link)/;

const FRAME_BUDGET_MS = 16;
/** ArrowDown presses in the outliner: its median is a target (ARROW_MEDIAN_MS). */
const ARROW_STEPS = 30;

/** The parts of a timed step, as the tables show them. */
const STEP_PARTS: [keyof StepCost, string][] = [
  ['handlerMs', 'keydown handler'],
  ['frameMs', 'the frame (rAF callbacks → painted)'],
  ['renderMs', '  of which viewport-render (three.js → WebGL)'],
  ['readbackMs', '  of which waiting for SwiftShader (readback)'],
  ['applyMs', '  of which anim-apply'],
  ['outsideRenderMs', 'outside WebGL: handler + frame − render − wait'],
];
/** STEP_PARTS and, for key steps (traced tasks), the main thread's CPU time of the same. */
const KEY_STEP_PARTS: [keyof StepCost, string][] = [
  ...STEP_PARTS,
  ['cpuOutsideRenderMs', 'main-thread CPU time of it (Chrome trace, thread time)'],
  ['readbackCpuMs', '  of which inside the readback (GLES2::ReadPixels)'],
];
/** A discrete action (a click) should not be a long task. */
const CLICK_BUDGET_MS = 50;

/**
 * BENCH_SECTIONS=outliner,playback runs only those sections after opening the
 * scene (playback, scrubbing, outliner, keyframes); all of them by default.
 */
const SECTIONS = process.env.BENCH_SECTIONS?.split(',').map((s) => s.trim());
const runs = (section: string): boolean => SECTIONS === undefined || SECTIONS.includes(section);

/** The issue-9 target for the outliner's ArrowDown: median main-thread time outside WebGL rendering. */
const ARROW_MEDIAN_MS = 8;

function progress(message: string): void {
  process.stderr.write(`  … ${message}\n`);
}

const MiB = (text: string) => `${(text.length / 1e6).toFixed(1)} MB`;

test('the editor on a 1000-node, 1000-keyframe scene', async ({ page, browser }) => {
  const pageErrors: string[] = [];
  page.on('pageerror', (e) => pageErrors.push(e.message));
  page.on('console', (m) => {
    if (m.type() === 'error') pageErrors.push(m.text());
  });
  const targets = new Targets();
  const started = Date.now();
  const loadAtStart = os.loadavg();

  progress('generating the scenes');
  const bigName = `Bench ${KEYS_PER_NODE} keys`;
  const smallName = `Bench ${SMALL_KEYS_PER_NODE} keys`;
  const bigText = benchSceneText({ name: bigName });
  const smallText = benchSceneText({ name: smallName, keysPerNode: SMALL_KEYS_PER_NODE });

  await page.addInitScript(installProbe);
  await page.goto('/');
  await expect(
    page.getByRole('tree', { name: 'Scene' }).getByRole('treeitem').first(),
  ).toBeVisible();
  const machine = await machineInfo(page);

  // ------------------------------------------------------------ header
  const cpus = os.cpus();
  console.log('\n# keyframe-editor browser benchmark: the editor on a 1000-node scene');
  console.log(
    `machine: ${cpus[0]?.model ?? 'unknown CPU'}, ${cpus.length} cores, ${os.platform()} ${os.arch()}; ` +
      `Chromium ${browser.version()} (WebGL: ${machine.webgl}); three.js r${REVISION}`,
  );
  console.log(
    `page ${machine.viewport} CSS px at ${machine.devicePixelRatio}×, viewport canvas ${machine.canvas}; ` +
      `load average at start: ${loadAtStart.map((l) => l.toFixed(2)).join(' ')}`,
  );
  console.log(
    `scene: ${NODE_COUNT} nodes (${GROUPS} groups × ${MESHES_PER_GROUP} meshes, up to 5 deep), ` +
      `${KEYS_PER_NODE} keys per node on translation, rotation and scale, staggered so that ` +
      `${KEYS_PER_NODE * KEY_SPACING} frames are keyframes; ${FPS} fps, linear; ${MiB(bigText)} of JSON.`,
  );
  console.log(
    'Times: the page clock (performance.now, 0.1 ms steps), main-thread wall time, so on a busy ' +
      'machine they include waiting for a core. WebGL here is SwiftShader (in the GPU process) ' +
      'and compositing is software: every commit waits for SwiftShader to finish the frame. ' +
      '"WebGL rendering" = viewport-render (three.js issuing the draws) + that wait (trace.ts).',
  );

  // ------------------------------------------------------------ 1. opening
  section('1. Opening a scene file (file input "Open scene file" → the tree shows the nodes)');
  progress(`opening the ${SMALL_KEYS_PER_NODE}-key variant`);
  const small = await openScene(page, `${smallName}.json`, smallName, smallText);
  progress(`opening the ${KEYS_PER_NODE}-key scene`);
  const big = await openScene(page, `${bigName}.json`, bigName, bigText);
  const openRow = (label: string, text: string, r: OpenResult, target: string[]) => [
    label,
    MiB(text),
    fmt(r.toTreeMs),
    fmt(r.toPaintedMs),
    fmt(r.readbackMs),
    fmt(r.toPaintedMs - r.readbackMs),
    fmt(r.wallMs),
    fmt(r.firstApplyMs),
    fmt(r.firstRenderMs),
    r.longTasks.length === 0 ? '—' : r.longTasks.map((d) => fmt(d)).join(' + '),
    ...target,
  ];
  console.log(
    formatTable(
      [
        'scene',
        'JSON',
        'change → tree ms',
        '→ painted ms',
        'of which SwiftShader ms',
        'painted − SwiftShader ms',
        'setInputFiles → painted ms',
        '1st apply ms',
        '1st render ms',
        'long tasks ms',
        'target',
        'met?',
      ],
      [
        openRow(`1000 nodes × ${SMALL_KEYS_PER_NODE} keys`, smallText, small, ['—', '—']),
        openRow(`1000 nodes × ${KEYS_PER_NODE} keys`, bigText, big, [
          ...targets.check(
            `open 1000 nodes × ${KEYS_PER_NODE} keys (change → painted)`,
            big.toPaintedMs,
            1000,
          ),
        ]),
      ],
    ),
  );
  console.log(
    '"change → tree": from the file input\'s change event to the end of the task that put the ' +
      'rows in the tree (reading the file, parsing, compiling, the outliner). "→ painted": until ' +
      'the next frame is on screen; that frame also builds the 1000 three.js objects, renders ' +
      'them and, with software compositing, waits for SwiftShader to draw them ("of which ' +
      'SwiftShader": see bench/browser/trace.ts). "setInputFiles" adds Playwright handing the ' +
      'file to the page.',
  );
  await page.waitForTimeout(1500); // let the open's garbage be collected before timing frames

  // ------------------------------------------------------------ 2. playback
  if (runs('playback')) {
    section(`2. Playback: ${PLAY_SECONDS} s (button "Play" … "Stop"), node "Mesh 0.1" selected`);
    await page.getByRole('treeitem', { name: 'Mesh 0.1', exact: true }).click();
    await page.getByRole('slider', { name: 'Frame' }).press('Home');
    progress(`playing ${PLAY_SECONDS} s`);
    const playback = await play(page, PLAY_SECONDS);
    expect(playback.apply.length, 'anim-apply measures during playback').toBeGreaterThan(0);
    expect(playback.render.length, 'viewport-render measures during playback').toBeGreaterThan(0);
    const apply = stats(playback.apply);
    const render = stats(playback.render);
    const matrices = stats(playback.matrices);
    const matricesPerFrame = matrices.n / Math.max(1, render.n);
    const readback = stats(playback.readback);
    console.log(
      formatTable(
        ['per frame', 'frames', 'median ms', 'p95 ms', 'max ms', 'target', 'met?'],
        [
          [
            'anim-apply (sample + apply)',
            String(apply.n),
            ...statCells(apply),
            ...targets.check('playback: anim-apply median per frame', apply.median, 1),
          ],
          ['viewport-render (three.js → WebGL)', String(render.n), ...statCells(render), '—', '—'],
          [
            'scene-matrices (world-matrix update)',
            String(matrices.n),
            ...statCells(matrices),
            '—',
            '—',
          ],
          [
            'waiting for SwiftShader (readback)',
            String(readback.n),
            ...statCells(readback),
            '—',
            '—',
          ],
        ],
      ),
    );
    console.log(
      `world-matrix updates per drawn frame: ${fmt(matricesPerFrame)} ` +
        `(${matrices.n} scene-matrices measures / ${render.n} viewport-render measures)`,
    );
    console.log(
      `render rate: ${fmt(playback.renderFps)} frames/s drawn (viewport-render measures); the page ` +
        `got ${fmt(playback.rafFps)} animation frames/s; the playhead moved ${playback.framesAdvanced} ` +
        `frames (${fmt(playback.framesAdvanced / Math.max(1, render.n))} per drawn frame); long tasks ` +
        `(> 50 ms): ${playback.longTasks.length}` +
        (playback.longTasks.length > 0 ? ` (max ${fmt(Math.max(...playback.longTasks))} ms)` : ''),
    );
    console.log('\nDOM mutations during playback, by region of the shell:\n');
    const perFrame = (n: number) => n / Math.max(1, render.n);
    const regions = [
      'outliner',
      'keyframe list',
      'timeline',
      'animation toolbar',
      'inspector',
      'viewport HUD',
      'other',
    ];
    const none: MutationCount = { records: 0, attributes: 0, text: 0, added: 0, removed: 0 };
    const mutationRows = regions.map((region) => {
      const m = playback.mutations[region] ?? none;
      return [
        region,
        String(m.records),
        String(m.attributes),
        String(m.text),
        String(m.added),
        String(m.removed),
        fmt(perFrame(m.records)),
        fmt(perFrame(m.added + m.removed)),
      ];
    });
    console.log(
      formatTable(
        [
          'region',
          'records',
          'attributes',
          'text',
          'nodes added',
          'removed',
          'records/frame',
          'nodes/frame',
        ],
        mutationRows,
      ),
    );
    const outliner = playback.mutations.outliner ?? none;
    const keyList = playback.mutations['keyframe list'] ?? none;
    const churnPerKey = (keyList.added + keyList.removed) / Math.max(1, playback.framesAdvanced);
    const glResource = Object.entries(playback.gl).filter(([name]) => GL_RESOURCE_CALLS.test(name));
    const glResourceCalls = glResource.reduce((sum, [, n]) => sum + n, 0);
    const draws = Object.entries(playback.gl)
      .filter(([name]) => name.startsWith('draw'))
      .reduce((sum, [, n]) => sum + n, 0);
    console.log(
      `\nWebGL during playback: ${fmt(draws / Math.max(1, render.n))} draw calls per rendered frame; ` +
        `resource calls (create / delete / buffer and texture uploads / shader compiles): ` +
        (glResource.length === 0 ? 'none' : glResource.map(([n, c]) => `${n} ${c}`).join(', ')),
    );
    console.log();
    console.log(
      formatTable(
        ['no per-frame rebuild during playback', 'measured', 'target', 'met?'],
        [
          [
            'outliner: DOM mutation records',
            String(outliner.records),
            ...targets.check('playback: outliner DOM mutation records', outliner.records, 0, ''),
          ],
          [
            'keyframe list: nodes added + removed per keyframe passed',
            fmt(churnPerKey),
            // The list follows the playhead, one row per keyframe passed (here every frame is
            // one): a row leaves and one enters. Rebuilding the window would be ~2 × 23.
            ...targets.check(
              'playback: keyframe list nodes added + removed per keyframe passed',
              churnPerKey,
              2,
              '',
            ),
          ],
          [
            'scene world matrices: updates per drawn frame',
            fmt(matricesPerFrame),
            ...targets.check(
              'playback: scene world-matrix updates per drawn frame',
              matricesPerFrame,
              1,
              '',
            ),
          ],
          [
            'three.js objects: WebGL resource calls',
            String(glResourceCalls),
            ...targets.check(
              'playback: WebGL resource calls (a rebuilt object would make some)',
              glResourceCalls,
              0,
              '',
            ),
          ],
        ],
      ),
    );
  }

  // ------------------------------------------------------------ 3. scrubbing
  if (runs('scrubbing')) {
    section(
      `3. Scrubbing: ${SCRUB_STEPS} × ArrowRight on the slider "Frame" (frames 1–${SCRUB_STEPS})`,
    );
    await page.getByRole('slider', { name: 'Frame' }).press('Home');
    progress(`scrubbing ${SCRUB_STEPS} frames`);
    const scrub = await keySteps(page, SLIDER, ['ArrowRight'], SCRUB_STEPS);
    const frameReached = await page
      .getByRole('slider', { name: 'Frame' })
      .getAttribute('aria-valuenow');
    expect(frameReached, 'frame after scrubbing').toBe(String(SCRUB_STEPS));
    console.log(
      formatTable(['per step', 'median ms', 'p95 ms', 'max ms'], stepRows(scrub.steps, STEP_PARTS)),
    );
    const outside = stats(scrub.steps.map((s) => s.outsideRenderMs));
    const over = scrub.steps.filter((s) => s.outsideRenderMs > FRAME_BUDGET_MS).length;
    console.log();
    console.log(
      formatTable(
        ['scrub step outside WebGL rendering', 'measured ms', 'target', 'met?'],
        [
          [
            'worst step',
            fmt(outside.max),
            ...targets.check(
              'scrub: worst step outside WebGL rendering',
              outside.max,
              FRAME_BUDGET_MS,
            ),
          ],
          ['p95 (information)', fmt(outside.p95), '—', '—'],
          [
            'anim-apply median over the steps (information)',
            fmt(stats(scrub.steps.map((s) => s.applyMs)).median),
            '—',
            '—',
          ],
        ],
      ),
    );
    console.log(
      `steps over ${FRAME_BUDGET_MS} ms outside rendering: ${over}/${scrub.steps.length}; long tasks ` +
        `(> 50 ms) during the scrub: ${scrub.longTasks.length}` +
        (scrub.longTasks.length > 0 ? ` (max ${fmt(Math.max(...scrub.longTasks))} ms)` : ''),
    );
  }

  // ------------------------------------------------------------ 4. outliner
  if (runs('outliner')) {
    section(`4. Outliner with ${NODE_COUNT} nodes (tree "Scene")`);
    progress('outliner');
    const tree = await pokeOutliner(page, OUTLINER_ROUNDS);
    const outlinerRows = Math.max(tree.rowsAtTop, tree.rowsScrolled);
    console.log(
      formatTable(
        ['check', 'steps', 'median ms', 'p95 ms', 'max ms', 'target', 'met?'],
        [
          [
            'treeitems in the DOM (top / scrolled)',
            '—',
            `${tree.rowsAtTop} / ${tree.rowsScrolled}`,
            '—',
            '—',
            ...targets.check(
              `outliner: treeitems in the DOM for ${NODE_COUNT} nodes`,
              outlinerRows,
              100,
              '',
            ),
          ],
          actionRow('select a row (pointer)', tree.select, CLICK_BUDGET_MS, targets),
          actionRow('collapse / expand a group', tree.toggle, CLICK_BUDGET_MS, targets),
          actionRow('scroll to another part', tree.scroll, FRAME_BUDGET_MS, targets),
        ],
      ),
    );
    progress('outliner keyboard');
    await page.getByRole('treeitem', { name: 'Group 0', exact: true }).click();
    const arrows = await profiled(page, 'outliner-arrow-down', () =>
      keySteps(page, `${TREE} [role="treeitem"]`, ['ArrowDown'], ARROW_STEPS),
    );
    console.log(
      formatTable(
        ['keyboard', 'steps', 'median ms', 'p95 ms', 'max ms', 'target', 'met?'],
        [
          actionRow('ArrowDown (select the next row)', arrows.steps, FRAME_BUDGET_MS, targets),
          medianRow('ArrowDown (select the next row)', arrows.steps, ARROW_MEDIAN_MS, targets),
          cpuMedianRow('ArrowDown (select the next row)', arrows.steps, ARROW_MEDIAN_MS, targets),
        ],
      ),
    );
    console.log('Times per step: outside WebGL rendering, as in section 3.\n');
    console.log(
      formatTable(
        ['ArrowDown per step', 'median ms', 'p95 ms', 'max ms'],
        stepRows(arrows.steps, KEY_STEP_PARTS),
      ),
    );
  }

  // ------------------------------------------------------------ 5. keyframe list
  if (runs('keyframes')) {
    section(`5. Keyframe list with ${KEYS_PER_NODE * KEY_SPACING} keyframes (listbox "Keyframes")`);
    progress('keyframe list');
    const options = await countRole(page, KEYFRAMES, 'option');
    const next = await keySteps(page, KEYFRAMES, ['ArrowDown'], KEYFRAME_LIST_STEPS);
    const jumps = await keySteps(page, KEYFRAMES, ['End', 'Home'], OUTLINER_ROUNDS);
    console.log(
      formatTable(
        ['check', 'steps', 'median ms', 'p95 ms', 'max ms', 'target', 'met?'],
        [
          [
            'options in the DOM',
            '—',
            String(options),
            '—',
            '—',
            ...targets.check(
              `keyframe list: options in the DOM for ${KEYS_PER_NODE * KEY_SPACING} keyframes`,
              options,
              100,
              '',
            ),
          ],
          actionRow('ArrowDown (next keyframe)', next.steps, FRAME_BUDGET_MS, targets),
          actionRow('End / Home (jump 999 frames)', jumps.steps, CLICK_BUDGET_MS, targets),
        ],
      ),
    );
  }

  // ------------------------------------------------------------ summary
  section('Summary');
  console.log(targets.summary());
  console.log(
    `load average at end: ${os
      .loadavg()
      .map((l) => l.toFixed(2))
      .join(' ')} (${((Date.now() - started) / 1000).toFixed(0)} s)`,
  );
  expect(pageErrors, 'page errors').toEqual([]);
});

/** A table row for a timed UI action whose target is the median step (outside WebGL rendering). */
function medianRow(label: string, steps: StepCost[], limit: number, targets: Targets): string[] {
  const s = stats(steps.map((t) => t.outsideRenderMs));
  return [
    `${label}, median`,
    String(s.n),
    ...statCells(s),
    ...targets.check(`${label}: median step outside WebGL rendering`, s.median, limit),
  ];
}

/** A table row for the median main-thread CPU time of traced key steps (cpuOutsideRenderMs). */
function cpuMedianRow(label: string, steps: StepCost[], limit: number, targets: Targets): string[] {
  const s = stats(steps.map((t) => t.cpuOutsideRenderMs ?? Number.NaN));
  return [
    `${label}, median CPU`,
    String(s.n),
    ...statCells(s),
    ...targets.check(
      `${label}: median main-thread CPU time outside WebGL rendering`,
      s.median,
      limit,
    ),
  ];
}

/** A table row for a timed UI action: its steps' time outside WebGL rendering. */
function actionRow(label: string, steps: StepCost[], limit: number, targets: Targets): string[] {
  const s = stats(steps.map((t) => t.outsideRenderMs));
  return [
    label,
    String(s.n),
    ...statCells(s),
    ...targets.check(`${label}: worst step outside WebGL rendering`, s.max, limit),
  ];
}
