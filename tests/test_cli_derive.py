"""`rocket-sym derive`: the JSON contract (docs/contracts.md), Markdown and LaTeX, and bad options."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from derivation.command import render
from rocket_sym.errors import InputError


@pytest.fixture(scope="module")
def document():
    return json.loads(render("json"))


def test_json_contract(document):
    assert {"equations", "dimensions", "errata"} <= set(document)
    ids = [e["id"] for e in document["equations"]]
    for number in range(1, 28):
        assert str(number) in ids
    assert len(ids) == len(set(ids))
    for e in document["equations"]:
        assert {"id", "status", "dimensionally_consistent", "printed", "derived", "note"} <= set(e)
        assert e["status"] in ("ok", "erratum")
        assert isinstance(e["dimensionally_consistent"], bool)
        assert isinstance(e["printed"], str) and isinstance(e["derived"], str) and e["note"]
    dims = document["dimensions"]
    for name in ("K", "J", "B", "tau", "tau1", "x'", "y'"):
        assert dims[name] == "1", name
    assert dims["k"] == "time**-4"
    assert dims["lambda"] == "length"


def test_json_errata_come_from_the_equations(document):
    by_id = {e["id"]: e for e in document["equations"]}
    assert document["errata"]
    for erratum in document["errata"]:
        assert {"id", "kind", "reason", "printed", "derived"} <= set(erratum)
        assert by_id[erratum["id"]]["status"] == "erratum"
        assert erratum["reason"] in by_id[erratum["id"]]["note"]
    assert by_id["7"]["status"] == "erratum"
    assert by_id["standard_input"]["dimensionally_consistent"] is False
    assert by_id["15"]["status"] == "ok" and by_id["15"]["steps"]


def test_markdown_is_readable():
    text = render("markdown")
    assert text.startswith("# ")
    assert "## The equations of motion" in text
    assert "### (7)" in text
    assert "$$" in text and "**Status:**" in text
    assert "## Errata" in text and "| equation | kind | reason |" in text


def test_latex_is_a_standalone_ascii_document():
    text = render("latex")
    assert text.startswith(r"\documentclass")
    assert text.rstrip().endswith(r"\end{document}")
    assert text.isascii()
    body = text.replace(r"\{", "").replace(r"\}", "")
    assert body.count("{") == body.count("}")
    assert text.count(r"\[") == text.count(r"\]")


def test_render_refuses_unknown_format():
    with pytest.raises(InputError, match="--format"):
        render("xml")


def _cli(*args):
    return subprocess.run([sys.executable, "-m", "rocket_sym.cli", *args], capture_output=True, text=True,
                          timeout=120)


def test_cli_derive_json_exit_0(capsys, document):
    from rocket_sym.cli import main

    assert main(["derive", "--format", "json"]) == 0
    printed = json.loads(capsys.readouterr().out)
    assert printed == document


@pytest.mark.parametrize("args, needle", [
    (("derive", "--format", "xml"), "--format"),
    (("derive", "--bogus"), "--bogus"),
])
def test_cli_derive_bad_input_exit_2(args, needle):
    from rocket_sym.cli import main

    with pytest.raises(SystemExit) as exit_info:
        main(list(args))
    assert exit_info.value.code == 2
    result = _cli(*args)
    assert result.returncode == 2
    assert needle in result.stderr
    assert "Traceback" not in result.stderr
    assert result.stdout == ""


def test_rendered_derivation_is_cached_by_a_key_of_the_source(tmp_path, monkeypatch):
    from derivation import command
    from rocket_sym.codegen import cache as disk
    from rocket_sym.codegen import safe_store

    monkeypatch.setenv("ROCKET_SYM_CACHE_DIR", str(tmp_path))
    text = command.render("markdown")
    path = command._cached_path("markdown")
    assert disk.read_bytes(path).decode("utf-8") == text
    disk.write_bytes(path, "served from the cache".encode("utf-8"))  # a valid entry (with its manifest)
    assert command.render("markdown") == "served from the cache"
    real_key = disk.model_key
    monkeypatch.setattr(disk, "model_key", lambda extra_files=(), options=None: real_key(
        extra_files=extra_files, options={**(options or {}), "changed": True}))
    assert command.render("markdown") == text  # another key (a changed source): recomputed
    monkeypatch.setattr(disk, "model_key", real_key)
    payload = path.with_name(safe_store._manifest(path)["payload"])
    payload.write_bytes(b"\xff\xfe")  # modified after it was written: refused, recomputed
    assert command.render("markdown") == text


def test_the_cached_document_is_keyed_by_the_kernel_level(monkeypatch):
    # The minimax refits of (28)-(30) move with the drift ratios' last bits (FMA or not): a document derived
    # with ROCKET_SYM_ISA=numpy must not be served to a run on the compiled kernel, nor the reverse.
    from derivation.command import _cached_path
    from rocket_sym.numeric import taylor

    monkeypatch.delenv("ROCKET_SYM_ISA", raising=False)
    best = _cached_path("json")
    monkeypatch.setenv("ROCKET_SYM_ISA", "numpy")
    taylor.kernel.cache_clear()  # the kernel in use is looked up once per process
    try:
        assert taylor.kernel().level == "numpy" and _cached_path("json") != best
    finally:
        taylor.kernel.cache_clear()
