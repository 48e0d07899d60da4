// Dev harness (not part of the app): the Inspector and the Animation panel on
// a small animated scene, with buttons to select nodes.
import '../src/ui/kit/theme.css';
import { Editor } from '../src/editor/index.ts';
import { addNode, createGroup, createLight, createMesh, createScene } from '../src/scene/index.ts';
import { AnimationPanel } from '../src/ui/animation/panel.ts';
import { Inspector } from '../src/ui/inspector/inspector.ts';

const scene = createScene({ name: 'Dev' });
const base = createMesh(scene, { kind: 'box', width: 1, height: 0.4, depth: 1 }, 'Base');
base.keys[0].translation = [0, 0.2, 0];
base.keys.push(
  { frame: 30, translation: [1, 0.2, 0] },
  { frame: 90, translation: [1, 1.25, -0.5] },
);
addNode(scene, 'root', base);
const arm = createGroup(scene, 'UpperArm');
arm.keys[0].rotation = [0, 0, -30];
arm.keys.push({ frame: 60, rotation: [0, 45, 20] });
addNode(scene, base.id, arm);
const lamp = createLight(scene, 'spot', 'Key light');
lamp.keys.push({ frame: 120, intensity: 2.5, color: [1, 0.6, 0.3] });
addNode(scene, 'root', lamp);
const many = new URLSearchParams(location.search).get('keys');
if (many) {
  const n = Number(many);
  scene.endFrame = n + 10;
  for (let f = 1; f <= n; f++)
    base.keys.push({ frame: f + 0, translation: [Math.sin(f / 10), 0.2, 0] });
  base.keys.sort((a, b) => a.frame - b.frame);
  base.keys = base.keys.filter((k, i, a) => i === 0 || k.frame !== a[i - 1].frame);
}

const editor = new Editor({ scene });
(window as unknown as { editor: Editor }).editor = editor;
const top = document.getElementById('top')!;
for (const node of [base, arm, lamp]) {
  const b = document.createElement('button');
  b.textContent = node.name;
  b.addEventListener('click', () => editor.select(node.id));
  top.append(b);
}
const none = document.createElement('button');
none.textContent = 'None';
none.addEventListener('click', () => editor.select(null));
top.append(none);
const log = document.createElement('pre');
log.style.cssText = 'width:100%;color:var(--text-dim);font:11px var(--mono)';
top.append(log);
editor.on('notice', (n) => {
  log.textContent = `${n.level}: ${n.message}\n${log.textContent}`;
});
const inspector = new Inspector(editor);
const panel = new AnimationPanel(editor);
document.getElementById('right')!.append(inspector.dom);
document.getElementById('bottom')!.append(panel.dom);
Object.assign(window, { inspector, panel });
editor.select(base.id);
