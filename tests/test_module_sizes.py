"""No module of the package over 600 lines (issue 9's rule: small modules with one job each)."""

from pathlib import Path

import rocket_sym

LIMIT = 600


def test_no_module_is_over_600_lines():
    root = Path(rocket_sym.__file__).parent
    sizes = {str(p.relative_to(root)): len(p.read_text(encoding="utf-8").splitlines()) for p in root.rglob("*.py")}
    assert len(sizes) > 50  # the package was found
    assert {p: n for p, n in sizes.items() if n > LIMIT} == {}
