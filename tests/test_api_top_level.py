"""The public API at the top level: lazy, listed, and pleasant at a prompt and in a notebook."""

from __future__ import annotations

import math
import pydoc
import subprocess
import sys
from importlib.resources import files

import numpy as np
import pytest

import rocket_sym
from rocket_sym.markdown import row_cells

PUBLIC = ("drift_ratio", "trajectory", "Trajectory", "sensitivities", "load_rocket", "rocket_from_dict",
          "rocket_parameters", "assess", "derive", "tables", "InputError")


def test_public_names_are_listed():
    assert set(PUBLIC) <= set(rocket_sym.__all__)
    assert set(PUBLIC) <= set(dir(rocket_sym))
    text = pydoc.render_doc(rocket_sym, renderer=pydoc.plaintext)
    for name in PUBLIC:
        assert name in text, name
    with pytest.raises(AttributeError, match="no attribute 'nope'"):
        rocket_sym.nope  # noqa: B018


def test_import_is_lazy():
    heavy = "sorted(m for m in ('sympy', 'casadi', 'scipy', 'matplotlib') if m in sys.modules)"
    code = (f"import sys, rocket_sym; print({heavy}); rocket_sym.assess; rocket_sym.rocket_parameters; "
            f"rocket_sym.tables; print({heavy}); rocket_sym.derive; print('sympy' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    # Nothing heavy on import, nor on reaching the numeric functions; derive is SymPy's, and says so.
    assert out.stdout.split() == ["[]", "[]", "True"], out.stdout


def _tables_are_whole(markdown: str):
    """Every table row has as many cells as its header."""
    header = None
    for line in markdown.splitlines():
        if line.startswith("|"):
            if header is None:
                header = row_cells(line)
            assert row_cells(line) == header, line
        else:
            header = None


@pytest.fixture(scope="module")
def ffar():
    return rocket_sym.load_rocket(files("rocket_sym.data") / "ffar-mk4.toml")


def test_rocket_parameters_assessment_display(ffar):
    shown = repr(ffar)
    assert "M = 8.39146 kg" in shown and "T = 3336.17 N" in shown and len(shown) < 600
    _tables_are_whole(ffar._repr_markdown_())
    p = rocket_sym.rocket_parameters(ffar)
    assert f"K = {p.K:.6g}," in repr(p) and " m," in repr(p)
    assert f"| K (17) | {p.K:.6g} | 1 |" in p._repr_markdown_()
    a = rocket_sym.assess(ffar)
    assert len(repr(a)) < 800
    md = a._repr_markdown_()
    _tables_are_whole(md)
    for e in a.errors:
        assert f"{e.mils:.3g}" in md
    assert [r["id"] for r in a.records()] == [e.id for e in a.errors]


def test_derived_equation_shows_in_latex():
    eq = rocket_sym.derive("17")
    assert eq is rocket_sym.derive(17)  # the same record, by number or string
    assert eq._repr_latex_().startswith("$$") and r"C_{N \alpha}" in eq._repr_latex_()
    assert len(repr(eq)) < 300
    everything = rocket_sym.derive()
    assert "17" in everything and len(repr(everything)) < 300
    _tables_are_whole(everything._repr_markdown_())
    with pytest.raises(rocket_sym.InputError, match="'99' is not derived"):
        rocket_sym.derive("99")


def test_tables_result():
    t = rocket_sym.tables()
    assert len(t) == 288 and len(repr(t)) < 200
    rows = t.records()
    first = next(r for r in rows if r["table"] == 1 and r["tau1"] == 0.5 and r["case"] == "yaw_angle")
    assert (round(first["y_over_x"], 3), first["printed"]) == (0.593, ".593")
    _tables_are_whole(t._repr_markdown_())


def test_trajectory_repr_records_and_states():
    t = rocket_sym.trajectory(K=0.05, J=0.0, B=0.0, tau1=1.0, theta1=1.0)
    assert len(repr(t)) < 300
    # The ends are exactly where the flight starts and was asked to end.
    assert t.x[0] == 0.5 and t.x[-1] == 36.5 and t.distance[-1] == 36.0
    rows = t.records()
    assert len(rows) == t.distance.size and set(rows[0]) == set(t.SAMPLED)
    # The integrated rates against differences of finely sampled values (an independent way).
    fine = rocket_sym.trajectory(K=0.05, J=0.0, B=0.0, tau1=1.0, theta1=1.0, points=4001)
    assert np.allclose(fine.ydot, np.gradient(fine.y, fine.tau, edge_order=2), atol=1e-4)
    assert np.allclose(fine.thetadot, np.gradient(fine.theta, fine.tau, edge_order=2), atol=1e-4)
    # α = θ − ẏ/τ (the angle of attack of "The forces acting", dimensionless): 0 where the rocket has
    # turned into its flight path, θ at launch.
    assert np.allclose(t.alpha, t.theta - t.ydot / t.tau, atol=1e-12)
    assert t.alpha[0] == 1.0
    d = t.to_dict()
    assert {"distance", "x", "tau", "theta", "y", "y_over_x", "final_y_over_x", "alpha", "ydot",
            "thetadot"} <= set(d)


def test_trajectory_plot_returns_axes_with_the_data():
    t = rocket_sym.trajectory(K=0.0, J=0.0, B=1.0, tau1=2.0, points=41)
    ax = t.plot(["y_over_x", "alpha"])
    lines = ax.get_lines()
    assert [line.get_label() for line in lines] == ["y_over_x", "alpha"]
    assert np.array_equal(lines[0].get_ydata(), t.y_over_x)
    assert math.isclose(lines[0].get_xdata()[-1], 36.0)
    from matplotlib.figure import Figure

    own = Figure().subplots()
    assert t.plot(ax=own) is own
    with pytest.raises(rocket_sym.InputError, match="'speed' is not one of"):
        t.plot(["speed"])
