// The selection: ephemeral, not undoable. Ids in order, primary last.

export type SelectMode = 'replace' | 'toggle' | 'add';

export class Selection {
  #ids: readonly string[] = Object.freeze([]);

  get ids(): readonly string[] {
    return this.#ids;
  }

  get primary(): string | undefined {
    return this.#ids.at(-1);
  }

  /** Applies a selection gesture; ids failing `exists` are ignored. Returns whether it changed. */
  select(
    ids: string | readonly string[] | null,
    mode: SelectMode,
    exists: (id: string) => boolean,
  ): boolean {
    const given = (ids === null ? [] : typeof ids === 'string' ? [ids] : [...ids]).filter(exists);
    let next: string[];
    switch (mode) {
      case 'replace':
        next = [...new Set(given)];
        break;
      case 'add': {
        // Re-adding an id moves it to the end: it becomes the primary.
        const added = new Set(given);
        next = [...this.#ids.filter((id) => !added.has(id)), ...added];
        break;
      }
      case 'toggle': {
        next = [...this.#ids];
        for (const id of new Set(given)) {
          const i = next.indexOf(id);
          if (i >= 0) next.splice(i, 1);
          else next.push(id);
        }
        break;
      }
      default:
        throw new TypeError(`Unknown selection mode '${String(mode satisfies never)}'`);
    }
    return this.#set(next);
  }

  /** Drops ids that no longer exist. Returns whether it changed. */
  prune(exists: (id: string) => boolean): boolean {
    return this.#set(this.#ids.filter(exists));
  }

  #set(next: readonly string[]): boolean {
    const same = next.length === this.#ids.length && next.every((id, i) => id === this.#ids[i]);
    if (!same) this.#ids = Object.freeze([...next]);
    return !same;
  }
}
