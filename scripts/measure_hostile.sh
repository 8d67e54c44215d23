#!/usr/bin/env bash
# Peak memory (maximum resident set) and wall time of the release
# `rotseq joint-angles` on the hostile files of cli/tests/hostile.rs, as the markdown
# table of docs/BAD_INPUT.md ("Measured").
#
#   scripts/measure_hostile.sh [DIR]
#
# The files are written to DIR (default: a new temporary directory) by the
# ignored test `write_bomb_files` of cli/tests/hostile.rs (each bomb an
# edit of the c3d.org sample; the 1M-frame CSV is about 70 MB).
set -uo pipefail
cd "$(dirname "$0")/.."
dir="${1:-$(mktemp -d)}"
export CARGO_TARGET_DIR="${CARGO_TARGET_DIR:-$PWD/target}"
cargo build --release -q -p rotseq-cli || exit 1
ROTSEQ_BOMB_DIR="$dir" cargo test -q -p rotseq-cli --test hostile write_bomb_files -- --ignored >/dev/null || exit 1
bin="$CARGO_TARGET_DIR/release/rotseq"
hip=(--preset hip --proximal SACR,RASI,LASI --proximal-axes z,x --distal RFEO,RFEA,RFEL,RFEP)
seg=(--sequence ZXY --proximal RPSO,RPSX,RPSY,RPSZ --distal DO,DX,DY,DZ)
echo "| file | exit | peak RSS | wall time | stderr (cut at 110 characters) |"
echo "|---|---|---|---|---|"
measure() {
  local label="$1"
  shift
  /usr/bin/time -v -o "$dir/time.txt" "$bin" joint-angles "$@" >"$dir/out.csv" 2>"$dir/err.txt"
  local rc=$?
  local rss wall msg
  rss=$(sed -n 's/.*Maximum resident set size (kbytes): //p' "$dir/time.txt")
  wall=$(sed -n 's/.*Elapsed (wall clock) time (h:mm:ss or m:ss): //p' "$dir/time.txt")
  msg=$(head -c 110 "$dir/err.txt" | head -1 | sed "s|$dir/||g; s/|/\\\\|/g")
  echo "| $label | $rc | $((rss / 1024)) MiB ($rss KiB) | $wall | \`$msg\` |"
}
measure "the sample itself (valid)" "$dir/sample.c3d" "${hip[@]}"
measure "points 65535, frames 1-65535 (header edit)" "$dir/points-65535-frames-65535.c3d" "${hip[@]}"
measure "analog samples per channel 65535" "$dir/analog-per-channel-65535.c3d" "${hip[@]}"
measure "1500 points x 65535 frames" "$dir/points-1500-frames-65535.c3d" "${hip[@]}"
measure "ANALOG:USED 32767" "$dir/analog-used-32767.c3d" "${hip[@]}"
measure "ANALOG:USED -1" "$dir/analog-used-minus-1.c3d" "${hip[@]}"
measure "CSV header of 100 000 \`*_x\` columns" "$dir/header-100k-x.csv" "${seg[@]}"
measure "CSV of 1 000 frames (valid)" "$dir/frames-1k.csv" "${seg[@]}"
measure "CSV of 1 000 000 frames (valid, $(($(stat -c %s "$dir/frames-1M.csv") / 1048576)) MiB)" "$dir/frames-1M.csv" "${seg[@]}"
out_mib=$(($(stat -c %s "$dir/out.csv") / 1048576))
measure "\`/dev/zero\` as FILE" /dev/zero "${seg[@]}"
echo
echo "The 1M-frame run wrote $out_mib MiB of CSV (to a file, through stdout)."
