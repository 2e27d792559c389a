"""Unit parsing at the edge of the package.

Vehicle files write every quantity with its unit ("215 mm", "1607 rpm",
"101 degC").  This module turns such text into a plain float in SI, once, so
that nothing inside the model handles units.  One shared pint registry is used
throughout.

Conventions: temperatures become kelvin (absolute, so "101 degC" is 374.15 K),
angular speeds become rad/s (pint's revolution is 2 pi rad, so 1 rpm is
2 pi / 60 rad/s), percent becomes a fraction (12 % is 0.12) and a slope
written as an angle becomes its tangent (12 deg is 0.2126).

A unit text is read by a small grammar of its own (:func:`check_unit_text`)
before pint sees it: unit names, ``*``, ``/``, spaces, parentheses and
one-digit integer exponents.  pint's own parser evaluates any arithmetic it
is given (``mm**9**9**9`` would run for ever), so it only ever gets text
this grammar accepts.
"""
from __future__ import annotations

import functools
import math
import re
import reprlib

import numpy as np
import pint

#: The package's one unit registry.
ureg = pint.UnitRegistry()

#: Plain-language names of the SI units the package expects, for error messages.
DIMENSION_NAMES = {
    "": "a plain number",
    "m": "a length",
    "m^2": "an area",
    "kg": "a mass",
    "kg*m^2": "a moment of inertia",
    "s": "a time",
    "rad/s": "an angular speed",
    "m/s^2": "an acceleration",
    "N": "a force",
    "N*m": "a torque",
    "N*m*s/rad": "a rotational damping coefficient",
    "Pa": "a pressure or elastic modulus",
    "K": "a temperature",
    "1/K": "a coefficient per kelvin",
    "J/(kg*K)": "a specific heat capacity",
    "W/K": "a thermal conductance",
    "m/s": "a speed",
    "1/s": "a rate per unit of time",
    "1/m": "a rate per unit of distance",
    "m^3/J": "a volume per unit of energy (a specific wear rate)",
}

#: Longest quotation of a value in a message, in characters.
SHOWN_LIMIT = 120

_SHORT = reprlib.Repr()
_SHORT.maxstring = _SHORT.maxother = _SHORT.maxlong = SHOWN_LIMIT
_SHORT.maxlist = _SHORT.maxtuple = _SHORT.maxdict = _SHORT.maxset = 6
_SHORT.maxlevel = 2


def shown(value):
    """``repr`` of a value as quoted in messages, at most about :data:`SHOWN_LIMIT` characters.

    Built with :mod:`reprlib`, so a huge value (a long string, a table of a
    million points) is never turned into text in full.
    """
    text = _SHORT.repr(value)
    return text if len(text) <= SHOWN_LIMIT else text[:SHOWN_LIMIT - 3] + "..."


#: Longest "value unit" text worth parsing; anything longer is not a quantity.
_LONGEST_VALUE = 200

#: Most factors (unit names and numbers) and deepest parentheses in one unit text.
MAX_UNIT_FACTORS, MAX_UNIT_NESTING = 12, 3

_UNIT_TOKEN = re.compile(r"""
    (?P<space>\s+)
  | (?P<name>°[^\W\d_]*|[^\W\d_]+(?:_[^\W\d_]+)*)  # mm, degC, µm, °C, °, degree_Celsius
  | (?P<one>1(?![\d.eE]))                     # the 1 of 1/s
  | (?P<power>(?:\*\*|\^)\s*(?:[-+]?[0-9](?![0-9.])|\(\s*[-+]?[0-9]\s*\)))  # ^2, **-1, ^(-2)
  | (?P<bad_power>\*\*|\^)                     # any other exponent: 9**9, (2**2), -99
  | (?P<operator>[*/])
  | (?P<open>\()
  | (?P<close>\))
""", re.VERBOSE)


def check_unit_text(text):
    """Raise ValueError (saying why) unless ``text`` is a unit this package lets pint evaluate.

    Grammar: factors (a unit name, or ``1`` as in ``1/s``) joined by ``*``,
    ``/`` or spaces, grouped by at most :data:`MAX_UNIT_NESTING` levels of
    parentheses, each factor or group raised at most once (``^`` or ``**``)
    to an integer of one digit (so at most 9 either way); at most :data:`MAX_UNIT_FACTORS` factors.
    ``%`` is a unit only on its own.  Nothing else (numbers, repeated
    exponents, other symbols) reaches pint, whose parser would evaluate them.
    """
    if text.strip() in ("", "%"):  # no unit, or percent
        return
    if "%" in text:
        raise ValueError("'%' is a unit only on its own (12 %)")
    position, depth, factors, previous = 0, 0, 0, "operator"  # previous: what the last token ends
    while position < len(text):
        match = _UNIT_TOKEN.match(text, position)
        if match is None:
            raise ValueError(f"{text[position]!r} at character {position + 1} is not part of a unit")
        kind, position = match.lastgroup, match.end()
        if kind == "space":
            continue
        if kind in ("name", "one", "open"):
            factors += 1
            if factors > MAX_UNIT_FACTORS:
                raise ValueError(f"more than {MAX_UNIT_FACTORS} factors")
            if kind == "open":
                depth += 1
                if depth > MAX_UNIT_NESTING:
                    raise ValueError(f"parentheses nested more than {MAX_UNIT_NESTING} deep")
            previous = "operator" if kind == "open" else "factor"
        elif kind == "close":
            if depth == 0 or previous == "operator":
                raise ValueError("unbalanced parentheses")
            depth, previous = depth - 1, "factor"
        elif kind in ("power", "bad_power"):
            if kind == "bad_power" or previous != "factor":
                raise ValueError("an exponent is one digit, given once after a unit (m^2, s^-1, (kg*m)^2)")
            previous = "power"
        elif previous == "operator":  # * or / after another operator or at the start
            raise ValueError(f"{match.group()!r} at character {position} has no unit before it")
        else:
            previous = "operator"
    if depth or previous == "operator":
        raise ValueError("the unit is incomplete")


#: Typographic spellings of a unit, as a word processor writes them (kg·m², s⁻¹), and their plain text.
_SUPERSCRIPT_DIGITS = dict(zip("⁰¹²³⁴⁵⁶⁷⁸⁹", "0123456789"))
_SUPERSCRIPT_POWER = re.compile("(⁻?)([⁰¹²³⁴⁵⁶⁷⁸⁹]+)")
_MULTIPLICATION = re.compile("[·⋅×]")


def plain_unit_text(text: str) -> str:
    """``text`` with a typographic unit's middle dot or times sign as ``*`` and its superscript exponents
    as ``^`` powers: ``kg·m²`` -> ``kg*m^2``, ``s⁻¹`` -> ``s^-1``."""
    text = _MULTIPLICATION.sub("*", text)
    return _SUPERSCRIPT_POWER.sub(lambda m: "^" + "-" * len(m.group(1))
                                  + "".join(_SUPERSCRIPT_DIGITS[c] for c in m.group(2)), text)


_NUMBER = re.compile(r"\s*([+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)(?![\d.])\s*(.*?)\s*$")


class QuantityError(ValueError):
    """A value that cannot be read as the expected quantity.

    Attributes
    ----------
    path : str
        Dotted location of the value in its file, e.g. ``"clutch.outer_radius"``.
    value : object
        The value as written.
    expected : str
        What was expected, e.g. ``"a length (e.g. '215 mm')"``.
    reason : str
        Why it was rejected: wrong dimension, missing unit, not a number, unknown unit.
    """

    def __init__(self, path, value, expected, reason):
        self.path = path
        self.value = value
        self.expected = expected
        self.reason = reason
        super().__init__(f"{path}: got {shown(value)}, expected {expected}: {reason}")


def describe_unit(expected_unit, example=None):
    """Plain-language description of an expected SI unit, with an example value.

    Parameters
    ----------
    expected_unit : str
        SI unit as written in :data:`DIMENSION_NAMES` ("m", "rad/s", "" ...).
    example : str, optional
        A value as a user would write it ("215 mm"); defaults to ``1 <unit>``.

    Returns
    -------
    str
        e.g. ``"a length (e.g. '215 mm')"``.
    """
    name = DIMENSION_NAMES.get(expected_unit, f"a quantity in {expected_unit}")
    if example is None:
        example = f"1 {expected_unit}" if expected_unit else "1"
    return f"{name} (e.g. {example!r})"


def _finite_array(magnitude, path, value, expected):
    """The magnitude(s) as floats, refusing what no float holds (e.g. a 401-digit integer)."""
    try:
        array = np.asarray(magnitude, dtype=float)
    except (OverflowError, TypeError, ValueError):
        raise QuantityError(path, value, expected, "not a finite number") from None
    if not np.all(np.isfinite(array)):
        raise QuantityError(path, value, expected, "not a finite number")
    return array


# A vehicle file names a dozen units thousands of times over (a fleet loads its files once a truck), and
# pint's parser takes far longer than the conversion: each unit text is parsed, and its root units and
# dimension found, once.


@functools.lru_cache(maxsize=512)
def _parsed_unit(unit_text):
    """The pint unit of a unit text that :func:`check_unit_text` accepts ("" for none); pint's error if it
    names no unit."""
    return ureg.parse_units(unit_text) if unit_text else ureg.dimensionless


@functools.lru_cache(maxsize=512)
def _angle_exponent(unit):
    """Exponent of the radian in a unit reduced to pint's root units."""
    return dict(ureg.Quantity(1.0, unit).to_root_units().unit_items()).get("radian", 0)


@functools.lru_cache(maxsize=512)
def _dimensionality(unit):
    """The physical dimension of a pint unit."""
    return ureg.Quantity(1.0, unit).dimensionality


def _slope_from_angle(quantity, path, value, expected):
    """A slope (rise over run) written as an angle: its tangent, for angles from -90 to 90 deg exclusive."""
    radians = np.asarray(quantity.to("radian").magnitude, dtype=float)
    if not np.all(np.abs(radians) < np.pi / 2):
        raise QuantityError(path, value, expected, "an angle of a slope lies between -90 and 90 deg")
    return np.tan(radians)


def convert(magnitude, unit_text, expected_unit, path, value=None, example=None, slope=False):
    """Convert a magnitude (scalar or array) written in ``unit_text`` to ``expected_unit``.

    Parameters
    ----------
    magnitude : float or array_like
        The number(s) as written.
    unit_text : str
        The unit they are written in ("mm", "rpm", "degC", "%", "" for none).
    expected_unit : str
        The SI unit to return ("m", "rad/s", "K", "" for a plain number).
    path : str
        Dotted location, for the error message.
    value : object, optional
        The value as written, for the error message; defaults to the magnitude and unit.
    example : str, optional
        An example value for the error message.
    slope : bool, default False
        The value is a slope (rise over run, a plain number): an angle
        (``12 deg``) is read as its tangent.  Without it an angle where none
        is expected (``51.9 t*rad``, a friction coefficient of ``17 deg``)
        is refused, as pint would drop the radian.

    Returns
    -------
    float or numpy.ndarray
        The magnitude in ``expected_unit``.

    Raises
    ------
    QuantityError
        Missing unit, unknown unit (or one outside :func:`check_unit_text`'s
        grammar), wrong dimension, or an angle where none belongs.
    """
    if value is None:
        value = f"{magnitude} {unit_text}".strip()
    unit_text = plain_unit_text(unit_text)
    expected = describe_unit(expected_unit, example)
    target = _parsed_unit(expected_unit)
    if not unit_text and not target.dimensionless:
        raise QuantityError(path, value, expected, "the unit is missing")
    if len(unit_text) > _LONGEST_VALUE:
        raise QuantityError(path, value, expected, f"unknown unit {shown(unit_text)}")
    try:
        check_unit_text(unit_text)
    except ValueError as error:
        raise QuantityError(path, value, expected, f"not a unit {shown(unit_text)}: {error}") from None
    try:
        unit = _parsed_unit(unit_text)
    except Exception:  # pint's expression parser raises many unrelated types on bad text
        raise QuantityError(path, value, expected, f"unknown unit {shown(unit_text)}") from None
    quantity = ureg.Quantity(_finite_array(magnitude, path, value, expected), unit)
    if _dimensionality(unit) != _dimensionality(target):
        raise QuantityError(path, value, expected,
                            f"{unit_text!r} has the wrong dimension ({quantity.dimensionality})")
    # pint treats the radian as dimensionless, so "2200 Hz" would pass as 2200 rad/s, "51.9 t*rad" as
    # 51.9 t and "12 deg" as a grade of 0.209: the angle of the unit must be the angle expected (a
    # damping per radian may leave it implied), or a slope's angle, read as its tangent.
    unit_angle, target_angle = _angle_exponent(unit), _angle_exponent(target)
    if unit_angle != target_angle and not (target_angle < 0 and unit_angle == 0):
        if slope and unit_angle == 1 and target_angle == 0 and quantity.dimensionless:
            return _checked_finite(_slope_from_angle(quantity, path, value, expected), path, value, expected,
                                   expected_unit)
        if target_angle > 0 and unit_angle == 0:
            raise QuantityError(path, value, expected, f"{unit_text!r} names no angle; write rpm or rad/s")
        raise QuantityError(path, value, expected, f"{unit_text!r} holds an angle where none belongs"
                            + (" (only a slope may be written as an angle)" if target_angle == 0 else ""))
    with np.errstate(over="ignore", invalid="ignore"):
        converted = quantity.to(target).magnitude
    return _checked_finite(converted, path, value, expected, expected_unit)


def _checked_finite(converted, path, value, expected, expected_unit):
    """The converted magnitude(s) as a float or array, refusing what overflowed."""
    if not np.all(np.isfinite(converted)):
        raise QuantityError(path, value, expected,
                            f"not a finite number once converted to {expected_unit or 'a plain number'}")
    return float(converted) if np.ndim(converted) == 0 else np.asarray(converted, dtype=float)


def parse_quantity(text, expected_unit, path, example=None, slope=False):
    """Parse ``"value unit"`` text into a float in the expected SI unit.

    Parameters
    ----------
    text : str or float
        e.g. ``"5.15 kg*m^2"``, ``"12 %"``, ``"101 degC"``, ``"1607 rpm"``; a bare
        number is accepted only when ``expected_unit`` is ``""`` (dimensionless).
    expected_unit : str
        SI unit of the result: ``"m"``, ``"kg*m^2"``, ``"rad/s"``, ``"K"``, ``"Pa"``,
        ``""`` for a plain number (percent allowed) ...
    path : str
        Dotted location of the value, named in any error.
    example : str, optional
        A typical value as a user writes it, quoted in any error.
    slope : bool, default False
        A slope: an angle is read as its tangent (see :func:`convert`).

    Returns
    -------
    float
        Magnitude in SI: "101 degC" -> 374.15 (K), "1607 rpm" -> 168.29 (rad/s),
        "12 %" -> 0.12, "26 t" -> 26000 (kg).

    Raises
    ------
    QuantityError
        Not a number, missing unit, unknown unit or wrong dimension; the message
        names the path, the value and the expected dimension.
    """
    expected = describe_unit(expected_unit, example)
    # bool is an int subclass; YAML "yes"/"true" must not read as 1.
    if isinstance(text, bool) or not isinstance(text, (str, int, float)):
        raise QuantityError(path, text, expected, "not a number")
    if isinstance(text, (int, float)):
        magnitude, unit_text = text, ""
    else:
        match = _NUMBER.fullmatch(text) if len(text) <= _LONGEST_VALUE else None
        if match is None:
            raise QuantityError(path, text, expected, "not a number")
        magnitude, unit_text = float(match.group(1)), match.group(2)
    try:
        magnitude = float(magnitude)
    except OverflowError:
        raise QuantityError(path, text, expected, "not a finite number") from None
    if not math.isfinite(magnitude):
        raise QuantityError(path, text, expected, "not a finite number")
    return convert(magnitude, unit_text, expected_unit, path, value=text, example=example, slope=slope)

