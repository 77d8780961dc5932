"""Thrust curves from the files people have: RASP ``.eng`` and RockSim ``.rse``; and the constant thrust.

A :class:`ThrustCurve` is a piecewise-linear thrust T(t) from ignition (t = 0), zero after its last point;
the fuller model (:mod:`rocket_sym.numeric.full`) takes its points as a table of the generated right-hand
side.  Its total impulse and burning time are computed from the points and compared with what the file
itself says:

* RASP ``.eng`` (one header line ``name diameter_mm length_mm delays propellant_kg total_kg maker``, then
  ``time thrust`` pairs; ``;`` starts a comment): the motor class letter of the name (A: 1.25-2.5 N s, each
  letter doubling) must hold the computed total impulse, and the number after it, the average thrust in N,
  is compared with impulse / burning time (a note when they differ by more than 10 %);
* RockSim ``.rse`` (XML): the ``Itot`` (N s) and ``burn-time`` (s) attributes of ``<engine>`` must agree with
  the computed values to 2 % (their printed precision), and ``propWt`` (g) gives the propellant mass.

Bad files are refused with :class:`~rocket_sym.errors.InputError` naming the file and line: no data points,
times not increasing, a negative thrust, a non-numeric value, a header with the wrong number of fields; and
a file of more than :data:`MAX_CURVE_BYTES` bytes or :data:`MAX_CURVE_POINTS` points.  Every point is a
breakpoint of the fuller model's flight (one integrated piece each, no step across a kink), and ``validate``
flies each piece about thirty times: its time grows as the points, measured on this 2-core machine under a
load of 6 (other work running) 3 s for the generic rocket with a 10-point curve, 9 s with 100 points, 33 s
with 500, the limit; the file's size is checked before it is read.

Examples
--------
>>> curve = parse_eng("F48 29 98 4-6-9 0.0295 0.0828 AT\\n0.1 60\\n0.5 55\\n0.9 45\\n1.0 0\\n", "F48.eng")
>>> round(curve.total_impulse, 3), curve.burn_time, curve.propellant_mass
(48.25, 1.0, 0.0295)
"""

from __future__ import annotations

import math
import re
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

from rocket_sym.errors import InputError

__all__ = ["ThrustCurve", "parse_eng", "parse_rse", "load_thrust_curve", "impulse_class", "MAX_CURVE_POINTS",
           "MAX_CURVE_BYTES"]

MAX_CURVE_POINTS = 500
"""Most data points of a thrust curve (RASP's own format allowed 32; measured curves have 20 to a few hundred)."""

MAX_CURVE_BYTES = 100_000
"""Largest thrust curve file (500 points of ``time thrust`` take about 10 kB; comments are allowed)."""

_CLASS_LETTERS = "ABCDEFGHIJKLMNOPQRSTUVWXYZ"


def impulse_class(total_impulse: float) -> str:
    """The motor class letter of a total impulse (A: 1.25 to 2.5 N s, each letter doubling; 1/2A below).

    Parameters
    ----------
    total_impulse : float
        Total impulse, N s.

    Examples
    --------
    >>> impulse_class(48.0), impulse_class(2.5), impulse_class(2.51)
    ('F', 'A', 'B')
    """
    if total_impulse <= 1.25:
        return "1/2A or less"
    index = math.ceil(math.log2(total_impulse / 1.25)) - 1
    return _CLASS_LETTERS[index] if index < len(_CLASS_LETTERS) else "beyond Z"


@dataclass(frozen=True)
class ThrustCurve:
    """A thrust curve: points (t, T) from ignition, linear between them, zero after the last.

    Attributes
    ----------
    name : str
        The motor's designation (``"F50"``: the ``.eng`` header's first field, the ``.rse`` ``code``), or
        ``"constant"``.
    times : tuple of float
        s, increasing, starting at 0.
    thrusts : tuple of float
        N, >= 0.
    propellant_mass : float or None
        kg, from the file's header when it gives one.
    source : str
        The file it came from (or ``"constant"``).
    notes : tuple of str
        What the comparison with the header found that is worth saying (not an error).
    """

    name: str
    times: tuple
    thrusts: tuple
    propellant_mass: float | None = None
    source: str = ""
    notes: tuple = field(default_factory=tuple)

    @classmethod
    def constant(cls, thrust: float, burn_time: float, propellant_mass: float | None = None):
        """A constant thrust ``thrust`` (N) for ``burn_time`` (s), then zero.

        Examples
        --------
        >>> ThrustCurve.constant(100.0, 2.0).total_impulse
        200.0
        """
        if not (math.isfinite(thrust) and thrust >= 0):
            raise InputError(f"constant thrust must be finite and >= 0 N, got {thrust!r}")
        if not (math.isfinite(burn_time) and burn_time > 0):
            raise InputError(f"burn time must be finite and > 0 s, got {burn_time!r}")
        return cls("constant", (0.0, burn_time), (thrust, thrust), propellant_mass, "constant")

    @property
    def total_impulse(self) -> float:
        """∫ T dt, N s (trapezoids: exact for the piecewise-linear curve)."""
        return sum((t1 - t0) * (f0 + f1) / 2 for t0, t1, f0, f1 in
                   zip(self.times, self.times[1:], self.thrusts, self.thrusts[1:]))

    @property
    def burn_time(self) -> float:
        """Time of the last point, s."""
        return self.times[-1]

    @property
    def average_thrust(self) -> float:
        """Total impulse / burning time, N."""
        return self.total_impulse / self.burn_time

    def table(self) -> tuple[tuple, tuple]:
        """``(times, thrusts)`` for :class:`rocket_sym.numeric.full.FullModel`."""
        return tuple(self.times), tuple(self.thrusts)


def _points(rows, where):
    """Validate (line, time, thrust) rows; prepend (0, 0) when the curve starts after ignition."""
    if not rows:
        raise InputError(f"{where}: no thrust data points (expected lines 'time thrust')")
    if len(rows) > MAX_CURVE_POINTS:
        last = rows[-1][0]
        raise InputError(f"{where}: {len(rows)} thrust data points (to {'line ' * isinstance(last, int)}{last}), more than the "
                         f"{MAX_CURVE_POINTS} rocket-sym reads (each point is a piece of the fuller flight, flown "
                         "whole: the time grows with the points); thin the curve")
    times, thrusts = [], []
    previous = None
    for line, t, f in rows:
        if not (math.isfinite(t) and math.isfinite(f)):
            raise InputError(f"{where}, line {line}: time {t!r} or thrust {f!r} is not finite")
        if t < 0:
            raise InputError(f"{where}, line {line}: time {t!r} s is negative (times count from ignition)")
        if f < 0:
            raise InputError(f"{where}, line {line}: thrust {f!r} N is negative (expected >= 0)")
        if previous is not None and t <= previous:
            raise InputError(f"{where}, line {line}: time {t!r} s does not follow {previous!r} s "
                             "(times must increase)")
        previous = t
        times.append(t)
        thrusts.append(f)
    if times[0] > 0:
        times.insert(0, 0.0)
        thrusts.insert(0, 0.0)
    if len(times) < 2:
        raise InputError(f"{where}: a single point at t = 0 is not a thrust curve")
    return tuple(times), tuple(thrusts)


def _number(text, where, line, what):
    try:
        return float(text)
    except ValueError:
        raise InputError(f"{where}, line {line}: {what} {text!r} is not a number") from None


def parse_eng(text: str, source: str = "<eng>") -> ThrustCurve:
    """Read a RASP ``.eng`` thrust curve.

    Parameters
    ----------
    text : str
        The file's text.
    source : str
        Its name, for messages.

    Returns
    -------
    ThrustCurve
        With the header's propellant mass, and notes where the name's class or average thrust disagree
        mildly with the data.

    Raises
    ------
    InputError
        Naming the line: missing or malformed header, non-numeric values, times not increasing, negative
        thrust, no data, a computed impulse outside the class the name gives.
    """
    header = None
    rows = []
    for number, raw in enumerate(text.splitlines(), start=1):
        line = raw.split(";", 1)[0].strip()
        if not line:
            continue
        parts = line.split()
        if header is None:
            if len(parts) != 7:
                raise InputError(f"{source}, line {number}: the header needs 7 fields (name diameter length "
                                 f"delays propellant_mass total_mass manufacturer), found {len(parts)}")
            header = (number, parts)
            continue
        if len(parts) != 2:
            raise InputError(f"{source}, line {number}: expected 'time thrust', found {line!r}")
        rows.append((number, _number(parts[0], source, number, "time"), _number(parts[1], source, number, "thrust")))
    if header is None:
        raise InputError(f"{source}: empty thrust curve (no header, no data)")
    line, parts = header
    propellant = _number(parts[4], source, line, "propellant mass")
    total = _number(parts[5], source, line, "total mass")
    if not 0 <= propellant <= total:
        raise InputError(f"{source}, line {line}: propellant mass {propellant} kg must be between 0 and the "
                         f"total mass {total} kg")
    times, thrusts = _points(rows, source)
    curve = ThrustCurve(parts[0], times, thrusts, propellant or None, source)
    return _check_designation(curve, line)


def _check_designation(curve: ThrustCurve, line: int) -> ThrustCurve:
    match = re.match(r"^(?:[^A-Za-z]*?)([A-Za-z])(\d+(?:\.\d+)?)", curve.name)
    if not match:
        return ThrustCurve(curve.name, curve.times, curve.thrusts, curve.propellant_mass, curve.source,
                           (f"the name {curve.name!r} has no class letter and average thrust: not checked",))
    letter, average = match.group(1).upper(), float(match.group(2))
    computed = impulse_class(curve.total_impulse)
    if computed != letter:
        raise InputError(f"{curve.source}, line {line}: the name {curve.name!r} says class {letter}, but the "
                         f"data give a total impulse of {curve.total_impulse:.4g} N s (class {computed})")
    notes = []
    if abs(curve.average_thrust / average - 1) > 0.10:
        notes.append(f"average thrust {curve.average_thrust:.4g} N (impulse / burn time) against {average:g} N "
                     f"in the name {curve.name!r}")
    return ThrustCurve(curve.name, curve.times, curve.thrusts, curve.propellant_mass, curve.source, tuple(notes))


def parse_rse(text: str, source: str = "<rse>") -> ThrustCurve:
    """Read a RockSim ``.rse`` (XML) thrust curve; ``Itot`` and ``burn-time`` are checked to 2 %.

    Parameters
    ----------
    text : str
        The file's XML: an ``<engine>`` element with its ``<eng-data t= f=>`` points, alone or nested.
    source : str
        Its name, for messages.

    Returns
    -------
    ThrustCurve
        Named by the engine's ``code``, with ``propWt`` (grams) as the propellant mass in kg when given.

    Raises
    ------
    InputError
        Not XML, no ``<engine>``, bad points, or an ``Itot``/``burn-time`` that the data contradict.
    """
    try:
        root = ET.fromstring(text)
    except ET.ParseError as err:
        raise InputError(f"{source}, line {err.position[0]}: not valid XML ({err})") from None
    engine = root if root.tag == "engine" else root.find(".//engine")
    if engine is None:
        raise InputError(f"{source}: no <engine> element")
    rows = []
    for index, point in enumerate(engine.iter("eng-data"), start=1):
        where = f"{source}, data point {index}"
        rows.append((index, _number(point.get("t", ""), where, index, "t"),
                     _number(point.get("f", ""), where, index, "f")))
    times, thrusts = _points([(f"point {i}", t, f) for i, t, f in rows], source) if rows else _points([], source)
    propellant = engine.get("propWt")
    curve = ThrustCurve(engine.get("code", "rse"), times, thrusts,
                        _number(propellant, source, "<engine>", "propWt") / 1000 if propellant else None, source)
    for attribute, value, unit in (("Itot", curve.total_impulse, "N s"), ("burn-time", curve.burn_time, "s")):
        stated = engine.get(attribute)
        if stated is None:
            continue
        stated = _number(stated, source, "<engine>", attribute)
        if stated > 0 and abs(value / stated - 1) > 0.02:
            raise InputError(f"{source}, <engine>: {attribute} = {stated:g} {unit}, but the data give {value:.4g} "
                             f"{unit} (more than 2 % apart)")
    return curve


def load_thrust_curve(path) -> ThrustCurve:
    """Read ``.eng`` or ``.rse`` by the file's extension.

    Parameters
    ----------
    path : str or path-like
        A RASP ``.eng`` or RockSim ``.rse`` file (the extension in any case).

    Returns
    -------
    ThrustCurve
        As :func:`parse_eng` or :func:`parse_rse` reads it, with the file's name as ``source``.

    Raises
    ------
    InputError
        Unreadable file (or not a regular file, or more than :data:`MAX_CURVE_BYTES`), unknown extension, or
        a bad curve (see :func:`parse_eng`, :func:`parse_rse`).
    """
    from rocket_sym.numeric.input_limits import read_rocket_text

    path = Path(path)
    text = read_rocket_text(path, "thrust curve", MAX_CURVE_BYTES,
                            f" (a curve may have {MAX_CURVE_POINTS} points: each is a piece of the fuller flight)")
    suffix = path.suffix.lower()
    if suffix == ".eng":
        return parse_eng(text, path.name)
    if suffix == ".rse":
        return parse_rse(text, path.name)
    raise InputError(f"thrust curve {str(path)!r}: unknown format {suffix!r} (expected .eng or .rse)")
