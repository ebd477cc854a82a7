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

/** Where a random mission starts its drones: ArduSim's area (the default), an area that keeps
 * table 5.2's 50-drone density ('auto'), or a density in drones per km². */
export type RandomArea = { area?: 'ardusim' | 'auto'; density?: number };
