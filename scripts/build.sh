#!/usr/bin/env bash
# The static site (www/dist/, relative paths) and the single self-contained file
# (www/dist/dffp-lab.html: the WASM inlined gzipped, works from file://).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh start
bash scripts/wasm.sh
npx vite build --config www/vite.config.ts --logLevel warn
npx vite build --config www/vite.config.ts --mode single --logLevel warn
mv www/dist-single/index.html www/dist/dffp-lab.html
rm -rf www/dist-single
for f in www/dist/assets/*.wasm www/dist/assets/*.js www/dist/dffp-lab.html; do
  printf '%-45s %8d bytes, %8d gzipped\n' "$f" "$(wc -c < "$f")" "$(gzip -9c "$f" | wc -c)"
done
