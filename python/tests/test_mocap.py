"""read_c3d, segment_frames and joint_angles on the c3d.org gait sample
(tests/data/c3d-org-sample03/gait-pig-nz.c3d), as the Rust tests use it
(mocap/tests/plug_in_gait.rs, cli/tests/joint_angles.rs): 301 frames
(300-600) at 120 Hz, Plug-in Gait's bone markers, and Vicon's own joint
angles stored as points, reproduced to 1e-3 degrees."""

from __future__ import annotations

from typing import Any, List, Tuple

from numpy.typing import ArrayLike, NDArray

from rotseq import FormName, SequenceName


import struct
from pathlib import Path

import numpy as np
import pytest

import rotseq

ROOT = Path(__file__).resolve().parents[2]
SAMPLE = ROOT / "tests" / "data" / "c3d-org-sample03" / "gait-pig-nz.c3d"
TOLERANCE_DEG = 1e-3

# mocap/src/presets.rs: Plug-in Gait's hip and knee are Y-X-Z
# frame-intrinsic (PigHip, PigKnee) with each side's clinical signs;
# mocap/tests/common/vicon.rs: the joints and their bone-marker prefixes.
JOINTS = [
    ("PEL", "RFE", "RHipAngles", [-1.0, 1.0, 1.0]),
    ("PEL", "LFE", "LHipAngles", [-1.0, -1.0, -1.0]),
    ("RFE", "RTI", "RKneeAngles", [1.0, 1.0, 1.0]),
    ("LFE", "LTI", "LKneeAngles", [1.0, -1.0, -1.0]),
]


@pytest.fixture(scope="module")
def sample() -> rotseq.C3d:
    return rotseq.read_c3d(SAMPLE)


def raw_points(path: Path) -> Tuple[int, float, NDArray[np.float64]]:
    """The points of a float, Intel C3D read straight from the header and
    the data section with `struct` (the C3D layout, independent of rotseq):
    (first frame, rate, points (frames, points, 3) with NaN where the
    residual word's top bit marks the point invalid)."""
    b = Path(path).read_bytes()
    words = struct.unpack("<256H", b[:512])
    param_block, signature = b[0], b[1]
    assert signature == 0x50
    assert b[(param_block - 1) * 512 + 3] == 84, "Intel processor"
    points, analog, first, last = words[1], words[2], words[3], words[4]
    scale = struct.unpack("<f", b[12:16])[0]
    assert scale < 0, "float data"
    data_start = (words[8] - 1) * 512
    rate = struct.unpack("<f", b[20:24])[0]
    frames = last - first + 1
    stride = (4 * points + analog) * 4
    out = np.full((frames, points, 3), np.nan)
    for f in range(frames):
        row = np.frombuffer(b, "<f4", count=4 * points, offset=data_start + f * stride).reshape(points, 4)
        valid = (np.rint(row[:, 3]).astype(np.int64) & 0x8000) == 0
        out[f, valid] = row[valid, :3]
    return first, rate, out


def test_read_c3d_the_sample(sample: rotseq.C3d) -> None:
    labels, points, rate = sample
    assert isinstance(sample, rotseq.C3d)
    assert points.shape == (301, 85, 3) and points.dtype == np.float64
    assert rate == 120.0
    assert len(labels) == 85 == len(set(labels))
    for prefix in ["PEL", "RFE", "LFE", "RTI", "LTI"]:
        for s in "OALP":
            assert prefix + s in labels
    assert {"RHipAngles", "LHipAngles", "RKneeAngles", "LKneeAngles"} <= set(labels)


def test_read_c3d_equals_the_raw_data_section(sample: rotseq.C3d) -> None:
    labels, points, rate = sample
    first, raw_rate, raw = raw_points(SAMPLE)
    assert (first, raw_rate) == (300, 120.0)
    assert raw.shape == points.shape
    # Every coordinate, the missing ones (NaN) in the same places.
    assert np.array_equal(np.isnan(points), np.isnan(raw))
    assert np.isnan(points).any(), "the sample has missing points"
    assert np.array_equal(points[~np.isnan(points)], raw[~np.isnan(raw)])
    # A point is missing as a whole (all three coordinates).
    nan = np.isnan(points)
    assert np.array_equal(nan.any(axis=2), nan.all(axis=2))


def test_read_c3d_errors(tmp_path: Path) -> None:
    with pytest.raises(FileNotFoundError, match="nonexistent"):
        rotseq.read_c3d(tmp_path / "nonexistent.c3d")
    csv = ROOT / "tests" / "data" / "arm-at-rest.csv"
    with pytest.raises(ValueError, match="not a C3D file"):
        rotseq.read_c3d(csv)
    # A file cut inside its data section: the reader's one-line message.
    cut = tmp_path / "cut.c3d"
    b = SAMPLE.read_bytes()
    cut.write_bytes(b[: len(b) // 2])
    with pytest.raises(ValueError, match=r"^.*cut\.c3d.*truncated.*301 frames") as e:
        rotseq.read_c3d(cut)
    assert "\n" not in str(e.value)
    bad = tmp_path / "bad.c3d"
    bad.write_bytes(b[:1] + b"\x51" + b[2:])
    with pytest.raises(ValueError, match="signature"):
        rotseq.read_c3d(bad)


def bone(sample: rotseq.C3d, prefix: str) -> List[NDArray[np.float64]]:
    labels, points, _ = sample
    return [points[:, labels.index(prefix + s)] for s in "OALP"]


@pytest.mark.parametrize("proximal,distal,vicon,signs", JOINTS)
def test_joint_angles_reproduce_vicon(sample: rotseq.C3d, proximal: str, distal: str, vicon: str, signs: List[float]) -> None:
    labels, points, _ = sample
    rp = rotseq.segment_frames(*bone(sample, proximal))
    rd = rotseq.segment_frames(*bone(sample, distal))
    assert rp.shape == (301, 3, 3)
    j = rotseq.joint_angles(rp, rd, "YXZ", degrees=True)
    ours = j.angles * np.array(signs)
    theirs = points[:, labels.index(vicon)]
    assert not np.isnan(theirs).any() and not np.isnan(ours).any(), "every frame is valid"
    worst = np.abs(ours - theirs).max(axis=0)
    assert (worst <= TOLERANCE_DEG).all(), f"{vicon}: {worst}"
    assert not j.locked.any()
    # Continuity changes nothing on this trial (no angle near +-180).
    c = rotseq.joint_angles(rp, rd, "YXZ", degrees=True, continuous=True)
    assert np.array_equal(c.angles, j.angles)


def test_only_frame_intrinsic_reproduces_vicon(sample: rotseq.C3d) -> None:
    # The other forms of Y-X-Z miss by degrees: the match is not a
    # coincidence of small angles.
    labels, points, _ = sample
    proximal, distal, vicon, signs = JOINTS[0]
    rp = rotseq.segment_frames(*bone(sample, proximal))
    rd = rotseq.segment_frames(*bone(sample, distal))
    theirs = points[:, labels.index(vicon)]
    others: List[FormName] = ["frame-extrinsic", "vector-intrinsic", "vector-extrinsic"]
    for form in others:
        ours = rotseq.joint_angles(rp, rd, "YXZ", form, degrees=True).angles * np.array(signs)
        assert np.abs(ours - theirs).max() > 1.0, form


def test_segment_frames_geometry() -> None:
    rng = np.random.default_rng(3)
    n = 20
    from scipy.spatial.transform import Rotation  # type: ignore[import-untyped]

    r = Rotation.random(n, random_state=4).as_matrix()
    o = rng.normal(scale=100.0, size=(n, 3))
    # Points on each axis at different distances, with a little noise.
    x = o + 80.0 * r[:, :, 0]
    y = o + 50.0 * r[:, :, 1]
    z = o + 120.0 * r[:, :, 2]
    f = rotseq.segment_frames(o, x, y, z)
    assert f.shape == (n, 3, 3)
    assert np.abs(f - r).max() < 1e-12, "the axes are the columns"
    noisy = rotseq.segment_frames(o, x + rng.normal(scale=0.5, size=(n, 3)), y, z)
    assert np.abs(np.swapaxes(noisy, 1, 2) @ noisy - np.eye(3)).max() < 1e-12
    assert (np.linalg.det(noisy) > 0).all()
    # Any real dtype and strides: the same frames.
    assert np.array_equal(rotseq.segment_frames(o.tolist(), x, y[:, :], np.asfortranarray(z)), f)


def test_segment_frames_missing_markers_and_joint_angles() -> None:
    n = 6
    o = np.zeros((n, 3))
    x, y, z = np.eye(3)[0] + o, np.eye(3)[1] + o, np.eye(3)[2] + o
    x[2] = np.nan  # a missing marker (as read_c3d gives it)
    z[4, 1] = np.nan  # one coordinate is enough
    f = rotseq.segment_frames(o, x, y, z)
    assert np.isnan(f[[2, 4]]).all()
    assert np.array_equal(f[[0, 1, 3, 5]], np.repeat(np.eye(3)[None], 4, axis=0))
    # joint_angles: a NaN frame of either segment is a NaN row, not locked.
    turned = rotseq.compose(np.tile([0.3, 0.2, 0.1], (n, 1)), "YXZ")
    distal = np.swapaxes(turned, 1, 2)  # T_c = R_dist^T I = turned
    j = rotseq.joint_angles(f, distal, "YXZ")
    assert np.isnan(j.angles[[2, 4]]).all() and np.isnan(j.singularity_distance[[2, 4]]).all()
    assert not j.locked.any()
    assert np.abs(j.angles[[0, 1, 3, 5]] - [0.3, 0.2, 0.1]).max() < 1e-15
    j2 = rotseq.joint_angles(distal, f, "YXZ", continuous=True)
    assert np.isnan(j2.angles[[2, 4]]).all() and not np.isnan(j2.angles[[0, 1, 3, 5]]).any()
    # A matrix with only some NaN entries is still an error.
    partial = f.copy()
    partial[0, 0, 0] = np.nan
    with pytest.raises(rotseq.RotationError, match=r"^proximal matrix \(0,\)"):
        rotseq.joint_angles(partial, distal, "YXZ")


def test_continuity_skips_missing_frames() -> None:
    # a1 past +pi with a missing frame in the middle: the frame after the
    # gap is nearest the last present one.
    n = 30
    a = np.stack([np.linspace(2.8, 3.6, n), np.full(n, 0.2), np.full(n, 0.1)], axis=-1)
    tc = rotseq.compose(a, "ZXY")
    prox = np.repeat(np.eye(3)[None], n, 0)
    dist = np.swapaxes(tc, 1, 2)
    dist[10:14] = np.nan
    j = rotseq.joint_angles(prox, dist, "ZXY", continuous=True)
    present = np.ones(n, bool)
    present[10:14] = False
    assert np.isnan(j.angles[~present]).all()
    assert np.abs(j.angles[present] - a[present]).max() < 1e-12


@pytest.mark.parametrize(
    "which,point,pattern",
    [
        ("x", np.zeros(3), r"frame 3: .*coincides"),
        ("y", np.array([2.0, 0.0, 0.0]), r"frame 3: "),
        ("z", np.array([0.0, 0.0, -1.0]), r"frame 3: .*left-handed"),
        ("z", np.array([0.0, np.inf, 0.0]), r"frame 3: "),
    ],
)
def test_segment_frames_errors_name_the_frame(which: str, point: Any, pattern: str) -> None:
    n = 5
    m = {"o": np.zeros((n, 3)), "x": np.tile([1.0, 0, 0], (n, 1)), "y": np.tile([0, 1.0, 0], (n, 1)), "z": np.tile([0, 0, 1.0], (n, 1))}
    m[which][3] = point
    with pytest.raises(ValueError, match=r"^segment_frames: " + pattern):
        rotseq.segment_frames(m["o"], m["x"], m["y"], m["z"])


def test_segment_frames_shapes() -> None:
    a = np.zeros((4, 3))
    with pytest.raises(ValueError, match=r"x: .*\(4, 2\)"):
        rotseq.segment_frames(a, np.zeros((4, 2)), a, a)
    with pytest.raises(ValueError, match="differ in length"):
        rotseq.segment_frames(a, a, a, np.zeros((5, 3)))
    with pytest.raises(ValueError, match=r"origin: expected shape \(N, 3\)"):
        rotseq.segment_frames(np.zeros((2, 4, 3)), a, a, a)
    assert rotseq.segment_frames(*[np.zeros((0, 3))] * 4).shape == (0, 3, 3)
