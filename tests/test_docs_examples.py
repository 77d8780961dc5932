"""Every ```python block in docs/*.md and README.md runs (from the repository root), so the documentation
stays true."""

from __future__ import annotations

import os
import re
from pathlib import Path

import pytest

DOCS = Path(__file__).resolve().parent.parent / "docs"
_BLOCK = re.compile(r"^```python[^\n]*\n(.*?)^```", re.DOTALL | re.MULTILINE)


def _blocks():
    for page in [*sorted(DOCS.glob("*.md")), DOCS.parent / "README.md"]:
        text = page.read_text(encoding="utf-8")
        for match in _BLOCK.finditer(text):
            line = text[:match.start()].count("\n") + 1
            yield pytest.param(page, match.group(1), id=f"{page.name}:{line}")


BLOCKS = list(_blocks())


def test_docs_have_examples():
    assert DOCS.is_dir()
    assert BLOCKS, "no ```python blocks found in docs/*.md"


@pytest.mark.parametrize("page, code", BLOCKS)
def test_docs_example_runs(page, code, monkeypatch):
    monkeypatch.chdir(DOCS.parent)
    monkeypatch.setenv("MPLBACKEND", "Agg")
    namespace = {"__name__": f"docs_example_{page.stem}", "__file__": str(page)}
    exec(compile(code, f"{page}", "exec"), namespace)  # noqa: S102 - our own documentation
    assert os.getcwd() == str(DOCS.parent)
