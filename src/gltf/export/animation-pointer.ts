// KHR_animation_pointer for the writer: gltf-transform 4.5.1 has no support
// for it, so this small Extension (gltf-transform's documented mechanism for
// extensions, https://gltf-transform.dev/extensions) writes the channels
// itself. A pointer channel's sampler is an ordinary AnimationSampler of the
// animation (gltf-transform writes its accessors and its entry in
// `animation.samplers`); write() appends the channel
//   { sampler, target: { path: "pointer", extensions: { KHR_animation_pointer: { pointer } } } }
// to that animation, after the core writer has laid out the JSON.
// (https://github.com/KhronosGroup/glTF/tree/main/extensions/2.0/Khronos/KHR_animation_pointer)

import {
  type Animation,
  type AnimationSampler,
  Extension,
  type ReaderContext,
  type WriterContext,
} from '@gltf-transform/core';

export const KHR_ANIMATION_POINTER = 'KHR_animation_pointer';

interface PointerChannel {
  readonly animation: Animation;
  readonly sampler: AnimationSampler;
  /** A JSON pointer into the written glTF, e.g. `/extensions/KHR_lights_punctual/lights/0/color`. */
  readonly pointer: string;
}

export class KHRAnimationPointer extends Extension {
  static override readonly EXTENSION_NAME = KHR_ANIMATION_POINTER;
  override readonly extensionName = KHR_ANIMATION_POINTER;
  readonly #channels: PointerChannel[] = [];

  /** Animates the property at `pointer` with `sampler` (which must belong to `animation`). */
  addChannel(animation: Animation, sampler: AnimationSampler, pointer: string): this {
    this.#channels.push({ animation, sampler, pointer });
    return this;
  }

  /** Reading is not needed: the importer reads pointer channels from the JSON itself. */
  /** How many pointer channels were added. */
  get channelCount(): number {
    return this.#channels.length;
  }

  override read(_context: ReaderContext): this {
    return this;
  }

  override write(context: WriterContext): this {
    const json = context.jsonDoc.json;
    for (const { animation, sampler, pointer } of this.#channels) {
      const index = context.animationIndexMap.get(animation);
      const samplerIndex = animation.listSamplers().indexOf(sampler);
      if (index === undefined || samplerIndex < 0 || json.animations === undefined) continue;
      const animationDef = json.animations[index];
      animationDef.channels.push({
        sampler: samplerIndex,
        // 'pointer' is the extension's target path; the core typings list only the four core paths.
        target: {
          path: 'pointer' as 'translation',
          extensions: { [KHR_ANIMATION_POINTER]: { pointer } },
        },
      });
    }
    return this;
  }
}
