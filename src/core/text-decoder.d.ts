// core has no DOM and no Node types (so `document` in core fails to compile), but TextDecoder
// (WHATWG Encoding) exists in every place core runs: Node, the page and its workers. Only what
// core uses is declared.
declare class TextDecoder {
  constructor(label?: string, options?: { fatal?: boolean; ignoreBOM?: boolean });
  decode(input?: Uint8Array): string;
}
