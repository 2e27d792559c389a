"""A truck's duty as data, and the clutch life on it (the paper's §5: parts chosen "for desired clutch life
when general driving conditions are known").

A duty file (YAML, every quantity with its unit, like a vehicle file) says
what a clutch's life is made of: how often the truck launches (per hour of
operation, or per kilometre at an average speed), how many hours it works a
year, the mix of road grades, payloads and ambient temperatures of its
launches, the launch (a pedal profile or the automated clutch) and the life
wanted.  :func:`load_duty` reads one with the vehicle file's own machinery
(:mod:`clutchstudy.vehicles.vehicle`: the safe YAML reader, the walk over a schema,
the checks, the ``sources:`` section); :func:`duty_life` computes the life.

The launch classes are the full product of the three mixes (grades x
payloads x ambients), each class's share the product of its three shares:
the mixes are taken as independent.  Every share list must sum to 1 (100 %)
within :data:`SHARE_SUM_TOLERANCE`; a list that does not is refused, never
normalised behind the user's back.  A mix may instead give counts (the
launches at each bin, as :mod:`clutchstudy.study.mission` counts them from
a driving cycle), which the program divides by their sum.  Grades below
zero are downhill launches.

The launch's engine speed: a pedal driver launches near idle
(``launches.engine_speed: idle``, the default,
:func:`clutchstudy.numerics.model.idle_launch_vehicles`), as truck makers'
operator's manuals teach, with throttle added up a grade; ``vehicle`` keeps
the vehicle file's ``driver.launch_speed`` (the reference truck's is the
paper's calibrated 12 % hill start), a speed imposes one.

The physics of the life (:func:`duty_life`):

* Life.  By the vehicle's law (``life.law``).  The wear law (the default,
  :mod:`clutchstudy.physics.wear`): a launch of class i wears V_i = E_i
  k̄(T_start, T_lock), its friction energy times the facing's mean wear rate
  over its heating; the duty wears Σ r_i V_i per second of operation (r_i
  the class's launches per second) and lasts the wear allowance over that.
  The paper's curve (``life.law: curve``): the life curve (Fig. 15) gives
  the life from the duty's mean specific friction power P = Σ r_i E_i / A
  (A the friction area; :func:`duty_friction_power`), Section 4.2's
  arithmetic read for a mix: there a cycle of K drive-offs ``interval``
  apart has P = Σ E_k / (A K interval) and wears allowance x duty time /
  life(P); a duty is such a cycle with the classes' launches in their
  proportions.  Both lives are computed; ``life`` is the chosen law's.
* Wear by class.  Under the wear law a class's share of the wear is
  r_i V_i / Σ r_j V_j.  Under the curve the wear is a function of the duty
  as a whole: at the duty's P every joule wears the same volume,
  allowance / (life x P x A), so a class's share of the wear is its share
  of the energy, r_i E_i / Σ r_j E_j (:func:`energy_shares`), and its wear
  per launch allowance x E_i / (life x P x A); a class's own P would not add
  up to the duty's wear, the curve not being linear in P.
* Temperatures.  Grades change from launch to launch within a trip; payload
  and ambient hold for a trip or a season, hours, longer than the thermal
  network's slowest time constant (45 min for the reference truck,
  :func:`slowest_time_constant`).  So each (payload, ambient) pair reaches a
  periodic thermal steady state of its own, in which its grades' launches
  take turns ``interval`` apart.  Its start temperatures T* are the fixed
  point of the share-weighted map from one launch's start to the next's
  (launch, then cooling to the next start): the network is linear, so the
  mean start state of a long sequence drawn from the mix is that fixed point
  exactly where the energies do not depend on the temperature (below the
  facing's fade temperature) and to first order above it.  The fixed point
  is found by Newton steps on the network's exact transition matrices
  (:func:`periodic_start`), to :data:`TEMPERATURE_TOLERANCE`.  Every class
  launches from its group's T*; its peak plate temperature is the one at
  the lasting lock, where the heating ends (:func:`plate_temperature_at_lock`),
  flagged above the facing's degradation temperature
  (:data:`clutchstudy.numerics.limits.FACING_DEGRADATION_TEMPERATURE`).
* Refusal.  A class with a share above zero that cannot launch, whose
  launch is not sound, that outlasts the interval, or whose plate passes
  the facing's degradation temperature (the unsound status
  :data:`clutchstudy.numerics.limits.FACING_OVERHEATED`) refuses the duty's
  life, with the reason; a class of zero share is reported and ignored.
* Band.  The driver's timing varies from launch to launch
  (:func:`clutchstudy.study.analysis.draw_driver_timing`: zone multiplier
  exp(spread z), spread :data:`clutchstudy.study.analysis.TYPICAL_SPREAD`).  The
  band is the life with every zone at exp(-spread) and at exp(+spread) of
  the driver's own (one standard deviation either way), each with its own
  thermal steady state.  An automated clutch has no zone: its jerk limit is
  divided by the same factors, so that its torque ramp lasts that much
  longer or shorter (an estimate: a TCU's ramp is set, not felt, and
  repeats better than a foot).
* Distribution.  The band's two thermal steady states and the typical
  driver's give the duty's wear rate at three timings of the fleet's drivers
  (:data:`DRIVER_NODES`); drawn drivers and clutches (the wear rate's
  scatter, ``life.wear_scatter``) give the B10 and B50 lives
  (:func:`clutchstudy.physics.wear.life_samples`).  A target is held to the
  B10 life under the wear law: the margin, and the life a design must reach
  (:func:`duty_performance`).
* Words.  A life longer than a truck's service life
  (:data:`SERVICE_LIFE_YEARS`) is printed in words (:func:`life_statement`).
"""
from __future__ import annotations

import copy
import dataclasses
import itertools
import re
from dataclasses import dataclass
from pathlib import Path
from types import MappingProxyType

import numpy as np
import pandas as pd

from ..base.display import SERVICE_LIFE, significant
from ..base.parameters import VehicleSpec
from ..base.units import QuantityError, parse_quantity, shown
from ..numerics.limits import FACING_DEGRADATION_TEMPERATURE, FACING_OVERHEATED
from ..numerics.model import idle_launch_vehicles, thermal_network
from ..physics import automated, clutch, life, wear
from ..physics.statespace import zero_order_hold
from ..physics.thermal import CELSIUS
from ..simulation.batch import LaunchBatch
from ..vehicles.template import file_template
from ..vehicles.vehicle import (
    ABSENT,
    NON_NEGATIVE,
    POSITIVE,
    Check,
    Field,
    Section,
    VehicleFileError,
    between,
    checked_values,
    file_format,
    parse_yaml,
    read_yaml,
    with_values,
)
from .analysis import TYPICAL_SPREAD

#: How far from 1 a list of shares may sum.
SHARE_SUM_TOLERANCE = 1e-6
#: Steepest grade a duty's launches may have (the vehicle file allows 50 %; a road above 25 % is a test hill).
MAX_GRADE = 0.25
#: The periodic steady state is reached when no start temperature moves by more than this, K.
TEMPERATURE_TOLERANCE = 0.1
#: Newton steps of the periodic steady state before a group is declared to have none.
MAX_ROUNDS = 30
#: Classes listed as dominating the wear in the command's summary.
TOP_CLASSES = 5
#: The launch a pedal driver's duty runs where it names none: profile 2, the one the paper finds its test
#: driver closest to (Section 4.3).
DEFAULT_PEDAL_PROFILE = 2
#: Seconds of an hour (a life's unit: hours of operation).
SECONDS_PER_HOUR = 3600.0
#: Launches per operating hour a duty may have, from one every ten hours (a long-haul truck that drives
#: a day's shift without a stop) to one every ten seconds (stop-and-go): the rate given, or the one
#: launches_per_distance and average_speed make.
LAUNCH_RATE_RANGE = (0.1, 360)
#: Average speeds over the operating hours a duty may have, km/h: a truck's, stops included (EU trucks
#: are limited to 90 km/h, Council Directive 92/6/EEC; the fastest roads allow a truck about 120 km/h).
AVERAGE_SPEED_RANGE = (1, 120)
#: Most launch classes of a duty (grades x payloads x ambients): each is a member of every batch the
#: duty runs, so a design search runs this many launches for each design it assesses.
MAX_CLASSES = 1000


class DutyFileError(VehicleFileError):
    """A duty file that cannot be used, with every problem found in it (``.problems``, each naming its key)."""


class DutyRefused(RuntimeError):
    """No life on this duty: a class of it cannot launch, is not sound, or finds no thermal steady state."""



# --------------------------------------------------------------------------- the schema


def _each(rule, holds):
    """A check that every value of a table satisfies ``holds`` (array -> bool array)."""
    return Check(rule, lambda v: bool(np.all(holds(np.asarray(v)))))


SUMS_TO_ONE = Check(f"summing to 1 (100 %) within {SHARE_SUM_TOLERANCE:g}",
                    lambda v: abs(float(np.sum(v)) - 1.0) <= SHARE_SUM_TOLERANCE)
DUTY_GRADE = _each(f"each in [-{MAX_GRADE:g}, {MAX_GRADE:g}] (-{100 * MAX_GRADE:g} to {100 * MAX_GRADE:g} %, below 0 "
                   f"downhill)", lambda v: np.abs(v) <= MAX_GRADE)
SOME_LAUNCHES = Check("not all zero", lambda v: float(np.sum(v)) > 0)
FRACTIONS = _each("each in [0, 1]", lambda v: (v >= 0) & (v <= 1))
AMBIENT = _each("each between -60 and 60 degC", lambda v: (v >= CELSIUS - 60) & (v <= CELSIUS + 60))
MASSES = _each("each between 0.5 and 150 t", lambda v: (v >= 500.0) & (v <= 150e3))
SHARE_OF_MASS = Check("in (0, 1)", lambda v: 0 < v < 1)


def _engine_speed(text):
    """``launches.engine_speed`` as the duty stores it: "idle", "vehicle" or rad/s; None if it is none of them."""
    if text in ("idle", "vehicle"):
        return text
    try:
        speed = parse_quantity(text, "rad/s", "launches.engine_speed")
    except QuantityError:
        return None
    return speed if speed > 0 else None


def _shares(example, what):
    return Field("table", "", f"share of the launches at each of the {what} above, in their order (give this "
                 "or counts)", example, "shares from a fleet's records, or the estimates of the shipped duties",
                 "a fleet's telematics (launch counts by grade, payload, temperature)", (NON_NEGATIVE, SUMS_TO_ONE),
                 default=ABSENT)


def _counts(example, what):
    return Field("table", "", f"number of launches at each of the {what} above, in their order (give this or "
                 "shares): the program divides them by their sum", example, "counts from a driving cycle or a "
                 "fleet's records", "a mission's driving cycle (clutchstudy new-duty --from-cycle); a fleet's "
                 "telematics", (NON_NEGATIVE, SOME_LAUNCHES), default=ABSENT)


#: The duty file's schema: every section and value, with its unit, checks, example and source hint.
SCHEMA = {
    "name": Field("text", "", "name of the duty", "Regional delivery, rolling terrain", "a few words",
                  "your own"),
    "usage": Section("how much the truck works: launches, distance and hours"),
    "usage.launch_rate": Field(
        "quantity", "1/s", "launches per hour of operation (give this or launches_per_distance)", "12 1/h",
        "2-10 1/h long haul, 10-30 1/h regional, 30-80 1/h urban delivery and construction",
        "a fleet's telematics (stops per operating hour); VECTO's mission cycles",
        (POSITIVE, between(*LAUNCH_RATE_RANGE, "1/h")), default=ABSENT),
    "usage.launches_per_distance": Field(
        "quantity", "1/m", "launches per kilometre (give this or launch_rate; needs average_speed)", "0.4 1/km",
        "0.02-0.1 1/km long haul, 0.2-0.5 1/km regional, 1-3 1/km urban delivery",
        "a fleet's telematics (stops per km); VECTO's mission cycles", (POSITIVE,), default=ABSENT),
    "usage.average_speed": Field(
        "quantity", "m/s", "average speed over the operating hours, stops included (turns a life in hours "
        "into km; optional without launches_per_distance or a target distance)", "30 km/h",
        "15-25 km/h urban, 30-50 km/h regional, 60-75 km/h long haul", "a fleet's telematics (km per operating "
        "hour)", (POSITIVE, between(*AVERAGE_SPEED_RANGE, "km/h")), default=ABSENT),
    "usage.operating_hours_per_year": Field(
        "quantity", "s", "hours of operation a year (turns a life in hours into years; optional without a "
        "target in years)", "2200 h", "1500-3000 h", "a fleet's records (engine hours a year)",
        (POSITIVE, between(50, 8766, "h")), default=ABSENT),
    "usage.interval": Field(
        "quantity", "s", "time from one launch's start to the next while the truck works (optional; default "
        "one hour over launch_rate); shorter than that mean spacing for launches that come in bursts, whose "
        "thermal state is then the one of continuous launching at this interval (conservative)", "300 s",
        "the mean spacing, or the spacing within a burst of stop-and-go", "a fleet's telematics",
        (POSITIVE,), default=ABSENT),
    "launches": Section("the launch classes: the mixes of grade, payload and ambient temperature"),
    "launches.profile": Field(
        "launch", "", "who launches: a pedal profile (1 constant, 2 rising, 3 falling pedal speed) or "
        "automated (optional; default the vehicle's driver.model: automated, else profile "
        f"{DEFAULT_PEDAL_PROFILE}, the paper's test driver)", "2", "1, 2, 3 or automated", "the truck's "
        "transmission; for a pedal driver profile 2 (paper, Section 4.3)", default=ABSENT),
    "launches.engine_speed": Field(
        "text", "", "engine speed at which a pedal driver launches: idle (the lowest speed, from the clutch's "
        "closing speed just above idle up, at which the engine sustains the start with a torque reserve: drivers "
        "are taught to start at idle and add throttle on a grade), vehicle (the vehicle file's "
        "driver.launch_speed) or a speed; the automated launch has its TCU's (optional, default idle)", "idle",
        "idle; vehicle for a test that fixes it; a speed such as '1100 rpm' to study it",
        "trucks' operator's manuals (start with the engine at or near idle); a test's record",
        (Check("idle, vehicle or an engine speed (e.g. '1100 rpm')", lambda v: _engine_speed(v) is not None),),
        default="idle"),
    "launches.grade": Section("road grades of the launches"),
    "launches.grade.values": Field(
        "table", "", "road grade of each bin (rise over run), one launch grade standing for the bin",
        "{unit: '%', values: [1, 5, 10]}", "0-12 % on public roads, up to 25 % on site tracks",
        "a road survey or a route's elevation profile; VECTO's mission cycles carry their grades",
        (DUTY_GRADE,), slope=True),
    "launches.grade.shares": _shares("{unit: '%', values: [70, 25, 5]}", "grades"),
    "launches.grade.counts": _counts("{values: [14, 5, 1]}", "grades"),
    "launches.payload": Section("payloads of the launches: masses, or laden fractions of the vehicle's mass"),
    "launches.payload.masses": Field(
        "table", "kg", "vehicle mass as driven of each bin (give this or laden_fractions)",
        "{unit: t, values: [20, 30, 40]}", "the empty truck to its gross weight", "a weighbridge or the "
        "fleet's load records", (MASSES,), default=ABSENT),
    "launches.payload.laden_fractions": Field(
        "table", "", "share of the payload capacity carried, each bin (0 empty, 1 the vehicle file's mass; "
        "give this or masses)", "{values: [0.1, 0.5, 1.0]}", "0-1", "the fleet's load records; VECTO's low "
        "and reference loadings", (FRACTIONS,), default=ABSENT),
    "launches.payload.unladen_share": Field(
        "number", "", "empty (kerb) mass over the vehicle file's mass (needed with a laden fraction below 1)",
        "0.35", "0.3-0.45 for a tractor and semitrailer, 0.4-0.65 for a rigid truck (0.49 for VECTO's "
        "generic 12 t rigid: 5.85 t of 11.9 t)",
        "the truck's registration (kerb and gross weights)", (SHARE_OF_MASS,), default=ABSENT),
    "launches.payload.shares": _shares("{values: [0.2, 0.4, 0.4]}", "payloads"),
    "launches.payload.counts": _counts("{values: [1, 2, 2]}", "payloads"),
    "launches.ambient": Section("ambient air temperatures of the launches"),
    "launches.ambient.values": Field(
        "table", "K", "ambient temperature of each bin", "{unit: degC, values: [5, 15, 25]}", "-20 to 40 degC",
        "climate records of the region (monthly means over the operating hours)", (AMBIENT,)),
    "launches.ambient.shares": _shares("{values: [0.3, 0.4, 0.3]}", "temperatures"),
    "launches.ambient.counts": _counts("{values: [3, 4, 3]}", "temperatures"),
    "target": Section("the life wanted (optional; one of distance, operating_time and years)"),
    "target.distance": Field(
        "quantity", "m", "life wanted, distance driven", "600000 km", "300,000-1,000,000 km",
        "the operator's replacement interval", (POSITIVE, between(1000, int(SERVICE_LIFE["km"]), "km")),
        default=ABSENT),
    "target.operating_time": Field(
        "quantity", "s", "life wanted, hours of operation", "15000 h", "5,000-30,000 h",
        "the operator's replacement interval", (POSITIVE, between(20, int(SERVICE_LIFE["h"]), "h")),
        default=ABSENT),
    "target.years": Field(
        "number", "", "life wanted, years at operating_hours_per_year", "6", "3-10",
        "the operator's replacement interval", (POSITIVE, between(0.1, int(SERVICE_LIFE["years"]), "")),
        default=ABSENT),
    "sources": Field(
        "sources", "", "where each value comes from (optional): a dotted key mapped to its status, the "
        "bibliography key of its source (book/references.bib) and a note",
        "{usage.launch_rate: {status: estimated, note: your own count}}", "one entry per value or section",
        "your own records; the shipped duties show them", default=MappingProxyType({})),
}

DUTY_FORMAT = file_format(SCHEMA)

#: Pairs of alternatives: exactly one of each pair is given.
ALTERNATIVES = (("usage.launch_rate", "usage.launches_per_distance"),
                ("launches.payload.masses", "launches.payload.laden_fractions"),
                ("launches.grade.shares", "launches.grade.counts"),
                ("launches.payload.shares", "launches.payload.counts"),
                ("launches.ambient.shares", "launches.ambient.counts"))
TARGETS = {"target.distance": "km", "target.operating_time": "h", "target.years": "years"}
#: SI value of one unit of each target.
_TARGET_SCALE = {"km": 1e3, "h": SECONDS_PER_HOUR, "years": 1.0}


# --------------------------------------------------------------------------- the duty as typed objects

@dataclass(frozen=True)
class Mix:
    """One mix of the launch classes: bin values (SI) and their shares (summing to 1)."""

    values: np.ndarray
    shares: np.ndarray


@dataclass(frozen=True)
class Target:
    """The life wanted: ``value`` in ``unit`` ("km", "h" or "years")."""

    value: float
    unit: str


@dataclass(frozen=True)
class DutySpec:
    """A duty, SI: usage, the mixes of the launch classes, the launch and the life wanted."""

    name: str
    source: str  #: absolute path of the duty file ("" if built in memory)
    launch_rate: float  #: launches per second of operation
    interval: float  #: s from one launch's start to the next
    average_speed: float  #: m/s, NaN if not given
    operating_time_per_year: float  #: s of operation a year, NaN if not given
    profile: int | str | None  #: 1-3 or "automated"; None: the vehicle's own (see :func:`duty_launch`)
    engine_speed: str | float  #: a pedal driver's launch speed: "idle", "vehicle" or rad/s (duty_launch_vehicles)
    grades: Mix  #: rise over run
    payloads: Mix  #: masses (kg) where ``laden_fractions`` is False, else laden fractions
    laden_fractions: bool
    unladen_share: float  #: empty mass over the vehicle's, NaN unless laden fractions are given
    ambients: Mix  #: K
    target: Target | None
    sources: dict


#: A life wanted in years: a number and the word.
_YEARS = re.compile(r"^\s*([+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)\s*(?:years?|yr|a)\s*$")
_TARGET_EXPECTED = "a distance (e.g. '500000 km'), hours of operation (e.g. '15000 h') or years (e.g. '5 years')"


def parse_target(text: str, duty: DutySpec, option: str = "--target-life") -> Target:
    """A life wanted as a command line writes it, for ``duty``: a distance, hours of operation, or years
    at the duty's operating hours a year.

    Raises
    ------
    clutchstudy.base.units.QuantityError
        Naming ``option``, the value and what was expected: not a quantity of
        those kinds, not positive, or a unit the duty cannot convert its
        lives to (km needs ``usage.average_speed``, years
        ``usage.operating_hours_per_year``).
    """
    years = _YEARS.match(str(text))
    if years:
        target = Target(float(years.group(1)), "years")
    else:
        target = None
        for unit, si, scale in (("km", "m", 1e3), ("h", "s", SECONDS_PER_HOUR)):
            try:
                target = Target(parse_quantity(text, si, option) / scale, unit)
                break
            except QuantityError:
                continue
        if target is None:
            raise QuantityError(option, text, _TARGET_EXPECTED, "not a distance, a time or a number of years")
    if not np.isfinite(target.value):
        raise QuantityError(option, text, _TARGET_EXPECTED, "not a finite number")
    key = next(k for k, unit in TARGETS.items() if unit == target.unit)
    for check in SCHEMA[key].checks:  # the duty file's own range for a target in that unit
        if not check.holds(target.value * _TARGET_SCALE[target.unit]):
            raise QuantityError(option, text, _TARGET_EXPECTED, f"a life wanted in {target.unit} must be "
                                                                f"{check.describe()}")
    needs = {"km": ("usage.average_speed", duty.average_speed),
             "years": ("usage.operating_hours_per_year", duty.operating_time_per_year)}.get(target.unit)
    if needs and not np.isfinite(needs[1]):
        raise QuantityError(option, text, _TARGET_EXPECTED, f"the duty file gives no {needs[0]} to turn its lives "
                                                            f"into {target.unit}")
    return target


def with_target(duty: DutySpec, target: Target) -> DutySpec:
    """``duty`` with another life wanted."""
    return dataclasses.replace(duty, target=target)


def _given(values, key):
    return values.get(key, ABSENT) is not ABSENT


#: Values a duty file needs only because another is given: needed -> (the values that need it, an example).
_NEEDED = {"usage.average_speed": (("usage.launches_per_distance", "target.distance"), "a speed (e.g. '30 km/h')"),
           "usage.operating_hours_per_year": (("target.years",), "a time (e.g. '2200 h')")}


def _cross_checks(values, problems):
    """The duty file's rules between values (each checked value in ``values``): alternatives, one share per
    bin, what a conversion needs."""
    for one, other in ALTERNATIVES:
        if _given(values, one) == _given(values, other):
            say = "both are" if _given(values, one) else "neither is"
            problems.add(one, f"{one.rpartition('.')[0]}: give exactly one of {one.rpartition('.')[2]} and "
                              f"{other.rpartition('.')[2]} ({say} given)")
    for key in ("launches.grade.values", "launches.payload.masses", "launches.payload.laden_fractions",
                "launches.ambient.values"):
        mix = key.rpartition('.')[0]
        for weights, word in ((f"{mix}.shares", "share"), (f"{mix}.counts", "count")):
            if _given(values, key) and _given(values, weights) and len(values[weights]) != len(values[key]):
                problems.add(weights, f"{weights}: got {len(values[weights])} {word}s for the {len(values[key])} "
                                      f"values of {key}, expected one {word} per value")
    if (_given(values, "launches.payload.laden_fractions") and np.any(values["launches.payload.laden_fractions"] < 1)
            and not _given(values, "launches.payload.unladen_share")):
        problems.add("launches.payload.unladen_share", "launches.payload.unladen_share: missing, expected a plain "
                     "number (e.g. '0.35'): a laden fraction below 1 needs the empty truck's share of the mass")
    for needed, (needing, expected) in _NEEDED.items():
        given = [k for k in needing if _given(values, k)]
        if given and not _given(values, needed):
            problems.add(needed, f"{needed}: missing, expected {expected}: {given[0]} needs it")
    if _given(values, "usage.launches_per_distance") and _given(values, "usage.average_speed"):
        per_km, speed = values["usage.launches_per_distance"] * 1e3, values["usage.average_speed"] * 3.6
        rate, (low, high) = per_km * speed, LAUNCH_RATE_RANGE
        if not low <= rate <= high:
            problems.add("usage.launches_per_distance", f"usage.launches_per_distance x usage.average_speed: "
                         f"{significant(per_km)} launches per km at {significant(speed)} km/h are {significant(rate)} "
                         f"launches an hour, expected {low:g} to {high:g} (one every ten operating hours to one "
                         f"every ten seconds)")
    bins = [len(values[k]) for k in ("launches.grade.values", "launches.payload.masses",
                                     "launches.payload.laden_fractions", "launches.ambient.values")
            if _given(values, k)]
    if len(bins) == 3 and int(np.prod(bins)) > MAX_CLASSES:
        problems.add("launches", f"launches: {' x '.join(map(str, bins))} bins (grades x payloads x ambients) are "
                                 f"{int(np.prod(bins)):,} launch classes; a duty has at most {MAX_CLASSES:,} (merge "
                                 f"neighbouring bins)")
    targets = [k for k in TARGETS if _given(values, k)]
    if len(targets) > 1:
        problems.add("target", f"target: give one of distance, operating_time and years (got {', '.join(targets)})")


def _mix(values, key, bins):
    """The mix at ``key``: its shares as given, or its counts divided by their sum."""
    if _given(values, f"{key}.shares"):
        shares = np.asarray(values[f"{key}.shares"], dtype=float)
    else:
        counts = np.asarray(values[f"{key}.counts"], dtype=float)
        shares = counts / counts.sum()
    return Mix(np.asarray(values[f"{key}.{bins}"], dtype=float), shares)


def _duty_from(values, raws, path) -> DutySpec:
    """The :class:`DutySpec` of checked values; the interval's rule against the rate is checked here."""
    speed = values["usage.average_speed"]
    speed = float("nan") if speed is ABSENT else float(speed)
    rate = values["usage.launch_rate"]
    rate = float(values["usage.launches_per_distance"] * speed if rate is ABSENT else rate)
    interval = values["usage.interval"]
    if interval is ABSENT:
        interval = 1.0 / rate
    elif interval > (1.0 + 1e-9) / rate:
        raise DutyFileError(path, [f"usage.interval: got {shown(raws['usage.interval'])}, must be at most the mean "
                                   f"spacing of the launches, {1.0 / rate:.4g} s (one hour over "
                                   f"{rate * SECONDS_PER_HOUR:.4g} launches an hour)"])
    hours = values["usage.operating_hours_per_year"]
    laden = _given(values, "launches.payload.laden_fractions")
    share = values["launches.payload.unladen_share"]
    target = next((Target(float(values[k] / _TARGET_SCALE[unit]), unit)
                   for k, unit in TARGETS.items() if _given(values, k)), None)
    profile = values["launches.profile"]
    return DutySpec(
        name=values["name"], source=str(Path(path).resolve()) if path else "", launch_rate=rate,
        interval=float(interval), average_speed=speed,
        operating_time_per_year=float("nan") if hours is ABSENT else float(hours),
        profile=None if profile is ABSENT else profile, engine_speed=_engine_speed(values["launches.engine_speed"]),
        grades=_mix(values, "launches.grade", "values"),
        payloads=_mix(values, "launches.payload", "laden_fractions" if laden else "masses"),
        laden_fractions=laden, unladen_share=float("nan") if share is ABSENT else float(share),
        ambients=_mix(values, "launches.ambient", "values"), target=target, sources=dict(values["sources"]))


def load_duty(path, settings=None) -> DutySpec:
    """Read, convert to SI and validate a duty file (format: :data:`SCHEMA`; template: :func:`duty_template`).

    Parameters
    ----------
    path : path-like
    settings : dict, optional
        One-off values instead of the file's (:func:`duty_from_document`).

    Raises
    ------
    DutyFileError
        With ``.problems`` listing every problem (each names the dotted key,
        the value and what was expected): missing file, YAML syntax, unknown
        or missing keys, wrong units, shares that are negative or do not sum
        to 1, grades beyond 25 %, alternatives given both or neither.
    """
    path = Path(path)
    return duty_from_document(read_yaml(path, DutyFileError), path, settings)


#: The duty-file values one truck of a fleet may have of its own (a fleet table's ``set`` column): its usage
#: and its launch, each one value.  A mix is a table of bins and shares, and a target has a column of its own.
SETTABLE = ("usage.launch_rate", "usage.launches_per_distance", "usage.average_speed",
            "usage.operating_hours_per_year", "usage.interval", "launches.profile", "launches.engine_speed",
            "launches.payload.unladen_share")


def duty_from_document(document, path, settings=None) -> DutySpec:
    """The duty of a duty file's YAML ``document`` (of the file ``path``), validated as :func:`load_duty` does.

    Parameters
    ----------
    document : object
        The file's YAML document (``clutchstudy.vehicles.vehicle.read_yaml``, or
        ``clutchstudy.vehicles.vehicle.parse_yaml`` of a text such as
        :func:`clutchstudy.study.mission.duty_text`'s).
    path : path-like
    settings : dict, optional
        Dotted key of :data:`SETTABLE` -> the value as a file writes it (``"40 1/h"``), written into the
        document before it is checked, so that every check of the file holds the value too; a value of a
        pair of alternatives replaces the other (``usage.launch_rate`` the file's
        ``usage.launches_per_distance``).

    Raises
    ------
    DutyFileError
    """
    path = Path(path)
    if settings:
        document = _with_settings(document, settings, path)
    values, raws = checked_values(document, path, DUTY_FORMAT, DutyFileError, _cross_checks)
    return _duty_from(values, raws, path)


def _with_settings(document, settings, path):
    """A copy of the YAML ``document`` with each dotted key of ``settings`` set to its text (a number or a
    quantity read as the file's YAML reads it), the other of its pair of alternatives removed."""
    unknown = [key for key in settings if key not in SETTABLE]
    if unknown:
        raise DutyFileError(path, [f"{unknown[0]}: not a duty value one truck may set; set one of "
                                   f"{', '.join(SETTABLE)}, or give the truck a duty file of its own"])
    document = copy.deepcopy(document)
    for key, text in settings.items():
        section, name = _section(document, key, create=True)
        if section is not None:  # else a part of the file that is not a mapping: refused by checked_values
            section[name] = parse_yaml(text, path, DutyFileError)
        other = next((b if a == key else a for a, b in ALTERNATIVES if key in (a, b)), None)
        section, name = _section(document, other or "", create=False)
        if other is not None and section is not None:
            section.pop(name, None)
    return document


def _section(document, key, create):
    """The mapping of ``document`` that holds the dotted ``key``, and the key's last name; (None, name) where a
    part of the way is not a mapping (or is missing, unless ``create``)."""
    *sections, name = key.split(".")
    node = document
    for part in sections:
        if not isinstance(node, dict) or (part not in node and not create):
            return None, name
        node = node.setdefault(part, {})
    return (node if isinstance(node, dict) else None), name


#: Keys the template leaves commented out: the alternatives of the values it gives.
_TEMPLATE_ALTERNATIVES = ("usage.launches_per_distance", "launches.payload.masses", "launches.grade.counts",
                          "launches.payload.counts", "launches.ambient.counts", "target.operating_time",
                          "target.years")

_TEMPLATE_HEADER = """\
# Duty file for clutchstudy (template written by `clutchstudy new-duty`).
# A duty says what a clutch's life is made of: how often the truck launches, the mixes of
# road grade, payload and ambient temperature of its launches, and the life wanted.
# Write every quantity as "value unit" (12 1/h, 30 km/h, 2200 h, 600000 km); mixes are
# {unit: ..., values: [...]} tables with a table of shares beside them, summing to 1 (100 %).
# The launch classes are every combination of a grade, a payload and a temperature, the
# class's share the product of its three shares.  Lines starting with "# name:" are
# alternatives: give one of a pair.  Record where each value comes from under `sources:`.
# Run it with `clutchstudy life --vehicle VEHICLE --duty THIS_FILE`."""


def duty_template() -> str:
    """Commented YAML of a duty file that :func:`load_duty` accepts, every key of :data:`SCHEMA` in file order.

    The values are the schema's examples (a regional delivery duty); the
    alternatives of the values given are written commented out.
    """
    return file_template(SCHEMA, _TEMPLATE_HEADER, _TEMPLATE_ALTERNATIVES)


# --------------------------------------------------------------------------- launch classes


def duty_launch(duty: DutySpec, vehicle: VehicleSpec):
    """The launch the duty runs: its own profile, else the vehicle's (``driver.model: automated``), else
    :data:`DEFAULT_PEDAL_PROFILE`."""
    if duty.profile is not None:
        return duty.profile
    return automated.default_launch(vehicle) or DEFAULT_PEDAL_PROFILE


def payload_masses(duty: DutySpec, vehicle_mass: float) -> np.ndarray:
    """The payload bins' vehicle masses, kg: as written, or empty mass + laden fraction x payload capacity.

    With laden fractions f, the empty mass is ``unladen_share`` x the
    vehicle file's mass m (the truck as driven fully laden), so a bin's mass
    is m (s + f (1 - s)); f = 1 is the vehicle file's mass.
    """
    p = duty.payloads.values
    if not duty.laden_fractions:
        return p.copy()
    s = 0.0 if np.all(p == 1.0) else duty.unladen_share
    return vehicle_mass * (s + p * (1.0 - s))


def launch_classes(duty: DutySpec, vehicle: VehicleSpec) -> pd.DataFrame:
    """One row per launch class (grade fastest, then ambient, then payload): ``grade``, ``mass_kg``,
    ``ambient_K``, ``share`` (the product of the three shares), ``rate_per_s`` (launches per second of
    operation) and ``group`` (the (payload, ambient) pair whose thermal steady state the class shares)."""
    masses = payload_masses(duty, vehicle.body.mass)
    rows = []
    for (j, mass), (k, ambient), (grade_share, grade) in itertools.product(
            enumerate(masses), enumerate(duty.ambients.values), zip(duty.grades.shares, duty.grades.values)):
        share = duty.payloads.shares[j] * duty.ambients.shares[k] * grade_share
        rows.append({"grade": grade, "mass_kg": mass, "ambient_K": ambient, "share": share,
                     "rate_per_s": duty.launch_rate * share, "group": j * len(duty.ambients.values) + k})
    return pd.DataFrame(rows)


def duty_class_count(duty: DutySpec) -> int:
    """The number of launch classes of ``duty``: grades x payloads x ambients."""
    return len(duty.grades.values) * len(duty.payloads.values) * len(duty.ambients.values)


def duty_sets(duty: DutySpec) -> dict:
    """The vehicle-file values ``duty`` replaces for every launch class (:func:`class_vehicles` and the
    periodic steady state's start temperatures), each with what sets it: a vehicle's own value of these
    changes nothing on the duty."""
    sets = {"road.grade": "launches.grade", "road.ambient_temperature": "launches.ambient"}
    sets.update({f"thermal.initial_{part}_temperature": "the periodic thermal steady state of the launches"
                 for part in ("plate", "flywheel", "housing")})
    if not duty.laden_fractions:
        sets["vehicle.mass"] = "launches.payload.masses"
    return sets


def class_vehicles(vehicle: VehicleSpec, classes: pd.DataFrame) -> list:
    """``vehicle`` at each class's mass, grade and ambient temperature
    (:func:`clutchstudy.vehicles.vehicle.with_values`, as a sweep varies them)."""
    return [with_values(vehicle, {"vehicle.mass": m, "road.grade": g, "road.ambient_temperature": t})
            for m, g, t in zip(classes["mass_kg"], classes["grade"], classes["ambient_K"])]


# --------------------------------------------------------------------------- the physical relations


def duty_friction_power(rates, energies, friction_area):
    """Mean specific friction power of a duty, W/m² (the abscissa of Fig. 15), Σ r_i E_i / A.

    Over a duty time D class i launches r_i D times, so Section 4.2's mean
    (:func:`clutchstudy.physics.life.mean_specific_friction_power`: the energy over
    area and duty time) is Σ r_i D E_i / (A D).

    Parameters
    ----------
    rates : array_like
        Launches per second of operation of each class, 1/s (last axis).
    energies : array_like
        Friction energy of one launch of each class, J.
    friction_area : float or array_like
        Total friction area, m² (Eq. 35's area).
    """
    return life.mean_specific_friction_power(np.asarray(rates) * np.asarray(energies), friction_area, 1.0)


def energy_shares(rates, energies):
    """Each class's share of the duty's friction energy, r_i E_i / Σ r_j E_j (its share of the wear, see the
    module's docstring); over the last axis."""
    power = np.asarray(rates, dtype=float) * np.asarray(energies, dtype=float)
    return power / np.sum(power, axis=-1, keepdims=True)


def wear_per_launch(allowance, energy, life_s, power, friction_area):
    """Facing volume one launch of energy ``energy`` (J) wears on a duty of life ``life_s`` (s) and mean
    specific friction power ``power`` (W/m²), m³: allowance x E / (life x P x A) (Section 4.2's wear,
    allowance x duty time / life, spread over the duty's energy)."""
    return allowance * np.asarray(energy) / (life_s * power * friction_area)


def life_distance(life_s, average_speed):
    """A life in operating seconds as a distance, m: life x the average speed over the operating hours."""
    return life_s * average_speed


def life_years(life_s, operating_time_per_year):
    """A life in operating seconds as years of operation: life / the operating time a year."""
    return life_s / operating_time_per_year


def life_in(unit, life_s, duty: DutySpec):
    """A life (s of operation) in ``unit``: "h", "km" or "years" (NaN where the duty lacks the conversion)."""
    return {"h": lambda: life_s / SECONDS_PER_HOUR,
            "km": lambda: life_distance(life_s, duty.average_speed) / 1e3,
            "years": lambda: life_years(life_s, duty.operating_time_per_year)}[unit]()


#: Years of operation beyond which a clutch outlasts the truck: a life longer is said in words, never printed as
#: a number (:data:`clutchstudy.base.display.SERVICE_LIFE`).
SERVICE_LIFE_YEARS = SERVICE_LIFE["years"]
#: Operating hours a year that bound takes where the duty gives none (the top of the duty file's typical range).
SERVICE_HOURS_PER_YEAR = 3000.0


def service_life_h(duty: DutySpec) -> float:
    """Hours of operation of a truck's service life on ``duty``: :data:`SERVICE_LIFE_YEARS` at the duty's operating
    hours a year (:data:`SERVICE_HOURS_PER_YEAR` where it gives none)."""
    hours = duty.operating_time_per_year / SECONDS_PER_HOUR
    return SERVICE_LIFE_YEARS * (hours if np.isfinite(hours) else SERVICE_HOURS_PER_YEAR)


def outlasts_truck(value, unit: str, duty: DutySpec) -> bool:
    """Whether a life (in ``unit``: km, h or years) is longer than the truck's service life on ``duty``
    (:func:`service_life_h`)."""
    return bool(life_in(unit, service_life_h(duty) * SECONDS_PER_HOUR, duty) < value)


def life_statement(value, unit: str, duty: DutySpec, short: bool = False) -> str:
    """A life as the commands and pages print it: the number (in ``unit``: km, h or years) with its unit, or,
    beyond the truck's service life on ``duty`` (:func:`service_life_h`), those words (``short``: fewer of
    them, for a table's cell)."""
    if not np.isfinite(value):
        return "no life" if np.isnan(value) else "no wear"
    if outlasts_truck(value, unit, duty):
        if short:
            return f"beyond service life (> {SERVICE_LIFE_YEARS:.0f} years)"
        hours = duty.operating_time_per_year / SECONDS_PER_HOUR
        at = f"{significant(hours)} h a year" if np.isfinite(hours) else f"{SERVICE_HOURS_PER_YEAR:,.0f} h a year"
        return f"longer than the truck's service life (more than {SERVICE_LIFE_YEARS:.0f} years at {at})"
    return f"{significant(value)} {unit}"


def slowest_time_constant(vehicle: VehicleSpec) -> float:
    """The thermal network's slowest time constant between launches, s (its cooling matrix's eigenvalue
    nearest zero)."""
    a, _ = thermal_network(vehicle, cooling=True)
    return float(-1.0 / np.max(np.linalg.eigvals(a).real))


def _transitions(a, b, durations):
    """Φ, Γ of each member's network (a: (n, 3, 3), b: (n, 3, 2)) over its own duration (n,), s."""
    return zero_order_hold(a, b, np.maximum(np.nan_to_num(np.asarray(durations, dtype=float)), 0.0))


def plate_temperature_at_lock(end_temperatures, hold, a_slip, b_slip, ambient):
    """Plate temperature at the lasting lock, K, from the drive-off's end (``hold`` s later).

    After the lock no friction power flows, so the network only relaxes:
    T_end = Φ(hold) T_lock + Γ(hold) [0, T_amb] (Eqs. 22-24), inverted here.
    The plate peaks there: its heating ends as the slip does.

    Parameters
    ----------
    end_temperatures : ndarray, shape (n, 3)
        K.
    hold : ndarray, shape (n,)
        From the lock to the drive-off's end, s.
    a_slip, b_slip : ndarray, shapes (n, 3, 3), (n, 3, 2)
        The network with the slipping conductances (the drive-off's).
    ambient : ndarray, shape (n,)
        K.
    """
    phi, gamma = _transitions(a_slip, b_slip, hold)
    relaxed = end_temperatures - gamma[..., 1] * ambient[:, None]
    return np.linalg.solve(phi, relaxed[..., None])[..., 0, 0]


def periodic_start(start, next_starts, transition, weights, groups, n_groups):
    """One Newton step to each group's periodic steady state: the start temperatures T* with
    T* = Σ_i w_i next_i(T*), the share-weighted next start (see the module's docstring).

    ``next_i`` is affine in the start for energies held: next_i(T) =
    M_i T + c_i, M_i the launch's and the cooling's transition matrices in
    turn, so T* = (I - M̄)^-1 (n̄ - M̄ T) with M̄ = Σ w_i M_i and n̄ = Σ w_i
    next_i(T) at the start T the launches ran from.  Exact in one step where
    the energies do not depend on the temperature.

    Parameters
    ----------
    start : ndarray, shape (groups, 3)
        K, the start the launches ran from.
    next_starts : ndarray, shape (n, 3)
        Each member's next start, K.
    transition : ndarray, shape (n, 3, 3)
        Each member's M_i.
    weights : ndarray, shape (n,)
        Each member's share within its group (summing to 1 over a group).
    groups : ndarray of int, shape (n,)
    n_groups : int

    Returns
    -------
    ndarray, shape (groups, 3)
        K; a group whose weights are all zero keeps its start.
    """
    weights = np.asarray(weights, dtype=float)
    mean_next = _group_sums(weights[:, None] * np.nan_to_num(next_starts), groups, n_groups)
    mean_transition = _group_sums(weights[:, None, None] * np.nan_to_num(transition), groups, n_groups)
    rhs = mean_next - np.einsum("gij,gj->gi", mean_transition, start)
    solved = np.linalg.solve(np.eye(3) - mean_transition, rhs[..., None])[..., 0]
    return np.where(np.bincount(groups, weights=weights, minlength=n_groups)[:, None] > 0, solved, start)


def _group_sums(values, groups, n_groups):
    """The sum over each group's members of ``values`` (shape (n, ...)), shape (n_groups, ...): memory of the
    order of the values, whatever the number of groups."""
    flat = values.reshape(len(groups), -1)
    sums = [np.bincount(groups, weights=flat[:, k], minlength=n_groups) for k in range(flat.shape[1])]
    return np.stack(sums, axis=1).reshape((n_groups,) + values.shape[1:])


# --------------------------------------------------------------------------- the steady state on the batch path


@dataclass
class _Steady:
    """The launches of every member from its group's periodic steady state."""

    table: pd.DataFrame  #: the batch's table at the last round
    start: np.ndarray  #: (n, 3), K, each member's start
    peak_plate: np.ndarray  #: (n,), K, at the lasting lock
    reasons: np.ndarray  #: (n,) object, "" or why the member has no answer


def _steady_state(batch: LaunchBatch, weights, groups, interval, zones=None) -> _Steady:
    """Every member launched from its group's periodic steady state, ``interval`` s apart (Newton rounds of
    :func:`periodic_start` to :data:`TEMPERATURE_TOLERANCE`); ``zones`` (s) imposed, else searched."""
    vehicles = batch.vehicles
    n, n_groups = len(vehicles), int(groups.max()) + 1
    a_slip, b_slip = batch.stack.thermal_a_slipping, batch.stack.thermal_b_slipping
    a_cool, b_cool = batch.stack.thermal_a_cooling, batch.stack.thermal_b_cooling
    ambient = np.array([v.road.ambient_temperature for v in vehicles])
    first_of = np.unique(groups, return_index=True)[1]  # every group has members
    start = np.array([vehicles[i].thermal.initial_temperatures for i in first_of], dtype=float)
    guess = np.array([v.driver.initial_slip_time for v in vehicles])
    live = weights > 0
    failed = np.zeros(n_groups, dtype=bool)
    reasons = np.full(n, "", dtype=object)
    for _ in range(MAX_ROUNDS):
        run = batch.launch(start[groups], zones, guess)
        t = run.table
        reasons[:] = ""
        bad = ~t["sound"].to_numpy()
        reasons[bad] = [f"{s}: {e}" if e else s for s, e in zip(t["status"][bad], t["error"][bad])]
        long = ~bad & (run.end_time > interval)
        reasons[long] = [f"the launch lasts {d:.1f} s (slip and lock-up check), longer than the {interval:.4g} s "
                         f"interval" for d in run.end_time[long]]
        failed = np.bincount(groups, weights=(live & (reasons != "")).astype(float), minlength=n_groups) > 0
        rest = np.clip(interval - run.end_time, 0.0, None)
        phi_cool, gamma_cool = _transitions(a_cool, b_cool, rest)
        phi_slip, _ = _transitions(a_slip, b_slip, run.end_time)
        nxt = np.einsum("nij,nj->ni", phi_cool, run.end_temperatures) + gamma_cool[..., 1] * ambient[:, None]
        counted = live & ~failed[groups]
        new = periodic_start(start, np.where(counted[:, None], nxt, 0.0), phi_cool @ phi_slip,
                             np.where(counted, weights, 0.0), groups, n_groups)
        moved = np.max(np.abs(new - start), axis=1)
        guess = np.where(np.isfinite(t["slip_time_s"]), t["slip_time_s"], guess)
        if np.all(failed | (moved < TEMPERATURE_TOLERANCE)):
            break
        start = np.where(failed[:, None], start, new)
    else:
        for g in np.flatnonzero(~failed & (moved >= TEMPERATURE_TOLERANCE)):
            members = (groups == g) & (reasons == "")
            reasons[members] = (f"no periodic thermal steady state: the start temperatures still move by "
                                f"{moved[g]:.2g} K after {MAX_ROUNDS} rounds (the plate heats without bound)")
    peak = plate_temperature_at_lock(np.nan_to_num(run.end_temperatures, nan=CELSIUS),
                                     np.nan_to_num(run.end_time - run.lock_time), a_slip, b_slip, ambient)
    peak = np.where(np.isfinite(run.lock_time), peak, np.nan)
    return _Steady(table=t, start=start[groups], peak_plate=peak, reasons=reasons)


# --------------------------------------------------------------------------- life on a duty


@dataclass(frozen=True)
class _Lives:
    """Per vehicle: life (s) by its own law, by the wear law and by the life curve; the wear per second and
    per launch of each class; mean specific friction power (W/m²), extrapolated, refusal reason."""

    life_s: np.ndarray
    wear_life_s: np.ndarray
    curve_life_s: np.ndarray
    wear_rate: np.ndarray  #: m³ per second of operation (wear law)
    wear_per_launch: np.ndarray  #: (vehicles, classes), m³ (wear law)
    power: np.ndarray
    extrapolated: np.ndarray
    refused: list


def overheating_reason(peak_plate_temperature) -> str:
    """Why a duty whose plate passes the facing's degradation temperature has no life: the facing is
    destroyed by heat before the wear the life curve counts uses it up."""
    return (f"the pressure plate reaches {peak_plate_temperature - CELSIUS:.0f} degC at the lock, above the "
            f"facing's degradation temperature ({FACING_DEGRADATION_TEMPERATURE - CELSIUS:.0f} degC): the facing "
            f"burns before it wears out")


def _class_place(row) -> str:
    return (f"grade {row['grade'] * 100:.3g} %, {row['mass_kg'] / 1e3:.4g} t, "
            f"{row['ambient_K'] - CELSIUS:.3g} degC")


def allowance_of(vehicle: VehicleSpec) -> float:
    """The vehicle's wear allowance, m³ (:func:`clutchstudy.physics.life.wear_allowance`)."""
    c = vehicle.clutch
    return life.wear_allowance(c.faces, vehicle.life.rivet_allowance,
                               clutch.friction_area_per_face(c.outer_radius, c.inner_radius))


def _lives(vehicles, duty, classes, steady, raise_range_error=False) -> _Lives:
    """Each vehicle's life from its classes' energies and temperatures (``classes``: one frame per vehicle,
    in member order), by the wear law and by the life curve, and by the vehicle's own law (``life.law``).
    Under the curve law a power outside the curve (where it may not be extrapolated) is a refusal, or
    raised; under the wear law the curve's life is then NaN."""
    n, n_classes = len(vehicles), len(classes[0])
    energy = steady.table["energy_J"].to_numpy().reshape(n, n_classes)
    reasons = steady.reasons.reshape(n, n_classes)
    start = steady.start[:, 0].reshape(n, n_classes)
    peak = steady.peak_plate.reshape(n, n_classes)
    nan = lambda: np.full(n, np.nan)  # noqa: E731
    life_s, wear_life_s, curve_life_s, wear_rate, power = nan(), nan(), nan(), nan(), nan()
    per_launch = np.full((n, n_classes), np.nan)
    extrapolated, refused = np.zeros(n, dtype=bool), [None] * n
    for v, vehicle in enumerate(vehicles):
        rates = classes[v]["rate_per_s"].to_numpy()
        bad = np.flatnonzero((rates > 0) & (reasons[v] != ""))
        if bad.size:
            row = classes[v].iloc[bad[0]]
            more = f" (and {bad.size - 1} more classes)" if bad.size > 1 else ""
            refused[v] = f"class {bad[0] + 1} ({_class_place(row)}): {reasons[v][bad[0]]}{more}"
            continue
        counted = rates > 0
        area = clutch.friction_area(vehicle.clutch.outer_radius, vehicle.clutch.inner_radius, vehicle.clutch.faces)
        power[v] = duty_friction_power(rates, np.where(counted, energy[v], 0.0), area)
        per_launch[v] = np.where(counted, wear.launch_wear(np.where(counted, energy[v], 0.0), start[v],
                                                           np.where(np.isfinite(peak[v]), peak[v], start[v]),
                                                           wear.WearLaw.of(vehicle.life)), 0.0)
        wear_rate[v] = wear.duty_wear_rate(rates, per_launch[v])
        wear_life_s[v] = wear.wear_life(allowance_of(vehicle), wear_rate[v])
        try:
            curve_life_s[v], extrapolated[v] = life.clutch_life(
                power[v], life.cached_life_curve(vehicle.life.curve_file), vehicle.life.extrapolate)
        except life.LifeCurveRangeError as error:
            if vehicle.life.law == "curve":
                if raise_range_error:
                    raise
                refused[v] = str(error)
        life_s[v] = wear_life_s[v] if vehicle.life.law == "wear" else curve_life_s[v]
    return _Lives(life_s, wear_life_s, curve_life_s, wear_rate, per_launch, power, extrapolated, refused)


def duty_launch_vehicles(members, duty: DutySpec, launch) -> list:
    """The class members as the duty's ``launch`` launches them: a pedal driver at ``launches.engine_speed``
    (idle: :func:`clutchstudy.numerics.model.idle_launch_vehicles`; vehicle: the vehicle file's
    ``driver.launch_speed``; or the speed given); the automated launch as its TCU does
    (:func:`clutchstudy.numerics.model.launch_vehicles`, in the batch)."""
    if launch == automated.NAME or duty.engine_speed == "vehicle":
        return list(members)
    if duty.engine_speed == "idle":
        return idle_launch_vehicles(members)
    return [with_values(m, {"driver.launch_speed": duty.engine_speed}) for m in members]


def _members(vehicles, duty):
    """Each vehicle's classes and every vehicle x class member, the groups numbered across vehicles."""
    classes = [launch_classes(duty, v) for v in vehicles]
    members = duty_launch_vehicles([m for v, c in zip(vehicles, classes) for m in class_vehicles(v, c)], duty,
                                   _launch_of(vehicles, duty))
    n_groups = len(duty.payloads.values) * len(duty.ambients.values)
    groups = np.concatenate([c["group"].to_numpy() + k * n_groups for k, c in enumerate(classes)])
    return classes, members, groups, np.concatenate([_group_weights(c["share"].to_numpy(), c["group"].to_numpy())
                                                     for c in classes])


def _group_weights(shares, groups):
    """Each class's share within its group; equal weights in a group of zero share (whose classes are
    reported, not counted)."""
    total = np.bincount(groups, weights=shares)[groups]
    count = np.bincount(groups)[groups]
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(total > 0, shares / total, 1.0 / count)


def _launch_of(vehicles, duty):
    launches = {automated.launch_name(automated.launch_code(duty_launch(duty, v))) for v in vehicles}
    if len(launches) > 1:
        raise ValueError(f"the vehicles launch differently on this duty ({sorted(map(str, launches))}): "
                         f"give the duty a launches.profile")
    return launches.pop()


@dataclass(frozen=True)
class DutyPerformance:
    """What each of several vehicles achieves on one duty (:func:`duty_performance`)."""

    #: the life a target is held to, in the duty target's unit (h without a target): the B10 life under the
    #: wear law, the life curve's under the curve law; NaN where refused
    life: np.ndarray
    max_plate_temperature: np.ndarray  #: K, the hottest lasting lock of the vehicle's classes; NaN where refused
    ambient_temperature: np.ndarray  #: K, the duty's coolest air, the reference of a plate's temperature rise
    refusal: np.ndarray  #: object: "" or why the vehicle's life on the duty is refused


def duty_performance(vehicles, duty: DutySpec, *, threads=None, raise_range_error=False) -> DutyPerformance:
    """The life and the peak plate temperature on ``duty`` of each of many vehicles: one batch of every
    vehicle x launch class, each vehicle's (payload, ambient) groups at their own periodic steady state.

    Cheap enough to be called many times (a design search bisecting on a
    part, :mod:`clutchstudy.study.design`): the models of all members are built
    once and launched together.

    Parameters
    ----------
    vehicles : list of VehicleSpec
    duty : DutySpec
    threads : int, optional
        Numba threads (default all).
    raise_range_error : bool, default False
        Raise :class:`clutchstudy.physics.life.LifeCurveRangeError` for a vehicle whose power lies outside a
        life curve it may not extrapolate (as :func:`duty_life` does), instead of refusing its life.
    """
    vehicles = list(vehicles)
    classes, members, groups, weights = _members(vehicles, duty)
    launch = _launch_of(vehicles, duty)
    batch = LaunchBatch(members, launch, threads=threads)
    steady = _steady_state(batch, weights, groups, duty.interval)
    lives = _lives(vehicles, duty, classes, steady, raise_range_error)
    refused = np.array([reason or "" for reason in lives.refused], dtype=object)
    held = lives.life_s.copy()
    by_wear = [v for v, vehicle in enumerate(vehicles) if vehicle.life.law == "wear" and not refused[v]]
    if by_wear:
        varied = _at_driver_nodes(vehicles, duty, classes, batch, launch, steady, weights, groups, lives, threads)
        for v in by_wear:
            drawn = _samples(vehicles[v], varied, v, wear.DISTRIBUTION_SAMPLES)
            held[v] = wear.b_life(drawn, 10) if drawn.size else np.nan
    counted = np.concatenate([c["rate_per_s"].to_numpy() > 0 for c in classes]).reshape(len(vehicles), -1)
    peak = np.where(counted, steady.peak_plate.reshape(len(vehicles), -1), -np.inf).max(axis=1)
    return DutyPerformance(life=life_in(duty.target.unit if duty.target else "h", held, duty),
                           max_plate_temperature=np.where(refused == "", peak, np.nan),
                           ambient_temperature=np.full(len(vehicles), float(duty.ambients.values.min())),
                           refusal=refused)


def duty_lives(vehicles, duty: DutySpec, *, threads=None, reasons=None) -> np.ndarray:
    """The life a target is held to on ``duty`` for each of many vehicles (B10 under the wear law), in the
    target's unit (h without a target) (:func:`duty_performance`'s lives).

    Parameters
    ----------
    vehicles, duty, threads
        As for :func:`duty_performance`.
    reasons : list, optional
        Filled with one entry per vehicle: None, or why its life is refused
        (NaN in the result).

    Returns
    -------
    ndarray
        Life per vehicle in ``duty.target.unit`` ("km", "h" or "years"), NaN where refused.
    """
    performance = duty_performance(vehicles, duty, threads=threads)
    if reasons is not None:
        reasons[:] = [reason or None for reason in performance.refusal]
    return performance.life


@dataclass(frozen=True)
class DutyLife:
    """The clutch life of one vehicle on a duty (:func:`duty_life`).

    ``life`` is the typical driver's with the median clutch, by the vehicle's
    law (``law``); ``wear_life`` and ``curve_life`` are the same case by each
    law.  Under the wear law the life is a distribution over the fleet's
    drivers and clutches (``b_lives``), and the margin is taken against its
    B10 life.
    """

    vehicle: str  #: the vehicle's name
    duty: str  #: the duty's name
    launch: int | str  #: the pedal profile or "automated"
    interval_s: float
    classes: pd.DataFrame  #: one row per launch class
    law: str  #: "wear" or "curve": the law of ``life``, the band, the margin
    life_h: float  #: hours of operation
    life_km: float  #: NaN without an average speed
    life_years: float  #: NaN without operating hours a year
    life: float  #: in the target's unit (h without a target)
    unit: str  #: the unit of ``life`` and ``band``
    target: tuple | None  #: (value, unit), or None
    margin: float  #: B10 life (wear law; the life under the curve law) / target - 1 (NaN without a target)
    band: tuple  #: (low, high) life at the driver's timing exp(∓spread), in ``unit``
    extrapolated: bool  #: the duty's power lies outside the life curve
    mean_specific_friction_power: float  #: W/m²
    refused: str | None  #: why there is no life, else None
    facing_overheated: bool  #: some class's plate passes the facing's degradation temperature
    wear_life: float = float("nan")  #: in ``unit``, by the wear law
    curve_life: float = float("nan")  #: in ``unit``, by the paper's life curve (NaN outside it unless extrapolated)
    wear_rate_mm3_per_h: float = float("nan")  #: the duty's wear per hour of operation (wear law)
    #: B-lives of the wear law's distribution: {"B10": {"h": .., "km": .., "years": ..}, "B50": ...}
    b_lives: dict = dataclasses.field(default_factory=dict)
    #: the drawn lives of the distribution, h of operation (empty under the curve law or when refused)
    samples_h: np.ndarray = dataclasses.field(default_factory=lambda: np.array([]))

    @property
    def status(self) -> str:
        """``sound``, :data:`clutchstudy.numerics.limits.FACING_OVERHEATED`, or ``refused``."""
        if self.facing_overheated:
            return FACING_OVERHEATED
        return "refused" if self.refused is not None else "sound"

    def b_life(self, percent: int) -> float:
        """The B-life (``percent`` = 10 or 50) in ``unit``; NaN without a distribution."""
        return self.b_lives.get(f"B{percent}", {}).get(self.unit, float("nan"))

    def top_classes(self, count: int = TOP_CLASSES) -> pd.DataFrame:
        """The classes that wear the clutch most, by wear share."""
        return self.classes.nlargest(count, "wear_share_percent")

    def scalars(self) -> dict:
        """Everything but the class table and the samples, JSON-ready (the classes as records under
        ``classes``)."""
        start = self.classes["start_plate_temp_C"]
        return {
            "vehicle": self.vehicle, "duty": self.duty, "launch": self.launch, "interval_s": self.interval_s,
            "status": self.status, "sound": self.status == "sound",
            "refused": self.refused, "law": self.law, "life_h": self.life_h, "life_km": self.life_km,
            "life_years": self.life_years, "life": self.life, "unit": self.unit,
            "target": None if self.target is None else {"value": self.target[0], "unit": self.target[1]},
            "margin": self.margin, "margin_against": "B10" if self.law == "wear" else "life",
            "band": {"low": self.band[0], "high": self.band[1]},
            "distribution": self.b_lives,
            "wear_life": self.wear_life, "curve_life": self.curve_life,
            "wear_rate_mm3_per_h": self.wear_rate_mm3_per_h,
            "extrapolated": self.extrapolated,
            "mean_specific_friction_power_W_per_cm2": self.mean_specific_friction_power / 1e4,
            "start_plate_temp_C": {"min": float(start.min()), "max": float(start.max())},
            "max_plate_temp_C": float(self.classes["max_plate_temp_C"].max()),
            "facing_degradation_temp_C": FACING_DEGRADATION_TEMPERATURE - CELSIUS,
            "facing_overheated": self.facing_overheated,
            "classes": self.classes.to_dict(orient="records"),
        }


def _band_batch(batch, members, launch, central, multiplier, threads):
    """The batch and zones of the driver at ``multiplier`` x their timing: zones imposed on a pedal driver,
    the jerk limit divided by it for the automated clutch (its ramp to a given hold lasts ``multiplier``
    times as long)."""
    if launch == automated.NAME:
        scaled = [with_values(m, {"driver.launch_jerk": m.driver.launch_jerk / multiplier}) for m in members]
        return LaunchBatch(scaled, launch, threads=threads), None
    zones = central["zone_duration_s"].to_numpy() * multiplier
    return batch, np.where(np.isfinite(zones), zones, 1.0)


#: The driver timings (in spreads of the fleet's timing) at which a duty's thermal steady state is solved for
#: the band and the distribution; the distribution's drivers in between and beyond take ln(wear rate)
#: through these three (:func:`clutchstudy.physics.wear.driver_wear_rate`).
DRIVER_NODES = (-1.0, 0.0, 1.0)


def _at_driver_nodes(vehicles, duty, classes, batch, launch, steady, weights, groups, central, threads) -> dict:
    """The lives of every vehicle at each of :data:`DRIVER_NODES` (z -> :class:`_Lives`): a thermal steady state of
    the whole duty for each driver timing off the typical one (``central``, z = 0)."""
    members = batch.vehicles
    varied = {}
    for z in DRIVER_NODES:
        if z == 0.0:
            varied[z] = central
            continue
        other, zones = _band_batch(batch, members, launch, steady.table, np.exp(z * TYPICAL_SPREAD), threads)
        varied[z] = _lives(vehicles, duty, classes, _steady_state(other, weights, groups, duty.interval, zones))
    return varied


def _samples(vehicle, varied, v, samples) -> np.ndarray:
    """The wear law's lives (s) of vehicle ``v`` drawn over the fleet's drivers and clutches, from its wear rates
    at the driver nodes; empty where a rate is missing."""
    rates = np.array([varied[z].wear_rate[v] for z in DRIVER_NODES])
    if not np.all(np.isfinite(rates) & (rates > 0)):
        return np.array([])
    return wear.life_samples(allowance_of(vehicle), DRIVER_NODES, rates, vehicle.life.wear_scatter, samples)


def b_lives(samples_s, duty: DutySpec, percents=wear.B_PERCENTS) -> dict:
    """The B-lives of drawn lives (s of operation) in h, km and years (NaN where the duty lacks the
    conversion): {"B10": {"h": .., "km": .., "years": ..}, ...}."""
    values = np.atleast_1d(wear.b_life(samples_s, list(percents)))
    return {f"B{p}": {unit: float(life_in(unit, value, duty)) for unit in ("h", "km", "years")}
            for p, value in zip(percents, values)}


def duty_life(vehicle: VehicleSpec, duty: DutySpec, *, threads=None, samples=wear.DISTRIBUTION_SAMPLES) -> DutyLife:
    """The clutch life of ``vehicle`` on ``duty``, on the batch path (physics: the module's docstring).

    A duty some class of which (share above zero) cannot launch, is not
    sound, outlasts the interval or finds no thermal steady state is
    refused: ``refused`` names the class and the reason, the lives are NaN.
    A class whose plate passes the facing's degradation temperature refuses
    it too (status :data:`clutchstudy.numerics.limits.FACING_OVERHEATED`).

    Parameters
    ----------
    samples : int
        Lives drawn for the wear law's distribution (drivers x clutches).

    Raises
    ------
    clutchstudy.physics.life.LifeCurveRangeError
        Under the curve law, the duty's power lies outside the life curve and
        the vehicle file does not allow extrapolation.
    """
    classes, members, groups, weights = _members([vehicle], duty)
    table = classes[0]
    launch = _launch_of([vehicle], duty)
    batch = LaunchBatch(members, launch, threads=threads)
    steady = _steady_state(batch, weights, groups, duty.interval)
    central = _lives([vehicle], duty, classes, steady, raise_range_error=True)
    unit = duty.target.unit if duty.target else "h"
    law = vehicle.life.law
    life_s, power = float(central.life_s[0]), float(central.power[0])
    refused = central.refused[0]
    t = steady.table
    rates = table["rate_per_s"].to_numpy()
    energy = t["energy_J"].to_numpy()
    area = clutch.friction_area(vehicle.clutch.outer_radius, vehicle.clutch.inner_radius, vehicle.clutch.faces)
    allowance = allowance_of(vehicle)
    used = np.where(rates > 0, energy, 0.0)
    if law == "wear":
        per_launch = central.wear_per_launch[0]
        shares = rates * per_launch / central.wear_rate[0] if refused is None else np.full(len(table), np.nan)
    else:
        per_launch = wear_per_launch(allowance, energy, life_s, power, area)
        shares = energy_shares(rates, used) if refused is None else np.full(len(table), np.nan)
    classes_out = pd.DataFrame({
        "grade_percent": table["grade"] * 100.0, "mass_t": table["mass_kg"] / 1e3,
        "ambient_C": table["ambient_K"] - CELSIUS, "share": table["share"],
        "launches_per_hour": rates * SECONDS_PER_HOUR, "status": t["status"], "slip_time_s": t["slip_time_s"],
        "specific_energy_J_per_cm2": t["specific_energy_J_per_cm2"],
        "start_plate_temp_C": steady.start[:, 0] - CELSIUS, "start_flywheel_temp_C": steady.start[:, 1] - CELSIUS,
        "start_housing_temp_C": steady.start[:, 2] - CELSIUS, "max_plate_temp_C": steady.peak_plate - CELSIUS,
        "wear_share_percent": 100.0 * shares,
        "wear_per_launch_mm3": per_launch * 1e9,
        "reason": steady.reasons,
    })
    band, samples_s, distribution = (np.nan, np.nan), np.array([]), {}
    if refused is None:
        varied = _at_driver_nodes([vehicle], duty, classes, batch, launch, steady, weights, groups, central, threads)
        ends = [float(life_in(unit, varied[z].life_s[0], duty)) for z in (DRIVER_NODES[0], DRIVER_NODES[-1])]
        band = (float(np.nanmin(ends)), float(np.nanmax(ends))) if np.isfinite(ends).any() else band
        if law == "wear":
            samples_s = _samples(vehicle, varied, 0, samples)
            distribution = b_lives(samples_s, duty) if samples_s.size else {}
    value = float(life_in(unit, life_s, duty))
    target = None if duty.target is None else (duty.target.value, duty.target.unit)
    hot = (np.nan_to_num(steady.peak_plate, nan=0.0) > FACING_DEGRADATION_TEMPERATURE) & (rates > 0)
    if refused is None and hot.any():
        hottest = int(np.nanargmax(np.where(hot, steady.peak_plate, np.nan)))
        refused = f"class {hottest + 1} ({_class_place(table.iloc[hottest])}): " + overheating_reason(
            steady.peak_plate[hottest])
    against = distribution.get("B10", {}).get(unit, np.nan) if law == "wear" else value
    return DutyLife(
        vehicle=vehicle.name, duty=duty.name, launch=launch, interval_s=duty.interval, classes=classes_out,
        law=law, life_h=float(life_in("h", life_s, duty)), life_km=float(life_in("km", life_s, duty)),
        life_years=float(life_in("years", life_s, duty)), life=value, unit=unit, target=target,
        margin=float(against / target[0] - 1.0) if target else float("nan"), band=band,
        extrapolated=bool(central.extrapolated[0]), mean_specific_friction_power=power, refused=refused,
        facing_overheated=bool(hot.any()),
        wear_life=float(life_in(unit, central.wear_life_s[0], duty)),
        curve_life=float(life_in(unit, central.curve_life_s[0], duty)),
        wear_rate_mm3_per_h=float(central.wear_rate[0] * 1e9 * SECONDS_PER_HOUR),
        b_lives=distribution, samples_h=samples_s / SECONDS_PER_HOUR)
