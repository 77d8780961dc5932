"""The C project writer and ``rocket-sym codegen``: layout, prefix, provenance and bad input."""

import re
import shutil
import subprocess

import pytest
from codegen_c_support import compiler, make

from rocket_sym import __version__
from rocket_sym.cli import main
from rocket_sym.codegen.c_project import TARGETS, check_targets, generate_c, render_c
from rocket_sym.codegen.cache import model_key
from rocket_sym.errors import InputError
from rocket_sym.commands.codegen import generate


@pytest.fixture(scope="module")
def prefixed(tmp_path_factory):
    """All targets with the prefix ``pp_``, built."""
    out = tmp_path_factory.mktemp("c_project")
    project = generate(out, prefix="pp_")
    make(out)
    return project, out


def test_all_targets_are_registered_in_order():
    assert list(TARGETS) == ["parameters", "dispersion", "solver"]
    assert check_targets(None) == ("parameters", "dispersion", "solver")
    assert check_targets(["solver", "parameters", "solver"]) == ("parameters", "solver")


def test_layout_of_a_full_project(prefixed):
    project, out = prefixed
    assert sorted(project.files) == ["Makefile", "README.md", "drift_ratio_main.c", "pp_dispersion.c",
                                     "pp_parameters.c", "pp_rocket.h", "pp_solver.c", "pp_taylor.c"]
    assert (out / "libpp_rocket.a").exists() and (out / "drift_ratio").exists()
    assert [p.name for p in project.programs] == ["drift_ratio"]


def test_every_exported_symbol_carries_the_prefix(prefixed):
    _, out = prefixed
    if shutil.which("nm") is None:
        pytest.skip("no nm to list the library's symbols")
    listing = subprocess.run(["nm", "-g", "--defined-only", str(out / "libpp_rocket.a")],
                             capture_output=True, text=True, check=True).stdout
    symbols = [line.split()[-1] for line in listing.splitlines() if len(line.split()) == 3]
    assert symbols, listing
    assert all(s.startswith("pp_") for s in symbols), [s for s in symbols if not s.startswith("pp_")]
    assert {"pp_K", "pp_eq43", "pp_drift_ratio", "pp_sensitivities", "pp_check_arguments",
            "pp_taylor_drift_ratio", "pp_taylor_steps"} <= set(symbols)


def test_rocket_sym_written_c_is_warning_free_under_pedantic_c99(prefixed):
    project, out = prefixed
    for name in [n for n in project.files if n.endswith(".c")]:
        done = subprocess.run([compiler(), "-std=c99", "-pedantic", "-Wall", "-Wextra", "-Werror", "-O2",
                               "-I", str(out), "-c", str(out / name), "-o", str(out / (name + ".chk.o"))],
                              capture_output=True, text=True)
        assert done.returncode == 0, f"{name}:\n{done.stderr}"


def test_two_prefixes_link_into_one_program(prefixed, tmp_path):
    project, out = prefixed
    other = tmp_path / "qq"
    generate(other, targets=["solver"], prefix="qq_")
    make(other)
    source = tmp_path / "both.c"
    source.write_text("""#include <stdio.h>
#include "pp_rocket.h"
#include "qq_rocket.h"
int main(void)
{
    double a, b;
    if (pp_drift_ratio(0.1, 0.0, 0.0, 2.0, 1.0, 0.0, 36.0, &a) != PP_OK) return 1;
    if (qq_drift_ratio(0.1, 0.0, 0.0, 2.0, 1.0, 0.0, 36.0, &b) != QQ_OK) return 1;
    printf("%.17g %.17g %.17g\\n", a, b, pp_K(8.4, 1.0, 0.00383, 0.0698, 8.0, 6.0, 1.0));
    return 0;
}
""")
    program = tmp_path / "both"
    subprocess.run([compiler(), "-std=c99", "-O2", "-I", str(out), "-I", str(other), str(source),
                    str(out / "libpp_rocket.a"), str(other / "libqq_rocket.a"), "-lm", "-o", str(program)],
                   check=True, capture_output=True)
    a, b, _ = subprocess.run([str(program)], capture_output=True, text=True, check=True).stdout.split()
    assert a == b and round(float(a), 4) == 0.1085  # Table 3: K = .10, J = 0, tau1 = 2, theta1 = 1


def test_readme_lists_every_function_with_its_signature(prefixed):
    project, _ = prefixed
    readme = project.files["README.md"]
    for routine in project.routines.values():
        assert f"### `{routine.signature('pp_')}`" in readme
    assert ("### `int pp_drift_ratio(double K, double J, double B, double tau1, double theta1, "
            "double thetadot1, double length, double *y_over_x)`") in readme
    assert "| 5 | `theta1` | rad |" in readme
    assert "### Program `drift_ratio K J B tau1 theta1 thetadot1 length`" in readme


def test_files_state_version_and_model_hash_of_the_cache_scheme(prefixed):
    project, _ = prefixed
    assert project.context.model_hash == model_key()
    for name, text in project.files.items():
        assert f"Model hash: {project.context.model_hash}" in text, name
        assert f"rocket-sym {__version__}" in text, name


def test_generation_is_deterministic():
    first = render_c(["parameters"], prefix="d_").files
    assert render_c(["parameters"], prefix="d_").files == first


def test_prefix_changes_names_not_code():
    a = render_c(["parameters"], prefix="a_").files["a_parameters.c"]
    b = render_c(["parameters"], prefix="b_").files["b_parameters.c"]
    assert re.sub(r"\ba_", "X", a) == re.sub(r"\bb_", "X", b)


@pytest.mark.parametrize("prefix", ["", "9lives", "has space", "semi;colon", "x" * 40, "é_"])
def test_bad_prefix_is_refused(prefix):
    with pytest.raises(InputError, match="prefix"):
        render_c(["parameters"], prefix=prefix)


def test_unknown_or_empty_target_is_refused():
    with pytest.raises(InputError, match="unknown target 'fortran'"):
        check_targets(["parameters", "fortran"])
    with pytest.raises(InputError, match="no target chosen"):
        check_targets([])


def test_non_empty_directory_needs_force(tmp_path):
    (tmp_path / "notes.txt").write_text("mine")
    with pytest.raises(InputError, match="not empty.*--force"):
        generate_c(tmp_path, ["parameters"])
    generate_c(tmp_path, ["parameters"], force=True)
    assert (tmp_path / "rs_parameters.c").exists()
    assert (tmp_path / "notes.txt").read_text() == "mine"


def test_out_that_is_a_file_is_refused(tmp_path):
    target = tmp_path / "file"
    target.write_text("x")
    with pytest.raises(InputError, match="not a directory"):
        generate_c(target, ["parameters"])


def test_unwritable_out_is_refused(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("x")
    with pytest.raises(InputError, match="cannot write"):
        generate_c(blocker / "sub", ["parameters"])


def test_command_line_exit_codes(tmp_path, capsys):
    out = tmp_path / "c"
    assert main(["codegen", "--out", str(out), "--targets", "parameters"]) == 0
    assert "wrote 4 files" in capsys.readouterr().out
    before = (out / "rs_parameters.c").read_text()
    (out / "rs_parameters.c").write_text("edited")
    assert main(["codegen", "--out", str(out), "--targets", "parameters"]) == 2
    err = capsys.readouterr().err
    assert "rocket-sym codegen: error: --out" in err and "--force" in err
    assert (out / "rs_parameters.c").read_text() == "edited"
    assert main(["codegen", "--out", str(out), "--targets", "parameters", "--force"]) == 0
    assert (out / "rs_parameters.c").read_text() == before
    assert main(["codegen", "--out", str(tmp_path / "d"), "--targets", "parameters,cobol"]) == 2
    assert "unknown target 'cobol'" in capsys.readouterr().err
    assert main(["codegen", "--out", str(tmp_path / "e"), "--prefix", "1x"]) == 2
    assert "--prefix" in capsys.readouterr().err
    assert not (tmp_path / "d").exists() and not (tmp_path / "e").exists()
