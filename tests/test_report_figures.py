"""Figures 1-13: the data in the figure objects (curves, labels, styles, marked points), not pixels."""

import subprocess
import sys

import numpy as np
import pytest

import rocket_sym
from rocket_sym.errors import InputError
from rocket_sym.report import grid
from rocket_sym.report.figure_catalog import FIGURES, FLIGHT_K, FLIGHT_TAU1, figure
from rocket_sym.report.figures import K_COLORS, SWEEP_TAU1, make_figure, write_figures
from rocket_sym.report.fits import printed_tables_1_4

# The report's captions, as listed at the end of the report (FIG.12 has its space restored).
REPORT_CAPTIONS = {
    1: r"FIG. 1 YAWING MOTION ($\theta_1 = 1.0$)",
    2: r"FIG. 2 LATERAL DRIFT ($\theta_1 = 1.0$)",
    3: r"FIG. 3 YAWING MOTION ($\dot{\theta}_1 = 1.0$)",
    4: r"FIG. 4 LATERAL DRIFT ($\dot{\theta}_1 = 1.0$)",
    5: "FIG. 5 YAWING MOTION WITH OFF-AXIS THRUST",
    6: "FIG. 6 LATERAL DRIFT WITH OFF-AXIS THRUST",
    7: "FIG. 7 INITIAL YAW ANGLE",
    8: "FIG. 8 INITIAL YAW ANGLE WITH JET DAMPING",
    9: "FIG. 9 INITIAL YAW RATE",
    10: "FIG. 10 INITIAL YAW RATE WITH JET DAMPING",
    11: "FIG. 11 OFF-AXIS THRUST",
    12: "FIG. 12 OFF-AXIS THRUST WITH JET DAMPING",
    13: r"FIG. 13 $\tau_1^2\, y/x$ VERSUS $\tau_1$",
}

# What the report's text says each figure shows: (case, J of the curves).
REPORT_CONTENT = {
    1: ("yaw_angle", (0.0, 0.5)), 2: ("yaw_angle", (0.0, 0.5)),
    3: ("yaw_rate", (0.0, 0.5)), 4: ("yaw_rate", (0.0, 0.5)),
    5: ("off_axis_thrust", (0.0, 0.5)), 6: ("off_axis_thrust", (0.0, 0.5)),
    7: ("yaw_angle", (0.0,)), 8: ("yaw_angle", (0.5,)),
    9: ("yaw_rate", (0.0,)), 10: ("yaw_rate", (0.5,)),
    11: ("off_axis_thrust", (0.0,)), 12: ("off_axis_thrust", (0.5,)),
    13: ("yaw_rate", (0.0,)),
}


@pytest.fixture(scope="module")
def figures():
    return {n: make_figure(n) for n in FIGURES}


def curves(fig):
    """Lines that appear in the legend (the computed curves), by label."""
    return {line.get_label(): line for line in fig.axes[0].get_lines() if not line.get_label().startswith("_")}


def by_gid(fig, prefix):
    return {line.get_gid(): line for line in fig.axes[0].get_lines()
            if line.get_gid() and line.get_gid().startswith(prefix)}


def case_inputs(case):
    return grid.CASES[case]


def test_catalog_matches_the_reports_description_of_each_figure():
    assert sorted(FIGURES) == list(range(1, 14))
    for number, (case, J) in REPORT_CONTENT.items():
        assert (FIGURES[number].case, FIGURES[number].J) == (case, J), number
    with pytest.raises(InputError, match="figure: 14 is not a figure"):
        figure(14)


@pytest.mark.parametrize("number", sorted(FIGURES))
def test_title_is_the_reports_caption_and_axes_are_labelled(figures, number):
    fig = figures[number]
    assert fig.get_suptitle() == REPORT_CAPTIONS[number]
    ax = fig.axes[0]
    assert ax.get_xlabel() and ax.get_ylabel()
    assert ax.get_legend() is not None
    width, height = fig.get_size_inches()
    assert 5 <= width <= 8 and 3.5 <= height <= 6


@pytest.mark.parametrize("number", [1, 2, 3, 4, 5, 6])
def test_flight_figures_show_J_0_solid_and_J_05_dashed(figures, number):
    lines = curves(figures[number])
    assert list(lines) == ["$J = 0$", "$J = 0.5$"]
    assert lines["$J = 0$"].get_linestyle() == "-"
    assert lines["$J = 0.5$"].get_linestyle() == "--"
    for line in lines.values():
        assert line.get_color() == K_COLORS[FLIGHT_K]
        d = line.get_xdata()
        assert d[0] == 0.0 and d[-1] == pytest.approx(grid.LENGTH)
        assert np.all(np.diff(d) > 0)
    assert "x - x_1" in figures[number].axes[0].get_xlabel()
    assert "tau_1 = 1" in figures[number].axes[0].get_title()


@pytest.mark.parametrize("number", [2, 4, 6])
def test_drift_curves_equal_drift_ratio_flown_to_each_sample_distance(figures, number):
    """y/x read off the curve at a distance d equals drift_ratio integrated to length = d (another grid)."""
    case = case_inputs(FIGURES[number].case)
    for J, line in zip((0.0, 0.5), curves(figures[number]).values()):
        d, y_over_x = line.get_xdata(), line.get_ydata()
        pick = np.array([len(d) // 7, len(d) // 3, len(d) // 2, len(d) - 1])
        expected = rocket_sym.drift_ratio(FLIGHT_K, J, case["B"], FLIGHT_TAU1, theta1=case["theta1"],
                                          thetadot1=case["thetadot1"], length=d[pick])
        np.testing.assert_allclose(y_over_x[pick], expected, rtol=1e-7, atol=1e-12)


@pytest.mark.parametrize("number", [1, 3, 5])
def test_yaw_curves_are_the_trajectory_theta(figures, number):
    case = case_inputs(FIGURES[number].case)
    for J, line in zip((0.0, 0.5), curves(figures[number]).values()):
        t = rocket_sym.trajectory(FLIGHT_K, J, case["B"], FLIGHT_TAU1, theta1=case["theta1"],
                                  thetadot1=case["thetadot1"], points=len(line.get_xdata()))
        np.testing.assert_allclose(line.get_ydata(), t.theta, rtol=1e-12, atol=1e-14)
        assert line.get_ydata()[0] == pytest.approx(case["theta1"])
    # Jet damping damps the yaw oscillation: the J = .5 curve swings less after the first cycle.
    solid, dashed = (line.get_ydata()[len(line.get_ydata()) // 3:] for line in curves(figures[number]).values())
    assert np.ptp(dashed) < np.ptp(solid)


@pytest.mark.parametrize("number", [7, 8, 9, 10, 11, 12, 13])
def test_sweep_figures_have_one_curve_per_K_in_its_colour(figures, number):
    spec = FIGURES[number]
    lines = curves(figures[number])
    assert list(lines) == [f"$K = {K:.2f}$" for K in grid.K_VALUES]
    for K, line in zip(grid.K_VALUES, lines.values()):
        assert line.get_color() == K_COLORS[K]
        assert line.get_linestyle() == ("--" if spec.J == (0.5,) else "-")
        np.testing.assert_array_equal(line.get_xdata(), SWEEP_TAU1)
        assert len(line.get_xdata()) >= 100


@pytest.mark.parametrize("number", [7, 8, 9, 10, 11, 12, 13])
def test_sweep_curves_and_marks_equal_drift_ratio(figures, number):
    spec = FIGURES[number]
    case = case_inputs(spec.case)
    factor = (lambda t: t**2) if number == 13 else (lambda t: np.ones_like(t))
    lines = list(curves(figures[number]).values())
    marks = by_gid(figures[number], "table-points")
    assert sorted(marks) == sorted(f"table-points K={K:g}" for K in grid.K_VALUES)
    sample = np.array([3, 40, 77, 145])  # tau1 = .36, 1.1, 1.84, 3.2
    for K, line in zip(grid.K_VALUES, lines):
        tau1 = np.asarray(line.get_xdata())[sample]
        expected = factor(tau1) * rocket_sym.drift_ratio(K, spec.J[0], case["B"], tau1, theta1=case["theta1"],
                                                         thetadot1=case["thetadot1"])
        np.testing.assert_allclose(np.asarray(line.get_ydata())[sample], expected, rtol=1e-9)
        mark = marks[f"table-points K={K:g}"]
        np.testing.assert_array_equal(mark.get_xdata(), grid.TAU1_VALUES)
        table = factor(np.asarray(grid.TAU1_VALUES)) * rocket_sym.drift_ratio(
            K, spec.J[0], case["B"], np.asarray(grid.TAU1_VALUES), theta1=case["theta1"],
            thetadot1=case["thetadot1"])
        np.testing.assert_allclose(mark.get_ydata(), table, rtol=1e-9)
        # The curve passes through its marks (the fine grid contains the tables' tau1).
        at_marks = np.searchsorted(np.round(line.get_xdata(), 9), np.round(grid.TAU1_VALUES, 9))
        np.testing.assert_allclose(np.asarray(line.get_ydata())[at_marks], mark.get_ydata(), rtol=1e-9)


def test_marked_points_are_the_16_grid_points_of_each_sweep_figure(figures):
    for number in (7, 8, 9, 10, 11, 12, 13):
        marks = by_gid(figures[number], "table-points")
        points = {(gid.split("=")[1], float(t)) for gid, line in marks.items() for t in line.get_xdata()}
        assert points == {(f"{K:g}", t) for K in grid.K_VALUES for t in grid.TAU1_VALUES}


@pytest.mark.parametrize("number", [7, 9, 11, 13])
def test_J0_figures_mark_the_printed_values_of_tables_1_to_4(figures, number):
    spec = FIGURES[number]
    printed = printed_tables_1_4()[spec.case]
    crosses = by_gid(figures[number], "printed")
    marks = by_gid(figures[number], "table-points")
    assert len(crosses) == 4
    factor = np.square(grid.TAU1_VALUES) if number == 13 else 1.0
    for i, K in enumerate(grid.K_VALUES):
        np.testing.assert_allclose(crosses[f"printed K={K:g}"].get_ydata(), factor * printed[i])
        # Computed and printed agree to the printed precision (3 significant digits: 0.5 % or better).
        np.testing.assert_allclose(marks[f"table-points K={K:g}"].get_ydata(),
                                   crosses[f"printed K={K:g}"].get_ydata(), rtol=5e-3)


@pytest.mark.parametrize("number", [8, 10, 12])
def test_jet_damping_figures_have_no_printed_values_in_this_copy(figures, number):
    assert by_gid(figures[number], "printed") == {}
    assert "not in this copy" in figures[number].axes[0].get_title()


def test_final_y_over_x_figures_use_a_log_scale_and_figure_13_a_linear_one(figures):
    assert all(figures[n].axes[0].get_yscale() == "log" for n in range(7, 13))
    assert figures[13].axes[0].get_yscale() == "linear"


def test_figure_13_has_a_maximum_for_K_0_inside_the_range(figures):
    """The report: "the operating point could be placed near a maximum in its K-curve" (figure 13)."""
    line = curves(figures[13])["$K = 0.00$"]
    peak = int(np.argmax(line.get_ydata()))
    assert 0 < peak < len(line.get_ydata()) - 1


def test_figures_need_no_pyplot():
    code = ("import sys; from rocket_sym.report.figures import make_figure; make_figure(7); "
            "print('matplotlib.pyplot' in sys.modules)")
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert result.stdout.strip() == "False"


def test_bad_input_is_refused_with_the_field_named(tmp_path):
    with pytest.raises(InputError, match="--format: 'gif'"):
        write_figures(tmp_path, "gif")
    (tmp_path / "file").write_text("x")
    with pytest.raises(InputError, match="--out: .* exists and is not a directory"):
        write_figures(tmp_path / "file", "png")
    with pytest.raises(InputError, match="figure: 0 is not a figure"):
        make_figure(0)


def test_command_writes_13_png_figures_and_the_rolling_rocket_s(tmp_path):
    out = tmp_path / "figs"
    result = subprocess.run([sys.executable, "-m", "rocket_sym.cli", "figures", "--out", str(out)],
                            capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    from rocket_sym.outdir import MARKER
    from rocket_sym.report.rolling import FIGURE_STEMS

    files = sorted(f for f in out.iterdir() if f.name != MARKER)
    assert [f.name for f in files] == sorted([f"fig{n:02d}.png" for n in range(1, 14)]
                                             + [f"{stem}.png" for stem in FIGURE_STEMS])
    assert (out / MARKER).is_file()  # what it wrote, listed: a second run into out is accepted
    for f in files:
        assert f.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
        assert f.stat().st_size > 10_000


def test_command_bad_format_exits_2(tmp_path):
    result = subprocess.run([sys.executable, "-m", "rocket_sym.cli", "figures", "--out", str(tmp_path),
                             "--format", "gif"], capture_output=True, text=True)
    assert result.returncode == 2
    assert "--format" in result.stderr and "Traceback" not in result.stderr


@pytest.mark.parametrize("fmt, magic", [("svg", b"<?xml"), ("pdf", b"%PDF")])
def test_write_figures_other_formats_report_progress(tmp_path, fmt, magic):
    messages = []
    paths = write_figures(tmp_path, fmt, progress=messages.append, numbers=[2, 7])
    assert [p.name for p in paths] == [f"fig02.{fmt}", f"fig07.{fmt}"]
    assert len(messages) == 2 and "figure 7" in messages[1]
    assert all(p.read_bytes().lstrip().startswith(magic) for p in paths)


@pytest.mark.parametrize("key", ["28", "29", "30"])
def test_fit_figures_plot_the_relative_errors_the_fits_report(key):
    from rocket_sym.report.figures import fit_figure
    from rocket_sym.report.fits import check_all

    check = check_all()[key]
    fig = fit_figure(key, check)
    assert fig.get_suptitle() == f"EQUATION ({key}) AGAINST THE COMPUTED y/x"
    printed = by_gid(fig, "printed-formula")
    refit = by_gid(fig, "refit")
    assert len(printed) == len(refit) == 4
    worst_printed = max(np.abs(line.get_ydata()).max() for line in printed.values())
    worst_refit = max(np.abs(line.get_ydata()).max() for line in refit.values())
    assert worst_printed == pytest.approx(100 * check.printed.fine_max_rel_error, rel=1e-9)
    assert worst_refit == pytest.approx(100 * check.refit_errors.fine_max_rel_error, rel=1e-9)
    assert ("label names" in fig.axes[0].get_title()) == (not check.label_consistent)
