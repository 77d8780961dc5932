"""A rolling rocket's off-axis-thrust error and roll-yaw resonance, computed by the two-plane model.

:func:`rolled_error` replaces the heuristic R_Ω = Ω t_r (``roll_reduction``, kept beside for comparison)
by :func:`rocket_sym.rolling_drift` at the rocket's ω̂ = Ω k^(−1/4): the rolled error, how much the roll
phase moves it (it turns it; its size is the same for every phase: the model is axially symmetric), its
large-ω̂ asymptote, and -- when the rocket file gives a trim angle -- the trim's own rolled drift and the
amplification of its peak angle of attack by roll (roll-yaw resonance: a body-fixed aerodynamic
asymmetry rotating near the yaw frequency).  A warning is due only where that amplification exceeds
:data:`RESONANCE_AMPLIFICATION`.

Rests on the report's assumptions 2-7 (``docs/rolling.md``); assumption 1 (planar yaw) is dropped.

Examples
--------
>>> r = rolled_error(K=0.066, J=0.173, B=0.185, tau1=1.49, omega_hat=17.0)
>>> round(r.mils, 2), r.resonance
(1.86, False)
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from rocket_sym.numeric.records import FieldsToDict
from rocket_sym.numeric.rolling import rolling_drift, rolling_trajectory

__all__ = ["RolledError", "rolled_error", "RESONANCE_AMPLIFICATION", "MILS"]

MILS = 1000.0
"""Mils per radian (the report's mil)."""

RESONANCE_AMPLIFICATION = 2.0
"""Roll multiplying the trim's peak angle of attack by more than this is reported as roll-yaw resonance.
Without roll the trim's own oscillation already reaches about 1.4 times the trim angle; twice that peak is
where the linearised forces' small-angle margin halves."""

_PHASES = np.linspace(0.0, 2 * np.pi, 13)[:-1]
_PEAK_POINTS = 721


@dataclass(frozen=True)
class RolledError(FieldsToDict):
    """What roll at ω̂ does to a rocket's off-axis-thrust error, and to its trim.

    Attributes
    ----------
    omega_hat, inertia_ratio : float
        ω̂ = Ω k^(−1/4) and σ = I_x/I used.
    y_over_x : complex
        (y + iz)/(x − x₁) of the thrust moment B at roll phase 0.
    mils : float
        1000 |y_over_x|, the same for every roll phase (the component in one plane, e.g. the report's,
        is ``mils`` cos(phase + const): between ±``mils``, arcsine-distributed for a random phase).
    phase_size_spread : float
        max/min − 1 of the size over 12 roll phases (rounding: the phase only turns the error).
    asymptote_mils : float or None
        1000 B (y/x)_{θ̇₁=1}/ω̂, the large-ω̂ limit (None without roll).
    trim_angle : float
        δ_t, rad (0: not given).
    trim_mils, trim_mils_unrolled : float or None
        The trim's drift with and without roll, mils.
    trim_peak_alpha, trim_peak_alpha_unrolled : float or None
        The trim's largest |α| along the flight, rad, with and without roll.
    trim_amplification : float or None
        ``trim_peak_alpha / trim_peak_alpha_unrolled``.
    resonance : bool
        ``trim_amplification > RESONANCE_AMPLIFICATION``.
    notes : list of str
    """

    omega_hat: float
    inertia_ratio: float
    y_over_x: complex
    mils: float
    phase_size_spread: float
    asymptote_mils: float | None
    trim_angle: float
    trim_mils: float | None
    trim_mils_unrolled: float | None
    trim_peak_alpha: float | None
    trim_peak_alpha_unrolled: float | None
    trim_amplification: float | None
    resonance: bool
    notes: list = field(default_factory=list)

    def to_dict(self) -> dict:
        """Plain values for JSON (the complex drift as ``[re, im]``)."""
        out = super().to_dict()
        out["y_over_x"] = [self.y_over_x.real, self.y_over_x.imag]
        out["notes"] = list(self.notes)
        return out


def _peak(K, J, tau1, omega_hat, sigma):
    t = rolling_trajectory(K, J, 0.0, tau1, omega_hat, inertia_ratio=sigma, trim=1.0, points=_PEAK_POINTS)
    return float(t.angle_of_attack.max()), abs(t.final)


def rolled_error(K, J, B, tau1, omega_hat, inertia_ratio=0.0, trim_angle=0.0, length=36.0) -> RolledError:
    """The rolled off-axis-thrust error at ω̂ and, with a trim angle, the resonance check.

    Parameters
    ----------
    K, J, B, tau1 : float
        The rocket's parameters.
    omega_hat : float
        ω̂ = Ω k^(−1/4) (Ω times the factor of (25)).
    inertia_ratio : float
        σ = I_x/I (0 when the rocket file gives no axial inertia).
    trim_angle : float
        δ_t, rad (0: no trim given).
    length : float
        x − x₁.

    Returns
    -------
    RolledError
    """
    from rocket_sym.numeric.api import drift_ratio

    d = rolling_drift(K, J, B, tau1, omega_hat, length=length, roll_phase=_PHASES, inertia_ratio=inertia_ratio)
    size = np.abs(d)
    yaw_rate = float(drift_ratio(K, J, 0.0, tau1, thetadot1=1.0, length=length))
    asymptote = MILS * abs(B) * abs(yaw_rate) / omega_hat if omega_hat else None  # no roll: no asymptote
    notes = []
    trim = dict.fromkeys(("trim_mils", "trim_mils_unrolled", "trim_peak_alpha", "trim_peak_alpha_unrolled",
                          "trim_amplification"))
    resonance = False
    if trim_angle:
        peak, drift = _peak(K, J, tau1, omega_hat, inertia_ratio)
        peak0, drift0 = _peak(K, J, tau1, 0.0, inertia_ratio)
        trim = {"trim_mils": MILS * trim_angle * drift, "trim_mils_unrolled": MILS * trim_angle * drift0,
                "trim_peak_alpha": trim_angle * peak, "trim_peak_alpha_unrolled": trim_angle * peak0,
                "trim_amplification": peak / peak0}
        resonance = peak / peak0 > RESONANCE_AMPLIFICATION
    else:
        notes.append("no trim angle given ([rocket] trim_angle): a body-fixed thrust moment alone shows no "
                     "roll-yaw resonance in the linear model; the resonance needs an aerodynamic asymmetry")
    return RolledError(omega_hat=float(omega_hat), inertia_ratio=float(inertia_ratio), y_over_x=complex(d[0]),
                       mils=MILS * float(size[0]),
                       phase_size_spread=float(size.max() / size.min() - 1) if size.min() > 0 else 0.0,
                       asymptote_mils=asymptote, trim_angle=float(trim_angle), resonance=resonance, notes=notes,
                       **trim)
