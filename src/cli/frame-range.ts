// Which frames one `inbetween render` draws: all of them, `--frames A-B`, or `--part I/N`, the
// I-th of N equal parts (a render farm's job index). Part I of N over T frames is frames
// floor(I·T/N) … floor((I+1)·T/N) − 1: consecutive parts meet exactly (the last frame of part I is
// one before the first of part I+1), part 0 starts at 0 and part N−1 ends at T−1, so N parts never
// overlap and leave no gap. Frame numbers are the frame rule's: frame i is at t = i / fps.

export interface Frames {
  readonly first: number;
  readonly last: number;
}

const got = (text: string | undefined): string => (text === undefined ? 'nothing' : JSON.stringify(text));

const allFrames = (total: number): string => `frames 0-${total - 1}`;

/** `--frames A-B`: whole numbers in decimal digits, A ≤ B, both frames of the scene. */
export function parseFrames(text: string | undefined, total: number): Frames | string {
  const m = text === undefined ? null : /^(\d+)-(\d+)$/.exec(text);
  if (!m) return `--frames: must be FIRST-LAST, two frame numbers like 0-49 (got ${got(text)})`;
  const first = Number(m[1]);
  const last = Number(m[2]);
  if (first > last) return `--frames: the first frame comes after the last (got ${got(text)})`;
  if (last >= total) return `--frames: the scene has ${allFrames(total)} at this frame rate (got ${got(text)})`;
  return { first, last };
}

/** `--part I/N`: part I (counted from 0) of N. */
export function parsePart(text: string | undefined, total: number): Frames | string {
  const m = text === undefined ? null : /^(\d+)\/(\d+)$/.exec(text);
  const index = m ? Number(m[1]) : NaN;
  const count = m ? Number(m[2]) : NaN;
  if (!m || !(count >= 1) || !(index < count)) {
    return `--part: must be INDEX/COUNT with 0 ≤ INDEX < COUNT, like 0/4 (got ${got(text)})`;
  }
  if (count > total) return `--part: ${count} parts of a ${total}-frame render would leave parts empty; use at most ${total} parts`;
  return partFrames(index, count, total);
}

export function partFrames(index: number, count: number, total: number): Frames {
  return { first: Math.floor((index * total) / count), last: Math.floor(((index + 1) * total) / count) - 1 };
}

/** The file name of frame i in a PNG sequence: at least 4 digits, enough for the scene's last frame. */
export function pngName(index: number, total: number): string {
  return `frame-${String(index).padStart(Math.max(4, String(total - 1).length), '0')}.png`;
}
