#!/usr/bin/env python3
"""Every repository file a doc or a doc comment mentions exists.

Scans the Markdown files and the `//!` / `///` comments of the Rust sources
for things that look like repository paths (`docs/CONVENTIONS.md`,
`core/src/decompose.rs`, `ACCURACY.md`, `katex-header.html`...) and checks
each one exists: relative to the repository root, to the mentioning file's
folder, to its crate, or (for a bare file name) anywhere in the tree. Bare
names of data files (`right-hip.csv`, `arm.svg`) are a user's own files in
examples and are not checked; paths with a folder, and bare `.md`, `.rs` and
`.toml` names, are.
Prints each dangling mention as `file:line: name` and exits 1 if any.

Usage: python3 scripts/check_doc_paths.py
"""

import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SKIP_DIRS = {"target", ".git", "node_modules", "venv", ".venv", "corpus", "artifacts"}
EXTS = ("md", "rs", "toml", "py", "svg", "html", "c3d", "csv", "snap", "h", "m", "txt", "sh", "pyi", "yml")
# A path-like token: optional folders, a file name, one of the extensions.
PATH = re.compile(r"(?<![\w./-])((?:[\w.-]+/)*[\w-]+(?:\.[\w-]+)*\.(?:%s))(?![\w/])" % "|".join(EXTS))
# Names that are not repository files: crate-external files the docs talk
# about (a user's own output, other projects' sources).
EXTERNAL = re.compile(
    r"^(right-hip\.csv|out\.csv|angles\.csv|trial\.(c3d|csv)|FILE\.(csv|svg|c3d)|my[-_].*|"
    r".*\.h$|.*\.m$|lib\.rs|main\.rs|mod\.rs|build\.rs|Cargo\.toml|README\.md|"
    r"euler\.py|rotation\.rs|rotation_.*\.rs|ctxt\.rs|args\.rs|ast\.rs|valid\.rs|expand\.rs|fallback\.rs|"
    r"test_helpers\.rs|architecture\.md|EulerAngles\.c|setup\.py|conftest\.py)$"
)


def files():
    for dirpath, dirnames, filenames in os.walk(ROOT):
        dirnames[:] = [d for d in dirnames if d not in SKIP_DIRS and not d.startswith(".")]
        for f in filenames:
            yield os.path.join(dirpath, f)


def all_names():
    return {os.path.basename(p) for p in files()}


def crate_root(path):
    d = os.path.dirname(path)
    while d.startswith(ROOT) and d != ROOT:
        if os.path.exists(os.path.join(d, "Cargo.toml")) or os.path.exists(os.path.join(d, "pyproject.toml")):
            return d
        d = os.path.dirname(d)
    return ROOT


def doc_lines(path):
    with open(path, encoding="utf-8", errors="replace") as fh:
        lines = fh.readlines()
    if path.endswith(".md"):
        for i, line in enumerate(lines, 1):
            yield i, line
    else:
        for i, line in enumerate(lines, 1):
            s = line.strip()
            if s.startswith("//!") or s.startswith("///"):
                yield i, s
            elif "#[doc" in s or "#![doc" in s:
                yield i, s


def main():
    names = all_names()
    bad = []
    for path in files():
        if not (path.endswith(".md") or path.endswith(".rs")):
            continue
        rel = os.path.relpath(path, ROOT)
        if rel.startswith(("snapshots/", "fuzz/corpus", "python/target")):
            continue
        base_dirs = [ROOT, os.path.dirname(path), crate_root(path), os.path.join(crate_root(path), "src")]
        for lineno, line in doc_lines(path):
            # Links to the web and Rust paths are not files.
            line = re.sub(r"https?://\S+|\bdocs\.rs\b|\$PWD/", "", line)
            for m in PATH.finditer(line):
                name = m.group(1).rstrip(".")
                if EXTERNAL.match(name) and "/" not in name:
                    continue
                # A user's own file in an example command (`./trial.c3d`,
                # `--output right-hip.csv`): only repository paths (with a
                # folder) and bare names of docs and sources are checked.
                if name.startswith("./") or m.start() > 0 and line[m.start() - 1] == "/":
                    continue
                if "/" not in name and not name.endswith((".md", ".rs", ".toml")):
                    continue
                if "/" not in name:
                    if name in names:
                        continue
                elif any(os.path.exists(os.path.join(b, name)) for b in base_dirs):
                    continue
                # `../snapshots/x` style paths relative to a crate folder.
                if any(os.path.exists(os.path.normpath(os.path.join(b, name))) for b in base_dirs):
                    continue
                bad.append(f"{rel}:{lineno}: {name}")
    for b in bad:
        print(b)
    if bad:
        print(f"{len(bad)} mention(s) of files that are not in the repository")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
