// The Inspector through the real app: it shows the displayed pose of the
// selected node at the current frame, and edits follow the editing rules
// (on a key: the key changes; off a key: pending until Keyframe it, discarded
// on a frame change; Auto-key keys at once). Reference poses come from
// evaluateScene on the sample file, run here in Node.

import { expect, type Locator, type Page, test } from '@playwright/test';
import {
  addNode,
  createMesh,
  createScene,
  type PrimitiveKind,
  ROOT_ID,
  type Scene,
} from '../../src/scene/index.ts';
import { openScene } from './app.ts';
import {
  animatedNode,
  expectTransform,
  field,
  frameBox,
  goToFrame,
  hasUniqueName,
  loadSample,
  nodesOf,
  openApp,
  poseAt,
  selectNode,
  shown,
} from './panels-helpers.ts';

const sample = loadSample();
const { node: animated, between } = animatedNode(sample);
const keyframeSet = new Set(nodesOf(sample).flatMap((n) => n.keys.map((k) => k.frame)));
/** Off-key frames to edit at: not keyframes of the sample. */
const offKey = [between, between + 1, between + 2].filter((f) => !keyframeSet.has(f));

/** The Inspector's field label of each primitive parameter. */
const PARAM_FIELDS: Record<string, string> = {
  width: 'Width',
  height: 'Height',
  depth: 'Depth',
  radius: 'Radius',
  radiusTop: 'Radius top',
  radiusBottom: 'Radius bottom',
  tube: 'Tube',
  size: 'Size',
};

function inspector(page: Page): Locator {
  return page.getByRole('complementary', { name: 'Inspector' });
}

function option(page: Page, frame: number): Locator {
  return page
    .getByRole('listbox', { name: 'Keyframes' })
    .getByRole('option', { name: `Frame ${frame}`, exact: true });
}

/** A scene of primitive meshes under the root, one per [kind, name]. */
function meshScene(name: string, meshes: readonly (readonly [PrimitiveKind, string])[]): Scene {
  const scene = createScene({ name });
  for (const [kind, mesh] of meshes) addNode(scene, ROOT_ID, createMesh(scene, kind, mesh));
  return scene;
}

async function commit(page: Page, name: string, text: string): Promise<void> {
  const input = field(page, name);
  await input.fill(text);
  await input.press('Enter');
}

test('nothing selected shows "Select a node"; selecting shows the node at the current frame', async ({
  page,
}) => {
  const app = await openApp(page);
  // The app opens with nothing selected.
  await expect(page.getByRole('treeitem', { selected: true })).toHaveCount(0);
  await expect(inspector(page).getByText('Select a node')).toBeVisible();
  await selectNode(page, animated.name);
  // A click on empty space in the viewport (the sky, top left) clears the selection.
  const viewport = page.getByRole('img', { name: 'Viewport' });
  const box = (await viewport.boundingBox())!;
  await viewport.click({ position: { x: box.width * 0.06, y: box.height * 0.3 } });
  await expect(inspector(page).getByText('Select a node')).toBeVisible();
  await expect(field(page, 'Translation X')).toHaveCount(0);

  await selectNode(page, animated.name);
  await expect(inspector(page).getByText('Select a node')).toHaveCount(0);
  await expectTransform(page, poseAt(sample, animated.id, 0));
  // Exactly three decimals.
  await expect(field(page, 'Translation X')).toHaveValue(
    shown(poseAt(sample, animated.id, 0).translation[0]),
  );
  await goToFrame(page, between);
  await expectTransform(page, poseAt(sample, animated.id, between));
  app.expectNoErrors();
});

test('an edit on a keyframe sticks when you go away and come back', async ({ page }) => {
  const app = await openApp(page);
  await selectNode(page, animated.name);
  await goToFrame(page, 0);
  const original = poseAt(sample, animated.id, 0).translation[0];
  const value = original + 1.25;
  await commit(page, 'Translation X', String(value));
  await expect(field(page, 'Translation X')).toHaveValue(shown(value));
  await expect(inspector(page).getByText('Not keyed')).toBeHidden();

  await goToFrame(page, between);
  await goToFrame(page, 0);
  await expect(field(page, 'Translation X')).toHaveValue(shown(value));
  // Undo (Ctrl+Z) takes it back.
  await page.getByRole('slider', { name: 'Frame' }).focus();
  await page.keyboard.press('Control+z');
  await expect(field(page, 'Translation X')).toHaveValue(shown(original));
  app.expectNoErrors();
});

test('an edit off a keyframe shows "Not keyed" and is discarded on a frame change', async ({
  page,
}) => {
  const app = await openApp(page);
  const frame = offKey[0];
  await selectNode(page, animated.name);
  await goToFrame(page, frame);
  const before = poseAt(sample, animated.id, frame);
  await commit(page, 'Scale Y', String(before.scale[1] + 0.5));
  await expect(field(page, 'Scale Y')).toHaveValue(shown(before.scale[1] + 0.5));
  await expect(inspector(page).getByText('Not keyed')).toBeVisible();
  await expect(
    page.getByRole('region', { name: 'Animation' }).getByText('Not keyed'),
  ).toBeVisible();
  await expect(option(page, frame)).toHaveCount(0);

  await goToFrame(page, frame + 1);
  await goToFrame(page, frame);
  await expectTransform(page, before);
  await expect(inspector(page).getByText('Not keyed')).toBeHidden();
  await expect(page.getByRole('region', { name: 'Animation' }).getByText('Not keyed')).toBeHidden();
  app.expectNoErrors();
});

test('Keyframe it keeps an off-key edit: a new keyframe appears and the value sticks', async ({
  page,
}) => {
  const app = await openApp(page);
  const frame = offKey[0];
  await selectNode(page, animated.name);
  await goToFrame(page, frame);
  await commit(page, 'Rotation Y', '33.5');
  await expect(inspector(page).getByText('Not keyed')).toBeVisible();
  await page.getByRole('button', { name: 'Keyframe it' }).click();
  await expect(option(page, frame)).toBeVisible();
  await expect(inspector(page).getByText('Not keyed')).toBeHidden();

  await goToFrame(page, 0);
  await goToFrame(page, frame);
  await expect(field(page, 'Rotation Y')).toHaveValue('33.500');
  app.expectNoErrors();
});

test('with Auto-key on, an off-key edit is keyed at once', async ({ page }) => {
  const app = await openApp(page);
  const frame = offKey[1] ?? offKey[0];
  await page.getByRole('checkbox', { name: 'Auto-key' }).check();
  await selectNode(page, animated.name);
  await goToFrame(page, frame);
  await commit(page, 'Translation Z', '-0.75');
  await expect(option(page, frame)).toBeVisible();
  await expect(inspector(page).getByText('Not keyed')).toBeHidden();
  await goToFrame(page, 0);
  await goToFrame(page, frame);
  await expect(field(page, 'Translation Z')).toHaveValue('-0.750');
  app.expectNoErrors();
});

test('typing: Escape reverts, arithmetic is evaluated, invalid input reverts', async ({ page }) => {
  const app = await openApp(page);
  await selectNode(page, animated.name);
  await goToFrame(page, 0);
  const x = field(page, 'Translation X');
  const original = await x.inputValue();

  await x.fill('42');
  await x.press('Escape');
  await expect(x).toHaveValue(original);

  await commit(page, 'Translation X', '1+2*0.25');
  await expect(x).toHaveValue('1.500');

  await commit(page, 'Translation X', 'abc');
  await expect(x).toHaveValue('1.500');
  await x.fill('1,5');
  await x.blur();
  await expect(x).toHaveValue('1.500');
  app.expectNoErrors();
});

test('dragging a field label scrubs the value as one undo step; Shift is finer', async ({
  page,
}) => {
  const app = await openApp(page);
  await selectNode(page, animated.name);
  await goToFrame(page, 0);
  const x = field(page, 'Translation X');
  const original = Number(await x.inputValue());
  // The axis letter in front of the value is the scrub handle.
  const handle = x.locator('xpath=preceding-sibling::*[1]');
  await expect(handle).toHaveCSS('cursor', 'ew-resize');
  const box = (await handle.boundingBox())!;
  const y = box.y + box.height / 2;
  await page.mouse.move(box.x + box.width / 2, y);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2 + 30, y, { steps: 6 });
  await page.mouse.move(box.x + box.width / 2 + 60, y, { steps: 6 });
  await page.mouse.up();
  const scrubbed = Number(await x.inputValue());
  // 0.01 per pixel.
  expect(scrubbed - original).toBeCloseTo(0.6, 2);

  // Fine: a tenth of the speed.
  await page.mouse.move(box.x + box.width / 2, y);
  await page.keyboard.down('Shift');
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2 + 50, y, { steps: 5 });
  await page.mouse.up();
  await page.keyboard.up('Shift');
  expect(Number(await x.inputValue()) - scrubbed).toBeCloseTo(0.05, 2);

  // Each scrub is one undo step.
  await page.keyboard.press('Control+z');
  await expect(x).toHaveValue(shown(scrubbed));
  await page.keyboard.press('Control+z');
  await expect(x).toHaveValue(shown(original));
  app.expectNoErrors();
});

test('renaming through the Name field renames the tree item', async ({ page }) => {
  const app = await openApp(page);
  await selectNode(page, animated.name);
  const name = page.getByRole('textbox', { name: 'Name', exact: true });
  await name.fill('Renamed node');
  await name.press('Enter');
  await expect(
    page.getByRole('tree', { name: 'Scene' }).getByRole('treeitem', { name: 'Renamed node' }),
  ).toBeVisible();
  // An empty name is refused and the field shows the name again.
  await name.fill('   ');
  await name.press('Enter');
  await expect(name).toHaveValue('Renamed node');
  app.expectNoErrors();
});

test('a mesh shows its primitive parameters and material colour', async ({ page }) => {
  const app = await openApp(page);
  const mesh = nodesOf(sample).find(
    (n) => n.type === 'mesh' && n.primitive.kind !== 'placeholder' && hasUniqueName(sample, n),
  );
  expect(mesh, 'the sample has a mesh').toBeDefined();
  if (mesh?.type !== 'mesh' || mesh.primitive.kind === 'placeholder') return;
  await selectNode(page, mesh.name);
  const params = Object.entries(mesh.primitive).filter(([k]) => k !== 'kind');
  for (const [key, value] of params) {
    await expect(field(page, PARAM_FIELDS[key])).toHaveValue(shown(value as number));
  }
  await expect(inspector(page).getByLabel('Color', { exact: true })).toHaveAttribute(
    'type',
    'color',
  );
  // Editing a parameter changes it (one command), and undo restores it.
  const [key, value] = params[0];
  await commit(page, PARAM_FIELDS[key], String((value as number) * 2));
  await expect(field(page, PARAM_FIELDS[key])).toHaveValue(shown((value as number) * 2));
  await page.getByRole('slider', { name: 'Frame' }).focus();
  await page.keyboard.press('Control+z');
  await expect(field(page, PARAM_FIELDS[key])).toHaveValue(shown(value as number));
  app.expectNoErrors();
});

type SampleMesh = Extract<ReturnType<typeof nodesOf>[number], { type: 'mesh' }>;

/** The sample's buildable meshes with unique names, the first of them and the first of another primitive. */
function meshesOfTwoPrimitives(): { meshes: SampleMesh[]; first: SampleMesh; other: SampleMesh } {
  const meshes = nodesOf(sample).filter(
    (n): n is SampleMesh =>
      n.type === 'mesh' && n.primitive.kind !== 'placeholder' && hasUniqueName(sample, n),
  );
  const first = meshes[0];
  const other = meshes.find((n) => n.primitive.kind !== first?.primitive.kind);
  if (first === undefined || other === undefined) {
    throw new Error('the sample has no meshes of two primitives');
  }
  return { meshes, first, other };
}

test('meshes of different primitives each show their own parameters, back and forth', async ({
  page,
}) => {
  // One Mesh part serves every primitive and keeps each kind's parameter rows while another
  // kind is shown (object.ts meshSections): coming back must show the node now selected,
  // not the one the rows were built for, and never another kind's rows.
  const app = await openApp(page);
  const { meshes, first, other } = meshesOfTwoPrimitives();
  const twin = meshes.find(
    (n) => n !== first && n.type === 'mesh' && n.primitive.kind === first.primitive.kind,
  );
  const expectParams = async (mesh: typeof first) => {
    await expect(inspector(page).getByRole('combobox', { name: 'Primitive' })).toHaveValue(
      mesh.primitive.kind,
    );
    for (const [key, value] of Object.entries(mesh.primitive)) {
      if (key !== 'kind')
        await expect(field(page, PARAM_FIELDS[key])).toHaveValue(shown(value as number));
    }
    // Only this primitive's parameters: the other kind's rows are gone.
    for (const [key, label] of Object.entries(PARAM_FIELDS)) {
      if (!(key in mesh.primitive)) await expect(field(page, label)).toHaveCount(0);
    }
  };
  for (const mesh of [first, other, first, other, ...(twin?.type === 'mesh' ? [twin] : [])]) {
    await selectNode(page, mesh.name);
    await expectParams(mesh);
  }
  // An edit after coming back goes to the node shown.
  await selectNode(page, first.name);
  const [key, value] = Object.entries(first.primitive).find(([k]) => k !== 'kind')!;
  await commit(page, PARAM_FIELDS[key], String((value as number) * 3));
  await expect(field(page, PARAM_FIELDS[key])).toHaveValue(shown((value as number) * 3));
  await selectNode(page, other.name);
  await expectParams(other);
  app.expectNoErrors();
});

test('a mesh the editor cannot build shows a note and "Unsupported" instead of parameters', async ({
  page,
}) => {
  const app = await openApp(page);
  const scene = createScene({ name: 'Unsupported' });
  const spline = createMesh(scene, 'box', 'Spline');
  spline.primitive = { kind: 'placeholder', sourceType: 'Spline' };
  addNode(scene, ROOT_ID, spline);
  addNode(scene, ROOT_ID, createMesh(scene, 'box', 'Crate'));
  await openScene(page, scene);
  const primitive = inspector(page).getByRole('combobox', { name: 'Primitive' });
  const note = inspector(page).getByText('"Spline" meshes cannot be built here');
  const unsupported = primitive.getByRole('option', { name: 'Unsupported' });
  for (let round = 0; round < 2; round++) {
    await selectNode(page, 'Spline');
    await expect(note).toBeVisible();
    await expect(primitive).toHaveValue('placeholder');
    await expect(unsupported).toBeDisabled();
    await expect(field(page, 'Width')).toHaveCount(0);
    await selectNode(page, 'Crate');
    await expect(field(page, 'Width')).toHaveValue(shown(1));
    await expect(note).toHaveCount(0);
    await expect(unsupported).toHaveCount(0);
  }
  // Choosing a primitive builds it: the note gives way to its parameters.
  await selectNode(page, 'Spline');
  await primitive.selectOption('sphere');
  await expect(field(page, 'Radius')).toBeVisible();
  await expect(note).toHaveCount(0);
  await expect(unsupported).toHaveCount(0);
  app.expectNoErrors();
});

test('the parameter fields follow the primitive shown: names, ranges and Tab order', async ({
  page,
}) => {
  // One set of parameter rows serves every primitive (object.ts meshSections): the rows a
  // primitive does not use are parked, so they must neither answer to a name nor take focus,
  // and each parameter keeps its own range (a cylinder radius may be 0, a box width not).
  const app = await openApp(page);
  const scene = meshScene('Shapes', [
    ['box', 'Crate'],
    ['cylinder', 'Pipe'],
    ['sphere', 'Ball'],
  ]);
  await openScene(page, scene);
  await selectNode(page, 'Pipe');
  await commit(page, 'Radius top', '0');
  await expect(field(page, 'Radius top')).toHaveValue(shown(0));
  await selectNode(page, 'Crate');
  for (const label of ['Width', 'Height', 'Depth']) {
    await expect(field(page, label)).toHaveValue(shown(1));
  }
  await selectNode(page, 'Ball');
  await expect(inspector(page).getByRole('spinbutton', { name: 'Radius' })).toHaveValue(shown(0.5));
  // Not merely hidden: no element in the Inspector carries another primitive's name.
  for (const label of ['Width', 'Height', 'Depth', 'Radius top', 'Radius bottom']) {
    await expect(inspector(page).locator(`[aria-label="${label}"]`)).toHaveCount(0);
  }
  // The sphere's one field is followed in Tab order by the Material section, not a parked row.
  await field(page, 'Radius').focus();
  await page.keyboard.press('Tab');
  await expect(inspector(page).getByRole('button', { name: 'Material' })).toBeFocused();
  // Back to the box: its three fields again, with the box's range (a width of 0 is refused).
  await selectNode(page, 'Crate');
  await expect(field(page, 'Radius')).toHaveCount(0);
  await commit(page, 'Width', '0');
  await expect(field(page, 'Width')).toHaveValue(shown(1));
  await expect(field(page, 'Width')).toHaveAttribute('aria-invalid', 'true');
  app.expectNoErrors();
});

test('a light shows colour and intensity at the current frame', async ({ page }) => {
  const app = await openApp(page);
  const light = nodesOf(sample).find((n) => n.type === 'light' && hasUniqueName(sample, n));
  expect(light, 'the sample has a light').toBeDefined();
  if (light === undefined) return;
  await selectNode(page, light.name);
  await goToFrame(page, between);
  const pose = poseAt(sample, light.id, between);
  await expect(field(page, 'Intensity')).toHaveValue(shown(pose.intensity!));
  await expect(inspector(page).getByLabel('Color', { exact: true })).toBeVisible();
  await commit(page, 'Intensity', '0.5');
  await expect(field(page, 'Intensity')).toHaveValue('0.500');
  await expect(frameBox(page)).toHaveValue(String(between));
  app.expectNoErrors();
});

test('the selects set from the document each sit in a form of their own that never submits, as wide as the fields', async ({
  page,
}) => {
  // Chrome's autofill reads the form of a select whose option changes (by script too, while
  // the page has user activation): a form of one control instead of all the page's (dom.ts
  // inOwnForm). Submitting it must not reload the page and lose the scene.
  const app = await openApp(page);
  const mesh = nodesOf(sample).find((n) => n.type === 'mesh' && hasUniqueName(sample, n));
  const light = nodesOf(sample).find((n) => n.type === 'light' && hasUniqueName(sample, n));
  expect(mesh && light, 'the sample has a mesh and a light').toBeTruthy();
  if (mesh === undefined || light === undefined) return;
  const controlsInForm = (select: Locator) =>
    select.evaluate((el: HTMLSelectElement) => el.form?.elements.length ?? 0);
  // The form takes the select's place in the row: the select spans the column the fields do.
  const expectFieldColumn = async (select: Locator, fieldName: string) => {
    const a = (await select.boundingBox())!;
    const b = (await field(page, fieldName).boundingBox())!;
    expect(Math.abs(a.x - b.x), `${fieldName}: left edge`).toBeLessThanOrEqual(2);
    expect(
      Math.abs(a.x + a.width - (b.x + b.width)),
      `${fieldName}: right edge`,
    ).toBeLessThanOrEqual(2);
  };
  await page.evaluate(() => {
    (window as { stayed?: boolean }).stayed = true;
  });
  await selectNode(page, mesh.name);
  const primitive = inspector(page).getByRole('combobox', { name: 'Primitive' });
  expect(await controlsInForm(primitive)).toBe(1);
  await expectFieldColumn(primitive, 'Opacity');
  await primitive.evaluate((el: HTMLSelectElement) => el.form?.requestSubmit());
  await selectNode(page, light.name);
  const lightType = inspector(page).getByRole('combobox', { name: 'Light type' });
  expect(await controlsInForm(lightType)).toBe(1);
  await expectFieldColumn(lightType, 'Intensity');
  const lighting = page.getByRole('combobox', { name: 'Lighting' });
  expect(await controlsInForm(lighting)).toBe(1);
  await lighting.evaluate((el: HTMLSelectElement) => el.form?.requestSubmit());
  expect(await page.evaluate(() => (window as { stayed?: boolean }).stayed)).toBe(true);
  await expect(page.getByRole('treeitem', { name: light.name, exact: true })).toHaveAttribute(
    'aria-selected',
    'true',
  );
  app.expectNoErrors();
});

test('sections collapse from their header and stay closed for the next node', async ({ page }) => {
  const app = await openApp(page);
  const others = nodesOf(sample).filter((n) => n !== animated && hasUniqueName(sample, n));
  await selectNode(page, animated.name);
  const transform = inspector(page).getByRole('button', { name: 'Transform' });
  await expect(transform).toHaveAttribute('aria-expanded', 'true');
  await transform.click();
  await expect(transform).toHaveAttribute('aria-expanded', 'false');
  await expect(field(page, 'Translation X')).toBeHidden();
  await selectNode(page, others[0].name);
  await expect(field(page, 'Translation X')).toBeHidden();
  await transform.click();
  await expect(field(page, 'Translation X')).toBeVisible();
  app.expectNoErrors();
});

test('a frame change writes nothing into the Inspector of a node that does not move', async ({
  page,
}) => {
  // The Inspector refreshes on every frame change and playback tick; a value that did not
  // change must not be written again (even the same `hidden` or text invalidates style).
  const app = await openApp(page);
  const scene = meshScene('Still', [['box', 'Crate']]);
  scene.endFrame = 30;
  await openScene(page, scene);
  await selectNode(page, 'Crate');
  await goToFrame(page, 2);
  await inspector(page).evaluate((el) => {
    const seen: string[] = [];
    const observer = new MutationObserver((list) => {
      for (const r of list) seen.push(`${r.type} ${(r.target as Element).className ?? ''}`);
    });
    observer.observe(el, { subtree: true, childList: true, attributes: true, characterData: true });
    (window as unknown as { stopInspectorTally: () => string[] }).stopInspectorTally = () => {
      observer.disconnect();
      return seen;
    };
  });
  for (const frame of [3, 7, 12]) await goToFrame(page, frame);
  const seen = await page.evaluate(() =>
    (window as unknown as { stopInspectorTally: () => string[] }).stopInspectorTally(),
  );
  expect(seen).toEqual([]);
  app.expectNoErrors();
});

test("moving between meshes of two primitives changes no select's option; the keyboard stays on Primitive", async ({
  page,
}) => {
  // Chrome's autofill handles a select whose option changes, by script too
  // while the page has user activation, in a task that forces a style and
  // layout. Each primitive has a select of its own showing it, and only the
  // shown primitive's is visible and named (object.ts selectPerValue).
  const app = await openApp(page);
  const { first, other } = meshesOfTwoPrimitives();
  const primitive = inspector(page).getByRole('combobox', { name: 'Primitive' });
  const options = () =>
    inspector(page).evaluate((el) => [...el.querySelectorAll('select')].map((s) => s.value));
  await selectNode(page, first.name);
  await expect(primitive).toHaveValue(first.primitive.kind);
  const before = await options();
  for (const mesh of [other, first, other]) {
    await selectNode(page, mesh.name);
    await expect(primitive).toHaveValue(mesh.primitive.kind);
    expect(await options()).toEqual(before);
  }

  // Arrow keys on the focused select change the primitive; the select of the
  // new one takes the focus, and the one left shows its own primitive again.
  const next = await primitive.evaluate(
    (s: HTMLSelectElement) => s.options[s.selectedIndex + 1].value,
  );
  await primitive.focus();
  await page.keyboard.press('ArrowDown');
  await expect(primitive).toHaveValue(next);
  await expect(primitive).toBeFocused();
  await expect(primitive).toHaveCount(1);
  expect(await options()).toEqual(before);
  // One undo step (from outside the select, which takes the keys it is given).
  await page.getByRole('slider', { name: 'Frame' }).focus();
  await page.keyboard.press('Control+z');
  await expect(primitive).toHaveValue(other.primitive.kind);
  expect(await options()).toEqual(before);
  app.expectNoErrors();
});

test('moving between a group, a mesh and a light takes no form control out of the page', async ({
  page,
}) => {
  // Each kind's sections are built once and then only hidden and shown: a
  // form control taken out of the document and put back makes Chrome's
  // autofill scan every control on the page again (a task of 2–3 ms).
  const app = await openApp(page);
  const order = ['Base', 'Upper Arm', 'Fill', 'Base', 'Carried Ball', 'Fill', 'Upper Arm'];
  for (const name of order.slice(0, 3)) await selectNode(page, name);
  await inspector(page).evaluate((el) => {
    const moved: string[] = [];
    const controls = 'input, select, textarea, button';
    const note = (nodes: NodeList, how: string) => {
      for (const n of nodes) {
        if (!(n instanceof Element)) continue;
        for (const c of [n, ...n.querySelectorAll(controls)]) {
          if (c.matches(controls))
            moved.push(`${how} ${c.getAttribute('aria-label') ?? c.localName}`);
        }
      }
    };
    const observer = new MutationObserver((list) => {
      for (const r of list) {
        note(r.addedNodes, 'added');
        note(r.removedNodes, 'removed');
      }
    });
    observer.observe(el, { subtree: true, childList: true });
    (window as unknown as { stopControlTally: () => string[] }).stopControlTally = () => {
      observer.disconnect();
      return moved;
    };
  });
  const light = inspector(page).getByRole('region', { name: 'Light' });
  const primitive = inspector(page).getByRole('combobox', { name: 'Primitive' });
  for (const name of order.slice(3)) {
    await selectNode(page, name);
    const kind = name === 'Fill' ? 'light' : name === 'Base' ? 'group' : 'mesh';
    await expect(light).toBeVisible({ visible: kind === 'light' });
    await expect(primitive).toBeVisible({ visible: kind === 'mesh' });
    await expect(inspector(page).getByRole('textbox', { name: 'Name' })).toHaveValue(name);
  }
  await expect(primitive).toHaveValue('box');
  const moved = await page.evaluate(() =>
    (window as unknown as { stopControlTally: () => string[] }).stopControlTally(),
  );
  expect(moved).toEqual([]);
  app.expectNoErrors();
});
