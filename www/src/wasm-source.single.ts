// The single offline file carries the WASM inside it, gzipped and base64-encoded (about 40 %
// of the raw size, against 133 % for a plain data: URL), and unpacks it with the browser's own
// DecompressionStream.

import gzipped from 'virtual:dffp-wasm-gzip';

export async function wasmSource(): Promise<URL | ArrayBuffer> {
  const bytes = Uint8Array.from(atob(gzipped), (c) => c.charCodeAt(0));
  const stream = new Blob([bytes]).stream().pipeThrough(new DecompressionStream('gzip'));
  return new Response(stream).arrayBuffer();
}
