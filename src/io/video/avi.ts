// A minimal AVI 1.0 (RIFF) writer for Motion-JPEG, the thesis' export format; no maintained
// library writes AVI in the browser. Layout (Microsoft "AVI RIFF File Reference"):
//   RIFF 'AVI ' { LIST 'hdrl' { avih, LIST 'strl' { strh, strf } }, LIST 'movi' { '00dc'… }, idx1 }
// Every chunk is padded to an even length; idx1 offsets count from the 'movi' fourcc. Without the
// OpenDML extension a RIFF is limited to 1 GiB here (well within 4 GiB), which add() enforces.

const AVIF_HASINDEX = 0x10;
const AVIF_ISINTERLEAVED = 0x100;
const AVIIF_KEYFRAME = 0x10;
const MAX_BYTES = 1 << 30;

function fourcc(view: DataView, at: number, code: string): void {
  for (let i = 0; i < 4; i++) view.setUint8(at + i, code.charCodeAt(i));
}

/** fps as the rational dwRate / dwScale: integers exactly, others to 1/1000. */
export function frameRateRational(fps: number): { rate: number; scale: number } {
  return Number.isInteger(fps) ? { rate: fps, scale: 1 } : { rate: Math.round(fps * 1000), scale: 1000 };
}

export class AviMjpegWriter {
  private readonly frames: Uint8Array[] = [];
  private moviBytes = 4; // the 'movi' fourcc
  private largest = 0;

  constructor(readonly width: number, readonly height: number, readonly fps: number) {
    if (!(width > 0 && height > 0 && fps > 0)) throw new RangeError('width, height and fps must be positive');
  }

  get frameCount(): number {
    return this.frames.length;
  }

  /** Adds one JPEG image (SOI … EOI) as the next frame. */
  add(jpeg: Uint8Array): void {
    if (jpeg.byteLength < 4 || jpeg[0] !== 0xff || jpeg[1] !== 0xd8) throw new Error('frame is not a JPEG image');
    const chunk = 8 + jpeg.byteLength + (jpeg.byteLength & 1);
    if (this.moviBytes + chunk + 16 * (this.frames.length + 1) > MAX_BYTES) throw new RangeError('AVI larger than 1 GiB: choose a smaller size or MP4');
    this.frames.push(jpeg);
    this.moviBytes += chunk;
    if (jpeg.byteLength > this.largest) this.largest = jpeg.byteLength;
  }

  /** The file as parts in order (to hand to a Blob without one more copy), or joined by `bytes()`. */
  parts(): Uint8Array[] {
    const n = this.frames.length;
    const { rate, scale } = frameRateRational(this.fps);
    const hdrlBytes = 4 + (8 + 56) + (8 + 4 + (8 + 56) + (8 + 40));
    const idxBytes = 16 * n;
    const riffBytes = 4 + (8 + hdrlBytes) + (8 + this.moviBytes) + (8 + idxBytes);
    const head = new Uint8Array(12 + 8 + hdrlBytes + 12);
    const v = new DataView(head.buffer);
    let at = 0;
    const u32 = (x: number) => { v.setUint32(at, x, true); at += 4; };
    const u16 = (x: number) => { v.setUint16(at, x, true); at += 2; };
    const cc = (code: string) => { fourcc(v, at, code); at += 4; };
    const buffer = this.largest + 8;
    cc('RIFF'); u32(riffBytes); cc('AVI ');
    cc('LIST'); u32(hdrlBytes); cc('hdrl');
    cc('avih'); u32(56);
    u32(Math.round(1e6 / this.fps)); // dwMicroSecPerFrame
    u32(Math.ceil(buffer * this.fps)); // dwMaxBytesPerSec
    u32(0); // dwPaddingGranularity
    u32(AVIF_HASINDEX | AVIF_ISINTERLEAVED);
    u32(n); u32(0); u32(1); u32(buffer); // frames, initial frames, streams, suggested buffer
    u32(this.width); u32(this.height); u32(0); u32(0); u32(0); u32(0);
    cc('LIST'); u32(4 + (8 + 56) + (8 + 40)); cc('strl');
    cc('strh'); u32(56);
    cc('vids'); cc('MJPG'); u32(0); u16(0); u16(0); u32(0); // flags, priority, language, initial frames
    u32(scale); u32(rate); u32(0); u32(n); u32(buffer); // scale, rate, start, length, buffer
    u32(0xffffffff); u32(0); // quality (default), sample size (varies)
    u16(0); u16(0); u16(this.width); u16(this.height); // rcFrame
    cc('strf'); u32(40); // BITMAPINFOHEADER
    u32(40); u32(this.width); u32(this.height); u16(1); u16(24); cc('MJPG');
    u32(this.width * this.height * 3); u32(0); u32(0); u32(0); u32(0);
    cc('LIST'); u32(this.moviBytes); cc('movi');

    const out: Uint8Array[] = [head];
    const index = new Uint8Array(8 + idxBytes);
    const iv = new DataView(index.buffer);
    fourcc(iv, 0, 'idx1');
    iv.setUint32(4, idxBytes, true);
    let offset = 4;
    this.frames.forEach((jpeg, i) => {
      const header = new Uint8Array(8);
      const hv = new DataView(header.buffer);
      fourcc(hv, 0, '00dc');
      hv.setUint32(4, jpeg.byteLength, true);
      out.push(header, jpeg);
      if (jpeg.byteLength & 1) out.push(new Uint8Array(1));
      const e = 8 + i * 16;
      fourcc(iv, e, '00dc');
      iv.setUint32(e + 4, AVIIF_KEYFRAME, true);
      iv.setUint32(e + 8, offset, true);
      iv.setUint32(e + 12, jpeg.byteLength, true);
      offset += 8 + jpeg.byteLength + (jpeg.byteLength & 1);
    });
    out.push(index);
    return out;
  }

  bytes(): Uint8Array {
    const parts = this.parts();
    const out = new Uint8Array(parts.reduce((s, p) => s + p.byteLength, 0));
    let at = 0;
    for (const p of parts) {
      out.set(p, at);
      at += p.byteLength;
    }
    return out;
  }
}
