// Deeply read-only views of the document, so that "never mutate what you were
// handed" is checked by the compiler rather than promised in a comment. Every
// function of src/scene that only reads takes these; a mutable Scene is
// assignable to a ReadonlyScene, never the other way round.

import type { Key, NodePose, NodeState, Scene, SceneNode } from './types.ts';

/**
 * T with every property, array element and tuple member read-only, all the
 * way down (unions distribute; functions are left as they are).
 */
export type DeepReadonly<T> = T extends (...args: never[]) => unknown
  ? T
  : T extends ReadonlyMap<infer K, infer V>
    ? ReadonlyMap<DeepReadonly<K>, DeepReadonly<V>>
    : T extends ReadonlySet<infer V>
      ? ReadonlySet<DeepReadonly<V>>
      : T extends object
        ? { readonly [P in keyof T]: DeepReadonly<T[P]> }
        : T;

export type ReadonlyScene = DeepReadonly<Scene>;
export type ReadonlySceneNode = DeepReadonly<SceneNode>;
export type ReadonlyKey = DeepReadonly<Key>;
export type ReadonlyNodeState = DeepReadonly<NodeState>;
export type ReadonlyNodePose = DeepReadonly<NodePose>;
