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
# `trajectory` (the C3D and CSV readers) is seeded with the c3d.org sample
# cut to 5 frames (its header edited to match) and tests/data/arm-at-rest.csv,
# each behind the selector byte the target reads first; it runs with
# -malloc_limit_mb=64, so any allocation sized from a lying header is a crash.
set -euo pipefail
cd "$(dirname "$0")"
seconds="${1:-300}"
targets="${2:-line_parser decompose_bytes trajectory}"
export RUSTC_BOOTSTRAP=1
seed_trajectory() {
  local dir=corpus/trajectory sample=../tests/data/c3d-org-sample03/gait-pig-nz.c3d
  local c3d
  c3d="$(mktemp)"
  # 37 blocks of header and parameters, then 5 frames of 2440 bytes; the
  # last frame (header word 5, bytes 9-10) becomes 304 = 0x0130.
  head -c $((18944 + 5 * 2440)) "$sample" > "$c3d"
  printf '\x30\x01' | dd of="$c3d" bs=1 seek=8 conv=notrunc status=none
  { printf '\x00'; cat "$c3d"; } > "$dir/seed-c3d"
  { printf '\x02'; cat "$c3d"; } > "$dir/seed-c3d-noext"
  { printf '\x04'; cat ../tests/data/arm-at-rest.csv; } > "$dir/seed-csv"
  { printf '\x05'; cat ../tests/data/arm-at-rest.csv; } > "$dir/seed-csv-noext"
  rm -f "$c3d"
}
for target in $targets; do
  echo "== $target for ${seconds}s"
  mkdir -p "corpus/$target"
  max_len=4096
  extra=()
  if [ "$target" = trajectory ]; then
    seed_trajectory
    max_len=65536
    extra=(-malloc_limit_mb=64 -rss_limit_mb=1024)
  fi
  cargo fuzz run --sanitizer none "$target" "corpus/$target" -- \
    -max_total_time="$seconds" -max_len="$max_len" -print_final_stats=1 "${extra[@]}"
done
