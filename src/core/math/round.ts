// The precision of every number the editor writes into a key (positions, rotations, speeds,
// tangents, scales from a drag or a placement): three decimals, what the fields show, so a value
// typed back in is the value stored and a saved file stays readable.
export const round3 = (v: number): number => Math.round(v * 1000) / 1000;
