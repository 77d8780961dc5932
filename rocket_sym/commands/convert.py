"""``rocket-sym convert ROCKET.toml``: physical data -> λ, k, K, J, B, τ₁, the θ̇₁ factor, inverse answers.

JSON keys (stable): ``rocket``, ``lambda_m``, ``k_per_s4``, ``K``, ``J``, ``B``, ``tau1``,
``thetadot_factor`` (s), ``units``, ``grid`` (each of K, J, τ₁ ``"inside"``/``"outside"`` the report's
grid), ``inputs`` (every input in SI with what was written), ``notices`` (old field names read, as lines)
and ``inverse``:
``{"launch_speed_for_tau1": [{"tau1": .5, "V1_m_per_s": ..., "V1_knot": ...}, ...],
"thrust_offset_for_B": [{"B": 1.0, "epsilon": ...}, ...]}``.

The parameters are evaluated by generated NumPy code (:mod:`rocket_sym.numeric.parameters`); with a warm
cache no SymPy is imported.
"""

from __future__ import annotations


from rocket_sym.errors import InputError
from rocket_sym.notation import ROCKET_FIELDS
from rocket_sym.numeric.assessment import GRID
from rocket_sym.numeric.parameters import launch_speed_for_tau1, rocket_parameters, thrust_offset_for_B
from rocket_sym.numeric.rocket import load_rocket, unit_registry
from rocket_sym.report.output import print_document

__all__ = ["convert_document", "render_markdown", "run", "DEFAULT_TAU1", "DEFAULT_B"]

DEFAULT_TAU1 = (0.5, 1.0, 2.0, 3.0)
"""The report's τ₁ values, the default inverse questions."""

DEFAULT_B = (1.0,)
"""The report's B = 1 case."""

UNITS = {"lambda_m": "m", "k_per_s4": "s**-4", "K": "1", "J": "1", "B": "1", "tau1": "1",
         "thetadot_factor": "s"}


def _grid(values: dict) -> dict:
    return {name: ("inside" if low <= values[name] <= high else "outside")
            for name, (low, high) in GRID.items()}


def convert_document(rocket, tau1_targets=DEFAULT_TAU1, B_targets=DEFAULT_B) -> dict:
    """The ``convert --format json`` document of a loaded rocket.

    Parameters
    ----------
    rocket : Rocket
    tau1_targets : sequence of float
        τ₁ values to answer "which launch speed gives it".
    B_targets : sequence of float
        B values to answer "which thrust offset gives it".

    Returns
    -------
    dict
    """
    for value in tau1_targets:
        if not value > 0:
            raise InputError(f"--tau1 must be > 0, got {value!r}")
    parameters = rocket_parameters(rocket).to_dict()
    knot = unit_registry().Quantity(1.0, "m/s").m_as("knot")
    inverse = {
        "launch_speed_for_tau1": [
            {"tau1": t, "V1_m_per_s": (v := launch_speed_for_tau1(rocket, t)), "V1_knot": v * knot}
            for t in tau1_targets],
        "thrust_offset_for_B": [{"B": b, "epsilon": thrust_offset_for_B(rocket, b)} for b in B_targets],
    }
    offset = next(f for f in ROCKET_FIELDS if f.key == "thrust_offset")
    for row in inverse["thrust_offset_for_B"]:
        if abs(row["epsilon"]) > offset.limit:
            raise InputError(f"--B = {row['B']!r} needs a thrust offset ε = {row['epsilon']:.6g}, beyond the hard "
                             f"limit |ε| <= {offset.limit:g} of rocket.thrust_offset ({offset.why_limit})")
    return {"rocket": rocket.name, **parameters, "units": UNITS, "grid": _grid(parameters),
            "inputs": rocket.to_dict(), "inverse": inverse, "notices": list(rocket.notices)}


def render_markdown(doc: dict) -> str:
    """A person's view of :func:`convert_document`.

    Parameters
    ----------
    doc : dict
        From :func:`convert_document`.
    """
    lines = [f"# {doc['rocket']}: dimensionless parameters", "",
             "| parameter | value | unit | against the report's grid |", "|---|---|---|---|"]
    names = {"lambda_m": "λ (5)", "k_per_s4": "k (8)", "K": "K (17)", "J": "J (18)", "B": "B (19)",
             "tau1": "τ₁ (24)", "thetadot_factor": "θ̇₁ per (dθ/dt)₁ (25)"}
    for key, label in names.items():
        where = doc["grid"].get(key, "")
        lines.append(f"| {label} | {doc[key]:.6g} | {UNITS[key]} | {where} |")
    lines += ["", "## Inputs as understood (SI)", "", "| field | symbol | SI value | unit | given |",
              "|---|---|---|---|---|"]
    for key, item in doc["inputs"].items():
        lines.append(f"| {key} | {item['symbol']} | {item['value']:.6g} | {item['unit']} | {item['given']} |")
    lines += ["", "## Inverse questions", "", "| τ₁ wanted | V₁ (m/s) | V₁ (knot) |", "|---|---|---|"]
    for row in doc["inverse"]["launch_speed_for_tau1"]:
        lines.append(f"| {row['tau1']:.6g} | {row['V1_m_per_s']:.6g} | {row['V1_knot']:.6g} |")
    lines += ["", "| B wanted | thrust offset ε (arm / L) |", "|---|---|"]
    for row in doc["inverse"]["thrust_offset_for_B"]:
        lines.append(f"| {row['B']:.6g} | {row['epsilon']:.6g} |")
    outside = [k for k, v in doc["grid"].items() if v == "outside"]
    if outside:
        lines += ["", f"Note: {', '.join(outside)} outside the report's grid; computed all the same."]
    lines += [f"\nNote: {n}" for n in doc["notices"]]
    return "\n".join(lines) + "\n"


def run(args) -> int:
    """``rocket-sym convert ROCKET.toml [--format markdown|json] [--tau1 T1]... [--B B]...``.

    Parameters
    ----------
    args : argparse.Namespace
        ``rocket``, ``format``, and optionally ``tau1`` and ``B`` (lists).
    """
    rocket = load_rocket(args.rocket)
    doc = convert_document(rocket, getattr(args, "tau1", None) or DEFAULT_TAU1,
                           getattr(args, "B", None) or DEFAULT_B)
    print_document(doc, args.format, render_markdown)
    return 0
