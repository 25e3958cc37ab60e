"""The type stub's docstrings against the native module's: the Rust doc comments are the one
source of the documentation, and every docstring of _native.pyi must be the first paragraph of
the runtime `__doc__` it stands for (white space folded). A stub docstring edited by hand, or a
Rust doc comment changed without its stub, fails here."""

import ast
import inspect
import re
from pathlib import Path

import rotorsim._native as native

STUB = Path(__file__).resolve().parents[1] / "python" / "rotorsim" / "_native.pyi"


def _folded(text):
    return re.sub(r"\s+", " ", text).strip()


def _first_paragraph(doc):
    return _folded(inspect.cleandoc(doc or "").split("\n\n")[0])


def _stub_docstrings():
    """(dotted name, stub docstring, runtime object) of every documented stub entry."""
    out = []

    def walk(nodes, owner, prefix):
        for node in nodes:
            if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
                obj = getattr(owner, node.name, None)
                doc = ast.get_docstring(node)
                if doc is not None:
                    out.append((prefix + node.name, doc, obj))
                if isinstance(node, ast.ClassDef):
                    walk(node.body, obj, node.name + ".")

    walk(ast.parse(STUB.read_text()).body, native, "")
    return out


def test_every_stub_docstring_is_the_native_doc():
    entries = _stub_docstrings()
    assert len(entries) >= 30, f"only {len(entries)} documented stub entries: is the stub read?"
    wrong = []
    for name, doc, obj in entries:
        assert obj is not None, f"_native.pyi documents {name}, which the native module lacks"
        want = _first_paragraph(obj.__doc__)
        if _folded(doc) != want:
            wrong.append(f"{name}:\n  stub: {_folded(doc)}\n  Rust: {want}")
    assert not wrong, "stub docstrings differ from the Rust doc comments:\n" + "\n".join(wrong)
