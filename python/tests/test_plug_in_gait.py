"""rotseq.plug_in_gait against `rotseq joint-angles FILE --model
plug-in-gait`: the same outputs, in the same order, with every frame's
x, y, z equal to the CLI's CSV cells exactly (NaN where a cell is
empty), from a file path and from a trial already read, in degrees and
radians, with and without continuity."""

from __future__ import annotations

import os
import subprocess
from pathlib import Path
from typing import Dict, List, Tuple

import numpy as np
import pytest
from numpy.typing import NDArray

import rotseq

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT / "tests" / "data"
FILES = [
    DATA / "pycgm-full-body" / "static-59993.c3d",
    DATA / "pycgm-full-body" / "static-trial.c3d",
    # Lower body only: the upper-body outputs are left out.
    DATA / "c3d-org-sample03" / "gait-pig-nz.c3d",
]
OUTPUTS = 26


def cli() -> str:
    """The CLI binary: $ROTSEQ_CLI, else the debug build. Missing is a
    failure: the comparison with it is the point of this file."""
    exe = os.environ.get("ROTSEQ_CLI", str(ROOT / "target" / "debug" / "rotseq"))
    if not Path(exe).is_file():
        pytest.fail(f"no CLI binary at {exe}: build it with `cargo build -p rotseq-cli` or set ROTSEQ_CLI")
    return exe


def cli_model(path: Path, degrees: bool, continuous: bool) -> Tuple[List[str], List[List[str]], List[str]]:
    """The CLI's CSV for the model: (header, rows of cells, outputs named
    as left out on stderr)."""
    args = [cli(), "joint-angles", str(path), "--model", "plug-in-gait"]
    args += ["--degrees"] * degrees + ["--continuous"] * continuous
    out = subprocess.run(args, capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    lines = out.stdout.splitlines()
    left_out = [line.split(" left out: ")[0] for line in out.stderr.splitlines() if " left out: " in line]
    return lines[0].split(","), [line.split(",") for line in lines[1:]], left_out


def cell(c: str) -> float:
    return float(c) if c != "" else np.nan


def check(got: Dict[str, NDArray[np.float64]], path: Path, degrees: bool, continuous: bool) -> None:
    header, rows, left_out = cli_model(path, degrees, continuous)
    assert header[:2] == ["frame", "time"]
    names = [h[: -len("_x")] for h in header[2::3]]
    assert header[2:] == [f"{n}_{a}" for n in names for a in "xyz"]
    # The same outputs in the same order; the others named as left out.
    assert list(got) == names
    assert len(names) + len(left_out) == OUTPUTS and not set(names) & set(left_out)
    cells = np.array([[cell(c) for c in r[2:]] for r in rows])
    assert cells.shape == (len(rows), 3 * len(names))
    for k, name in enumerate(names):
        a = got[name]
        assert a.dtype == np.float64 and a.shape == (len(rows), 3), name
        # Exact: the CSV holds shortest round-trip digits of the same f64.
        assert np.array_equal(a, cells[:, 3 * k : 3 * k + 3], equal_nan=True), name
        # Not vacuous: each output has numbers in most frames.
        assert np.isfinite(a).all(axis=1).sum() > len(rows) // 2, name


@pytest.mark.parametrize("path", FILES, ids=lambda p: p.name)
@pytest.mark.parametrize("degrees,continuous", [(True, False), (False, True), (True, True)])
def test_equal_to_the_cli_from_a_path(path: Path, degrees: bool, continuous: bool) -> None:
    check(rotseq.plug_in_gait(path, degrees=degrees, continuous=continuous), path, degrees, continuous)


@pytest.mark.parametrize("path", FILES, ids=lambda p: p.name)
def test_equal_to_the_cli_from_a_trial(path: Path) -> None:
    trial = rotseq.read_trial(path)
    check(rotseq.plug_in_gait(trial), path, True, False)
    # A trial given as a str path is the same as a Path.
    assert list(rotseq.plug_in_gait(str(path), degrees=False)) == list(rotseq.plug_in_gait(trial, degrees=False))


def test_full_body_files_have_every_output() -> None:
    for path in FILES[:2]:
        assert len(rotseq.plug_in_gait(path)) == OUTPUTS, path.name


def test_missing_markers_are_nan_rows() -> None:
    # A trial with one bone marker missing in two frames: those rows of
    # the outputs that need it are NaN, the other outputs unchanged.
    trial = rotseq.read_trial(FILES[0])
    full = rotseq.plug_in_gait(trial)
    points = trial.points.copy()
    points[[1, 3], trial.labels.index("RFEO")] = np.nan
    cut = rotseq.plug_in_gait(rotseq.Trial(trial.labels, points, trial.frame, trial.time, trial.rate))
    for name, a in cut.items():
        if name in ("RHipAngles", "RKneeAngles"):
            assert np.isnan(a[[1, 3]]).all(), name
            keep = np.setdiff1d(np.arange(len(a)), [1, 3])
            assert np.array_equal(a[keep], full[name][keep], equal_nan=True), name
        else:
            assert np.array_equal(a, full[name], equal_nan=True), name


def test_errors() -> None:
    with pytest.raises(FileNotFoundError):
        rotseq.plug_in_gait(DATA / "no-such.c3d")
