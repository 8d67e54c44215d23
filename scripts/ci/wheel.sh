#!/usr/bin/env bash
# The Python package as users install it: one abi3 wheel, built once, that
# installs and passes python/tests in a fresh venv with no Rust on PATH.
#
#   bash scripts/ci/wheel.sh [--test-only] [CLI]
#
# CLI is the debug `rotseq` binary the continuity tests compare with
# (default: $ROTSEQ_CLI, else target/debug/rotseq; it must exist). Run from
# anywhere; paths are relative to the repo root.
#
# 1. Refuses a build whose code generation is tied to the build machine: no
#    `-C target-cpu` or `-C target-feature` in RUSTFLAGS (any of cargo's
#    variables) or in any .cargo/config(.toml) cargo would read. The batch
#    path picks AVX-512, AVX2+FMA or scalar at run time
#    (is_x86_feature_detected!), so the wheel runs on any x86_64.
# 2. Installs scripts/ci/requirements-wheel.txt (maturin, ziglang,
#    auditwheel, pinned) into target/ci/venv-wheel-build and builds the wheel
#    once, `maturin build --release --zig` in python/, into target/ci/wheel/.
#    python/pyproject.toml's [tool.maturin] compatibility names the tag,
#    manylinux_2_28; --zig links against that glibc's symbol versions, which
#    a host with a newer glibc cannot do by itself.
# 3. Fails unless `auditwheel show` finds the wheel consistent with a
#    manylinux tag of glibc 2.28 or older, the filename claims no newer glibc
#    than that, and the wheel is abi3 (cp39-abi3).
# 4. Creates a fresh venv target/ci/venv-wheel, installs the wheel and
#    numpy, scipy, pytest at scripts/requirements.txt's pins (binary wheels
#    only, so nothing is compiled), with a PATH that has no cargo or rustc
#    (checked), and runs `python -m pytest -q python/tests` from an empty
#    directory, after checking that `import rotseq` there is the installed
#    copy in the venv's site-packages, never python/rotseq of the tree, and
#    that rotseq.simd_level() is the highest level this CPU has (or, with
#    ROTSEQ_SIMD=avx512|avx2|scalar, the lower of that and the CPU's).
#
# --test-only: step 4's checks and pytest again on the existing
# target/ci/venv-wheel, without building or installing; e.g. at a capped
# SIMD level: ROTSEQ_SIMD=avx2 bash scripts/ci/wheel.sh --test-only.
# --no-pytest: everything but pytest (.ci/run runs python/tests itself, in
# target/ci/wheel-cwd with the PATH left in target/ci/wheel-norust-path).
# Prints the build and test times in seconds.
set -euo pipefail
cd "$(dirname "$0")/../.."
ROOT=$PWD

test_only=false
pytest=true
while [ $# -gt 0 ]; do
  case $1 in
    --test-only) test_only=true; shift ;;
    # .ci/run runs pytest itself (so that CI's own script shows it): the
    # checks run, pytest not, and the no-Rust PATH is left in
    # target/ci/wheel-norust-path for it.
    --no-pytest) pytest=false; shift ;;
    *) break ;;
  esac
done
cli=${1:-${ROTSEQ_CLI:-$ROOT/target/debug/rotseq}}
if [ ! -x "$cli" ]; then
  echo "error: the rotseq CLI $cli does not exist (build it with cargo build -p rotseq-cli)" >&2
  exit 1
fi
cli=$(realpath "$cli")

py=${PYTHON:-python3}
out=$ROOT/target/ci
build_venv=$out/venv-wheel-build
test_venv=$out/venv-wheel
wheels=$out/wheel
cwd=$out/wheel-cwd
pip_q=(--quiet --disable-pip-version-check)
mkdir -p "$out"

if ! $test_only; then
  echo "== wheel: no -C target-cpu or target-feature in RUSTFLAGS or .cargo/config"
  bad=0
  while IFS='=' read -r name value; do
    if printf '%s' "$value" | grep -Eq 'target-cpu|target-feature'; then
      echo "error: $name sets $value: the wheel must not depend on the build machine's CPU" >&2
      bad=1
    fi
  done < <(env | grep -E '^(RUSTFLAGS|CARGO_ENCODED_RUSTFLAGS|CARGO_BUILD_RUSTFLAGS|CARGO_TARGET_[A-Z0-9_]+_RUSTFLAGS)=' || true)
  # Cargo reads .cargo/config(.toml) in the build directory and every
  # ancestor, and in CARGO_HOME.
  configs=("${CARGO_HOME:-$HOME/.cargo}"/config "${CARGO_HOME:-$HOME/.cargo}"/config.toml)
  d=$ROOT/python
  while :; do
    configs+=("$d/.cargo/config" "$d/.cargo/config.toml")
    [ "$d" = / ] && break
    d=$(dirname "$d")
  done
  for f in "${configs[@]}"; do
    if [ -f "$f" ] && grep -Eq 'target-cpu|target-feature|target_cpu|target_feature' "$f"; then
      echo "error: $f sets target-cpu or target-feature: the wheel must not depend on the build machine's CPU" >&2
      bad=1
    fi
  done
  [ "$bad" = 0 ]

  echo "== wheel: maturin build --release --zig (python/)"
  [ -x "$build_venv/bin/python" ] || "$py" -m venv "$build_venv"
  "$build_venv/bin/python" -m pip install "${pip_q[@]}" -r scripts/ci/requirements-wheel.txt
  rm -rf "$wheels"
  t0=$SECONDS
  # maturin finds zig as `python -m ziglang` of the first python on PATH.
  (cd python && PATH="$build_venv/bin:$PATH" maturin build --release --zig --locked --out "$wheels")
  build_s=$((SECONDS - t0))

  shopt -s nullglob
  found=("$wheels"/*.whl)
  shopt -u nullglob
  if [ "${#found[@]}" != 1 ]; then
    echo "error: expected one wheel in $wheels, found ${#found[@]}" >&2
    exit 1
  fi
  wheel=${found[0]}

  echo "== wheel: auditwheel show $(basename "$wheel")"
  "$build_venv/bin/auditwheel" show "$wheel" | tee "$out/auditwheel-show.txt"
  # The tag auditwheel derives from the symbols, the tags the filename
  # claims, and the abi3 tag, each checked.
  "$build_venv/bin/python" - "$wheel" "$out/auditwheel-show.txt" <<'EOF'
import re
import sys
from packaging.utils import parse_wheel_filename

wheel, show = sys.argv[1], open(sys.argv[2]).read()
LEGACY = {"manylinux1": 5, "manylinux2010": 12, "manylinux2014": 17}
LIMIT = 28


def glibc_minor(platform):
    """The glibc 2.N a manylinux platform tag requires, None otherwise."""
    m = re.fullmatch(r"manylinux_2_(\d+)_x86_64", platform)
    if m:
        return int(m.group(1))
    m = re.fullmatch(r"(manylinux1|manylinux2010|manylinux2014)_x86_64", platform)
    return LEGACY[m.group(1)] if m else None


errors = []
_, _, _, tags = parse_wheel_filename(wheel.rsplit("/", 1)[-1])
claimed = []
for tag in tags:
    if (tag.interpreter, tag.abi) != ("cp39", "abi3"):
        errors.append(f"tag {tag} is not cp39-abi3")
    minor = glibc_minor(tag.platform)
    if minor is None:
        errors.append(f"platform {tag.platform} is not a manylinux x86_64 tag")
    elif minor > LIMIT:
        errors.append(f"platform {tag.platform} needs glibc 2.{minor} > 2.{LIMIT}")
    else:
        claimed.append(minor)
m = re.search(r'consistent\s+with\s+the\s+following\s+platform\s+tag:\s+"([^"]+)"', show)
if not m:
    errors.append("auditwheel show names no platform tag")
else:
    needed = glibc_minor(m.group(1))
    if needed is None:
        errors.append(f"auditwheel: {m.group(1)} is not a manylinux x86_64 tag")
    elif needed > LIMIT:
        errors.append(f"auditwheel: the symbols need {m.group(1)}, newer than glibc 2.{LIMIT}")
    elif claimed and needed > min(claimed):
        errors.append(f"auditwheel: the symbols need {m.group(1)}, the filename claims glibc 2.{min(claimed)}")
for e in errors:
    print(f"error: {wheel}: {e}", file=sys.stderr)
if errors:
    sys.exit(1)
print(f"wheel tags: {', '.join(map(str, sorted(tags, key=str)))}; auditwheel: {m.group(1)}")
EOF

  echo "== wheel: a fresh venv without Rust, the wheel and the test dependencies"
  rm -rf "$test_venv"
  "$py" -m venv "$test_venv"
fi

[ -x "$test_venv/bin/python" ] || { echo "error: $test_venv does not exist: run without --test-only first" >&2; exit 1; }

# PATH without cargo or rustc: the venv's bin first, then every entry that
# is neither cargo's bin directory nor named after cargo, rustc or rustup.
norust=$test_venv/bin
IFS=: read -r -a entries <<< "$PATH"
for e in "${entries[@]}"; do
  case $e in
    "" | *cargo* | *rustc* | *rustup* | "$HOME/.cargo/bin") ;;
    *) norust=$norust:$e ;;
  esac
done
norust_env=(env -u CARGO_HOME -u RUSTUP_HOME -u CARGO -u RUSTC PATH="$norust")
for tool in cargo rustc; do
  if "${norust_env[@]}" bash -c "command -v $tool" > /dev/null; then
    echo "error: $tool is still on the test PATH ($("${norust_env[@]}" bash -c "command -v $tool")): the wheel must be tested without Rust" >&2
    exit 1
  fi
done
echo "no cargo or rustc on the test PATH"

if ! $test_only; then
  # --only-binary: pip must not build anything (maturin's sdist build would
  # fetch a Rust toolchain when cargo is missing).
  "${norust_env[@]}" "$test_venv/bin/python" -m pip install "${pip_q[@]}" --only-binary :all: \
    -c scripts/requirements.txt -c scripts/ci/constraints-python-tests.txt \
    "$wheel" numpy scipy pytest pandas "dask[distributed]"
fi

# An empty directory as the working directory, so that `import rotseq` can
# only be the installed package.
rm -rf "$cwd"
mkdir -p "$cwd"
expect=scalar
if grep -qw avx512f /proc/cpuinfo && grep -qw avx512dq /proc/cpuinfo; then
  expect=avx512
elif grep -qw avx2 /proc/cpuinfo && grep -qw fma /proc/cpuinfo; then
  expect=avx2-fma
fi
(cd "$cwd" && "${norust_env[@]}" "$test_venv/bin/python" - "$expect" <<'EOF'
import os
import sys
import sysconfig

import rotseq

site = os.path.realpath(sysconfig.get_paths()["platlib"])
where = os.path.realpath(rotseq.__file__)
if not where.startswith(site + os.sep):
    sys.exit(f"error: import rotseq found {where}, not the installed wheel in {site}")
# The level the batch path must run: the CPU's highest, or the one
# ROTSEQ_SIMD asks for if the CPU has it.
RANK = ["scalar", "avx2-fma", "avx512"]
level, expect = rotseq.simd_level(), sys.argv[1]
asked = os.environ.get("ROTSEQ_SIMD")
cap = {"scalar": "scalar", "avx2": "avx2-fma", "avx2-fma": "avx2-fma", "avx512": "avx512"}.get(asked)
if cap is not None:
    expect = RANK[min(RANK.index(cap), RANK.index(expect))]
if (asked is None or cap is not None) and level != expect:
    sys.exit(f"error: rotseq.simd_level() is {level}, expected {expect} (CPU {sys.argv[1]}, ROTSEQ_SIMD={asked})")
print(f"rotseq from {where}; simd_level {level}" + (f" (ROTSEQ_SIMD={asked})" if asked else ""))
EOF
)

if ! $pytest; then
  printf '%s\n' "$norust" > "$out/wheel-norust-path"
  echo "wheel: built and installed (pytest left to the caller; python: $test_venv/bin/python, cwd: $cwd)"
  exit 0
fi

echo "== wheel: python -m pytest -q python/tests against the installed wheel"
t0=$SECONDS
(cd "$cwd" && ROTSEQ_CLI="$cli" "${norust_env[@]}" "$test_venv/bin/python" -m pytest -q -p no:cacheprovider "$ROOT/python/tests")
test_s=$((SECONDS - t0))

if $test_only; then
  echo "wheel tests: ${test_s} s (python: $test_venv/bin/python)"
else
  echo "wheel: build ${build_s} s, tests ${test_s} s (wheel: $wheel; python: $test_venv/bin/python)"
fi
