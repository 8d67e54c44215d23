"""Shared helpers of the Python tests: SciPy as the independent
implementation, the 24 SciPy conventions and the 48 rotseq forms, and the
CLI binary (ROTSEQ_CLI) the comparisons with the Rust front end run."""

from __future__ import annotations

import os
from pathlib import Path
from typing import List, Tuple

import numpy as np
import pytest
from numpy.typing import ArrayLike, NDArray
from scipy.spatial.transform import Rotation  # type: ignore[import-untyped]

from rotseq import FormName, SequenceName

ROOT = Path(__file__).resolve().parents[2]
SEQUENCES: List[SequenceName] = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"]
FORMS: List[FormName] = ["frame-intrinsic", "frame-extrinsic", "vector-intrinsic", "vector-extrinsic"]
SCIPY_SEQUENCES: List[SequenceName] = SEQUENCES + [
    "xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"
]  # fmt: skip
ALL_FORMS: List[Tuple[SequenceName, FormName]] = [(s, f) for s in SEQUENCES for f in FORMS]


def is_euler(seq: str) -> bool:
    return seq[0].upper() == seq[2].upper()


def scipy_compose(seq: str, form: str, angles: ArrayLike) -> NDArray[np.float64]:
    """The matrix of `angles` (a1, a2, a3) in rotseq's `form`, built by
    SciPy: vector-intrinsic is from_euler("XYZ"), vector-extrinsic
    from_euler("xyz") (angles in letter order in both), and each frame
    form is the transpose of its vector form (docs/CONVENTIONS.md)."""
    a = np.asarray(angles, dtype=np.float64)
    kind, order = form.split("-")
    letters = seq.upper() if order == "intrinsic" else seq.lower()
    m: NDArray[np.float64] = Rotation.from_euler(letters, a.reshape(-1, 3)).as_matrix()
    if kind == "frame":
        m = np.swapaxes(m, -1, -2)
    return m.reshape(a.shape[:-1] + (3, 3))


def canonical_angles(seq: str, n: int, rng: np.random.Generator, margin: float = 1e-2) -> NDArray[np.float64]:
    """Random angles in rotseq's ranges, the middle one at least `margin`
    away from lock: a decomposition must give them back."""
    a = rng.uniform(-np.pi + margin, np.pi - margin, size=(n, 3))
    if is_euler(seq):
        a[:, 1] = rng.uniform(margin, np.pi - margin, size=n)
    else:
        a[:, 1] = rng.uniform(-np.pi / 2 + margin, np.pi / 2 - margin, size=n)
    return a


def lock_values(seq: str) -> List[float]:
    return [0.0, np.pi] if is_euler(seq) else [np.pi / 2, -np.pi / 2]


def wrapped(d: ArrayLike) -> NDArray[np.float64]:
    """Differences of angles modulo 2 pi, in [-pi, pi)."""
    out: NDArray[np.float64] = (np.asarray(d, dtype=np.float64) + np.pi) % (2 * np.pi) - np.pi
    return out


def orthonormality_deviation(m: ArrayLike) -> NDArray[np.float64]:
    """max |M M^T - I| per matrix, computed in float64."""
    a = np.asarray(m, dtype=np.float64)
    g = a @ np.swapaxes(a, -1, -2)
    out: NDArray[np.float64] = np.abs(g - np.eye(3)).max(axis=(-1, -2))
    return out


def rebuild_error(m: ArrayLike, rebuilt: ArrayLike) -> NDArray[np.float64]:
    """max |rebuilt - m| per matrix, in float64."""
    d = np.asarray(rebuilt, dtype=np.float64) - np.asarray(m, dtype=np.float64)
    out: NDArray[np.float64] = np.abs(d).max(axis=(-1, -2))
    return out


def cli() -> str:
    """The debug CLI binary: ROTSEQ_CLI, which must exist when set (CI sets
    it, so a comparison with the CLI fails there rather than skips), else
    target/debug/rotseq if built."""
    exe = os.environ.get("ROTSEQ_CLI", str(ROOT / "target" / "debug" / "rotseq"))
    if not Path(exe).is_file():
        if "ROTSEQ_CLI" in os.environ:
            pytest.fail(f"ROTSEQ_CLI={exe} does not exist")
        pytest.skip(f"no CLI binary at {exe}: build it with `cargo build -p rotseq-cli`")
    return exe


@pytest.fixture
def rng() -> np.random.Generator:
    return np.random.default_rng(20240611)


