#!/usr/bin/env python3
"""docs/ARCHITECTURE.md names only paths that exist and draws the crate graph Cargo has.

Two checks, each failing with one line per difference:

1. Paths. Every backticked token of the page that looks like a repository
   path (it has a `/`, or ends in a known file extension) must exist. A
   path is looked up from the repository root, then from the folder of the
   crate whose paragraph it is in (a paragraph opening with a bold
   backticked folder, "**`mocap/` (rotseq-mocap).**", sets that folder
   until the next heading or crate paragraph) and that crate's `src/`. A
   bare file name (`c3d.rs`) must exist somewhere under that crate's
   folder, or anywhere in the repository outside a crate paragraph.
   Placeholders (`<...>`, `*`, `...`) are not paths.

2. The crate graph. The fenced block after the line
   `<!-- crate graph: ... -->` lists one edge a line, `a -> b` ("crate a
   depends on crate b"), by package name. It must equal the normal
   (not dev-, not build-) dependencies between path crates that `cargo
   metadata --format-version 1 --no-deps` reports for the workspace and for
   the two manifests outside it (`python/`, `fuzz/`). A crate with no edge
   either way is listed alone on a line. The drawing of the bird's-eye view
   (its first text block) is checked too: each of its `folder/  name` rows
   must be the crate Cargo has in that folder, and every crate of the
   graph that is not a test, bench or fuzz harness must be in it.

Usage: python3 scripts/check_architecture.py [PATH_TO_ARCHITECTURE_MD]
Standard library only; runs cargo offline (no dependency is resolved).
"""

import json
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DOC = os.path.join(ROOT, "docs", "ARCHITECTURE.md")
EXTS = ("rs", "md", "toml", "py", "sh", "snap", "txt", "json", "pyi", "yml", "html", "log", "lock", "c", "cpp")
# Manifests outside the workspace whose crates the page describes.
EXTRA_MANIFESTS = ["python/Cargo.toml", "fuzz/Cargo.toml"]
# Crates the drawing need not show: harnesses, not layers.
NOT_DRAWN = {"rotseq-tests", "rotseq-benches", "rotseq-accuracy", "rotseq-fuzz"}
SKIP_DIRS = {"target", ".git", "node_modules", "corpus", "artifacts"}
GRAPH_MARK = "<!-- crate graph:"


def looks_like_path(tok):
    if not re.fullmatch(r"[\w.\-/]+", tok) or tok.startswith(("-", "./", "/")) or "..." in tok:
        return False
    return "/" in tok or re.search(r"\.(%s)$" % "|".join(EXTS), tok) is not None


def walk(top):
    for dirpath, dirnames, filenames in os.walk(top):
        dirnames[:] = [d for d in dirnames if d not in SKIP_DIRS and not d.startswith(".")]
        yield dirpath, filenames


def exists_bare(name, under):
    return any(name in files for _, files in walk(under))


def check_paths(text):
    """(line, token) of every path the page names that is not in the repository."""
    bad, ctx, fence = [], None, False
    for lineno, line in enumerate(text.splitlines(), 1):
        if line.startswith("```"):
            fence = not fence
            continue
        if fence:
            continue
        if line.startswith("#"):
            ctx = None
        m = re.match(r"\*\*`([\w.-]+/)`", line)
        if m:
            ctx = m.group(1).rstrip("/")
        elif line.startswith("**") and not line.startswith("**`"):
            ctx = None if line.startswith(("**Elsewhere", "**A ", "**Change", "**Add")) else ctx
        for tok in re.findall(r"`([^`\n]+)`", line):
            if not looks_like_path(tok):
                continue
            path = tok.rstrip("/")
            bases = [ROOT] + ([os.path.join(ROOT, ctx), os.path.join(ROOT, ctx, "src")] if ctx else [])
            if any(os.path.exists(os.path.join(b, path)) for b in bases):
                continue
            if "/" not in path and exists_bare(path, os.path.join(ROOT, ctx) if ctx else ROOT):
                continue
            bad.append((lineno, tok, ctx))
    return bad


def metadata(manifest):
    cmd = ["cargo", "metadata", "--format-version", "1", "--no-deps", "--offline", "--manifest-path",
           os.path.join(ROOT, manifest)]
    r = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"check_architecture: `{' '.join(cmd)}` failed:\n{r.stderr.strip()}")
    return json.loads(r.stdout)["packages"]


def cargo_graph():
    """({crate: folder relative to the root}, {(a, b): a depends on b, normal, both path crates})."""
    packages = metadata("Cargo.toml")
    for m in EXTRA_MANIFESTS:
        packages += metadata(m)
    folders = {p["name"]: os.path.relpath(os.path.dirname(p["manifest_path"]), ROOT) for p in packages}
    edges = set()
    for p in packages:
        for d in p["dependencies"]:
            if d.get("kind") is None and d.get("path") and d["name"] in folders:
                edges.add((p["name"], d["name"]))
    return folders, edges


def doc_graph(text):
    """The crates and edges of the fenced block after the crate-graph marker."""
    lines = text.splitlines()
    at = [i for i, line in enumerate(lines) if line.startswith(GRAPH_MARK)]
    if len(at) != 1:
        sys.exit(f"check_architecture: {DOC}: expected one line starting {GRAPH_MARK!r}, found {len(at)}")
    i = at[0] + 1
    while i < len(lines) and not lines[i].startswith("```"):
        i += 1
    crates, edges, errors = set(), set(), []
    for j in range(i + 1, len(lines)):
        line = lines[j].strip()
        if line.startswith("```"):
            break
        if not line:
            continue
        m = re.fullmatch(r"([\w-]+)(?:\s*->\s*([\w-]+))?", line)
        if not m:
            errors.append(f"docs/ARCHITECTURE.md:{j + 1}: not `a -> b` or a crate name: {line!r}")
            continue
        crates.add(m.group(1))
        if m.group(2):
            crates.add(m.group(2))
            edges.add((m.group(1), m.group(2)))
    else:
        sys.exit("check_architecture: the crate graph's fenced block is not closed")
    return crates, edges, errors


def drawing(text):
    """(line, folder, crate name) of each row of the bird's-eye drawing (the first text block)."""
    m = re.search(r"```text\n(.*?)```", text, re.S)
    if not m:
        return []
    first = text[: m.start()].count("\n") + 2
    rows = []
    for k, line in enumerate(m.group(1).splitlines()):
        r = re.match(r"([\w.-]+)/\s+(\S+)", line)
        if r:
            rows.append((first + k, r.group(1), r.group(2)))
    return rows


def main():
    global DOC
    if len(sys.argv) > 1:
        DOC = os.path.abspath(sys.argv[1])
    with open(DOC, encoding="utf-8") as f:
        text = f.read()
    problems = []
    for lineno, tok, ctx in check_paths(text):
        where = f" (looked up from the root{', ' + ctx + '/ and ' + ctx + '/src/' if ctx else ''})"
        problems.append(f"docs/ARCHITECTURE.md:{lineno}: `{tok}` does not exist{where}")

    folders, cargo_edges = cargo_graph()
    crates, edges, errors = doc_graph(text)
    problems += errors
    for a, b in sorted(cargo_edges - edges):
        problems.append(f"crate graph: cargo metadata has {a} -> {b}, the page does not")
    for a, b in sorted(edges - cargo_edges):
        problems.append(f"crate graph: the page has {a} -> {b}, cargo metadata does not")
    for c in sorted(set(folders) - crates):
        problems.append(f"crate graph: crate {c} ({folders[c]}/) is not in the page's graph")
    for c in sorted(crates - set(folders)):
        problems.append(f"crate graph: the page names crate {c}, which cargo metadata does not have")

    by_folder = {v: k for k, v in folders.items()}
    drawn = set()
    for lineno, folder, name in drawing(text):
        have = by_folder.get(folder)
        drawn.add(have)
        if have is None:
            problems.append(f"docs/ARCHITECTURE.md:{lineno}: the drawing's {folder}/ has no crate")
        elif name != have:
            problems.append(f"docs/ARCHITECTURE.md:{lineno}: the drawing calls {folder}/ {name}; "
                            f"its package is {have}")
    for c in sorted(set(folders) - drawn - NOT_DRAWN):
        problems.append(f"bird's-eye drawing: crate {c} ({folders[c]}/) is not drawn")

    for p in problems:
        print(p)
    if problems:
        print(f"{len(problems)} difference(s) between docs/ARCHITECTURE.md and the repository")
        return 1
    print(f"docs/ARCHITECTURE.md: every path exists; the crate graph ({len(edges)} edges) is cargo metadata's")
    return 0


if __name__ == "__main__":
    sys.exit(main())
