"""Limits checked before any work: quantity strings before pint, magnitudes, rocket files, output sizes.

pint parses a quantity string as an expression (exponents, parentheses, numbers of any length) in time
that grows with its size and value: ``"10**10**10 lb"`` never ends, a 100 KB value takes minutes, a
400-digit number or 1000 nested parentheses end in an exception deep inside pint.  So a string is
checked first (:func:`check_quantity_text`): at most :data:`MAX_CHARS` characters, :data:`MAX_DEPTH`
levels of parentheses, :data:`MAX_DIGITS` digits in one number, and every power a plain number of at
most :data:`MAX_EXPONENT` in size, not itself raised to a power.  A converted value must lie within
:data:`MAGNITUDE` (SI) or be zero, so that the parameter formulas, which take products and powers of
the inputs, stay far from overflow and underflow (:func:`check_magnitude`).  A rocket file must be a
regular file of at most :data:`MAX_FILE_BYTES` (a FIFO or a device is refused before it is opened for
reading, so nothing blocks).  ``trajectory`` gives at most :data:`MAX_POINTS` points.  The propellant burnt
by burnout may be at most :data:`MAX_PROPELLANT_FRACTION` of the launch mass (:func:`check_propellant`).

Examples
--------
>>> check_quantity_text("rocket.thrust", "1300 lbf")
>>> check_quantity_text("rocket.mass", "10**10**10 lb")
Traceback (most recent call last):
...
rocket_sym.errors.InputError: rocket.mass = '10**10**10 lb' is not a quantity rocket-sym accepts: a power \
raised to a power; write the value as a plain number with its unit, e.g. "1e10 lb"
"""

from __future__ import annotations

import os
import re
import stat
import unicodedata
from pathlib import Path

from rocket_sym.errors import InputError

__all__ = ["MAX_CHARS", "MAX_DEPTH", "MAX_DIGITS", "MAX_EXPONENT", "MAGNITUDE", "MAX_FILE_BYTES",
           "MAX_POINTS", "MAX_PROPELLANT_FRACTION", "MAX_ANGLE_OF_ATTACK", "SOFT_ANGLE_OF_ATTACK", "check_quantity_text", "check_magnitude", "check_limit",
           "check_relations", "check_propellant", "read_rocket_text", "echoed", "plain_text", "MAX_NAME_CHARS"]

MAX_CHARS = 100
"""Longest quantity string ("0.75 slug*ft**2" has 15 characters)."""

MAX_NAME_CHARS = 200
"""Longest ``rocket.name`` (it heads every output, and stands in CSV ``#`` lines)."""

MAX_DEPTH = 4
"""Deepest nesting of parentheses in a quantity string."""

MAX_DIGITS = 30
"""Most digits in one number of a quantity string."""

MAX_EXPONENT = 12
"""Largest power in a quantity string (``ft**2``, ``s**-4``; ``10**12`` is allowed as a number)."""

MAGNITUDE = (1e-100, 1e100)
"""Smallest and largest absolute SI value of an input (zero is allowed where the field allows it)."""

MAX_FILE_BYTES = 1_000_000
"""Largest rocket description file."""

MAX_POINTS = 100_000
"""Most points of one ``trajectory`` (each point holds six floats; the integration adds a state per point)."""

MAX_PROPELLANT_FRACTION = 0.9
"""Largest fraction of the launch mass the propellant burnt by burnout may be (the burnout mass at least a
tenth of it).  The example rockets (``examples/``) burn 0.3 to 0.42 of their mass, a whole solid motor alone
about 0.9; as
the burnout mass M_b goes to 0 the speed gained, (T/μ) ln(M/M_b), the inertia I M_b/M and the fuller model's
bound of the yaw frequency (all the impulse on the burnout mass, the step rule's) run away without limit."""

MAX_ANGLE_OF_ATTACK = 1.0
"""rad: the hard limit of the largest angle of attack a rocket's disturbances cause along the flight
(``assess`` refuses the rocket beyond it, naming the fields; it warns from 0.1 rad, the soft limit of
assumption 3): at 1 rad sin α departs from α by 16 %, and no model here holds."""

SOFT_ANGLE_OF_ATTACK = 0.1
"""rad: from here ``assess`` warns, with the number, that the small-angle linearisation is at risk."""

_POWER = re.compile(r"(\*\*|\^)\s*(\(\s*)?([-+]?\s*)(\d+(\.\d*)?|\.\d+)?")
_DIGITS = re.compile(r"\d+")


def echoed(text: str, width: int = 40) -> str:
    """``text`` as an error message shows it: whole up to ``width`` characters, else cut with ``...``.

    Parameters
    ----------
    text : str
        What the user wrote (a value, a field name), of any length.
    width : int
        Most characters shown.

    Returns
    -------
    str

    Examples
    --------
    >>> echoed("18.5 lb"), echoed("x" * 10_000, 8)
    ('18.5 lb', 'xxxxx...')
    """
    return text if len(text) <= width else f"{text[:max(width - 3, 1)]}..."


def plain_text(text: str) -> bool:
    """True for text that prints as one line: not blank, no control or format character (Unicode C*), no line
    or paragraph separator (Zl, Zp).

    Parameters
    ----------
    text : str
        What the user wrote (``rocket.name``); any script, any Unicode space or punctuation.

    Returns
    -------
    bool
        False also for the empty string and for text of spaces only.

    Examples
    --------
    >>> plain_text("Mk 4\u00a0Mod 0 — 2.75-inch"), plain_text("a\\tb"), plain_text("   "), plain_text("a\u202eb")
    (True, False, False, False)
    >>> plain_text("Mk 4\\u2028Mod 0")  # a line separator
    False
    """
    return bool(text.strip()) and not any(unicodedata.category(c)[0] == "C" or unicodedata.category(c) in ("Zl", "Zp")
                                          for c in text)


def _fail(where: str, raw: str, why: str) -> InputError:
    return InputError(f"{where} = {echoed(raw)!r} is not a quantity rocket-sym accepts: {why}")


def check_quantity_text(where: str, raw: str) -> None:
    """Refuse a quantity string that pint could take too long on, before pint sees it.

    Parameters
    ----------
    where : str
        The field (``"rocket.mass"``), for the message.
    raw : str
        The string as written.

    Raises
    ------
    InputError
        Naming the field and the limit: more than :data:`MAX_CHARS` characters, control characters,
        parentheses nested deeper than :data:`MAX_DEPTH`, a number of more than :data:`MAX_DIGITS` digits,
        or a power that is not a plain number, is larger than :data:`MAX_EXPONENT` or is raised again.

    Examples
    --------
    >>> check_quantity_text("rocket.transverse_inertia", "0.75 slug*ft**2")
    >>> check_quantity_text("rocket.mass", "1" * 400 + " kg")
    Traceback (most recent call last):
    ...
    rocket_sym.errors.InputError: rocket.mass = '1111111111111111111111111111111111111...' is not a quantity \
rocket-sym accepts: 403 characters, more than the 100 a quantity may have
    """
    if len(raw) > MAX_CHARS:
        raise _fail(where, raw, f"{len(raw)} characters, more than the {MAX_CHARS} a quantity may have")
    if any(not (c.isprintable() or c == " ") for c in raw):
        raise _fail(where, raw, "contains control characters")
    depth = deepest = 0
    for c in raw:
        depth += (c == "(") - (c == ")")
        deepest = max(deepest, depth)
    if deepest > MAX_DEPTH:
        raise _fail(where, raw, f"{deepest} nested parentheses, more than {MAX_DEPTH}")
    longest = max((len(d) for d in _DIGITS.findall(raw)), default=0)
    if longest > MAX_DIGITS:
        raise _fail(where, raw, f"a number of {longest} digits, more than {MAX_DIGITS}")
    for match in _POWER.finditer(raw):
        number = match.group(4)
        if number is None:
            raise _fail(where, raw, "a power must be a plain number (e.g. ft**2, s**-1)")
        if abs(float(number)) > MAX_EXPONENT:
            raise _fail(where, raw, f"the power {number} is larger than {MAX_EXPONENT}")
        rest = raw[match.end():].lstrip(" )")
        if rest.startswith(("**", "^")):
            raise _fail(where, raw, 'a power raised to a power; write the value as a plain number with its '
                                    'unit, e.g. "1e10 lb"')


def check_magnitude(where: str, raw, value: float, unit: str) -> None:
    """Refuse a converted value outside :data:`MAGNITUDE` (zero is let through to the sign check).

    Parameters
    ----------
    where : str
        The field.
    raw : object
        As written, for the message.
    value : float
        In SI.
    unit : str
        The SI unit, for the message.

    Raises
    ------
    InputError

    Examples
    --------
    >>> check_magnitude("rocket.mass", "1e-300 kg", 1e-300, "kg")
    Traceback (most recent call last):
    ...
    rocket_sym.errors.InputError: rocket.mass = '1e-300 kg' is 1e-300 kg: outside 1e-100 to 1e+100 kg \
in size, the range rocket-sym computes with
    """
    low, high = MAGNITUDE
    if value != 0 and not low <= abs(value) <= high:
        raise InputError(f"{where} = {raw!r} is {value:.6g} {unit or ''}".rstrip() + f": outside {low:g} to "
                         f"{high:g} {unit + ' ' if unit else ''}in size, the range rocket-sym computes with")


def check_limit(where: str, raw, value: float, field) -> None:
    """Refuse a value beyond its field's hard limit (:attr:`rocket_sym.notation.Field.limit`).

    Parameters
    ----------
    where : str
        The field (``"rocket.thrust_offset"``).
    raw : object
        As written, for the message.
    value : float
        In SI.
    field : rocket_sym.notation.Field
        Its entry of the bounds table.

    Raises
    ------
    InputError
        Naming the field, the value, the limit and why.

    Examples
    --------
    >>> from rocket_sym.notation import ROCKET_FIELDS
    >>> offset = next(f for f in ROCKET_FIELDS if f.key == "thrust_offset")
    >>> check_limit("rocket.thrust_offset", 0.5, 0.5, offset)  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    rocket_sym.errors.InputError: rocket.thrust_offset = 0.5 is beyond the hard limit: expected |ε| <= 0.2 (ε is ...
    """
    if field.limit is not None and abs(value) > field.limit:
        unit = f" {field.si_unit}" if field.si_unit else ""
        shown = "" if isinstance(raw, (int, float)) else f" ({value:.6g}{unit})"
        raise InputError(f"{where} = {raw!r}{shown} is beyond the hard limit: expected |{field.symbol}| <= "
                         f"{field.limit:.6g}{unit} ({field.why_limit})")


def check_relations(values: dict, given: dict) -> None:
    """Refuse fields beyond their hard limits relative to other fields (:data:`rocket_sym.notation.FIELD_RELATIONS`).

    Parameters
    ----------
    values : dict
        ``{"rocket.length": 1.28, ...}``, SI.
    given : dict
        ``{"rocket.length": "4.2 ft", ...}``: as written, for the message.

    Raises
    ------
    InputError
        Naming both fields.

    Examples
    --------
    >>> check_relations({"rocket.length": 1.0, "rocket.nozzle_exit_distance": 2.0},
    ...                 {"rocket.length": "1 m", "rocket.nozzle_exit_distance": "2 m"})
    Traceback (most recent call last):
    ...
    rocket_sym.errors.InputError: rocket.nozzle_exit_distance = '2 m' is more than rocket.length = '1 m' (expected <= 1 × rocket.length: the nozzle exit lies within the rocket)
    """
    from rocket_sym.notation import FIELD_RELATIONS

    for name, other, factor, why in FIELD_RELATIONS:
        if name in values and other in values and values[name] > factor * values[other]:
            times = "" if factor == 1 else f"{factor:g} × "
            raise InputError(f"{name} = {given.get(name, values[name])!r} is more than {times}{other} = "
                             f"{given.get(other, values[other])!r} (expected <= {factor:g} × {other}: {why})")


def check_propellant(where: str, raw, propellant: float, mass: float, mass_raw) -> None:
    """Refuse a propellant mass burnt by burnout beyond :data:`MAX_PROPELLANT_FRACTION` of the launch mass.

    Parameters
    ----------
    where : str
        Where the propellant mass comes from (``"rocket.propellant_mass"``, ``"rocket.mass_flow_rate ×
        rocket.burn_time"``, a thrust curve's header).
    raw : object
        As written (or computed), for the message.
    propellant, mass : float
        The propellant burnt and the launch mass ``rocket.mass``, kg.
    mass_raw : object
        ``rocket.mass`` as written.

    Raises
    ------
    InputError
        Naming both, the fraction and the accepted range.

    Examples
    --------
    >>> check_propellant("rocket.propellant_mass", "7.7 lb", 3.49, 8.39, "18.5 lb")
    >>> check_propellant("rocket.mass_flow_rate × rocket.burn_time", "13 lb/s × 1.4 s", 8.255, 8.391, "18.5 lb")
    Traceback (most recent call last):
    ...
    rocket_sym.errors.InputError: rocket.mass_flow_rate × rocket.burn_time = '13 lb/s × 1.4 s' burns 8.255 kg \
by burnout, 0.984 of rocket.mass = '18.5 lb' (8.391 kg): expected a fraction < 0.9 (a burnout mass at least a \
tenth of the launch mass: as it goes to 0 the speed gained (T/μ) ln(M/M_b) and the yaw frequency grow without \
bound; the example rockets burn 0.3 to 0.42, a whole solid motor alone about 0.9)
    """
    fraction = propellant / mass
    if not fraction < MAX_PROPELLANT_FRACTION:
        raise InputError(f"{where} = {raw!r} burns {propellant:.4g} kg by burnout, {fraction:.3g} of rocket.mass = "
                         f"{mass_raw!r} ({mass:.4g} kg): expected a fraction < {MAX_PROPELLANT_FRACTION:g} (a burnout "
                         "mass at least a tenth of the launch mass: as it goes to 0 the speed gained (T/μ) ln(M/M_b) "
                         "and the yaw frequency grow without bound; the example rockets burn 0.3 to 0.42, a whole "
                         "solid motor alone about 0.9)")


def read_rocket_text(path, what: str = "rocket file", limit: int = MAX_FILE_BYTES, why: str = "") -> str:
    """The text of a rocket file, refusing anything but a regular file of reasonable size.

    Parameters
    ----------
    path : path-like
        The rocket file named on the command line or to :func:`~rocket_sym.numeric.rocket.load_rocket`.
    what : str
        What the file is, for the messages (``"thrust curve"``).
    limit : int
        Most bytes it may have.
    why : str
        Added to the message of a file too large.

    Returns
    -------
    str
        Its text, decoded as UTF-8, at most ``limit`` bytes.

    Raises
    ------
    InputError
        Missing, unreadable, a FIFO, a device or a directory, too large, or not UTF-8.

    Examples
    --------
    >>> read_rocket_text("/dev/null")
    Traceback (most recent call last):
    ...
    rocket_sym.errors.InputError: rocket file '/dev/null' is a character device, not a regular file
    """
    path = Path(path)
    shown = echoed(str(path), 300)  # a real path whole; a 10 kB one cut
    try:
        st = os.stat(path)
    except (OSError, ValueError) as err:  # ValueError: a NUL character in the name
        raise InputError(f"cannot read {what} {shown!r}: {getattr(err, 'strerror', None) or err}") from None
    if not stat.S_ISREG(st.st_mode):
        kind = ("a FIFO" if stat.S_ISFIFO(st.st_mode) else "a character device" if stat.S_ISCHR(st.st_mode)
                else "a block device" if stat.S_ISBLK(st.st_mode) else "a directory"
                if stat.S_ISDIR(st.st_mode) else "a socket" if stat.S_ISSOCK(st.st_mode) else "special")
        raise InputError(f"{what} {shown!r} is {kind}, not a regular file")
    if st.st_size > limit:
        raise InputError(f"{what} {shown!r} has {st.st_size} bytes, more than {limit}{why}")
    try:
        # O_NONBLOCK: had the path been swapped for a FIFO since the stat, the open does not wait.
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0))
        with os.fdopen(fd, "rb") as handle:
            if not stat.S_ISREG(os.fstat(handle.fileno()).st_mode):
                raise InputError(f"{what} {shown!r} is not a regular file")
            data = handle.read(limit + 1)
    except OSError as err:
        raise InputError(f"cannot read {what} {shown!r}: {err.strerror}") from None
    if len(data) > limit:
        raise InputError(f"{what} {shown!r} has more than {limit} bytes{why}")
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError:
        raise InputError(f"{what} {shown!r} is not UTF-8 text") from None

