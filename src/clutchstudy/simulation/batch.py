"""Many drive-offs in one call: vehicles x profiles x parameter values.

Each batch member is one vehicle (e.g. a copy with one parameter changed by
:func:`clutchstudy.vehicles.vehicle.with_values`) launched with one pedal
profile, or by the automated clutch (:mod:`clutchstudy.physics.automated`: one run,
no zone search).  The members' models are built together
(:func:`clutchstudy.numerics.model.build_model_stack`) into one
:class:`~clutchstudy.numerics.integrator.KernelInputs` bundle, and a numba ``prange``
loop (:func:`clutchstudy.numerics.integrator.integrate_members`)
hands each thread a chunk of members, each integrated by the single
drive-off's own kernel, :func:`clutchstudy.numerics.integrator.integrate_driveoff`.

The members are solved by the single drive-off's own path
(:func:`clutchstudy.simulation.driveoff.solve_launches`, of which a single drive-off
is a batch of one): the driver's modulation zone
(:class:`clutchstudy.simulation.driveoff.ReleaseSearch`) is searched for the whole
batch at once, in each round every member still searching integrating once
with its current zone, and the driver backs off where the wheels spin.

By default the batch trades a little accuracy for speed (:data:`BATCH_STEP`,
:data:`HOLD_STEP`, the presolve of :data:`clutchstudy.simulation.driveoff.PRESOLVE_FACTOR`) and stays within
0.1 % of :func:`clutchstudy.simulation.driveoff.simulate_driveoff`; with
:data:`SINGLE_DRIVEOFF_NUMERICS` a member repeats it bit for bit (the same
step, every step of the lock-up check, the same sequence of zones).
"""
from __future__ import annotations

import functools
import time
from dataclasses import dataclass

import numpy as np
import pandas as pd

from ..base.parameters import VehicleSpec
from ..numerics import limits
from ..numerics.integrator import OUT
from ..numerics.model import DEFAULT_STEP, DriveOffModel, build_model_stack, launch_vehicles
from ..physics import automated, clutch, life
from ..physics.automated import AUTOMATED
from ..physics.thermal import CELSIUS
from .cycle import cycle_loop, cycle_wear
from .driveoff import (
    SOUND_STATUSES,
    STATUSES,
    Numerics,
    Starts,
    simulate_driveoff,
    solve_launches,
)

#: Integration step of the batch, s: twice the single drive-off's
#: (:data:`clutchstudy.numerics.model.DEFAULT_STEP`), which halves the work of a sweep.
#: The error falls with the square of the step, so slip times and energies
#: stay within the 0.1 % the batch must match (tests/test_batch.py measures it
#: for both trucks, cold and hot; ``clutchstudy bench`` prints the largest deviation).
BATCH_STEP = 4.0e-3

#: Step of the lock-up check once the clutch is locked and the pedal fully
#: up, s.  Locked, the driveline and engine turn as one linear system, so the
#: check advances with its exact matrices over several steps at once and only
#: a long step whose end breaks the lock is redone step by step.  16 ms is
#: 1 % of the slowest locked mode's period (1.5 s for the reference truck),
#: whose swing is what breaks a lock.
HOLD_STEP = 16.0e-3

#: Options that make the batch repeat :func:`clutchstudy.simulation.driveoff.simulate_driveoff`
#: bit for bit (the single drive-off's step, every step of the lock-up
#: check, no presolve, so the same sequence of zones).  The book's analyses
#: use them, so that their base cases are Table 1's numbers.
SINGLE_DRIVEOFF_NUMERICS = {"step": DEFAULT_STEP, "hold_step": None, "presolve": False}

#: The batch's statuses: the drive-off's (:data:`clutchstudy.simulation.driveoff.STATUSES`) and the launch that fails.
BATCH_STATUSES = {
    **STATUSES,
    "cannot_launch": "the truck cannot launch: the road load at rest exceeds the adhesion or the engine, or the "
                     "engine stalls at every zone tried (the member's ``error`` says which)",
}

#: The physical limits as result columns: column -> name in :data:`clutchstudy.numerics.limits.LIMITS`.
LIMIT_COLUMNS = {
    "peak_traction_over_adhesion": "traction_over_adhesion",
    "peak_drive_shaft_shear_stress_MPa": "drive_shaft_shear_stress",
    "peak_jerk_m_per_s3": "jerk",
    "min_engine_speed_rpm": "minimum_engine_speed",
    "max_engine_speed_rpm": "maximum_engine_speed",
}

#: Columns of the table :func:`batch_driveoffs` returns.
RESULT_COLUMNS = ("profile", "status", "sound", "zone_duration_s", "slip_time_s", "energy_J",
                  "specific_energy_J_per_cm2", "lock_speed_ratio", *LIMIT_COLUMNS, "limits_exceeded",
                  "iterations", "presolve_iterations", "error")


def _distinct(vehicles):
    """The distinct vehicle objects of ``vehicles`` and, per member, its index among them."""
    index, distinct = {}, []
    for v in vehicles:
        if id(v) not in index:
            index[id(v)] = len(distinct)
            distinct.append(v)
    return distinct, np.array([index[id(v)] for v in vehicles], dtype=np.int64)


def _model_stack(vehicles, profiles, step, models=None) -> DriveOffModel:
    """The members' model: ``models`` concatenated, or built once per distinct vehicle object and launch and
    shared (an automated launch's vehicle is :func:`clutchstudy.numerics.model.launch_vehicle`)."""
    if models is not None:
        return DriveOffModel.concatenate(models)
    keys = [(id(v), code == AUTOMATED) for v, code in zip(vehicles, profiles)]
    firsts = dict(zip(keys, zip(vehicles, profiles)))  # one member per distinct vehicle and launch
    seen = dict(zip(firsts, launch_vehicles([v for v, _ in firsts.values()],
                                            [automated.launch_name(code) for _, code in firsts.values()])))
    distinct, index = _distinct([seen[key] for key in keys])
    stack = build_model_stack(distinct, step)
    return stack if len(distinct) == len(vehicles) else stack.take(index)


def _broadcast(values, n, name, dtype=float):
    values = np.asarray(values, dtype=dtype)
    if values.ndim == 0:
        return np.full(n, values)
    if values.shape[0] != n:
        raise ValueError(f"{name} has {values.shape[0]} entries for {n} vehicles: give one or one per vehicle")
    return values.copy()


def _initial_temperatures(vehicles, temperatures):
    if temperatures is None:
        return np.array([v.thermal.initial_temperatures for v in vehicles], dtype=float)
    t = np.asarray(temperatures, dtype=float)
    if t.shape == (3,):
        return np.tile(t, (len(vehicles), 1))
    if t.shape != (len(vehicles), 3):
        raise ValueError(f"temperatures must have shape (3,) or ({len(vehicles)}, 3), got {t.shape}")
    return t.copy()


def _limit_columns(values, n):
    """The limits as result columns and, per member, the names of the limits it exceeds ("" for none;
    a launch that fails has none)."""
    exceeded = [[] for _ in range(n)]
    for name, (value, limit) in values.items():
        for i in np.flatnonzero(np.broadcast_to(limits.exceeds(name, value, limit), n)):
            exceeded[i].append(name)
    columns = {column: np.broadcast_to(values[name][0], n).astype(float) for column, name in LIMIT_COLUMNS.items()}
    return columns, np.array([" ".join(e) for e in exceeded], dtype=object)


def _check_profiles(profiles, n):
    """Every member's launch code (:func:`clutchstudy.physics.automated.launch_code`), one for each of ``n``."""
    given = np.asarray(profiles, dtype=object)
    codes = np.array([automated.launch_code(p) for p in given.ravel()], dtype=np.int64).reshape(given.shape)
    return _broadcast(codes, n, "profiles", dtype=np.int64)


def _check_vehicles(vehicles):
    vehicles = list(vehicles)
    if not vehicles or not all(isinstance(v, VehicleSpec) for v in vehicles):
        raise TypeError("vehicles must be a non-empty list of VehicleSpec")
    return vehicles


def batch_driveoffs(vehicles, profiles, temperatures=None, zone_durations=None, initial_guess=None,
                    threads=None, models=None, step: float = BATCH_STEP, hold_step: float | None = HOLD_STEP,
                    presolve: bool = True, reading: str = "fixed_point") -> pd.DataFrame:
    """Drive-offs of many vehicle/profile members, in parallel.

    Parameters
    ----------
    vehicles : list of VehicleSpec
        One per member.  Members given the same object share one model
        (building costs a few ms).
    profiles : int, str or list of them
        Pedal profile (1, 2, 3) or "automated" of each member, or one for all.
    temperatures : array_like, shape (3,) or (n, 3), optional
        Plate, flywheel, housing temperatures at the start, K; default each
        vehicle's initial temperatures (Eq. 34).
    zone_durations : float or array_like, optional
        Impose the modulation zones, s: each member integrates once with its
        zone (status ``imposed_zone``, ``iterations`` 1), like
        ``simulate_driveoff(..., zone_duration=)``.  Default: the driver's
        zone max(τ_min, τ*) (:class:`clutchstudy.simulation.driveoff.ReleaseSearch`).
    initial_guess : float or array_like, optional
        First zone of the search, s; default each vehicle's ``driver.initial_slip_time``.
    threads : int, optional
        Numba threads; default all (``numba.get_num_threads()``).
    models : list of DriveOffModel, optional
        Prebuilt models whose members, in order, are the members (e.g. a
        model with a changed field for a what-if study); default built from
        ``vehicles``.
    step : float
        Integration step of the models built here, s (default
        :data:`BATCH_STEP`; ``clutchstudy.numerics.model.DEFAULT_STEP`` is the single drive-off's).
    hold_step : float or None
        Step of the lock-up check once the clutch is locked and the pedal
        fully up, s (default :data:`HOLD_STEP`); None checks every step, as
        the single drive-off does.
    presolve : bool
        Search on a coarse step first (:data:`~clutchstudy.simulation.driveoff.PRESOLVE_FACTOR`) and start the
        search on the batch step from its zone with a tight bracket.  With
        :data:`SINGLE_DRIVEOFF_NUMERICS` (2 ms step, every step checked, no
        presolve) a member repeats :func:`~clutchstudy.simulation.driveoff.simulate_driveoff` bit for bit.
    reading : {"fixed_point", "common_release"}
        How the profiles are read (:data:`clutchstudy.simulation.driveoff.READINGS`).

    Returns
    -------
    pandas.DataFrame
        One row per member, in input order (:data:`RESULT_COLUMNS`):
        ``profile``, ``status`` (:data:`BATCH_STATUSES`), ``sound``,
        ``zone_duration_s`` (the driver's zone), ``slip_time_s``, ``energy_J``,
        ``specific_energy_J_per_cm2`` (Eq. 35), ``lock_speed_ratio`` (vehicle
        speed at the lasting lock over the speed the engine speed implies
        through the gears), the physical limits (:data:`LIMIT_COLUMNS`, see
        :mod:`clutchstudy.numerics.limits`) and ``limits_exceeded`` (their names,
        space-separated), ``iterations`` (runs on the batch step),
        ``presolve_iterations`` (runs on the coarse step) and ``error`` (why
        a launch fails, the single drive-off's LaunchError text, else "").
        A launch that fails has NaN results.
    """
    return LaunchBatch(vehicles, profiles, threads=threads, models=models, step=step, hold_step=hold_step,
                       presolve=presolve, reading=reading).launch(temperatures, zone_durations, initial_guess).table


@dataclass(frozen=True)
class Launches:
    """One launch of every member of a :class:`LaunchBatch`: the result table and the run's ends."""

    table: pd.DataFrame  #: :func:`batch_driveoffs`' table
    lock_time: np.ndarray  #: s, when the clutch locked for good (NaN for a launch that fails)
    end_time: np.ndarray  #: s, end of the drive-off (its lock-up check), NaN for a launch that fails
    end_temperatures: np.ndarray  #: (n, 3), plate, flywheel, housing at the end, K (NaN for a launch that fails)


class LaunchBatch:
    """Members' models built once, launched as often as asked from other start temperatures.

    :func:`batch_driveoffs` is one launch of a batch; a study that launches
    the same members again and again (a duty's periodic thermal steady
    state, :mod:`clutchstudy.study.duty`) builds the models once here.
    Parameters as :func:`batch_driveoffs`.
    """

    def __init__(self, vehicles, profiles, threads=None, models=None, step: float = BATCH_STEP,
                 hold_step: float | None = HOLD_STEP, presolve: bool = True, reading: str = "fixed_point"):
        self.vehicles = _check_vehicles(vehicles)
        self.profiles = _check_profiles(profiles, len(self.vehicles))
        self.stack = _model_stack(self.vehicles, self.profiles, step, models)
        self.numerics = Numerics(self.stack, hold_step)
        self.threads = threads
        self.presolve = presolve
        self.reading = reading

    def launch(self, temperatures=None, zone_durations=None, initial_guess=None) -> Launches:
        """Every member launched once from ``temperatures`` (K, shape (3,) or (n, 3); default each vehicle's
        Eq. 34), with the driver's zone searched from ``initial_guess`` (s) or ``zone_durations`` imposed (s)."""
        vehicles, n = self.vehicles, len(self.vehicles)
        temps = _initial_temperatures(vehicles, temperatures)
        zones = None if zone_durations is None else _broadcast(zone_durations, n, "zone_durations")
        guess = [v.driver.initial_slip_time for v in vehicles] if initial_guess is None else initial_guess
        first = _broadcast(guess, n, "initial_guess")
        if np.any(~(first > 0)) or (zones is not None and np.any(~(zones > 0))):
            raise ValueError("zone durations and initial guesses must be positive")
        starts = Starts(self.profiles, temps, first, np.full(n, np.nan) if zones is None else zones)
        outcome = solve_launches(self.numerics, starts, self.reading, self.threads, self.presolve)
        s = outcome.summary
        return Launches(table=_table(self.stack, self.profiles, outcome),
                        lock_time=s[:, OUT["lock_time_s"]].copy(), end_time=s[:, OUT["end_time_s"]].copy(),
                        end_temperatures=s[:, OUT["end_plate_temp_K"]:OUT["end_housing_temp_K"] + 1].copy())


def _table(stack, profiles, outcome):
    """The result table of :func:`batch_driveoffs`."""
    s = outcome.summary
    columns, exceeded = _limit_columns(outcome.limit_values, len(stack))
    energy = s[:, OUT["energy_J"]]
    return pd.DataFrame({
        "profile": automated.launch_names(profiles),
        "status": outcome.status,
        "sound": np.isin(outcome.status, SOUND_STATUSES),
        "zone_duration_s": outcome.zone,
        "slip_time_s": s[:, OUT["slip_time_s"]],
        "energy_J": energy,
        "specific_energy_J_per_cm2": clutch.specific_energy(energy, stack.friction_area) / 1e4,
        "lock_speed_ratio": s[:, OUT["lock_wheel_speed_rad_s"]] / s[:, OUT["lock_engine_speed_rad_s"]],
        **columns,
        "limits_exceeded": exceeded,
        "iterations": outcome.iterations,
        "presolve_iterations": outcome.presolve_iterations,
        "error": outcome.error,
    }, columns=list(RESULT_COLUMNS))


@dataclass
class BatchCycles:
    """Duty cycles of many members (see :func:`batch_cycles`)."""

    summary: pd.DataFrame  #: one row per member
    drive_offs: pd.DataFrame  #: one row per member and drive-off


def batch_cycles(vehicles, profiles, drive_offs: int, interval: float, initial_temperatures=None,
                 zone_durations=None, extrapolate=None, threads=None, models=None, step: float = BATCH_STEP,
                 hold_step: float | None = HOLD_STEP, presolve: bool = True,
                 reading: str = "fixed_point") -> BatchCycles:
    """K drive-offs ``interval`` s apart for every member, the members in parallel.

    The batch counterpart of :func:`clutchstudy.simulation.cycle.run_cycle`, through
    the same loop (:func:`clutchstudy.simulation.cycle.cycle_loop`): per member a
    drive-off (the zone search started from the previous drive-off's
    answer), cooling with the cooling conductances until the next start, the
    friction coefficient following the plate temperature; life and wear from
    the cycle's mean specific friction power (:func:`clutchstudy.simulation.cycle.cycle_wear`).
    Only the per-drive-off summaries are kept, not the temperature
    histories.  As there, a member stops at its first drive-off that cannot
    launch, has no sound answer or outlasts the interval.

    Parameters
    ----------
    vehicles : list of VehicleSpec
    profiles : int, str, list of them (one per member), or array (members, K)
        Pedal profile (or "automated") of every drive-off; a member's drive-offs are all automated or
        all pedal.
    drive_offs : int
        K.
    interval : float
        Start-to-start spacing of the drive-offs, s.
    initial_temperatures : array_like, shape (3,) or (members, 3), optional
        K; default Eq. 34 (each vehicle file).
    zone_durations : array_like, shape (members, K), optional
        Imposed modulation zones, s, without the zone search (a driver whose
        timing is prescribed per drive-off).
    extrapolate : bool, optional
        Allow the life curve beyond its ends (flagged in
        ``life_extrapolated``); default each vehicle's ``life.extrapolate``.
    models : list of DriveOffModel, optional
        Prebuilt models whose members, in order, are the members (e.g. with a what-if thermal network).
    step, hold_step, presolve, reading
        The numerics and the reading of the profiles, as for :func:`batch_driveoffs`.

    Returns
    -------
    BatchCycles
        ``summary`` columns: ``first_slip_time_s``,
        ``first_specific_energy_J_per_cm2``, ``final_plate_temp_C``,
        ``final_flywheel_temp_C``, ``final_housing_temp_C``,
        ``mean_specific_friction_power_W_per_cm2``, ``life_h``,
        ``life_extrapolated``, ``wear_mm3``, ``wear_percent``, ``error``;
        ``drive_offs`` columns: ``member``, ``drive_off``, ``profile``,
        ``status``, ``zone_duration_s``, ``slip_time_s``,
        ``specific_energy_J_per_cm2``, ``iterations`` and the three
        temperatures (°C) at the end of the interval.  A member whose launch
        fails or is not sound, or whose drive-off outlasts the interval, has
        NaN from there on and the reason in ``error``.
    """
    vehicles = _check_vehicles(vehicles)
    n = len(vehicles)
    if drive_offs < 1 or interval <= 0:
        raise ValueError(f"need drive_offs >= 1 and interval > 0, got {drive_offs} and {interval}")
    profiles = np.asarray(profiles, dtype=object)
    profiles = np.broadcast_to(profiles.reshape(-1, 1) if profiles.ndim == 1 else profiles, (n, drive_offs))
    profiles = _check_profiles(profiles.ravel(), n * drive_offs).reshape(n, drive_offs)
    if np.any(np.any(profiles == AUTOMATED, axis=1) & np.any(profiles != AUTOMATED, axis=1)):
        raise ValueError("a member's drive-offs are all automated launches or all pedal ones (one model each)")
    stack = _model_stack(vehicles, profiles[:, 0], step, models)
    temps = _initial_temperatures(vehicles, initial_temperatures)
    zones = None if zone_durations is None else np.broadcast_to(np.asarray(zone_durations, dtype=float),
                                                                 (n, drive_offs)).copy()
    solve = functools.partial(solve_launches, Numerics(stack, hold_step), reading=reading, threads=threads,
                              presolve=presolve)
    record = cycle_loop(stack, solve, profiles, interval, temps, zones)
    area = stack.friction_area
    rows = []
    for k, found in enumerate(record.launches):
        alive = k < record.completed
        slip = found.summary[:, OUT["slip_time_s"]]
        cooled = record.cooled[:, k] - CELSIUS
        for i in range(n):
            rows.append({"member": i, "drive_off": k + 1, "profile": automated.launch_name(profiles[i, k]),
                         "status": found.status[i],
                         "zone_duration_s": found.zone[i] if alive[i] else np.nan,
                         "slip_time_s": slip[i] if alive[i] else np.nan,
                         "specific_energy_J_per_cm2": record.energies[i, k] / area[i] / 1e4,
                         "iterations": int(found.iterations[i]),
                         "plate_temp_C": cooled[i, 0], "flywheel_temp_C": cooled[i, 1], "housing_temp_C": cooled[i, 2]})
    table = pd.DataFrame(rows)
    return BatchCycles(summary=pd.DataFrame([_cycle_summary(v, area[i], table[table["member"] == i], record, i,
                                                            interval, extrapolate)
                                             for i, v in enumerate(vehicles)]),
                       drive_offs=table)


def _cycle_summary(vehicle, area, mine, record, i, interval, extrapolate):
    """Member ``i``'s row of :func:`batch_cycles`' summary: temperatures, life and wear (:func:`cycle_wear`)."""
    failure = record.failures[i]
    row = {"first_slip_time_s": mine["slip_time_s"].iloc[0],
           "first_specific_energy_J_per_cm2": mine["specific_energy_J_per_cm2"].iloc[0],
           "final_plate_temp_C": mine["plate_temp_C"].iloc[-1],
           "final_flywheel_temp_C": mine["flywheel_temp_C"].iloc[-1],
           "final_housing_temp_C": mine["housing_temp_C"].iloc[-1],
           "mean_specific_friction_power_W_per_cm2": np.nan, "life_h": np.nan, "life_extrapolated": False,
           "wear_mm3": np.nan, "wear_percent": np.nan, "error": "" if failure is None else failure.message}
    if failure is not None:
        return row
    try:
        wear = cycle_wear(vehicle, record.energies[i], area, interval, True, extrapolate=extrapolate)
    except life.LifeCurveRangeError as exc:
        row["error"] = str(exc)
        return row
    row.update({"mean_specific_friction_power_W_per_cm2": wear.mean_specific_friction_power / 1e4,
                "life_h": wear.life_s / 3600.0, "life_extrapolated": wear.life_extrapolated,
                "wear_mm3": wear.wear_m3 * 1e9, "wear_percent": wear.wear_percent})
    return row


def batch_benchmark(n: int = 1000, repeats: int = 10, vehicle=None, threads=None, sample: int = 20) -> dict:
    """Figures of :func:`batch_driveoffs` for ``clutchstudy bench``.

    The workload is a parameter sweep: ``n`` members, each its own vehicle
    (the reference truck, or ``vehicle``, its laden mass spread over ±5 %),
    the three profiles in turn, every member a complete drive-off with the
    driver's zone.  The timed call builds the members' models too; making
    the member vehicles (the sweep's input) is not timed.  A warm-up batch
    runs first so that compilation (or loading numba's cache) is not timed,
    and each rate is the best of ``repeats`` runs (``*_median``: their
    median), the usual way to time code on a shared machine.

    Returns
    -------
    dict
        ``batch_driveoffs_per_s`` (the defaults: 4 ms step, long lock-up
        check steps, coarse presolve), ``batch_exact_driveoffs_per_s`` (the
        mode that repeats :func:`~clutchstudy.simulation.driveoff.simulate_driveoff` bit
        for bit), ``batch_one_run_driveoffs_per_s`` (every member's zone imposed at the
        one the search found: one integration a member, its model built, the
        most any zone search can give, however good its starting zones: a warm
        start from a neighbour's zone at its best), each with its ``_median``,
        ``batch_runs_per_driveoff`` and
        ``batch_presolve_runs_per_driveoff`` (integrations a member needed on
        the batch step and on the coarse one, means), and
        ``batch_max_rel_deviation``: the largest relative difference of slip
        time or energy from :func:`~clutchstudy.simulation.driveoff.simulate_driveoff`
        over ``sample`` members spread through the sweep.
    """
    from ..base.paths import REFERENCE_VEHICLE, resolve_repo_path
    from ..vehicles.vehicle import load_vehicle, with_values

    base = vehicle if vehicle is not None else load_vehicle(resolve_repo_path(REFERENCE_VEHICLE))
    profiles = [1 + i % 3 for i in range(n)]
    members = [with_values(base, {"vehicle.mass": base.body.mass * s})
               for s in 1.0 + 0.05 * np.linspace(-1.0, 1.0, n)]

    def rates(options, zones=None):
        """Drive-offs per second, best and median of ``repeats`` batches (the members' ``zones`` imposed, s,
        or searched), and the last batch's table."""
        batch_driveoffs(members[:3], profiles[:3], threads=threads, zone_durations=None if zones is None else zones[:3],
                        **options)
        times, table = [], None
        for _ in range(repeats):
            start = time.perf_counter()
            table = batch_driveoffs(members, profiles, threads=threads, zone_durations=zones, **options)
            times.append(time.perf_counter() - start)
        return n / min(times), n / float(np.median(times)), table

    rate, median_rate, table = rates({})
    exact_rate, exact_median_rate, _ = rates(SINGLE_DRIVEOFF_NUMERICS)
    one_run_rate, one_run_median_rate, _ = rates({}, zones=table["zone_duration_s"].to_numpy())
    deviation = 0.0
    for i in np.linspace(0, n - 1, min(sample, n)).astype(int):
        single = simulate_driveoff(members[i], profiles[i])
        deviation = max(deviation, abs(table["slip_time_s"].iloc[i] / single.slip_time - 1.0),
                        abs(table["energy_J"].iloc[i] / single.energy - 1.0))
    return {
        "batch_driveoffs_per_s": rate,
        "batch_driveoffs_per_s_median": median_rate,
        "batch_exact_driveoffs_per_s": exact_rate,
        "batch_exact_driveoffs_per_s_median": exact_median_rate,
        "batch_one_run_driveoffs_per_s": one_run_rate,
        "batch_one_run_driveoffs_per_s_median": one_run_median_rate,
        "batch_runs_per_driveoff": float(table["iterations"].mean()),
        "batch_presolve_runs_per_driveoff": float(table["presolve_iterations"].mean()),
        "batch_max_rel_deviation": deviation,
    }
