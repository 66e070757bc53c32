// In CI every property test runs from one fixed seed, so a landing never depends on the luck of
// the draw; locally each run draws a new seed and keeps exploring. A failure prints its seed.
import fc from 'fast-check';

if (process.env.CI) fc.configureGlobal({ seed: 20_261_213 });
