#!/usr/bin/env bash
# Builds the seeds of the `trajectory` fuzz target into DIR (created if
# missing), from the repository's test data:
#
#   fuzz/seed_trajectory.sh DIR
#
# The c3d.org sample cut to 5 frames (its header edited to match),
# tests/data/arm-at-rest.csv and tests/data/opensim/walk-mm.trc, each behind
# the selector byte the target reads first (0: `.c3d`, 2: no extension;
# 4: `.csv`, 5: no extension, with the CSV's labels; 8: `.trc`). Used by
# fuzz/run.sh and scripts/ci/fuzz.sh.
set -euo pipefail
mkdir -p "$1"
dir="$(cd "$1" && pwd)"
cd "$(dirname "$0")/.."
sample=tests/data/c3d-org-sample03/gait-pig-nz.c3d
csv=tests/data/arm-at-rest.csv
trc=tests/data/opensim/walk-mm.trc
c3d="$(mktemp)"
trap 'rm -f "$c3d"' EXIT
# 37 blocks of header and parameters, then 5 frames of 2440 bytes; the
# last frame (header word 5, bytes 9-10) becomes 304 = 0x0130.
head -c $((18944 + 5 * 2440)) "$sample" > "$c3d"
printf '\x30\x01' | dd of="$c3d" bs=1 seek=8 conv=notrunc status=none
{ printf '\x00'; cat "$c3d"; } > "$dir/seed-c3d"
{ printf '\x02'; cat "$c3d"; } > "$dir/seed-c3d-noext"
{ printf '\x04'; cat "$csv"; } > "$dir/seed-csv"
{ printf '\x05'; cat "$csv"; } > "$dir/seed-csv-noext"
{ printf '\x08'; cat "$trc"; } > "$dir/seed-trc"
