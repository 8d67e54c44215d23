#!/usr/bin/env bash
# The explorer page (explorer/): installs Debian's chromium if missing (as
# root: apt-get), `npm --prefix explorer ci` (three.js, KaTeX, esbuild and
# puppeteer-core pinned by explorer/package-lock.json; no browser download),
# builds explorer/dist/ and runs the browser test (explorer/test/, node's
# test runner driving headless Chromium through window.explorer). Each step
# is timed; any failure fails the run.
#
#   bash scripts/ci/explorer.sh [path/to/rotseq]
#
# Run from the repository root. With a rotseq binary given (CI passes
# target/debug/rotseq) the build uses it as $ROTSEQ_BIN; without, the build
# runs `cargo build --release -p rotseq-cli`. The screenshot goes to
# target/ci/explorer.png (EXPLORER_SCREENSHOT=docs/explorer.png renews the
# README's).
set -euo pipefail
cd "$(dirname "$0")/../.."

step() {  # step NAME COMMAND...: runs COMMAND, prints its time
  local name=$1 t0 t1
  shift
  t0=$(date +%s%N)
  "$@"
  t1=$(date +%s%N)
  local ms=$(((t1 - t0) / 1000000))
  printf '%s: %d.%01d s\n' "$name" $((ms / 1000)) $((ms % 1000 / 100))
}

command -v node > /dev/null || { echo "error: node is not installed: the explorer cannot be built"; exit 1; }
command -v npm > /dev/null || { echo "error: npm is not installed: the explorer cannot be built"; exit 1; }

install_chromium() {
  if [ "$(id -u)" != 0 ]; then
    echo "error: chromium is missing and installing it needs root: apt-get install -y chromium"
    exit 1
  fi
  DEBIAN_FRONTEND=noninteractive apt-get update -q > target/ci/explorer-apt.log 2>&1 &&
    DEBIAN_FRONTEND=noninteractive apt-get install -y -q chromium >> target/ci/explorer-apt.log 2>&1 ||
    { echo "error: apt-get install chromium failed:"; tail -n 20 target/ci/explorer-apt.log; exit 1; }
}
mkdir -p target/ci
export CHROMIUM=${CHROMIUM:-/usr/bin/chromium}
if [ ! -x "$CHROMIUM" ]; then
  step "apt-get install chromium" install_chromium
fi
[ -x "$CHROMIUM" ] || { echo "error: $CHROMIUM is not there after installing chromium"; exit 1; }
"$CHROMIUM" --version

if [ $# -ge 1 ]; then
  [ -x "$1" ] || { echo "error: $1 is not an executable rotseq"; exit 1; }
  ROTSEQ_BIN=$(realpath "$1")
  export ROTSEQ_BIN
fi

step "npm ci" npm --prefix explorer ci --no-audit --no-fund
step "build" npm --prefix explorer run build
step "browser test" node --test explorer/test/
echo "explorer: built into explorer/dist/, browser test passed; screenshot ${EXPLORER_SCREENSHOT:-target/ci/explorer.png}"
