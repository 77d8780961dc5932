"""Output folders (issue 16): never written through a symbolic link; a failed reproduce leaves the old
report whole; an OSError at the command line is exit 2 naming the path."""

import errno
import os

import pytest

from rocket_sym.cli import main
from rocket_sym.report import output
from rocket_sym.commands.codegen import generate
from rocket_sym.report.figures import write_figures
from rocket_sym.commands.reproduce import Part, PartResult, reproduce


@pytest.fixture
def precious(tmp_path):
    """A file outside the output folder that a planted link points to."""
    path = tmp_path / "precious.txt"
    path.write_text("do not touch")
    return path


def test_figures_replace_a_planted_link(tmp_path, precious):
    out = tmp_path / "figs"
    out.mkdir()
    (out / "fig01.svg").symlink_to(precious)
    (written,) = write_figures(out, fmt="svg", numbers=[1])
    assert precious.read_text() == "do not touch"
    assert not written.is_symlink() and written.read_text().lstrip().startswith("<?xml")


def test_codegen_force_replaces_planted_links(tmp_path, precious):
    out = tmp_path / "c"
    first = generate(out, ["parameters"])
    victim = sorted(first.files)[0]
    (out / victim).unlink()
    (out / victim).symlink_to(precious)
    generate(out, ["parameters"], force=True)
    assert precious.read_text() == "do not touch"
    assert not (out / victim).is_symlink() and (out / victim).read_text() == first.files[victim]


def _part(name, text, fail=False):
    def write(out, progress):
        output.write_file(out / f"{name}.md", text)
        if fail:
            raise RuntimeError(f"{name} failed")
        return PartResult(name, [f"{name}.md"], text)

    return Part(name, write)


def test_failed_reproduce_leaves_the_old_report_whole(tmp_path, precious):
    out = tmp_path / "report"
    reproduce(out, [_part("tables", "old tables"), _part("fits", "old fits")], progress=lambda m: None)
    (out / "notes.txt").write_text("the user's own")
    (out / "figures.md").symlink_to(precious)
    before = {p.name: (p.read_text() if not p.is_symlink() else "link") for p in out.iterdir()}
    with pytest.raises(RuntimeError, match="fits failed"):
        reproduce(out, [_part("tables", "new tables"), _part("fits", "new fits", fail=True)],
                  progress=lambda m: None)
    after = {p.name: (p.read_text() if not p.is_symlink() else "link") for p in out.iterdir()}
    assert after == before  # old index.md with old tables: not a mix
    assert sorted(p.name for p in tmp_path.iterdir()) == ["precious.txt", "report"]  # no stage left
    reproduce(out, [_part("tables", "new tables"), _part("figures", "new figures")], progress=lambda m: None)
    assert (out / "tables.md").read_text() == "new tables"
    assert (out / "notes.txt").read_text() == "the user's own"
    assert not (out / "figures.md").is_symlink() and precious.read_text() == "do not touch"
    assert not (out / "fits.md").exists()  # the old report's files are replaced by the new report


def test_oserror_at_the_command_line_is_exit_2_naming_the_path(tmp_path, monkeypatch, capsys):
    target = tmp_path / "figs" / "fig01.png"

    def full(path, data):
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC), str(path))

    monkeypatch.setattr("rocket_sym.report.figures.write_file", full)
    assert main(["figures", "--out", str(tmp_path / "figs")]) == 2
    err = capsys.readouterr().err
    assert f"{target}: No space left on device" in err and "Traceback" not in err


def test_out_that_is_a_file_is_refused(tmp_path, capsys):
    path = tmp_path / "file"
    path.write_text("x")
    assert main(["reproduce", "--out", str(path)]) == 2
    assert "exists and is not a directory" in capsys.readouterr().err
