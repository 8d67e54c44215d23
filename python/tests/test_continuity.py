"""continuous=True: continuity along the first axis (docs/CONVENTIONS.md
"Continuity over a trial"), against the input angles of smooth paths and
against the Rust stream of the CLI (`rotseq decompose --continuous`)."""

from __future__ import annotations

from typing import Any, List, Tuple

from numpy.typing import ArrayLike, NDArray

from rotseq import FormName, SequenceName


import subprocess

import numpy as np
import pytest

import rotseq
from conftest import cli, scipy_compose

def path_through_pi(n: int = 60) -> NDArray[np.float64]:
    """a1 from 2.9 to 3.49 (past +pi), a2 and a3 moving a little."""
    t = np.linspace(0.0, 1.0, n)
    return np.stack([2.9 + 0.59 * t, 0.2 + 0.1 * t, -0.3 + 0.2 * t], axis=-1)


def test_through_pi_follows_the_path_canonical_wraps() -> None:
    a = path_through_pi()
    m = scipy_compose("ZXY", "frame-intrinsic", a)
    canonical = rotseq.decompose(m, "ZXY").angles
    assert canonical[:, 0].min() < -2.9, "canonically a1 wraps to -pi"
    c = rotseq.decompose(m, "ZXY", continuous=True)
    assert np.abs(c.angles - a).max() < 1e-12
    assert not c.locked.any()
    # Only 2 pi shifts: the same rotation, the same distance.
    assert np.abs(rotseq.compose(c.angles, "ZXY") - m).max() < 1e-14
    d = rotseq.decompose(m, "ZXY")
    assert np.array_equal(c.singularity_distance, d.singularity_distance)


def test_cardan_middle_angle_past_its_limit() -> None:
    # a2 from 1.3 to 1.85 rad: past pi/2; canonically a2 folds back and
    # a1, a3 jump by pi.
    n = 56
    a = np.stack([np.full(n, 0.4), np.linspace(1.3, 1.85, n), np.full(n, -0.7)], axis=-1)
    m = scipy_compose("XYZ", "vector-extrinsic", a)
    canonical = rotseq.decompose(m, "XYZ", "vector-extrinsic").angles
    assert canonical[:, 1].max() <= np.pi / 2
    c = rotseq.decompose(m, "XYZ", "vector-extrinsic", continuous=True)
    assert np.abs(c.angles - a).max() < 1e-9
    assert c.angles[:, 1].max() > 1.84


def test_degrees_and_float32() -> None:
    a = path_through_pi()
    m = scipy_compose("ZXY", "frame-intrinsic", a)
    cd = rotseq.decompose(m, "ZXY", degrees=True, continuous=True)
    assert np.abs(cd.angles - np.rad2deg(a)).max() < 1e-10
    c32 = rotseq.decompose(m.astype(np.float32), "ZXY", continuous=True)
    assert c32.angles.dtype == np.float32
    assert np.abs(c32.angles - a).max() < 1e-5


def test_each_trailing_index_is_its_own_stream() -> None:
    # (N, 2) matrices: stream 0 passes +pi in a1, stream 1 passes -pi in
    # a3; each must equal its own continuous decomposition and its path.
    n = 40
    a0 = path_through_pi(n)
    a1 = np.stack([np.full(n, 0.1), np.full(n, 0.5), np.linspace(-2.9, -3.5, n)], axis=-1)
    a = np.stack([a0, a1], axis=1)  # (N, 2, 3)
    m = scipy_compose("YXZ", "frame-intrinsic", a)
    c = rotseq.decompose(m, "YXZ", continuous=True)
    assert c.angles.shape == (n, 2, 3) and c.locked.shape == (n, 2)
    assert np.abs(c.angles - a).max() < 1e-12
    for j in range(2):
        alone = rotseq.decompose(np.ascontiguousarray(m[:, j]), "YXZ", continuous=True)
        assert np.array_equal(alone.angles, c.angles[:, j])
    # Non-contiguous input: the same.
    mt = np.swapaxes(np.swapaxes(m, 0, 1).copy(), 0, 1)
    assert not mt.flags.c_contiguous
    assert np.array_equal(rotseq.decompose(mt, "YXZ", continuous=True).angles, c.angles)


def test_lock_keeps_the_previous_a3() -> None:
    # YXY (Euler): elevation 0 (lock) in the middle frame, a3 = 0.3 in the
    # others; at lock a3 keeps 0.3 and a1 + a3 is what the matrix fixes.
    a = np.array([[0.5, 0.2, 0.3], [0.5, 0.0, 0.3], [0.5, 0.2, 0.3]])
    m = scipy_compose("YXY", "frame-intrinsic", a)
    canonical = rotseq.decompose(m, "YXY")
    assert canonical.locked[1] and canonical.angles[1, 2] == 0.0
    c = rotseq.decompose(m, "YXY", continuous=True)
    assert list(c.locked) == [False, True, False]
    assert np.abs(c.angles - a).max() < 1e-12
    assert np.abs(rotseq.compose(c.angles, "YXY") - m).max() < 1e-15


def test_single_matrix_and_empty() -> None:
    m = scipy_compose("ZXY", "frame-intrinsic", np.array([3.0, 0.1, 0.2]))
    s = rotseq.decompose(m, "ZXY", continuous=True)
    assert np.array_equal(s.angles, rotseq.decompose(m, "ZXY").angles)
    e = rotseq.decompose(np.zeros((0, 3, 3)), "ZXY", continuous=True)
    assert e.angles.shape == (0, 3)


def test_errors_still_name_the_matrix() -> None:
    m = scipy_compose("ZXY", "frame-intrinsic", path_through_pi(5))
    m[3, 1, 1] = np.nan
    with pytest.raises(rotseq.RotationError, match=r"^matrix \(3,\): not a rotation"):
        rotseq.decompose(m, "ZXY", continuous=True)


@pytest.mark.parametrize("seq", ["ZXY", "YXY"])
def test_matches_the_rust_stream_of_the_cli(seq: SequenceName) -> None:
    # A random walk that crosses +-pi several times (and, for YXY, comes
    # near 0 and pi in a2): the package's batch-then-continuity pass and
    # the CLI's per-line Continuous stream give the same angles.
    rng = np.random.default_rng(7)
    a = np.cumsum(rng.normal(scale=0.15, size=(400, 3)), axis=0)
    m = scipy_compose(seq, "frame-intrinsic", a)
    lines = "\n".join(" ".join(repr(float(x)) for x in r.ravel()) for r in m) + "\n"
    out = subprocess.run(
        [cli(), "decompose", "--continuous", seq],
        input=lines,
        capture_output=True,
        text=True,
        check=True,
    ).stdout
    rust = np.array([[float(x) for x in line.split(",")[:3]] for line in out.splitlines()])
    ours = rotseq.decompose(m, seq, continuous=True).angles
    assert rust.shape == ours.shape
    assert np.abs(ours - rust).max() < 1e-12
    assert np.abs(ours).max() > 2 * np.pi, "the walk runs past +-pi: continuity was exercised"
