#!/usr/bin/env bash
# Runs the browser tests of `ecg serve` against the build in $1; exit 77 (skipped) when
# node, the npm packages (`npm ci` here) or Debian's chromium are missing.
set -euo pipefail
cd "$(dirname "$0")"
for need in node /usr/bin/chromium; do
  if ! command -v "$need" >/dev/null; then echo "serve_browser: $need not installed: skipped"; exit 77; fi
done
if [ ! -d node_modules/playwright-core ]; then
  echo "serve_browser: run 'npm ci' in tests/browser first: skipped"; exit 77
fi
ECG_BUILD_DIR=$1 exec node --test --test-concurrency=1 workbench.test.mjs
