"""``rocket-sym montecarlo ROCKET.toml``: Monte Carlo dispersion beside the linear error budget.

JSON keys (stable): ``samples``, ``seed``, ``model``, ``mean_deviation_mils`` (``{"horizontal", "vertical"}``:
the sight correction), ``dispersion_mils`` (1σ in a plane through the flight direction, sqrt(tr Σ / 2):
each plane's when the dispersion is round), ``dispersion_by_plane_mils``, ``correlation``, ``shape``
(skewness, kurtosis per plane), ``cep_mils``,
``ellipses`` (``"50"``, ``"95"``: semi-axes, angle, fraction of the samples inside), ``linear_budget_mils``
(the first-order prediction of ``dispersion_mils``), ``linear_budget`` (the same statistics predicted, with
the sources), ``difference`` (Monte Carlo − budget), ``sampling_error`` (1σ of the estimates), ``shares``
(``{factor: {"first_order", "first_order_error", "total", "total_error", "linear"}}``: Sobol indices with
their standard errors, and the budget's share of the variance),
``sobol_samples``, ``chunks``, ``chunk_size``, ``backend``, ``workers``, ``planes`` (how the model gives the
two planes), ``assumptions``, ``warnings``, ``expansion_error_mils`` (linear: its expansions against exact
flights on the first samples), ``full_model`` (full: the range, the gravity drop removed, the nominal flight's ``mach_range``, the data's
notes),
``uncertainty``, ``inputs`` (every input in SI, as ``assess``), ``rocket``.  The computation is :mod:`rocket_sym.numeric.montecarlo`.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from rocket_sym.commands.document import cell as _fmt
from rocket_sym.errors import InputError
from rocket_sym.numeric.flights import PLANES_NOTE, expansion_error
from rocket_sym.numeric.full_rocket import full_model_of
from rocket_sym.numeric.linear_budget import cep_of_normal, ellipse, linear_budget
from rocket_sym.numeric.assessment import assess, total_sources
from rocket_sym.numeric.montecarlo import make_plan, run as run_montecarlo
from rocket_sym.numeric.rocket import load_rocket
from rocket_sym.numeric.sampling import PLANES, build_model, pint_sample
from rocket_sym.numeric.uncertainty import uncertainty_of
from rocket_sym.report.output import json_text, output_directory, write_file

__all__ = ["MODELS", "montecarlo_document", "render_markdown", "write_figures", "check_conversion", "run"]

MODELS = {
    "linear": "the report's planar linear model (20)-(22), two planes",
    "rolling": "the two-plane rolling model (issue 10), one complex integration per sample",
    "full": "the fuller planar model (burnout, drag, damping, gravity), one flight per plane",
}
"""Models ``--model`` accepts (:data:`rocket_sym.numeric.flights.FLIGHTS`)."""

COMMON_ASSUMPTIONS = (
    "the sources `assess`'s total takes: the cross flow and the gust as they act (the windowed model), with a "
    "roll rate the off-axis thrust of the two-plane rolling model; the yaw rate at firing and α_A's variations "
    "by (32)",
    "inputs independent and normal (directions uniform), as the rocket file gives them",
)

ASSUMPTIONS = {
    "linear": ("the report's seven assumptions (planar yaw in each of two independent planes, lift and static "
               "moment only, linear forces, constant thrust, mass and inertia, jet damping, thrust throughout "
               "the flight), to x − x₁ = 36 (`assess`'s total is at burnout when the file gives a burn time)",
               "the windowed responses and the rolled drift per unit B are second-order expansions about the "
               "nominal rocket (checked on the first samples: `expansion_error_mils`)"),
    "rolling": ("the report's assumptions 2-7 (assumption 1, planar yaw, is dropped: the two planes are coupled "
                "by the roll and the gyroscopic term σ = I_x/I), to x − x₁ = 36",
                "the cross flow and the gust added by superposition of the planar windowed flights (exact for "
                "σ = 0)"),
    "full": ("the fuller model's own data (`[full_model]`: burnout, drag, pitch damping, gravity, mass and "
             "inertia falling with the burn), each plane flown alone to the nominal range 36 λ/2π (not coupled)",
             "the cross flow and the gust as the short-window impulses −(40), −(43) on θ̇₁ (the fuller model has "
             "no air-velocity forcing); with a roll rate the thrust offset scaled and turned by the two-plane "
             "model's ρ/(y/x)_B at the nominal rocket (the fuller model has no roll)"),
}
"""What each model rests on, beside :data:`COMMON_ASSUMPTIONS`."""

_ASSESS_SOURCES = {
    "disturbances.weight_factor_variation": ("weathercocking_dispersion", "mils_from_dW_over_W"),
    "disturbances.air_density_variation": ("weathercocking_dispersion", "mils_from_drho_over_rho"),
    "disturbances.aircraft_speed_variation": ("weathercocking_dispersion", "mils_from_dV_A_over_V_A"),
    "disturbances.launch_speed_variation": ("cross_flow_dispersion_window", None),
    "disturbances.gust_speed": ("gust_dispersion_window", None),
    "direction.thrust_offset": ("off_axis_thrust_rolled", None),
}
"""Factor -> ``assess``'s error id (and input key) giving the same source's 1σ alone (without the window or
the roll: the record of the report's formula)."""

_FALLBACK = {"cross_flow_dispersion_window": "cross_flow_dispersion_slope", "gust_dispersion_window": "gust_dispersion",
             "off_axis_thrust_rolled": "off_axis_thrust"}

CHECKED_SAMPLES = 3
"""Samples of every run converted through pint as well, and compared with the vectorised conversion."""

EXPANSION_SAMPLES = 32
"""Samples of every linear run flown exactly as well (windows, rolled drift), against the expansions."""


def check_conversion(rocket, model, variates: np.ndarray, count: int = CHECKED_SAMPLES) -> float:
    """Largest relative difference between the vectorised conversion and pint's, over ``count`` samples.

    Parameters
    ----------
    rocket : Rocket
    model : Model
    variates : numpy.ndarray
    count : int

    Returns
    -------
    float

    Raises
    ------
    ArithmeticError
        Above 1e-12: the two conversions disagree.
    """
    from rocket_sym.numeric.parameters import generated, rocket_parameters

    worst = 0.0
    p = generated()
    for j in range(min(count, variates.shape[1])):
        inputs = model.inputs(variates[:, j:j + 1])
        through_pint = pint_sample(rocket, model, variates, j)
        values = {k: float(v[0]) for k, v in inputs["primary"].items()}
        expected = rocket_parameters(through_pint).to_dict()
        got = {"lambda_m": p.lambda_(**values), "k_per_s4": p.k(**values), "K": p.K(**values),
               "J": p.J(**values), "B": p.B(**values), "tau1": p.tau1(**values),
               "thetadot_factor": p.thetadot_factor(**values)}
        pairs = [(through_pint.symbol_values()[k], values[k]) for k in values]
        pairs += [(expected[k], float(got[k])) for k in got]
        pairs += [(getattr(through_pint.disturbances, k), float(v[0])) for k, v in inputs["disturbances"].items()
                  if v is not None and k != "gust_velocity"]
        for a, b in pairs:
            worst = max(worst, abs(a - b) / max(abs(a), 1e-300) if a != b else 0.0)
    if worst > 1e-12:
        raise ArithmeticError(f"vectorised and pint conversions of the samples differ by {worst:.3g}")
    return worst


def _assess_values(rocket) -> tuple[dict, list]:

    a = assess(rocket)
    return {e.id: e for e in a.errors}, list(a.warnings)


def montecarlo_document(rocket, samples: int, seed: int, model: str = "linear", backend: str = "serial",
                        workers: int = 1, client=None, sobol_samples: int | None = None,
                        progress: bool | None = None, on_result=None) -> tuple[dict, object]:
    """Run the Monte Carlo and build the ``--format json`` document.

    Parameters
    ----------
    rocket : Rocket
    samples, seed : int
    model : str
        ``"linear"``, ``"rolling"`` or ``"full"`` (:data:`MODELS`).
    backend, workers, client, progress, on_result
        As :func:`rocket_sym.numeric.montecarlo.run`.
    sobol_samples : int, optional
        Base samples of the Sobol indices, 0 or 2 to ``samples`` (default ``min(samples, 8192)``).

    Returns
    -------
    document : dict
    result : Result
    """
    if model not in MODELS:
        raise InputError(f"--model {model}: unknown model; available: {', '.join(MODELS)}")
    if samples < 2:
        raise InputError(f"--samples must be >= 2, got {samples}")
    if seed < 0:
        raise InputError(f"--seed must be >= 0, got {seed}")
    if sobol_samples is not None and sobol_samples < 0:
        raise InputError(f"--sobol-samples must be >= 0 (0: no Sobol indices), got {sobol_samples}")
    if sobol_samples == 1:
        raise InputError("--sobol-samples must be 0 (no Sobol indices) or >= 2 (an index's standard error needs "
                         "two base samples), got 1")
    if sobol_samples is not None and sobol_samples > samples:
        raise InputError(f"--sobol-samples {sobol_samples} is more than --samples {samples}: the Sobol base samples "
                         f"are the first of the samples; expected at most {samples}")
    m = build_model(rocket, kind=model)
    budget = linear_budget(m)
    plan = make_plan(m, samples, seed, sobol_samples, budget)
    first = m.draw(np.random.default_rng(np.random.SeedSequence(seed)), EXPANSION_SAMPLES)
    check_conversion(rocket, m, first, CHECKED_SAMPLES)
    expansion = expansion_error(m, first) if model == "linear" else {}
    result = run_montecarlo(plan, backend, workers, client, progress, on_result, budget)
    errors, warnings = _assess_values(rocket)
    doc = _document(rocket, result, errors, warnings, backend, workers)
    if model == "linear":
        doc["expansion_error_mils"] = expansion
        worst = max(expansion.values(), default=0.0)
        if worst > 0.01 * budget.dispersion:
            doc["warnings"].append(f"the linear model's expansions (windows, rolled drift) differ from the exact "
                                   f"flights by up to {worst:.3g} mils on {EXPANSION_SAMPLES} samples, over 1 % "
                                   "of the dispersion: --model rolling flies them exactly")
    if model == "full":
        low, high = m.extras["mach"]
        doc["full_model"] = {"range_m": m.extras["range"], "gravity_drop_removed_mils": 1000 * m.extras["drop"]
                             / m.extras["range"], "mach_range": [low, high], "notes": full_model_of(rocket)[1]}
        # assess's speed check is the linear theory's (constant mass, assumption 5): say what this model flies.
        doc["warnings"].append(f"the fuller model's nominal flight reaches Mach {low:.3g} to {high:.3g} (burning "
                               "mass, drag and gravity); a speed check from `assess` in these warnings is the "
                               "linear theory's, at constant mass")
        doc["warnings"].extend(m.extras["mach_notes"])
    return doc, result


def _impulse_limit_shift(model, errors: dict):
    """The mean's shift (u, w mils) when the cross flow is flown as its impulse (40) instead of as it acts.

    The budget's mean takes the windowed cross-flow deviation (``assess``'s total); the fuller model has no
    wind and flies the short-window impulse −(40): the difference of the linear theory's two values, in the
    cross flow's fixed direction (none when it is uniform in roll, a ring, or there is no cross flow), signed
    as the budget signs the window (against the flow: negative; the impulse is the window's short limit, so
    it deviates the same way).  Returns ``(shift, (impulse_mils, window_mils))``.
    """
    direction = model.directions.get("cross_flow")
    if direction is None or "cross_flow_deviation_window" not in errors or "cross_flow_deviation" not in errors:
        return np.zeros(2), (0.0, 0.0)
    window = errors["cross_flow_deviation_window"]
    sign = -1.0 if str(window.inputs.get("direction", "")).startswith("against") else 1.0
    impulse = errors["cross_flow_deviation"].mils
    return (sign * (impulse - window.mils) * np.array([math.sin(direction), math.cos(direction)]),
            (impulse, window.mils))


def _planes(vector) -> dict:
    return {plane: float(v) for plane, v in zip(PLANES, vector)}


def _ellipses(covariance, result=None) -> dict:
    out = {}
    for p in (0.5, 0.95):
        e = ellipse(covariance, p)
        if result is not None:
            e["fraction_inside"] = result.fraction_inside(p)
        out[str(round(p * 100))] = e
    return out


def _document(rocket, result, errors: dict, warnings: list, backend: str, workers: int) -> dict:
    budget = result.budget
    n = result.samples
    sigma = result.sigma
    cep = result.cep()
    budget_cep = cep_of_normal(budget.covariance)
    correlation = (float(result.covariance[0, 1] / (sigma[0] * sigma[1])) if sigma.all() else 0.0)
    sources = []
    for f in result.plan.model.factors:
        contribution = budget.contributions.get(f.name)
        entry = {"factor": f.name, "sigma": f.sigma if f.kind == "normal" else None,
                 "mils_1sigma": _planes(contribution) if contribution is not None else None,
                 "ring_radius_mils": budget.ring_radius.get(f.name, 0.0),
                 "share": budget.variance_shares.get(f.name, 0.0), "assess": None}
        if f.name in _ASSESS_SOURCES:
            error_id, key = _ASSESS_SOURCES[f.name]
            error_id = error_id if error_id in errors else _FALLBACK.get(error_id, error_id)
            if error_id in errors:
                e = errors[error_id]
                entry["assess"] = {"id": error_id, "mils": e.inputs[key] if key else e.mils}
        sources.append(entry)
    mean_sources = {k: {"mils": errors[k].mils, "formula": errors[k].formula}
                    for k in total_sources(errors)[1] if k in errors}
    indices = ("first_order", "first_order_error", "total", "total_error")
    shares = {f.name: {**{key: result.sobol.get(f.name, {}).get(key) for key in indices},
                       "linear": budget.variance_shares.get(f.name, 0.0)} for f in result.plan.model.factors}
    dispersion = result.dispersion
    notes = list(warnings)
    difference = dispersion - budget.dispersion
    error_of_sigma = result.error_of_dispersion()
    shape = result.shape()
    for plane, values in shape.items():
        if abs(values["skewness"]) > max(0.1, 4 * math.sqrt(6 / n)):
            notes.append(f"the {plane} impact angle is skewed ({values['skewness']:+.2f}): its effects are not "
                         "linear in the inputs (α_A ∝ W′/(ρ_a V_A²) in (32) for the vertical), so the mean "
                         "moves from the budget's and a normal ellipse misplaces the tails")
    if abs(difference) > 4 * error_of_sigma:
        notes.append(f"the Monte Carlo dispersion differs from the linear budget by {difference:+.3g} mils "
                     f"({difference / budget.dispersion:+.2%}), beyond its sampling error "
                     f"({error_of_sigma:.2g} mils): first-order propagation misses that much "
                     "(second-order terms of the inputs' effects)")
    shift = result.mean - budget.mean
    error_of_mean = sigma / math.sqrt(n)
    swap = _impulse_limit_shift(result.plan.model, errors) if result.plan.model.kind == "full" else None
    for i, (plane, d, e) in enumerate(zip(PLANES, shift, error_of_mean)):
        if not (abs(d) > 4 * e and abs(d) > 1e-9):
            continue
        if swap is None:
            notes.append(f"the {plane} mean deviation differs from the linear budget's by {d:+.3g} mils, beyond "
                         f"its sampling error ({e:.2g} mils): a second-order effect (e.g. α_A ∝ W′/(ρ_a V_A²) "
                         "of (32) is not linear in the variations; its mean grows with their variance)")
            continue
        moved, (impulse, window) = float(swap[0][i]), swap[1]
        flow = (f"the fuller model flies the cross flow as its equivalent initial yaw rate (40), the impulse limit "
                f"({impulse:.3g} mils by the linear theory, cross_flow_deviation), where the budget takes the flow as "
                f"it acts ({window:.3g} mils, cross_flow_deviation_window): {moved:+.3g} mils of it; "
                if moved else "")
        notes.append(f"the fuller model's {plane} mean deviation, {result.mean[i]:+.4g} mils, differs from the linear "
                     f"budget's {budget.mean[i]:+.4g} mils by {d:+.3g} mils (sampling error {e:.2g} mils), because "
                     f"their assumptions differ: {flow}the {'rest' if moved else 'whole'}, {d - moved:+.3g} mils, is "
                     "what the fuller model adds to the report's (drag, pitch damping, burnout, the falling mass, "
                     "Mach tables, exact angles; rocket-sym validate gives each source's) and the inputs' "
                     "second-order effects")
    fractions = {p: result.fraction_inside(p) for p in (0.5, 0.95)}
    if abs(fractions[0.95] - 0.95) > 0.01:
        notes.append(f"{fractions[0.95]:.1%} of the samples lie inside the normal 95 % ellipse: the dispersion "
                     "is not normal (a uniform direction makes a ring), read the CEP rather than the ellipses")
    if result.outside > 0.001 * n:
        notes.append(f"{result.outside} samples fall outside the histogram (±8 budget σ): the CEP and the "
                     "ellipse fractions count them as far away")
    return {
        "rocket": rocket.name, "model": result.plan.model.kind, "samples": n, "seed": result.plan.seed,
        "mean_deviation_mils": _planes(result.mean),
        "dispersion_mils": dispersion,
        "dispersion_by_plane_mils": _planes(sigma),
        "correlation": correlation,
        "shape": shape,
        "cep_mils": cep,
        "ellipses": _ellipses(result.covariance, result),
        "linear_budget_mils": budget.dispersion,
        "linear_budget": {
            "mean_deviation_mils": _planes(budget.mean),
            "dispersion_mils": budget.dispersion,
            "dispersion_by_plane_mils": _planes(np.sqrt(np.diag(budget.covariance))),
            "cep_mils": budget_cep,
            "ellipses": _ellipses(budget.covariance),
            "mean_sources": mean_sources,
            "sources": sources,
        },
        "difference": {
            "mean_deviation_mils": _planes(result.mean - budget.mean),
            "dispersion_mils": difference,
            "dispersion_relative": difference / budget.dispersion if budget.dispersion else None,
            "cep_mils": (cep - budget_cep) if cep is not None else None,
        },
        "sampling_error": {"mean_deviation_mils": _planes(sigma / math.sqrt(n)),
                           "dispersion_mils": error_of_sigma,
                           "note": "1σ of the estimates: σ/√N for a mean; for the dispersion from the samples' "
                                   "own fourth moments (σ/√(2N) for normal samples in one plane)"},
        "shares": shares,
        "sobol_samples": result.sobol_samples,
        "chunks": result.plan.chunks, "chunk_size": result.plan.chunk, "backend": backend,
        "workers": workers if backend != "serial" else 1,
        "planes": PLANES_NOTE[result.plan.model.kind],
        "assumptions": [*ASSUMPTIONS[result.plan.model.kind], *COMMON_ASSUMPTIONS],
        "warnings": notes,
        "uncertainty": uncertainty_of(rocket).to_dict(),
        "inputs": rocket.to_dict(),
    }


def _index(share: dict, key: str) -> str:
    """A Sobol index with its standard error, or a dash when the run computed none."""
    if share[key] is None:
        return "—"
    error = share[key + "_error"]
    return f"{share[key]:.3f}" + ("" if error is None else f" ± {error:.2g}")


def render_markdown(doc: dict) -> str:
    """A person's view of :func:`montecarlo_document`.

    What ``montecarlo`` prints by default, and writes to ``montecarlo.md`` beside the figures with ``--out``.

    Parameters
    ----------
    doc : dict
        The document of :func:`montecarlo_document`.

    Returns
    -------
    str
        Markdown: the Monte Carlo statistics beside the linear budget's, each source's share of the
        variance (linear and Sobol), the assumptions and the warnings.
    """
    b = doc["linear_budget"]
    lines = [f"# {doc['rocket']}: Monte Carlo dispersion ({doc['model']} model)", "",
             f"{doc['samples']} samples, seed {doc['seed']}, {doc['chunks']} chunks of {doc['chunk_size']} "
             f"({doc['backend']}); Sobol indices from {doc['sobol_samples']} base samples.", "",
             "| statistic (mils) | Monte Carlo | linear budget | difference | sampling error (1σ) |",
             "|---|---|---|---|---|"]
    se = doc["sampling_error"]
    for plane in ("horizontal", "vertical"):
        lines.append(f"| mean deviation, {plane} (sight correction) | {doc['mean_deviation_mils'][plane]:.4g} | "
                     f"{b['mean_deviation_mils'][plane]:.4g} | {doc['difference']['mean_deviation_mils'][plane]:+.3g}"
                     f" | {se['mean_deviation_mils'][plane]:.2g} |")
    for plane in ("horizontal", "vertical"):
        mc, lb = doc["dispersion_by_plane_mils"][plane], b["dispersion_by_plane_mils"][plane]
        lines.append(f"| 1σ, {plane} plane | {mc:.4g} | {lb:.4g} | {mc - lb:+.3g} | |")
    lines.append(f"| **dispersion, 1σ in-plane** (sqrt(tr Σ/2)) | **{doc['dispersion_mils']:.4g}** | "
                 f"**{doc['linear_budget_mils']:.4g}** | {doc['difference']['dispersion_mils']:+.3g} "
                 f"({_fmt(doc['difference']['dispersion_relative'], '+.2%')}) | {se['dispersion_mils']:.2g} |")
    shape = doc["shape"]
    lines.append("| skewness, kurtosis (normal: 0, 3), horizontal; vertical | "
                 f"{shape['horizontal']['skewness']:+.2f}, {shape['horizontal']['kurtosis']:.2f}; "
                 f"{shape['vertical']['skewness']:+.2f}, {shape['vertical']['kurtosis']:.2f} | 0, 3 | | |")
    lines.append(f"| CEP (about the mean) | {_fmt(doc['cep_mils'], '.4g')} | {b['cep_mils']:.4g} | "
                 f"{_fmt(doc['difference']['cep_mils'], '+.3g')} | |")
    for p in ("50", "95"):
        e, f = doc["ellipses"][p], b["ellipses"][p]
        lines.append(f"| {p} % ellipse semi-axes (angle) | {e['semi_major_mils']:.3g} × {e['semi_minor_mils']:.3g}"
                     f" ({e['angle_deg']:.0f}°), holds {e['fraction_inside']:.1%} | {f['semi_major_mils']:.3g} × "
                     f"{f['semi_minor_mils']:.3g} ({f['angle_deg']:.0f}°) | | |")
    lines += ["", "Deviations of `assess` summed for the budget's mean: " + (", ".join(
        f"{k} {v['mils']:.3g} mils ({v['formula']})" for k, v in b["mean_sources"].items()) or "none") + ".",
        "", "| source | 1σ (horizontal, vertical) mils, first order | `assess` alone | linear share | "
        "Sobol first order | Sobol total |", "|---|---|---|---|---|---|"]
    for s in b["sources"]:
        share = doc["shares"][s["factor"]]
        one = s["mils_1sigma"]
        one = "—" if one is None else f"{one['horizontal']:.3g}, {one['vertical']:.3g}"
        if s["ring_radius_mils"] > 0:
            one += f" (size of the random-direction error ±{s['ring_radius_mils']:.3g})"
        alone = "—" if s["assess"] is None else f"{s['assess']['mils']:.3g} (`{s['assess']['id']}`)"
        lines.append(f"| `{s['factor']}` | {one} | {alone} | {share['linear']:.3f} | "
                     f"{_index(share, 'first_order')} | {_index(share, 'total')} |")
    lines += ["", f"Two planes: {doc['planes']}.", "", "Rests on: " + "; ".join(doc["assumptions"]) + "."]
    if doc["warnings"]:
        lines += ["", "## Warnings", ""] + [f"- {w}" for w in doc["warnings"]]
    return "\n".join(lines) + "\n"


def write_figures(result, out: Path) -> list[Path]:
    """The impact-angle scatter with the 50 % and 95 % ellipses, and the histogram of each plane.

    Parameters
    ----------
    result : Result
    out : Path
        Directory (created).

    Returns
    -------
    list of Path
    """
    from rocket_sym.report.figures import _save

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Ellipse

    out.mkdir(parents=True, exist_ok=True)
    paths = []
    fig, ax = plt.subplots(figsize=(6, 6))
    if result.scatter is not None:
        ax.plot(result.scatter[0], result.scatter[1], ".", ms=1.5, alpha=0.4, color="tab:blue",
                label=f"first {result.scatter.shape[1]} samples")
    for covariance, centre, colour, name in ((result.covariance, result.mean, "tab:red", "Monte Carlo"),
                                             (result.budget.covariance, result.budget.mean, "k", "linear budget")):
        for p, style in ((0.5, "-"), (0.95, "--")):
            e = ellipse(covariance, p)
            ax.add_patch(Ellipse(tuple(centre), 2 * e["semi_major_mils"], 2 * e["semi_minor_mils"],
                                 angle=e["angle_deg"], fill=False, color=colour, ls=style,
                                 label=f"{name} {p:.0%}"))
    ax.plot(*result.mean, "r+", ms=12, label="mean (sight correction)")
    ax.set_xlabel("horizontal impact angle (mils)")
    ax.set_ylabel("vertical impact angle (mils)")
    ax.set_aspect("equal", adjustable="datalim")
    ax.legend(fontsize=7)
    ax.set_title("Impact angles from the pointing direction")
    paths.append(out / "montecarlo_scatter.png")
    _save(fig, paths[-1], "png", 120)
    plt.close(fig)
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    centres = result.bin_centres()
    sigma_budget = np.sqrt(np.diag(result.budget.covariance))
    for axis, (ax, plane) in enumerate(zip(axes, PLANES)):
        counts = result.histogram.sum(axis=1 - axis)
        width = centres[axis][1] - centres[axis][0]
        ax.bar(centres[axis], counts / (result.samples * width), width=width, color="tab:blue", alpha=0.6,
               label="Monte Carlo")
        if sigma_budget[axis] > 0:
            x = centres[axis]
            s = sigma_budget[axis]
            ax.plot(x, np.exp(-0.5 * ((x - result.budget.mean[axis]) / s) ** 2) / (s * math.sqrt(2 * math.pi)),
                    "k-", label="linear budget (normal)")
        ax.set_xlabel(f"{plane} impact angle (mils)")
        ax.set_ylabel("probability density (1/mil)")
        ax.legend(fontsize=8)
    paths.append(out / "montecarlo_histograms.png")
    fig.tight_layout()
    _save(fig, paths[-1], "png", 120)
    plt.close(fig)
    return paths


def run(args) -> int:
    """``rocket-sym montecarlo ROCKET.toml ...``.

    Parameters
    ----------
    args : argparse.Namespace
        ``rocket``, ``samples``, ``seed``, ``model``, ``workers``, ``scheduler``, ``format``, ``out``, ``sobol_samples``.

    Returns
    -------
    int
        The exit status, 0 (bad input raises InputError, exit 2).
    """
    rocket = load_rocket(args.rocket)
    if args.workers is not None and args.scheduler is not None:
        raise InputError("--workers and --scheduler: give one (a local cluster, or an existing one)")
    if args.workers is not None and args.workers < 1:
        raise InputError(f"--workers must be >= 1, got {args.workers}")
    client = None
    backend = "serial"
    workers = 1
    try:
        if args.workers is not None or args.scheduler is not None:
            from rocket_sym.numeric.cluster import connect, local_client

            client = local_client(args.workers) if args.workers is not None else connect(args.scheduler)
            backend, workers = "dask", args.workers or len(client.scheduler_info(n_workers=-1)["workers"])
        doc, result = montecarlo_document(rocket, args.samples, args.seed, args.model, backend, workers, client,
                                          args.sobol_samples)
    finally:
        if client is not None:
            cluster = client.cluster if args.workers is not None else None
            client.close()
            if cluster is not None:
                cluster.close()
    text = json_text(doc, indent=2, ensure_ascii=False) if args.format == "json" else render_markdown(doc)
    if args.out:
        out = output_directory(args.out)
        write_figures(result, out)
        write_file(out / "montecarlo.json", json_text(doc, indent=2, ensure_ascii=False) + "\n")
        write_file(out / "montecarlo.md", render_markdown(doc))
    print(text, end="" if text.endswith("\n") else "\n")
    return 0
