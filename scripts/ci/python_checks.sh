#!/usr/bin/env bash
# The Python package's static and documentation checks, after it is
# installed into a venv (`pip install ./python`) with scripts/requirements.txt:
#
# - `mypy --strict` on the package source (rotseq/ with the native module's
#   stubs), the test suite and the example scripts (python/examples), as a
#   user's script would be checked;
# - every docstring example of the installed package run by pytest's
#   doctest (`--doctest-modules --pyargs rotseq`, from outside the
#   checkout so the installed wheel is what runs);
# - each example script run on the repository's sample trial: trials_*.py
#   (the many-trials examples) on a folder of two copies of it, the
#   others on the file.
#
# Usage (from the repository root): bash scripts/ci/python_checks.sh VENV_PYTHON
# VENV_PYTHON: the python of the venv the package and requirements are in.
set -euo pipefail
cd "$(dirname "$0")/../.."
if [ $# -ne 1 ] || [ ! -x "$1" ]; then
  echo "usage: bash scripts/ci/python_checks.sh VENV_PYTHON (an executable python with rotseq installed)" >&2
  exit 2
fi
py=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
"$py" -c "import rotseq, mypy" || { echo "error: rotseq or mypy is not installed in $py's environment" >&2; exit 1; }

echo "== mypy --strict: the package, its tests, the examples"
(cd python && "$py" -m mypy --strict --no-incremental rotseq tests examples)

echo "== the docstring examples of the installed package (doctest)"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
(cd "$work" && "$py" -m pytest -q -p no:cacheprovider --doctest-modules --pyargs rotseq)

echo "== the example scripts"
shopt -s nullglob
examples=(python/examples/*.py)
[ ${#examples[@]} -gt 0 ] || { echo "error: no example script in python/examples" >&2; exit 1; }
sample=tests/data/c3d-org-sample03/gait-pig-nz.c3d
mkdir "$work/trials"
cp "$sample" "$work/trials/walk1.c3d"
cp "$sample" "$work/trials/walk2.c3d"
for example in "${examples[@]}"; do
  echo "-- $example"
  case "$(basename "$example")" in
    trials_*.py) "$py" "$example" "$work/trials" ;;
    *) "$py" "$example" "$sample" ;;
  esac
done
