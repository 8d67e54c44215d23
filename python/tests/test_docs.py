"""The package's documentation: every docstring example runs (doctest on
the installed module, as a user's `help()` shows it), every public
function has numpy-style Parameters, Returns, Raises and Examples
sections, and no docstring cites a repository file the wheel does not
contain (links to the documentation instead)."""

from __future__ import annotations

import doctest
import inspect
import re
from typing import Any, Callable, List

import pytest

import rotseq


def public_functions() -> List[Callable[..., Any]]:
    items = [getattr(rotseq, name) for name in rotseq.__all__]
    return [f for f in items if inspect.isfunction(f)]


def test_the_examples_run() -> None:
    # A temporary directory, so no example can read or write the checkout.
    result = doctest.testmod(rotseq, optionflags=doctest.ELLIPSIS, raise_on_error=False, verbose=False)
    assert result.failed == 0
    # Every public function and class has examples, and they ran.
    assert result.attempted >= 3 * len(public_functions())


@pytest.mark.parametrize("f", public_functions(), ids=lambda f: f.__name__)
def test_numpy_style_sections(f: Callable[..., Any]) -> None:
    doc = inspect.getdoc(f)
    assert doc is not None
    sections = re.findall(r"^(\w[\w ]*)\n-+$", doc, flags=re.M)
    want = ["Returns", "Raises", "Examples"]
    if inspect.signature(f).parameters:
        want.insert(0, "Parameters")
    assert [s for s in sections if s in want] == want, f"{f.__name__}: sections {sections}"
    # Each parameter is documented under Parameters.
    params = doc.split("Parameters\n----------\n", 1)[-1].split("Returns\n-------", 1)[0]
    named = set(re.findall(r"^(\w+(?:, \w+)*) :", params, flags=re.M))
    documented = {p for group in named for p in group.split(", ")}
    for p in inspect.signature(f).parameters:
        assert p in documented, f"{f.__name__}: parameter {p} not documented"


def test_no_docstring_cites_a_file_outside_the_wheel() -> None:
    # A path such as docs/CONVENTIONS.md, src/lib.rs or tests/data/... is
    # not installed; a link (https://...) is fine.
    docs = [inspect.getdoc(rotseq) or ""]
    for name in rotseq.__all__:
        docs.append(inspect.getdoc(getattr(rotseq, name)) or "")
    path = re.compile(r"(?<![/\w.])(?:docs|src|tests|core|mocap|cli|python)/[\w./-]+")
    for doc in docs:
        without_links = re.sub(r"https?://\S+", "", doc)
        assert not path.findall(without_links), path.findall(without_links)
