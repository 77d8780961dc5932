"""``rocket-sym assess ROCKET.toml``: predicted deviations and dispersions in mils, with warnings.

JSON keys (stable): ``rocket``, ``parameters`` (as ``convert``), ``grid``, ``drift_ratios`` (y/x of the
unit cases at the rocket's exact K, J, τ₁, and the slope d(y/x)/dτ₁), ``errors`` (``{id: {"title",
"kind": "deviation"|"dispersion", "mils", "formula", "inputs"}}``), ``roll`` (null without a roll rate),
``peak_angle_of_attack`` (``{source: rad}``, the largest |α| each disturbance causes along the flight),
``burnout`` (null without a burn time; else ``burn_time, tau_b, distance, yaw_cycles, speed,
mass_fraction``; each error then has ``at_burnout``), ``checks`` (the report's assumptions measured:
``id, assumptions, value, limit, unit, ok, message``), ``total`` (``dispersion_mils`` — root sum of squares
of the independent dispersion sources named in ``sources`` — ``deviation_mils``, ``rule``,
``evaluated_at``, ``why``), ``warnings`` (list of str), ``inputs`` (every input in SI).  The computation is
:func:`rocket_sym.numeric.assessment.assess`.
"""

from __future__ import annotations

from dataclasses import asdict

from rocket_sym.commands.document import rocket_command
from rocket_sym.numeric.assessment import assess

__all__ = ["assess_document", "render_markdown", "run"]


def assess_document(rocket) -> dict:
    """The ``assess --format json`` document of a loaded rocket.

    Parameters
    ----------
    rocket : Rocket
        From :func:`~rocket_sym.numeric.rocket.load_rocket`; its inputs are echoed in SI under ``inputs``.

    Returns
    -------
    dict
        The stable keys of this module's docstring, JSON-ready (errors in mils, angles in radians).
    """
    a = assess(rocket)
    return {
        "rocket": rocket.name,
        "parameters": a.parameters.to_dict(),
        "grid": a.grid,
        "drift_ratios": asdict(a.drift),
        "errors": {e.id: {**{k: v for k, v in e.to_dict().items() if k != "id"},
                          **({"at_burnout": dict(a.at_burnout[e.id])} if e.id in a.at_burnout else {})}
                   for e in a.errors},
        "roll": ({**a.roll.to_dict(), "model": a.rolled.to_dict()} if a.roll is not None else
                 ({"model": a.rolled.to_dict()} if a.rolled is not None else None)),
        "peak_angle_of_attack": dict(a.peak_angle_of_attack),
        "burnout": a.burnout.to_dict() if a.burnout is not None else None,
        "checks": [c.to_dict() for c in a.checks],
        "total": dict(a.total),
        "warnings": list(a.warnings),
        "inputs": rocket.to_dict(),
    }


def _resonance_band_text(roll: dict) -> str:
    """The report's roll-yaw resonance rule of thumb (``roll.resonance_band``), in words with its numbers."""
    low, high = roll["yaw_frequency_launch"] / 2, 2 * roll["yaw_frequency_end"]
    inside = roll["resonance_band"]
    return (f"Roll-yaw resonance, the report's rule of thumb (`roll.resonance_band` = {str(inside).lower()}): a roll "
            "rate should be less than half or at least twice the yaw frequency ω = k^½ t, which grows from "
            f"{roll['yaw_frequency_launch']:.3g} rad/s at launch to {roll['yaw_frequency_end']:.3g} rad/s at the end of "
            f"the thrust (x − x₁ = 36, or burnout before it); Ω = {roll['roll_rate']:.4g} rad/s is "
            + ("inside" if inside else "outside") + f" the band {low:.3g} to {high:.3g} rad/s. It is a heuristic, "
            "not a computation: in the two-plane model a body-fixed thrust moment shows no resonance (the error "
            "above is computed at this Ω), and a body-fixed trim does (`trim_angle`: its amplification by roll "
            "is computed and warned about).")


def render_markdown(doc: dict) -> str:
    """A person's view of :func:`assess_document`.

    Parameters
    ----------
    doc : dict
        From :func:`assess_document`.
    """
    p = doc["parameters"]
    lines = [f"# {doc['rocket']}: predicted errors", "",
             f"λ = {p['lambda_m']:.4g} m, K = {p['K']:.4g}, J = {p['J']:.4g}, B = {p['B']:.4g}, "
             f"τ₁ = {p['tau1']:.4g} (grid: " + ", ".join(f"{k} {v}" for k, v in doc["grid"].items()) + ")",
             "", "| at the rocket's K, J, τ₁ (from the integrator) | value |", "|---|---|"]
    for key, value in doc["drift_ratios"].items():
        name = "d(y/x)/dτ₁, yaw-rate case" if key == "yaw_rate_slope" else f"y/x, {key.replace('_', ' ')}"
        lines.append(f"| {name} | {value:.4g} |")
    burn = doc["burnout"]
    lines += ["", "| error source | kind | mils at x − x₁ = 36 | "
              + ("at burnout: y/x | at burnout: flight-path angle | " if burn else "")
              + "formula |", "|---|---|---|" + ("---|---|" if burn else "") + "---|"]
    for key, e in doc["errors"].items():
        at_b = (f" {e['at_burnout']['y_over_x']:.3g} | {e['at_burnout']['flight_path_angle']:.3g} |"
                if burn and "at_burnout" in e else (" | |" if burn else ""))
        lines.append(f"| {e['title']} (`{key}`) | {e['kind']} | {e['mils']:.3g} |{at_b} {e['formula']} |")
    if not doc["errors"]:
        lines.append("| (no disturbance given and no thrust offset) | | | |")
    roll = doc["roll"]
    if roll is not None and "roll_rate" in roll:
        model = roll["model"]
        lines += ["", f"Roll Ω = {roll['roll_rate']:.4g} rad/s, ω̂ = Ω k^(−1/4) = {model['omega_hat']:.4g}: the "
                  f"two-plane model gives the rolled off-axis-thrust error {model['mils']:.3g} mils for every roll "
                  f"phase (the phase turns it; its size varies by {model['phase_size_spread']:.1g}), against the "
                  f"large-ω̂ asymptote 1000 B (y/x)_θ̇₁=1/ω̂ = {model['asymptote_mils']:.3g} mils. The report's "
                  f"heuristic R_Ω = Ω t_r would divide the unrolled error by {roll['reduction']:.3g} (t_r = the "
                  f"first yaw cycle, {roll['first_cycle_time']:.3g} s) or {roll['reduction_report']:.3g} (the report's 1 s)."]
        lines += [f"- {note}" for note in model["notes"]]
        lines += ["", _resonance_band_text(roll)]
    if doc["peak_angle_of_attack"]:
        lines += ["", "Largest angle of attack along the flight: " + ", ".join(
            f"{k} {v:.3g} rad" for k, v in doc["peak_angle_of_attack"].items())]
    t = doc["total"]
    lines += ["", f"**Total** (at {t['evaluated_at']}): dispersion {t['dispersion_mils']:.3g} mils (1σ, root sum "
              f"of squares of {', '.join(t['sources']['dispersion']) or 'none'}); deviation "
              f"{t['deviation_mils']:.3g} mils (sum of magnitudes of {', '.join(t['sources']['deviation']) or 'none'}). "
              f"{t['why']}.", "", f"Rule: {t['rule']}"]
    if burn:
        lines += ["", f"Burnout after {burn['burn_time']:.3g} s: x − x₁ = {burn['distance']:.3g} "
                  f"({burn['yaw_cycles']:.2f} yaw cycles), {burn['speed']:.4g} m/s, "
                  f"{100 * burn['mass_fraction']:.3g} % of the mass burnt."]
    lines += ["", "| check | assumptions | value | limit | ok |", "|---|---|---|---|---|"]
    for c in doc["checks"]:
        lines.append(f"| {c['id']} | {', '.join(map(str, c['assumptions']))} | {c['value']:.4g} {c['unit']} | "
                     f"{c['limit']:.4g} | {'yes' if c['ok'] else '**no**'} |")
    if doc["warnings"]:
        lines += ["", "## Warnings", ""] + [f"- {w}" for w in doc["warnings"]]
    return "\n".join(lines) + "\n"


run = rocket_command(assess_document, render_markdown)
"""``rocket-sym assess ROCKET.toml [--format markdown|json]``: ``run(args)`` prints and returns 0."""
