// Entry point: builds the editor core, the viewport and the shell's widgets,
// and wires them together. Wiring only — behaviour lives in the modules.

import { Editor } from './editor/index.ts';
import { exportGlb, modelToSceneNodes, readGltfModel } from './gltf/index.ts';
import { bindAutosave, openAutosaveSession } from './persist/index.ts';
import {
  addNode,
  createLight,
  createMesh,
  createScene,
  parseScene,
  ROOT_ID,
  type Scene,
} from './scene/index.ts';
import {
  Alerts,
  AnimationPanel,
  AppCommands,
  AppLayout,
  appMenus,
  bindDocumentTitle,
  downloadBlob,
  type ExportKind,
  GltfFiles,
  Inspector,
  installShortcuts,
  isModelFileName,
  loadStoredPrefs,
  MenuBar,
  Outliner,
  openExportDialog,
  RestoreBanner,
  SceneFiles,
  SceneTitle,
  sampleScenes,
  savePrefsOnChange,
  type ViewControls,
  ViewportToolbar,
} from './ui/index.ts';
import { type CameraView, RenderOut, Viewport } from './view/index.ts';

declare global {
  /** The running editor (README "Scripting", src/editor/CONTRACT.md): script it from the console. */
  var keyframeEditor: Editor;
}

/** The sample open at start-up (scenes/robot-arm.json). */
const STARTUP_SAMPLE = 'robot-arm';

/** Used only when the start-up sample is missing or unreadable: a box, a sphere and a light. */
function fallbackScene(): Scene {
  const scene = createScene({ name: 'Untitled' });
  const box = createMesh(scene, 'box');
  addNode(scene, ROOT_ID, box);
  const sphere = createMesh(scene, 'sphere');
  sphere.keys[0].translation = [1.5, 0, 0];
  addNode(scene, ROOT_ID, sphere);
  const light = createLight(scene, 'point');
  light.keys[0].translation = [2, 3, 2];
  addNode(scene, ROOT_ID, light);
  return scene;
}

async function startupScene(alerts: Alerts): Promise<{ scene: Scene; fileName?: string }> {
  const sample = sampleScenes().find((s) => s.id === STARTUP_SAMPLE);
  if (sample === undefined) return { scene: fallbackScene() };
  try {
    return { scene: parseScene(await sample.load()), fileName: sample.fileName };
  } catch (error) {
    alerts.error(`Could not open “${sample.fileName}”`, (error as Error).message);
    return { scene: fallbackScene() };
  }
}

const CAMERA_VIEWS: readonly { view: CameraView; label: string; hint?: string }[] = [
  { view: 'perspective', label: 'Perspective', hint: 'Numpad 0' },
  { view: 'front', label: 'Front', hint: 'Numpad 1' },
  { view: 'right', label: 'Right', hint: 'Numpad 3' },
  { view: 'top', label: 'Top', hint: 'Numpad 7' },
  { view: 'back', label: 'Back' },
  { view: 'left', label: 'Left' },
  { view: 'bottom', label: 'Bottom' },
];

const layout = new AppLayout();
document.getElementById('app')!.append(layout.dom);
const alerts = new Alerts();
layout.overlays.append(alerts.dom);

// Unsaved work of a closed or crashed tab comes back first (src/persist/autosave-session.ts).
const session = await openAutosaveSession();
const restored = session.start.restored;
const { scene, fileName } = restored ?? (await startupScene(alerts));
const editor = new Editor({ scene, fileName, unsaved: restored?.dirty, prefs: loadStoredPrefs() });
savePrefsOnChange(editor);
alerts.bind(editor);
// The scripting API: the running Editor, for the browser console (README "Scripting").
window.keyframeEditor = editor;

const viewport = new Viewport(editor, layout.viewport);
layout.viewport.append(new ViewportToolbar(editor).dom);
const outliner = new Outliner(editor);
layout.fill(layout.outliner, outliner.dom);
layout.fill(layout.inspector, new Inspector(editor).dom);
// The dope sheet's node rows follow the outliner's order and expand / collapse.
const nodeLines = {
  lines: () => outliner.visibleRows(),
  onChange: (listener: () => void) => outliner.onRowsChange(listener),
};
const animationPanel = new AnimationPanel(editor, { nodeLines });
layout.fill(layout.animation, animationPanel.dom);

// The viewport frames the scene by itself after New / Open.
// File ▸ Export glTF (.glb)… / Import glTF… and dropped .glb / .gltf (src/gltf).
const gltf = new GltfFiles(editor, alerts, {
  exportGlb: (s) => exportGlb(s),
  download: downloadBlob,
  importModel: async (bytes, name, s) => {
    const model = await readGltfModel(bytes, name, { fps: s.fps, interpolation: s.interpolation });
    const { group, assets } = modelToSceneNodes(model);
    return { group, assets, lastFrame: model.lastFrame, warnings: model.warnings };
  },
});
layout.overlays.append(gltf.dom);
const files = new SceneFiles(editor, alerts, {
  isModelFile: isModelFileName,
  onModelFile: (file) => void gltf.importFile(file),
});
layout.overlays.append(files.dom);
const autosaveNotices = new RestoreBanner();
layout.viewport.append(autosaveNotices.dom);
bindAutosave(editor, session, autosaveNotices, { files, defaultSample: STARTUP_SAMPLE });
const view: ViewControls = {
  frameAll: () => viewport.frameAll(),
  frameSelection: () => viewport.frameSelection(),
  cameraViews: CAMERA_VIEWS.map((v) => ({ ...v, run: () => viewport.setCameraView(v.view) })),
  grid: {
    get visible() {
      return viewport.gridVisible;
    },
    setVisible: (visible) => void viewport.toggleGrid(visible),
  },
  fourViews: {
    get on() {
      return viewport.layout === 'quad';
    },
    set: (on) => viewport.setLayout(on ? 'quad' : 'single'),
  },
  motionPath: viewport.motionPath,
  onionSkin: {
    get on() {
      return viewport.onionSkin;
    },
    set: (on) => viewport.setOnionSkin(on),
  },
};
// File ▸ Export video… / PNG sequence… / frame as PNG (src/ui/export over src/view/export).
const renderOut = new RenderOut(editor, () => viewport.renderCamera);
const openExport = (kind: ExportKind) =>
  void openExportDialog(
    {
      editor,
      service: renderOut,
      viewportAspect: () => layout.viewport.clientWidth / Math.max(1, layout.viewport.clientHeight),
      download: downloadBlob,
      reportError: (title, message) => alerts.error(title, message),
    },
    kind,
  );
const app = new AppCommands(
  editor,
  files,
  outliner,
  view,
  openExport,
  gltf,
  alerts,
  animationPanel,
);
layout.menubar.append(new MenuBar(appMenus(app)).dom);
layout.title.append(new SceneTitle(editor).dom);
bindDocumentTitle(editor);
installShortcuts(app, { deleteScopes: [outliner.tree, layout.viewport] });

// Leaving with unsaved changes: the browser asks first.
window.addEventListener('beforeunload', (event) => {
  if (!editor.dirty) return;
  event.preventDefault();
  event.returnValue = '';
});
