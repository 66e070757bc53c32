// The 100,000-object scene of issue 17 as file text: 2–8 keys per object on catmull-rom paths, in a
// fixed pattern (the same file every run), so the browser test (e2e/scale) and the open bench
// (bench/open.bench.ts) measure the same open.

/** The scene file of `count` objects (a version-1 file: it opens in older builds too, for `--base`). */
export function scaleSceneFile(count: number): string {
  const objects = Array.from({ length: count }, (_, i) => {
    const keys = 2 + (i % 7);
    return {
      id: `o${i}`, name: `Object ${i}`, type: ['cube', 'sphere', 'cone'][i % 3],
      interpolation: { path: 'catmull-rom', rotation: 'euler' },
      keyframes: Array.from({ length: keys }, (_, k) => ({
        position: [(i % 300) - 150 + k * 2, (k * 7 + i) % 5, Math.floor(i / 300) % 300 - 150 + (k % 2) * 3],
        rotation: [0, k * 30, 0], speed: 1 + ((i + k) % 5),
      })),
    };
  });
  return JSON.stringify({ format: 'inbetween.scene', version: 1, fps: 30, objects });
}
