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
# Size budgets, gzip -9 bytes (docs/speed.md says where the bytes go): the WASM the page
# downloads, and the single file with everything inlined. Past either the build fails, so that a
# feature pays for its bytes. 182,200: the measured 180,340 once the core also flew the
# realistic channel (GNSS error, range, bursts of loss, a Kalman tracker per neighbour) and the
# hard-case families (6.3 KB over the 174,000 of the page's experiments), plus 1 %. 292,600:
# the single file's 286,800, plus 2 %: over the 269,300 of the page that explains itself in two
# languages, the core's 6.3 KB above and 10.6 KB of page for the lessons (their questions and
# explanations, the danger read-out, the whole-run strip flown ahead, the simple first view)
# with their controls' words in the English and Spanish catalogues. 309,200 and 186,000: the
# sizes measured once every text of the page came to Spanish (the lessons' Spanish, the help,
# the inspector, the Experiments view, the core's errors worded from the catalogue: 14,519 B
# of the single file, measured before the field map and the level of detail; the errors'
# kinds 1,684 B of the WASM) merged with the field map and the level of detail (the WASM
# 185,161 by their own measure), 309,191 and 185,968. 187,500 and 311,600: with SD-FFP's
# sequencing of shared waypoints and ends (each beacon carries its sender's next waypoint) the
# WASM measured 187,428; the single file 309,744 (budget with 0.6 % of room).
wasm_budget=187500
single_budget=311600
wasm_gz=$(gzip -9c www/pkg/dffp_bg.wasm | wc -c)
single_gz=$(gzip -9c www/dist/dffp-lab.html | wc -c)
printf 'WASM %d B gzipped (budget %d); single file %d B gzipped (budget %d)\n' \
  "$wasm_gz" "$wasm_budget" "$single_gz" "$single_budget"
if [ "$wasm_gz" -gt "$wasm_budget" ] || [ "$single_gz" -gt "$single_budget" ]; then
  echo "build.sh: over the size budget (gzip -9 bytes above)" >&2
  exit 1
fi
