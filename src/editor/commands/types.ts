// What a command builder returns once it has made its edits through a Transaction.

import type { KeyRef, KeyRefMap } from '../key-refs.ts';

export interface CommandInfo {
  /** The undo label, e.g. 'Move UpperArm'. */
  label: string;
  /** Steps with the same key in quick succession merge into one undo step. */
  mergeKey?: string;
  /** Ids the command created (addNode, groupNodes, duplicateNodes). */
  ids?: string[];
  /** Shown to the user (level warning) after the command went through. */
  warning?: string;
  /** Key commands: keys that moved, by their old place, and where they are now. */
  keyMoves?: KeyRefMap<KeyRef>;
  /** Key commands: the keys that should be selected afterwards (pasted or duplicated ones). */
  keys?: readonly KeyRef[];
}
