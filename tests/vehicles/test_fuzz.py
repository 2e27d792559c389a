"""Property-based fuzzing of vehicle files.

Hypothesis mutates the reference truck's file by type, unit, magnitude and
structure.  Whatever the mutation, ``clutchstudy check`` must either refuse
the file (a VehicleFileError: exit 2) with short messages naming the changed
field, or accept it (exit 0) and summarise it without an exception or a
numerical warning.  The cases run in-process (the CLI's ``check`` is
:func:`load_vehicle` then :func:`format_summary`); a few go through the real
command line at the end.

The runs are derandomised (the same cases on every run, so CI cannot turn red
by chance), keep no example database and put Hypothesis's caches in a
temporary folder: nothing is written into the checkout.
"""
import atexit
import copy
import math
import re
import shutil
import subprocess
import sys
import tempfile
import warnings
from functools import reduce
from pathlib import Path

import numpy as np
import pytest
import yaml
from hypothesis import HealthCheck, configuration, event, given, settings
from hypothesis import strategies as st

from clutchstudy.base.units import QuantityError, check_unit_text, parse_quantity, shown
from clutchstudy.study.checks import format_summary
from clutchstudy.study.sweep import MAX_MEMBERS, SWEEPABLE, SweepError, parse_axis
from clutchstudy.vehicles.vehicle import SCHEMA, Field, VehicleFileError, load_vehicle, magnitude_envelope

# Hypothesis keeps its caches (of Unicode data, of the constants in the code) out of the checkout.
HYPOTHESIS_HOME = tempfile.mkdtemp(prefix="clutchstudy-hypothesis-")
configuration.set_hypothesis_home_dir(HYPOTHESIS_HOME)
atexit.register(shutil.rmtree, HYPOTHESIS_HOME, ignore_errors=True)

REPO = Path(__file__).resolve().parents[2]
REFERENCE = REPO / "data" / "vehicles" / "reference-truck.yaml"
#: The mass line of the reference file, read from it (calibration rewrites the number).
MASS_LINE = re.search(r"^  mass: \S+ t", REFERENCE.read_text(encoding="utf-8"), re.M).group(0)
DOCUMENT = yaml.safe_load(REFERENCE.read_text(encoding="utf-8"))

#: Longest acceptable message for one problem.
LONGEST_PROBLEM = 500

#: Generated cases per mutation kind (four kinds: 640 cases in all).
CASES = 160

FUZZ = settings(max_examples=CASES, deadline=None, derandomize=True, database=None,
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])



VALUE_KEYS = [key for key, entry in SCHEMA.items() if isinstance(entry, Field)]
PRESENT_KEYS = [key for key in VALUE_KEYS if reduce(lambda d, k: d.get(k) if isinstance(d, dict) else None,
                                                    key.split("."), DOCUMENT) is not None]
QUANTITY_KEYS = [key for key in PRESENT_KEYS if SCHEMA[key].kind in ("quantity", "number")]
TABLE_KEYS = [key for key in PRESENT_KEYS if SCHEMA[key].kind == "table"]
SECTIONS = [key for key, entry in SCHEMA.items() if not isinstance(entry, Field)]

UNITS = ["", "mm", "m", "km", "kg", "t", "g", "rpm", "rad/s", "Hz", "1/s", "degC", "degF", "K", "s", "h", "ms",
         "N*m", "kN", "N", "%", "W/K", "J/(kg*K)", "kg*m^2", "GPa", "kPa", "1/K", "N*m*s/rad", "m^2", "km^2",
         "furlong", "parsec", "m/s", "bogus_unit", "**", "(", "kg kg", "1e5", "m^-99", "°C", "\u0000"]

ANY_VALUE = st.recursive(
    st.none() | st.booleans() | st.integers() | st.integers(min_value=10**300, max_value=10**400)
    | st.floats(allow_nan=True, allow_infinity=True) | st.text(max_size=40) | st.sampled_from(UNITS),
    lambda inner: st.lists(inner, max_size=4) | st.dictionaries(st.text(max_size=8), inner, max_size=3),
    max_leaves=8)


def get(document, key):
    return reduce(lambda mapping, part: mapping[part], key.split("."), document)


def put(document, key, value):
    *parents, name = key.split(".")
    reduce(lambda mapping, part: mapping[part], parents, document)[name] = value


def copy_document():
    """A fresh copy of the reference file's document, to mutate (plain YAML data: a deep copy is one)."""
    return copy.deepcopy(DOCUMENT)


def outcome(tmp_path, text, changed):
    """Run `check` on the text; assert the promised behaviour; return 'refused' or 'accepted'."""
    path = tmp_path / "fuzzed.yaml"
    path.write_text(text, encoding="utf-8")
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a RuntimeWarning (overflow, division by zero) is a wrong answer
        try:
            vehicle = load_vehicle(path)
        except VehicleFileError as error:
            assert error.problems, str(error)
            for problem in error.problems:
                assert len(problem) < LONGEST_PROBLEM, problem[:LONGEST_PROBLEM * 2]
            changed = shown(changed)[1:-1]  # as messages quote it (control characters escaped)
            name = changed.rpartition(".")[2]
            assert any(changed in p or name in p for p in error.problems), (changed, error.problems)
            event("refused")
            return "refused"
        summary = format_summary(vehicle)
    assert summary and "nan" not in summary.split(), summary
    event("accepted")
    return "accepted"


def magnitude_of(text):
    number, _, unit = str(text).partition(" ")
    return float(number), unit


# --------------------------------------------------------------------------- the four kinds of mutation

@FUZZ
@given(key=st.sampled_from(PRESENT_KEYS), value=ANY_VALUE)
def test_any_type_in_any_field(tmp_path, key, value):
    document = copy_document()
    put(document, key, value)
    outcome(tmp_path, yaml.safe_dump(document, allow_unicode=True), key)


@FUZZ
@given(key=st.sampled_from(QUANTITY_KEYS + TABLE_KEYS), unit=st.sampled_from(UNITS))
def test_any_unit_on_any_quantity(tmp_path, key, unit):
    document = copy_document()
    if SCHEMA[key].kind == "table":
        get(document, key)["unit"] = unit
    else:
        number, _ = magnitude_of(get(document, key))
        put(document, key, f"{number:g} {unit}".strip())
    outcome(tmp_path, yaml.safe_dump(document, allow_unicode=True), key)


@FUZZ
@given(key=st.sampled_from(QUANTITY_KEYS + TABLE_KEYS), exponent=st.integers(-330, 330),
       sign=st.sampled_from([1, -1, 0]), element=st.integers(0, 20))
def test_any_magnitude(tmp_path, key, exponent, sign, element):
    document = copy_document()
    if SCHEMA[key].kind == "table":
        values = get(document, key)["values"]
        index = element % len(values)
        values[index] = _scaled(values[index], exponent, sign)
    else:
        number, unit = magnitude_of(get(document, key))
        put(document, key, f"{_scaled(number, exponent, sign)!r} {unit}".strip())
    outcome(tmp_path, yaml.safe_dump(document), key)


def _scaled(number, exponent, sign):
    """number x sign x 10**exponent, written as YAML can read it (a float, or inf)."""
    try:
        value = float(number) * sign * 10.0 ** exponent
    except OverflowError:
        value = math.inf * sign
    return value if value == value else 0.0


STRUCTURE = st.sampled_from(["delete", "unknown key", "scalar section", "list section", "duplicate",
                             "nest", "rename"])


@FUZZ
@given(key=st.sampled_from(PRESENT_KEYS + SECTIONS), change=STRUCTURE, extra=st.text(min_size=1, max_size=12))
def test_any_structure(tmp_path, key, change, extra):
    document = copy_document()
    parent, _, name = key.rpartition(".")
    mapping = get(document, parent) if parent else document
    text = None
    if change == "delete":
        del mapping[name]
        if SCHEMA[key].__class__ is Field and SCHEMA[key].optional:
            return  # an optional value may be left out: nothing to refuse
    elif change == "unknown key":
        key = f"{key}_{extra}".replace(".", "_") if not parent else f"{parent}.{name}_{extra}"
        mapping[key.rpartition(".")[2]] = 1
    elif change == "scalar section":
        mapping[name] = extra
    elif change == "list section":
        mapping[name] = [mapping[name]]
    elif change == "nest":
        mapping[name] = {"value": mapping[name]}
    elif change == "rename":
        mapping[name.upper() + "_"] = mapping.pop(name)
    if change == "duplicate":
        body = yaml.safe_dump(document)
        indent = "  " * key.count(".")
        text = body.replace(f"\n{indent}{name}:", f"\n{indent}{name}: 1\n{indent}{name}:", 1) \
            if f"\n{indent}{name}:" in body else f"{name}: 1\n{body}"
    result = outcome(tmp_path, text if text is not None else yaml.safe_dump(document, allow_unicode=True), key)
    if change in ("unknown key", "duplicate", "rename", "list section", "nest"):
        assert result == "refused", (key, change)


# --------------------------------------------------------------------------- the unit grammar and --vary

#: Pieces of unit texts: real units, operators, exponents (also the nested and huge ones pint would
#: evaluate for ever), percent, angles, numbers and characters that belong to no unit.
UNIT_PIECES = ["mm", "m", "km", "kg", "t", "g", "s", "h", "ms", "rpm", "rev", "min", "rad", "deg", "°", "%", "degC",
               "°C", "K", "W", "N", "J", "Pa", "GPa", "µm", "1", "*", "/", " ", "(", ")", "^", "**", "-", "2", "4",
               "9", "99", "**9**9**9", "^(-2)", "e5", ".", "_", "x", "\u0000", "\x1b[2J", "%%", "Hz"]
UNIT_NAMES = [piece for piece in UNIT_PIECES if piece.isalpha() or piece in ("°", "°C", "µm")]
#: Unit texts: pieces in any order (mostly refused), or a unit, an operator, a unit and an exponent
#: (often read), so that both ends of the grammar are exercised.
UNIT_TEXT = st.one_of(
    st.lists(st.sampled_from(UNIT_PIECES), max_size=14).map("".join),
    st.builds(lambda a, op, b, e: f"{a}{op}{b}{e}".strip(), st.sampled_from(UNIT_NAMES),
              st.sampled_from(["*", "/", " ", ""]), st.sampled_from(UNIT_NAMES + ["", "(kg*K)", "1"]),
              st.sampled_from(["", "^2", "**-1", "^(-2)", "**9**9", "^10"])))
#: SI units the schema asks for: whether a value of it may carry an angle, and a unit a file writes it in.
TARGETS = [("m", False, "mm"), ("kg", False, "t"), ("s", False, "h"), ("K", False, "degC"), ("", False, "%"),
           ("", False, "deg"), ("rad/s", True, "rpm"), ("N*m*s/rad", True, "N*m*s/rad"), ("W/m^2", False, "W/cm^2"),
           ("J/(kg*K)", False, "J/(kg*K)"), ("kg*m^2", False, "kg*m^2")]
#: What may follow a unit a file writes: nothing, more units, exponents nested or huge, doubled percent.
SUFFIXES = ["", "", "*rad", "/rad", "^2", "**9**9**9", "**(2**2**2)", "*s/s", " kg/kg", "%", "^(-1)", "\x1b[0m"]
GRAMMAR = settings(max_examples=400, deadline=None, derandomize=True, database=None)


@GRAMMAR
@given(number=st.floats(-1e6, 1e6, allow_nan=False), target=st.sampled_from(TARGETS), slope=st.booleans(),
       data=st.data())
def test_any_unit_text_is_read_or_refused_at_once(number, target, slope, data):
    """Whatever the unit text, parse_quantity returns a finite number or a QuantityError; an angle
    never passes where none belongs (pint would drop it), except as a slope's tangent."""
    expected, angular, typical = target
    unit = data.draw(st.one_of(st.builds(lambda suffix: typical + suffix, st.sampled_from(SUFFIXES)), UNIT_TEXT))
    try:
        value = parse_quantity(f"{number!r} {unit}", expected, "fuzzed", slope=slope)
    except QuantityError as error:
        assert str(error).startswith("fuzzed: got ") and len(str(error)) < LONGEST_PROBLEM, str(error)
        event("refused")
        return
    event("accepted")
    assert math.isfinite(value)
    check_unit_text(unit)  # the grammar accepted it, or pint would never have seen it
    if not angular and re.search(r"rad|deg(?![CF])|°(?![CF])|rev", unit):
        assert slope and expected == "", (unit, expected, value)


VARY_KEYS = list(SWEEPABLE)


@st.composite
def vary_value(draw, key):
    """START or STOP of an axis of ``key``: its example scaled (often valid), or any number and unit text."""
    number, _, unit = SCHEMA[key].example.partition(" ")
    return draw(st.one_of(
        st.builds(lambda scale: f"{float(number) * scale!r} {unit}".strip(),
                  st.sampled_from([0.5, 0.9, 1.0, 1.1, 2.0, 1e-4, 1e4, -1.0, 0.0, 1e300])),
        st.builds(lambda n, u: f"{n!r}{u}", st.floats(-1e308, 1e308), UNIT_TEXT), UNIT_TEXT))
VARY_COUNT = st.one_of(st.integers(-3, 200_000).map(str), st.integers(1, 50).map(str), st.text(max_size=6),
                       st.sampled_from(["99999999999999999999999", "1e3", "٣", " 5 "]))


@GRAMMAR
@given(key=st.sampled_from(VARY_KEYS), data=st.data(), count=VARY_COUNT)
def test_any_vary_axis_is_read_or_refused_at_once(key, data, count):
    """--vary KEY=START:STOP:N gives values that pass the file's own checks and the plausibility
    envelope, at most MAX_MEMBERS of them, or a SweepError naming --vary."""
    start, stop = data.draw(vary_value(key)), data.draw(vary_value(key))
    try:
        axis = parse_axis(f"{key}={start}:{stop}:{count}")
    except SweepError as error:
        assert str(error).startswith("--vary") and "Traceback" not in str(error), str(error)
        event("refused")
        return
    event("accepted")
    assert 1 <= axis.values.size <= MAX_MEMBERS and np.all(np.isfinite(axis.values))
    for value in (axis.values[0], axis.values[-1]):  # the values between lie within every interval check
        for check in (*SCHEMA[key].checks, *magnitude_envelope(key)):
            assert check.refs or check.holds(value), (key, value, check.rule)


# --------------------------------------------------------------------------- the real command line

@pytest.mark.parametrize("old, new", [
    (MASS_LINE, MASS_LINE + "\n  mass: 1 t"),
    ("  gear_ratio: 13.80", "  gear_ratio: 1.0e+300"),
    ("  tyre: 295/80 R22.5", "  tyre: 0/0 R0"),
    ("  initial_slip_time: 2.0 s", "  initial_slip_time: 1e6 s"),
])
@pytest.mark.parametrize("command", ["check", "driveoff"])
def test_command_line_refuses_cleanly(tmp_path, command, old, new):
    path = tmp_path / "bad.yaml"
    path.write_text(REFERENCE.read_text(encoding="utf-8").replace(old, new, 1), encoding="utf-8")
    extra = ["--profile", "1"] if command == "driveoff" else []
    done = subprocess.run([sys.executable, "-m", "clutchstudy", command, "--vehicle", str(path), *extra],
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 2, done.stderr
    assert "Traceback" not in done.stderr and len(done.stderr) < LONGEST_PROBLEM + 200
    assert old.split(":")[0].strip() in done.stderr
