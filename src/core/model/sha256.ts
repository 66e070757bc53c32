// An asset's content hash: SHA-256 as 64 lower-case hex digits, from @noble/hashes (audited,
// synchronous, no DOM or Node API), so the validator can check it while it reads the file.
import { sha256 } from '@noble/hashes/sha2.js';
import { bytesToHex } from '@noble/hashes/utils.js';

export const sha256Hex = (bytes: Uint8Array): string => bytesToHex(sha256(bytes));

/** What a `hash` field must look like. */
export const SHA256_PATTERN = /^[0-9a-f]{64}$/;
