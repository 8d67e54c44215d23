#!/usr/bin/env bash
# rotseq's OpenSim files against OpenSim's own Python package (pip `opensim`,
# 4.6: a 72 MB manylinux wheel for CPython 3.11 on x86-64, with numpy its
# only dependency): a TRC written by opensim.TRCFileAdapter from the c3d.org
# sample's markers reads back as those markers and gives `rotseq
# joint-angles` the C3D's angles; opensim.TimeSeriesTable (and Storage) read
# the MOT and STO files rotseq_mocap::opensim::write_table writes with the
# right columns, values and inDegrees. See scripts/ci/check_opensim.py.
#
# Run from the repository root: bash scripts/ci/opensim.sh
# Installs opensim into its own venv, target/ci/venv-opensim (27-41 s with
# the download, no pip cache); the check itself takes 6-8 s. A failed
# install is an error (the check cannot run), never a skip.
set -euo pipefail
cd "$(dirname "$0")/../.."
mkdir -p target/ci

cargo build -q -p rotseq-cli
cargo build -q -p rotseq-mocap --example opensim_io

start=$SECONDS
python3 -m venv target/ci/venv-opensim
log=target/ci/pip-opensim.log
if ! target/ci/venv-opensim/bin/python -m pip install --disable-pip-version-check \
    opensim==4.6 numpy==2.4.6 > "$log" 2>&1; then
  echo "error: pip install opensim==4.6 failed (the wheel is for CPython 3.11, manylinux_2_27 x86-64; this is $(python3 -c 'import platform; print(platform.python_version(), platform.machine())')):"
  tail -n 20 "$log"
  exit 1
fi
echo "opensim installed in $((SECONDS - start)) s"

target/ci/venv-opensim/bin/python scripts/ci/check_opensim.py \
  target/debug/rotseq target/debug/examples/opensim_io target/ci/opensim
