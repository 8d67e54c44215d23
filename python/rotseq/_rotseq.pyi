"""Type stubs of the native module rotseq._rotseq (Rust, PyO3). The public,
documented API is in rotseq/__init__.py; these are its building blocks,
which take NumPy arrays the Python layer has already converted."""

from typing import Any, List, Literal, Tuple

import numpy as np
from numpy.typing import NDArray

_Floats = NDArray[Any]
_Pair = Tuple[NDArray[Any], NDArray[Any]]

SEQUENCES: List[str]
FORMS: List[str]
DEFAULT_TOLERANCE_F64: float
DEFAULT_TOLERANCE_F32: float
LOCK_THRESHOLD_F64: float
LOCK_THRESHOLD_F32: float
PARALLEL_MIN: int

class RotationError(ValueError):
    """A matrix is not a rotation (NaN or infinite entry, reflection, or not
    orthonormal to within the tolerance); the message names its index."""

def decompose(
    m: _Floats,
    seq: str,
    form: str,
    degrees: bool,
    strategy: str = "auto",
    continuous: bool = False,
) -> Tuple[_Floats, NDArray[np.bool_], _Floats]: ...
def compose(angles: _Floats, seq: str, form: str, degrees: bool) -> _Floats: ...
def joint_angles(
    proximal: _Floats,
    distal: _Floats,
    seq: str,
    form: str,
    degrees: bool,
    continuous: bool = False,
) -> Tuple[_Floats, NDArray[np.bool_], _Floats]: ...
def nearest_rotation(m: _Floats) -> _Floats: ...
def angular_velocity(
    angles: _Floats, rates: _Floats, seq: str, form: str, degrees: bool
) -> _Pair: ...
def angular_acceleration(
    angles: _Floats,
    rates: _Floats,
    accelerations: _Floats,
    seq: str,
    form: str,
    degrees: bool,
) -> _Pair: ...
def angle_rates(
    angles: _Floats, omega: _Floats, seq: str, form: str, degrees: bool, fixed: bool = False
) -> Tuple[NDArray[Any], NDArray[np.bool_]]: ...
def sequence_case(seq: str) -> Tuple[str, Literal["upper", "lower", "mixed"]]: ...
def formula(seq: str, form: str, format: str) -> str: ...
def simd_level() -> Literal["avx512", "avx2-fma", "scalar"]: ...
def read_c3d(path: str) -> Tuple[List[str], NDArray[np.float64], float, int]: ...

# The trial pipeline (src/trial.rs) and segment frames (src/mocap.rs);
# the public API is rotseq/_trial.py.
from typing import Optional as _Optional

def segment_frames(
    markers: List[NDArray[np.float64]],
    axes: _Optional[str],
    strict: bool,
) -> Tuple[NDArray[np.float64], List[Tuple[int, str]]]: ...
def read_trial(
    path: str, rate: _Optional[float] = None
) -> Tuple[
    List[str],
    NDArray[np.float64],
    NDArray[np.int64],
    NDArray[np.float64],
    _Optional[float],
]: ...
def request_markers(
    proximal: str,
    proximal_axes: _Optional[str],
    distal: str,
    distal_axes: _Optional[str],
) -> List[str]: ...
def run_joint(
    labels: List[str],
    points: NDArray[np.float64],
    frames: NDArray[np.int64],
    times: NDArray[np.float64],
    preset: _Optional[str],
    sequence: _Optional[str],
    proximal: str,
    proximal_axes: _Optional[str],
    distal: str,
    distal_axes: _Optional[str],
    degrees: bool,
    continuous: bool,
    velocity: bool,
    strict: bool,
) -> Tuple[
    List[str],
    str,
    NDArray[np.float64],
    NDArray[np.bool_],
    NDArray[np.bool_],
    List[str],
    _Optional[NDArray[np.float64]],
    List[Tuple[int, str, str]],
    List[str],
]: ...
def presets() -> List[
    Tuple[str, str, List[str], List[float], str, str, str]
]: ...
def closest_labels(label: str, labels: List[str]) -> List[str]: ...
def plug_in_gait_file(
    path: str, degrees: bool, continuous: bool
) -> List[Tuple[str, NDArray[np.float64]]]: ...
def plug_in_gait_arrays(
    labels: List[str],
    points: NDArray[np.float64],
    frames: NDArray[np.int64],
    times: NDArray[np.float64],
    degrees: bool,
    continuous: bool,
) -> List[Tuple[str, NDArray[np.float64]]]: ...
