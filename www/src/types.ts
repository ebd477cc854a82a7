// The shapes that cross from the WASM core come from the Rust definitions (generated/core.ts,
// written by tests/typescript.rs); only the front end's own types are declared here.

export * from './generated/core';
import type { Params } from './generated/core';

export type Vec3 = [number, number, number];

/** The protocols a pane can fly. */
export type ProtocolName = 'none' | 'ffp' | 'dffp' | 'sdffp' | 'orca';

/** A parameters object where every field may be left out (the core fills in the defaults). */
export type PartialParams = { [K in keyof Params]?: Params[K] extends object ? Partial<Params[K]> : Params[K] };

/** The numeric sections of the parameters, by name. */
export type ParamSection = Exclude<keyof Params, 'format'>;
