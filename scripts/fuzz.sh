#!/usr/bin/env bash
# The cargo-fuzz targets (fuzz/fuzz_targets: scenario files, parameter files, KML, `dffp step`
# lines), each for a while: `npm run fuzz` gives each 30 s; `bash scripts/fuzz.sh 600 step`
# runs one for ten minutes. Needs the nightly toolchain and cargo-fuzz (installed if missing).
# What a run finds is kept in fuzz/corpus/ (not committed); fuzz/seeds/ is the committed start.
# A crash stops the script with libFuzzer's report and the input in fuzz/artifacts/.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="${CARGO_HOME:-$HOME/.cargo}/bin:$PATH"
seconds="${1:-30}"
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(scenario params kml step)
rustup toolchain list | grep -q '^nightly' || rustup toolchain install nightly --profile minimal
command -v cargo-fuzz > /dev/null || cargo install cargo-fuzz
cd fuzz
for t in "${targets[@]}"; do
  mkdir -p "corpus/$t"
  printf '\n== fuzz %s for %s s\n' "$t" "$seconds"
  # The first directory takes what the run finds; the seeds are only read.
  log="$(mktemp)"
  status=0
  rustup run nightly cargo fuzz run "$t" "corpus/$t" "seeds/$t" -- \
    -max_total_time="$seconds" -rss_limit_mb=2048 -print_final_stats=1 > "$log" 2>&1 || status=$?
  grep -E '^(#[0-9]+ +(INITED|DONE)|Done |stat::number_of_executed_units|stat::peak_rss_mb)' "$log" || true
  if [ "$status" -ne 0 ]; then
    tail -n 40 "$log"
    exit 1
  fi
  rm -f "$log"
  printf 'corpus: %s inputs\n' "$(find "corpus/$t" -type f | wc -l)"
done
