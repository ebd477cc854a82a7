#!/usr/bin/env bash
# Every check, in the order CI runs them: set-up, fmt, clippy (native and wasm32), cargo test,
# wasm-pack test in headless Chromium, tsc, the build, and the Playwright end-to-end tests.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"
bash scripts/setup.sh
step() { printf '\n== %s\n' "$*"; }
step "cargo fmt --check"; cargo fmt --all -- --check
step "cargo clippy (native)"; cargo clippy --all-targets -- -D warnings
step "cargo clippy (wasm32)"; cargo clippy --target wasm32-unknown-unknown --lib -- -D warnings
step "cargo test"; cargo test
if [ -d www ]; then
  step "wasm-pack test --headless --chrome"; wasm-pack test --headless --chrome --chromedriver "$(command -v chromedriver)"
  step "build"; bash scripts/build.sh
  step "tsc --noEmit"; npx tsc --noEmit -p www
  step "playwright"; npx playwright test --config www/playwright.config.ts
fi
