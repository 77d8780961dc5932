"""The report's conclusions 1-2 tested with the fuller model: a claims table, each verdict from its numbers.

The report's CONCLUSIONS (rests on assumptions 1-7; here tested without 2-5 and 7):

1. Off-axis thrust "may be lessened to a degree ... by providing high static stability, and by launching
   the rocket at a high initial speed with low acceleration";
2. for the other errors "low static stability, high launching speed, large moment of inertia, and a
   considerable amount of damping (jet or aerodynamic) are beneficial. There appears to be no strong
   influence of the thrust-to-mass ratio upon these errors."

**The numbers.** For each example rocket (its own ``[full_model]`` data: drag, damping, burnout, mass
variation where given) one factor at a time is swept (:data:`FACTORS`) with everything else at the
file's values, and each error source the file gives a disturbance for is flown in the fuller model
(:func:`rocket_sym.numeric.full.integrate`, one batch per rocket and factor) and measured as ``validate``
measures it, at the fixed range X = 36 λ/2π of the unswept rocket: 1000 |Δy|/X mils against the
undisturbed flight of the same swept rocket; the weathercocking error from the pointing direction,
1000 |θ₁ − Δy/X|.  The disturbances are physical and stay fixed over a sweep: the thrust offset ε; the
yaw angle θ₁ = α_A, except that in the launch-speed sweep α_A goes as V₁⁻² (32), the aircraft's lift at a
fixed weight (the report's own argument, "Weathercocking errors"); the yaw rates of the cross flow (40) and
the gust (43) recomputed with the swept rocket's λ and τ₁ (the flow angle θ_F, the distance C, the gust
speed v and length G fixed); the yaw rate at firing, the file's or :data:`REFERENCE_YAW_RATE`.

**The rule** (:func:`verdict`).  A sweep of one source on one rocket is a *series* E(s₀) ... E(s₄); each
step s_i → s_{i+1} *shows an influence* of the factor when the error changes by more than
:data:`INFLUENCE`, |Δ ln E| > 0.01 (one threshold on one scale for both kinds of claim, so that every step
is exactly one of: the error falls, it rises, or no influence):

* a claim that a change of the factor reduces the error: the step is for it when it shows an influence in
  the claimed direction;
* "no strong influence": the step is for it when it shows none.

The claim **holds** when every step of every series is for it, **fails** when none is, and otherwise
**holds only where** it is: the (source, rocket) series for it over the whole sweep, and for the others
the ranges of the factor where it is.

Examples
--------
>>> series = [Series("generic", "off_axis_thrust", (0.5, 1.0, 2.0), (30.0, 20.0, 10.0))]
>>> verdict(CLAIMS[0], series).word
'holds'
>>> verdict(CLAIMS[0], [Series("generic", "off_axis_thrust", (0.5, 1.0, 2.0), (10.0, 20.0, 30.0))]).word
'fails'
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from rocket_sym.numeric.dispersion import metres
from rocket_sym.numeric.full import PARAMETER_NAMES
from rocket_sym.numeric.full_rocket import KEPT
from rocket_sym.numeric.validation import fly_to_range

__all__ = ["Factor", "FACTORS", "Claim", "CLAIMS", "Series", "Verdict", "verdict", "sweep_errors",
           "conclusions_table", "example_rockets", "INFLUENCE", "RULE", "step_effect", "REFERENCE_YAW_RATE",
           "OTHER_SOURCES"]

INFLUENCE = 0.01
"""A step of a sweep shows an influence of the factor when |Δ ln E| > 0.01 (about 1 %: a rise of more than
1.005 % or a fall of more than 0.995 %): over the four steps of a sweep about 4 %, below the 5 % within which ``validate`` calls the
linear theory right.  The same threshold serves both kinds of claim (before this version a claim of direction
counted a change of 0.1 % for it while "no strong influence" tolerated an elasticity of 0.5, −42 % to +61 %
over a sweep of four: the review found the rule lopsided)."""

RULE = (f"a step of a sweep shows an influence when the error changes by more than |Δ ln E| = {INFLUENCE:g} "
        f"(about {INFLUENCE:.0%}: a rise of 1.005 %, a fall of 0.995 %), one threshold for both kinds of claim; a claim of direction is for a step "
        "with an influence in the claimed direction, 'no strong influence' for a step without one; the claim holds "
        "when every step is for it, fails when none is, and otherwise holds only where it is")
"""The rule in words, as the claims table states it."""

REFERENCE_YAW_RATE = 0.1
"""rad/s, the yaw rate at firing when the rocket file gives none (the error is linear in it to first
order, so the verdicts do not depend on its size)."""

SCALES = (0.5, 0.71, 1.0, 1.41, 2.0)
"""Multipliers of the file's value in the sweeps of C_Mα, V₁, I and T."""


@dataclass(frozen=True)
class Factor:
    """One swept property of the rocket.

    Attributes
    ----------
    key, label : str
    values : tuple of float
        The sweep: multipliers of the file's value, or (``absolute``) the values themselves.
    absolute : bool
    needs : str
        The file's field that must be non-zero for the sweep to mean anything ("" for none).
    """

    key: str
    label: str
    values: tuple
    absolute: bool = False
    needs: str = ""


FACTORS = {
    "static_stability": Factor("static_stability", "static stability C_Mα × s", SCALES),
    "launch_speed": Factor("launch_speed", "launch speed V₁ × s", SCALES),
    "inertia": Factor("inertia", "transverse inertia I × s (and at burnout)", SCALES),
    "jet_damping": Factor("jet_damping", "jet damping r_e² × s", (0.0, 0.5, 1.0, 2.0, 4.0),
                          needs="jet_damping_radius"),
    "aerodynamic_damping": Factor("aerodynamic_damping", "aerodynamic damping −(C_mq + C_mα̇) = s",
                                  (0.0, 100.0, 200.0, 400.0, 800.0), absolute=True),
    "thrust_to_mass": Factor("thrust_to_mass", "thrust-to-mass ratio T/M × s (T × s at the same mass flow)",
                             SCALES),
}
"""The sweeps, by key."""

OTHER_SOURCES = ("weathercocking", "cross_flow", "gust", "yaw_rate_at_firing")
"""The "errors other than those caused by off-axis thrust" that the fuller model flies."""


@dataclass(frozen=True)
class Claim:
    """One claim of the conclusions.

    Attributes
    ----------
    key, text : str
    factor : str
        A key of :data:`FACTORS`.
    sources : tuple of str
    direction : int
        −1: the error falls as the factor grows; +1: it falls as the factor falls; 0: no strong influence.
    conclusion : int
        1 or 2.
    """

    key: str
    text: str
    factor: str
    sources: tuple
    direction: int
    conclusion: int


CLAIMS = (
    Claim("1_stability", "high static stability lessens the off-axis-thrust error", "static_stability",
          ("off_axis_thrust",), -1, 1),
    Claim("1_launch_speed", "a high launch speed lessens the off-axis-thrust error", "launch_speed",
          ("off_axis_thrust",), -1, 1),
    Claim("1_low_acceleration", "a low acceleration lessens the off-axis-thrust error", "thrust_to_mass",
          ("off_axis_thrust",), +1, 1),
    Claim("2_low_stability", "low static stability lessens the other errors", "static_stability",
          OTHER_SOURCES, +1, 2),
    Claim("2_launch_speed", "a high launch speed lessens the other errors", "launch_speed", OTHER_SOURCES, -1, 2),
    Claim("2_inertia", "a large moment of inertia lessens the other errors", "inertia", OTHER_SOURCES, -1, 2),
    Claim("2_jet_damping", "jet damping lessens the other errors", "jet_damping", OTHER_SOURCES, -1, 2),
    Claim("2_aerodynamic_damping", "aerodynamic damping lessens the other errors", "aerodynamic_damping",
          OTHER_SOURCES, -1, 2),
    Claim("2_thrust_to_mass", "no strong influence of the thrust-to-mass ratio upon the other errors",
          "thrust_to_mass", OTHER_SOURCES, 0, 2),
)
"""The claims of conclusions 1-2, in the report's order."""


@dataclass(frozen=True)
class Series:
    """One source's error (mils) over one factor's sweep, on one rocket."""

    rocket: str
    source: str
    values: tuple
    mils: tuple

    def to_dict(self) -> dict:
        return {"rocket": self.rocket, "source": self.source, "values": list(self.values), "mils": list(self.mils)}


@dataclass(frozen=True)
class Verdict:
    """A claim's verdict and the numbers behind it.

    Attributes
    ----------
    word : str
        ``"holds"``, ``"holds only where"`` or ``"fails"``.
    text : str
        The verdict in words (``word`` and, for "holds only where", where).
    steps_for, steps : int
        Steps of the sweeps for the claim, and all steps.
    series : list of Series
    """

    word: str
    text: str
    steps_for: int
    steps: int
    series: list

    def to_dict(self) -> dict:
        return {"verdict": self.word, "text": self.text, "steps_for": self.steps_for, "steps": self.steps,
                "series": [s.to_dict() for s in self.series]}


def step_effect(e0: float, e1: float) -> int:
    """The effect of one step of a sweep on the error: −1 falls, +1 rises (by more than :data:`INFLUENCE`),
    0 no influence.

    Parameters
    ----------
    e0, e1 : float
        The error (>= 0) before and after the step.

    Returns
    -------
    int

    Examples
    --------
    >>> step_effect(10.0, 9.8), step_effect(10.0, 9.95), step_effect(10.0, 10.2)
    (-1, 0, 1)
    """
    if not (math.isfinite(e0) and math.isfinite(e1)):
        raise ValueError(f"a step of a sweep from error {e0!r} to {e1!r}: the errors must be finite")
    if e0 == e1:
        return 0
    if e0 <= 0 or e1 <= 0:
        return 1 if e1 > e0 else -1
    change = math.log(e1 / e0)
    return 0 if abs(change) <= INFLUENCE else (1 if change > 0 else -1)


def _step_for(claim: Claim, e0, e1) -> bool:
    effect = step_effect(e0, e1)
    return effect == claim.direction


def verdict(claim: Claim, series) -> Verdict:
    """The verdict of the rule (:data:`RULE`, :data:`INFLUENCE`; module docstring) on the numbers.

    Parameters
    ----------
    claim : Claim
    series : list of Series
        The sweeps of the claim's sources (in the factor's order of values).

    Returns
    -------
    Verdict
    """
    steps, n_for, n = {}, 0, 0
    for s in series:
        ok = [_step_for(claim, s.mils[i], s.mils[i + 1]) for i in range(len(s.values) - 1)]
        steps[(s.source, s.rocket)] = (s, ok)
        n_for, n = n_for + sum(ok), n + len(ok)
    if n == 0:
        return Verdict("not tested", "no example rocket gives the data to test it", 0, 0, list(series))
    if n_for == n:
        return Verdict("holds", f"holds ({n} of {n} steps)", n_for, n, list(series))
    if n_for == 0:
        return Verdict("fails", f"fails (0 of {n} steps)", n_for, n, list(series))
    return Verdict("holds only where", f"holds only where ({n_for} of {n} steps): {_where(steps)}", n_for, n,
                   list(series))


def _ranges(values, ok) -> str:
    """The ranges of s over which consecutive steps are for the claim: ``"0.5–1.41, 2–4"``."""
    out, start = [], None
    for i, o in enumerate(ok + [False]):
        if o and start is None:
            start = i
        if not o and start is not None:
            out.append(f"{values[start]:g}–{values[i]:g}")
            start = None
    return ", ".join(out)


def _where(steps) -> str:
    """Where a claim holds, source by source: on every rocket, on some, over part of a sweep, or not at all."""
    sources = list(dict.fromkeys(src for src, _ in steps))
    everywhere = [src for src in sources if all(all(ok) for (x, _), (_, ok) in steps.items() if x == src)]
    nowhere = [src for src in sources if not any(any(ok) for (x, _), (_, ok) in steps.items() if x == src)]
    parts = [f"for {', '.join(everywhere)} on every rocket"] if everywhere else []
    for src in sources:
        if src in everywhere or src in nowhere:
            continue
        for (x, rocket), (s, ok) in steps.items():
            if x == src and all(ok):
                parts.append(f"for {src} on {rocket}")
            elif x == src and any(ok):
                parts.append(f"for {src} on {rocket} only for s in {_ranges(s.values, ok)}")
    if nowhere:
        parts.append(f"not for {', '.join(nowhere)} on any rocket")
    return "; ".join(parts)


# --- the fuller-model numbers ------------------------------------------------------------------------

def _swept(rocket, model, factor: Factor, s: float):
    """The rocket, its fuller model and its launch speed at one point of the sweep."""
    v = rocket.launch.speed
    if factor.key == "static_stability":
        changes = {"C_M_alpha": model.C_M_alpha * s}
        if model.C_M_alpha_table is not None:  # a Mach table, where it is given, is what the flight uses
            mach, values = model.C_M_alpha_table
            changes["C_M_alpha_table"] = (tuple(mach), tuple(c * s for c in values))
        return replace(rocket, CM_alpha=rocket.CM_alpha * s), model.with_changes(**changes), v
    if factor.key == "launch_speed":
        return replace(rocket, launch=replace(rocket.launch, speed=v * s)), model, v * s
    if factor.key == "inertia":
        return (replace(rocket, transverse_inertia=rocket.transverse_inertia * s),
                model.with_changes(I=model.I * s, kappa_I=model.kappa_I * s), v)
    if factor.key == "jet_damping":
        return (replace(rocket, jet_damping_radius=rocket.jet_damping_radius * math.sqrt(s)),
                model.with_changes(r_e=model.r_e * math.sqrt(s)), v)
    if factor.key == "aerodynamic_damping":
        return rocket, model.with_changes(C_M_q=-s), v
    if factor.key == "thrust_to_mass":
        # The same mass flow (so the same propellant burnt and the same jet damping η T r_e²).
        return replace(rocket, thrust=rocket.thrust * s), model.with_changes(T=model.T * s, eta=model.eta / s), v
    raise KeyError(factor.key)


def _disturbances(nominal, rockets) -> dict:
    """{source: (θ₁ rad, (dθ/dt)₁ rad/s, ε), arrays over the swept ``rockets``} (module docstring).

    λ, τ₁ and the θ̇₁ factor are the generated parameter formulas, evaluated once over the sweep (the
    swept values are the file's times positive factors, already checked by ``load_rocket``)."""
    from rocket_sym.numeric.dispersion import formulas
    from rocket_sym.numeric.parameters import generated

    module, g, d = generated(), formulas(), nominal.disturbances
    values = {n: np.array([r.symbol_values()[n] for r in rockets]) for n in nominal.symbol_values()}
    lam, tau1, factor = (getattr(module, n)(**values) for n in ("lambda_", "tau1", "thetadot_factor"))
    zero, out = np.zeros(len(rockets)), {}
    if nominal.thrust_offset:
        out["off_axis_thrust"] = (zero, zero, values["epsilon"])
    if d.aircraft_angle_of_attack:
        out["weathercocking"] = (d.aircraft_angle_of_attack * (nominal.launch.speed / values["V_1"]) ** 2, zero, zero)
    if d.cross_flow_angle and d.cross_flow_distance:
        out["cross_flow"] = (zero, g.eq40(C=d.cross_flow_distance, lambda_=lam, tau1=tau1,
                                          theta_F=d.cross_flow_angle) / factor, zero)
    if d.gust_speed and d.gust_length:
        out["gust"] = (zero, g.gust_yaw_rate(G=d.gust_length, M=values["M"], T=values["T"], lambda_=lam,
                                             v=d.gust_speed) / factor, zero)
    out["yaw_rate_at_firing"] = (zero, zero + (d.initial_yaw_rate or REFERENCE_YAW_RATE), zero)
    return out


def _envelope(models):
    """One model for the batch's shared step rule and breakpoints: the largest C_Mα and T, smallest I."""
    lightest = min(models, key=lambda m: m.smallest_inertia())
    return models[0].with_changes(C_M_alpha=max(m.C_M_alpha for m in models), I=lightest.I,
                                  kappa_I=lightest.kappa_I, T=max(m.T for m in models))


def sweep_errors(rocket, factor: Factor, X: float) -> dict:
    """Each source's error (mils) over one factor's sweep, flown in one fuller-model batch.

    Parameters
    ----------
    rocket : Rocket
    factor : Factor
    X : float
        The range (m) where the errors are measured.

    Returns
    -------
    dict
        {source: tuple of mils, one per value of the sweep}.
    """
    from rocket_sym.numeric.full_rocket import full_model_of

    model, _ = full_model_of(rocket)
    points = [_swept(rocket, model, factor, s) for s in factor.values]
    i_eps = PARAMETER_NAMES.index("epsilon")
    n = len(points)
    disturbances = {"nominal": (np.zeros(n),) * 3, **_disturbances(rocket, [r for r, _, _ in points])}
    speeds, thetas, rates, params, where = [], [], [], [], []
    for j, (r, m, v) in enumerate(points):
        for source, (theta1, rate, eps) in disturbances.items():
            vector = m.vector()
            vector[i_eps] = eps[j]
            speeds.append(v), thetas.append(theta1[j]), rates.append(rate[j]), params.append(vector)
            where.append((j, source, float(theta1[j])))
    models = [m for _, m, _ in points]
    if model.has_mach_tables():
        # A batch shares its model's tables (the parameter vectors carry only constants): a swept table is
        # flown point by point.
        y = np.empty(len(where))
        for j, m in enumerate(models):
            rows = np.array([k for k, w in enumerate(where) if w[0] == j])
            y[rows] = fly_to_range(m, np.array(speeds)[rows], np.array(thetas)[rows], np.array(rates)[rows], X,
                                   parameters=np.array(params)[rows]).y
    else:
        y = fly_to_range(_envelope(models), np.array(speeds), np.array(thetas), np.array(rates), X,
                         parameters=np.array(params)).y
    nominal = {j: float(y[k]) for k, (j, source, _) in enumerate(where) if source == "nominal"}
    out: dict = {}
    for k, (j, source, theta1) in enumerate(where):
        if source != "nominal":
            out.setdefault(source, [None] * len(points))[j] = 1000 * abs(theta1 - (y[k] - nominal[j]) / X)
    return {s: tuple(float(v) for v in values) for s, values in out.items()}


def example_rockets() -> dict:
    """The package's example rockets (``rocket_sym/data/*.toml``), one per distinct rocket, by file name."""
    from importlib.resources import files

    from rocket_sym.numeric.rocket import load_rocket

    rockets, seen = {}, []
    paths = (p for p in files("rocket_sym.data").iterdir() if p.name.endswith(".toml"))
    for path in sorted(paths, key=lambda p: (p.name.endswith("-si.toml"), p.name)):
        r = load_rocket(path)
        key = (tuple(sorted(r.symbol_values().items())), r.disturbances, tuple(sorted(r.full_model.items())))
        if key not in seen:  # ffar-mk4-si.toml is ffar-mk4.toml in SI units
            seen.append(key)
            rockets[path.name] = r
    return rockets


def conclusions_table(rockets=None) -> dict:
    """The claims table: each claim of :data:`CLAIMS` with its sweeps and its :func:`verdict`.

    Parameters
    ----------
    rockets : dict, optional
        {name: Rocket}; default :func:`example_rockets`.

    Returns
    -------
    dict
        ``{"claims": {key: {"claim", "conclusion", "factor", "direction", **Verdict.to_dict()}},
        "factors": {key: {"label", "values"}}, "rockets": [...], "skipped": [...], "rule": str,
        "assumptions": str}`` (``assumptions``: what the fuller model still rests on, :data:`full_rocket.KEPT`).
    """
    from rocket_sym.numeric.parameters import rocket_parameters

    rockets = example_rockets() if rockets is None else rockets
    errors, skipped = {}, []
    for name, rocket in rockets.items():
        X = metres(rocket_parameters(rocket).lambda_m)
        for key, factor in FACTORS.items():
            if factor.needs and not getattr(rocket, factor.needs):
                skipped.append(f"{factor.key} on {name}: {factor.needs} is 0")
                continue
            errors[(name, key)] = sweep_errors(rocket, factor, X)
    claims = {}
    for c in CLAIMS:
        factor = FACTORS[c.factor]
        series = [Series(name, source, factor.values, errors[(name, c.factor)][source])
                  for name in rockets for source in c.sources
                  if (name, c.factor) in errors and source in errors[(name, c.factor)]]
        claims[c.key] = {"claim": c.text, "conclusion": c.conclusion, "factor": c.factor,
                         "direction": c.direction, **verdict(c, series).to_dict()}
    return {"claims": claims, "factors": {k: {"label": f.label, "values": list(f.values)} for k, f in FACTORS.items()},
            "rockets": list(rockets), "skipped": skipped,
            "rule": RULE, "influence_threshold": INFLUENCE, "assumptions": KEPT}
