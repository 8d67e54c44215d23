"""Plug-in Gait hip, knee and pelvis angles, left and right, of every C3D
trial in a folder, one trial per process with
``concurrent.futures.ProcessPoolExecutor``.

    python trials_process_pool.py FOLDER [--workers N] [--save results.pkl]

Each worker reads a trial with ``rotseq.read_trial`` and computes the six
joints with ``Trial.joint_angles`` (the numbers of ``rotseq joint-angles``
with the same arguments); the ``JointAngles`` come back to the parent by
pickle. ``--save`` pickles ``{file name: {preset: JointAngles}}``. The
time printed is the pool's, from the first submission to the last result
(the workers' start-up included).
"""

from __future__ import annotations

import argparse
import concurrent.futures
import pathlib
import pickle
import sys
import time
from typing import Dict, List, Optional, Tuple

import rotseq


def bone(prefix: str) -> str:
    """Plug-in Gait's bone markers O, A, L, P of a segment (PEL, RFE, ...)."""
    return ",".join(prefix + s for s in "OALP")


# (preset, proximal, distal): proximal markers or a reference frame.
JOINTS = [
    ("pig-right-hip", bone("PEL"), bone("RFE")),
    ("pig-left-hip", bone("PEL"), bone("LFE")),
    ("pig-right-knee", bone("RFE"), bone("RTI")),
    ("pig-left-knee", bone("LFE"), bone("LTI")),
    ("pig-right-pelvis", "progression", bone("PEL")),
    ("pig-left-pelvis", "progression", bone("PEL")),
]


def gait_angles(path: str) -> Tuple[str, Dict[str, rotseq.JointAngles]]:
    """The six joints of one trial, in degrees, continuous."""
    trial = rotseq.read_trial(path)
    angles = {
        preset: trial.joint_angles(preset, proximal=p, distal=d, degrees=True, continuous=True)
        for preset, p, d in JOINTS
    }
    return pathlib.Path(path).name, angles


def run(files: List[str], workers: int) -> Dict[str, Dict[str, rotseq.JointAngles]]:
    """Every file's joints on a pool of `workers` processes."""
    with concurrent.futures.ProcessPoolExecutor(max_workers=workers) as pool:
        return dict(pool.map(gait_angles, files))


def main(argv: Optional[List[str]] = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("folder", type=pathlib.Path, help="a folder of .c3d trials")
    parser.add_argument("--workers", type=int, default=2, help="processes (default 2)")
    parser.add_argument("--save", type=pathlib.Path, help="pickle the results to this file")
    args = parser.parse_args(argv)
    files = sorted(str(f) for f in args.folder.glob("*.c3d"))
    if not files:
        print(f"no .c3d files in {args.folder}", file=sys.stderr)
        return 1
    start = time.perf_counter()
    results = run(files, args.workers)
    seconds = time.perf_counter() - start
    for name, joints in results.items():
        knee = joints["pig-right-knee"]
        print(f"{name}: {len(knee)} frames, right knee flexion max {knee.angles[:, 0].max():.1f} deg")
    print(f"{len(files)} trials, {len(JOINTS)} joints each, {args.workers} worker(s): {seconds:.3f} s")
    if args.save:
        with open(args.save, "wb") as f:
            pickle.dump(results, f)
    return 0


if __name__ == "__main__":
    sys.exit(main())
