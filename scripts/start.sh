#!/usr/bin/env bash
# `npm start`: the set-up the lab needs (no wasm-pack, no Chromium), a release WASM build, then
# Vite's dev server on 127.0.0.1.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="${CARGO_HOME:-$HOME/.cargo}/bin:$PATH"
bash scripts/setup.sh start
bash scripts/wasm.sh
port="${PORT:-5173}"
echo
echo "D-FFP Lab: http://127.0.0.1:${port}/"
echo
exec npx vite --config www/vite.config.ts --host 127.0.0.1 --port "$port" --strictPort
