// The worker that does the motion's work ahead of the playhead (core/motion/tables-elsewhere.ts):
// a batch of segments in, their shape codes and the pieces asked for written over it, and back.
// Batches of tables go before batches of pieces: a table missing when its segment is entered costs
// the page's frame a whole build (13 µs), a missing piece a derivation (2–3 µs), and the page keeps
// at most a few batches of tables unanswered, so pieces wait behind them briefly. One batch per
// task, so a batch that arrives meanwhile is heard.
import { BuiltTables, answerBatch, isTableBatch, type AheadBatch } from '../core/motion/tables-elsewhere.ts';

const scope = self as unknown as {
  onmessage: ((e: MessageEvent<AheadBatch>) => void) | null;
  postMessage(message: AheadBatch, transfer: Transferable[]): void;
};

// The tables this worker built: the page sends all of a motion's segments to the same worker.
const built = new BuiltTables();
const pieces: AheadBatch[] = [];
const tables: AheadBatch[] = [];
let pieceHead = 0, tableHead = 0;
// A message to itself ends the task (a setTimeout would wait 4 ms once nested).
const next = new MessageChannel();
let scheduled = false;

const schedule = () => {
  if (scheduled) return;
  scheduled = true;
  next.port2.postMessage(0);
};

next.port1.onmessage = () => {
  scheduled = false;
  const batch = tableHead < tables.length ? tables[tableHead++] : pieces[pieceHead++];
  if (pieceHead === pieces.length) pieces.length = pieceHead = 0;
  if (tableHead === tables.length) tables.length = tableHead = 0;
  if (batch === undefined) return;
  const t0 = performance.now();
  answerBatch(batch, built);
  batch.ms = performance.now() - t0;
  scope.postMessage(batch, [batch.data.buffer]);
  if (pieceHead < pieces.length || tableHead < tables.length) schedule();
};

scope.onmessage = (e) => {
  (isTableBatch(e.data) ? tables : pieces).push(e.data);
  schedule();
};
