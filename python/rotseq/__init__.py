"""Euler and Cardan angles for all 12 rotation sequences and 4 matrix forms,
on NumPy arrays of any batch shape.

The angles come from rotseq's Rust library, whose compose and decompose
functions are generated from one symbolic derivation. Conventions (the
project's conventions document,
https://github.com/rotseq/rotseq/blob/main/docs/CONVENTIONS.md):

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
- Sequence strings, one rule: a function that takes a ``form``
  (:func:`decompose`, :func:`compose`, :func:`joint_angles`, the rates,
  :func:`formula`) ignores the case of ``seq``, since the form says
  intrinsic or extrinsic; :func:`as_euler` and :func:`from_euler` take no
  form and read it from the case, as SciPy does (all upper case
  intrinsic, all lower case extrinsic, mixed case an error).

>>> import numpy as np, rotseq
>>> m = rotseq.compose([0.3, -0.2, 1.1], "ZXY")
>>> d = rotseq.decompose(m, "ZXY")
>>> np.allclose(d.angles, [0.3, -0.2, 1.1]), bool(d.locked)
(True, False)
"""

from __future__ import annotations

import difflib
import os
import sys
import warnings
from typing import Any, Iterator, List, Literal, NamedTuple, Tuple, Union, overload

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _rotseq
from ._rotseq import FORMS, SEQUENCES, RotationError
from ._trial import JointAngles, Preset, SegmentFrames, Trial, plug_in_gait, presets, read_trial, segment_frames

__all__ = [
    "Decomposition",
    "RotationError",
    "SEQUENCES",
    "FORMS",
    "SequenceName",
    "FormName",
    "FormulaFormat",
    "decompose",
    "compose",
    "as_euler",
    "from_euler",
    "joint_angles",
    "nearest_rotation",
    "angular_velocity",
    "angle_rates",
    "angular_acceleration",
    "formula",
    "simd_level",
    "segment_frames",
    "read_c3d",
    "C3d",
    "read_trial",
    "Trial",
    "plug_in_gait",
    "JointAngles",
    "presets",
    "Preset",
    "SegmentFrames",
]

__version__ = "0.1.0"

#: A sequence name: three axes, neighbours different, all upper or all
#: lower case (the case matters only to :func:`as_euler` and
#: :func:`from_euler`; see the module's rule). The functions also accept
#: mixed case where the case is ignored, and ``"Z-X-Y"``; a type checker
#: is told only these 24.
SequenceName = Literal[
    "XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ",
    "xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz",
]  # fmt: skip
#: One of the four matrix forms (module docstring).
FormName = Literal["frame-intrinsic", "frame-extrinsic", "vector-intrinsic", "vector-extrinsic"]
#: The formats of :func:`formula`.
FormulaFormat = Literal["text", "latex", "latex-trig", "markdown"]

_CONVENTIONS = "https://github.com/rotseq/rotseq/blob/main/docs/CONVENTIONS.md"

# SciPy's own gimbal-lock warning text (Rotation.as_euler).
_GIMBAL_LOCK = (
    "Gimbal lock detected. Setting third angle to zero since it is not "
    "possible to uniquely determine all angles."
)


class Decomposition(NamedTuple):
    """The result of :func:`decompose` and :func:`joint_angles`.

    For input of batch shape ``...`` (matrices (..., 3, 3) or quaternions
    (..., 4)):

    Attributes
    ----------
    angles : ndarray, shape (..., 3)
        a1, a2, a3 in order of application, in the input's dtype (float32
        or float64); degrees if asked for.
    locked : ndarray of bool, shape (...)
        At gimbal lock (a3 was set to 0, or kept from the previous frame
        with ``continuous``, and a1 holds the determined combination).
    singularity_distance : ndarray, shape (...)
        |cos a2| (Cardan) or sin a2 (Euler) read from the matrix: 0 at
        lock, 1 farthest from it. The outer angles' sensitivity to noise
        grows like 1 / distance.

    For a single rotation ``locked`` and ``singularity_distance`` are NumPy
    scalars. Unpacks as a tuple.

    Examples
    --------
    >>> import numpy as np, rotseq
    >>> angles, locked, distance = rotseq.decompose(np.eye(3), "XYZ")
    >>> np.abs(angles).tolist(), bool(locked), float(distance)
    ([0.0, 0.0, 0.0], False, 1.0)
    """

    # Typed as arrays, not unions with the scalar types: a NumPy scalar
    # supports what a 0-d array does, and a union would make every index
    # or iteration of a batch result a type error in the caller's code.
    angles: NDArray[np.floating[Any]]
    locked: NDArray[np.bool_]
    singularity_distance: NDArray[np.floating[Any]]


def _floats(x: ArrayLike, name: str) -> NDArray[Any]:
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


def _common(arrays: List[NDArray[Any]]) -> List[NDArray[Any]]:
    """The arrays broadcast together, all float32 if all are, else float64."""
    if any(a.dtype != np.float32 for a in arrays):
        arrays = [a.astype(np.float64, copy=False) for a in arrays]
    try:
        return list(np.broadcast_arrays(*arrays))
    except ValueError:
        shapes = ", ".join(str(a.shape) for a in arrays)
        raise ValueError(f"the shapes {shapes} do not broadcast together") from None


def _position(index: Tuple[int, ...]) -> str:
    """`` (3, 1)``: a batch index as the native messages print it."""
    if not index:
        return ""
    return " (" + ", ".join(str(i) for i in index) + ("," if len(index) == 1 else "") + ")"


def _is_scipy_rotation(x: object) -> bool:
    """Whether ``x`` is a ``scipy.spatial.transform.Rotation``, without
    importing SciPy (an object of a module never imported is not one)."""
    module = sys.modules.get("scipy.spatial.transform")
    return module is not None and isinstance(x, getattr(module, "Rotation"))


def _quaternion_matrices(q: NDArray[Any], scalar_first: bool) -> NDArray[Any]:
    """The rotation matrices (..., 3, 3) of quaternions (..., 4), normalised
    first as SciPy's ``Rotation.from_quat`` does; a quaternion with a NaN or
    infinite component or of norm 0 is a :class:`RotationError`."""
    if scalar_first:
        w, x, y, z = (q[..., k] for k in range(4))
    else:
        x, y, z, w = (q[..., k] for k in range(4))
    norm = np.sqrt(x * x + y * y + z * z + w * w)
    finite = np.isfinite(q).all(axis=-1)
    bad = ~finite | ~(norm > 0)
    if bad.any():
        index = tuple(int(i) for i in np.argwhere(bad)[0])
        why = "a component is NaN or infinite" if not finite[index] else "its norm is 0"
        raise RotationError(f"quaternion{_position(index)}: not a rotation: {why}")
    x, y, z, w = x / norm, y / norm, z / norm, w / norm
    m = np.empty(q.shape[:-1] + (3, 3), dtype=q.dtype)
    m[..., 0, 0] = 1 - 2 * (y * y + z * z)
    m[..., 0, 1] = 2 * (x * y - z * w)
    m[..., 0, 2] = 2 * (x * z + y * w)
    m[..., 1, 0] = 2 * (x * y + z * w)
    m[..., 1, 1] = 1 - 2 * (x * x + z * z)
    m[..., 1, 2] = 2 * (y * z - x * w)
    m[..., 2, 0] = 2 * (x * z - y * w)
    m[..., 2, 1] = 2 * (y * z + x * w)
    m[..., 2, 2] = 1 - 2 * (x * x + y * y)
    return m


def _rotations(x: Any, scalar_first: bool) -> NDArray[Any]:
    """Rotation matrices (..., 3, 3) from what a caller holds: matrices
    (..., 3, 3), quaternions (..., 4) or a SciPy ``Rotation``."""
    if _is_scipy_rotation(x):
        return np.asarray(x.as_matrix(), dtype=np.float64)
    a = _floats(x, "m")
    if a.ndim >= 1 and a.shape[-1] == 4:
        return _quaternion_matrices(a, scalar_first)
    if a.shape[-2:] != (3, 3):
        raise ValueError(
            f"m: expected shape (..., 3, 3) (rotation matrices) or (..., 4) (quaternions), "
            f"got shape {a.shape}"
        )
    return a


def _result(angles: NDArray[Any], locked: NDArray[Any], distance: NDArray[Any]) -> Decomposition:
    if locked.ndim == 0:
        # NumPy scalars for a single rotation (see Decomposition's types).
        return Decomposition(angles, locked[()], distance[()])
    return Decomposition(angles, locked, distance)


RotationLike = Any
"""Rotation matrices (..., 3, 3), quaternions (..., 4) (array_like) or a
``scipy.spatial.transform.Rotation``."""


def decompose(
    m: RotationLike,
    seq: SequenceName,
    form: FormName = "frame-intrinsic",
    degrees: bool = False,
    continuous: bool = False,
    *,
    scalar_first: bool = False,
) -> Decomposition:
    """Decompose rotations into the angles of ``seq`` in ``form``.

    Parameters
    ----------
    m : array_like or scipy.spatial.transform.Rotation
        Rotation matrices (..., 3, 3), any batch shape and strides;
        quaternions (..., 4), scalar last (x, y, z, w) as SciPy's
        ``from_quat`` unless ``scalar_first``, normalised first as SciPy
        does (the vector rotation they stand for, SciPy's ``as_matrix``);
        or a SciPy ``Rotation`` (its ``as_matrix()``). float32 input gives
        float32 results, float64 (and anything else real) float64.
    seq : str
        Three axes, neighbours different: ``"ZXY"``, ``"YXY"``. The case
        is ignored (``form`` says intrinsic or extrinsic), unlike
        :func:`as_euler`.
    form : {"frame-intrinsic", "frame-extrinsic", "vector-intrinsic", "vector-extrinsic"}
        The matrix form (module docstring); frame-intrinsic by default.
    degrees : bool
        Return degrees instead of radians.
    continuous : bool
        Continuity along the first axis (the conventions' "Continuity
        over a trial"): for input (N, ...) each trailing index is a stream
        of N frames; its first frame is canonical and every later one gets
        the solution nearest the previous frame's angles (2 pi shifts and
        the other solution set only), so angles run on past +-pi and a
        Cardan a2 past +-pi/2 without jumps. At gimbal lock a3 keeps the
        previous frame's value and a1 takes the determined combination
        (``locked`` still True). The angles rebuild each matrix as the
        canonical ones do. This is the Rust library's ``Continuous``
        stream. For a single rotation it changes nothing.
    scalar_first : bool, keyword only
        Quaternions are (w, x, y, z), as SciPy's ``scalar_first=True``.

    Returns
    -------
    Decomposition
        ``angles`` (..., 3), ``locked`` (...), ``singularity_distance`` (...).

    Raises
    ------
    RotationError
        (a ValueError) if a matrix is not a rotation: a NaN or infinite
        entry, a reflection, or M M^T = I only beyond the tolerance (1e-6
        per entry for float64, 1e-4 for float32); or a quaternion has a NaN
        or infinite component or norm 0. The message names it by its index
        in the batch: ``matrix (3, 1): not a rotation: ...``. Project
        measured matrices with :func:`nearest_rotation`.
    ValueError
        For a bad sequence, form or shape.
    TypeError
        For input that is not real numbers.

    Examples
    --------
    >>> import numpy as np, rotseq
    >>> m = rotseq.compose([[0.1, 0.2, 0.3], [3.1, 0.2, 0.3]], "ZXY")
    >>> np.round(rotseq.decompose(m, "ZXY").angles, 6).tolist()
    [[0.1, 0.2, 0.3], [3.1, 0.2, 0.3]]
    >>> q = [0.0, 0.0, np.sin(0.25), np.cos(0.25)]  # 0.5 rad about z, scalar last
    >>> (np.round(rotseq.decompose(q, "ZYX", "vector-intrinsic").angles, 12) + 0.0).tolist()
    [0.5, 0.0, 0.0]
    """
    a = _rotations(m, scalar_first)
    return _result(*_rotseq.decompose(a, seq, form, bool(degrees), continuous=bool(continuous)))


@overload
def compose(
    angles: NDArray[np.float32],
    seq: SequenceName,
    form: FormName = ...,
    degrees: bool = ...,
) -> NDArray[np.float32]: ...
@overload
def compose(
    angles: ArrayLike,
    seq: SequenceName,
    form: FormName = ...,
    degrees: bool = ...,
) -> NDArray[np.float64]: ...
def compose(
    angles: ArrayLike,
    seq: SequenceName,
    form: FormName = "frame-intrinsic",
    degrees: bool = False,
) -> NDArray[Any]:
    """The rotation matrices of angle triples.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        ``angles[..., 0]`` is a1 (about the first axis of ``seq``), then
        a2, a3; radians unless ``degrees``. NaN or infinite angles give NaN
        entries (no check).
    seq : str
        Three axes, neighbours different; the case is ignored.
    form : {"frame-intrinsic", "frame-extrinsic", "vector-intrinsic", "vector-extrinsic"}
        The matrix form; frame-intrinsic by default.
    degrees : bool
        The angles are in degrees.

    Returns
    -------
    ndarray, shape (..., 3, 3)
        float32 for float32 angles, float64 otherwise.

    Raises
    ------
    ValueError
        For a bad sequence, form or shape.

    Examples
    --------
    >>> import rotseq
    >>> (rotseq.compose([0.0, 0.0, 90.0], "XYZ", degrees=True).round(12) + 0.0).tolist()
    [[0.0, 1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]
    """
    return _rotseq.compose(_floats(angles, "angles"), seq, form, bool(degrees))


def _scipy_form(seq: str) -> FormName:
    """SciPy's convention: upper case is intrinsic (rotseq
    vector-intrinsic), lower case extrinsic (vector-extrinsic). The string
    is parsed first, so a bad one gets the parser's message."""
    if not isinstance(seq, str):
        raise TypeError(f"seq: expected a string like 'xyz' or 'ZXZ', got {type(seq).__name__}")
    _, case = _rotseq.sequence_case(seq)
    if case == "upper":
        return "vector-intrinsic"
    if case == "lower":
        return "vector-extrinsic"
    raise ValueError(
        f"`{seq}` mixes upper case (intrinsic) and lower case (extrinsic) axes: "
        "as in SciPy, give all upper case (e.g. 'XYZ', intrinsic) or all lower case "
        "(e.g. 'xyz', extrinsic)"
    )


def as_euler(
    m: RotationLike,
    seq: SequenceName,
    degrees: bool = False,
    *,
    scalar_first: bool = False,
    suppress_warnings: bool = False,
) -> NDArray[Any]:
    """SciPy's ``Rotation.from_matrix(m).as_euler(seq, degrees)`` (or
    ``from_quat``), on matrices or quaternions directly.

    ``seq`` follows SciPy: upper case (``"XYZ"``) intrinsic, lower case
    (``"xyz"``) extrinsic, angles in the order of the letters, active
    (vector) rotations; the same ranges, and at gimbal lock the third angle
    is 0 with SciPy's warning. Away from lock the angles equal SciPy's to
    about 1e-15; at and near lock they rebuild the input to within 4 eps
    plus its deviation from orthonormality, which SciPy's do not.

    One difference: SciPy's ``from_matrix`` silently orthonormalises any
    matrix (even a scaled or sheared one). This function checks instead,
    as :func:`decompose` does, and raises :class:`RotationError` for a
    matrix that is not a rotation to within 1e-6 (float64) or 1e-4
    (float32); call :func:`nearest_rotation` first for measured matrices.
    Quaternions are normalised, as SciPy does.

    Parameters
    ----------
    m : array_like or scipy.spatial.transform.Rotation
        Rotation matrices (..., 3, 3), quaternions (..., 4) (scalar last
        unless ``scalar_first``) or a SciPy ``Rotation``.
    seq : str
        SciPy's sequence string: all upper case (intrinsic) or all lower
        case (extrinsic); the case is the form here, unlike in
        :func:`decompose`.
    degrees : bool
        Return degrees.
    scalar_first : bool, keyword only
        Quaternions are (w, x, y, z).
    suppress_warnings : bool, keyword only
        No warning at gimbal lock (SciPy's keyword).

    Returns
    -------
    ndarray, shape (..., 3)
        The angles, float32 for float32 input.

    Raises
    ------
    RotationError
        For a matrix that is not a rotation or a quaternion of norm 0 or
        with a NaN or infinite component.
    ValueError
        For a bad or mixed-case sequence or a bad shape.

    Warns
    -----
    UserWarning
        SciPy's "Gimbal lock detected. ..." when any rotation is at gimbal
        lock, unless ``suppress_warnings``.

    Examples
    --------
    >>> import numpy as np, rotseq
    >>> m = rotseq.from_euler("xyz", [0.1, 0.2, 0.3])
    >>> np.round(rotseq.as_euler(m, "xyz"), 12).tolist()
    [0.1, 0.2, 0.3]
    >>> rotseq.as_euler(np.eye(3), "XYX", suppress_warnings=True).tolist()
    [0.0, 0.0, 0.0]
    """
    form = _scipy_form(seq)
    a = _rotations(m, scalar_first)
    angles, locked, _ = _rotseq.decompose(a, seq, form, bool(degrees))
    if not suppress_warnings and np.any(locked):
        warnings.warn(_GIMBAL_LOCK, UserWarning, stacklevel=2)
    return angles


@overload
def from_euler(
    seq: SequenceName, angles: NDArray[np.float32], degrees: bool = ...
) -> NDArray[np.float32]: ...
@overload
def from_euler(seq: SequenceName, angles: ArrayLike, degrees: bool = ...) -> NDArray[np.float64]: ...
def from_euler(seq: SequenceName, angles: ArrayLike, degrees: bool = False) -> NDArray[Any]:
    """SciPy's ``Rotation.from_euler(seq, angles, degrees).as_matrix()``.

    Parameters
    ----------
    seq : str
        SciPy's string: all upper case intrinsic, all lower case extrinsic
        (see :func:`as_euler`). Only three-axis sequences.
    angles : array_like, shape (..., 3)
        The angles in the order of the letters.
    degrees : bool
        The angles are in degrees.

    Returns
    -------
    ndarray, shape (..., 3, 3)
        The vector (active) rotation matrices, float32 for float32 angles.

    Raises
    ------
    ValueError
        For a bad or mixed-case sequence or a bad shape.

    Examples
    --------
    >>> import rotseq
    >>> rotseq.from_euler("z", [90.0], degrees=True)
    Traceback (most recent call last):
    ...
    ValueError: `z` is not a sequence: it has 1 axis, a sequence has 3; expected three axes like `ZXY` or `YXY`; neighbouring axes must differ
    >>> (rotseq.from_euler("zyx", [90.0, 0.0, 0.0], degrees=True).round(12) + 0.0).tolist()
    [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]
    """
    form = _scipy_form(seq)
    return _rotseq.compose(_floats(angles, "angles"), seq, form, bool(degrees))


def joint_angles(
    proximal: ArrayLike,
    distal: ArrayLike,
    seq: SequenceName,
    form: FormName = "frame-intrinsic",
    degrees: bool = False,
    continuous: bool = False,
) -> Decomposition:
    """Joint angles from segment orientations, frame by frame.

    ``proximal`` and ``distal`` (N, 3, 3) (or any equal batch shapes) hold
    each segment's axes i, j, k as columns, in lab coordinates; a single
    (3, 3) or (1, 3, 3) one is used for every frame of the other. The joint's
    frame rotation T_c = R_dist^T R_prox (eq. 1.15 of the conventions) is
    decomposed in ``form`` (frame-intrinsic, what motion capture reports,
    by default); equivalently R_prox^T R_dist in vector-intrinsic, as
    SciPy-based tools do.

    Missing frames: a frame where the proximal or the distal matrix is NaN
    in all nine entries (what :func:`segment_frames` gives for a frame with
    a missing marker) is a missing frame, not an error: its angles and
    ``singularity_distance`` are NaN and ``locked`` is False. It is not
    checked, and the continuity skips it (the next present frame is
    nearest the last present one). A matrix with only some NaN entries is
    still refused.

    Parameters
    ----------
    proximal, distal : array_like, shape (N, 3, 3) (or any equal batch shapes)
        Each segment's axes i, j, k as columns, in lab coordinates.
    seq : str
        Three axes, neighbours different; the case is ignored.
    form : {"frame-intrinsic", "frame-extrinsic", "vector-intrinsic", "vector-extrinsic"}
        The matrix form; frame-intrinsic by default.
    degrees : bool
        Return degrees.
    continuous : bool
        Continuity along the first axis, over the frames present (see
        :func:`decompose`).

    Returns
    -------
    Decomposition
        As :func:`decompose`.

    Raises
    ------
    RotationError
        Naming ``proximal matrix (i,)`` or ``distal matrix (i,)`` when one
        is not a rotation.
    ValueError
        For different shapes, a bad sequence or form.

    Examples
    --------
    >>> import numpy as np, rotseq
    >>> prox = np.eye(3)[None]
    >>> dist = rotseq.compose([[0.0, 0.0, 0.25]], "YXZ").transpose(0, 2, 1)
    >>> (np.round(rotseq.joint_angles(prox, dist, "YXZ").angles, 12) + 0.0).tolist()
    [[0.0, 0.0, 0.25]]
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


@overload
def nearest_rotation(m: NDArray[np.float32]) -> NDArray[np.float32]: ...
@overload
def nearest_rotation(m: ArrayLike) -> NDArray[np.float64]: ...
def nearest_rotation(m: ArrayLike) -> NDArray[Any]:
    """The rotation nearest to each matrix in the Frobenius norm.

    The orthogonal factor of the polar decomposition (by SVD), for
    measured matrices that are only nearly orthonormal.

    Parameters
    ----------
    m : array_like, shape (..., 3, 3)
        Matrices; float32 stays float32.

    Returns
    -------
    ndarray, shape (..., 3, 3)
        The nearest rotations.

    Raises
    ------
    RotationError
        For NaN or infinite entries and for a matrix of rank below 2 (no
        unique nearest rotation).

    Examples
    --------
    >>> import numpy as np, rotseq
    >>> r = rotseq.nearest_rotation(np.diag([2.0, 0.5, 1.0]) + 1e-3)
    >>> bool(np.allclose(r @ r.T, np.eye(3), atol=1e-15)), bool(np.allclose(r, np.eye(3), atol=1e-2))
    (True, True)
    """
    return _rotseq.nearest_rotation(_floats(m, "m"))


def _scalar_bool(b: NDArray[np.bool_]) -> NDArray[np.bool_]:
    # A NumPy scalar for a single triple, as Decomposition.locked (and typed
    # as it is).
    return b[()] if b.ndim == 0 else b


def angular_velocity(
    angles: ArrayLike,
    rates: ArrayLike,
    seq: SequenceName,
    form: FormName = "frame-intrinsic",
    degrees: bool = False,
) -> Tuple[NDArray[Any], NDArray[Any]]:
    """The angular velocity of angles changing at given rates.

    w = E (da1, da2, da3) with the matrix E the engine derives for each
    sequence and form (the conventions' "Rates and angular velocity"): in
    frame forms the moving frame's orientation is Q = T^T,
    [w_m]x = T dT^T and [w_f]x = dT^T T; in vector forms Q = A,
    [w_f]x = dA A^T and [w_m]x = A^T dA.

    Parameters
    ----------
    angles, rates : array_like, shape (..., 3)
        The angles and their time derivatives, broadcast together.
    seq : str
        Three axes, neighbours different; the case is ignored.
    form : {"frame-intrinsic", "frame-extrinsic", "vector-intrinsic", "vector-extrinsic"}
        The matrix form; frame-intrinsic by default.
    degrees : bool
        Angles in degrees, rates and the result in degrees per unit time.

    Returns
    -------
    omega_moving, omega_fixed : ndarray, shape (..., 3)
        In moving (distal) and fixed (proximal) coordinates; float32 when
        both inputs are.

    Raises
    ------
    ValueError
        For shapes that do not broadcast or do not end in 3, a bad sequence
        or form.

    Examples
    --------
    >>> import rotseq
    >>> wm, wf = rotseq.angular_velocity([0.0, 0.0, 0.0], [0.0, 0.0, 2.0], "XYZ")
    >>> wm.tolist(), wf.tolist()
    ([0.0, 0.0, 2.0], [0.0, 0.0, 2.0])
    """
    a, r = _common([_floats(angles, "angles"), _floats(rates, "rates")])
    wm, wf = _rotseq.angular_velocity(a, r, seq, form, bool(degrees))
    return wm, wf


def angle_rates(
    angles: ArrayLike,
    omega_moving: ArrayLike,
    seq: SequenceName,
    form: FormName = "frame-intrinsic",
    degrees: bool = False,
    *,
    fixed: bool = False,
) -> Tuple[NDArray[Any], NDArray[np.bool_]]:
    """The angle rates from an angular velocity: E^-1 w.

    The inverse of :func:`angular_velocity`, singular exactly at gimbal
    lock (det E is +-cos a2 for Cardan, +-sin a2 for Euler sequences).

    Parameters
    ----------
    angles, omega_moving : array_like, shape (..., 3)
        The angles and the angular velocity, broadcast together; the
        angular velocity in moving coordinates (w_m), or, with ``fixed``,
        in fixed ones (w_f).
    seq : str
        Three axes, neighbours different; the case is ignored.
    form : {"frame-intrinsic", "frame-extrinsic", "vector-intrinsic", "vector-extrinsic"}
        The matrix form; frame-intrinsic by default.
    degrees : bool
        Angles in degrees, the angular velocity and the result in degrees per unit time.
    fixed : bool, keyword only
        ``omega_moving`` holds w_f, in fixed coordinates, instead.

    Returns
    -------
    rates : ndarray, shape (..., 3)
        da1, da2, da3; NaN where singular or where an input is NaN or
        infinite (never a silent inf).
    singular : ndarray of bool, shape (...)
        True at gimbal lock (or so near it that the division overflows);
        False for NaN or infinite input. A NumPy scalar for one triple.

    Raises
    ------
    ValueError
        For shapes that do not broadcast or do not end in 3, a bad sequence
        or form.

    Examples
    --------
    >>> import rotseq
    >>> rates, singular = rotseq.angle_rates([0.0, 0.0, 0.0], [0.0, 0.0, 2.0], "XYZ")
    >>> rates.tolist(), bool(singular)
    ([0.0, 0.0, 2.0], False)
    >>> rates, singular = rotseq.angle_rates([0.0, 0.0, 0.0], [1.0, 0.0, 0.0], "ZXZ")
    >>> rates.tolist(), bool(singular)
    ([nan, nan, nan], True)
    """
    a, w = _common([_floats(angles, "angles"), _floats(omega_moving, "omega_moving")])
    rates, singular = _rotseq.angle_rates(a, w, seq, form, bool(degrees), fixed=bool(fixed))
    return rates, _scalar_bool(singular)


def angular_acceleration(
    angles: ArrayLike,
    rates: ArrayLike,
    accelerations: ArrayLike,
    seq: SequenceName,
    form: FormName = "frame-intrinsic",
    degrees: bool = False,
) -> Tuple[NDArray[Any], NDArray[Any]]:
    """The angular acceleration: alpha = E (dda) + dE (da), the time
    derivative of :func:`angular_velocity`'s result.

    Parameters
    ----------
    angles, rates, accelerations : array_like, shape (..., 3)
        The angles and their first and second time derivatives, broadcast
        together.
    seq : str
        Three axes, neighbours different; the case is ignored.
    form : {"frame-intrinsic", "frame-extrinsic", "vector-intrinsic", "vector-extrinsic"}
        The matrix form; frame-intrinsic by default.
    degrees : bool
        Every input and the result in degrees (per unit time, per unit
        time squared).

    Returns
    -------
    alpha_moving, alpha_fixed : ndarray, shape (..., 3)
        d/dt of omega_moving and of omega_fixed.

    Raises
    ------
    ValueError
        For shapes that do not broadcast or do not end in 3, a bad sequence
        or form.

    Examples
    --------
    >>> import rotseq
    >>> am, af = rotseq.angular_acceleration([0.0] * 3, [0.0] * 3, [3.0, 0.0, 0.0], "ZXY")
    >>> am.tolist(), af.tolist()  # a1 is about z
    ([0.0, 0.0, 3.0], [0.0, 0.0, 3.0])
    """
    a, r, dd = _common(
        [_floats(angles, "angles"), _floats(rates, "rates"), _floats(accelerations, "accelerations")]
    )
    am, af = _rotseq.angular_acceleration(a, r, dd, seq, form, bool(degrees))
    return am, af


def formula(
    seq: SequenceName, form: FormName = "frame-intrinsic", format: FormulaFormat = "text"
) -> str:
    """The formulas the symbolic engine derived for ``seq`` in ``form``.

    Parameters
    ----------
    seq : str
        Three axes, neighbours different; the case is ignored.
    form : {"frame-intrinsic", "frame-extrinsic", "vector-intrinsic", "vector-extrinsic"}
        The matrix form; frame-intrinsic by default.
    format : {"text", "latex", "latex-trig", "markdown"}
        ``"text"``: nine lines ``tIJ = EXPR``, three angle lines in
        evaluation order, two ``lock`` lines (SymPy syntax); ``"latex"``:
        the c(theta) shorthand; ``"latex-trig"``: \\cos\\theta;
        ``"markdown"``.

    Returns
    -------
    str
        The formulas.

    Raises
    ------
    ValueError
        For a bad sequence, form or format.

    Examples
    --------
    >>> import rotseq
    >>> print(rotseq.formula("XYZ").splitlines()[0])
    t11 = cos(theta)*cos(psi)
    """
    return _rotseq.formula(seq, form, format)


def simd_level() -> Literal["avx512", "avx2-fma", "scalar"]:
    """The code rotseq's batch path runs on this CPU.

    Detected at run time; the environment variable ``ROTSEQ_SIMD``
    (``avx512``, ``avx2`` or ``scalar``, read once at the first batch call)
    caps it, as in the Rust crate. A cap above what the CPU has runs the
    highest level it has.

    Returns
    -------
    str
        ``"avx512"``, ``"avx2-fma"`` or ``"scalar"``.

    Raises
    ------
    None
        It cannot fail.

    Examples
    --------
    >>> import rotseq
    >>> rotseq.simd_level() in ("avx512", "avx2-fma", "scalar")
    True
    """
    return _rotseq.simd_level()


class C3d:
    """The points of a C3D file, as :func:`read_c3d` reads them.

    Unpacks as ``labels, points, rate``; ``c3d["LASI"]`` is one marker's
    trajectory (frames, 3).

    Attributes
    ----------
    labels : list of str
        One per point, in file order (trimmed; a point without a label is
        ``"point M"``, 1-based).
    points : ndarray, shape (frames, markers, 3)
        float64, ``points[f, m]`` the x, y, z of point m in frame f in the
        file's units (usually mm), NaN where the point is missing (its
        residual word marks it invalid, or a coordinate is not finite).
        C3D files also store model outputs as points: Plug-in Gait's
        ``RHipAngles`` etc. are degrees.
    rate : float
        The point frame rate in Hz from the header (0 if none).
    first_frame : int
        The header's first frame number (row f is frame first_frame + f).

    Examples
    --------
    >>> import numpy as np, rotseq
    >>> c = rotseq.C3d(["LASI", "RASI"], np.zeros((2, 2, 3)), 100.0, 1)
    >>> labels, points, rate = c
    >>> c["RASI"].shape
    (2, 3)
    >>> c["LSAI"]
    Traceback (most recent call last):
    ...
    KeyError: "no point 'LSAI' in the file; the closest labels: 'LASI', 'RASI'"
    """

    __slots__ = ("labels", "points", "rate", "first_frame")

    def __init__(
        self, labels: List[str], points: NDArray[np.float64], rate: float, first_frame: int
    ) -> None:
        self.labels = labels
        self.points = points
        self.rate = rate
        self.first_frame = first_frame

    def __iter__(self) -> Iterator[Any]:
        return iter((self.labels, self.points, self.rate))

    def __getitem__(self, label: str) -> NDArray[np.float64]:
        """The trajectory (frames, 3) of the point labelled ``label``
        (exactly; the first one if the file holds the label twice)."""
        try:
            return self.points[:, self.labels.index(label)]
        except ValueError:
            close = difflib.get_close_matches(label, self.labels, n=3, cutoff=0.5)
            hint = (
                "; the closest labels: " + ", ".join(repr(c) for c in close)
                if close
                else f"; it has {len(self.labels)} labels (see .labels)"
            )
            raise KeyError(f"no point {label!r} in the file{hint}") from None

    def __reduce__(self) -> Tuple[Any, ...]:
        return (C3d, (self.labels, self.points, self.rate, self.first_frame))

    def __repr__(self) -> str:
        frames, markers = self.points.shape[:2]
        return (
            f"C3d({markers} points, {frames} frames from frame {self.first_frame}, "
            f"{self.rate:g} Hz)"
        )


def read_c3d(path: Union[str, "os.PathLike[str]"]) -> C3d:
    """Every point of a C3D file.

    Read through rotseq's bounded C3D reader (the one ``rotseq
    joint-angles`` uses): header and parameters checked against each other
    and the file length before anything is allocated, one frame read at a
    time.

    Parameters
    ----------
    path : str or os.PathLike
        The file.

    Returns
    -------
    C3d
        ``labels``, ``points`` (frames, markers, 3), ``rate``,
        ``first_frame``; unpacks as ``labels, points, rate``.

    Raises
    ------
    FileNotFoundError
        (an ``OSError``) for a missing file.
    OSError
        For another read failure.
    ValueError
        With the reader's one-line message for a file that is not a
        readable C3D (a CSV, a malformed or inconsistent header, a file cut
        short of the frames its header announces).

    Examples
    --------
    >>> import rotseq
    >>> rotseq.read_c3d("no-such-trial.c3d")
    Traceback (most recent call last):
    ...
    FileNotFoundError: reading no-such-trial.c3d: No such file or directory (os error 2)
    """
    labels, points, rate, first_frame = _rotseq.read_c3d(os.fspath(path))
    return C3d(list(labels), points, float(rate), int(first_frame))
