#!/usr/bin/env node
// Runs the TypeScript CLI straight from the sources (tsx), so `npx inbetween` works after `npm ci`.
// main resolves once all output is flushed; setting exitCode (not process.exit) lets Node finish
// any write still queued for a slow reader.
import { register } from 'tsx/esm/api';

register();
const { main } = await import('../src/cli/main.ts');
process.exitCode = await main(process.argv.slice(2));
