"""Mach tables and the standard atmosphere in the fuller model: exact for constant tables, against SciPy with
np.interp, bad tables refused, the ISA's printed values."""

import math
import subprocess
import sys
from importlib.resources import files

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from rocket_sym.errors import InputError
from rocket_sym.numeric.atmosphere import atmosphere
from rocket_sym.numeric.full import integrate
from rocket_sym.numeric.full_rocket import freeze_tables, full_model_of, mach_coverage, restore
from rocket_sym.numeric.rocket import load_rocket

MACH = (0.5, 0.8, 0.9, 1.0, 1.1, 1.3, 2.0)
CN = (8.0, 8.0, 8.4, 9.2, 9.5, 9.0, 8.0)
CM = (6.0, 6.0, 6.6, 7.6, 7.8, 7.0, 5.8)
CD = (0.35, 0.35, 0.42, 0.70, 0.80, 0.72, 0.55)


def _generic_model():
    model, _ = full_model_of(load_rocket(files("rocket_sym.data") / "generic.toml"))
    return model


def _state(flight):
    return np.array([flight.x[0], flight.y[0], flight.vx[0], flight.vy[0], flight.theta[0], flight.q[0],
                     flight.m[0]])


def test_constant_tables_fly_exactly_as_the_constants():
    model = _generic_model()
    constant = model.with_changes(C_N_alpha_table=((0.3, 1.0, 5.0), (model.C_N_alpha,) * 3),
                                  C_M_alpha_table=((0.3, 1.0, 5.0), (model.C_M_alpha,) * 3),
                                  C_D_table=((0.3, 2.0), (model.C_D,) * 2))
    plain = integrate(model, 231.5, 0.01, 0.2, end=("range", 1500.0))
    tabled = integrate(constant, 231.5, 0.01, 0.2, end=("range", 1500.0))
    assert float(tabled.mach_max[0]) > 1.0  # the flight passes the table's points
    a, b = _state(plain), _state(tabled)
    assert np.all(np.abs(a - b) <= 1e-12 * np.maximum(np.abs(a), 1.0)), (a, b)


def _scipy_with_interp(model, burning):
    """The dimensional equations typed out here, the coefficients by np.interp of the tables."""
    c = model

    def rhs(t, z):
        x, y, vx, vy, theta, q, m = z
        V = math.hypot(vx, vy)
        gamma = math.atan2(vy, vx)
        alpha = theta - gamma
        mach = V / c.a_s
        C_N, C_M, C_D = (np.interp(mach, *table) for table in (c.C_N_alpha_table, c.C_M_alpha_table, c.C_D_table))
        T = c.T if burning else 0.0
        dyn = 0.5 * c.rho_a * V**2 * c.A
        lift, drag = C_N * dyn * alpha, C_D * dyn
        fx = T * math.cos(theta) - drag * math.cos(gamma) - lift * math.sin(gamma) + m * c.g * math.sin(c.delta)
        fy = T * math.sin(theta) - drag * math.sin(gamma) + lift * math.cos(gamma) - m * c.g * math.cos(c.delta)
        inertia = c.I - c.kappa_I * (c.M - m)
        moment = (-C_M * dyn * c.D * alpha + c.C_M_q * dyn * c.D * c.D * q / (2 * V)
                  - c.eta * T * c.r_e**2 * q + T * c.epsilon * c.L)
        return [vx, vy, fx / m, fy / m, q, moment / inertia, -c.s_m * c.eta * T]

    return rhs


def test_tables_agree_with_an_independent_scipy_integration_using_np_interp():
    model = _generic_model().with_changes(C_N_alpha_table=(MACH, CN), C_M_alpha_table=(MACH, CM),
                                          C_D_table=(MACH, CD), mass_flow_curve=None, epsilon=0.0005)
    end = 2.2
    flight = integrate(model, 231.5, theta1=0.02, thetadot1=0.3, end=("time", end))
    assert flight.mach_min[0] < 0.8 and flight.mach_max[0] > 1.3  # through every kink of the table
    z = [0.0, 0.0, 231.5, 0.0, 0.02, 0.3, model.M]
    for a, b, burning in ((0.0, model.t_b, True), (model.t_b, end, False)):
        # max_step keeps DOP853 from stepping over a kink unseen; its own error control does the rest.
        sol = solve_ivp(_scipy_with_interp(model, burning), (a, b), z, method="DOP853", rtol=1e-13, atol=1e-13,
                        max_step=2e-3)
        assert sol.success
        z = sol.y[:, -1]
    ours = _state(flight)
    scale = [z[0], z[0], z[2], z[2], 1.0, 1.0, model.M]
    for name, a, b, s in zip(("x", "y", "vx", "vy", "theta", "q", "m"), ours, z, scale):
        assert abs(a - b) / abs(s) < 1e-8, f"{name}: ours {a!r}, SciPy {b!r}"


def test_a_fast_flight_whose_segment_line_would_diverge_is_still_flown_through_the_table():
    # Launched at Mach 1.15 under thrust, the whole piece flown on the 1.1-1.3 segment's line would carry
    # C_Mα = 12.2 - 4 Ma past zero (unstable) by Mach 3 and overflow; the piece is shortened to a run that
    # ends past the segment, so the crossing is found as usual and the flight agrees with SciPy.
    model = _generic_model().with_changes(C_N_alpha_table=(MACH, CN), C_M_alpha_table=(MACH, CM),
                                          C_D_table=(MACH, CD), mass_flow_curve=None)
    end = model.t_b
    flight = integrate(model, 1.15 * model.a_s, theta1=0.01, thetadot1=0.1, end=("time", end))
    ours = _state(flight)
    assert np.all(np.isfinite(ours)) and flight.mach_max[0] > 2.0
    z = [0.0, 0.0, 1.15 * model.a_s, 0.0, 0.01, 0.1, model.M]
    for a, b, burning in ((0.0, min(model.t_b, end), True), (min(model.t_b, end), end, False)):
        if b <= a:
            continue
        sol = solve_ivp(_scipy_with_interp(model, burning), (a, b), z, method="DOP853", rtol=1e-13, atol=1e-13,
                        max_step=2e-3)
        assert sol.success
        z = sol.y[:, -1]
    scale = [z[0], z[0], z[2], z[2], 1.0, 1.0, model.M]
    for name, a, b, s in zip(("x", "y", "vx", "vy", "theta", "q", "m"), ours, z, scale):
        assert abs(a - b) / abs(s) < 1e-8, f"{name}: ours {a!r}, SciPy {b!r}"


def test_freezing_at_the_launch_mach_and_the_coverage_warning():
    model = _generic_model().with_changes(C_N_alpha_table=(MACH, CN), C_M_alpha_table=(MACH, CM))
    frozen = freeze_tables(model, speed=0.95 * model.a_s)
    assert frozen.C_N_alpha == pytest.approx(8.8) and frozen.C_M_alpha == pytest.approx(7.1)
    assert not frozen.has_mach_tables() and not restore(model, "all").has_mach_tables()
    assert restore(model, "all").C_N_alpha == model.C_N_alpha  # the linear theory's constants
    flight = integrate(model, 231.5, end=("range", 2000.0))
    warning, = mach_coverage(model, flight)
    assert "beyond the Mach table's 0.5 to 2" in warning
    assert mach_coverage(model, integrate(model, 231.5, end=("range", 50.0))) == []


def test_atmosphere_values_at_sea_level_and_the_tropopause():
    sea = atmosphere(altitude=0.0)
    assert round(sea.speed_of_sound, 2) == 340.29 and round(sea.density, 3) == 1.225
    assert sea.temperature == pytest.approx(288.15, abs=1e-12)
    top = atmosphere(altitude=11000.0)
    # ISA (ISO 2533) at 11 km: 216.65 K, 0.36392 kg/m³, 295.07 m/s
    assert round(top.temperature, 2) == 216.65 and round(top.density, 5) == 0.36392
    assert round(top.speed_of_sound, 2) == 295.07
    # density given: the ISA altitude of that density, and back
    assert atmosphere(density=top.density).altitude == pytest.approx(11000.0, abs=1e-6)
    assert atmosphere(density=atmosphere(altitude=15000.0).density).altitude == pytest.approx(15000.0, abs=1e-6)
    assert atmosphere(altitude=0.0, temperature=300.0).speed_of_sound == pytest.approx(math.sqrt(1.4 * 287.05287 * 300))
    with pytest.raises(InputError, match="launch.altitude"):
        atmosphere(altitude=30000.0)


def test_the_example_with_tables_validates_and_reports_assumption_3():
    from rocket_sym.numeric.validation import validate

    rocket = load_rocket(files("rocket_sym.data") / "generic-mach.toml")
    v = validate(rocket).to_dict()
    s = v["sources"]["off_axis_thrust"]
    effect = s["effects"]["3_coefficients"]
    assert "note" not in effect and abs(effect["mils"]) > 1e-3 * abs(s["fuller_mils"])
    assert abs(s["restored_minus_linear"]) < 2e-3 * abs(s["linear_mils"])
    assert any(n.startswith("air at launch: altitude 1767.84 m given") for n in v["notes"])


BASE = """
[rocket]
mass = "18.5 lb"
transverse_inertia = "0.75 slug*ft**2"
length = "4.2 ft"
reference_area = "0.04125 ft**2"
reference_diameter = "2.75 in"
thrust = "1300 lbf"
CN_alpha = 8.0
CM_alpha = 6.0

[launch]
speed = "450 knot"
air_density = "0.0020 slug/ft**3"

[full_model.mach_table]
"""


@pytest.mark.parametrize("table, field", [
    ("mach = [0.9, 0.8]\nCN_alpha = [8.0, 8.0]", "full_model.mach_table.mach must increase strictly"),
    ("mach = [0.8, 0.9]\nCN_alpha = [8.0, 8.0, 8.0]", "full_model.mach_table.CN_alpha has 3 values"),
    ("mach = [0.8, 0.9]\nCM_alpha = [6.0, nan]", "full_model.mach_table.CM_alpha[1]"),
    ("mach = [0.8, 0.9]\nCN_alpha = [8.0, \"8 m\"]", "full_model.mach_table.CN_alpha[1]"),
    ("mach = [0.8]\nCN_alpha = [8.0]", "full_model.mach_table.mach has 1 point"),
    ("mach = [0.8, 0.9]", "full_model.mach_table has no coefficient column"),
    ("mach = [0.8, 0.9]\nlift = [1, 2]", "unknown column full_model.mach_table.lift"),
])
def test_bad_tables_are_refused_naming_the_field(tmp_path, table, field):
    path = tmp_path / "bad.toml"
    path.write_text(BASE + table + "\n")
    with pytest.raises(InputError, match=field.replace("[", r"\[").replace("]", r"\]")):
        load_rocket(path)


def test_bad_table_exits_2_from_the_command_line(tmp_path):
    path = tmp_path / "bad.toml"
    path.write_text(BASE + "mach = [0.9, 0.8]\nCN_alpha = [8.0, 8.0]\n")
    run = subprocess.run([sys.executable, "-m", "rocket_sym.cli", "validate", str(path)], capture_output=True,
                         text=True, timeout=120)
    assert run.returncode == 2, run.stderr
    assert "full_model.mach_table.mach" in run.stderr and "Traceback" not in run.stderr


def test_altitude_in_place_of_the_density(tmp_path):
    path = tmp_path / "high.toml"
    path.write_text(BASE.replace('air_density = "0.0020 slug/ft**3"', 'altitude = "11 km"\nair_temperature = "230 K"')
                    .replace("[full_model.mach_table]\n", ""))
    rocket = load_rocket(path)
    assert round(rocket.launch.air_density, 5) == 0.36392
    assert rocket.to_dict()["launch.air_density"]["given"] == "(the ISA density at launch.altitude)"
    model, notes = full_model_of(rocket)
    assert model.a_s == pytest.approx(math.sqrt(1.4 * 287.05287 * 230))
    assert any("air temperature 230 K given" in n for n in notes)


def test_the_mach_crossings_bisection_fallback_closes_a_bracket_regula_falsi_shrinks_from_one_side(monkeypatch):
    """_to_mach bisects after MACH_ITERATIONS of regula falsi (found by review to have no fast test).  Here the
    Mach number rises 1e60 times faster past the point than before it: the Illinois halving of the far end's
    value needs some 200 iterations to balance it, so without the fallback the 104 iterations run out."""
    import numpy as np

    import rocket_sym.numeric.full as full

    def mach(t):
        return 1.0 + np.where(t < 0.3, t - 0.3, 1e60 * (t - 0.3))

    def run(params, omega, tc, zc, dt, record=None):  # the state's speed is a_s Ma (a_s = 1 here)
        z = np.zeros((7, np.size(dt)))
        z[2] = mach(np.asarray(dt, float))
        return z

    monkeypatch.setattr(full, "_run", run)
    start = np.zeros((7, 1))
    start[2] = mach(np.zeros(1))
    dt, z = full._to_mach({}, None, np.zeros(1), start, np.ones(1), mach(np.ones(1)), np.ones(1), np.ones(1))
    assert abs(float(dt[0]) - 0.3) < 1e-12 and abs(float(z[2, 0]) - 1.0) <= full.MACH_TOLERANCE
