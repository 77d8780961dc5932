"""The linear error budget: the first-order prediction of a Monte Carlo's statistics from ``assess``'s sources.

The sources are ``assess``'s own records, the same numbers ``assess`` prints: the rocket's situation is
:func:`rocket_sym.numeric.assessment.situation_of`, the records
:func:`~rocket_sym.numeric.assessment.evaluate_sources`, and of them the budget takes those ``assess``'s total
takes (:func:`~rocket_sym.numeric.assessment.total_sources`; :data:`ROLES` says how each enters): the
weathercocking deviation (31) with Δα_A → α_A (vertical, below the pointing direction), the cross flow as it
acts (``cross_flow_deviation_window``, signed by its record's direction: against the flow), the yaw rate at
firing, the off-axis thrust (with a roll rate the two-plane model's ``off_axis_thrust_rolled``) and the gust
as it acts (``gust_dispersion_window``).  Their sum, as a function of every random input, is differentiated
by central differences (step ``STEP`` standard deviations): each input's 1σ moves the mean by J σ, and
independent inputs add their covariances,

    Σ = Σ_j (J_j σ_j)(J_j σ_j)ᵀ + (m²/2) I + g² I,

where the last two are the sources that point in a random direction: the off-axis thrust error m uniform in
roll angle, a ring whose variance in each plane is m²/2 (its own σ adds (J_m σ)²/2), and the gust, whose two
components are normal with 1σ g each.  The variations ΔW′/W′, Δρ_a/ρ_a, ΔV_A/V_A enter through (34), the
linear form, where the Monte Carlo uses (32) itself; for them J σ is exactly ``assess``'s (35) per
variation; for ΔV₁/V₁ it is ``assess``'s ``cross_flow_dispersion_window`` (e_V,w) plus what ``assess`` does
not count (τ₁ ∝ V₁ moves every y/x, the weathercocking's too).

Examples
--------
>>> from importlib.resources import files
>>> from rocket_sym.numeric.rocket import load_rocket
>>> from rocket_sym.numeric.sampling import build_model
>>> b = linear_budget(build_model(load_rocket(files("rocket_sym.data") / "generic.toml")))
>>> round(float(b.mean[1]), 1)  # weathercocking (31) and the cross flow as it acts, both below
-44.2
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from rocket_sym.numeric.dispersion import formulas

__all__ = ["STEP", "ROLES", "Budget", "linear_budget", "deviations", "source_sizes", "cep_of_normal", "ellipse"]

STEP = 1e-3
"""Central-difference step, in standard deviations of each input."""


@dataclass(frozen=True)
class Budget:
    """The first-order prediction.

    Attributes
    ----------
    mean : numpy.ndarray
        (u, w), mils: the sum of ``assess``'s deviations.
    covariance : numpy.ndarray
        2 × 2, mils².
    contributions : dict
        ``{factor name: (u, w) mils moved by its 1σ}`` for the normal inputs; for the random-direction
        sources the per-plane 1σ ``(s, s)``.
    variance_shares : dict
        ``{factor name: share of tr Σ}``.
    off_axis_mils : float
        Off-axis-thrust error m at the nominal inputs.
    gust_mils : float
        Gust dispersion g (43) at the nominal inputs.
    ring_radius : dict
        ``{factor name: mils}``: how much its 1σ changes the size of the random-direction deviations
        (their variance grows by its square over 2 in each plane).
    """

    mean: np.ndarray
    covariance: np.ndarray
    contributions: dict
    variance_shares: dict
    off_axis_mils: float
    gust_mils: float
    ring_radius: dict = dataclasses.field(default_factory=dict)

    @property
    def dispersion(self) -> float:
        """In-plane 1σ averaged over the planes' orientation, sqrt(tr Σ / 2), mils."""
        return math.sqrt(np.trace(self.covariance) / 2)


ROLES = {
    "weathercocking_deviation": "vertical, below",
    "cross_flow_deviation_window": "cross_flow",
    "cross_flow_deviation": "cross_flow",
    "yaw_rate_deviation": "initial_yaw_rate",
    "off_axis_thrust_rolled": "thrust_offset",
    "off_axis_thrust": "thrust_offset",
    "gust_dispersion_window": "gust",
    "gust_dispersion": "gust",
}
"""How each of ``assess``'s sources enters the budget: a deviation in a direction (``direction.*`` of the
``[uncertainty]`` table; uniform makes it a ring), or the gust's per-plane 1σ.  Of these the budget takes
those ``assess``'s total takes (:func:`rocket_sym.numeric.assessment.total_sources`): the cross flow and the
gust as they act (the windowed model) where they are computed, and with a roll rate the off-axis error of the
two-plane rolling model (not the report's R_Ω heuristic).  The dispersions of (35) and (42) are not added:
they are the deviations' response to the variations, which the budget differentiates itself."""


def _perturbed(model, x: dict, j: int):
    """The nominal rocket with the inputs of column ``j`` of :meth:`Model.inputs` (α_A moved by (34))."""
    from rocket_sym.numeric.sampling import FIELD_SYMBOLS, _DISTURBANCE_VALUES

    rocket = model.rocket
    top, launch, disturbances = {}, {}, {}
    for key, symbol in FIELD_SYMBOLS.items():
        table, _, name = key.partition(".")
        (top if table == "rocket" else launch)[name] = float(x["primary"][symbol][j])
    for name in _DISTURBANCE_VALUES:
        if x["disturbances"][name] is not None:
            disturbances[name] = float(x["disturbances"][name][j])
    if "aircraft_angle_of_attack" in disturbances:
        v = x["variations"]
        alpha = disturbances["aircraft_angle_of_attack"]
        disturbances["aircraft_angle_of_attack"] = alpha + float(formulas().eq34(
            alpha_A=alpha, dW_over_W=v["weight_factor_variation"][j], drho_over_rho=v["air_density_variation"][j],
            dV_A_over_V_A=v["aircraft_speed_variation"][j]))
    return dataclasses.replace(rocket, **top, launch=dataclasses.replace(rocket.launch, **launch),
                               disturbances=dataclasses.replace(rocket.disturbances, **disturbances))


def _situation_class():
    from rocket_sym.numeric.error_sources import Situation
    from rocket_sym.numeric.sampling import generated_modules

    class _Situation(Situation):
        """``assess``'s situation, with the generated formulas looked up once (the budget evaluates ~20 rockets)."""

        def formula(self, name: str, inputs: dict) -> float:
            return float(getattr(generated_modules()[1], name)(**inputs))

    return _Situation


def source_sizes(rocket) -> dict:
    """``{source id: signed mils}`` of the sources the budget takes, by ``assess``'s own records.

    The rocket's situation is :func:`rocket_sym.numeric.assessment.situation_of` (as ``assess``), its
    sources :func:`~rocket_sym.numeric.assessment.evaluate_sources`, the choice among them
    :func:`~rocket_sym.numeric.assessment.total_sources`.  A windowed deviation is signed by its record's
    ``direction`` (against the flow: negative along the flow's direction).

    Parameters
    ----------
    rocket : Rocket
        The nominal rocket, or one with an input moved by the central differences.

    Returns
    -------
    dict
        Weathercocking positive below the pointing direction; the others along their own direction.
    """
    from rocket_sym.numeric.assessment import evaluate_sources, situation_of, total_sources

    s = situation_of(rocket)
    s = _situation_class()(**{f.name: getattr(s, f.name) for f in dataclasses.fields(s)})
    errors = {e.id: e for e in evaluate_sources(s, ROLES)[0]}
    dispersion, deviation = total_sources(errors)
    sizes = {}
    for source in (*deviation, *dispersion):
        if source in errors and source in ROLES:
            e = errors[source]
            against = str(e.inputs.get("direction", "")).startswith("against")
            sizes[source] = -e.mils if against else e.mils
    return sizes


def deviations(model, variates: np.ndarray):
    """``assess``'s deviations summed, by direction, and the gust dispersion, for each column.

    Parameters
    ----------
    model : Model
        From :func:`~rocket_sym.numeric.sampling.build_model`.
    variates : numpy.ndarray
        Standard variates (columns), as :meth:`Model.draw` gives them.

    Returns
    -------
    mean : numpy.ndarray
        ``(2, n)``: u, w in mils, of the deviations in a fixed direction.
    rings : dict
        ``{"thrust_offset"|"cross_flow"|"initial_yaw_rate": size in mils}`` of the deviations whose
        direction is uniform in roll angle (the off-axis thrust error by default).
    gust : numpy.ndarray
        g, mils (0 without a gust).
    """
    x = model.inputs(variates)
    n = variates.shape[1]
    mean = np.zeros((2, n))
    rings, gust = {}, np.zeros(n)
    for j in range(n):
        for source, size in source_sizes(_perturbed(model, x, j)).items():
            role = ROLES[source]
            if role == "vertical, below":
                mean[1, j] -= size
            elif role == "gust":
                gust[j] = abs(size)
            elif model.directions[role] is None:
                rings.setdefault(role, np.zeros(n))[j] = abs(size)
            else:
                mean[:, j] += size * _unit(np.array(model.directions[role]))
    return mean, rings, gust


def _unit(angle):
    return np.stack([np.sin(angle), np.cos(angle)])


def linear_budget(model) -> Budget:
    """First-order mean and covariance of the impact angle (see the module's docstring).

    Parameters
    ----------
    model : Model
        The sampling model of the rocket and its uncertainty (:func:`~rocket_sym.numeric.sampling.build_model`).

    Returns
    -------
    Budget
        The mean (u, w) in mils, the covariance in mils², each factor's contribution and share of tr Σ.
    """
    slices = model.slices()
    normal = [f for f in model.factors if f.kind == "normal" and f.name != "disturbances.gust_speed"]
    columns = [np.zeros(model.columns)]
    for f in normal:
        for sign in (1.0, -1.0):
            column = np.zeros(model.columns)
            column[slices[f.name]] = sign * STEP
            columns.append(column)
    mean, rings, gust = deviations(model, np.stack(columns, axis=1))
    covariance = np.zeros((2, 2))
    contributions, shares, ring_radius = {}, {}, {}
    ring_variance = sum(float(m[0]) ** 2 for m in rings.values())
    for i, f in enumerate(normal):
        j = (mean[:, 1 + 2 * i] - mean[:, 2 + 2 * i]) / (2 * STEP)
        radial = sum(((m[1 + 2 * i] - m[2 + 2 * i]) / (2 * STEP)) ** 2 for m in rings.values())
        contributions[f.name] = j
        ring_radius[f.name] = math.sqrt(radial)
        covariance += np.outer(j, j)
        ring_variance += radial
        shares[f.name] = float(j @ j) + radial
    covariance += np.eye(2) * (ring_variance / 2 + gust[0] ** 2)
    for f in model.factors:
        if f.name == "disturbances.gust_speed":
            contributions[f.name] = np.array([gust[0], gust[0]])
            shares[f.name] = 2 * gust[0] ** 2
        elif f.kind == "angle":
            size = float(rings[f.name.partition(".")[2]][0])
            contributions[f.name] = np.full(2, size / math.sqrt(2))
            shares[f.name] = size**2
    total = float(np.trace(covariance))
    shares = {name: (share / total if total > 0 else 0.0) for name, share in shares.items()}
    off_axis = float(rings["thrust_offset"][0]) if "thrust_offset" in rings else 0.0
    return Budget(mean[:, 0].copy(), covariance, contributions, shares, off_axis, float(gust[0]), ring_radius)


def cep_of_normal(covariance: np.ndarray) -> float:
    """Circular error probable of a two-dimensional normal distribution about its mean.

    In polar co-ordinates about the mean, with the principal standard deviations σ₁, σ₂ and
    q(φ) = cos²φ/σ₁² + sin²φ/σ₂², P(r < c) = (1/(2πσ₁σ₂)) ∫ (1 − exp(−c² q/2))/q dφ, solved for P = 1/2.

    Parameters
    ----------
    covariance : numpy.ndarray
        2 × 2.

    Returns
    -------
    float

    Examples
    --------
    >>> round(cep_of_normal(np.eye(2)), 4)  # sqrt(2 ln 2) for a circular one
    1.1774
    """
    s1, s2 = np.sqrt(np.clip(np.linalg.eigvalsh(covariance), 0.0, None))[::-1]
    if s1 == 0:
        return 0.0
    if s2 < 1e-4 * s1:  # one-dimensional (to 1e-8): the median of |x|, σ₁ Φ⁻¹(3/4)
        return float(s1 * _bisect(lambda x: math.erf(x / math.sqrt(2)) - 0.5, 0.0, 10.0))
    # The integrand is smooth and periodic in φ: the midpoint rule converges geometrically; its peak near
    # φ = π/2 is σ₂/σ₁ wide, hence the number of points.
    n = int(min(1_000_000, max(4096, 64 * s1 / s2)))
    phi = (np.arange(n) + 0.5) * (math.pi / 2 / n)
    q = np.cos(phi) ** 2 / s1**2 + np.sin(phi) ** 2 / s2**2

    def inside(c):
        return float(np.mean(-np.expm1(-c**2 * q / 2) / q)) / (s1 * s2) - 0.5

    return float(_bisect(inside, 0.0, 10 * s1))


def _bisect(f, low: float, high: float) -> float:
    """The root of an increasing ``f`` in [low, high], to the last bits (bisection)."""
    for _ in range(200):
        middle = (low + high) / 2
        if middle in (low, high):
            break
        if f(middle) < 0:
            low = middle
        else:
            high = middle
    return (low + high) / 2


def ellipse(covariance: np.ndarray, probability: float) -> dict:
    """The ellipse holding ``probability`` of a two-dimensional normal distribution.

    Parameters
    ----------
    covariance : numpy.ndarray
        2 × 2, mils².
    probability : float
        0.5 or 0.95, say.

    Returns
    -------
    dict
        ``semi_major_mils``, ``semi_minor_mils``, ``angle_deg`` (of the major axis, from the horizontal
        towards the vertical) and ``chi2`` (−2 ln(1 − p), the squared Mahalanobis radius).

    Examples
    --------
    >>> e = ellipse(np.diag([4.0, 1.0]), 0.5)
    >>> round(e["semi_major_mils"], 4), round(e["angle_deg"], 1)
    (2.3548, 0.0)
    """
    chi2 = -2 * math.log(1 - probability)
    values, vectors = np.linalg.eigh(covariance)
    major = vectors[:, 1]
    angle = math.degrees(math.atan2(major[1], major[0]))
    if angle <= -90 or angle > 90:  # an axis, not a direction: (-90, 90]
        angle = angle - 180 if angle > 90 else angle + 180
    return {"semi_major_mils": math.sqrt(max(values[1], 0) * chi2),
            "semi_minor_mils": math.sqrt(max(values[0], 0) * chi2), "angle_deg": angle, "chi2": chi2}
