"""rocket_sym.trajectory and `rocket-sym trajectory`."""

import csv
import io
import json
import math
import subprocess
import sys

import numpy as np
import pytest

from rocket_sym.cli import main
from rocket_sym.numeric.api import drift_ratio, trajectory


def test_trajectory_ends_where_drift_ratio_ends():
    t = trajectory(K=0.1, J=0.18, B=1.0, tau1=2.0, points=50)
    assert t.final_y_over_x == pytest.approx(drift_ratio(K=0.1, J=0.18, B=1.0, tau1=2.0), rel=1e-9)
    assert t.distance[0] == 0.0 and t.distance[-1] == 36.0 and np.all(np.diff(t.distance) > 0)
    assert t.y_over_x[-1] == pytest.approx(t.final_y_over_x, rel=1e-12)
    assert len(t.tau) == 50


def test_samples_obey_equation_20_and_initial_values():
    t = trajectory(K=0.05, J=0.0, B=0.0, tau1=1.0, theta1=0.3, thetadot1=-0.2, points=11)
    np.testing.assert_allclose(t.x, t.tau**2 / 2, rtol=1e-13)
    np.testing.assert_allclose(t.distance[1:-1], t.x[1:-1] - 0.5, rtol=1e-12)
    assert t.tau[0] == pytest.approx(1.0, rel=1e-15) and t.theta[0] == 0.3 and t.y[0] == 0.0


def test_intermediate_samples_agree_with_drift_ratio_at_that_distance():
    t = trajectory(K=0.2, J=0.1, B=0.0, tau1=0.5, theta1=1.0, points=7)
    for d, r in zip(t.distance[1:], t.y_over_x[1:]):
        assert r == pytest.approx(drift_ratio(K=0.2, J=0.1, B=0.0, tau1=0.5, theta1=1.0, length=d), rel=1e-8)


def test_to_dict_is_json_ready():
    d = trajectory(0, 0, 1, 1.0, points=4).to_dict()
    json.dumps(d)
    assert isinstance(d["y"], list) and isinstance(d["final_y_over_x"], float)


@pytest.mark.parametrize("kwargs, field", [
    (dict(tau1=0.0), "tau1"),
    (dict(tau1=1.0, length=-3.0), "length"),
    (dict(tau1=1.0, theta1=math.inf), "theta1"),
    (dict(tau1=[1.0, 2.0]), "one case"),
    (dict(tau1=1.0, points=1), "points"),
])
def test_bad_input(kwargs, field):
    with pytest.raises(ValueError, match=field):
        trajectory(K=0.0, J=0.0, B=0.0, **kwargs)


def test_cli_json_contract(capsys):
    assert main(["trajectory", "--K", "0.05", "--J", "0", "--B", "0", "--tau1", "1", "--theta1", "1",
                 "--format", "json", "--points", "5"]) == 0
    data = json.loads(capsys.readouterr().out)
    contract = {"distance", "x", "tau", "theta", "y", "y_over_x", "final_y_over_x"}
    assert contract <= set(data)
    assert set(data) - contract == {"thetadot", "ydot", "alpha", "parameters"}
    assert data["parameters"] == {"K": 0.05, "J": 0.0, "B": 0.0, "tau1": 1.0, "theta1": 1.0, "thetadot1": 0.0,
                                  "length": 36.0, "points": 5}
    assert len(data["distance"]) == 5 and round(data["final_y_over_x"], 3) == 0.332
    assert data["x"][-1] == 36.5 and data["distance"][-1] == 36.0  # exactly where asked


def test_cli_csv(capsys):
    assert main(["trajectory", "--K", "0", "--J", "0", "--B", "1", "--tau1", "2", "--points", "3"]) == 0
    captured = capsys.readouterr()
    lines = captured.out.splitlines()
    assert lines[0] == "# rocket-sym trajectory: K=0 J=0 B=1 tau1=2 theta1=0 thetadot1=0 length=36 points=3"
    assert "note" not in captured.out + captured.err
    rows = list(csv.DictReader(io.StringIO("\n".join(lines[1:]))))
    assert len(rows) == 3 and float(rows[-1]["distance"]) == 36.0 and float(rows[-1]["x"]) == 38.0
    assert round(float(rows[-1]["y_over_x"]), 4) == 0.0860  # Table 1, B = 1, tau1 = 2


@pytest.mark.parametrize("args, field", [
    (["--tau1", "-1"], "tau1"),
    (["--tau1", "1", "--length", "0"], "length"),
    (["--tau1", "1", "--theta1", "nan"], "theta1"),
    (["--tau1", "1", "--points", "1"], "points"),
])
def test_cli_bad_input_exit_2(args, field):
    done = subprocess.run([sys.executable, "-m", "rocket_sym.cli", "trajectory", "--K", "0", "--J", "0",
                           "--B", "0", *args], capture_output=True, text=True)
    assert done.returncode == 2, done.stderr
    assert field in done.stderr and "Traceback" not in done.stderr


@pytest.mark.parametrize("fmt", ["csv", "json"])
def test_cli_says_when_nothing_disturbs_the_flight(fmt, capsys):
    assert main(["trajectory", "--K", "0.05", "--J", "0", "--B", "0", "--tau1", "1", "--points", "3",
                 "--format", fmt]) == 0
    captured = capsys.readouterr()
    assert "note: every disturbance (theta1, thetadot1, B) is zero" in captured.err
    if fmt == "json":
        data = json.loads(captured.out)
        assert "every disturbance" in data["note"] and data["theta"] == [0.0, 0.0, 0.0]
    else:
        assert captured.out.splitlines()[1].startswith("# note: every disturbance")
