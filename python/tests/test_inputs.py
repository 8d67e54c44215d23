"""What SciPy users hold: quaternions (scalar last and first) and SciPy's
Rotation, in as_euler and decompose; SciPy's gimbal-lock warning; the rule
for the case of sequence strings; the fast continuous path against the
general trial path; read_c3d's label lookup and first frame."""

from __future__ import annotations

import pickle
import subprocess
import sys
import warnings
from typing import Any, Callable, List

import numpy as np
import pytest
from conftest import ALL_FORMS, ROOT, SCIPY_SEQUENCES, scipy_compose, wrapped
from numpy.typing import NDArray
from scipy.spatial.transform import Rotation  # type: ignore[import-untyped]

import rotseq
from rotseq import FormName, SequenceName

EPS = float(np.finfo(np.float64).eps)


def scipy_as_euler(r: Rotation, seq: str) -> NDArray[np.float64]:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)
        out: NDArray[np.float64] = r.as_euler(seq)
        return out


@pytest.mark.parametrize("seq", SCIPY_SEQUENCES)
def test_quaternions_as_scipy(seq: SequenceName, rng: np.random.Generator) -> None:
    # Not normalised (SciPy normalises; so do we), both scalar positions.
    q = rng.normal(size=(2000, 4)) * rng.uniform(0.1, 10, size=(2000, 1))
    r = Rotation.from_quat(q)
    theirs = scipy_as_euler(r, seq)
    ours = rotseq.as_euler(q, seq, suppress_warnings=True)
    far = rotseq.decompose(r.as_matrix(), seq, "vector-intrinsic").singularity_distance > 1e-2
    assert np.abs(wrapped(ours - theirs))[far].max() < 1e-12
    first = np.roll(q, 1, axis=-1)  # (w, x, y, z)
    assert np.array_equal(rotseq.as_euler(first, seq, scalar_first=True, suppress_warnings=True), ours)
    # A SciPy Rotation: its matrices.
    assert np.array_equal(rotseq.as_euler(r, seq, suppress_warnings=True),
                          rotseq.as_euler(r.as_matrix(), seq, suppress_warnings=True))


@pytest.mark.parametrize("seq,form", ALL_FORMS[::5])
def test_decompose_takes_quaternions_and_rotations(
    seq: SequenceName, form: FormName, rng: np.random.Generator
) -> None:
    r = Rotation.random(500, random_state=int(rng.integers(1 << 31)))
    want = rotseq.decompose(r.as_matrix(), seq, form)
    for got in [rotseq.decompose(r, seq, form), rotseq.decompose(r.as_quat(), seq, form),
                rotseq.decompose(r.as_quat(scalar_first=True), seq, form, scalar_first=True)]:
        assert np.abs(wrapped(got.angles - want.angles)).max() < 1e-13
        assert np.array_equal(got.locked, want.locked)
    single = rotseq.decompose(r[0], seq, form)
    assert single.angles.shape == (3,) and isinstance(single.locked, np.bool_)
    q32 = rotseq.decompose(r.as_quat().astype(np.float32), seq, form)
    assert q32.angles.dtype == np.float32


def test_bad_quaternions_are_rotation_errors() -> None:
    q = np.tile([0.0, 0.0, 0.0, 1.0], (3, 2, 1))
    q[2, 1] = 0.0
    with pytest.raises(rotseq.RotationError, match=r"^quaternion \(2, 1\): not a rotation: its norm is 0"):
        rotseq.decompose(q, "XYZ")
    q[2, 1] = [0.0, np.nan, 0.0, 1.0]
    with pytest.raises(rotseq.RotationError, match=r"^quaternion \(2, 1\): .*NaN or infinite"):
        rotseq.as_euler(q, "xyz")
    with pytest.raises(rotseq.RotationError, match=r"^quaternion: "):
        rotseq.decompose([0.0, 0.0, 0.0, 0.0], "XYZ")
    with pytest.raises(ValueError, match=r"\(\.\.\., 3, 3\) \(rotation matrices\) or \(\.\.\., 4\)"):
        rotseq.decompose(np.zeros((2, 5)), "XYZ")


def test_no_scipy_import_unless_given_a_rotation() -> None:
    code = (
        "import sys, numpy as np, rotseq\n"
        "rotseq.decompose(np.eye(3), 'XYZ'); rotseq.as_euler([0, 0, 0, 1.0], 'xyz')\n"
        "assert 'scipy' not in sys.modules, sorted(m for m in sys.modules if 'scipy' in m)\n"
    )
    subprocess.run([sys.executable, "-c", code], check=True)


def test_gimbal_lock_warns_as_scipy() -> None:
    m = Rotation.from_euler("xyz", [0.3, np.pi / 2, 0.2]).as_matrix()
    with pytest.warns(UserWarning) as theirs:
        Rotation.from_matrix(m).as_euler("xyz")
    with pytest.warns(UserWarning) as ours:
        angles = rotseq.as_euler(m, "xyz")
    assert angles[2] == 0.0
    assert [(w.category, str(w.message)) for w in ours] == [(w.category, str(w.message)) for w in theirs]
    assert ours[0].filename == __file__, "the warning points at the caller's line"
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        rotseq.as_euler(m, "xyz", suppress_warnings=True)
        rotseq.as_euler(np.eye(3), "xyz", suppress_warnings=True)
        rotseq.as_euler(Rotation.random(100, random_state=1).as_matrix(), "xyz")  # no lock: no warning
        rotseq.decompose(m, "xyz", "vector-extrinsic")  # decompose reports `locked` instead


def test_sequence_case_rule() -> None:
    m = Rotation.random(20, random_state=4).as_matrix()
    # With a form, the case is ignored.
    for s in ["zxy", "Zxy", "Z-X-Y"]:
        assert np.array_equal(rotseq.decompose(m, s, "vector-extrinsic").angles,  # type: ignore[arg-type]
                              rotseq.decompose(m, "ZXY", "vector-extrinsic").angles)
    # Without one (SciPy's functions), the case is the form.
    assert np.array_equal(rotseq.as_euler(m, "zxy"), rotseq.decompose(m, "ZXY", "vector-extrinsic").angles)
    assert np.array_equal(rotseq.as_euler(m, "ZXY"), rotseq.decompose(m, "ZXY", "vector-intrinsic").angles)
    with pytest.raises(ValueError, match="mixes upper case"):
        rotseq.as_euler(m, "Zxy")  # type: ignore[arg-type]
    # A string that is no sequence says what is wrong with it, in both.
    bad: Any = "XYZx"  # not a SequenceName: what a type checker would refuse
    calls: List[Callable[[], object]] = [
        lambda: rotseq.as_euler(m, bad),
        lambda: rotseq.decompose(m, bad),
        lambda: rotseq.from_euler(bad, [0, 0, 0]),
    ]
    for f in calls:
        with pytest.raises(ValueError, match=r"^`XYZx` is not a sequence: it has 4 axes, a sequence has 3"):
            f()
    with pytest.raises(ValueError, match=r"`XYW`.*`W` \(character 3\) is not an axis"):
        rotseq.as_euler(m, "XYW")  # type: ignore[arg-type]
    for fn in (rotseq.decompose, rotseq.as_euler):
        assert fn.__doc__ is not None and "case" in fn.__doc__


def walks(rng: np.random.Generator) -> List[NDArray[np.float64]]:
    """Angle paths: a random walk crossing +-pi many times, one through
    lock, one in place with noise, random rotations (no continuity)."""
    n = 3000
    walk = np.cumsum(rng.normal(scale=0.2, size=(n, 3)), axis=0)
    through = np.stack([np.full(n, 0.4), np.linspace(-2.0, 2.0, n), np.linspace(3.0, -3.0, n)], axis=-1)
    through[n // 2, 1] = np.pi / 2
    still = np.array([0.3, 0.2, 0.1]) + rng.normal(scale=1e-3, size=(n, 3))
    rand = rng.uniform(-4, 4, size=(n, 3))
    return [walk, through, still, rand]


@pytest.mark.parametrize("seq,form", [("ZXY", "frame-intrinsic"), ("YXY", "frame-intrinsic"),
                                      ("XYZ", "vector-extrinsic"), ("ZXZ", "vector-intrinsic")])
def test_fast_continuous_equals_the_trial_path(
    seq: SequenceName, form: FormName, rng: np.random.Generator
) -> None:
    # strategy="serial" with continuous runs the general trial path
    # (make_continuous_frames on every frame): the fast path must give the
    # same bits, angles, locks and distances, in every case.
    for a in walks(rng):
        m = scipy_compose(seq, form, a)
        for degrees in (False, True):
            fast = rotseq._rotseq.decompose(m, seq, form, degrees, continuous=True)
            slow = rotseq._rotseq.decompose(m, seq, form, degrees, "serial", continuous=True)
            for x, y in zip(fast, slow):
                assert np.array_equal(x, y)
        m32 = m.astype(np.float32)
        fast = rotseq._rotseq.decompose(m32, seq, form, False, continuous=True)
        slow = rotseq._rotseq.decompose(m32, seq, form, False, "serial", continuous=True)
        assert np.array_equal(fast[0], slow[0]) and fast[0].dtype == np.float32
        # (N, 3) streams, non-contiguous.
        m3 = np.stack([m[:1000], m[1000:2000], m[2000:]], axis=1)[:, ::-1]
        fast = rotseq._rotseq.decompose(m3, seq, form, False, continuous=True)
        slow = rotseq._rotseq.decompose(m3, seq, form, False, "serial", continuous=True)
        assert np.array_equal(fast[0], slow[0]) and np.array_equal(fast[1], slow[1])


def test_fast_continuous_large_batches_and_errors(rng: np.random.Generator) -> None:
    n = 3 * rotseq._rotseq.PARALLEL_MIN + 17  # threads, several blocks
    a = np.cumsum(rng.normal(scale=0.05, size=(n, 3)), axis=0)
    m = scipy_compose("ZYX", "frame-intrinsic", a)
    fast = rotseq.decompose(m, "ZYX", continuous=True)
    slow = rotseq._rotseq.decompose(m, "ZYX", "frame-intrinsic", False, "serial", continuous=True)
    assert np.array_equal(fast.angles, slow[0])
    assert np.abs(fast.angles - a).max() < 1e-9
    m[n - 5, 0, 0] = np.nan
    m[n // 2 + 1] *= -1
    with pytest.raises(rotseq.RotationError, match=rf"^matrix \({n // 2 + 1},\): .*reflection"):
        rotseq.decompose(m, "ZYX", continuous=True)
    e = rotseq.decompose(np.zeros((4, 0, 3, 3)), "ZYX", continuous=True)
    assert e.angles.shape == (4, 0, 3)


SAMPLE = ROOT / "tests" / "data" / "c3d-org-sample03" / "gait-pig-nz.c3d"


def test_c3d_labels_first_frame_and_pickle() -> None:
    c = rotseq.read_c3d(SAMPLE)
    labels, points, rate = c
    assert c.first_frame == 300  # the header's (test_mocap.py reads it with struct)
    assert np.array_equal(c["LASI"], points[:, labels.index("LASI")], equal_nan=True)
    with pytest.raises(KeyError, match=r"no point 'LAS1' in the file; the closest labels: 'LASI'"):
        c["LAS1"]
    with pytest.raises(KeyError, match="it has 85 labels"):
        c["zzzzzzzzzz"]
    back = pickle.loads(pickle.dumps(c))
    assert back.labels == c.labels and np.array_equal(back.points, c.points, equal_nan=True)
    assert (back.rate, back.first_frame) == (120.0, 300)
    assert repr(c) == "C3d(85 points, 301 frames from frame 300, 120 Hz)"
