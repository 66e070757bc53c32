#!/usr/bin/env node
// Runs the TypeScript CLI straight from the sources (tsx), so `npx inbetween` works after `npm ci`.
import { register } from 'tsx/esm/api';

register();
const { main } = await import('../src/cli/main.ts');
process.exitCode = main(process.argv.slice(2));
