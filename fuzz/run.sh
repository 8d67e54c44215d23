#!/usr/bin/env bash
# Runs every cargo-fuzz target for a bounded time (not part of CI).
#
#   fuzz/run.sh                    # 300 s per target
#   fuzz/run.sh 60                 # 60 s per target
#   fuzz/run.sh 600 trajectory     # one target
#
# Needs cargo-fuzz (`cargo install cargo-fuzz`). On a stable toolchain
# RUSTC_BOOTSTRAP=1 lets cargo-fuzz use the unstable flags it needs
# (`-Z sanitizer`, coverage instrumentation); with --sanitizer none it needs no
# sanitizer runtime either. Crashes land in fuzz/artifacts/TARGET/ and the
# corpus grows in fuzz/corpus/TARGET/ (both ignored by git).
#
# Each target starts from the committed seeds in fuzz/seeds/TARGET/ (read,
# never written) and its corpus. `trajectory` (the C3D and CSV readers) is
# seeded by fuzz/seed_trajectory.sh from tests/data; it runs with
# -malloc_limit_mb=64, so any allocation sized from a lying header is a crash.
set -euo pipefail
cd "$(dirname "$0")"
seconds="${1:-300}"
targets="${2:-line_parser decompose_bytes trajectory}"
export RUSTC_BOOTSTRAP=1
for target in $targets; do
  echo "== $target for ${seconds}s"
  mkdir -p "corpus/$target"
  max_len=4096
  extra=()
  if [ "$target" = trajectory ]; then
    ./seed_trajectory.sh corpus/trajectory
    max_len=65536
    extra=(-malloc_limit_mb=64 -rss_limit_mb=1024)
  fi
  seeds=()
  if [ -d "seeds/$target" ]; then
    seeds=("seeds/$target")
  fi
  cargo fuzz run --sanitizer none "$target" "corpus/$target" "${seeds[@]}" -- \
    -max_total_time="$seconds" -max_len="$max_len" -print_final_stats=1 "${extra[@]}"
done
