// The WASM core, loaded once. Everything numeric in the lab comes from here.

import init, * as core from '../pkg/dffp.js';
import { wasmSource } from './wasm-source';

export { core };

let memory: WebAssembly.Memory | null = null;
let module: WebAssembly.Module | null = null;

/** Loads and instantiates the core; resolves once `core` can be called. */
export async function loadCore(): Promise<void> {
  const source = await wasmSource();
  const compiled = source instanceof URL ? await compileUrl(source) : await WebAssembly.compile(source);
  const exports = await init({ module_or_path: compiled });
  memory = exports.memory;
  module = compiled;
}

async function compileUrl(url: URL): Promise<WebAssembly.Module> {
  try {
    return await WebAssembly.compileStreaming(fetch(url));
  } catch {
    // A static host that does not send application/wasm: compile from the bytes instead.
    return WebAssembly.compile(await (await fetch(url)).arrayBuffer());
  }
}

/** The compiled module, to hand to workers (a Module is structured-cloneable: no second fetch). */
export function compiledModule(): WebAssembly.Module {
  if (!module) throw new Error('the core is not loaded yet');
  return module;
}

/** The core's linear memory, for zero-copy views of per-frame state. */
export function wasmMemory(): WebAssembly.Memory {
  if (!memory) throw new Error('the core is not loaded yet');
  return memory;
}
