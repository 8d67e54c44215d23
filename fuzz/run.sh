#!/usr/bin/env bash
# Runs every cargo-fuzz target for a bounded time (not part of CI).
#
#   fuzz/run.sh            # 300 s per target
#   fuzz/run.sh 60         # 60 s per target
#
# Needs cargo-fuzz (`cargo install cargo-fuzz`). On a stable toolchain
# RUSTC_BOOTSTRAP=1 lets cargo-fuzz use the unstable flags it needs
# (`-Z sanitizer`, coverage instrumentation); with --sanitizer none it needs no
# sanitizer runtime either. Crashes land in fuzz/artifacts/TARGET/ and the
# corpus grows in fuzz/corpus/TARGET/ (both ignored by git).
set -euo pipefail
cd "$(dirname "$0")"
seconds="${1:-300}"
export RUSTC_BOOTSTRAP=1
for target in line_parser decompose_bytes; do
  echo "== $target for ${seconds}s"
  mkdir -p "corpus/$target"
  cargo fuzz run --sanitizer none "$target" "corpus/$target" -- \
    -max_total_time="$seconds" -max_len=4096 -print_final_stats=1
done
