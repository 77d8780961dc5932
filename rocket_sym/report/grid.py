"""The report's 288 trajectories: K, J and tau1 as computed in the report, three disturbance cases.

"The following cases have been computed from equations (21) and (22) ... K = 0, .05, .10, and .20;
J = 0, .10, .18, .25, .35, and .50; tau1 = .5, 1.0, 2.0, and 3.0; initial condition sets (26) and
(27)" (192 cases with B = 0), and the same K, J, tau1 with B = 1 and zero initial values (96 cases);
all "carried to x - x1 = 36".  Each (K, J) pair is one table; Tables 1-4 are J = 0 with K = 0, .05,
.10, .20, Tables 5-8 J = .10, and so on (J outer, K inner).

Examples
--------
>>> cases = report_cases()
>>> len(cases), cases[0]
(288, ReportCase(table=1, K=0.0, J=0.0, tau1=0.5, case='yaw_angle', B=0.0, theta1=1.0, thetadot1=0.0))
>>> table_of(K=0.10, J=0.10)
7
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from rocket_sym.notation import UNIT_CASES

__all__ = ["K_VALUES", "J_VALUES", "TAU1_VALUES", "CASES", "LENGTH", "ReportCase", "report_cases",
           "table_of", "table_parameters", "case_arrays"]

K_VALUES = (0.0, 0.05, 0.10, 0.20)
J_VALUES = (0.0, 0.10, 0.18, 0.25, 0.35, 0.50)
TAU1_VALUES = (0.5, 1.0, 2.0, 3.0)
LENGTH = 36.0
"""x - x1 at the end of every computed trajectory (5.73 yaw wavelengths)."""

CASES = {name: dict(case.inputs) for name, case in UNIT_CASES.items()}
"""The three disturbance cases' inputs, in the order of the tables' columns (:data:`rocket_sym.notation.UNIT_CASES`)."""


@dataclass(frozen=True)
class ReportCase:
    """One of the 288 trajectories.

    Attributes
    ----------
    table : int
        The report's table number, 1 to 24 (:func:`table_of`).
    K, J : float
        The table's K and J, from :data:`K_VALUES` and :data:`J_VALUES`.
    tau1 : float
        The dimensionless launch time τ₁, one of :data:`TAU1_VALUES`.
    case : str
        The disturbance case, a key of :data:`CASES` (the table's column).
    B, theta1, thetadot1 : float
        The case's inputs (:data:`CASES`): off-axis thrust B (19), initial yaw angle θ₁ and dimensionless
        initial yaw rate θ̇₁ (25); one of them is 1, the others 0.
    """

    table: int
    K: float
    J: float
    tau1: float
    case: str
    B: float
    theta1: float
    thetadot1: float


def table_of(K: float, J: float) -> int:
    """Number (1-24) of the table holding ``K`` and ``J``.

    Parameters
    ----------
    K, J : float
        Values from :data:`K_VALUES` and :data:`J_VALUES`.

    Returns
    -------
    int
        ``4 * index(J) + index(K) + 1``.

    Raises
    ------
    ValueError
        If ``K`` or ``J`` is not one of the report's values.

    Examples
    --------
    >>> table_of(0.2, 0.5)
    24
    """
    return 4 * _index(J_VALUES, J, "J") + _index(K_VALUES, K, "K") + 1


def table_parameters(table: int) -> tuple[float, float]:
    """``(K, J)`` of a table number 1-24.

    Parameters
    ----------
    table : int
        The report's table number, 1 to 24.

    Examples
    --------
    >>> table_parameters(13)
    (0.0, 0.25)
    """
    if not 1 <= table <= 24:
        raise ValueError(f"table must be 1..24, got {table}")
    j, k = divmod(table - 1, 4)
    return K_VALUES[k], J_VALUES[j]


def _index(values, value, name):
    for i, v in enumerate(values):
        if abs(v - float(value)) < 1e-12:
            return i
    raise ValueError(f"{name} = {value} is not one of the report's values {values}")


def report_cases() -> list[ReportCase]:
    """The 288 cases, ordered by table, then tau1, then disturbance case.

    Returns
    -------
    list of ReportCase

    Examples
    --------
    >>> sum(c.case == "off_axis_thrust" for c in report_cases())
    96
    """
    out = []
    for table in range(1, 25):
        K, J = table_parameters(table)
        for tau1 in TAU1_VALUES:
            for name, values in CASES.items():
                out.append(ReportCase(table, K, J, tau1, name, **values))
    return out


def case_arrays(cases) -> dict[str, np.ndarray]:
    """Arrays ``K, J, B, tau1, theta1, thetadot1`` of a list of cases, for :func:`drift_ratio`.

    Parameters
    ----------
    cases : sequence of ReportCase
        The cases (e.g. :func:`report_cases`).

    Examples
    --------
    >>> case_arrays(report_cases())["B"].sum()
    np.float64(96.0)
    """
    names = ("K", "J", "B", "tau1", "theta1", "thetadot1")
    return {n: np.array([getattr(c, n) for c in cases]) for n in names}
