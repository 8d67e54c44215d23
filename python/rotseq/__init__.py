"""Euler and Cardan angles for all 12 rotation sequences and 4 matrix forms,
on NumPy arrays of any batch shape.

The angles come from rotseq's Rust library, whose compose and decompose
functions are generated from one symbolic derivation. Conventions (the
project's docs/CONVENTIONS.md):

- Frame (passive) elementary rotations R, vector (active) rotations V = R^T.
- Angles by order of application: a1 about the sequence's first axis, a2
  about the second, a3 about the third; radians unless ``degrees=True``.
- Forms: ``"frame-intrinsic"`` T = R3 R2 R1 (the default; what motion
  capture measures), ``"frame-extrinsic"`` T = R1 R2 R3,
  ``"vector-intrinsic"`` A = V1 V2 V3 (SciPy ``"XYZ"``),
  ``"vector-extrinsic"`` A = V3 V2 V1 (SciPy ``"xyz"``).
- Ranges: Cardan a2 in [-pi/2, pi/2], Euler a2 in [0, pi]; a1, a3 in
  (-pi, pi].
- Gimbal lock (``singularity_distance`` at most 2 machine epsilons): a3 = 0
  and a1 carries the combination a1 + a3 or a1 - a3 the matrix determines;
  ``locked`` says so. The angles rebuild the input to within 4 eps plus the
  input's own deviation from orthonormality (max |M M^T - I|), at and near
  lock included.

>>> import numpy as np, rotseq
>>> m = rotseq.compose([0.3, -0.2, 1.1], "ZXY")
>>> d = rotseq.decompose(m, "ZXY")
>>> np.allclose(d.angles, [0.3, -0.2, 1.1]), bool(d.locked)
(True, False)
"""

from __future__ import annotations

import os
from typing import Any, NamedTuple, Union

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _rotseq
from ._rotseq import FORMS, SEQUENCES, RotationError, simd_level
from ._trial import JointAngles, Preset, SegmentFrames, Trial, presets, read_trial, segment_frames

__all__ = [
    "Decomposition",
    "RotationError",
    "SEQUENCES",
    "FORMS",
    "decompose",
    "compose",
    "as_euler",
    "from_euler",
    "joint_angles",
    "nearest_rotation",
    "formula",
    "simd_level",
    "segment_frames",
    "read_c3d",
    "C3d",
    "read_trial",
    "Trial",
    "JointAngles",
    "presets",
    "Preset",
    "SegmentFrames",
]

__version__ = "0.1.0"

# float64 or float32 results; a 0-d result is a NumPy scalar.
FloatArray = Union[NDArray[np.float64], NDArray[np.float32]]


class Decomposition(NamedTuple):
    """The result of :func:`decompose` and :func:`joint_angles`.

    For input of shape (..., 3, 3) (a batch shape ``...``):

    - ``angles``: (..., 3), a1, a2, a3 in order of application, in the
      input's dtype; degrees if asked for.
    - ``locked``: (...), bool: at gimbal lock (a3 was set to 0 and a1 holds
      the determined combination).
    - ``singularity_distance``: (...), |cos a2| (Cardan) or sin a2 (Euler)
      read from the matrix: 0 at lock, 1 farthest from it. The outer
      angles' sensitivity to noise grows like 1 / distance.

    For a single matrix (shape (3, 3)) ``locked`` and
    ``singularity_distance`` are NumPy scalars. Unpacks as a tuple:
    ``angles, locked, distance = rotseq.decompose(m, "ZXY")``.
    """

    angles: FloatArray
    locked: Union[NDArray[np.bool_], np.bool_]
    singularity_distance: Union[FloatArray, np.floating[Any]]


def _floats(x: ArrayLike, name: str) -> np.ndarray:
    """``x`` as a float64 or float32 array (float32 kept, other real
    types converted to float64), aligned and in native byte order; strides
    are left as they are (the native code reads any)."""
    a = np.asarray(x)
    if a.dtype == np.float64 or a.dtype == np.float32:
        if not a.flags.aligned:
            a = a.copy()
        return a
    if a.dtype.kind == "f" and a.dtype.itemsize == 4:  # float32, other byte order
        return a.astype(np.float32)
    if a.dtype.kind in "biuf":
        return a.astype(np.float64)
    raise TypeError(
        f"{name}: expected real numbers (float64 or float32), got an array of dtype {a.dtype}"
    )


def _result(angles: np.ndarray, locked: np.ndarray, distance: np.ndarray) -> Decomposition:
    if locked.ndim == 0:
        return Decomposition(angles, locked[()], distance[()])
    return Decomposition(angles, locked, distance)


def decompose(
    m: ArrayLike,
    seq: str,
    form: str = "frame-intrinsic",
    degrees: bool = False,
    continuous: bool = False,
) -> Decomposition:
    """Decompose rotation matrices into the angles of ``seq`` in ``form``.

    Parameters
    ----------
    m : array_like, shape (..., 3, 3)
        Rotation matrices, any batch shape and strides. float32 input gives
        float32 results, float64 (and anything else real) float64.
    seq : str
        Three axes, neighbours different, any case: ``"ZXY"``, ``"yxy"``.
    form : str
        ``"frame-intrinsic"`` (default), ``"frame-extrinsic"``,
        ``"vector-intrinsic"`` or ``"vector-extrinsic"``.
    degrees : bool
        Return degrees instead of radians.
    continuous : bool
        Continuity along the first axis (docs/CONVENTIONS.md "Continuity
        over a trial"): for input (N, ...) each trailing index is a stream
        of N frames; its first frame is canonical and every later one gets
        the solution nearest the previous frame's angles (2 pi shifts and
        the other solution set only), so angles run on past +-pi and a
        Cardan a2 past +-pi/2 without jumps. At gimbal lock a3 keeps the
        previous frame's value and a1 takes the determined combination
        (``locked`` still True). The angles rebuild each matrix as the
        canonical ones do. This is the library's ``Continuous`` stream
        (``rotseq::continuity``). For a single matrix (shape (3, 3)) it
        changes nothing.

    Returns
    -------
    Decomposition
        ``angles`` (..., 3), ``locked`` (...), ``singularity_distance`` (...).

    Raises
    ------
    RotationError
        (a ValueError) if a matrix is not a rotation: a NaN or infinite
        entry, a reflection, or M M^T = I only beyond the tolerance (1e-6
        per entry for float64, 1e-4 for float32). The message names the
        matrix by its index in the batch: ``matrix (3, 1): not a rotation:
        ...``. Project measured matrices with :func:`nearest_rotation`.
    ValueError
        For a bad sequence, form or shape.
    """
    return _result(
        *_rotseq.decompose(_floats(m, "m"), seq, form, bool(degrees), continuous=bool(continuous))
    )


def compose(
    angles: ArrayLike,
    seq: str,
    form: str = "frame-intrinsic",
    degrees: bool = False,
) -> FloatArray:
    """The rotation matrices (..., 3, 3) of angle triples (..., 3).

    ``angles[..., 0]`` is a1 (about the first axis of ``seq``), then a2,
    a3; radians unless ``degrees``. float32 angles give float32 matrices.
    NaN or infinite angles give NaN entries (no check).
    """
    return _rotseq.compose(_floats(angles, "angles"), seq, form, bool(degrees))


def _scipy_form(seq: str) -> str:
    """SciPy's convention: upper case is intrinsic (rotseq
    vector-intrinsic), lower case extrinsic (vector-extrinsic)."""
    if not isinstance(seq, str):
        raise TypeError(f"seq: expected a string like 'xyz' or 'ZXZ', got {type(seq).__name__}")
    if seq.isupper():
        return "vector-intrinsic"
    if seq.islower():
        return "vector-extrinsic"
    raise ValueError(
        f"`{seq}` mixes upper case (intrinsic) and lower case (extrinsic) axes: "
        "as in SciPy, give all upper case (e.g. 'XYZ', intrinsic) or all lower case "
        "(e.g. 'xyz', extrinsic)"
    )


def as_euler(m: ArrayLike, seq: str, degrees: bool = False) -> FloatArray:
    """SciPy's ``Rotation.from_matrix(m).as_euler(seq, degrees)``, on
    rotation matrices (..., 3, 3) directly.

    ``seq`` follows SciPy: upper case (``"XYZ"``) intrinsic, lower case
    (``"xyz"``) extrinsic, angles in the order of the letters, active
    (vector) rotations; the same ranges, and at gimbal lock the third angle
    is 0. Away from lock the angles equal SciPy's to about 1e-15; at and
    near lock they rebuild the input to within 4 eps plus its deviation
    from orthonormality, which SciPy's do not.

    One difference: SciPy's ``from_matrix`` silently orthonormalises any
    matrix (even a scaled or sheared one). This function checks instead,
    as :func:`decompose` does, and raises :class:`RotationError` for a
    matrix that is not a rotation to within 1e-6 (float64) or 1e-4
    (float32); call :func:`nearest_rotation` first for measured matrices.
    """
    form = _scipy_form(seq)
    angles, _, _ = _rotseq.decompose(_floats(m, "m"), seq, form, bool(degrees))
    return angles


def from_euler(seq: str, angles: ArrayLike, degrees: bool = False) -> FloatArray:
    """SciPy's ``Rotation.from_euler(seq, angles, degrees).as_matrix()``:
    the matrices (..., 3, 3) of angle triples (..., 3), with SciPy's string
    convention (see :func:`as_euler`). Only three-axis sequences."""
    form = _scipy_form(seq)
    return _rotseq.compose(_floats(angles, "angles"), seq, form, bool(degrees))


def joint_angles(
    proximal: ArrayLike,
    distal: ArrayLike,
    seq: str,
    form: str = "frame-intrinsic",
    degrees: bool = False,
    continuous: bool = False,
) -> Decomposition:
    """Joint angles from segment orientations, frame by frame.

    ``proximal`` and ``distal`` (N, 3, 3) (or any equal batch shapes) hold
    each segment's axes i, j, k as columns, in lab coordinates; a single
    (3, 3) or (1, 3, 3) one is used for every frame of the other. The joint's
    frame rotation T_c = R_dist^T R_prox (eq. 1.15 of the reference notes (docs/CONVENTIONS.md))
    is decomposed in ``form`` (frame-intrinsic, what motion capture
    reports, by default); equivalently R_prox^T R_dist in vector-intrinsic,
    as SciPy-based tools do.

    Both inputs are checked as rotations (:class:`RotationError` names
    ``proximal matrix (i,)`` or ``distal matrix (i,)``). Results as
    :func:`decompose`, ``continuous=True`` included (continuity along the
    first axis, over the frames present).

    Missing frames: a frame where the proximal or the distal matrix is NaN
    in all nine entries (what :func:`segment_frames` gives for a frame with
    a missing marker) is a missing frame, not an error: its angles and
    ``singularity_distance`` are NaN and ``locked`` is False. It is not
    checked, and the continuity skips it (the next present frame is
    nearest the last present one). A matrix with only some NaN entries is
    still refused.
    """
    p = _floats(proximal, "proximal")
    d = _floats(distal, "distal")
    if p.dtype != d.dtype:
        p, d = p.astype(np.float64), d.astype(np.float64)
    # One (3, 3) or (1, 3, 3) segment (a lab-fixed one) against N frames.
    if p.shape in ((3, 3), (1, 3, 3)) and d.ndim >= 3 and d.shape != p.shape:
        p = np.broadcast_to(p.reshape(3, 3), d.shape)
    elif d.shape in ((3, 3), (1, 3, 3)) and p.ndim >= 3 and d.shape != p.shape:
        d = np.broadcast_to(d.reshape(3, 3), p.shape)
    return _result(
        *_rotseq.joint_angles(p, d, seq, form, bool(degrees), continuous=bool(continuous))
    )


def nearest_rotation(m: ArrayLike) -> FloatArray:
    """The rotation nearest to each matrix (..., 3, 3) in the Frobenius
    norm: the orthogonal factor of the polar decomposition (by SVD), for
    measured matrices that are only nearly orthonormal. Raises
    :class:`RotationError` for NaN or infinite entries and for a matrix of
    rank below 2 (no unique nearest rotation)."""
    return _rotseq.nearest_rotation(_floats(m, "m"))


def formula(seq: str, form: str = "frame-intrinsic", format: str = "text") -> str:
    """The formulas the symbolic engine derived for ``seq`` in ``form``.

    ``format``: ``"text"`` (nine lines ``tIJ = EXPR``, three angle lines in
    evaluation order, two ``lock`` lines; SymPy syntax), ``"latex"`` (the
    notes' c(theta) shorthand), ``"latex-trig"`` (\\cos\\theta) or
    ``"markdown"``.
    """
    return _rotseq.formula(seq, form, format)


class C3d(NamedTuple):
    """The result of :func:`read_c3d`; unpacks as ``labels, points, rate``.

    - ``labels``: one string per point, in file order (trimmed; a point
      without a label is ``"point M"``, 1-based).
    - ``points``: float64 (frames, markers, 3), ``points[f, m]`` the x, y,
      z of point m in frame f in the file's units (usually mm), NaN where
      the point is missing (its residual word marks it invalid, or a
      coordinate is not finite). C3D files also store model outputs as
      points: Plug-in Gait's ``RHipAngles`` etc. are degrees.
    - ``rate``: the point frame rate in Hz from the header (0 if none).
    """

    labels: list
    points: NDArray[np.float64]
    rate: float


def read_c3d(path: Union[str, "os.PathLike[str]"]) -> C3d:
    """Every point of a C3D file, through rotseq's bounded C3D reader (the
    one ``rotseq joint-angles`` uses): header and parameters checked
    against each other and the file length before anything is allocated,
    one frame read at a time.

    Raises ``FileNotFoundError`` (an ``OSError``) for a missing file,
    ``OSError`` for another read failure, and ``ValueError`` with the
    reader's one-line message for a file that is not a readable C3D (a
    CSV, a malformed or inconsistent header, a file cut short of the
    frames its header announces).
    """
    labels, points, rate = _rotseq.read_c3d(os.fspath(path))
    return C3d(list(labels), points, float(rate))
