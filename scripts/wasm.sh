#!/usr/bin/env bash
# Release WebAssembly build of the core into www/pkg (ES module + .wasm + TypeScript types).
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"
wasm-pack build --release --target web --out-dir www/pkg --out-name dffp --no-pack
