"""as_euler / from_euler against SciPy's Rotation, all 24 conventions."""

from __future__ import annotations

from typing import Any, List, Tuple

from numpy.typing import ArrayLike, NDArray

from rotseq import FormName, SequenceName


import warnings

import numpy as np
import pytest
from conftest import (
    SCIPY_SEQUENCES,
    lock_values,
    orthonormality_deviation,
    rebuild_error,
    wrapped,
)
from scipy.spatial.transform import Rotation  # type: ignore[import-untyped]

import rotseq

EPS = np.finfo(np.float64).eps


def scipy_as_euler(m: ArrayLike, seq: SequenceName) -> NDArray[np.float64]:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)  # SciPy's gimbal-lock warning
        out: NDArray[np.float64] = Rotation.from_matrix(m).as_euler(seq)
        return out


def rotseq_form(seq: SequenceName) -> FormName:
    return "vector-intrinsic" if seq.isupper() else "vector-extrinsic"


def near_lock_matrices(seq: SequenceName, rng: np.random.Generator, n: int = 400, noise: float = 2 * EPS) -> NDArray[np.float64]:
    """Rotations within 1e-16..1e-4 of lock (both signs, both lock
    values), plus rounding-sized noise: measured input."""
    a = rng.uniform(-np.pi, np.pi, size=(n, 3))
    delta = 10.0 ** rng.uniform(-16, -4, size=n) * rng.choice([-1.0, 1.0], size=n)
    a[:, 1] = rng.choice(lock_values(seq), size=n) + delta
    m: NDArray[np.float64] = Rotation.from_euler(seq, a).as_matrix()
    return m + rng.normal(scale=noise, size=m.shape)


@pytest.mark.parametrize("seq", SCIPY_SEQUENCES)
def test_as_euler_equals_scipy_away_from_lock(seq: SequenceName, rng: np.random.Generator) -> None:
    m = Rotation.random(5000, random_state=rng.integers(1 << 31)).as_matrix()
    ours = rotseq.as_euler(m, seq)
    theirs = scipy_as_euler(m, seq)
    d = rotseq.decompose(m, seq, rotseq_form(seq))
    far = d.singularity_distance > 1e-2
    assert far.sum() > 4000
    assert np.abs(wrapped(ours - theirs))[far].max() < 1e-12
    # The same ranges (SciPy: second angle [-pi/2, pi/2] or [0, pi]).
    assert np.all(np.abs(ours) <= np.pi)


@pytest.mark.parametrize("seq", SCIPY_SEQUENCES)
def test_from_euler_equals_scipy(seq: SequenceName, rng: np.random.Generator) -> None:
    a = rng.uniform(-4, 4, size=(2000, 3))
    assert np.abs(rotseq.from_euler(seq, a) - Rotation.from_euler(seq, a).as_matrix()).max() < 4 * EPS
    deg = np.rad2deg(a)
    ours = rotseq.from_euler(seq, deg, degrees=True)
    assert np.abs(ours - Rotation.from_euler(seq, deg, degrees=True).as_matrix()).max() < 8 * EPS


@pytest.mark.parametrize("seq", SCIPY_SEQUENCES)
def test_degrees_as_scipy(seq: SequenceName, rng: np.random.Generator) -> None:
    m = Rotation.random(500, random_state=rng.integers(1 << 31)).as_matrix()
    ours = rotseq.as_euler(m, seq, degrees=True)
    far = rotseq.decompose(m, seq, rotseq_form(seq)).singularity_distance > 1e-2
    theirs = np.rad2deg(scipy_as_euler(m, seq))
    assert np.abs((ours - theirs + 180) % 360 - 180)[far].max() < 1e-10


@pytest.mark.parametrize("seq", SCIPY_SEQUENCES)
def test_exact_lock_third_angle_zero_as_scipy(seq: SequenceName) -> None:
    for at in lock_values(seq):
        for a1, a3 in [(0.3, 0.5), (-2.0, 1.0), (3.0, -3.0)]:
            m = Rotation.from_euler(seq, [a1, at, a3]).as_matrix()
            with pytest.warns(UserWarning, match="^Gimbal lock detected"):
                ours = rotseq.as_euler(m, seq)
            theirs = scipy_as_euler(m, seq)
            assert ours[2] == 0.0 and theirs[2] == 0.0
            assert bool(rotseq.decompose(m, seq, rotseq_form(seq)).locked)
            # Both put the determined combination into the first angle.
            assert abs(wrapped(ours[0] - theirs[0])) < 1e-7
            assert abs(ours[1] - theirs[1]) < 1e-7
            err = rebuild_error(m, rotseq.from_euler(seq, ours))
            assert err <= 4 * EPS + orthonormality_deviation(m)


@pytest.mark.parametrize("seq", SCIPY_SEQUENCES)
def test_near_lock_rebuilds_within_guarantee(seq: SequenceName, rng: np.random.Generator) -> None:
    m = near_lock_matrices(seq, rng)
    ours = rotseq.as_euler(m, seq, suppress_warnings=True)
    err = rebuild_error(m, rotseq.from_euler(seq, ours))
    assert np.all(err <= 4 * EPS + orthonormality_deviation(m))
    # SciPy on the same inputs is not asserted on. Measured (SciPy 1.17.1,
    # this test's inputs and seed, all 24 conventions): rotseq's worst
    # rebuild error beyond the input's deviation is 3.7 eps; SciPy's
    # (Rotation.from_euler(seq, Rotation.from_matrix(m).as_euler(seq)))
    # is 2.0e-7, 9e8 eps: it sets the third angle to 0 from about 1e-7 of
    # lock on, where the matrix still determines it.
    # benches/python_vs_scipy.py prints the same measurement.


def test_mixed_case_is_refused() -> None:
    m = np.eye(3)
    for seq in ["XyZ", "xYZ", "Zxz"]:
        with pytest.raises(ValueError, match="mixes upper case"):
            rotseq.as_euler(m, seq)  # type: ignore[arg-type]
        with pytest.raises(ValueError, match="mixes upper case"):
            rotseq.from_euler(seq, [0.0, 0.0, 0.0])  # type: ignore[call-overload]


def test_bad_scipy_sequences() -> None:
    for seq in ["XXY", "xyy", "XY", "abc", "XYZX"]:
        with pytest.raises(ValueError):
            rotseq.as_euler(np.eye(3), seq)  # type: ignore[arg-type]


def test_non_orthonormal_is_refused_not_orthonormalised() -> None:
    # SciPy's from_matrix orthonormalises this silently; rotseq refuses it.
    m = 1.01 * np.eye(3)
    scipy_as_euler(m, "xyz")
    with pytest.raises(rotseq.RotationError, match="orthonormal"):
        rotseq.as_euler(m, "xyz")
    fixed = rotseq.nearest_rotation(m)
    assert np.abs(rotseq.as_euler(fixed, "xyz")).max() < 1e-15
