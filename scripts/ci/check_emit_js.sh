#!/usr/bin/env bash
# The ES module `rotseq emit js` against the emitted NumPy module, and its
# TypeScript declarations (`rotseq emit js --types`) against an example.
#
#   bash scripts/ci/check_emit_js.sh [path/to/rotseq] [path/to/python]
#
# Run from the repository root (the defaults are target/debug/rotseq and
# target/ci/venv/bin/python, the venv .ci/run makes from
# scripts/requirements.txt, with NumPy). Steps, each failing the run:
# 1. rotseq emit js --checked (and --types) into target/ci/emit_js/;
# 2. scripts/emit_js/make_cases.py writes the cases and the NumPy module's
#    answers (rotseq emit numpy --checked) for all 48 forms;
# 3. node --test scripts/emit_js/ compares the module with them
#    (emit.test.mjs: 1e-12, the lock and singular flags, the NaN rule,
#    the checked variant) and prints the largest differences per set;
# 4. npm ci in scripts/emit_js (typescript pinned by its package-lock.json)
#    and tsc --noEmit --strict on scripts/emit_js/example.mts against the
#    declarations.
# Needs node 20+ and npm (on CI's machines), and the npm registry for npm ci.
set -euo pipefail
cd "$(dirname "$0")/../.."
rotseq=${1:-target/debug/rotseq}
python=${2:-target/ci/venv/bin/python}
out=target/ci/emit_js
rm -rf "$out"
mkdir -p "$out"
command -v node > /dev/null || { echo "error: node is not installed: the JavaScript check cannot run"; exit 1; }
"$rotseq" emit js --checked --out "$out/rotseq.mjs"
# The declarations of ./rotseq.mjs are ./rotseq.d.mts for TypeScript.
"$rotseq" emit js --checked --types --out "$out/rotseq.d.mts"
"$python" scripts/emit_js/make_cases.py "$rotseq" "$out"
ROTSEQ_JS_DIR="$out" node --test scripts/emit_js/
npm ci --prefix scripts/emit_js --no-audit --no-fund > "$out/npm.log" 2>&1 ||
  { echo "error: npm ci in scripts/emit_js failed:"; tail -n 20 "$out/npm.log"; exit 1; }
cp scripts/emit_js/example.mts "$out/"
scripts/emit_js/node_modules/.bin/tsc --noEmit --strict --target es2022 \
  --module nodenext --moduleResolution nodenext "$out/example.mts"
echo "tsc --noEmit --strict: example.mts type-checks against the declarations, every @ts-expect-error refused"
