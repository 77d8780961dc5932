"""The report's Tables 1-24 as one result object: :func:`tables`.

:func:`tables` computes the 288 trajectories (:func:`rocket_sym.report.tables.compute_tables`) and returns
a :class:`Tables` that shows a one-line summary (``repr``), the tables themselves in Jupyter
(``_repr_markdown_``, as ``rocket-sym tables``) and gives its rows to pandas (:meth:`Tables.records`).

Examples
--------
>>> t = tables()
>>> t  # doctest: +ELLIPSIS
Tables(288 trajectories at x - x1 = 36; 136 printed values compared: ... match, ...)
>>> t.records()[0]["y_over_x"] > 0.5
True
"""

from __future__ import annotations

from dataclasses import dataclass

from rocket_sym.report.grid import LENGTH

__all__ = ["Tables", "tables"]


@dataclass(frozen=True)
class Tables:
    """The 288 values of Tables 1-24 with the printed values beside them.

    Attributes
    ----------
    cells : tuple of TableCell
        Ordered by table, τ₁, case.
    length : float
        ``x - x1`` at which y/(x - x1) is taken.
    """

    cells: tuple
    length: float

    def __len__(self) -> int:
        return len(self.cells)

    def __iter__(self):
        return iter(self.cells)

    def __repr__(self) -> str:
        s = self.summary()
        return (f"Tables({s['computed']} trajectories at x - x1 = {self.length:g}; {s['printed_compared']} "
                f"printed values compared: {s['match']} match, {s['tie']} ties, {s['mismatch']} differ)")

    def summary(self) -> dict:
        """As :func:`rocket_sym.report.tables.summary`."""
        from rocket_sym.report.tables import summary

        return summary(self.cells)

    def records(self) -> list[dict]:
        """One dict per trajectory (``table, K, J, tau1, case, B, theta1, thetadot1, y_over_x, printed,
        agreement``), for ``pandas.DataFrame``."""
        return [{"table": c.table, "K": c.K, "J": c.J, "tau1": c.tau1, "case": c.case, "B": c.B,
                 "theta1": c.theta1, "thetadot1": c.thetadot1, "y_over_x": c.y_over_x, "printed": c.printed,
                 "agreement": c.agreement.status if c.agreement else None} for c in self.cells]

    def render(self, fmt: str = "markdown") -> str:
        """The text of ``rocket-sym tables --format FMT`` (``markdown``, ``csv``, ``json``, ``latex``)."""
        from rocket_sym.report.tables import render

        return render(list(self.cells), fmt, self.length)

    def _repr_markdown_(self) -> str:
        return self.render("markdown")


def tables(length: float = LENGTH) -> Tables:
    """Compute Tables 1-24 of the report (288 trajectories) and compare them with the printed values.

    Parameters
    ----------
    length : float, optional
        Distance flown ``x - x1`` in units of λ/2π (the report's 36); the printed values are compared only
        at 36.

    Returns
    -------
    Tables
    """
    from rocket_sym.report.tables import compute_tables

    return Tables(tuple(compute_tables(length)), float(length))
