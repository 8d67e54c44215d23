#!/usr/bin/env bash
# Builds the fuzz crate's targets (fuzz/) with the stable toolchain and plain
# cargo, then runs each target once over its seed corpus; any crash, panic
# or failed assertion fails the step. Run from the repository root:
#
#   bash scripts/ci/fuzz.sh
#
# No cargo-fuzz: libfuzzer-sys builds libFuzzer (C++, hence the C++
# compiler below) and links its `main` into each target, so a plain
# `cargo build` gives runnable fuzzers. They lack the coverage
# instrumentation cargo-fuzz adds, which only guides mutation; `-runs=0`
# runs every seed once and mutates nothing, so it is not needed here. To
# fuzz for real, use fuzz/run.sh.
#
# Seeds: fuzz/seeds/TARGET/ (committed, see fuzz/seeds/README.md); the
# trajectory seeds are built from tests/data by fuzz/seed_trajectory.sh.
# Crash inputs are written to target/ci/fuzz/artifacts/TARGET/.
#
# The build shares the workspace's target directory, so the dependencies
# the workspace's debug build already compiled (same versions, same
# features) are reused. Not --locked: fuzz/Cargo.lock is outside the
# workspace and follows its path dependencies' requirements.
set -euo pipefail
cd "$(dirname "$0")/../.."

if ! command -v c++ > /dev/null && ! command -v g++ > /dev/null; then
  if [ "$(id -u)" = 0 ] && command -v apt-get > /dev/null; then
    echo "installing g++ (libfuzzer-sys compiles libFuzzer's C++ sources)"
    apt-get update -qq
    apt-get install -y -qq g++ > /dev/null
  else
    echo "error: no C++ compiler (c++ or g++); libfuzzer-sys needs one to build libFuzzer" >&2
    exit 1
  fi
fi

start=$SECONDS
cargo fmt --manifest-path fuzz/Cargo.toml --check
cargo build -q --manifest-path fuzz/Cargo.toml --bins --target-dir target
echo "fuzz targets built in $((SECONDS - start)) s"

work=target/ci/fuzz
rm -rf "$work"
mkdir -p "$work"
fuzz/seed_trajectory.sh "$work/seeds/trajectory"
for target in line_parser decompose_bytes trajectory; do
  seeds="fuzz/seeds/$target"
  if [ "$target" = trajectory ]; then
    seeds="$work/seeds/trajectory"
  fi
  count=$(find "$seeds" -type f | wc -l)
  if [ "$count" -eq 0 ]; then
    echo "error: no seeds for $target in $seeds" >&2
    exit 1
  fi
  mkdir -p "$work/artifacts/$target"
  echo "== fuzz target $target over its $count seeds"
  # A crash exits non-zero (libFuzzer's deadly-signal or error status);
  # its input is kept under artifacts/.
  if ! "target/debug/$target" -runs=0 -rss_limit_mb=1024 \
    -artifact_prefix="$work/artifacts/$target/" "$seeds" > "$work/$target.log" 2>&1; then
    tail -n 40 "$work/$target.log"
    echo "error: fuzz target $target failed on a seed (input in $work/artifacts/$target/)" >&2
    exit 1
  fi
  # Every seed ran: libFuzzer counts them, and the empty input it tries
  # first, in `#N INITED`.
  runs=$(sed -n 's/^#\([0-9]*\)[[:space:]]*INITED.*/\1/p' "$work/$target.log" | head -n 1)
  if [ -z "$runs" ] || [ "$runs" -lt "$count" ]; then
    tail -n 20 "$work/$target.log"
    echo "error: fuzz target $target ran ${runs:-no} inputs of its $count seeds" >&2
    exit 1
  fi
  grep -E "INITED|^Done" "$work/$target.log"
done
echo "fuzz: every target ran its seeds without a crash ($((SECONDS - start)) s in all)"
