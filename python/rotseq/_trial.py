"""Trials: a marker file read whole (:func:`read_trial`), one joint's angles
over it (:meth:`Trial.joint_angles`) through the trial pipeline of
rotseq-mocap that ``rotseq joint-angles`` runs, the presets, and segment
frames from marker arrays (:func:`segment_frames`).

No geometry, sign or missing-frame rule lives here: the native functions
hand the arrays to the Rust pipeline and back, so the numbers are the
CLI's to the last bit.
"""

from __future__ import annotations

import os
from typing import Any, Dict, List, Literal, NamedTuple, Optional, Sequence, Tuple, Union, overload

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _rotseq

__all__ = [
    "Trial",
    "JointAngles",
    "Preset",
    "SegmentFrames",
    "read_trial",
    "presets",
    "segment_frames",
]

PathLike = Union[str, "os.PathLike[str]"]
Markers = Union[str, Sequence[str]]
Axes = Union[str, Sequence[str], None]

# The CLI's velocity columns, after its lock column.
VELOCITY_COLUMNS = (
    "w_distal_x",
    "w_distal_y",
    "w_distal_z",
    "w_proximal_x",
    "w_proximal_y",
    "w_proximal_z",
)


class Preset(NamedTuple):
    """A joint-angle convention of :func:`presets` (the CLI's ``--preset``).

    - ``name``: what ``preset=`` takes (any case).
    - ``sequence``: the sequence T_c = R_dist^T R_prox is decomposed in,
      frame-intrinsic.
    - ``names``: the angles a1, a2, a3 (the CSV's column names).
    - ``signs``: what each angle is multiplied by when reported.
    - ``description``: what the angles describe (distal relative to
      proximal).
    - ``reference``: where the convention comes from.
    - ``gimbal_lock``: where the sequence locks for this joint.
    """

    name: str
    sequence: str
    names: Tuple[str, str, str]
    signs: Tuple[float, float, float]
    description: str
    reference: str
    gimbal_lock: str


def presets() -> List[Preset]:
    """Every preset ``joint_angles(preset=...)`` and ``rotseq joint-angles
    --preset`` take, in the CLI's order.

    Returns
    -------
    list of Preset
        Each with its name, sequence, angle names, clinical signs,
        description, reference and where it locks.

    Raises
    ------
    None
        It cannot fail.

    Examples
    --------
    >>> import rotseq
    >>> [p.name for p in rotseq.presets()][:2]
    ['hip', 'knee']
    >>> p = {p.name: p for p in rotseq.presets()}["pig-left-hip"]
    >>> p.sequence, p.signs
    ('YXZ', (-1.0, -1.0, -1.0))
    """
    return [
        Preset(n, s, tuple(names), tuple(signs), j, r, g)  # type: ignore[arg-type]
        for n, s, names, signs, j, r, g in _rotseq.presets()
    ]


def _marker_list(markers: Markers, name: str) -> str:
    """A marker list as the CLI's comma-separated string."""
    if isinstance(markers, str):
        return markers
    items = list(markers)
    for m in items:
        if not isinstance(m, str):
            raise TypeError(f"{name}: marker names must be str, got {type(m).__name__}")
        if "," in m:
            raise ValueError(f"{name}: marker name {m!r} contains a comma")
    return ",".join(items)


def _axes(axes: Axes, name: str) -> Optional[str]:
    if axes is None or isinstance(axes, str):
        return axes
    items = list(axes)
    if not all(isinstance(a, str) for a in items):
        raise TypeError(f"{name}: give the axes as a string like 'z,x' or a pair like ('z', 'x')")
    return ",".join(items)


class JointAngles:
    """One joint's angles over a trial, row by row (one row per frame of
    the trial): what :meth:`Trial.joint_angles` returns, the same rows
    ``rotseq joint-angles`` writes.

    Attributes
    ----------
    angles : ndarray (frames, 3)
        a1, a2, a3 as reported (the preset's signs applied; degrees when
        asked), NaN in a missing or refused row.
    names : tuple of str
        The three angles' names (the CLI's column names).
    sequence : str
        The sequence decomposed, frame-intrinsic.
    locked : ndarray (frames,) of bool
        Rows at gimbal lock.
    missing : ndarray (frames,) of bool
        Rows without angles: a marker missing, or the markers fix no
        segment frame (those are also in ``refused``).
    lock : ndarray (frames,) of str
        The CLI's ``lock`` column: ``none``, the lock case, or ``missing``.
    frame, time : ndarray (frames,)
        The trial's frame numbers and times (NaN where unknown).
    velocity_distal, velocity_proximal : ndarray (frames, 3) or None
        The joint angular velocity in distal and in proximal coordinates
        (per second, in the angles' unit), NaN where there is no central
        difference; None unless ``velocity=True``.
    refused : list of (row, segment, reason)
        The rows whose markers fix no segment frame.
    summary : list of str
        The lines the CLI prints on stderr (missing, refused, locked rows).
    degrees, continuous : bool
        As asked.
    """

    def __init__(
        self,
        angles: NDArray[np.float64],
        names: Tuple[str, str, str],
        sequence: str,
        locked: NDArray[np.bool_],
        missing: NDArray[np.bool_],
        lock: NDArray[np.str_],
        frame: NDArray[np.int64],
        time: NDArray[np.float64],
        velocity_distal: Optional[NDArray[np.float64]],
        velocity_proximal: Optional[NDArray[np.float64]],
        refused: List[Tuple[int, str, str]],
        summary: List[str],
        preset: Optional[str],
        degrees: bool,
        continuous: bool,
    ) -> None:
        self.angles = angles
        self.names = tuple(names)
        self.sequence = sequence
        self.locked = locked
        self.missing = missing
        self.lock = lock
        self.frame = frame
        self.time = time
        self.velocity_distal = velocity_distal
        self.velocity_proximal = velocity_proximal
        self.refused = refused
        self.summary = summary
        self.preset = preset
        self.degrees = degrees
        self.continuous = continuous

    def __len__(self) -> int:
        return int(self.angles.shape[0])

    @property
    def columns(self) -> Tuple[str, ...]:
        """The CLI's CSV columns: frame, time, the names, lock, then the
        velocity columns when there is velocity."""
        extra = VELOCITY_COLUMNS if self.velocity_distal is not None else ()
        return ("frame", "time") + self.names + ("lock",) + extra

    def __repr__(self) -> str:
        what = f"preset {self.preset!r}" if self.preset else f"sequence {self.sequence!r}"
        n = len(self)
        opts = [self.unit]
        if self.continuous:
            opts.append("continuous")
        if self.velocity_distal is not None:
            opts.append("velocity")
        return (
            f"<JointAngles {what} ({', '.join(self.names)}): {n} rows, "
            f"{int(self.missing.sum())} missing, {int(self.locked.sum())} locked; {', '.join(opts)}>"
        )

    @property
    def unit(self) -> str:
        """``degrees`` or ``radians``."""
        return "degrees" if self.degrees else "radians"

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, JointAngles):
            return NotImplemented
        a, b = self.__dict__, other.__dict__
        if a.keys() != b.keys():
            return False
        for k in a:
            x, y = a[k], b[k]
            if isinstance(x, np.ndarray) or isinstance(y, np.ndarray):
                if x is None or y is None or not np.array_equal(x, y, equal_nan=x.dtype.kind == "f"):
                    return False
            elif x != y:
                return False
        return True

    __hash__ = None  # type: ignore[assignment]

    def to_pandas(self) -> Any:
        """The CLI's CSV as a ``pandas.DataFrame``: index ``frame``, columns
        ``time``, the three names, ``lock`` and with velocity the six
        velocity columns (NaN where the CSV has an empty cell).

        Raises ``ImportError`` when pandas is not installed (``pip install
        pandas``: it is an optional dependency of rotseq).
        """
        try:
            import pandas as pd
        except ImportError as e:
            raise ImportError(
                "JointAngles.to_pandas needs pandas, an optional dependency of rotseq: "
                "pip install pandas (or pip install 'rotseq[pandas]')"
            ) from e
        data: Dict[str, Any] = {"time": self.time}
        for k, n in enumerate(self.names):
            data[n] = self.angles[:, k]
        data["lock"] = self.lock
        if self.velocity_distal is not None and self.velocity_proximal is not None:
            w = np.concatenate([self.velocity_distal, self.velocity_proximal], axis=1)
            for k, n in enumerate(VELOCITY_COLUMNS):
                data[n] = w[:, k]
        return pd.DataFrame(data, index=pd.Index(self.frame, name="frame"))


class Trial:
    """Every marker of a trial file: what :func:`read_trial` returns.

    Attributes
    ----------
    labels : list of str
        The markers, in file order (C3D: trimmed; a point without a label
        is ``"point M"``).
    points : ndarray (frames, markers, 3) of float64
        ``points[f, m]``: marker m in frame f in lab coordinates (C3D, CSV:
        the file's units, usually mm; TRC: converted to mm), NaN where
        missing.
    frame : ndarray (frames,) of int64
        Frame numbers (C3D: from the header's first frame; CSV: the
        ``frame`` column or 1, 2, ...; TRC: ``Frame#``).
    time : ndarray (frames,) of float64
        Seconds, the CLI's ``time`` column (C3D: (frame - 1) / rate; CSV:
        the ``time`` column, else (frame - 1) / ``rate``; TRC: ``Time``);
        NaN where unknown.
    rate : float or None
        Frames per second: the C3D header's, the TRC's ``DataRate``, the
        ``rate`` given for a CSV (None if not given).
    path : str or None
        The file read.

    ``trial["LASI"]`` is that marker's trajectory (frames, 3): an exact
    label, else the one label equal ignoring case (as the CLI matches
    them); a label not in the trial raises ``KeyError`` naming the closest
    ones. Trials pickle (for multiprocessing and Dask).
    """

    def __init__(
        self,
        labels: Sequence[str],
        points: ArrayLike,
        frame: ArrayLike,
        time: ArrayLike,
        rate: Optional[float] = None,
        path: Optional[str] = None,
    ) -> None:
        self.labels = list(labels)
        self.points = np.ascontiguousarray(points, dtype=np.float64)
        self.frame = np.ascontiguousarray(frame, dtype=np.int64)
        self.time = np.ascontiguousarray(time, dtype=np.float64)
        self.rate = None if rate is None else float(rate)
        self.path = path
        n = self.frame.shape[0]
        if self.points.shape != (n, len(self.labels), 3) or self.time.shape != (n,):
            raise ValueError(
                f"a trial of {n} frames and {len(self.labels)} labels needs points "
                f"({n}, {len(self.labels)}, 3) and {n} times; got points {self.points.shape}, "
                f"times {self.time.shape}"
            )

    @property
    def first_frame(self) -> Optional[int]:
        """The first frame's number (None for a trial without frames)."""
        return int(self.frame[0]) if self.frame.size else None

    def __len__(self) -> int:
        return int(self.frame.shape[0])

    def _index(self, label: str) -> int:
        """The column of ``label``: exact, else the one equal ignoring case."""
        want = label.strip()
        exact = [i for i, l in enumerate(self.labels) if l == want]
        hits = exact or [i for i, l in enumerate(self.labels) if l.upper() == want.upper()]
        if len(hits) == 1:
            return hits[0]
        if hits:
            raise ValueError(
                f"label {label!r} is in the trial {len(hits)} times "
                f"(markers {', '.join(str(h) for h in hits)}); rename one of them"
            )
        near = _rotseq.closest_labels(label, self.labels)
        hint = f"; closest: {', '.join(near)}" if near else ""
        raise KeyError(f"{label!r} is not a marker of the trial{hint}")

    def __getitem__(self, label: str) -> NDArray[np.float64]:
        if not isinstance(label, str):
            raise TypeError(f"index a trial by marker label (str), not {type(label).__name__}")
        return self.points[:, self._index(label), :]

    def __contains__(self, label: object) -> bool:
        try:
            return isinstance(label, str) and self._index(label) >= 0
        except (KeyError, ValueError):
            return False

    def __repr__(self) -> str:
        name = os.path.basename(self.path) if self.path else "arrays"
        rate = f" at {self.rate:g} Hz" if self.rate else ""
        shown = ", ".join(self.labels[:6]) + (", ..." if len(self.labels) > 6 else "")
        start = f" from frame {self.first_frame}" if len(self) else ""
        return f"<Trial {name}: {len(self)} frames{start}{rate}, {len(self.labels)} markers ({shown})>"

    def joint_angles(
        self,
        preset: Optional[str] = None,
        *,
        sequence: Optional[str] = None,
        proximal: Optional[Markers] = None,
        distal: Optional[Markers] = None,
        proximal_axes: Axes = None,
        distal_axes: Axes = None,
        degrees: bool = False,
        continuous: bool = False,
        velocity: bool = False,
        strict: bool = False,
    ) -> JointAngles:
        """One joint's angles in every frame, as ``rotseq joint-angles``
        computes them (the same Rust pipeline, so the same numbers to the
        last bit).

        Parameters
        ----------
        preset : str, optional
            A convention of :func:`presets` (sequence, names, signs), e.g.
            ``"pig-left-hip"``; or give ``sequence``.
        sequence : str, optional
            A sequence such as ``"ZXY"`` (angles ``a1``, ``a2``, ``a3``,
            no signs), frame-intrinsic.
        proximal : str or list of str
            The proximal segment's markers, ``"PELO,PELA,PELL,PELP"`` or a
            list: four (O, X, Y, Z: the origin and a point on each positive
            axis) or three (O, A, P with ``proximal_axes``); or ``"lab"``
            (the lab axes) or ``"progression"`` (the walking direction).
        distal : str or list of str
            The distal segment's markers, as ``proximal``.
        proximal_axes, distal_axes : str or pair of str, optional
            For three markers: the axis A lies on and the plane P lies in,
            ``"z,x"`` or ``("z", "x")`` (the CLI's ``--proximal-axes``).
        degrees : bool
            Angles in degrees (velocity in degrees per second).
        continuous : bool
            Each frame's solution nearest the previous present frame's.
        velocity : bool
            Also the joint angular velocity (central differences; needs
            every frame's time).
        strict : bool
            A frame whose markers fix no segment frame is an error instead
            of a missing row.

        Returns
        -------
        JointAngles

        Raises
        ------
        KeyError
            A marker not in the trial (the message names the closest).
        ValueError
            An unknown preset or sequence, a bad marker list or axes, no
            walking direction for ``"progression"``, with ``strict`` a
            refused frame, with ``velocity`` a frame without a time.

        Examples
        --------
        A segment turned 30 degrees about the lab's z axis, then missing:

        >>> import numpy as np, rotseq
        >>> c, s = np.cos(np.pi / 6), np.sin(np.pi / 6)
        >>> frame = [[0, 0, 0], [c, s, 0], [-s, c, 0], [0, 0, 1]]
        >>> points = np.array([frame, np.full((4, 3), np.nan)])
        >>> trial = rotseq.Trial(["O", "X", "Y", "Z"], points, [1, 2], [0.0, 0.01])
        >>> ja = trial.joint_angles(sequence="ZXY", proximal="lab", distal="O,X,Y,Z", degrees=True)
        >>> ja.names, np.round(ja.angles[0], 9).tolist(), ja.lock.tolist()
        (('a1', 'a2', 'a3'), [30.0, 0.0, 0.0], ['none', 'missing'])
        """
        if proximal is None or distal is None:
            raise ValueError("give proximal= and distal= (marker lists, or 'lab'/'progression' for proximal)")
        p = _marker_list(proximal, "proximal")
        d = _marker_list(distal, "distal")
        pa = _axes(proximal_axes, "proximal_axes")
        da = _axes(distal_axes, "distal_axes")
        wanted = _rotseq.request_markers(p, pa, d, da)
        cols = [self._index(m) for m in wanted]
        (
            names,
            seq,
            angles,
            locked,
            missing,
            lock,
            w,
            refused,
            summary,
        ) = _rotseq.run_joint(
            wanted,
            np.ascontiguousarray(self.points[:, cols, :]),
            self.frame,
            self.time,
            preset,
            sequence,
            p,
            pa,
            d,
            da,
            bool(degrees),
            bool(continuous),
            bool(velocity),
            bool(strict),
        )
        return JointAngles(
            angles,
            tuple(names),  # type: ignore[arg-type]
            seq,
            locked,
            missing,
            np.asarray(lock, dtype=str),
            self.frame.copy(),
            self.time.copy(),
            None if w is None else np.ascontiguousarray(w[:, :3]),
            None if w is None else np.ascontiguousarray(w[:, 3:]),
            [tuple(r) for r in refused],  # type: ignore[misc]
            list(summary),
            preset.lower() if preset else None,
            bool(degrees),
            bool(continuous),
        )


def read_trial(path: PathLike, rate: Optional[float] = None) -> Trial:
    """Every marker of a C3D, CSV or TRC file, through the bounded readers
    ``rotseq joint-angles`` uses (which one by the extension and the first
    bytes).

    Parameters
    ----------
    path : str or os.PathLike
        The file.
    rate : float, optional
        Frames per second for a CSV without a ``time`` column (as the CLI's
        ``--rate``); C3D and TRC files carry their own.

    Returns
    -------
    Trial

    Raises
    ------
    FileNotFoundError
        No such file.
    OSError
        Another read failure.
    ValueError
        Not a readable trajectory file (the reader's one-line message), or
        a rate that is not finite and positive.

    Examples
    --------
    >>> import os, tempfile, rotseq
    >>> d = tempfile.mkdtemp()
    >>> path = os.path.join(d, "t.csv")
    >>> with open(path, "w") as f:
    ...     _ = f.write("frame,time,A_x,A_y,A_z\\n1,0,1,2,3\\n2,0.01,1,2,4\\n")
    >>> t = rotseq.read_trial(path)
    >>> t.labels, t["A"].tolist(), t.first_frame
    (['A'], [[1.0, 2.0, 3.0], [1.0, 2.0, 4.0]], 1)
    """
    p = os.fspath(path)
    labels, points, frame, time, r = _rotseq.read_trial(p, None if rate is None else float(rate))
    return Trial(labels, points, frame, time, r, p)


def plug_in_gait(
    path: Union[PathLike, Trial], degrees: bool = True, continuous: bool = False
) -> Dict[str, NDArray[np.float64]]:
    """Vicon's Plug-in Gait angle outputs, every one whose segments are in
    the trial: the numbers of ``rotseq joint-angles FILE --model
    plug-in-gait``.

    Each output is a preset of :func:`presets` (``LHipAngles`` is
    ``pig-left-hip``, ...) run on the model's bone markers (``PELO``,
    ``PELA``, ``PELL``, ``PELP``, ``RFEO``, ...; the pelvis against the
    progression frame), with Vicon's names, order of components (x
    sagittal, y frontal, z transverse) and clinical signs.

    Parameters
    ----------
    path : str, os.PathLike or Trial
        A C3D, CSV or TRC file (read as the CLI reads it for the model), or
        a trial already read with :func:`read_trial`.
    degrees : bool, default True
        Angles in degrees (the CLI's ``--degrees``), else radians.
    continuous : bool, default False
        Make each output's series continuous (the CLI's ``--continuous``).

    Returns
    -------
    dict of str to ndarray (frames, 3) of float64
        ``{name: angles}`` in Vicon's order (``LHipAngles``,
        ``RHipAngles``, ``LKneeAngles``, ...), one row per frame of the
        trial, columns x, y, z; NaN in a frame where a segment's markers
        are missing or fix no frame (where the CLI leaves the cells
        empty). An output whose markers the trial lacks is left out.

    Raises
    ------
    FileNotFoundError
        No such file.
    OSError
        Another read failure.
    ValueError
        Not a readable trajectory file (the reader's one-line message).

    Examples
    --------
    A pelvis and a right femur on the lab axes, then the femur turned 30
    degrees about the pelvis's lateral (y) axis, its knee end backwards:
    30 degrees of hip extension, which Vicon's sign makes -30 flexion.

    >>> import os, tempfile
    >>> import numpy as np, rotseq
    >>> def segment(r):  # origin, then a point on x, y and z
    ...     return [0, 0, 0, *(100 * r[:, 0]), *(100 * r[:, 1]), *(100 * r[:, 2])]
    >>> c, s = np.cos(np.radians(30)), np.sin(np.radians(30))
    >>> turned = np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])
    >>> columns = [f"{m}{k}_{a}" for m in ("PEL", "RFE") for k in "OALP" for a in "xyz"]
    >>> path = os.path.join(tempfile.mkdtemp(), "hip.csv")
    >>> with open(path, "w") as f:
    ...     _ = f.write(",".join(["frame", "time", *columns]) + "\\n")
    ...     for frame, femur in ((1, np.eye(3)), (2, turned)):
    ...         row = [frame, (frame - 1) / 100, *segment(np.eye(3)), *segment(femur)]
    ...         _ = f.write(",".join(map(str, row)) + "\\n")
    >>> angles = rotseq.plug_in_gait(path)
    >>> list(angles)
    ['RHipAngles', 'LPelvisAngles', 'RPelvisAngles']
    >>> angles["RHipAngles"].shape
    (2, 3)
    >>> float(angles["RHipAngles"][1, 0].round(9))
    -30.0
    >>> bool(np.allclose(angles["RHipAngles"], [[0, 0, 0], [-30, 0, 0]], rtol=0, atol=1e-9))
    True
    >>> trial = rotseq.read_trial(path)  # the same from a trial already read
    >>> all(np.array_equal(a, angles[k]) for k, a in rotseq.plug_in_gait(trial).items())
    True
    """
    if isinstance(path, Trial):
        pairs = _rotseq.plug_in_gait_arrays(
            path.labels, path.points, path.frame, path.time, bool(degrees), bool(continuous)
        )
    else:
        pairs = _rotseq.plug_in_gait_file(os.fspath(path), bool(degrees), bool(continuous))
    return dict(pairs)


class SegmentFrames(NamedTuple):
    """What :func:`segment_frames` returns with ``strict=False``.

    - ``frames``: (N, 3, 3), NaN matrices where a marker is missing or the
      markers fix no rotation.
    - ``refused``: one ``(index, reason)`` per frame the geometry refused
      (0-based index; a missing marker is not a refusal).
    """

    frames: NDArray[np.float64]
    refused: List[Tuple[int, str]]


def _f64(a: ArrayLike, name: str) -> NDArray[np.float64]:
    x = np.asarray(a)
    if x.dtype.kind not in "biuf":
        raise TypeError(f"{name}: expected real numbers, got an array of dtype {x.dtype}")
    return np.ascontiguousarray(x, dtype=np.float64)


@overload
def segment_frames(
    origin: ArrayLike,
    x: ArrayLike,
    y: ArrayLike,
    z: Optional[ArrayLike] = ...,
    *,
    axes: Axes = ...,
    strict: Literal[True] = ...,
) -> NDArray[np.float64]: ...
@overload
def segment_frames(
    origin: ArrayLike,
    x: ArrayLike,
    y: ArrayLike,
    z: Optional[ArrayLike] = ...,
    *,
    axes: Axes = ...,
    strict: Literal[False],
) -> SegmentFrames: ...
def segment_frames(
    origin: ArrayLike,
    x: ArrayLike,
    y: ArrayLike,
    z: Optional[ArrayLike] = None,
    *,
    axes: Axes = None,
    strict: bool = True,
) -> Union[NDArray[np.float64], SegmentFrames]:
    """Segment rotations (N, 3, 3) from marker positions (N, 3) per frame,
    by the CLI's segment constructions (``rotseq_mocap::segment_frame``).

    Parameters
    ----------
    origin, x, y, z : array_like (N, 3)
        Four markers (no ``axes``): the segment's origin and one point on
        each of its positive axes (Plug-in Gait's O, A, L, P). The rotation
        is the nearest one (polar decomposition) to the three normalised
        directions from the origin.
    origin, x, y : array_like (N, 3)
        Three markers O, A, P with ``axes`` (``z`` not given): A on the
        first axis, P in the plane of both axes on the second's positive
        side; completed by cross products.
    axes : str or pair of str, optional
        For three markers: ``"z,x"`` or ``("z", "x")``, as the CLI's
        ``--proximal-axes``.
    strict : bool
        True (the default): a frame whose markers fix no rotation raises
        ``ValueError`` naming it. False: such a frame is a NaN matrix, and
        the result is a :class:`SegmentFrames` ``(frames, refused)`` that
        lists each with its reason, as the CLI keeps such a row empty and
        reports it.

    Returns
    -------
    ndarray (N, 3, 3), or SegmentFrames with ``strict=False``
        Columns: the segment's axes i, j, k in lab coordinates, as
        :func:`joint_angles` takes them. A frame where any coordinate of
        any marker is NaN (a missing marker) is a NaN matrix in both modes.

    Raises
    ------
    ValueError
        Shapes other than (N, 3) or different N; ``axes`` with four
        markers or without three; bad axes; with ``strict``, a frame whose
        markers fix no rotation (a marker on the origin, collinear markers,
        directions far from perpendicular, a left-handed triple, an
        infinite coordinate).

    Examples
    --------
    >>> import numpy as np, rotseq
    >>> o, a, p = np.zeros((2, 3)), np.array([[0, 0, 1.0]] * 2), np.array([[1.0, 0, 0], [0, 0, 0]])
    >>> frames, refused = rotseq.segment_frames(o, a, p, axes="z,x", strict=False)
    >>> np.round(frames[0], 12).tolist() == np.eye(3).tolist(), refused[0][0]
    (True, 1)
    """
    names = ("origin", "x", "y", "z")
    given = [origin, x, y] + ([] if z is None else [z])
    markers = [_f64(a, n) for a, n in zip(given, names)]
    out, refused = _rotseq.segment_frames(markers, _axes(axes, "axes"), bool(strict))
    if strict:
        return out
    return SegmentFrames(out, [tuple(r) for r in refused])  # type: ignore[misc]
