"""Plug-in Gait hip, knee and pelvis angles, left and right, of every C3D
trial in a folder, on a Dask cluster (``dask.distributed``).

    python trials_dask.py FOLDER [--workers N] [--save results.pkl]
    python trials_dask.py FOLDER --scheduler tcp://HOST:8786

Without ``--scheduler`` it starts a ``LocalCluster`` of N single-threaded
worker processes on this machine; with it, the same code runs on an
existing cluster (the files must then be readable by the workers at the
same paths, e.g. on a shared file system). Each task reads one trial with
``rotseq.read_trial`` and computes the six joints with
``Trial.joint_angles`` (the numbers of ``rotseq joint-angles`` with the
same arguments); the ``JointAngles`` come back by pickle. ``--save``
pickles ``{file name: {preset: JointAngles}}``. The time printed is from
the first submission to the last result (cluster start-up excluded).

Needs ``pip install "dask[distributed]"``.
"""

from __future__ import annotations

import argparse
import pathlib
import pickle
import sys
import time
from typing import Dict, List, Optional, Tuple

import rotseq

try:
    from dask.distributed import Client, LocalCluster
except ImportError:  # pragma: no cover
    sys.exit('trials_dask.py needs dask.distributed: pip install "dask[distributed]"')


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


def run(client: Client, files: List[str]) -> Dict[str, Dict[str, rotseq.JointAngles]]:
    """Every file's joints, one task per file, on `client`'s cluster."""
    futures = client.map(gait_angles, files)
    return dict(client.gather(futures))


def main(argv: Optional[List[str]] = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("folder", type=pathlib.Path, help="a folder of .c3d trials")
    parser.add_argument("--workers", type=int, default=2, help="LocalCluster worker processes (default 2)")
    parser.add_argument("--scheduler", help="address of an existing Dask scheduler instead of a LocalCluster")
    parser.add_argument("--save", type=pathlib.Path, help="pickle the results to this file")
    args = parser.parse_args(argv)
    files = sorted(str(f.resolve()) for f in args.folder.glob("*.c3d"))
    if not files:
        print(f"no .c3d files in {args.folder}", file=sys.stderr)
        return 1
    if args.scheduler:
        client = Client(args.scheduler)
        cluster = None
    else:
        cluster = LocalCluster(
            n_workers=args.workers, threads_per_worker=1, processes=True, dashboard_address=None
        )
        client = Client(cluster)
    try:
        client.wait_for_workers(1 if args.scheduler else args.workers)
        start = time.perf_counter()
        results = run(client, files)
        seconds = time.perf_counter() - start
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    for name, joints in results.items():
        knee = joints["pig-right-knee"]
        print(f"{name}: {len(knee)} frames, right knee flexion max {knee.angles[:, 0].max():.1f} deg")
    workers = "cluster" if args.scheduler else f"{args.workers} worker(s)"
    print(f"{len(files)} trials, {len(JOINTS)} joints each, {workers}: {seconds:.3f} s")
    if args.save:
        with open(args.save, "wb") as f:
            pickle.dump(results, f)
    return 0


if __name__ == "__main__":
    sys.exit(main())
