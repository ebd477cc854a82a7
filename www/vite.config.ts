import { defineConfig } from 'vite';
import { viteSingleFile } from 'vite-plugin-singlefile';

// `vite build` writes the static site to www/dist with relative paths (it works from any
// sub-path); `vite build --mode single` writes one self-contained HTML file, WASM inlined,
// that works from file:// (scripts/build.sh moves it to www/dist/dffp-lab.html).
export default defineConfig(({ mode }) => ({
  root: import.meta.dirname,
  base: './',
  server: { host: '127.0.0.1', port: 5173, strictPort: false },
  preview: { host: '127.0.0.1', port: 4173 },
  build:
    mode === 'single'
      ? { outDir: 'dist-single', emptyOutDir: true, assetsInlineLimit: 100_000_000, target: 'es2022' }
      : { outDir: 'dist', emptyOutDir: true, target: 'es2022', rollupOptions: { input: { index: 'index.html' } } },
  plugins: mode === 'single' ? [viteSingleFile({ removeViteModuleLoader: true })] : [],
}));
