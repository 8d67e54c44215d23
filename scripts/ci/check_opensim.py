"""rotseq's OpenSim files checked with OpenSim's own Python package (pip `opensim`).

Usage: check_opensim.py ROTSEQ OPENSIM_IO WORKDIR

ROTSEQ is the `rotseq` command-line tool, OPENSIM_IO the example
`cargo build -p rotseq-mocap --example opensim_io` builds
(mocap/examples/opensim_io.rs), WORKDIR a directory for the files made here.
Run by scripts/ci/opensim.sh, which installs `opensim` into its own venv.

1. TRC in. The c3d.org sample's markers (as rotseq reads the C3D) go into an
   `opensim.TimeSeriesTableVec3` (NaN for a missing marker), which
   `opensim.TRCFileAdapter` writes as a TRC in mm and one in m (the pip
   package has no C3DFileAdapter: it is built without ezc3d). rotseq reads
   both TRCs back: the same markers (missing in the same frames, positions
   within 1e-12 relative: OpenSim writes 16 significant digits), and
   `rotseq joint-angles` gives the same angles from each TRC as from the
   C3D, for the four Plug-in Gait joints.
2. MOT/STO out. `rotseq joint-angles` CSVs (degrees and radians, and one
   with frames blanked as the CLI writes a missing frame) go through
   `rotseq_mocap::opensim::write_table` (OPENSIM_IO table) into .mot and
   .sto files; `opensim.TimeSeriesTable` reads each with the CSV's angle
   columns, its times and values exactly (NaN where the CSV is empty) and
   the `inDegrees` the file was written with; `opensim.Storage` (the older
   reader of OpenSim's tools) reads the files without NaN with the same
   labels, row count and `isInDegrees`.
3. The CLI's own files. `rotseq joint-angles ... --output x.mot` (and
   `.sto`), degrees and radians, for the sample's right hip and for
   tests/data/arm-at-rest.csv (frames 45-49 miss a marker: NaN rows), read
   by OpenSim as in 2 against the CSV of the same run.

Prints one line per check and exits non-zero on the first disagreement.
"""

import csv
import math
import subprocess
import sys
import time
from pathlib import Path

import opensim as osim

# No opensim.log in the working directory, no line per file read.
osim.Logger.removeFileSink()
osim.Logger.setLevelString("warn")

ROOT = Path(__file__).resolve().parents[2]
SAMPLE = ROOT / "tests/data/c3d-org-sample03/gait-pig-nz.c3d"
JOINTS = [
    ("pig-right-hip", "PEL", "RFE"),
    ("pig-left-hip", "PEL", "LFE"),
    ("pig-right-knee", "RFE", "RTI"),
    ("pig-left-knee", "LFE", "LTI"),
]


def fail(msg):
    print(f"FAIL: {msg}")
    sys.exit(1)


def run(cmd):
    p = subprocess.run([str(c) for c in cmd], capture_output=True, text=True)
    if p.returncode != 0:
        fail(f"{' '.join(map(str, cmd))} exited {p.returncode}: {p.stderr.strip()}")
    return p.stdout


def parse_csv(text):
    rows = list(csv.reader(text.splitlines()))
    return rows[0], rows[1:]


def num(cell):
    return math.nan if cell == "" else float(cell)


def markers_csv(opensim_io, file, labels=()):
    """frame, time and {label: [(x, y, z) or None]} as rotseq reads `file`."""
    header, rows = parse_csv(run([opensim_io, "markers", file, *labels]))
    labels = [h[:-2] for h in header[2::3]]
    times = [float(r[1]) for r in rows]
    points = {}
    for m, label in enumerate(labels):
        c = 2 + 3 * m
        points[label] = [
            None if r[c] == "" else tuple(float(v) for v in r[c : c + 3]) for r in rows
        ]
    return labels, times, points


def write_trc(path, labels, times, points, per_mm, units):
    table = osim.TimeSeriesTableVec3()
    table.setColumnLabels(labels)
    for row, t in enumerate(times):
        rv = osim.RowVectorVec3(len(labels))
        for m, label in enumerate(labels):
            p = points[label][row]
            rv[m] = (
                osim.Vec3(math.nan, math.nan, math.nan)
                if p is None
                else osim.Vec3(p[0] / per_mm, p[1] / per_mm, p[2] / per_mm)
            )
        table.appendRow(t, rv)
    table.addTableMetaDataString("DataRate", "120")
    table.addTableMetaDataString("Units", units)
    osim.TRCFileAdapter().write(table, str(path))


def close(a, b, rel):
    return abs(a - b) <= rel * max(1.0, abs(b))


def check_trc(opensim_io, rotseq, work):
    labels, times, points = markers_csv(opensim_io, SAMPLE)
    missing = sum(p is None for ps in points.values() for p in ps)
    print(f"C3D: {len(labels)} markers x {len(times)} frames, {missing} missing samples")
    if len(set(labels)) != len(labels):
        fail("the sample's labels repeat; the comparison needs them unique")
    for units, per_mm in [("mm", 1.0), ("m", 1000.0)]:
        trc = work / f"gait-pig-nz-{units}.trc"
        write_trc(trc, labels, times, points, per_mm, units)
        # OpenSim reads its own file back: the TRC is well formed.
        back = osim.TimeSeriesTableVec3(str(trc))
        if back.getNumRows() != len(times) or back.getNumColumns() != len(labels):
            fail(f"OpenSim reads {trc.name} as {back.getNumRows()} x {back.getNumColumns()}")
        t_labels, t_times, t_points = markers_csv(opensim_io, trc, labels)
        if t_labels != labels:
            fail(f"{trc.name}: labels differ")
        worst_t = max(abs(a - b) for a, b in zip(t_times, times))
        if len(t_times) != len(times) or worst_t > 1e-12:
            fail(f"{trc.name}: times differ by {worst_t}")
        worst = 0.0
        for label in labels:
            for row, (a, b) in enumerate(zip(t_points[label], points[label])):
                if (a is None) != (b is None):
                    fail(f"{trc.name}: {label} row {row + 1}: {a} vs the C3D's {b}")
                if a is not None:
                    for x, y in zip(a, b):
                        worst = max(worst, abs(x - y) / max(1.0, abs(y)))
        if worst > 1e-12:
            fail(f"{trc.name}: positions differ by {worst:.3g} relative")
        print(
            f"TRC ({units}) written by TRCFileAdapter: same markers and gaps as the C3D, "
            f"positions within {worst:.2g} relative, times within {worst_t:.2g} s"
        )
        for preset, prox, dist in JOINTS:
            args = [
                "joint-angles",
                None,
                "--preset",
                preset,
                "--proximal",
                ",".join(prox + s for s in "OALP"),
                "--distal",
                ",".join(dist + s for s in "OALP"),
                "--degrees",
            ]
            args[1] = SAMPLE
            h1, c3d_rows = parse_csv(run([rotseq, *args]))
            args[1] = trc
            h2, trc_rows = parse_csv(run([rotseq, *args]))
            if h1 != h2 or len(c3d_rows) != len(trc_rows):
                fail(f"{preset}: {trc.name} gives {h2} x {len(trc_rows)}, the C3D {h1} x {len(c3d_rows)}")
            worst_a = 0.0
            for r1, r2 in zip(c3d_rows, trc_rows):
                if r1[-1] != r2[-1]:
                    fail(f"{preset}: lock `{r2[-1]}` vs the C3D's `{r1[-1]}` at time {r1[1]}")
                for a, b in zip(r2[2:5], r1[2:5]):
                    if (a == "") != (b == ""):
                        fail(f"{preset}: a missing angle differs at time {r1[1]}")
                    if a != "":
                        worst_a = max(worst_a, abs(float(a) - float(b)))
            if worst_a > 1e-9:
                fail(f"{preset}: angles from {trc.name} differ from the C3D's by {worst_a} deg")
            print(f"  {preset}: {len(trc_rows)} frames, angles within {worst_a:.2g} deg of the C3D's")


def check_table(opensim_io, rotseq, work):
    hip = [
        "joint-angles",
        SAMPLE,
        "--preset",
        "pig-right-hip",
        "--proximal",
        "PELO,PELA,PELL,PELP",
        "--distal",
        "RFEO,RFEA,RFEL,RFEP",
    ]
    for degrees in [True, False]:
        text = run([rotseq, *hip, *(["--degrees"] if degrees else [])])
        header, rows = parse_csv(text)
        # The same table with frames 10-14 missing, as the CLI writes them.
        gappy = [r[:2] + ["", "", "", "missing"] if 10 <= i < 15 else r for i, r in enumerate(rows)]
        for name, table_rows in [("full", rows), ("gaps", gappy)]:
            src = work / f"hip-{name}-{'deg' if degrees else 'rad'}.csv"
            src.write_text("\n".join(",".join(r) for r in [header, *table_rows]) + "\n")
            for ext in ["mot", "sto"]:
                out = src.with_suffix(f".{ext}")
                run([opensim_io, "table", src, out, *(["--degrees"] if degrees else [])])
                check_read(out, header, table_rows, degrees, nan_rows=name == "gaps")


def check_cli_files(rotseq, work):
    """The CLI's own `--output x.mot|.sto` (the pipeline's OpenSim writer),
    read by OpenSim against the CSV of the same run: the walking sample's
    hip, and the arm trial, whose frames 45-49 miss a marker (NaN rows)."""
    runs = [
        ("hip", SAMPLE, ["--preset", "pig-right-hip", "--proximal", "PELO,PELA,PELL,PELP",
                         "--distal", "RFEO,RFEA,RFEL,RFEP"]),
        ("arm", ROOT / "tests/data/arm-at-rest.csv", ["--preset", "thoracohumeral", "--proximal",
                                                      "THXO,THXX,THXY,THXZ", "--distal", "HUMO,HUMX,HUMY,HUMZ"]),
    ]
    for name, trial, opts in runs:
        for degrees in [True, False]:
            unit = ["--degrees"] if degrees else []
            header, rows = parse_csv(run([rotseq, "joint-angles", trial, *opts, *unit]))
            missing = sum(1 for r in rows if r[2] == "")
            if name == "arm" and missing == 0:
                fail("the arm trial has no missing frame: the NaN rows are not checked")
            for ext in ["mot", "sto"]:
                out = work / f"cli-{name}-{'deg' if degrees else 'rad'}.{ext}"
                run([rotseq, "joint-angles", trial, *opts, *unit, "--output", out])
                check_read(out, header, rows, degrees, nan_rows=missing > 0, expect_nan=3 * missing)


def check_read(out, header, rows, degrees, nan_rows, expect_nan=15):
    columns = header[2:5]
    t = osim.TimeSeriesTable(str(out))
    labels = list(t.getColumnLabels())
    if labels != columns:
        fail(f"{out.name}: OpenSim reads the columns {labels}, not {columns}")
    meta = t.getTableMetaDataAsString("inDegrees")
    if meta != ("yes" if degrees else "no"):
        fail(f"{out.name}: inDegrees={meta}")
    times = list(t.getIndependentColumn())
    if times != [float(r[1]) for r in rows]:
        fail(f"{out.name}: the times differ from the CSV's")
    nans = 0
    for c in range(len(columns)):
        col = t.getDependentColumnAtIndex(c).to_numpy()
        for r, v in enumerate(col):
            want = num(rows[r][2 + c])
            if math.isnan(want):
                nans += 1
                if not math.isnan(v):
                    fail(f"{out.name}: row {r + 1} {columns[c]} is {v}, not NaN")
            elif v != want:
                fail(f"{out.name}: row {r + 1} {columns[c]} is {v!r}, not {want!r}")
    if nan_rows and nans != expect_nan:
        fail(f"{out.name}: {nans} NaN values, not {expect_nan}")
    msg = (
        f"{out.name}: TimeSeriesTable reads {t.getNumRows()} rows, columns {labels}, "
        f"values exactly ({nans} NaN), inDegrees={meta}"
    )
    if not nan_rows:
        # Storage, OpenSim's older reader, stops at a NaN: checked on the
        # tables without missing frames.
        s = osim.Storage(str(out))
        s_labels = [s.getColumnLabels().get(i) for i in range(s.getColumnLabels().getSize())]
        if s_labels != ["time", *columns] or s.getSize() != len(rows) or s.isInDegrees() != degrees:
            fail(f"{out.name}: Storage reads {s_labels} x {s.getSize()}, inDegrees {s.isInDegrees()}")
        msg += "; Storage too"
    print(msg)


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    rotseq, opensim_io, work = (Path(a).resolve() for a in sys.argv[1:])
    work.mkdir(parents=True, exist_ok=True)
    print(f"opensim {osim.__version__}")
    start = time.monotonic()
    check_trc(opensim_io, rotseq, work)
    check_table(opensim_io, rotseq, work)
    check_cli_files(rotseq, work)
    print(f"OpenSim checks passed in {time.monotonic() - start:.1f} s")


if __name__ == "__main__":
    main()
