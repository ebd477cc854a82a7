#!/usr/bin/env bash
# `npm start`: all set-up, a release WASM build, then the Vite dev server on 127.0.0.1.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"
bash scripts/setup.sh
bash scripts/wasm.sh
port="${PORT:-5173}"
echo
echo "D-FFP Lab: http://127.0.0.1:${port}/"
echo
exec npx vite --config www/vite.config.ts --host 127.0.0.1 --port "$port"
