"""Shared helpers of the Python tests: SciPy as the independent
implementation, the 24 SciPy conventions and the 48 rotseq forms."""

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

SEQUENCES = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"]
FORMS = ["frame-intrinsic", "frame-extrinsic", "vector-intrinsic", "vector-extrinsic"]
SCIPY_SEQUENCES = SEQUENCES + [s.lower() for s in SEQUENCES]
ALL_FORMS = [(s, f) for s in SEQUENCES for f in FORMS]


def is_euler(seq):
    return seq[0].upper() == seq[2].upper()


def scipy_compose(seq, form, angles):
    """The matrix of `angles` (a1, a2, a3) in rotseq's `form`, built by
    SciPy: vector-intrinsic is from_euler("XYZ"), vector-extrinsic
    from_euler("xyz") (angles in letter order in both), and each frame
    form is the transpose of its vector form (docs/CONVENTIONS.md)."""
    angles = np.asarray(angles, dtype=np.float64)
    kind, order = form.split("-")
    letters = seq.upper() if order == "intrinsic" else seq.lower()
    m = Rotation.from_euler(letters, angles.reshape(-1, 3)).as_matrix()
    if kind == "frame":
        m = np.swapaxes(m, -1, -2)
    return m.reshape(angles.shape[:-1] + (3, 3))


def canonical_angles(seq, n, rng, margin=1e-2):
    """Random angles in rotseq's ranges, the middle one at least `margin`
    away from lock: a decomposition must give them back."""
    a = rng.uniform(-np.pi + margin, np.pi - margin, size=(n, 3))
    if is_euler(seq):
        a[:, 1] = rng.uniform(margin, np.pi - margin, size=n)
    else:
        a[:, 1] = rng.uniform(-np.pi / 2 + margin, np.pi / 2 - margin, size=n)
    return a


def lock_values(seq):
    return [0.0, np.pi] if is_euler(seq) else [np.pi / 2, -np.pi / 2]


def wrapped(d):
    """Differences of angles modulo 2 pi, in [-pi, pi)."""
    return (np.asarray(d) + np.pi) % (2 * np.pi) - np.pi


def orthonormality_deviation(m):
    """max |M M^T - I| per matrix, computed in float64."""
    m = np.asarray(m, dtype=np.float64)
    g = m @ np.swapaxes(m, -1, -2)
    return np.abs(g - np.eye(3)).max(axis=(-1, -2))


def rebuild_error(m, rebuilt):
    """max |rebuilt - m| per matrix, in float64."""
    d = np.asarray(rebuilt, dtype=np.float64) - np.asarray(m, dtype=np.float64)
    return np.abs(d).max(axis=(-1, -2))


@pytest.fixture
def rng():
    return np.random.default_rng(20240611)
