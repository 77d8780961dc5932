"""Every document the code names is in the repository (issue 9: no pointer to a document that is not there)."""

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
_NAMED = re.compile(r"(?<![\w/.])((?:docs|examples|benchmarks)/[\w./-]+\.(?:md|toml|py|ipynb))")


def named_documents(text: str) -> set[str]:
    """Repository paths under ``docs/``, ``examples/`` or ``benchmarks/`` that ``text`` names."""
    return {m.rstrip(".") for m in _NAMED.findall(text)}


def test_every_named_document_exists():
    sources = [*ROOT.glob("rocket_sym/**/*.py"), *ROOT.glob("derivation/**/*.py"), ROOT / "README.md"]
    missing = sorted(f"{path.relative_to(ROOT)}: {name}" for path in sources
                     for name in named_documents(path.read_text()) if not (ROOT / name).exists())
    assert not missing, missing


def test_the_check_sees_a_missing_document():
    assert named_documents("rules in ``docs/cache.md``; see docs/safety.md.") == {"docs/cache.md", "docs/safety.md"}
    assert not (ROOT / "docs/cache.md").exists()
