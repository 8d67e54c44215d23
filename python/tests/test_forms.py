"""decompose / compose on all 48 rotseq forms against SciPy, shapes,
dtypes, strides, joint angles, formulas and the error catalogue."""

from __future__ import annotations

from typing import Any, List, Tuple

from numpy.typing import ArrayLike, NDArray

from rotseq import FormName, SequenceName


import numpy as np
import pytest
from conftest import (
    ALL_FORMS,
    FORMS,
    SEQUENCES,
    canonical_angles,
    lock_values,
    orthonormality_deviation,
    rebuild_error,
    scipy_compose,
    wrapped,
)
from scipy.spatial.transform import Rotation  # type: ignore[import-untyped]

import rotseq

EPS64 = np.finfo(np.float64).eps
EPS32 = np.finfo(np.float32).eps


@pytest.mark.parametrize("seq,form", ALL_FORMS)
def test_compose_equals_scipy(seq: SequenceName, form: FormName, rng: np.random.Generator) -> None:
    a = rng.uniform(-4, 4, size=(500, 3))
    assert np.abs(rotseq.compose(a, seq, form) - scipy_compose(seq, form, a)).max() < 4 * EPS64


@pytest.mark.parametrize("seq,form", ALL_FORMS)
def test_decompose_recovers_angles(seq: SequenceName, form: FormName, rng: np.random.Generator) -> None:
    a = canonical_angles(seq, 1000, rng)
    d = rotseq.decompose(scipy_compose(seq, form, a), seq, form)
    assert np.abs(d.angles - a).max() < 1e-12
    assert not d.locked.any()
    assert d.angles.shape == (1000, 3) and d.locked.shape == (1000,)
    assert d.singularity_distance.shape == (1000,)


@pytest.mark.parametrize("seq,form", ALL_FORMS)
def test_round_trip_random_rotations(seq: SequenceName, form: FormName, rng: np.random.Generator) -> None:
    m = Rotation.random(1000, random_state=rng.integers(1 << 31)).as_matrix()
    d = rotseq.decompose(m, seq, form)
    err = rebuild_error(m, rotseq.compose(d.angles, seq, form))
    assert np.all(err <= 4 * EPS64 + orthonormality_deviation(m))
    a2 = d.angles[:, 1]
    if seq[0] == seq[2]:
        assert np.all((a2 >= 0) & (a2 <= np.pi))
    else:
        assert np.all(np.abs(a2) <= np.pi / 2)
    assert np.all(np.abs(d.angles) <= np.pi)


@pytest.mark.parametrize("seq,form", ALL_FORMS)
@pytest.mark.parametrize("dtype", [np.float64, np.float32])
def test_near_and_at_lock(seq: SequenceName, form: FormName, dtype: Any, rng: np.random.Generator) -> None:
    n = 300
    a = rng.uniform(-np.pi, np.pi, size=(n, 3))
    delta = 10.0 ** rng.uniform(-17, -3, size=n) * rng.choice([-1.0, 1.0], size=n)
    delta[: n // 3] = 0.0  # exact lock
    a[:, 1] = rng.choice(lock_values(seq), size=n) + delta
    m = scipy_compose(seq, form, a)
    eps = np.finfo(dtype).eps
    m = (m + rng.normal(scale=eps, size=m.shape)).astype(dtype)
    d = rotseq.decompose(m, seq, form)
    assert d.angles.dtype == dtype and d.singularity_distance.dtype == dtype
    err = rebuild_error(m, rotseq.compose(d.angles, seq, form))
    assert np.all(err <= 4 * eps + orthonormality_deviation(m))
    assert np.all(d.angles[d.locked, 2] == 0.0)
    assert d.locked.any()


def test_exact_lock_reports_lock() -> None:
    for seq in SEQUENCES:
        for form in FORMS:
            for at in lock_values(seq):
                d = rotseq.decompose(scipy_compose(seq, form, [0.4, at, 0.3]), seq, form)
                assert bool(d.locked) and d.angles[2] == 0.0
                assert d.singularity_distance <= 2 * EPS64


@pytest.mark.parametrize("dtype", [np.float64, np.float32])
@pytest.mark.parametrize("batch", [(), (7,), (4, 5), (0,), (3, 0), (2, 3, 2)])
def test_shapes_and_dtypes(batch: Tuple[int, ...], dtype: Any, rng: np.random.Generator) -> None:
    n = int(np.prod(batch))
    a = canonical_angles("ZXY", n, rng).reshape(batch + (3,))
    m = rotseq.compose(a.astype(dtype), "ZXY")
    assert m.shape == batch + (3, 3) and m.dtype == dtype
    d = rotseq.decompose(m, "ZXY")
    assert d.angles.shape == batch + (3,) and d.angles.dtype == dtype
    assert np.shape(d.locked) == batch and np.shape(d.singularity_distance) == batch
    assert np.asarray(d.locked).dtype == np.bool_
    tol = 1e-12 if dtype == np.float64 else 2e-5
    assert np.abs(d.angles - a).max(initial=0.0) < tol
    assert rotseq.as_euler(m, "ZXY").shape == batch + (3,)
    assert rotseq.from_euler("zxy", a.astype(dtype)).shape == batch + (3, 3)


def test_single_matrix_gives_scalars() -> None:
    d = rotseq.decompose(np.eye(3), "XYZ")
    assert isinstance(d.locked, np.bool_) and isinstance(d.singularity_distance, np.float64)
    angles, locked, distance = d  # unpacks as a tuple
    assert angles.shape == (3,)


def test_lists_and_integers_become_float64() -> None:
    d = rotseq.decompose([[1, 0, 0], [0, 1, 0], [0, 0, 1]], "ZYZ")
    assert d.angles.dtype == np.float64 and bool(d.locked)
    assert rotseq.compose([0, 0, 0], "XYZ").dtype == np.float64


def test_non_contiguous_input(rng: np.random.Generator) -> None:
    a = canonical_angles("YXZ", 60, rng)
    m = scipy_compose("YXZ", "frame-intrinsic", a)
    want = rotseq.decompose(m, "YXZ").angles
    big = np.zeros((60, 2, 3, 5))
    big[:, 1, :, 1:4] = m
    views = {
        "strided": big[:, 1, :, 1:4],
        "fortran": np.asfortranarray(m),
        "reversed": m[::-1][::-1],
        "negative": m[::-1],
        "transposed twice": np.swapaxes(np.swapaxes(m, 1, 2).copy(), 1, 2),
        "big-endian": m.astype(">f8"),
    }
    for name, v in views.items():
        got = rotseq.decompose(v, "YXZ").angles
        expect = want[::-1] if name == "negative" else want
        assert np.array_equal(got, expect), name
    av = np.zeros((60, 6))
    av[:, ::2] = a
    assert np.array_equal(rotseq.compose(av[:, ::2], "YXZ"), rotseq.compose(a, "YXZ"))


def test_float32_agrees_with_float64(rng: np.random.Generator) -> None:
    m = Rotation.random(2000, random_state=rng.integers(1 << 31)).as_matrix()
    d64 = rotseq.decompose(m, "XZX", "vector-extrinsic")
    d32 = rotseq.decompose(m.astype(np.float32), "XZX", "vector-extrinsic")
    far = d64.singularity_distance > 1e-2
    assert np.abs(wrapped(d32.angles - d64.angles))[far].max() < 1e-4


def test_large_batch_uses_threads_and_agrees(rng: np.random.Generator) -> None:
    n = 3 * rotseq._rotseq.PARALLEL_MIN + 17
    m = Rotation.random(n, random_state=rng.integers(1 << 31)).as_matrix()
    auto = rotseq._rotseq.decompose(m, "ZYX", "frame-intrinsic", False)
    serial = rotseq._rotseq.decompose(m, "ZYX", "frame-intrinsic", False, "serial")
    for x, y in zip(auto, serial):
        assert np.array_equal(x, y)
    a = rng.uniform(-3, 3, size=(n, 3))
    assert np.array_equal(rotseq.compose(a, "ZYX")[-5:], rotseq.compose(a[-5:], "ZYX"))


def test_degrees(rng: np.random.Generator) -> None:
    a = canonical_angles("ZXZ", 100, rng)
    m = rotseq.compose(np.rad2deg(a), "ZXZ", "frame-extrinsic", degrees=True)
    assert np.abs(m - rotseq.compose(a, "ZXZ", "frame-extrinsic")).max() < 1e-15
    d = rotseq.decompose(m, "ZXZ", "frame-extrinsic", degrees=True)
    assert np.abs(d.angles - np.rad2deg(a)).max() < 1e-10


def test_compose_batch_paths(rng: np.random.Generator) -> None:
    """compose runs rotseq's SIMD batch compose block by block (in parallel
    from 65,536 triples); every block, the degrees buffer, the blocks that
    hold a huge or non-finite angle (the scalar compose) and float32 agree
    with SciPy."""
    n = 70_001
    a = rng.uniform(-720, 720, size=(n, 3))
    a[5, 0] = 1e6  # beyond the lanes' reduction: that block goes scalar
    a[70_000, 2] = np.nan
    m = rotseq.compose(a, "YXZ", "vector-extrinsic", degrees=True)
    want = scipy_compose("YXZ", "vector-extrinsic", np.deg2rad(a))
    finite = np.isfinite(a).all(axis=1)
    assert np.abs(m[finite] - want[finite]).max() < 4 * EPS64
    assert np.isnan(m[~finite]).any(axis=(1, 2)).all()
    m32 = rotseq.compose(np.deg2rad(a[:9000]).astype(np.float32), "YXZ", "vector-extrinsic")
    assert m32.dtype == np.float32
    want32 = scipy_compose("YXZ", "vector-extrinsic", np.deg2rad(a[:9000]).astype(np.float32))
    assert np.abs(m32 - want32).max() < 4 * EPS32


def test_joint_angles(rng: np.random.Generator) -> None:
    n = 50
    prox = Rotation.random(n, random_state=1).as_matrix()
    dist = Rotation.random(n, random_state=2).as_matrix()
    tc = np.swapaxes(dist, 1, 2) @ prox
    j = rotseq.joint_angles(prox, dist, "YXZ")
    d = rotseq.decompose(tc, "YXZ")
    assert np.abs(j.angles - d.angles).max() < 1e-13
    # The same angles as R_prox^T R_dist in vector-intrinsic (SciPy-based tools).
    v = rotseq.decompose(np.swapaxes(prox, 1, 2) @ dist, "YXZ", "vector-intrinsic")
    assert np.abs(wrapped(j.angles - v.angles)).max() < 1e-13
    # And SciPy's "YXZ" of the same relative rotation.
    s = Rotation.from_matrix(np.swapaxes(prox, 1, 2) @ dist).as_euler("YXZ")
    assert np.abs(wrapped(j.angles - s)).max() < 1e-11
    jd = rotseq.joint_angles(prox, dist, "YXZ", degrees=True)
    assert np.abs(jd.angles - np.rad2deg(j.angles)).max() < 1e-12
    j32 = rotseq.joint_angles(prox.astype(np.float32), dist.astype(np.float32), "YXZ")
    assert j32.angles.dtype == np.float32


def test_joint_angles_errors() -> None:
    good = np.repeat(np.eye(3)[None], 4, axis=0)
    bad = good.copy()
    bad[2, 0, 0] = np.nan
    with pytest.raises(rotseq.RotationError, match=r"^distal matrix \(2,\): not a rotation: entry t11"):
        rotseq.joint_angles(good, bad, "XYZ")
    with pytest.raises(rotseq.RotationError, match=r"^proximal matrix \(2,\)"):
        rotseq.joint_angles(bad, good, "XYZ")
    with pytest.raises(ValueError, match="differ in shape"):
        rotseq.joint_angles(good, good[:3], "XYZ")


def test_formula() -> None:
    text = rotseq.formula("XYZ")
    lines = text.strip().splitlines()
    assert len(lines) == 14 and lines[0].startswith("t11 = ")
    assert rotseq.formula("xyz", "frame-intrinsic", "text") == text
    assert rotseq.formula("XYZ", "vector-intrinsic") != text
    assert "\\" in rotseq.formula("YXY", format="latex")
    assert "\\cos" in rotseq.formula("YXY", format="latex-trig")
    assert rotseq.formula("ZXZ", "vector-extrinsic", "markdown")
    with pytest.raises(ValueError, match="unknown format"):
        rotseq.formula("XYZ", format="pdf")  # type: ignore[arg-type]


def test_nearest_rotation(rng: np.random.Generator) -> None:
    m = Rotation.random(10, random_state=3).as_matrix()
    measured = m + rng.normal(scale=1e-3, size=m.shape)
    with pytest.raises(rotseq.RotationError, match="rotseq.nearest_rotation"):
        rotseq.decompose(measured, "ZXY")
    r = rotseq.nearest_rotation(measured)
    assert orthonormality_deviation(r).max() < 1e-14
    assert np.abs(r - m).max() < 1e-2
    rotseq.decompose(r, "ZXY")


# The error catalogue: every kind of bad input is a ValueError (or its
# subclass RotationError) with the library's message, never a crash.


# (..., 4) is a batch of quaternions (test_inputs.py), so not here.
@pytest.mark.parametrize("shape", [(3,), (3, 5), (4, 3), (2, 3, 3, 2), (9,), ()])
def test_wrong_matrix_shapes(shape: Tuple[int, ...]) -> None:
    with pytest.raises(ValueError, match=r"expected shape \(\.\.\., 3, 3\)"):
        rotseq.decompose(np.zeros(shape), "XYZ")
    with pytest.raises(ValueError, match=r"expected shape"):
        rotseq.as_euler(np.zeros(shape), "xyz")


@pytest.mark.parametrize("shape", [(2,), (4,), (3, 2), ()])
def test_wrong_angle_shapes(shape: Tuple[int, ...]) -> None:
    with pytest.raises(ValueError, match=r"expected shape \(\.\.\., 3\)"):
        rotseq.compose(np.zeros(shape), "XYZ")
    with pytest.raises(ValueError, match=r"expected shape \(\.\.\., 3\)"):
        rotseq.from_euler("xyz", np.zeros(shape))


@pytest.mark.parametrize(
    "entry,pattern",
    [
        (np.nan, "entry t23 is NaN or infinite"),
        (np.inf, "entry t23 is NaN or infinite"),
        (-np.inf, "entry t23 is NaN or infinite"),
    ],
)
def test_non_finite(entry: float, pattern: str) -> None:
    m = np.repeat(np.eye(3)[None], 12, axis=0).reshape(3, 4, 3, 3)
    m[2, 1, 1, 2] = entry
    with pytest.raises(rotseq.RotationError, match=r"^matrix \(2, 1\): not a rotation: " + pattern):
        rotseq.decompose(m, "XYZ")
    with pytest.raises(rotseq.RotationError):
        rotseq.decompose(m.astype(np.float32), "XYZ")


def test_reflection_and_deformed() -> None:
    m = np.repeat(np.eye(3)[None], 5, axis=0)
    m[3] = np.diag([1.0, 1.0, -1.0])
    with pytest.raises(rotseq.RotationError, match=r"^matrix \(3,\): not a rotation: the determinant is -1"):
        rotseq.decompose(m, "ZXY")
    for deformed in [2 * np.eye(3), np.eye(3) + [[0, 1e-3, 0], [0, 0, 0], [0, 0, 0]], np.zeros((3, 3))]:
        with pytest.raises(rotseq.RotationError, match=r"^matrix: not a rotation: rows are orthonormal only"):
            rotseq.decompose(deformed, "ZXY")
    with pytest.raises(ValueError):  # a RotationError is a ValueError
        rotseq.decompose(-np.eye(3), "ZXY")


def test_first_refused_matrix_is_reported_in_large_batches(rng: np.random.Generator) -> None:
    n = 4 * rotseq._rotseq.PARALLEL_MIN
    m = np.repeat(np.eye(3)[None], n, axis=0)
    m[n - 10, 0, 0] = np.nan
    m[n // 2 + 3] *= -1.0
    m[n // 2 + 2000, 0, 0] = 2.0
    with pytest.raises(rotseq.RotationError, match=rf"^matrix \({n // 2 + 3},\): .*reflection"):
        rotseq.decompose(m, "YZY")


def test_tolerance_edges() -> None:
    # 1e-6 per entry of |M M^T - I| in float64, 1e-4 in float32.
    ok = np.diag([1 + 4e-7, 1.0, 1.0])
    rotseq.decompose(ok, "XYZ")
    with pytest.raises(rotseq.RotationError):
        rotseq.decompose(np.diag([1 + 1e-6, 1.0, 1.0]), "XYZ")
    rotseq.decompose(np.diag([1 + 1e-6, 1.0, 1.0]).astype(np.float32), "XYZ")


def test_bad_sequence_form_and_dtype() -> None:
    with pytest.raises(ValueError, match="is not a sequence"):
        rotseq.decompose(np.eye(3), "XXY")  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="is not a sequence"):
        rotseq.compose([0.0, 0.0, 0.0], "XYZW")  # type: ignore[call-overload]
    with pytest.raises(ValueError, match="unknown form"):
        rotseq.decompose(np.eye(3), "XYZ", "frame")  # type: ignore[arg-type]
    with pytest.raises(TypeError, match="dtype"):
        rotseq.decompose(np.eye(3, dtype=complex), "XYZ")
    with pytest.raises(TypeError, match="dtype"):
        rotseq.decompose(np.array([["a"] * 3] * 3), "XYZ")


def test_constants() -> None:
    assert rotseq.SEQUENCES == SEQUENCES
    assert rotseq.FORMS == FORMS
    assert rotseq.simd_level() in ("avx512", "avx2-fma", "scalar")


def test_simd_level_is_capped_by_rotseq_simd() -> None:
    # scripts/ci/simd_levels.sh reruns these tests under each ROTSEQ_SIMD
    # below the machine's level: the package must run that level (the CPU
    # may have less, never more).
    import os

    order = ["scalar", "avx2-fma", "avx512"]
    names = {"scalar": "scalar", "avx2": "avx2-fma", "avx2-fma": "avx2-fma", "avx512": "avx512"}
    cap = names.get(os.environ.get("ROTSEQ_SIMD", "").strip().lower(), "avx512")
    assert order.index(rotseq.simd_level()) <= order.index(cap), (rotseq.simd_level(), cap)
