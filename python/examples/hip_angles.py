"""Right hip angles of the c3d.org gait sample, typed as a user's script:
read the C3D, build the pelvis and femur frames from Plug-in Gait's bone
markers, decompose the joint rotation with continuity, and get the hip's
angular velocity from the angle rates. `mypy --strict` checks this file in
CI (scripts/ci/python_checks.sh), and CI runs it.

Usage: python python/examples/hip_angles.py [path/to/trial.c3d]
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import List

import numpy as np
from numpy.typing import NDArray

import rotseq

SAMPLE = Path(__file__).resolve().parents[2] / "tests" / "data" / "c3d-org-sample03" / "gait-pig-nz.c3d"
# Plug-in Gait's right hip: Y-X-Z frame-intrinsic, flexion sign reversed.
RIGHT_HIP_SIGNS = np.array([-1.0, 1.0, 1.0])


def bone(c3d: rotseq.C3d, prefix: str) -> List[NDArray[np.float64]]:
    """The origin and the three axis markers (O, A, L, P) of one segment."""
    return [c3d[prefix + s] for s in "OALP"]


def main(path: Path) -> None:
    c3d = rotseq.read_c3d(path)
    pelvis = rotseq.segment_frames(*bone(c3d, "PEL"))
    femur = rotseq.segment_frames(*bone(c3d, "RFE"))
    hip = rotseq.joint_angles(pelvis, femur, "YXZ", degrees=True, continuous=True)
    angles: NDArray[np.floating] = hip.angles * RIGHT_HIP_SIGNS
    present = ~np.isnan(angles).any(axis=-1)
    vicon = c3d["RHipAngles"]
    worst = float(np.nanmax(np.abs(angles - vicon)))
    print(f"{path.name}: {int(present.sum())} of {len(angles)} frames from frame {c3d.first_frame}, "
          f"{c3d.rate:g} Hz; right hip vs Vicon's RHipAngles: {worst:.2e} degrees at most")
    # Angular velocity of the femur relative to the pelvis (deg/s), from
    # the rates of the unsigned angles (central differences).
    rates = np.gradient(hip.angles, 1.0 / c3d.rate, axis=0)
    omega_moving, _ = rotseq.angular_velocity(hip.angles, rates, "YXZ", degrees=True)
    peak = float(np.nanmax(np.linalg.norm(omega_moving, axis=-1)))
    print(f"peak hip angular velocity: {peak:.0f} deg/s")


if __name__ == "__main__":
    main(Path(sys.argv[1]) if len(sys.argv) > 1 else SAMPLE)
