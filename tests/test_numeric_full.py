"""The fuller model integrated (rocket_sym.numeric.full): against the linear model, against SciPy, invariants."""

import math
from importlib.resources import files

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from rocket_sym.errors import InputError
from rocket_sym.numeric.api import drift_ratio
from rocket_sym.numeric.full import FullModel, integrate
from rocket_sym.numeric.parameters import rocket_parameters, thrust_offset_for_B
from rocket_sym.numeric.rocket import load_rocket


def _generic():
    rocket = load_rocket(files("rocket_sym.data") / "generic.toml")
    return rocket, rocket_parameters(rocket)


def _report_model(rocket, epsilon=0.0):
    v = rocket.symbol_values()
    return FullModel.report(M=v["M"], I=v["I"], L=v["L"], A=v["A"], D=v["D"], T=v["T"],
                            C_N_alpha=v["C_N_alpha"], C_M_alpha=v["C_M_alpha"], rho_a=v["rho_a"], mu=v["mu"],
                            r_e=v["r_e"], epsilon=epsilon)


def _unit_case_departure(case, size):
    """Relative difference of the fuller model's y/(x - x1) from drift_ratio for one unit case."""
    rocket, p = _generic()
    X = 36 * p.lambda_m / (2 * math.pi)
    if case == "yaw_angle":
        flight = integrate(_report_model(rocket), rocket.launch.speed, theta1=size, end=("range", X))
        linear = drift_ratio(p.K, p.J, 0.0, p.tau1, theta1=1.0)
    elif case == "yaw_rate":
        flight = integrate(_report_model(rocket), rocket.launch.speed, thetadot1=size / p.thetadot_factor_s,
                           end=("range", X))
        linear = drift_ratio(p.K, p.J, 0.0, p.tau1, thetadot1=1.0)
    else:
        epsilon = thrust_offset_for_B(rocket, size)
        flight = integrate(_report_model(rocket, epsilon), rocket.launch.speed, end=("range", X))
        linear = drift_ratio(p.K, p.J, 1.0, p.tau1)
    fuller = float(flight.y[0]) / X / size
    return fuller / float(linear) - 1.0


@pytest.mark.parametrize("case", ["yaw_angle", "yaw_rate", "off_axis_thrust"])
def test_report_assumptions_restored_reproduce_drift_ratio_at_small_disturbance(case):
    """The report's three unit cases at 1e-4 rad (B = 1e-4): the fuller model equals (20)-(22) to 1e-8."""
    departure = _unit_case_departure(case, 1e-4)
    assert abs(departure) < 1e-8, f"{case}: fuller/linear - 1 = {departure:.3e}"


@pytest.mark.parametrize("case", ["yaw_angle", "yaw_rate", "off_axis_thrust"])
def test_departure_from_linear_grows_as_the_square_of_the_disturbance(case):
    d1, d2 = _unit_case_departure(case, 0.01), _unit_case_departure(case, 0.02)
    assert abs(d1) > 1e-7, f"{case}: no departure found ({d1:.2e})"
    assert d2 / d1 == pytest.approx(4.0, rel=0.01), f"{case}: departures {d1:.4e}, {d2:.4e}"


def _hand_written_rhs(m0, burning=True):
    """The dimensional equations typed out independently of SymPy (atan2, explicit force components).

    ``burning`` says which side of burnout the piece is on (the solver evaluates its last stage exactly
    at the end of the piece, where a test on t would already see the thrust off)."""
    c = m0

    def thrust(t):
        return c.T if burning else 0.0

    def rhs(t, z):
        x, y, vx, vy, theta, q, m = z
        V = math.hypot(vx, vy)
        gamma = math.atan2(vy, vx)
        alpha = theta - gamma
        T = thrust(t)
        dyn = 0.5 * c.rho_a * V**2 * c.A
        lift, drag = c.C_N_alpha * dyn * alpha, c.C_D * dyn
        fx = T * math.cos(theta) - drag * math.cos(gamma) - lift * math.sin(gamma) + m * c.g * math.sin(c.delta)
        fy = T * math.sin(theta) - drag * math.sin(gamma) + lift * math.cos(gamma) - m * c.g * math.cos(c.delta)
        inertia = c.I - c.kappa_I * (c.M - m)
        moment = (-c.C_M_alpha * dyn * c.D * alpha + c.C_M_q * dyn * c.D * c.D * q / (2 * V)
                  - c.eta * T * c.r_e**2 * q + T * c.epsilon * c.L)
        return [vx, vy, fx / m, fy / m, q, moment / inertia, -c.s_m * c.eta * T]

    return rhs


def _everything_on():
    rocket, _ = _generic()
    base = _report_model(rocket, epsilon=0.0005)
    return base.with_changes(C_D=0.4, C_M_q=-30.0, g=9.80665, delta=math.radians(30), s_m=1.0,
                             kappa_I=0.03, t_b=1.2), rocket


def test_independent_scipy_integration_agrees_with_everything_on():
    model, rocket = _everything_on()
    end = 2.5
    flight = integrate(model, rocket.launch.speed, theta1=0.02, thetadot1=0.3, end=("time", end))
    z = [0.0, 0.0, rocket.launch.speed, 0.0, 0.02, 0.3, model.M]
    for a, b, burning in ((0.0, model.t_b, True), (model.t_b, end, False)):
        sol = solve_ivp(_hand_written_rhs(model, burning), (a, b), z, method="DOP853", rtol=1e-13, atol=1e-13)
        assert sol.success
        z = sol.y[:, -1]
    ours = [flight.x[0], flight.y[0], flight.vx[0], flight.vy[0], flight.theta[0], flight.q[0], flight.m[0]]
    scale = [z[0], z[0], z[2], z[2], 1.0, 1.0, model.M]
    for name, a, b, s in zip(("x", "y", "vx", "vy", "theta", "q", "m"), ours, z, scale):
        assert abs(a - b) / abs(s) < 1e-8, f"{name}: ours {a!r}, SciPy {b!r}"
    assert flight.m[0] == pytest.approx(model.M - model.eta * model.T * model.t_b, rel=1e-12)


def test_range_end_lands_on_the_range_and_agrees_with_a_scipy_event():
    model, rocket = _everything_on()
    X = 600.0
    flight = integrate(model, rocket.launch.speed, theta1=0.02, end=("range", X))
    assert flight.x[0] == pytest.approx(X, abs=1e-9)
    hit = lambda t, z: z[0] - X  # noqa: E731
    hit.terminal = True
    z = [0.0, 0.0, rocket.launch.speed, 0.0, 0.02, 0.0, model.M]
    sol = solve_ivp(_hand_written_rhs(model, True), (0.0, model.t_b), z, method="DOP853", rtol=1e-13,
                    atol=1e-13, events=hit)
    if sol.status == 0:
        sol = solve_ivp(_hand_written_rhs(model, False), (model.t_b, 60.0), sol.y[:, -1], method="DOP853", rtol=1e-13, atol=1e-13, events=hit)
    t_hit, z_hit = sol.t_events[0][0], sol.y_events[0][0]
    assert flight.t[0] == pytest.approx(t_hit, rel=1e-9)
    assert flight.y[0] == pytest.approx(z_hit[1], rel=1e-8)


def test_coast_without_drag_or_gravity_keeps_the_speed():
    """No thrust, no drag, no gravity: the lift is normal to the path and does no work."""
    rocket, _ = _generic()
    coast = _report_model(rocket).with_changes(T=0.0, t_b=0.0, eta=0.0)
    flight = integrate(coast, rocket.launch.speed, theta1=0.05, thetadot1=0.5, end=("range", 1500.0), record=True)
    assert abs(flight.speed[0] / rocket.launch.speed - 1) < 1e-11
    assert flight.alpha_max[0] > 0.05  # the yaw rate turns the axis further first
    speeds = np.hypot(flight.steps["vx"], flight.steps["vy"])
    assert np.max(np.abs(speeds / rocket.launch.speed - 1)) < 1e-11
    dragged = integrate(coast.with_changes(C_D=0.3), rocket.launch.speed, theta1=0.05, end=("range", 1500.0))
    assert dragged.speed[0] < rocket.launch.speed * 0.99


def test_bad_ends_and_speeds_are_refused():
    rocket, _ = _generic()
    model = _report_model(rocket)
    with pytest.raises(InputError, match="range"):
        integrate(model, rocket.launch.speed, end=("range", -1.0))
    with pytest.raises(InputError, match="end must be"):
        integrate(model, rocket.launch.speed, end=("distance", 1.0))
    with pytest.raises(InputError, match="speed"):
        integrate(model, 0.0)


def test_full_trajectory_api_and_command(tmp_path):
    import json
    import subprocess
    import sys

    import rocket_sym

    path = files("rocket_sym.data") / "generic.toml"
    flight = rocket_sym.full_trajectory(path, theta1=0.01, range=700.0)
    steps = flight.steps
    assert steps["x"][-1] == pytest.approx(700.0, abs=1e-9)
    assert np.all(np.diff(steps["t"]) > 0) and np.all(np.diff(steps["x"]) > 0)
    assert steps["m"][-1] < steps["m"][0]  # burning: the mass falls
    result = subprocess.run([sys.executable, "-m", "rocket_sym.cli", "trajectory", "--model", "full", str(path),
                             "--theta1", "0.01", "--range", "700", "--format", "json"], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    data = json.loads(result.stdout)
    assert data["final_y_over_x"] == pytest.approx(float(flight.y[0]) / 700.0, rel=1e-12)
    # The Mach column (added after review): the speed over the speed of sound at launch, 333.46 m/s here.
    assert data["mach"][0] == pytest.approx(231.5 / 333.46, rel=1e-4)
    assert data["mach"] == pytest.approx([s / 333.4636 for s in data["speed"]], rel=1e-5)
    # What was flown is echoed, and the fuller flight's own Mach range is warned (found by review: a bare table).
    assert data["parameters"]["theta1"] == 0.01 and data["parameters"]["range_m"] == 700.0
    assert data["parameters"]["dive_angle_deg"] == pytest.approx(30.0) and data["parameters"]["C_D"] == 0.35
    assert any("through the transonic range" in n for n in data["notes"])
    assert data["notes"][0].startswith("rests on assumption 1 (planar motion") and "assumption 6" in data["notes"][0]
    text = subprocess.run([sys.executable, "-m", "rocket_sym.cli", "trajectory", "--model", "full", str(path),
                           "--theta1", "0.01", "--range", "700"], capture_output=True, text=True).stdout
    head = [line for line in text.splitlines() if line.startswith("#")]
    assert head[0].startswith("# rocket-sym trajectory --model full: ") and "theta1=0.01" in head[0]
    assert any("# note: warning: the flight reaches Mach" in line for line in head)
    assert text.splitlines()[len(head)] == ",".join(("t", "x", "y", "theta", "alpha", "speed", "m", "y_over_x", "mach"))
    bad = subprocess.run([sys.executable, "-m", "rocket_sym.cli", "trajectory", "--model", "full", str(path),
                          "--range", "700", "--time", "2"], capture_output=True, text=True)
    assert bad.returncode == 2 and "not both" in bad.stderr


def _rocket_with_a_thrust_curve(tmp_path):
    """generic.toml with a .eng curve beside it in place of its burn time; the rocket file's path."""
    eng = tmp_path / "motor.eng"
    times = np.linspace(0.05, 1.4, 10)
    # About 5780 N falling to 0 at the end: 7.5 kN s, class M (5.12-10.24 kN s), average 5370 N.
    rows = "\n".join(f"{t:.4f} {5782.7 if t < 1.4 else 0.0:.1f}" for t in times)
    eng.write_text(f"M5370 70 1280 0 3.49 8.39 TEST\n{rows}\n")
    toml = (files("rocket_sym.data") / "generic.toml").read_text().replace(
        'burn_time = "1.4 s"', '# burn_time = "1.4 s"').replace('[full_model]', '[full_model]\nthrust_curve = "motor.eng"')
    (tmp_path / "r.toml").write_text(toml)
    return tmp_path / "r.toml"


def test_thrust_curve_file_in_the_rocket_file_burns_out(tmp_path):
    """A .eng curve beside the rocket file: the thrust follows it and stops; the mass loses the propellant."""
    rocket = load_rocket(_rocket_with_a_thrust_curve(tmp_path))
    from rocket_sym.numeric.full_rocket import full_model_of, restore

    model, notes = full_model_of(rocket)
    assert model.thrust_curve[0][-1] == pytest.approx(1.4)
    flight = integrate(model, rocket.launch.speed, end=("time", 2.0))
    assert flight.m[0] == pytest.approx(rocket.mass - 3.49, rel=1e-9)
    coasting = integrate(model, rocket.launch.speed, end=("time", 1.9))
    # After burnout only drag and gravity act: the speed falls.
    assert flight.speed[0] < coasting.speed[0]
    held = integrate(restore(model, "7_thrust_throughout"), rocket.launch.speed, end=("time", 2.0))
    assert held.speed[0] > flight.speed[0] + 100
    assert held.m[0] == pytest.approx(flight.m[0], rel=1e-12)  # the propellant is spent all the same


def test_validate_runs_a_rocket_with_a_thrust_curve(tmp_path):
    """Assumption 7 continues a curve for ever; validate still flies it (to X, the curve cut past X) and
    reports a number for the curve's own assumptions 4 and 7."""
    from rocket_sym.numeric.validation import validate

    v = validate(load_rocket(_rocket_with_a_thrust_curve(tmp_path))).to_dict()
    effects = v["sources"]["off_axis_thrust"]["effects"]
    for key in ("4_constant_thrust", "7_thrust_throughout"):
        assert effects[key]["modelled"] and math.isfinite(effects[key]["mils"]), (key, effects[key])
