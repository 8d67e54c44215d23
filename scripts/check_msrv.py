#!/usr/bin/env python3
"""The declared MSRV is true: no dependency of a published crate declares a
higher `rust-version` than the crate itself.

Reads `cargo metadata --all-features` (the resolve with every feature on,
as docs.rs builds it) and walks, from each workspace member that can be
published, its normal and build dependencies transitively (dev-dependencies
do not reach users). Only one toolchain is installed where CI runs, so the
MSRV build itself is not run: this checks what the dependencies declare.
A dependency that declares no rust-version is listed, not failed.

Usage: python3 scripts/check_msrv.py
"""

import json
import subprocess
import sys


def version_key(v):
    parts = [int(x) for x in v.split(".")]
    return tuple(parts + [0] * (3 - len(parts)))


def main():
    meta = json.loads(subprocess.run(
        ["cargo", "metadata", "--format-version", "1", "--all-features", "--locked"],
        capture_output=True, text=True, check=True).stdout)
    pkgs = {p["id"]: p for p in meta["packages"]}
    nodes = {n["id"]: n for n in meta["resolve"]["nodes"]}
    members = set(meta["workspace_members"])
    failed = 0
    passed = 0
    for mid in sorted(members, key=lambda i: pkgs[i]["name"]):
        m = pkgs[mid]
        if m.get("publish") == []:
            continue
        msrv = m.get("rust_version")
        if not msrv:
            print(f"{m['name']}: no rust-version declared")
            failed += 1
            continue
        bad = False
        seen, stack, undeclared = set(), [mid], []
        while stack:
            nid = stack.pop()
            for d in nodes[nid]["deps"]:
                kinds = {k["kind"] for k in d["dep_kinds"]}
                if kinds <= {"dev"} or d["pkg"] in seen:
                    continue
                seen.add(d["pkg"])
                stack.append(d["pkg"])
        worst = None
        for pid in seen:
            p = pkgs[pid]
            rv = p.get("rust_version")
            if not rv:
                undeclared.append(p["name"])
                continue
            if version_key(rv) > version_key(msrv):
                print(f"{m['name']} declares rust-version {msrv}, but {p['name']} {p['version']} needs {rv}")
                bad = True
            if worst is None or version_key(rv) > version_key(worst[0]):
                worst = (rv, f"{p['name']} {p['version']}")
        w = f"highest dependency rust-version {worst[0]} ({worst[1]})" if worst else "no dependencies"
        u = f"; declaring none: {', '.join(sorted(set(undeclared)))}" if undeclared else ""
        print(f"{m['name']} {msrv}: {len(seen)} dependencies, {w}{u}")
        if bad:
            failed += 1
        else:
            passed += 1
    print(f"msrv check: {passed} passed, {failed} failed")
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
