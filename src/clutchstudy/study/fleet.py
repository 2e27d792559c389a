"""A fleet at a time: the clutch life of every truck of a fleet, and the clutches it replaces a year.

A fleet table (CSV, one row per truck, ``#`` starting a comment line) names
each truck's vehicle and duty and, optionally, its own values:

* ``truck``: the truck's name, unique in the table (it keys the truck's row of
  the lives, and a resumed run);
* ``vehicle``: a vehicle file (YAML) or a VECTO job (``.vecto``, imported as
  ``clutchstudy import-vecto`` does with its defaults:
  :func:`clutchstudy.vehicles.vecto.vehicle_file_text`);
* ``duty``: a duty file (YAML) or a VECTO driving cycle (``.vdri``, its
  launches counted as ``clutchstudy new-duty --from-cycle`` does:
  :func:`clutchstudy.study.mission.duty_text`);
* ``target`` (optional): the life wanted, as ``life --target-life`` takes it
  ("800000 km", "15000 h", "6 years"); empty for the duty's own;
* ``set`` (optional): one-off values of the truck, ``KEY=VALUE`` separated by
  ``;``: a number of the vehicle file as ``--set`` takes it
  (``vehicle.mass=36 t``), or a duty value of :data:`clutchstudy.study.duty.SETTABLE`
  (``usage.launches_per_distance=0.3 1/km``, ``usage.operating_hours_per_year=2400 h``),
  each checked as its file checks it.

Paths are relative to the fleet table's folder.  Each truck's life is
:func:`clutchstudy.study.duty.duty_life`'s, on the batch path, by its
vehicle's law (the wear law by default): B10 and B50 lives in km, h and years,
the margin of the B10 life on the target, the launch class that wears the
clutch most (the deciding one), the hottest plate.  A row whose inputs cannot
be used, or whose duty has no life (a class that cannot launch, a facing that
burns), is a row with its status and reason (:data:`STATUSES`); the other trucks
run.

**Replacements a year.**  A fleet long in service has clutches of every age:
each truck's clutch is replaced at the end of each life drawn from its
distribution (the wear law's 4000 lives of drivers x clutches; the one life of
the curve law), a stationary renewal process whose clock, the truck's
operating hours, runs H hours a year (the duty's ``operating_hours_per_year``,
km a year that x its average speed).  For such a process the expected
replacements in a year are exactly H / E[L] (:func:`replacements_per_year`)
and the chance of at least one is E[min(L, H)] / E[L]
(:func:`replacement_probability`; the two are equal where no life is shorter
than a year).  The trucks are independent (their drivers and clutches are
their own), so the number of trucks whose clutch is replaced next year is a
sum of independent yes-or-no draws, whose distribution
(:func:`count_distribution`, a Poisson-binomial) gives its quantiles
(:func:`fleet_replacements`).  A truck without hours a year, or without a
life, is left out of the count, and the count says so.

**The lives file** (:func:`run_fleet`).  Each finished truck is appended to it
as one line, written in one call and flushed to the disk
(:func:`clutchstudy.base.outputs.append_line`); the first finished truck of a
new file writes it whole, header included, by a rename.  An interrupted run
keeps every finished row; run again, it computes only the trucks the file
lacks (:func:`resumable_rows`), and once every truck has its row the file is
rewritten in the fleet table's order, so a resumed run ends with the same
file as an uninterrupted one, on one machine or a cluster.  A row is kept
when its truck is in the table with the same inputs as typed; a row whose
inputs changed, a bad-input row (its file may have been fixed) and an
unfinished last line are done again.  The numbers are written at the
precision they mean (:data:`clutchstudy.base.display.DIGITS` significant
digits; a temperature to the degree), so the file is the same whatever the
machine's last bits.

**On a cluster** (``workers`` or ``scheduler``): the trucks are the tasks of a
dask.distributed cluster, each a call of :func:`truck_row` on a worker (one
numba thread each), their rows written as they come in; the workers read the
files at the paths this process resolved.
"""
from __future__ import annotations

import contextlib
import csv
import functools
import io
import logging
import math
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from ..base.display import DIGITS, fixed, printable
from ..base.outputs import OutputError, append_line, write_atomically
from ..base.paths import UnreadableFile, read_text
from ..base.units import QuantityError
from ..physics.life import LifeCurveError, LifeCurveRangeError
from ..vehicles.vecto import VectoJobError, read_job, vehicle_file_text
from ..vehicles.vehicle import VehicleFileError, load_vehicle, load_vehicle_text, parse_yaml
from .duty import SCHEMA as DUTY_SCHEMA
from .duty import (
    SECONDS_PER_HOUR,
    DutyFileError,
    duty_from_document,
    duty_life,
    duty_sets,
    load_duty,
    parse_target,
    with_target,
)
from .mission import CycleFileError, duty_text, read_cycle
from .sweep import SweepError, parse_setting, with_settings

#: The fleet table's columns: those every table has, and those it may have.
REQUIRED_COLUMNS = ("truck", "vehicle", "duty")
OPTIONAL_COLUMNS = ("target", "set")
#: Largest fleet table read, bytes.
MAX_FLEET_BYTES = 16 * 2**20
#: Most trucks a fleet table may have (a fleet of a few thousand trucks is a large one).
MAX_TRUCKS = 100_000
#: What separates the one-off values of a truck's ``set`` cell.
SET_SEPARATOR = ";"

#: A row's status: a life (``sound``); no life because the plate passes the facing's degradation temperature
#: (:data:`clutchstudy.numerics.limits.FACING_OVERHEATED`) or a class of the duty has no sound launch
#: (``refused``); or the truck's inputs cannot be used (``invalid``).
STATUSES = ("sound", "facing_overheated", "refused", "invalid")
#: The columns of the lives file, in order: the truck's inputs as typed, then its results.
LIVES_COLUMNS = (
    "truck", "vehicle", "duty", "target", "set", "status", "law", "launch",
    "B10_km", "B50_km", "B10_h", "B50_h", "B10_years", "B50_years", "life_km", "life_h", "life_years",
    "target_life", "target_unit", "margin_percent", "meets_target", "deciding_class", "deciding_wear_share_percent",
    "max_plate_temp_C", "hours_per_year", "km_per_year", "replacement_probability", "replacements_per_year",
    "reason",
)
#: The columns of the inputs as typed, which a row is kept for on a resumed run.
INPUT_COLUMNS = LIVES_COLUMNS[:5]
#: Quantiles of the fleet's replacements next year.
REPLACEMENT_QUANTILES = (10, 50, 90)

#: The failures of a truck's inputs and of its life that make a row with its reason: a file that is missing or
#: wrong, a value out of its range, a life curve the duty's power lies outside.
ROW_FAILURES = (VehicleFileError, VectoJobError, CycleFileError, QuantityError, SweepError, LifeCurveError,
                LifeCurveRangeError)


class FleetTableError(ValueError):
    """A fleet table that cannot be read (exit 2): the message names the file, the line and the column."""

    def __init__(self, path, line, message):
        where = f"line {line}: " if line else ""
        super().__init__(f"{path}: {where}{message}")


@dataclass(frozen=True)
class Truck:
    """One row of a fleet table: the inputs as typed, and the folder their paths are relative to."""

    truck: str
    vehicle: str
    duty: str
    target: str
    set: str
    folder: str  #: absolute
    line: int  #: of the fleet table

    def path(self, typed) -> Path:
        """A path of the row, resolved against the fleet table's folder."""
        return Path(self.folder) / Path(typed).expanduser()

    def inputs(self) -> dict:
        """The inputs as typed, by column (:data:`INPUT_COLUMNS`)."""
        return {column: getattr(self, column) for column in INPUT_COLUMNS}


# --------------------------------------------------------------------------- the fleet table


def _text(path):
    """The fleet table's text: a regular file of at most :data:`MAX_FLEET_BYTES`, UTF-8 (a byte-order mark
    allowed, as spreadsheets write it)."""
    try:
        return read_text(path, MAX_FLEET_BYTES, "a fleet table")
    except UnreadableFile as error:
        raise FleetTableError(path, 0, str(error)) from None


def _cells(line, number, path):
    """The cells of one line of the table, stripped; a quoted cell must end on its line (one truck a line)."""
    try:
        return [cell.strip() for cell in next(csv.reader([line], strict=True))]
    except csv.Error as error:  # a quote left open is "unexpected end of data"
        raise FleetTableError(path, number, f"not a CSV line ({error}): {printable(line[:80])}") from None


def _header(cells, path, number):
    unknown = [c for c in cells if c not in REQUIRED_COLUMNS + OPTIONAL_COLUMNS]
    if unknown:
        raise FleetTableError(path, number, f"unknown column {printable(unknown[0])!r}; a fleet table has the "
                                            f"columns {', '.join(REQUIRED_COLUMNS)} and, optionally, "
                                            f"{', '.join(OPTIONAL_COLUMNS)}")
    for column in set(cells):
        if cells.count(column) > 1:
            raise FleetTableError(path, number, f"the column {column} is named twice")
    missing = [c for c in REQUIRED_COLUMNS if c not in cells]
    if missing:
        raise FleetTableError(path, number, f"no column {missing[0]} (expected the columns "
                                            f"{', '.join(REQUIRED_COLUMNS)} and, optionally, "
                                            f"{', '.join(OPTIONAL_COLUMNS)})")
    return cells


def read_fleet(path) -> tuple[Truck, ...]:
    """The trucks of a fleet table (format: the module's docstring), in its order.

    Raises
    ------
    FleetTableError
        The file cannot be read or is too large; no header or a header
        without a required column, with an unknown or a repeated one; a line
        with more or fewer cells than the header; a truck without a name, a
        name with control characters or given twice; no trucks, or more than
        :data:`MAX_TRUCKS`.
    """
    path = Path(path)
    folder = str(path.resolve().parent)
    header, trucks, seen = None, [], {}
    for number, line in enumerate(_text(path).splitlines(), start=1):
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        cells = _cells(line, number, path)
        if header is None:
            header = _header(cells, path, number)
            continue
        if len(cells) != len(header):
            raise FleetTableError(path, number, f"{len(cells)} cells for the {len(header)} columns of the header")
        row = dict(zip(header, cells))
        name = row["truck"]
        if not name or printable(name) != name:
            raise FleetTableError(path, number, f"truck: got {printable(name)!r}, expected a name of printable "
                                                f"characters (it keys the truck's row of the lives)")
        if name in seen:
            raise FleetTableError(path, number, f"truck {name!r} is also on line {seen[name]}; name each truck once")
        seen[name] = number
        trucks.append(Truck(name, row["vehicle"], row["duty"], row.get("target", ""), row.get("set", ""), folder,
                            number))
        if len(trucks) > MAX_TRUCKS:
            raise FleetTableError(path, number, f"more than {MAX_TRUCKS:,} trucks; split the fleet")
    if header is None or not trucks:
        raise FleetTableError(path, 0, "no trucks: expected a header line (truck,vehicle,duty,...) and a line per "
                                       "truck")
    return tuple(trucks)


def input_files(trucks) -> list:
    """Every file the trucks' rows name (that a lives file must not be)."""
    return [t.path(typed) for t in trucks for typed in (t.vehicle, t.duty) if typed]


# --------------------------------------------------------------------------- one truck


def _settings(truck):
    """The truck's one-off values: vehicle-file numbers (axes of :func:`clutchstudy.study.sweep.parse_setting`)
    and duty values (key -> text)."""
    vehicle, duty = [], {}
    for text in filter(None, (t.strip() for t in truck.set.split(SET_SEPARATOR))):
        key = text.partition("=")[0].strip()
        if key in DUTY_SCHEMA:
            if key in duty:
                raise SweepError(f"set {key}: given twice; set each value once")
            duty[key] = text.partition("=")[2].strip()
        else:
            vehicle.append(parse_setting(text, "set"))
    return vehicle, duty


def _vehicle(path):
    """The vehicle of a vehicle file, or of a VECTO job imported with ``import-vecto``'s defaults.

    A fleet names a few vehicle files for many trucks: a file is read once while it stays as it was (its
    size and modification time), the same frozen vehicle then serving each of its trucks.  A VECTO job is
    read every time: it names other files (.vveh, .veng, ...) whose changes its own stamp does not show.
    """
    if path.suffix.lower() == ".vecto":
        return load_vehicle_text(vehicle_file_text(read_job(path)), path.with_suffix(".yaml"))
    try:
        stat = path.stat()
    except OSError:
        return load_vehicle(path)  # the loader names what is wrong with the path
    return _file_vehicle(path, stat.st_size, stat.st_mtime_ns)


@functools.lru_cache(maxsize=64)
def _file_vehicle(path, size, modified_ns):
    """:func:`load_vehicle` of the file ``path`` as it is at that size and modification time."""
    return load_vehicle(path)


def _duty(path, settings):
    """The duty of a duty file, or of a VECTO driving cycle counted as ``new-duty --from-cycle`` counts it."""
    if path.suffix.lower() == ".vdri":
        return duty_from_document(parse_yaml(duty_text(read_cycle(path)), path, DutyFileError), path, settings)
    return load_duty(path, settings)


def truck_inputs(truck: Truck):
    """The truck's vehicle and duty, with its one-off values and its target.

    Raises
    ------
    One of :data:`ROW_FAILURES`
        Naming the file or the value.
    """
    if not truck.vehicle or not truck.duty:
        raise SweepError(f"{'vehicle' if not truck.vehicle else 'duty'}: empty; name a file")
    vehicle_settings, duty_settings = _settings(truck)
    duty = _duty(truck.path(truck.duty), duty_settings)
    owned = [(a.key, duty_sets(duty)[a.key]) for a in vehicle_settings if a.key in duty_sets(duty)]
    if owned:
        raise SweepError(f"set {owned[0][0]}: the duty sets it for every launch ({owned[0][1]}); set a duty value "
                         f"or give the truck a duty of its own")
    vehicle = with_settings(_vehicle(truck.path(truck.vehicle)), vehicle_settings, "set")
    if truck.target:
        duty = with_target(duty, parse_target(truck.target, duty, "target"))
    return vehicle, duty


def _number(value, digits=DIGITS) -> str:
    """A number as the lives file records it: ``digits`` significant digits, empty for NaN."""
    value = float(value)
    if math.isnan(value):
        return ""
    return format(float(f"{value:.{digits}g}"), "g")


def replacements_per_year(lives_h, hours_per_year):
    """Expected clutch replacements a year of a truck whose lives (h of operation) are drawn from ``lives_h``,
    its clutch of unknown age (a stationary renewal process): H / E[L].

    Parameters
    ----------
    lives_h : array_like
        Lives of the truck's clutches, h of operation.
    hours_per_year : float
        The truck's operating hours a year, H.
    """
    return hours_per_year / np.mean(np.asarray(lives_h, dtype=float))


def replacement_probability(lives_h, hours_per_year):
    """Chance that a truck's clutch is replaced within a year, its age unknown (a stationary renewal process):
    E[min(L, H)] / E[L], the share of a life's hours within H of its end (:func:`replacements_per_year`'s
    H / E[L] where every life is longer than H).

    Parameters
    ----------
    lives_h, hours_per_year
        As for :func:`replacements_per_year`.
    """
    lives = np.asarray(lives_h, dtype=float)
    return np.mean(np.minimum(lives, hours_per_year)) / np.mean(lives)


def _row(truck, vehicle, duty, result) -> dict:
    """The lives file's row of a truck with a result of :func:`clutchstudy.study.duty.duty_life`."""
    row = dict.fromkeys(LIVES_COLUMNS, "") | truck.inputs()
    row.update(status=result.status, law=result.law, launch=str(result.launch))
    if result.target is not None:
        row.update(target_life=_number(result.target[0]), target_unit=result.target[1])
    if result.refused is not None:
        return row | {"reason": printable(result.refused)}
    for name, lives in result.b_lives.items():
        row.update({f"{name}_{unit}": _number(value) for unit, value in lives.items()})
    row.update(life_km=_number(result.life_km), life_h=_number(result.life_h), life_years=_number(result.life_years))
    if result.target is not None:
        row.update(margin_percent=_number(100.0 * result.margin), meets_target=str(bool(result.margin >= 0.0)))
    top = result.top_classes(1).iloc[0]
    row.update(deciding_class=f"class {top.name + 1} (grade {top.grade_percent:.3g} %, {top.mass_t:.4g} t, "
                              f"{top.ambient_C:.3g} degC)",
               deciding_wear_share_percent=_number(top.wear_share_percent),
               max_plate_temp_C=fixed(result.classes["max_plate_temp_C"].max()))
    hours = duty.operating_time_per_year / SECONDS_PER_HOUR
    if math.isfinite(hours):
        lives_h = result.samples_h if result.samples_h.size else np.array([result.life_h])
        row.update(hours_per_year=_number(hours), km_per_year=_number(hours * duty.average_speed * 3.6),
                   replacement_probability=_number(replacement_probability(lives_h, hours)),
                   replacements_per_year=_number(replacements_per_year(lives_h, hours)))
    return row


def truck_row(truck: Truck, threads=None) -> dict:
    """The lives file's row of one truck (column -> text, :data:`LIVES_COLUMNS`): its life on its duty, or its
    status and the reason it has none.

    Parameters
    ----------
    truck : Truck
    threads : int, optional
        Numba threads of its batch (default all; one on a cluster's worker).
    """
    try:
        vehicle, duty = truck_inputs(truck)
        result = duty_life(vehicle, duty, threads=threads)
    except ROW_FAILURES as error:
        return dict.fromkeys(LIVES_COLUMNS, "") | truck.inputs() | {"status": "invalid",
                                                                    "reason": printable(str(error))}
    return _row(truck, vehicle, duty, result)


# --------------------------------------------------------------------------- the lives file


def _line(row) -> str:
    """One row of the lives file as a line of CSV (its text cells hold no line break: :func:`printable`)."""
    buffer = io.StringIO()
    csv.writer(buffer, lineterminator="").writerow([row[c] for c in LIVES_COLUMNS])
    return buffer.getvalue()


def lives_text(rows) -> str:
    """The lives file of ``rows``: the header, then a line per row."""
    return "\n".join([",".join(LIVES_COLUMNS)] + [_line(row) for row in rows]) + "\n"


@dataclass(frozen=True)
class Resumed:
    """What an existing lives file holds for a run (:func:`resumable_rows`)."""

    rows: dict  #: truck -> row (the last row of each truck), in the file's order
    kept: frozenset  #: the trucks whose rows the run keeps
    whole: bool  #: the file ends with a finished line (else its last line is dropped before the run appends)


def resumable_rows(path, trucks, option="--out") -> Resumed:
    """The rows of the lives file ``path`` a run of ``trucks`` keeps (the module's docstring); an empty
    :class:`Resumed` where there is no file.

    Raises
    ------
    clutchstudy.base.outputs.OutputError
        The file is not a lives file (its header differs) or is another fleet's (a truck not in ``trucks``):
        it is replaced only with ``force``.
    """
    path = Path(path)
    if not path.exists():
        return Resumed({}, frozenset(), True)
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as error:
        raise OutputError(f"{option} {path}: exists and cannot be read as a lives file ({error}); pass --force to "
                          f"replace it") from None
    lines = text.split("\n")
    whole = text.endswith("\n")
    lines = lines[:-1]  # after the last newline: empty, or an unfinished line
    if not lines or lines[0] != ",".join(LIVES_COLUMNS):
        raise OutputError(f"{option} {path}: exists and is not a lives file of `clutchstudy fleet` (its header "
                          f"differs); name another file, or pass --force to replace it")
    names = {t.truck: t for t in trucks}
    rows = {}
    for line in lines[1:]:
        cells = next(csv.reader([line]), [])
        if len(cells) != len(LIVES_COLUMNS):
            raise OutputError(f"{option} {path}: a line of {len(cells)} cells, expected {len(LIVES_COLUMNS)}: it is "
                              f"not a lives file of `clutchstudy fleet`; pass --force to replace it")
        row = dict(zip(LIVES_COLUMNS, cells))
        if row["truck"] not in names:
            raise OutputError(f"{option} {path}: holds truck {row['truck']!r}, which the fleet table does not: it is "
                              f"another fleet's lives; name another file, or pass --force to replace it")
        rows.pop(row["truck"], None)  # the last row of a truck is its row
        rows[row["truck"]] = row
    kept = frozenset(name for name, row in rows.items()
                     if row["status"] != "invalid" and all(row[c] == v for c, v in names[name].inputs().items()))
    return Resumed(rows, kept, whole)


@dataclass(frozen=True)
class FleetRun:
    """A run of :func:`run_fleet`."""

    rows: list  #: every truck's row, in the fleet table's order
    computed: int  #: trucks this run computed
    resumed: int  #: trucks whose rows it kept from the file


def _computed(trucks, client):
    """Each truck's row as it is done: in turn in this process, or on the client's cluster."""
    if client is None:
        for truck in trucks:
            yield truck_row(truck)
        return
    from distributed import as_completed
    futures = client.map(truck_row, trucks, threads=1, pure=False)
    for future in as_completed(futures):
        yield future.result()


@contextlib.contextmanager
def connected(workers=None, scheduler=None):
    """A dask.distributed client of a new local cluster of ``workers`` processes, or of the cluster whose
    scheduler is at the address ``scheduler`` (None for neither: the run stays in this process); each local
    worker runs one truck at a time; the client, and a local cluster, closed on the way out.

    Raises
    ------
    OSError
        The scheduler cannot be reached (distributed's timeout, 30 s by default).
    """
    if workers is None and scheduler is None:
        yield None
        return
    from distributed import Client, LocalCluster
    with contextlib.ExitStack() as stack:
        if scheduler is None:
            # the workers' warnings (a task cancelled by Ctrl-C) are not the command's: errors only
            scheduler = stack.enter_context(LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                                                         dashboard_address=None, silence_logs=logging.ERROR))
        yield stack.enter_context(Client(scheduler))


def run_fleet(trucks, out, *, force=False, client=None, on_row=None) -> FleetRun:
    """Every truck's row in the lives file ``out``, resumed from what it holds (the module's docstring).

    Parameters
    ----------
    trucks : sequence of Truck
    out : path-like
        The lives file (checked by the caller: :func:`clutchstudy.base.outputs.check_output`).
    force : bool
        Compute every truck again: the file's rows are replaced by the first row this run finishes.
    client : distributed.Client, optional
        Run the trucks on its cluster (:func:`connected`); default in this process.
    on_row : callable, optional
        ``on_row(row, done, total)`` after each row this run computes is written.

    Raises
    ------
    clutchstudy.base.outputs.OutputError
        ``out`` is not a lives file of this fleet and ``force`` is not given (:func:`resumable_rows`).
    """
    out = Path(out)
    resumed = Resumed({}, frozenset(), True) if force else resumable_rows(out, trucks)
    rows = {name: resumed.rows[name] for name in resumed.kept}
    todo = [t for t in trucks if t.truck not in resumed.kept]
    # The first row of a new file, of --force, or after an unfinished last line writes the whole file.
    rewrite = force or not out.exists() or not resumed.whole
    written = list(resumed.rows.values()) if not force else []
    computed = 0
    for row in _computed(todo, client):
        if rewrite:
            write_atomically(out, lambda tmp, rows=written + [row]: Path(tmp).write_text(lives_text(rows),
                                                                                         encoding="utf-8"))
            rewrite = False
        else:
            append_line(out, _line(row))
        rows[row["truck"]] = row
        computed += 1
        if on_row is not None:
            on_row(row, len(rows), len(trucks))
    ordered = [rows[t.truck] for t in trucks]
    text = lives_text(ordered)
    if out.read_text(encoding="utf-8") != text:
        write_atomically(out, lambda tmp: Path(tmp).write_text(text, encoding="utf-8"))
    return FleetRun(ordered, computed, len(resumed.kept))


# --------------------------------------------------------------------------- the fleet's numbers


#: Columns of the lives table that hold numbers (the others are text).
NUMBER_COLUMNS = tuple(c for c in LIVES_COLUMNS if c.startswith(("B10", "B50", "life_")) or c in (
    "target_life", "margin_percent", "deciding_wear_share_percent", "max_plate_temp_C", "hours_per_year",
    "km_per_year", "replacement_probability", "replacements_per_year"))


def lives_table(rows) -> pd.DataFrame:
    """The rows of a lives file (column -> text) as a table, its numbers as floats (NaN where empty)."""
    table = pd.DataFrame(list(rows), columns=list(LIVES_COLUMNS))
    for column in NUMBER_COLUMNS:
        table[column] = pd.to_numeric(table[column].replace("", np.nan))
    return table


def read_lives(path) -> pd.DataFrame:
    """The lives file ``path`` as :func:`lives_table` gives it."""
    with open(path, newline="", encoding="utf-8") as stream:
        return lives_table(csv.DictReader(stream))


def fleet_lives(trucks) -> pd.DataFrame:
    """Every truck's life, in this process, as :func:`lives_table` gives it (no file written).

    Parameters
    ----------
    trucks : sequence of Truck or path-like
        The trucks, or a fleet table (:func:`read_fleet`).
    """
    if isinstance(trucks, (str, os.PathLike)):
        trucks = read_fleet(trucks)
    return lives_table(truck_row(t) for t in trucks)


def count_distribution(probabilities) -> np.ndarray:
    """The distribution of the number of independent events of chances ``probabilities`` (a Poisson-binomial):
    element k is the chance of exactly k."""
    distribution = np.array([1.0])
    for p in np.asarray(probabilities, dtype=float):
        distribution = np.append(distribution * (1.0 - p), 0.0) + np.append(0.0, distribution * p)
    return distribution


def fleet_replacements(table: pd.DataFrame, quantiles=REPLACEMENT_QUANTILES) -> dict:
    """The fleet's clutch replacements next year (the module's docstring), from a lives table.

    Returns
    -------
    dict
        ``trucks`` counted (those with a life and hours a year) and ``left_out``; ``expected_trucks``, the
        mean number of trucks whose clutch is replaced, and its quantiles ``q10``, ``q50``, ``q90`` (the
        least count reached with that chance); ``expected_replacements``, clutches a year (above the trucks
        where a life is shorter than a year).
    """
    counted = table["replacement_probability"].notna()
    p = table.loc[counted, "replacement_probability"].to_numpy()
    cumulative = np.cumsum(count_distribution(p))
    return {"trucks": int(counted.sum()), "left_out": int((~counted).sum()),
            "expected_trucks": float(p.sum()),
            **{f"q{q}": int(np.searchsorted(cumulative, q / 100.0)) for q in quantiles},
            "expected_replacements": float(table.loc[counted, "replacements_per_year"].sum())}


def first_to_wear_out(table: pd.DataFrame, count=5) -> pd.DataFrame:
    """The ``count`` trucks with a life whose clutches wear out first: by B10 life in years (the life where the
    duty gives no years, or the law no distribution), shortest first."""
    years = table["B10_years"].fillna(table["life_years"])
    ranked = table.assign(_years=years)[table["status"] == "sound"].sort_values(["_years", "truck"])
    return ranked.drop(columns="_years").head(count)
