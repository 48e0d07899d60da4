// The Inspector (right side): the primary selected node's name, transform
// and type-specific properties, showing the DISPLAYED pose at the current
// frame, so scrubbing to an in-between frame shows interpolated values.
//
// Nothing is rebuilt when the selection moves to another node: the header
// and the transform serve every node, the type sections (mesh, light) are
// rebuilt only when the type, primitive kind or light kind changes, and
// everything is rebuilt only when a node appears or goes, or when the
// selection moves while the user is typing in a field. Every other event
// just refreshes values in place, and fields write the DOM only when their
// text changes (playback calls this per tick). The parts ask for the shown
// node's id when they act (channels.ts ShownNode).

import type { Editor, Unsubscribe } from '../../editor/index.ts';
import type { ReadonlySceneNode } from '../../scene/index.ts';
import { h, type IconName, icon, nodeIcon } from '../kit/index.ts';
import './inspector.css';
import { type InspectorPart, vectorRow } from './channels.ts';
import { modelMeshSection } from './model-mesh.ts';
import { lightSection, meshSections } from './object.ts';
import { section } from './property-rows.ts';

function typeCaption(node: ReadonlySceneNode): string {
  switch (node.type) {
    case 'group':
      return 'Group';
    case 'mesh':
      if (node.primitive.kind === 'model') return 'Model mesh';
      return node.primitive.kind === 'placeholder'
        ? `Mesh · ${node.primitive.sourceType}`
        : `Mesh · ${node.primitive.kind[0].toUpperCase()}${node.primitive.kind.slice(1)}`;
    case 'light':
      return `Light · ${node.light.kind[0].toUpperCase()}${node.light.kind.slice(1)}`;
    default:
      return node satisfies never;
  }
}

/**
 * Which type-specific sections a node needs: a change here swaps them (the
 * header and the transform serve every node). Not the node's id: another node
 * of the same kind is shown in the same elements. Every mesh but a model
 * shares one part, which swaps its own parameter rows (meshSections).
 */
function kindKey(node: ReadonlySceneNode): string {
  if (node.type === 'group') return 'group';
  if (node.type === 'light') return `light|${node.light.kind}`;
  return node.primitive.kind === 'model' ? 'mesh|model' : 'mesh';
}

/** A field with refused or half-typed text, outside the hidden kinds' sections (direct children of the body). */
const UNSETTLED_FIELD = ':is(.nf-invalid, [aria-invalid="true"]):not(.ins-body > [hidden] *)';

export class Inspector {
  readonly dom: HTMLElement;
  readonly #editor: Editor;
  readonly #body: HTMLElement;
  readonly #unsubscribes: Unsubscribe[] = [];
  /** Whether the header and transform are built (a node is shown); null until the first build. */
  #built: boolean | null = null;
  /** kindKey of the node whose type sections are shown (null: none built). */
  #kind: string | null = null;
  /** The node the parts show and edit ('' = none). */
  #shownId = '';
  /** The header's and transform's parts, then the type sections' part (if any). */
  #parts: InspectorPart[] = [];
  #kindPart: InspectorPart | null = null;
  /**
   * The type sections built so far, by kindKey (null: a kind without any):
   * a change of kind swaps them in rather than rebuilding them (ArrowDown
   * through meshes of different primitives rebuilt the mesh sections on
   * every step). They read the shown node when refreshed, so any node of the
   * kind can use them; #clear drops them all.
   */
  readonly #kindParts = new Map<string, InspectorPart | null>();
  #iconBox: HTMLElement | null = null;
  /** The icon #iconBox shows. */
  #iconName: IconName | null = null;
  /** Each icon the header has shown, kept to be put back (a box and a sphere swap them on every step). */
  readonly #icons = new Map<IconName, SVGSVGElement>();
  // Header pieces (live while a node is shown).
  #nameInput: HTMLInputElement | null = null;
  #caption: HTMLElement | null = null;
  #badge: HTMLElement | null = null;
  #multi: HTMLElement | null = null;
  #nameShown = '';
  /** The node the header's name field renames. */
  #headerTarget: { id: string } | null = null;

  constructor(editor: Editor) {
    this.#editor = editor;
    this.#body = h('div', 'ins-body');
    this.dom = h('aside', 'ins', { 'aria-label': 'Inspector' }, [
      h('div', 'ke-panel-header', {}, ['Inspector']),
      this.#body,
    ]);
    const update = (): void => this.update();
    // 'notice': a refused edit changes nothing else, and the field must show the model value again.
    for (const type of ['document', 'selection', 'frame', 'pose', 'pending', 'notice'] as const) {
      this.#unsubscribes.push(editor.on(type, update));
    }
    this.update();
  }

  /** Re-reads the editor: rebuilds when the shown node's shape changed, else refreshes values. */
  update(): void {
    const editor = this.#editor;
    const selection = editor.selection;
    const id = selection.length > 0 ? selection[selection.length - 1] : undefined;
    const node = id === undefined ? undefined : editor.node(id);
    const nextId = node?.id ?? '';
    const built = node !== undefined;
    if (built !== this.#built || (nextId !== this.#shownId && this.#busy())) {
      this.#built = built;
      this.#shownId = nextId;
      this.#build(node);
    }
    this.#shownId = nextId;
    if (node === undefined) return;
    if (this.#headerTarget !== null) this.#headerTarget.id = nextId;
    const kind = kindKey(node);
    if (kind !== this.#kind) {
      this.#kind = kind;
      this.#showKind(node, kind);
    }
    const iconName = nodeIcon(node);
    if (iconName !== this.#iconName) {
      this.#iconName = iconName;
      let svg = this.#icons.get(iconName);
      if (svg === undefined) {
        svg = icon(iconName);
        this.#icons.set(iconName, svg);
      }
      this.#iconBox?.replaceChildren(svg);
    }

    // Written only when they change: assigning `hidden` or text, even the
    // same, invalidates style (this runs on every selection change and
    // playback tick).
    if (this.#multi) {
      const more = selection.length - 1;
      const text = more > 0 ? `+${more} more selected` : '';
      if (this.#multi.hidden !== more <= 0) this.#multi.hidden = more <= 0;
      if (this.#multi.textContent !== text) this.#multi.textContent = text;
    }
    if (this.#nameInput && document.activeElement !== this.#nameInput) {
      if (this.#nameShown !== node.name) {
        this.#nameShown = node.name;
        this.#nameInput.value = node.name;
      }
    }
    if (this.#caption) {
      const caption = typeCaption(node);
      if (this.#caption.textContent !== caption) this.#caption.textContent = caption;
    }
    if (this.#badge) {
      const hidden = !editor.pendingIds.includes(node.id);
      if (this.#badge.hidden !== hidden) this.#badge.hidden = hidden;
    }
    const pose = editor.poseOf(node.id);
    for (const part of this.#parts) part.refresh(pose);
    this.#kindPart?.refresh(pose);
  }

  dispose(): void {
    for (const off of this.#unsubscribes) off();
    this.#unsubscribes.length = 0;
    this.#clear();
    this.dom.remove();
  }

  /**
   * Whether the user is in the middle of something in the shown sections
   * (focus in a field, half-typed or refused text): another node then gets
   * fresh sections, and a late blur still commits to the node it was typed for.
   */
  #busy(): boolean {
    const body = this.#body;
    return (
      body.contains(document.activeElement) ||
      // Not in the hidden sections of a kind shown before, which stay in the DOM (#showKind).
      body.querySelector(UNSETTLED_FIELD) !== null
    );
  }

  #clear(): void {
    // Detach the whole body at once, then let the parts go: each part
    // removing its own elements from the live document costs a style
    // invalidation apiece (measured on ArrowDown in a 1000-node outliner).
    this.#body.replaceChildren();
    for (const part of this.#parts) part.dispose();
    for (const part of this.#kindParts.values()) part?.dispose();
    this.#parts = [];
    this.#kindParts.clear();
    this.#kindPart = null;
    this.#kind = null;
    this.#iconBox = null;
    this.#iconName = null;
    this.#nameInput = this.#caption = this.#badge = this.#multi = null;
    this.#headerTarget = null;
    this.#nameShown = '';
  }

  /** The header and transform (or the empty message); the type sections follow in #showKind. */
  #build(node: ReadonlySceneNode | undefined): void {
    this.#clear();
    if (node === undefined) {
      this.#body.append(
        h('div', 'ins-empty', {}, [
          h('div', 'ins-empty-title', {}, ['Select a node']),
          h('p', 'ins-empty-hint', {}, [
            'Click an object in the viewport or the Scene tree to see and edit its properties.',
          ]),
        ]),
      );
      return;
    }
    const editor = this.#editor;
    const shown = (): string => this.#shownId;
    this.#body.append(this.#buildHeader(node));
    const transform = [
      vectorRow(editor, shown, 'translation'),
      vectorRow(editor, shown, 'rotation'),
      vectorRow(editor, shown, 'scale'),
    ];
    this.#parts.push(...transform);
    this.#body.append(
      section(
        'Transform',
        transform.map((p) => p.el),
      ),
    );
  }

  /**
   * The sections of the shown node's type, after a change of kind. The
   * sections of the kind shown before stay in the DOM, hidden: taking form
   * controls out of the document and putting them back makes Chrome's
   * autofill scan every form control on the page again, a 2–3 ms task on
   * each step between a group and a mesh (issue 9, ArrowDown).
   */
  #showKind(node: ReadonlySceneNode, kind: string): void {
    if (this.#kindPart !== null) this.#kindPart.el.hidden = true;
    let part = this.#kindParts.get(kind);
    if (part === undefined) {
      const shown = (): string => this.#shownId;
      part =
        node.type === 'mesh'
          ? node.primitive.kind === 'model'
            ? modelMeshSection(this.#editor, shown)
            : meshSections(this.#editor, shown)
          : node.type === 'light'
            ? lightSection(this.#editor, shown)
            : null;
      this.#kindParts.set(kind, part);
      // Every part in #kindParts is in the body: #clear empties both.
      if (part !== null) this.#body.append(part.el);
    }
    this.#kindPart = part;
    if (part !== null) part.el.hidden = false;
  }

  #buildHeader(node: ReadonlySceneNode): HTMLElement {
    // Its icon is drawn by update.
    const iconBox = h('span', 'ins-node-icon');
    this.#iconBox = iconBox;
    const name = h('input', 'ins-name', {
      type: 'text',
      'aria-label': 'Name',
      spellcheck: 'false',
      autocomplete: 'off',
    });
    // The header's own node (moved on only while nothing is typed, see
    // update): a late blur after the selection moved on must still rename
    // the node the text was typed for.
    const target = { id: node.id };
    this.#headerTarget = target;
    const commit = (): void => {
      const current = this.#editor.node(target.id);
      if (current === undefined) return;
      if (name.value !== current.name) this.#editor.renameNode(current.id, name.value);
      // The core refuses an empty name with a notice: show the real name again.
      const now = this.#editor.node(current.id)?.name ?? '';
      this.#nameShown = now;
      name.value = now;
    };
    name.addEventListener('keydown', (e) => {
      if (e.key === 'Enter') {
        e.preventDefault();
        commit();
        name.select();
      } else if (e.key === 'Escape' && name.value !== this.#nameShown) {
        e.preventDefault();
        e.stopPropagation();
        name.value = this.#nameShown;
        name.select();
      }
    });
    name.addEventListener('blur', commit);
    name.addEventListener('focus', () => name.select());

    const caption = h('span', 'ins-caption');
    const badge = h(
      'span',
      'ins-not-keyed',
      { role: 'status', title: 'This node has unkeyed edits: press Keyframe it (I) to keep them' },
      ['Not keyed'],
    );
    badge.hidden = true;
    const multi = h('span', 'ins-multi');
    multi.hidden = true;
    this.#nameInput = name;
    this.#caption = caption;
    this.#badge = badge;
    this.#multi = multi;
    return h('div', 'ins-header', {}, [
      iconBox,
      h('div', 'ins-header-main', {}, [
        name,
        h('div', 'ins-header-sub', {}, [caption, multi, badge]),
      ]),
    ]);
  }
}
