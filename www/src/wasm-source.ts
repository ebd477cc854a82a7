// Where the WASM module comes from in the served site: a file beside the bundle, compiled while
// it streams in. The single-file build swaps this module for wasm-source.single.ts.

export function wasmSource(): Promise<URL | ArrayBuffer> {
  return Promise.resolve(new URL('../pkg/dffp_bg.wasm', import.meta.url));
}
