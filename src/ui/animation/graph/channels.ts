// The graph editor's channel list (left): for each shown node a heading and
// one item per component curve ("Translation X"), each with its colour
// swatch and a visibility checkbox ("Show Translation X"). Clicking an
// item's name selects that channel's keys (Shift adds), as Blender's channel
// region does. Plain DOM; the panel decides what is listed and hidden.

import type { Channel } from '../../../scene/index.ts';
import { h } from '../../kit/index.ts';
import { curveKey, curveName, type GraphCurveId } from './samples.ts';

/** Component colours: X / R red, Y / G green, Z / B blue (Blender's axis colours); intensity amber. */
const COMPONENT_COLORS = ['#e8555e', '#7ec34f', '#4d8fe8'] as const;
const INTENSITY_COLOR = '#e6b54a';

export function curveColor(channel: Channel, component: number): string {
  return channel === 'intensity' ? INTENSITY_COLOR : COMPONENT_COLORS[component];
}

export interface ChannelGroup {
  readonly nodeId: string;
  readonly name: string;
  readonly curves: readonly GraphCurveId[];
}

export interface ChannelListHost {
  isHidden(curve: GraphCurveId): boolean;
  setHidden(curves: readonly GraphCurveId[], hidden: boolean): void;
  selectChannel(curve: GraphCurveId, add: boolean): void;
}

export class ChannelList {
  readonly dom: HTMLElement;
  readonly #host: ChannelListHost;
  readonly #list: HTMLElement;
  readonly #empty: HTMLElement;
  /** The listed groups' signature, so an unchanged list is not rebuilt. */
  #signature = '';
  readonly #curveBoxes = new Map<string, { input: HTMLInputElement; curve: GraphCurveId }>();
  readonly #groupBoxes: { input: HTMLInputElement; group: ChannelGroup }[] = [];

  constructor(host: ChannelListHost) {
    this.#host = host;
    this.#list = h('ul', 'ge-channels', { 'aria-label': 'Channels' });
    this.#empty = h('p', 'ge-empty', {}, ['Select a node to see its curves']);
    this.dom = h('div', 'ge-side', {}, [this.#list, this.#empty]);
  }

  /** Lists `groups`; rebuilds the DOM only when the groups changed. */
  setGroups(groups: readonly ChannelGroup[]): void {
    const signature = JSON.stringify(groups.map((g) => [g.nodeId, g.name, g.curves.map(curveKey)]));
    this.#empty.hidden = groups.length > 0;
    if (signature === this.#signature) {
      this.refresh();
      return;
    }
    this.#signature = signature;
    this.#curveBoxes.clear();
    this.#groupBoxes.length = 0;
    const items: HTMLElement[] = [];
    for (const group of groups) {
      const all = h('input', 'ge-eye', { type: 'checkbox', 'aria-label': `Show ${group.name}` });
      all.addEventListener('change', () => this.#host.setHidden(group.curves, !all.checked));
      this.#groupBoxes.push({ input: all, group });
      items.push(
        h('li', 'ge-group', { 'aria-label': group.name }, [
          all,
          h('span', 'ge-group-name', {}, [group.name]),
        ]),
      );
      for (const curve of group.curves) {
        const name = curveName(curve.channel, curve.component);
        const input = h('input', 'ge-eye', { type: 'checkbox', 'aria-label': `Show ${name}` });
        input.addEventListener('change', () => this.#host.setHidden([curve], !input.checked));
        this.#curveBoxes.set(curveKey(curve), { input, curve });
        const label = h(
          'span',
          'ge-channel-name',
          { title: `Select the ${name} keys (Shift: add)` },
          [name],
        );
        label.addEventListener('click', (e) => this.#host.selectChannel(curve, e.shiftKey));
        const swatch = h('span', 'ge-swatch', { 'aria-hidden': 'true' });
        swatch.style.background = curveColor(curve.channel, curve.component);
        items.push(h('li', 'ge-channel', { 'aria-label': name }, [input, swatch, label]));
      }
    }
    this.#list.replaceChildren(...items);
    this.refresh();
  }

  /** Re-reads the visibility of every listed curve. */
  refresh(): void {
    for (const { input, curve } of this.#curveBoxes.values()) {
      input.checked = !this.#host.isHidden(curve);
      input.closest('li')?.classList.toggle('ge-hidden', !input.checked);
    }
    for (const { input, group } of this.#groupBoxes) {
      const shown = group.curves.filter((c) => !this.#host.isHidden(c)).length;
      // Ticked while any of its curves is shown; a click then hides them all.
      input.checked = shown > 0;
      input.indeterminate = shown > 0 && shown < group.curves.length;
    }
  }
}
