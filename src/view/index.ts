// Public face of src/view: the three.js viewport of the editor.
//
//   const viewport = new Viewport(editor, container); // appends viewport.dom to container
//   viewport.frameAll();                 // fit the whole document (done on open / new by itself)
//   viewport.frameSelection();           // fit the selection (key F on the canvas)
//   viewport.setCameraView('front');     // 'perspective' | 'front' | 'back' | 'left' | 'right' | 'top' | 'bottom'
//   viewport.toggleGrid();               // show / hide the floor grid, returns the new state
//   viewport.setLayout('quad');          // Four views: Top / Front / Right (ortho) + Perspective, the
//                                        // original modeler's default cameras (quad-view.ts); 'single' back
//   viewport.motionPath.set(true);       // View ▸ Motion path: the selected node's world path, frame dots and
//                                        // draggable key handles (motion-path.ts); .setRange('scene' | N)
//   viewport.setOnionSkin(true);         // View ▸ Onion skin: the selection ghosted at its previous / next keys
//   viewport.resize();                   // follows its element by itself (ResizeObserver)
//   viewport.dispose();
//
// The viewport reads the document through the Editor and changes it only
// through the Editor: clicking selects (Shift / Ctrl toggles, empty space
// deselects; light icons are clickable too), the gizmo sits on the primary
// selection (the root included) and follows editor.prefs.gizmoMode /
// gizmoSpace, turning a drag into beginDrag / previewDrag / commitDrag
// (Escape cancels). The selection is outlined in --accent (selection-outline.ts).
//
// Rendering is on demand: nothing is drawn while the editor is idle; editor
// events (document, selection, frame, pose, pending, prefs), camera moves and
// resizes each schedule one frame. New / Open frame the document by themselves
// (ground planes left out when there is anything else).
//
// Keys handled while the canvas has focus (the event's defaultPrevented is
// set so that global shortcuts can skip them): F frame selection, Home frame
// all, Numpad 1 / 3 / 7 / 0 front / right / top / perspective view.
//
// For tests and tools: the canvas has role "img" and the name "Viewport"; the
// orientation widget's buttons are named "Front view", "Top view", …; every
// pose apply leaves an `anim-apply` User Timing measure, every drawn frame
// a `viewport-render` one and every world-matrix update a `scene-matrices`
// one (see perf.ts).
//
// Lighting: the document's lights only (intensity × π, no distance decay;
// directional and spot lights shine along the node's local −Z; see
// lights.ts), plus a faint sky light and a camera headlight only while the
// document has no light at all. Material ambient × the lights' ambient terms
// is added as emissive (see materials.ts). With scene.lighting 'classic' the
// meshes use the 2013 modeler's Blinn-Phong instead (classic-material.ts) on
// a black background.
//
// Imported models ('model' meshes): each asset's .glb is decoded once per
// hash with three's GLTFLoader (model-assets.ts, shared by the viewport and
// the exporter); a scene node draws its glTF node's own meshes with the
// file's PBR materials and textures (in both lighting modes: they are lit by
// the same lights), is picked and outlined as that node, and shows the
// placeholder wire box until the asset has decoded.
//
// Four views: each view is a region named "Top view", "Front view", "Right
// view", "Perspective view" over its quarter of the canvas; the active one
// has aria-current="true" and an accent outline.
//
// Exports (render-out.ts, export/): a FrameRenderer draws the document at
// exactly frame f, offscreen at any size, with the viewport's graph, materials
// and lights but none of its overlays; RenderOut turns ranges of frames into
// MP4 / WebM (WebCodecs + mediabunny), PNG-sequence zips and stills, holding
// document edits while it runs. viewport.renderCamera hands it the current view.
export type { CameraView } from './camera.ts';
export {
  type ExportOutcome,
  type ExportProgress,
  type OfferedFormat,
  QUALITY_PRESETS,
  RenderOut,
  VIDEO_FORMATS,
} from './export/index.ts';
export { APPLY_MEASURE, MATRICES_MEASURE, MAX_MEASURES, RENDER_MEASURE } from './perf.ts';
export { FrameRenderer, maxRenderSize, type RenderCamera } from './render-out.ts';
export { Viewport } from './Viewport.ts';
