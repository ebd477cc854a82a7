#!/usr/bin/env bash
# Release WebAssembly build of the core into www/pkg: cargo (wasm32, release), wasm-bindgen
# (an ES module and TypeScript declarations), then binaryen's wasm-opt -O3 (the npm package:
# Debian's binaryen 108 cannot read what rustc 1.95 emits). Skipped when nothing changed.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="${CARGO_HOME:-$HOME/.cargo}/bin:$PATH"
target="${CARGO_TARGET_DIR:-target}"
raw="$target/wasm32-unknown-unknown/release/dffp.wasm"
cargo build --lib --release --target wasm32-unknown-unknown --quiet
out=www/pkg/dffp_bg.wasm
if [ -f "$out" ] && [ "$out" -nt "$raw" ] && [ www/pkg/dffp.js -nt "$raw" ]; then
  exit 0
fi
# --omit-default-module-path: the page always says where the module is (a URL, or the inlined
# bytes in the single file), so the bundler does not inline a second copy.
wasm-bindgen --target web --omit-default-module-path --out-dir www/pkg --out-name dffp "$raw"
# -O3 for speed (the lab wants WASM near native); the zero-filled and low-memory assumptions
# hold for a module that owns its memory, and save about 1 KB each.
node_modules/.bin/wasm-opt -O3 --converge --zero-filled-memory --low-memory-unused "$out" -o "$out"
