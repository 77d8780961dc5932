"""``roll.resonance_band`` (the report's rule of thumb) in assess's markdown, with its numbers, as in the JSON."""

from __future__ import annotations

import json
from importlib.resources import files

import pytest

from rocket_sym.cli import main

GENERIC = (files("rocket_sym.data") / "generic.toml").read_text()


@pytest.mark.parametrize("roll_rate, inside", [('"12 rev/s"', False), ('"6 rad/s"', True)])
def test_resonance_band_in_markdown(tmp_path, capsys, roll_rate, inside):
    path = tmp_path / "r.toml"
    path.write_text(GENERIC.replace('roll_rate = "12 rev/s"', f"roll_rate = {roll_rate}"))
    assert main(["assess", str(path), "--format", "json"]) == 0
    roll = json.loads(capsys.readouterr().out)["roll"]
    assert roll["resonance_band"] is inside
    assert main(["assess", str(path)]) == 0
    text = capsys.readouterr().out
    assert f"`roll.resonance_band` = {str(inside).lower()}" in text
    band = f"the band {roll['yaw_frequency_launch'] / 2:.3g} to {2 * roll['yaw_frequency_end']:.3g} rad/s"
    assert ("inside " if inside else "outside ") + band in text
    assert "heuristic, not a computation" in text
