declare module 'virtual:dffp-wasm-gzip' {
  /** The WASM module, gzipped, as base64 (the single-file build's Vite plugin writes it). */
  const gzipped: string;
  export default gzipped;
}

declare module 'virtual:dffp-worker-source' {
  /** The worker's bundled code, one ES module (the single-file build's Vite plugin writes it). */
  const source: string;
  export default source;
}
