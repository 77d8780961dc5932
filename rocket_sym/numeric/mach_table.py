"""``[full_model.mach_table]``: C_Nα, C_Mα and C_D of the Mach number, read and checked.

The table has a column ``mach`` (Mach numbers V/a, strictly increasing, at least two) and one or more of
``CN_alpha``, ``CM_alpha`` (per radian, as in ``[rocket]``: bare numbers or strings with a unit such as
``"0.14/deg"``) and ``drag_coefficient``, each with one value per Mach number.  Every value is checked like
the scalar field of the same name (unit, sign, finite); a problem names the column and the index.

Examples
--------
>>> t = read_mach_table({"mach": [0.5, 1.0], "CN_alpha": [8.0, "0.15/deg"]})
>>> t.mach, round(t.columns["CN_alpha"][1], 3)
((0.5, 1.0), 8.594)
"""

from __future__ import annotations

from dataclasses import dataclass

from rocket_sym.errors import InputError
from rocket_sym.notation import FULL_MODEL_FIELDS, ROCKET_FIELDS, Field

__all__ = ["MachTable", "read_mach_table", "COLUMNS", "WHERE"]

WHERE = "full_model.mach_table"
"""The table's name in messages."""

_MACH = Field("mach", "Ma", "Ma", "", "", "a Mach number (a bare number)", "0.8", True, "nonnegative", "")
COLUMNS = {"CN_alpha": next(f for f in ROCKET_FIELDS if f.key == "CN_alpha"),
           "CM_alpha": next(f for f in ROCKET_FIELDS if f.key == "CM_alpha"),
           "drag_coefficient": next(f for f in FULL_MODEL_FIELDS if f.key == "drag_coefficient")}
"""The coefficient columns and the scalar field each is checked like."""

MODEL_NAMES = {"CN_alpha": "C_N_alpha", "CM_alpha": "C_M_alpha", "drag_coefficient": "C_D"}
"""Column -> the fuller model's coefficient (:class:`rocket_sym.numeric.full.FullModel`)."""


@dataclass(frozen=True)
class MachTable:
    """The checked table: Mach numbers and each given column (SI floats, per radian).

    Attributes
    ----------
    mach : tuple of float
    columns : dict of str to tuple of float
        By column name (``CN_alpha``, ``CM_alpha``, ``drag_coefficient``).
    """

    mach: tuple
    columns: dict

    def value_at(self, column: str, mach: float) -> float:
        """The column interpolated at ``mach`` (held at the end values outside the table)."""
        import numpy as np

        return float(np.interp(mach, self.mach, self.columns[column]))


def _column(raw, key, f: Field):
    from rocket_sym.numeric.rocket import _parse

    where = f"{WHERE}.{key}"
    if not isinstance(raw, list):
        raise InputError(f"{where} = {raw!r} must be a list of values, one per Mach number, e.g. "
                         f"{key} = [{f.example}, {f.example}]")
    return tuple(_parse(f, f"{where}[{i}]", v) for i, v in enumerate(raw))


def read_mach_table(raw, scalar_drag: bool = False) -> MachTable:
    """Check ``[full_model.mach_table]`` and convert it.

    Parameters
    ----------
    raw : dict
        The TOML table as :mod:`tomllib` returns it.
    scalar_drag : bool
        Whether ``full_model.drag_coefficient`` is given too (then a drag column is refused: one source).

    Returns
    -------
    MachTable

    Raises
    ------
    InputError
        Naming the column (and index): not a table, unknown column, no coefficient column, fewer than two
        points, Mach numbers not strictly increasing, lengths that differ, a wrong unit, sign or non-finite
        value.

    Examples
    --------
    >>> read_mach_table({"mach": [0.9, 0.8], "CN_alpha": [8.0, 8.0]})
    Traceback (most recent call last):
    ...
    rocket_sym.errors.InputError: full_model.mach_table.mach must increase strictly: mach[1] = 0.8 follows mach[0] = 0.9
    """
    if not isinstance(raw, dict):
        raise InputError(f"{WHERE} = {raw!r} must be a table [{WHERE}] with the columns mach and "
                         f"{', '.join(COLUMNS)}")
    for key in raw:
        if key != "mach" and key not in COLUMNS:
            raise InputError(f"unknown column {WHERE}.{key}; expected mach and any of {', '.join(COLUMNS)}")
    if "mach" not in raw:
        raise InputError(f"missing column {WHERE}.mach: the Mach numbers of the table, e.g. mach = [0.5, 0.8, 1.0]")
    given = [k for k in COLUMNS if k in raw]
    if not given:
        raise InputError(f"{WHERE} has no coefficient column: give one or more of {', '.join(COLUMNS)}")
    if scalar_drag and "drag_coefficient" in raw:
        raise InputError(f"full_model.drag_coefficient given together with {WHERE}.drag_coefficient: give the "
                         "drag as a constant or as a column of the table, not both")
    mach = _column(raw["mach"], "mach", _MACH)
    if len(mach) < 2:
        raise InputError(f"{WHERE}.mach has {len(mach)} point(s); a table needs at least 2 (for a constant, give "
                         "the scalar field instead)")
    for i in range(1, len(mach)):
        if not mach[i] > mach[i - 1]:
            raise InputError(f"{WHERE}.mach must increase strictly: mach[{i}] = {mach[i]:g} follows "
                             f"mach[{i - 1}] = {mach[i - 1]:g}")
    columns = {}
    for key in given:
        values = _column(raw[key], key, COLUMNS[key])
        if len(values) != len(mach):
            raise InputError(f"{WHERE}.{key} has {len(values)} values; {WHERE}.mach has {len(mach)} (one value "
                             "per Mach number)")
        columns[key] = values
    return MachTable(mach, columns)
