#!/usr/bin/env python3
"""Runs the peer rows of the convention map (docs/CONVENTIONS.md, "Other
libraries' conventions", the same table as core/src/interop/map.md) against
the libraries themselves, each call written as the row names it:

- Eigen (C++, scripts/peers/eigen_angles.cpp compiled with g++):
  `AngleAxisd` products and `Matrix3d::eulerAngles`, all 12 sequences;
- three.js (node, scripts/peers/three_angles.mjs, the version pinned in
  scripts/peers/package-lock.json): `Matrix4.makeRotationFromEuler` and
  `Euler.setFromRotationMatrix`, its six (Cardan) orders;
- Kinetics Toolkit (Python, scripts/peers/requirements.txt):
  `geometry.create_transforms`, `create_transform_series`, `get_angles`,
  and the joint angles of two segment frames;
- Shoemake's Graphics Gems IV encoding: no program of his is run (his
  EulerAngles.c is not packaged anywhere CI can install from); the check
  decodes all 24 order codes by the bit layout his header documents,
  checks the decoded axes spell each of his 24 constant names, and checks
  the meaning his header states (static frame: {a, b, c} is
  R_h(c) R_j(b) R_i(a) of vector rotations; rotating frame: the same with
  a and c exchanged) against rotseq's compose in the form the map names.
  It tests our reading of his documented encoding, not his code.

For every form of every sequence a row covers (all four forms: the frame
forms are the vector forms' transposes, so the peer gets the transpose,
as the map's preamble says):

- compose: the peer's matrix from the angles, passed as the row says,
  equals `rotseq compose` (max |diff| < 4e-15);
- decompose, 0.05 rad or more from gimbal lock: the peer's angles of
  rotseq's matrix, read as the row says, equal `rotseq decompose` modulo
  whole turns (< 1e-13 rad), or rotseq's other solution set where the row
  says the peer returns that one (Eigen: its first angle is in [0, pi]);
- exact gimbal lock: the peer's angles, composed by rotseq in the row's
  form, rebuild the input (compared as rotations, < 4e-15; three.js's
  looser lock branch is measured and printed, not asserted tighter than
  what it is).

A peer that cannot run here (no g++ or Eigen headers, no node or three.js
installed, no kineticstoolkit) is named with a loud line and makes the run
fail (exit 1), since CI installs every peer; `--allow-skip` accepts it on a
machine where a peer cannot be installed. The last line counts the peers
checked, failed and skipped.

Usage: python3 scripts/peers/check_peers.py path/to/rotseq [--allow-skip]
"""

import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
import warnings

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
SEQS = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX",
        "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"]
# (vector, extrinsic) -> the rotseq CLI flags of that form.
FORMS = {(v, e): (["--vector"] if v else []) + (["--extrinsic"] if e else [])
         for v in (False, True) for e in (False, True)}
TOL_M = 4e-15
TOL_A = 1e-13
N_FREE = 100


def wrap(a):
    """Angles into (-pi, pi], so that sets differing by whole turns compare equal."""
    return np.angle(np.exp(1j * np.asarray(a)))


def angle_diff(a, b):
    return np.abs(wrap(np.asarray(a) - np.asarray(b))).max() if len(a) else 0.0


def run_rotseq(rotseq, cmd, seq, flags, rows):
    text = "".join(" ".join(repr(float(x)) for x in r) + "\n" for r in rows)
    out = subprocess.run([rotseq, cmd, seq] + flags, input=text,
                         capture_output=True, text=True, check=True).stdout
    return [line.split(",") for line in out.splitlines()]


def compose(rotseq, seq, form, angles):
    rows = run_rotseq(rotseq, "compose", seq, FORMS[form], angles)
    return np.array([[float(x) for x in r] for r in rows]).reshape(-1, 3, 3)


def decompose(rotseq, seq, form, mats):
    rows = run_rotseq(rotseq, "decompose", seq, FORMS[form], np.asarray(mats).reshape(-1, 9))
    return (np.array([[float(x) for x in r[:3]] for r in rows]),
            [r[3] for r in rows])


def other_set(seq, a):
    """rotseq's second solution set (docs/CONVENTIONS.md, "Continuity over a trial")."""
    a = np.asarray(a)
    mid = -a[:, 1] if seq[0] == seq[2] else np.pi - a[:, 1]
    return np.stack([a[:, 0] + np.pi, mid, a[:, 2] + np.pi], axis=1)


class Cases:
    """rotseq's own matrices and angles for one sequence and form, computed once."""

    def __init__(self, rotseq, seq, form, rng):
        euler = seq[0] == seq[2]
        a = rng.uniform(-np.pi, np.pi, (N_FREE, 3))
        a[:, 1] = (rng.uniform(0.05, np.pi - 0.05, N_FREE) if euler
                   else rng.uniform(-np.pi / 2 + 0.05, np.pi / 2 - 0.05, N_FREE))
        lock = rng.uniform(-np.pi, np.pi, (20, 3))
        lock[:10, 1] = 0.0 if euler else np.pi / 2
        lock[10:, 1] = np.pi if euler else -np.pi / 2
        self.seq, self.form = seq, form
        self.angles = a
        self.mats = compose(rotseq, seq, form, a)
        self.canon, _ = decompose(rotseq, seq, form, self.mats)
        self.lock_mats = compose(rotseq, seq, form, lock)
        _, locks = decompose(rotseq, seq, form, self.lock_mats)
        assert all(x != "none" for x in locks), (seq, form, "rotseq did not report the lock")

    def vector_mats(self, mats):
        """What the peer is given: the matrix of a vector form, the transpose of a frame form's."""
        return mats if self.form[0] else np.transpose(mats, (0, 2, 1))


class Result:
    def __init__(self, name):
        self.name = name
        self.worst = {"compose": 0.0, "decompose": 0.0, "lock rebuilt": 0.0}
        self.forms = 0

    def add(self, key, value):
        self.worst[key] = max(self.worst[key], float(value))

    def report(self, limits):
        parts = ", ".join(f"{k} {v:.2e}" for k, v in self.worst.items())
        print(f"  {self.name}: {self.forms} forms; max {parts}")
        bad = [k for k, v in self.worst.items() if not v < limits[k]]
        assert not bad, f"{self.name}: {bad} over {limits}"


def rebuilt(rotseq, c, peer_angles):
    """Max |diff| between the input at lock and rotseq's compose of the peer's angles."""
    return np.abs(compose(rotseq, c.seq, c.form, peer_angles) - c.lock_mats).max()


# ---------------------------------------------------------------- Eigen

def eigen_binary(tmp):
    gxx = shutil.which("g++")
    inc = next((d for d in ("/usr/include/eigen3", "/usr/local/include/eigen3")
                if os.path.exists(os.path.join(d, "Eigen", "Geometry"))), None)
    if gxx is None or inc is None:
        return None, "g++ or the Eigen headers (Debian: libeigen3-dev) are missing"
    exe = os.path.join(tmp, "eigen_angles")
    subprocess.run([gxx, "-O1", "-std=c++17", "-I", inc, "-o", exe,
                    os.path.join(HERE, "eigen_angles.cpp")], check=True)
    return exe, None


def eigen_call(exe, jobs):
    """jobs: (axes, angles, matrix) -> (AngleAxis product, eulerAngles) per job."""
    text = "".join(" ".join(str(i) for i in ax) + " " +
                   " ".join(repr(float(x)) for x in list(b) + list(np.ravel(m))) + "\n"
                   for ax, b, m in jobs)
    p = subprocess.run([exe], input=text, capture_output=True, text=True, check=True)
    rows = np.array([[float(x) for x in line.split()] for line in p.stdout.splitlines()])
    return rows[:, :9].reshape(-1, 3, 3), rows[:, 9:], p.stderr.strip()


def check_eigen(rotseq, cases, exe):
    """The map's Eigen row: vector intrinsic seq is
    AngleAxisd(a1, e_seq[0]) * AngleAxisd(a2, e_seq[1]) * AngleAxisd(a3, e_seq[2])
    and m.eulerAngles(seq[0], seq[1], seq[2]) = (a1, a2, a3) when a1 is in
    [0, pi], else rotseq's other set; vector extrinsic is the reversed
    sequence with (a3, a2, a1), the same rule on a3."""
    r = Result("Eigen")
    version = ""
    for c in cases:
        idx = ["XYZ".index(ch) for ch in c.seq]
        ext = c.form[1]
        axes = idx[::-1] if ext else idx
        order = [2, 1, 0] if ext else [0, 1, 2]  # rotseq's (a1, a2, a3) in Eigen's argument order
        vm = c.vector_mats(c.mats)
        jobs = [(axes, c.angles[n, order], vm[n]) for n in range(len(vm))]
        jobs += [(axes, [0.0, 0.0, 0.0], m) for m in c.vector_mats(c.lock_mats)]
        built, ea, version = eigen_call(exe, jobs)
        free = len(vm)
        r.add("compose", np.abs(built[:free] - vm).max())
        got = ea[:free][:, order]  # back to (a1, a2, a3)
        first = c.canon[:, 0] if not ext else c.canon[:, 2]
        want = np.where((first >= 0)[:, None], c.canon, other_set(c.seq, c.canon))
        r.add("decompose", max(angle_diff(got[n], want[n]) for n in range(free)))
        assert (ea[:, 0] >= 0).all() and (ea[:, 0] <= np.pi).all(), "Eigen's first angle left [0, pi]"
        r.add("lock rebuilt", rebuilt(rotseq, c, ea[free:][:, order]))
        r.forms += 1
    print(f"  ({version}; canonicalEulerAngles is not in this version)"
          if version.startswith("Eigen 3.4.0") else f"  ({version})")
    return r


# ---------------------------------------------------------------- three.js

def three_ready():
    node = shutil.which("node")
    if node is None:
        return None, "node is missing"
    if not os.path.exists(os.path.join(HERE, "node_modules", "three", "package.json")):
        return None, "three.js is not installed (npm ci --prefix scripts/peers)"
    return node, None


def check_three(rotseq, cases, node):
    """The map's three.js row: Euler's x, y, z are the angles about the x, y
    and z axes whatever the order; vector intrinsic seq is order seq with
    the angle of seq[n] = a(n+1); vector extrinsic is the reversed order
    with the same x, y, z. Cardan sequences only (three.js has no
    proper Euler orders). Matrices enter through Matrix4.set(), row-major."""
    r = Result("three.js")
    lock_worst = 0.0
    jobs, spans = [], []
    for c in cases:
        if c.seq[0] == c.seq[2]:
            continue
        order = c.seq[::-1] if c.form[1] else c.seq
        start = len(jobs)
        vm = c.vector_mats(c.mats)
        for n in range(len(vm)):
            xyz = {ch: c.angles[n, k] for k, ch in enumerate(c.seq)}
            jobs.append({"order": order, "x": xyz["X"], "y": xyz["Y"], "z": xyz["Z"],
                         "m": list(np.ravel(vm[n]))})
        for m in c.vector_mats(c.lock_mats):
            jobs.append({"order": order, "x": 0.0, "y": 0.0, "z": 0.0, "m": list(np.ravel(m))})
        spans.append((c, start, len(vm)))
    p = subprocess.run([node, os.path.join(HERE, "three_angles.mjs")], input=json.dumps(jobs),
                       capture_output=True, text=True, check=True)
    out = json.loads(p.stdout)
    res = out["results"]
    for c, start, free in spans:
        rows = res[start:start + free]
        built = np.array([row["m"] for row in rows]).reshape(-1, 3, 3)
        r.add("compose", np.abs(built - c.vector_mats(c.mats)).max())
        got = np.array([[row["xyz"["XYZ".index(ch)]] for ch in c.seq] for row in rows])
        r.add("decompose", max(angle_diff(got[n], c.canon[n]) for n in range(free)))
        lrows = res[start + free:start + free + len(c.lock_mats)]
        lang = np.array([[row["xyz"["XYZ".index(ch)]] for ch in c.seq] for row in lrows])
        lock_worst = max(lock_worst, rebuilt(rotseq, c, lang))
        r.forms += 1
    r.add("lock rebuilt", lock_worst)
    # three.js takes its lock branch (third angle 0) from |sin a2| >=
    # 0.9999999, within 4.5e-4 rad of lock, where the matrix still fixes
    # all three angles: 1e-4 rad from lock its angles rebuild the matrix
    # only to about 2e-4, what the map says.
    near_worst = ours_worst = 0.0
    for c in cases:
        if c.seq[0] == c.seq[2] or c.form != (True, False):
            continue
        a = c.angles[:20].copy()
        a[:, 1] = np.where(np.arange(20) % 2 == 0, 1, -1) * (np.pi / 2 - 1e-4)
        m = compose(rotseq, c.seq, c.form, a)
        jobs = [{"order": c.seq, "x": 0.0, "y": 0.0, "z": 0.0, "m": list(np.ravel(x))} for x in m]
        p = subprocess.run([node, os.path.join(HERE, "three_angles.mjs")], input=json.dumps(jobs),
                           capture_output=True, text=True, check=True)
        rows = json.loads(p.stdout)["results"]
        got = np.array([[row["xyz"["XYZ".index(ch)]] for ch in c.seq] for row in rows])
        near_worst = max(near_worst, np.abs(compose(rotseq, c.seq, c.form, got) - m).max())
        ours, _ = decompose(rotseq, c.seq, c.form, m)
        ours_worst = max(ours_worst, np.abs(compose(rotseq, c.seq, c.form, ours) - m).max())
    print(f"  (three.js r{out['revision']}; 1e-4 rad from lock its angles rebuild the matrix "
          f"to {near_worst:.1e}, rotseq's to {ours_worst:.1e})")
    assert 1e-4 < near_worst < 3e-4, f"three.js's lock branch moved: {near_worst:.2e} at 1e-4 rad"
    return r


# ---------------------------------------------------------------- Kinetics Toolkit

def ktk_module():
    try:
        import kineticstoolkit.lab as ktk  # noqa: F401  (the documented entry point)
    except Exception as e:  # ImportError, or a broken optional dependency
        return None, f"kineticstoolkit is not importable ({type(e).__name__}: {e})"
    return ktk, None


def check_ktk(rotseq, cases, ktk):
    """The map's Kinetics Toolkit row: its transforms hold the vector
    rotation (local axes as columns in global coordinates); upper-case
    strings are vector intrinsic, lower-case vector extrinsic, as SciPy's
    (it calls SciPy); get_angles returns rotseq's canonical angles."""
    r = Result("Kinetics Toolkit")
    for c in cases:
        s = c.seq.lower() if c.form[1] else c.seq
        vm = c.vector_mats(c.mats)
        t1 = ktk.geometry.create_transforms(s, c.angles)
        t2 = ktk.geometry.create_transform_series(angles=c.angles, seq=s)
        r.add("compose", max(np.abs(t1[:, :3, :3] - vm).max(), np.abs(t2[:, :3, :3] - vm).max()))
        T = np.zeros((len(vm), 4, 4))
        T[:, :3, :3] = vm
        T[:, 3, 3] = 1.0
        got = ktk.geometry.get_angles(T, s)
        r.add("decompose", max(angle_diff(got[n], c.canon[n]) for n in range(len(vm))))
        L = np.zeros((len(c.lock_mats), 4, 4))
        L[:, :3, :3] = c.vector_mats(c.lock_mats)
        L[:, 3, 3] = 1.0
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # SciPy warns of the lock it handles
            lang = ktk.geometry.get_angles(L, s)
        r.add("lock rebuilt", rebuilt(rotseq, c, lang))
        r.forms += 1
    # Joint angles (CONVENTIONS.md "Joint angles"): Kinetics Toolkit's
    # get_angles(invert(T_prox) @ T_dist, "ZXY") equals rotseq's frame
    # intrinsic decomposition of T_c = R_dist^T R_prox.
    rng = np.random.default_rng(11)
    prox = ktk.geometry.create_transforms("xyz", rng.uniform(-np.pi, np.pi, (50, 3)))
    dist = ktk.geometry.create_transforms("zyx", rng.uniform(-np.pi, np.pi, (50, 3)))
    ours, _ = decompose(rotseq, "ZXY", (False, False),
                        np.transpose(dist[:, :3, :3], (0, 2, 1)) @ prox[:, :3, :3])
    theirs = ktk.geometry.get_angles(ktk.geometry.matmul(ktk.geometry.invert(prox), dist), "ZXY")
    r.add("decompose", angle_diff(theirs, ours))
    import importlib.metadata
    print(f"  (kineticstoolkit {importlib.metadata.version('kineticstoolkit')})")
    return r


# ---------------------------------------------------------------- Shoemake

# His 24 constants as his header defines them: name -> (initial axis,
# parity odd, repetition, rotating frame). Typed from EulerAngles.h's table.
SHOEMAKE = {
    "XYZs": (0, 0, 0, 0), "XYXs": (0, 0, 1, 0), "XZYs": (0, 1, 0, 0), "XZXs": (0, 1, 1, 0),
    "YZXs": (1, 0, 0, 0), "YZYs": (1, 0, 1, 0), "YXZs": (1, 1, 0, 0), "YXYs": (1, 1, 1, 0),
    "ZXYs": (2, 0, 0, 0), "ZXZs": (2, 0, 1, 0), "ZYXs": (2, 1, 0, 0), "ZYZs": (2, 1, 1, 0),
    "ZYXr": (0, 0, 0, 1), "XYXr": (0, 0, 1, 1), "YZXr": (0, 1, 0, 1), "XZXr": (0, 1, 1, 1),
    "XZYr": (1, 0, 0, 1), "YZYr": (1, 0, 1, 1), "ZXYr": (1, 1, 0, 1), "YXYr": (1, 1, 1, 1),
    "YXZr": (2, 0, 0, 1), "ZXZr": (2, 0, 1, 1), "XYZr": (2, 1, 0, 1), "ZYZr": (2, 1, 1, 1),
}


def shoemake_code(axis, parity, rep, frame):
    """EulOrd: the initial axis, then parity, repetition and frame bits, in that order."""
    return (((axis * 2 + parity) * 2 + rep) * 2) + frame


def shoemake_decode(code):
    """The header's unpacking: bit 0 frame, bit 1 repetition, bit 2 parity,
    bits 3-4 the initial axis i; j follows i cyclically (x -> y -> z -> x)
    for even parity, precedes it for odd; k is the third axis; h is i when
    repeated, else k."""
    frame, rep, parity, i = code & 1, (code >> 1) & 1, (code >> 2) & 1, code >> 3
    j = (i + 2) % 3 if parity else (i + 1) % 3
    k = 3 - i - j
    return i, j, (i if rep else k), parity, rep, frame


def vrot(axis, angle):
    """The vector rotation about a coordinate axis (Rodrigues' formula)."""
    e = np.eye(3)[axis]
    k = np.array([[0, -e[2], e[1]], [e[2], 0, -e[0]], [-e[1], e[0], 0]])
    return np.eye(3) + np.sin(angle) * k + (1 - np.cos(angle)) * k @ k


def check_shoemake(rotseq, cases):
    """The map's Shoemake row: EulOrdSEQr (rotating axes) is vector
    intrinsic SEQ, EulOrdSEQs (static axes) vector extrinsic SEQ, both
    with (x, y, z) = (a1, a2, a3); his matrices multiply column vectors."""
    r = Result("Shoemake encoding")
    by_key = {(c.seq, c.form): c for c in cases}
    for name, (axis, parity, rep, frame) in SHOEMAKE.items():
        i, j, h, _, _, f = shoemake_decode(shoemake_code(axis, parity, rep, frame))
        assert f == frame
        letters = "".join("XYZ"[n] for n in ((h, j, i) if frame else (i, j, h)))
        assert letters == name[:3], (name, letters, "the decoding does not spell his name")
        for vector_frame in (False, True):  # every form of the map: frames get the transpose
            c = by_key[(name[:3], (True, not frame))]
            mats = []
            for x, y, z in c.angles:
                a, b, cc = (z, y, x) if frame else (x, y, z)  # rotating: a and c exchanged
                mats.append(vrot(h, cc) @ vrot(j, b) @ vrot(i, a))
            mats = np.array(mats)
            if vector_frame:  # the frame form of the same angles: the transpose
                want = compose(rotseq, c.seq, (False, not frame), c.angles)
                r.add("compose", np.abs(np.transpose(mats, (0, 2, 1)) - want).max())
            else:
                r.add("compose", np.abs(mats - c.mats).max())
            r.forms += 1
    del r.worst["decompose"], r.worst["lock rebuilt"]  # no decomposition of his is run
    return r


# ---------------------------------------------------------------- main

def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    rotseq = args[0] if args else "target/debug/rotseq"
    rng = np.random.default_rng(12)
    t0 = time.monotonic()
    cases = [Cases(rotseq, seq, form, rng) for seq in SEQS for form in FORMS]
    print(f"  rotseq's matrices and angles, 48 forms: {time.monotonic() - t0:.1f} s")
    limits = {"compose": TOL_M, "decompose": TOL_A, "lock rebuilt": TOL_M}
    passed, failed, skipped = 0, 0, []
    with tempfile.TemporaryDirectory() as tmp:
        peers = [("Shoemake encoding", lambda: (True, None), lambda _: check_shoemake(rotseq, cases)),
                 ("Eigen", lambda: eigen_binary(tmp), lambda exe: check_eigen(rotseq, cases, exe)),
                 ("three.js", three_ready, lambda node: check_three(rotseq, cases, node)),
                 ("Kinetics Toolkit", ktk_module, lambda ktk: check_ktk(rotseq, cases, ktk))]
        for name, ready, check in peers:
            t0 = time.monotonic()
            tool, why = ready()
            if tool is None:
                print(f"!!!!!!!! SKIPPED: {name}: {why}: its map row was NOT checked.")
                skipped.append(name)
                continue
            try:
                check(tool).report(limits)
                print(f"  {name}: {time.monotonic() - t0:.1f} s")
                passed += 1
            except AssertionError as e:
                print(f"FAILED: {name}: {e}")
                failed += 1
    tail = f", {len(skipped)} skipped" if skipped else ""
    print(f"peers check: {passed} passed, {failed} failed{tail}")
    # A peer that could not run is a failure unless asked otherwise: CI
    # installs every peer, so a skip there means a check did not happen.
    if skipped and "--allow-skip" not in sys.argv:
        print(f"peers check: {', '.join(skipped)} could not run (pass --allow-skip to accept that locally)")
        return 1
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
