// Reading and naming scene files: which reader a file goes to, the name a
// save gets, and how loader warnings become one message for the user.

import { importLegacyScene, parseScene, type Scene, SceneFormatError } from '../scene/index.ts';

/** How many loader warnings a notice quotes before "…and N more". */
const QUOTED_WARNINGS = 3;

export interface LoadedFile {
  scene: Scene;
  warnings: string[];
}

/** `name` without its last extension ('robot-arm.json' → 'robot-arm'). */
export function baseName(name: string): string {
  const file = name.split(/[\\/]/).pop() ?? name;
  const dot = file.lastIndexOf('.');
  return dot > 0 ? file.slice(0, dot) : file;
}

/**
 * JSON (by extension `.json`, or text starting with `{`) goes to parseScene;
 * anything else (`.txt`, `.yaml`, `.yml`, …) to the legacy CS 4621 importer,
 * named after the file. Throws the loader's SceneFormatError as is (and
 * wraps anything else a reader might throw, so callers see one error type).
 */
export function loadSceneFile(name: string, text: string): LoadedFile {
  const warnings: string[] = [];
  const onWarning = (message: string) => {
    warnings.push(message);
  };
  const isJson = /\.json$/i.test(name) || text.trimStart().startsWith('{');
  try {
    const scene = isJson
      ? parseScene(text, { onWarning })
      : importLegacyScene(text, { onWarning, name: baseName(name) });
    return { scene, warnings };
  } catch (error) {
    if (error instanceof SceneFormatError) throw error;
    const message = error instanceof Error ? error.message : String(error);
    throw new SceneFormatError([{ path: '', message: `could not read the file: ${message}` }], {
      cause: error,
    });
  }
}

/** One notice for all of a file's warnings, or null when there are none. */
export function warningSummary(fileName: string, warnings: readonly string[]): string | null {
  if (warnings.length === 0) return null;
  if (warnings.length === 1) return `${fileName}: ${warnings[0]}`;
  const quoted = warnings.slice(0, QUOTED_WARNINGS).join('; ');
  const more =
    warnings.length > QUOTED_WARNINGS ? `; …and ${warnings.length - QUOTED_WARNINGS} more` : '';
  return `${fileName} opened with ${warnings.length} warnings: ${quoted}${more}`;
}

/**
 * `<scene name>.json` with characters that file systems reject (/ \ : * ? " < > |,
 * control characters) replaced by '-'; 'Untitled.json' for an empty name.
 */
export function sceneFileName(sceneName: string): string {
  // biome-ignore lint/suspicious/noControlCharactersInRegex: control characters are what we strip.
  const cleaned = sceneName.replace(/[/\\:*?"<>|\u0000-\u001f\u007f]/g, '-').trim();
  const name = cleaned.replace(/^\.+/, '').trim();
  return `${name === '' ? 'Untitled' : name}.json`;
}

/** The `.json` name a document read from or saved as `name` is saved under ('house.txt' → 'house.json'). */
export function jsonFileName(name: string): string {
  const file = name.split(/[\\/]/).pop() ?? name;
  return sceneFileName(file.replace(/\.(json|txt|ya?ml)$/i, ''));
}
