"""Trials in Python: read_trial, Trial.joint_angles against the CLI's CSV
to the last bit, presets, pickling, pandas, and lenient three-marker
segment frames."""

import os
import pickle
import subprocess
from pathlib import Path
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple

import numpy as np
import pytest
from numpy.typing import NDArray

import rotseq

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT / "tests" / "data"
GAIT = DATA / "c3d-org-sample03" / "gait-pig-nz.c3d"
ARM = DATA / "arm-at-rest.csv"
TRC_MM = DATA / "opensim" / "walk-mm.trc"
TRC_M = DATA / "opensim" / "walk-m.trc"


def cli() -> str:
    """The CLI binary: $ROTSEQ_CLI, else the debug build. Missing is a
    failure: this file's point is the comparison with it."""
    exe = os.environ.get("ROTSEQ_CLI", str(ROOT / "target" / "debug" / "rotseq"))
    if not Path(exe).is_file():
        pytest.fail(f"no CLI binary at {exe}: build it with `cargo build -p rotseq-cli` or set ROTSEQ_CLI")
    return exe


def bone(p: str) -> str:
    return ",".join(p + s for s in "OALP")


def cli_csv(args: Sequence[str]) -> Tuple[List[str], List[List[str]], str]:
    """`rotseq joint-angles ARGS` parsed: (columns, rows of cells)."""
    out = subprocess.run([cli(), "joint-angles", *args], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    lines = out.stdout.splitlines()
    return lines[0].split(","), [line.split(",") for line in lines[1:]], out.stderr


def num(cell: str) -> float:
    return float(cell) if cell != "" else np.nan


# (file, rate, keyword arguments): presets left and right, a reference
# frame, a bare sequence, three-marker segments, a CSV with missing rows
# and a TRC with a missing marker.
CASES: List[Tuple[Path, Optional[float], Dict[str, Any]]] = [
    (GAIT, None, dict(preset="pig-right-hip", proximal=bone("PEL"), distal=bone("RFE"))),
    (GAIT, None, dict(preset="pig-left-hip", proximal=bone("PEL"), distal=bone("LFE"))),
    (GAIT, None, dict(preset="pig-right-knee", proximal=bone("RFE"), distal=bone("RTI"))),
    (GAIT, None, dict(preset="pig-left-knee", proximal=bone("LFE"), distal=bone("LTI"))),
    (GAIT, None, dict(preset="pig-right-pelvis", proximal="progression", distal=bone("PEL"))),
    (GAIT, None, dict(preset="pig-left-pelvis", proximal="progression", distal=bone("PEL"))),
    (GAIT, None, dict(sequence="ZXY", proximal="lab", distal=["LTIO", "LTIA", "LTIL", "LTIP"])),
    (
        GAIT,
        None,
        dict(
            preset="hip",
            proximal="PELO,PELA,PELP",
            proximal_axes="x,z",
            distal=["RFEO", "RFEL", "RFEA"],
            distal_axes=("y", "x"),
        ),
    ),
    (ARM, None, dict(preset="thoracohumeral", proximal="THXO,THXX,THXY,THXZ", distal="HUMO,HUMX,HUMY,HUMZ")),
    (TRC_MM, None, dict(sequence="yxz", proximal="lab", distal="SACR,LASI,RASI", distal_axes="y,x")),
]


def cli_args(
    path: Path, rate: Optional[float], kw: Dict[str, Any], degrees: bool, continuous: bool, velocity: bool
) -> List[str]:
    args = [str(path)]
    for k in ("preset", "sequence", "proximal", "distal", "proximal_axes", "distal_axes"):
        v = kw.get(k)
        if v is None:
            continue
        if not isinstance(v, str):
            v = ",".join(v)
        args += ["--" + k.replace("_", "-"), v]
    if rate is not None:
        args += ["--rate", str(rate)]
    for flag, on in (("--degrees", degrees), ("--continuous", continuous), ("--velocity", velocity)):
        if on:
            args.append(flag)
    return args


@pytest.mark.parametrize("case", range(len(CASES)))
@pytest.mark.parametrize("degrees,continuous,velocity", [(True, False, False), (False, True, True), (True, True, True)])
def test_joint_angles_equal_the_cli_to_the_last_bit(case: int, degrees: bool, continuous: bool, velocity: bool) -> None:
    path, rate, kw = CASES[case]
    columns, rows, stderr = cli_csv(cli_args(path, rate, kw, degrees, continuous, velocity))
    ja = rotseq.read_trial(path, rate=rate).joint_angles(
        **kw, degrees=degrees, continuous=continuous, velocity=velocity
    )
    assert list(ja.columns) == columns
    assert ja.names == tuple(columns[2:5])
    assert len(ja) == len(rows)
    def cell(j: int) -> NDArray[np.float64]:
        return np.array([num(r[j]) for r in rows])

    assert np.array_equal(ja.frame, np.array([int(r[0]) for r in rows]))
    assert np.array_equal(ja.time, cell(1), equal_nan=True)
    for k in range(3):
        # Exact: the CSV holds shortest round-trip digits of the same f64.
        assert np.array_equal(ja.angles[:, k], cell(2 + k), equal_nan=True), columns[2 + k]
    assert list(ja.lock) == [r[5] for r in rows]
    assert np.array_equal(ja.missing, np.array([r[5] == "missing" for r in rows]))
    locked = np.array([r[5] not in ("none", "missing") for r in rows])
    assert np.array_equal(ja.locked, locked)
    if velocity:
        w = np.stack([cell(6 + k) for k in range(6)], axis=1)
        assert ja.velocity_distal is not None and ja.velocity_proximal is not None
        assert np.array_equal(ja.velocity_distal, w[:, :3], equal_nan=True)
        assert np.array_equal(ja.velocity_proximal, w[:, 3:], equal_nan=True)
    else:
        assert ja.velocity_distal is None and ja.velocity_proximal is None
    # The CLI's stderr is its summary lines (plus nothing else here).
    for line in ja.summary:
        assert line in stderr


def test_the_comparison_sees_missing_rows_and_locks() -> None:
    # The cases are not all trivially clean: the CSV trial has missing
    # rows and locked rows, the TRC one a missing marker.
    arm = rotseq.read_trial(ARM).joint_angles(**CASES[8][2])
    assert arm.missing.sum() == 5 and arm.locked.sum() > 0
    trc = rotseq.read_trial(TRC_MM).joint_angles(**CASES[9][2])
    assert trc.missing.sum() >= 1 and not trc.missing.all()


def test_read_trial_c3d() -> None:
    t = rotseq.read_trial(GAIT)
    labels, points, rate = rotseq.read_c3d(GAIT)
    assert t.labels == labels and t.rate == rate == 120.0
    assert np.array_equal(t.points, points, equal_nan=True)
    assert t.points.shape == (301, 85, 3) and len(t) == 301
    assert t.first_frame == 300 and t.frame[-1] == 600
    assert np.array_equal(t.time, (t.frame - 1) / 120.0)
    assert np.array_equal(t["LASI"], points[:, labels.index("LASI")], equal_nan=True)
    assert np.array_equal(t[" lasi"], t["LASI"], equal_nan=True)
    assert "lasi" in t and "LASSI" not in t
    with pytest.raises(KeyError, match="'LASSI' is not a marker of the trial; closest: .*LASI"):
        t["LASSI"]
    with pytest.raises(KeyError, match="closest: .*RFEO"):
        t.joint_angles("hip", proximal=bone("PEL"), distal="RFE0,RFEA,RFEL,RFEP")
    r = repr(t)
    assert r.startswith("<Trial gait-pig-nz.c3d: 301 frames from frame 300 at 120 Hz, 85 markers (") and r.endswith(", ...)>")


def test_read_trial_csv_and_trc(tmp_path: Path) -> None:
    t = rotseq.read_trial(ARM)
    assert t.labels[:2] == ["THXO", "THXX"] and t.points.shape[1] == len(t.labels) == 8
    assert t.first_frame == 1 and t.rate is None
    assert np.isnan(t["HUMX"][44:49]).all() and not np.isnan(t["HUMX"][43]).any()
    assert np.array_equal(rotseq.read_trial(ARM, rate=50).time, t.time)
    mm, m = rotseq.read_trial(TRC_MM), rotseq.read_trial(TRC_M)
    assert mm.labels == m.labels == ["LASI", "RASI", "SACR"]
    assert mm.first_frame == 10 and mm.rate == m.rate == 100.0
    assert np.array_equal(mm.time, [0.09, 0.10, 0.11, 0.12])
    assert np.isnan(mm["SACR"][1]).all()
    # Units from the header: metres read as millimetres.
    assert np.allclose(m.points, mm.points, equal_nan=True, rtol=1e-12)
    with pytest.raises(ValueError, match="rate"):
        rotseq.read_trial(ARM, rate=0)
    with pytest.raises(FileNotFoundError):
        rotseq.read_trial(DATA / "no-such.c3d")
    bad = tmp_path / "text.c3d"
    bad.write_text("frame,A_x\n")
    with pytest.raises(ValueError, match="named `.c3d` but its second byte"):
        rotseq.read_trial(bad)


def test_csv_without_times_needs_a_rate_for_velocity(tmp_path: Path) -> None:
    f = tmp_path / "no-time.csv"
    lines = ARM.read_text().splitlines()
    rows = [line for line in lines if not line.startswith("#")]
    head = rows[0].split(",")
    keep = [i for i, h in enumerate(head) if h != "time"]
    f.write_text("\n".join(",".join(r.split(",")[i] for i in keep) for r in rows) + "\n")
    kw = CASES[8][2]
    with pytest.raises(ValueError, match=r"velocity=True needs the time of every frame: give read_trial\(..., rate=HZ\)"):
        rotseq.read_trial(f).joint_angles(**kw, velocity=True)
    with_rate = rotseq.read_trial(f, rate=50).joint_angles(**kw, velocity=True)
    _, cli_rows, _ = cli_csv([str(f), "--rate", "50", "--velocity"] + cli_args(ARM, None, kw, False, False, False)[1:])
    assert with_rate.velocity_distal is not None
    assert np.array_equal(with_rate.velocity_distal[:, 0], np.array([num(r[6]) for r in cli_rows]), equal_nan=True)


def test_errors_name_the_python_keywords() -> None:
    t = rotseq.read_trial(GAIT)
    with pytest.raises(ValueError, match="unknown preset `nosuch`; presets: hip, knee"):
        t.joint_angles("nosuch", proximal=bone("PEL"), distal=bone("RFE"))
    with pytest.raises(ValueError, match="not both"):
        t.joint_angles("hip", sequence="ZXY", proximal=bone("PEL"), distal=bone("RFE"))
    with pytest.raises(ValueError, match="with proximal_axes AXIS,PLANE"):
        t.joint_angles("hip", proximal="PELO,PELA,PELP", distal=bone("RFE"))
    with pytest.raises(ValueError, match="proximal_axes is for a three-marker segment; proximal lab"):
        t.joint_angles("hip", proximal="lab", proximal_axes="z,x", distal=bone("RFE"))
    with pytest.raises(ValueError, match="give proximal= and distal="):
        t.joint_angles("hip")
    with pytest.raises(ValueError, match=r"strict=True"):
        rotseq.Trial(["A", "B", "C", "D"], np.zeros((2, 4, 3)), [1, 2], [0.0, 0.1]).joint_angles(
            "hip", proximal="lab", distal="A,B,C,D", strict=True
        )


def test_presets_are_the_clis() -> None:
    out = subprocess.run([cli(), "joint-angles", "--help"], capture_output=True, text=True, check=True).stdout
    section = out.split("Gait, with its clinical signs):\n")[1].split("\n\n")[0]
    listed = [line.split()[:2] for line in section.splitlines()]
    ps = rotseq.presets()
    assert [[p.name, p.sequence] for p in ps] == listed
    assert all(p.description in section for p in ps)
    # Names as the CLI's columns, signs as its "reports a1, -a2, -a3".
    pl = {p.name: p for p in ps}["pig-left-knee"]
    columns, _, _ = cli_csv([str(GAIT), "--preset", pl.name, "--proximal", bone("LFE"), "--distal", bone("LTI")])
    assert pl.names == tuple(columns[2:5]) and pl.signs == (1.0, -1.0, -1.0)


def test_pickle_repr_and_pandas() -> None:
    t = rotseq.read_trial(GAIT)
    t2 = pickle.loads(pickle.dumps(t))
    assert t2.labels == t.labels and t2.rate == t.rate and t2.first_frame == t.first_frame
    assert np.array_equal(t2.points, t.points, equal_nan=True) and np.array_equal(t2.time, t.time)
    ja = t.joint_angles("pig-left-hip", proximal=bone("PEL"), distal=bone("LFE"), degrees=True, velocity=True)
    assert pickle.loads(pickle.dumps(ja)) == ja
    assert ja != t.joint_angles("pig-right-hip", proximal=bone("PEL"), distal=bone("RFE"), degrees=True, velocity=True)
    assert repr(ja) == (
        "<JointAngles preset 'pig-left-hip' (flexion, adduction, internal_rotation): "
        f"301 rows, {int(ja.missing.sum())} missing, 0 locked; degrees, velocity>"
    )
    try:
        import pandas as pd  # optional for users, required here: to_pandas is tested, not skipped
    except ImportError:
        pytest.fail("pandas is not installed: the to_pandas test needs pip install pandas in the test venv")

    df = ja.to_pandas()
    assert df.index.name == "frame" and list(df.columns) == list(ja.columns[1:])
    assert np.array_equal(df["adduction"].to_numpy(), ja.angles[:, 1], equal_nan=True)
    assert ja.velocity_proximal is not None
    assert np.array_equal(df["w_proximal_z"].to_numpy(), ja.velocity_proximal[:, 2], equal_nan=True)
    assert isinstance(df, pd.DataFrame)


def test_to_pandas_without_pandas_says_what_to_install(monkeypatch: pytest.MonkeyPatch) -> None:
    import builtins

    real = builtins.__import__

    def no_pandas(name: str, *a: Any, **k: Any) -> Any:
        if name == "pandas":
            raise ImportError("No module named 'pandas'")
        return real(name, *a, **k)

    ja = rotseq.read_trial(TRC_MM).joint_angles(**CASES[9][2])
    monkeypatch.setattr(builtins, "__import__", no_pandas)
    with pytest.raises(ImportError, match="pip install pandas"):
        ja.to_pandas()


def test_lenient_segment_frames_report_refused_frames() -> None:
    n = 5
    o = np.zeros((n, 3))
    x = np.tile([1.0, 0, 0], (n, 1))
    y = np.tile([0, 1.0, 0], (n, 1))
    z = np.tile([0, 0, 1.0], (n, 1))
    x[1] = o[1]  # on the origin: no x direction
    y[3] = np.nan  # missing: not a refusal
    with pytest.raises(ValueError, match=r"segment_frames: frame 1: .*coincides with its origin.*strict=False"):
        rotseq.segment_frames(o, x, y, z)
    frames, refused = rotseq.segment_frames(o, x, y, z, strict=False)
    assert [r[0] for r in refused] == [1] and "coincides" in refused[0][1]
    assert np.isnan(frames[[1, 3]]).all()
    assert np.array_equal(frames[[0, 2, 4]], np.broadcast_to(np.eye(3), (3, 3, 3)))
    # Missing frames and refused ones become missing joint angles.
    d = rotseq.joint_angles(np.eye(3), frames, "ZXY")
    assert np.isnan(d.angles[[1, 3]]).all() and np.array_equal(d.angles[[0, 2, 4]], np.zeros((3, 3)))


def test_three_marker_segments_as_the_cli_builds_them() -> None:
    rng = np.random.default_rng(3)
    t = rotseq.read_trial(GAIT)
    o, a, p = t["PELO"], t["PELA"], t["PELP"]
    three = rotseq.segment_frames(o, a, p, axes="x,z")
    # The pelvis joint angles from these frames vs the pipeline's (lab
    # proximal): the same construction, so the same up to the last bits of
    # the two decompositions.
    ja = t.joint_angles(sequence="ZXY", proximal="lab", distal="PELO,PELA,PELP", distal_axes="x,z")
    d = rotseq.joint_angles(np.eye(3), three, "ZXY")
    ok = ~ja.missing
    assert np.allclose(d.angles[ok], ja.angles[ok], atol=1e-12, rtol=0)
    assert np.isnan(d.angles[~ok]).all()
    # An exact axis frame: three markers give the same matrix as four.
    r = rotseq.compose(rng.uniform(-1, 1, (4, 3)), "ZXY")
    oo = rng.uniform(-100, 100, (4, 3))
    ex, ey, ez = (oo + 50 * r[:, :, k] for k in range(3))
    four = rotseq.segment_frames(oo, ex, ey, ez)
    assert np.allclose(rotseq.segment_frames(oo, ex, ey, axes=("x", "y")), four, atol=1e-12)
    assert np.allclose(rotseq.segment_frames(oo, ez, ex, axes="z,x"), four, atol=1e-12)
    with pytest.raises(ValueError, match="axes is for three markers"):
        rotseq.segment_frames(oo, ex, ey, ez, axes="x,y")
    with pytest.raises(ValueError, match="three markers"):
        rotseq.segment_frames(oo, ex, ey)
    with pytest.raises(ValueError, match="the two axes must differ"):
        rotseq.segment_frames(oo, ex, ey, axes="x,x")


def test_a_single_proximal_broadcasts() -> None:
    rng = np.random.default_rng(5)
    d = rotseq.compose(rng.uniform(-1, 1, (6, 3)), "ZXY")
    p = rotseq.compose([0.2, -0.1, 0.4], "ZXY")
    full = rotseq.joint_angles(np.repeat(p[None], 6, axis=0), d, "ZXY")
    for single in (p, p[None]):
        got = rotseq.joint_angles(single, d, "ZXY", continuous=True)
        assert np.array_equal(got.angles, rotseq.joint_angles(np.repeat(p[None], 6, axis=0), d, "ZXY", continuous=True).angles)
        assert np.array_equal(rotseq.joint_angles(single, d, "ZXY").angles, full.angles)
    with pytest.raises(ValueError, match="differ in shape"):
        rotseq.joint_angles(np.repeat(p[None], 2, axis=0), d, "ZXY")
