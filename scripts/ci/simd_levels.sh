#!/usr/bin/env bash
# Runs the tests that go through the SIMD batch path once per level BELOW
# this machine's own, with ROTSEQ_SIMD capping the batch path (rotseq's
# `batch::simd_level`), so that a machine with AVX-512 also proves the AVX2
# and scalar paths, and an AVX2 + FMA machine the scalar one. The full
# `cargo test --workspace` (run before this) already covers the machine's
# own level.
#
# Usage, from the repo root or anywhere:
#   scripts/ci/simd_levels.sh [--python "COMMAND"]
# --python COMMAND: also run COMMAND (e.g. "target/ci/venv/bin/python -m
# pytest -q python/tests") at each level, with ROTSEQ_SIMD set; the
# installed Python package reads the variable as the Rust crate does.
#
# Per level it runs the Rust tests crate's batch, checked-batch
# (batch_check), compose-batch (batch_compose), certificate
# (certificate_acceptance) and streaming (in batch) tests, and the
# continuity and interop tests (decompose_batch_continuous and
# decompose_batch_of run on the batch path), on the debug build the
# workspace tests use (no new profile). The CLI does not call the batch
# path, so its tests are not rerun. Prints the detected level first, then
# for each level what ran and how long it took.
#
# The level is read from /proc/cpuinfo's flags (avx512f + avx512dq:
# avx512; else avx2 + fma: avx2; else scalar), as `simd_level()` detects it,
# and checked against what the Rust test itself reports: a mismatch fails.
set -euo pipefail
cd "$(dirname "$0")/../.."

python_cmd=""
while [ $# -gt 0 ]; do
  case "$1" in
    --python)
      [ $# -ge 2 ] || { echo "simd_levels.sh: --python needs a command" >&2; exit 2; }
      python_cmd=$2
      shift 2
      ;;
    *)
      echo "simd_levels.sh: unknown argument '$1' (usage: simd_levels.sh [--python COMMAND])" >&2
      exit 2
      ;;
  esac
done

flags=$( (grep -m1 '^flags' /proc/cpuinfo 2>/dev/null || true) | sed 's/^[^:]*://')
has() { [[ " $flags " == *" $1 "* ]]; }
if has avx512f && has avx512dq; then
  detected=avx512
elif has avx2 && has fma; then
  detected=avx2
else
  detected=scalar
fi
echo "simd_levels: detected level (/proc/cpuinfo): $detected"

tests=(--test batch --test batch_check --test batch_compose --test certificate_acceptance
  --test continuity --test interop)

# The Rust detection must agree with the flags read above, else the levels
# below would be the wrong ones.
report=$(env -u ROTSEQ_SIMD cargo test -q -p rotseq-tests --test batch \
  simd_level_is_the_cpu_level_capped_by_rotseq_simd -- --nocapture 2>&1) || {
  echo "$report"
  echo "simd_levels: the level test failed"
  exit 1
}
rust_cpu=$(sed -n 's/^CPU \([A-Za-z0-9]*\),.*/\1/p' <<< "$report" | head -n 1)
case "$rust_cpu" in
  Avx512) rust=avx512 ;;
  Avx2Fma) rust=avx2 ;;
  Scalar) rust=scalar ;;
  *) echo "$report"; echo "simd_levels: no 'CPU ...' line from the level test"; exit 1 ;;
esac
if [ "$rust" != "$detected" ]; then
  echo "simd_levels: rotseq detects $rust but /proc/cpuinfo says $detected"
  exit 1
fi

case "$detected" in
  avx512) below=(avx2 scalar) ;;
  avx2) below=(scalar) ;;
  scalar) below=() ;;
esac
if [ ${#below[@]} -eq 0 ]; then
  echo "simd_levels: the machine's own level is scalar: no level below it, nothing to run"
  exit 0
fi

summary=()
for level in "${below[@]}"; do
  echo "== ROTSEQ_SIMD=$level: cargo test -q -p rotseq-tests ${tests[*]}"
  start=$SECONDS
  ROTSEQ_SIMD=$level cargo test -q -p rotseq-tests "${tests[@]}"
  rust_s=$((SECONDS - start))
  line="ROTSEQ_SIMD=$level: Rust batch tests ${rust_s} s"
  if [ -n "$python_cmd" ]; then
    echo "== ROTSEQ_SIMD=$level: $python_cmd"
    start=$SECONDS
    ROTSEQ_SIMD=$level bash -c "$python_cmd"
    py_s=$((SECONDS - start))
    line="$line, Python tests ${py_s} s"
  fi
  echo "simd_levels: $line"
  summary+=("$line")
done
echo "simd_levels: machine level $detected; ran below it:"
printf '  %s\n' "${summary[@]}"
