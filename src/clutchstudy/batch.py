"""Many drive-offs in one call: vehicles x profiles x parameter values (issue 7).

Each batch member is one vehicle (e.g. a copy with one parameter changed by
:func:`clutchstudy.calibration.with_parameters`) launched with one pedal
profile.  The members' models are built together
(:func:`clutchstudy.model.build_model_stack`) and run the lead's compiled
drive-off, :func:`clutchstudy.integrator.integrate_driveoff`, with the clamp
forces of :func:`clutchstudy.integrator.clamp_forces`: a numba ``prange``
loop hands each thread a chunk of members.

The search for each member's modulation zone is vectorised across the
batch: in each round every member still searching integrates once with its
current zone, all zones are updated together and members that meet the
criterion drop out.  The default update is the lead's
(:func:`clutchstudy.driveoff.find_fixed_point`: secant on calculated minus
assumed slip time, stopped by :func:`clutchstudy.driveoff.fixed_point_settled`);
``solver="paper"`` is the paper's own mean update with its 1 % stopping rule.
Members whose secant breaks down, and members whose launch fails, are handed
to the lead's single drive-off code, which applies its brentq safeguard or
raises its :class:`~clutchstudy.driveoff.LaunchError` (whose message becomes
the member's ``error``).

By default the batch trades a little accuracy for speed (:data:`BATCH_STEP`,
:data:`HOLD_STEP`, the presolve of :data:`PRESOLVE_FACTOR`) and stays within
0.1 % of :func:`clutchstudy.driveoff.simulate_driveoff`; with
:data:`SINGLE_DRIVEOFF_NUMERICS` a member repeats it bit for bit.
"""
from __future__ import annotations

import copy
import time
from contextlib import contextmanager
from dataclasses import dataclass

import numba
import numpy as np
import pandas as pd
from numba import njit, prange

from . import clutch, life, pedal, thermal
from .driveoff import (FIXED_POINT_TOLERANCE, MAX_DRIVEOFF_TIME, MAX_ITERATIONS, SLIP_TIME_TOLERANCE, LaunchError,
                       fixed_point_settled, simulate, simulate_driveoff)
from .integrator import COL, COLUMNS, SYNCHRONISED, clamp_forces, integrate_driveoff
from .model import DEFAULT_STEP, ModelStack, build_model_stack
from .statespace import repeated_step
from .parameters import VehicleSpec

#: Columns of the table :func:`batch_driveoffs` returns.
RESULT_COLUMNS = ("profile", "zone_duration_s", "slip_time_s", "energy_J", "specific_energy_J_per_cm2",
                  "iterations", "presolve_iterations", "converged", "method", "error")

#: Integration step of the batch, s: twice the single drive-off's
#: (:data:`clutchstudy.model.DEFAULT_STEP`), which halves the work of a sweep.
#: The error falls with the square of the step, so slip times and energies
#: move by at most 3e-4 relative from the single drive-off's, inside the
#: 0.1 % the batch must match (tests/test_batch.py measures it for both
#: trucks, cold and hot; ``clutchstudy bench`` prints the largest deviation).
BATCH_STEP = 4.0e-3

#: Step of the lock-up check once the modulation zone is over, s.  Locked,
#: the driveline and engine turn as one linear system, so the check advances
#: with its exact matrices over several steps at once (engine and road
#: torque held over the step) and only a long step whose end breaks the lock
#: is redone step by step.  16 ms is 1 % of the slowest locked mode's period
#: (1.5 s for the reference truck), whose swing is what breaks a lock.
HOLD_STEP = 16.0e-3

#: Options that make the batch repeat :func:`clutchstudy.driveoff.simulate_driveoff`
#: bit for bit (the single drive-off's step, every step of the lock-up
#: check, no presolve), about three times slower than the defaults.  The
#: book's analyses use them, so that their base cases are Table 1's numbers.
SINGLE_DRIVEOFF_NUMERICS = {"step": DEFAULT_STEP, "hold_step": None, "presolve": False}

#: Chunks of members per thread: more chunks balance members of unequal length.
CHUNKS_PER_THREAD = 4

#: K at 0 °C.
CELSIUS = 273.15

_TIME = COL["time_s"]
_PLATE = COL["plate_temp_K"]


@njit(parallel=True, cache=True)
def _integrate_members(members, zones, chunks, max_steps, dt, profiles, end_travel, cushion_travel, cushion_force,
                       n_cushion, torque_per_force, mu_nominal, fade_temperature, fade_rate, mu_minimum,
                       engine_inertia, wot_speed, wot_torque, n_wot, stall_speed, launch_speed,
                       phi, gamma, input_inertia, k_p, c_p, k_d, c_d, res, th_phi, th_gamma, temps0, ambient,
                       hold_steps, hold_stride, hold_phi, hold_gamma, hold_th_phi, hold_th_gamma,
                       status, lock_time, energy, end_temps, duration):
    """Integrate the listed members once each, with modulation zones ``zones``, in parallel chunks.

    Per-member inputs are indexed by member (first axis); ragged ones (the
    cushion curve, the engine map) are padded and cut to their lengths.
    Results go to ``status``, ``lock_time``, ``energy``, ``end_temps`` and
    ``duration`` at the member's index.
    """
    n = members.shape[0]
    size = (n + chunks - 1) // chunks
    for chunk in prange(chunks):
        # The start and the final state are all the batch keeps of a run.
        history = np.empty((2, len(COLUMNS)))
        for row in range(chunk * size, min(n, (chunk + 1) * size)):
            i = members[row]
            nw, nc = n_wot[i], n_cushion[i]
            zone_force, end_force = clamp_forces(profiles[i], zones[row], dt[i], end_travel[i],
                                                 cushion_travel[i, :nc], cushion_force[i, :nc])
            result, filled, t_lock, q = integrate_driveoff(
                history, dt[i], zone_force, end_force,
                torque_per_force[i], mu_nominal[i], fade_temperature[i], fade_rate[i], mu_minimum[i],
                engine_inertia[i], wot_speed[i, :nw], wot_torque[i, :nw], stall_speed[i], launch_speed[i],
                phi[i], gamma[i], input_inertia[i], k_p[i], c_p[i], k_d[i], c_d[i],
                res[i, 0], res[i, 1], res[i, 2], th_phi[i], th_gamma[i], temps0[i], ambient[i], hold_steps[i],
                hold_stride, hold_phi[i], hold_gamma[i], hold_th_phi[i], hold_th_gamma[i], max_steps, False)
            status[i] = result
            lock_time[i] = t_lock
            duration[i] = history[filled - 1, _TIME]
            for j in range(3):
                end_temps[i, j] = history[filled - 1, _PLATE + j]
            energy[i] = q if result == SYNCHRONISED else np.nan


def _padded(tables):
    """Per-member 1-D tables as one zero-padded (n, length) array and their lengths.

    The usual sweep shares one table (the same engine map, the same cushion
    curve) among all members; it is tiled without a loop.
    """
    if all(t is tables[0] for t in tables):
        return np.tile(tables[0], (len(tables), 1)), np.full(len(tables), len(tables[0]), dtype=np.int64)
    lengths = np.array([len(t) for t in tables], dtype=np.int64)
    out = np.zeros((len(tables), lengths.max()))
    for i, t in enumerate(tables):
        out[i, :lengths[i]] = t
    return out, lengths


class _Inputs:
    """The integrator's inputs of every member, stacked along a first axis."""

    def __init__(self, stack: ModelStack, profiles, temperatures, hold_step):
        self.stack = stack
        self.profiles = profiles
        vs = stack.vehicles
        self.end_travel = np.array([v.driver.modulation_end_travel for v in vs])
        self.mu_nominal = np.array([v.clutch.friction_coefficient for v in vs])
        self.fade_temperature = np.array([v.clutch.fade_temperature for v in vs])
        self.fade_rate = np.array([v.clutch.fade_rate for v in vs])
        self.mu_minimum = np.array([v.clutch.minimum_friction_coefficient for v in vs])
        self.engine_inertia = np.array([v.engine.inertia for v in vs])
        self.launch_speed = np.array([v.driver.launch_speed for v in vs])
        self.ambient = np.array([v.road.ambient_temperature for v in vs])
        self.wot_speed, self.n_wot = _padded([v.engine.full_load_speed for v in vs])
        self.wot_torque, _ = _padded([v.engine.full_load_torque for v in vs])
        self.cushion_travel, self.n_cushion = _padded([v.clutch.cushion_travel for v in vs])
        self.cushion_force, _ = _padded([v.clutch.cushion_force for v in vs])
        self.stall_speed = self.wot_speed[:, 0].copy()
        self.torque_per_force = stack.torque_per_unit_force
        self.phi, self.gamma = stack.driveline_phi, stack.driveline_gamma
        red = stack.reduced
        self.input_inertia = red.input_inertia
        self.k_p, self.c_p = red.propeller_stiffness, red.propeller_damping
        self.k_d, self.c_d = red.drive_stiffness, red.drive_damping
        self.res = stack.resistance
        self.th_phi, self.th_gamma = stack.thermal_phi, stack.thermal_gamma
        self.temps0 = temperatures
        self.hold_step = hold_step
        self._set_step(stack.step)

    def _set_step(self, step):
        """Step counts for ``step`` and the lock-up check's long-step matrices."""
        self.dt = np.full(len(self.stack), step)
        self.hold_steps = np.round(self.stack.lockup_hold_time / step).astype(np.int64)
        self.max_steps = int(MAX_DRIVEOFF_TIME / step)
        # The lock-up check in long steps: the locked modes and the thermal network over hold_stride steps.
        self.hold_stride = max(1, int(round(self.hold_step / step))) if self.hold_step else 1
        self.hold_phi, self.hold_gamma = repeated_step(self.phi[:, 2:], self.gamma[:, 2:], self.hold_stride)
        self.hold_th_phi, self.hold_th_gamma = repeated_step(self.th_phi, self.th_gamma, self.hold_stride)

    def coarsened(self, factor: int):
        """These inputs on a step ``factor`` times longer (the presolve's), matrices raised to that power.

        The lock-up check's long step grows by the same factor: the presolve
        only has to tell a lasting lock from a brief touch.
        """
        coarse = copy.copy(self)
        coarse.hold_step = self.hold_step * factor if self.hold_step else None
        coarse.phi, coarse.gamma = repeated_step(self.phi, self.gamma, factor)
        coarse.th_phi, coarse.th_gamma = repeated_step(self.th_phi, self.th_gamma, factor)
        coarse._set_step(self.dt[0] * factor)
        return coarse

    def integrate(self, members, zone_durations, chunks):
        """One run of each listed member: (status, lock_time, energy, end_temps, duration) of those members."""
        n = len(self.dt)
        status = np.full(n, -1, dtype=np.int64)
        lock_time = np.full(n, np.nan)
        energy = np.full(n, np.nan)
        end_temps = np.full((n, 3), np.nan)
        duration = np.full(n, np.nan)
        _integrate_members(members, zone_durations, min(chunks, len(members)), self.max_steps, self.dt, self.profiles,
                           self.end_travel, self.cushion_travel, self.cushion_force, self.n_cushion,
                           self.torque_per_force, self.mu_nominal, self.fade_temperature, self.fade_rate,
                           self.mu_minimum, self.engine_inertia, self.wot_speed, self.wot_torque, self.n_wot,
                           self.stall_speed, self.launch_speed, self.phi, self.gamma, self.input_inertia,
                           self.k_p, self.c_p, self.k_d, self.c_d, self.res, self.th_phi, self.th_gamma,
                           self.temps0, self.ambient, self.hold_steps, self.hold_stride, self.hold_phi,
                           self.hold_gamma, self.hold_th_phi, self.hold_th_gamma, status, lock_time, energy,
                           end_temps, duration)
        return status[members], lock_time[members], energy[members], end_temps[members], duration[members]


@contextmanager
def _threads(threads):
    """Run numba's parallel loops on ``threads`` threads (default: all), then restore."""
    previous = numba.get_num_threads()
    numba.set_num_threads(previous if threads is None else min(int(threads), numba.config.NUMBA_NUM_THREADS))
    try:
        yield numba.get_num_threads()
    finally:
        numba.set_num_threads(previous)


def _model_stack(vehicles, step, models=None) -> ModelStack:
    """The members' models: ``models`` stacked, or built once per distinct vehicle object and shared."""
    if models is not None:
        return ModelStack.of_models(models)
    index, distinct = {}, []
    for v in vehicles:
        if id(v) not in index:
            index[id(v)] = len(distinct)
            distinct.append(v)
    return build_model_stack(distinct, step).take([index[id(v)] for v in vehicles])


def _broadcast(values, n, name, dtype=float):
    values = np.asarray(values, dtype=dtype)
    if values.ndim == 0:
        return np.full(n, values)
    if values.shape[0] != n:
        raise ValueError(f"{name} has {values.shape[0]} entries for {n} vehicles: give one or one per vehicle")
    return values.copy()


def _initial_temperatures(vehicles, temperatures):
    if temperatures is None:
        return np.array([v.thermal.initial_temperatures for v in vehicles])
    t = np.asarray(temperatures, dtype=float)
    if t.shape == (3,):
        return np.tile(t, (len(vehicles), 1))
    if t.shape != (len(vehicles), 3):
        raise ValueError(f"temperatures must have shape (3,) or ({len(vehicles)}, 3), got {t.shape}")
    return t.copy()


def _failure_text(model, profile, zone, temps):
    """The lead's own LaunchError message for a run that failed in the batch."""
    try:
        simulate(model, profile, zone, temps)
    except LaunchError as exc:
        return str(exc)
    return "launch failed in the batch but not when rerun alone"


#: Ways a batch finds each member's modulation zone.
SOLVERS = ("secant", "paper", "imposed")


def _search(inputs, solver, first, chunks, max_iterations, slope, tolerance=FIXED_POINT_TOLERANCE):
    """The rounds of the zone search: every member still searching integrates once a round.

    ``slope``, where finite, is a member's expected d(residual)/d(zone)
    (from the coarse presolve): its second point is then the Newton step
    with it instead of the mean update.  Returns the per-member results, the
    masks done, failed and stuck, the last zones and the last residual slopes.
    """
    n = len(inputs.stack)
    zone = first.copy()
    prev_zone = np.full(n, np.nan)
    prev_residual = np.full(n, np.nan)
    residual_slope = np.full(n, np.nan)
    out = {"slip": np.full(n, np.nan), "energy": np.full(n, np.nan), "end_temps": np.full((n, 3), np.nan),
           "duration": np.full(n, np.nan), "iterations": np.zeros(n, dtype=np.int64)}
    done = np.zeros(n, dtype=bool)
    failed = np.zeros(n, dtype=bool)
    stuck = np.zeros(n, dtype=bool)  # the secant broke down: the lead's brentq takes over
    active = np.arange(n)
    rounds = {"imposed": 1, "paper": max_iterations, "secant": max_iterations + 1}[solver]
    for k in range(rounds):
        status, t_lock, q, end, length = inputs.integrate(active, zone[active], chunks)
        out["iterations"][active] += 1
        ok = status == SYNCHRONISED
        failed[active[~ok]] = True
        out["slip"][active], out["energy"][active] = t_lock, q
        out["end_temps"][active], out["duration"][active] = end, length
        here = active[ok]
        slip = t_lock[ok]
        residual = slip - zone[here]
        if solver == "imposed":
            settled = np.ones(here.size, dtype=bool)
            new_zone = zone[here]
        elif solver == "paper":
            settled = np.abs(residual) < SLIP_TIME_TOLERANCE * slip
            # Eq. 4, corrected: the next assumption is the mean of assumed and calculated.
            new_zone = 0.5 * (zone[here] + slip)
        else:
            with np.errstate(divide="ignore", invalid="ignore"):
                gradient = (residual - prev_residual[here]) / (zone[here] - prev_zone[here])
                settled = fixed_point_settled(residual, slip, gradient, tolerance) & (k > 0)
                if k == 0:
                    # The first point's successor: the Newton step with the presolve's
                    # slope where there is one, else the paper's mean update.
                    guided = slope[here]
                    new_zone = np.where(np.isfinite(guided), zone[here] - residual / guided,
                                        zone[here] + 0.5 * residual)
                else:
                    new_zone = zone[here] - residual / gradient
                    residual_slope[here] = gradient
            broken = ~settled & ((residual == prev_residual[here]) | ~np.isfinite(new_zone) | (new_zone <= 0.0))
            stuck[here[broken]] = True
            settled |= broken
            prev_zone[here], prev_residual[here] = zone[here], residual
        done[here[settled]] = True
        moving = ~settled
        zone[here[moving]] = new_zone[moving]
        active = here[moving]
        if active.size == 0:
            break
    stuck |= ~done & ~failed & (solver == "secant")
    done &= ~stuck
    return out, done, failed, stuck, zone, residual_slope


#: Presolve step over the batch step: the secant search first runs on a step
#: this many times longer (its matrices are the batch's raised to this
#: power), about five times cheaper a run and within 1 % of the fine fixed
#: point; the fine search then starts there with the Newton step of the
#: coarse slope and needs two or three runs instead of four to seven.
PRESOLVE_FACTOR = 5

#: Tolerance of the presolve (:func:`~clutchstudy.driveoff.fixed_point_settled`):
#: its coarse step moves the fixed point by about this much anyway.
PRESOLVE_TOLERANCE = 1e-3

#: Slopes d(residual)/d(zone) trusted for the presolve's Newton step: the
#: calculated slip time must grow with the assumed one, but more slowly.
_TRUSTED_SLOPE = (-1.0, -0.02)


def _solve(inputs, temps, solver, first, threads, presolve, max_iterations=MAX_ITERATIONS):
    """Drive-offs of every member of ``inputs`` from ``temps``, the zone search vectorised.

    ``solver`` "secant" is :func:`clutchstudy.driveoff.find_fixed_point`
    member by member (secant on calculated - assumed, its second point the
    Eq. 4 mean update, stopped by :func:`~clutchstudy.driveoff.fixed_point_settled`); with
    ``presolve`` it first solves on the coarse step (:data:`PRESOLVE_FACTOR`)
    and starts from there.  "paper" is
    :func:`clutchstudy.driveoff.paper_iteration` (the mean update, stop
    below 1 %); "imposed" integrates once with the zones ``first``.

    Returns a dict of per-member arrays: zone, slip, energy, iterations,
    presolve_iterations, converged, failed, method, error, end_temps (K),
    duration (s).
    """
    stack = inputs.stack
    n = len(stack)
    inputs.temps0 = temps
    start, slope = first, np.full(n, np.nan)
    coarse_runs = np.zeros(n, dtype=np.int64)
    with _threads(threads) as count:
        chunks = count * CHUNKS_PER_THREAD
        if presolve and solver == "secant":
            coarse = inputs.coarsened(PRESOLVE_FACTOR)
            c_out, c_done, _, _, c_zone, c_slope = _search(coarse, "secant", first, chunks, max_iterations, slope,
                                                           PRESOLVE_TOLERANCE)
            coarse_runs = c_out["iterations"]
            trusted = c_done & (c_slope >= _TRUSTED_SLOPE[0]) & (c_slope <= _TRUSTED_SLOPE[1])
            start = np.where(c_done, c_zone, first)
            slope = np.where(trusted, c_slope, np.nan)
        out, done, failed, stuck, zone, _ = _search(inputs, solver, start, chunks, max_iterations, slope)
    out["presolve_iterations"] = coarse_runs
    method = np.array([{"secant": "secant", "paper": "paper", "imposed": "imposed zone"}[solver]] * n, dtype=object)
    error = np.array([""] * n, dtype=object)
    for i in np.flatnonzero(failed):
        error[i] = _failure_text(stack.model(i), int(inputs.profiles[i]), zone[i], temps[i])
        method[i] = "failed"
    for i in np.flatnonzero(stuck):
        try:
            r = simulate_driveoff(stack.vehicles[i], int(inputs.profiles[i]), model=stack.model(i),
                                  temperatures=temps[i], initial_guess=first[i])
        except LaunchError as exc:
            error[i], method[i], failed[i] = str(exc), "failed", True
            continue
        out["slip"][i], out["energy"][i], out["iterations"][i] = r.slip_time, r.energy, r.iterations
        out["end_temps"][i] = r.end_temperatures
        out["duration"][i] = r.simulation.history[-1, _TIME]
        done[i], zone[i], method[i] = r.converged, r.simulation.zone_duration, r.method
    for key in ("slip", "energy", "end_temps", "duration"):
        out[key][failed] = np.nan
    out["zone"] = np.where(failed, np.nan, zone)
    out["converged"] = done & ~failed
    out["failed"] = failed
    out["method"], out["error"] = method, error
    return out


def _check_profiles(profiles, n):
    profiles = _broadcast(profiles, n, "profiles", dtype=np.int64)
    bad = sorted(set(profiles.ravel().tolist()) - set(pedal.PROFILES))
    if bad:
        raise ValueError(f"unknown pedal profile(s) {bad}: use 1, 2 or 3")
    return profiles


def _check_vehicles(vehicles):
    vehicles = list(vehicles)
    if not vehicles or not all(isinstance(v, VehicleSpec) for v in vehicles):
        raise TypeError("vehicles must be a non-empty list of VehicleSpec")
    return vehicles


def batch_driveoffs(vehicles, profiles, temperatures=None, zone_durations=None, initial_guess=None,
                    threads=None, solver: str = "secant", models=None, step: float = BATCH_STEP,
                    hold_step: float | None = HOLD_STEP, presolve: bool = True) -> pd.DataFrame:
    """Drive-offs of many vehicle/profile members, in parallel.

    Parameters
    ----------
    vehicles : list of VehicleSpec
        One per member.  Members given the same object share one
        :func:`~clutchstudy.model.build_model` (building costs a few ms).
    profiles : int or list of int
        Pedal profile (1, 2, 3) of each member, or one for all.
    temperatures : array_like, shape (3,) or (n, 3), optional
        Plate, flywheel, housing temperatures at the start, K; default each
        vehicle's initial temperatures (Eq. 34).
    zone_durations : float or array_like, optional
        Fixed modulation-zone durations, s: each member integrates once with
        its zone and no slip-time iteration (``method`` "imposed zone",
        ``iterations`` 1), like ``simulate_driveoff(..., zone_duration=)``.
        Default: solve for the zone equal to the slip it produces (Eq. 4).
    initial_guess : float or array_like, optional
        First assumed slip time, s; default each vehicle's
        ``driver.initial_slip_time``.
    threads : int, optional
        Numba threads; default all (``numba.get_num_threads()``).
    solver : {"secant", "paper"}
        "secant" (default): the fixed point as
        :func:`clutchstudy.driveoff.simulate_driveoff` solves it (secant,
        0.01 %, brentq fallback through the lead's code); "paper": the
        paper's Eq. 4 mean update stopped below 1 %, as
        :func:`clutchstudy.driveoff.paper_iteration`.
    models : list of DriveOffModel, optional
        Prebuilt models, one per member (e.g. a model with a changed
        field for a what-if study); default built from ``vehicles``.
    step : float
        Integration step of the models built here, s (default
        :data:`BATCH_STEP`; ``clutchstudy.model.DEFAULT_STEP`` reproduces
        :func:`~clutchstudy.driveoff.simulate_driveoff` to rounding).
    hold_step : float or None
        Step of the lock-up check once the zone is over, s (default
        :data:`HOLD_STEP`); None checks every step, as the single drive-off
        does.
    presolve : bool
        Start the secant search from its solution on a coarse step
        (:data:`PRESOLVE_FACTOR`), which halves the runs it needs.  With
        ``step=DEFAULT_STEP, hold_step=None, presolve=False`` a member
        repeats :func:`~clutchstudy.driveoff.simulate_driveoff` bit for bit.

    Returns
    -------
    pandas.DataFrame
        One row per member, in input order: ``profile``, ``zone_duration_s``
        (the accepted zone), ``slip_time_s``, ``energy_J``,
        ``specific_energy_J_per_cm2`` (Eq. 35), ``iterations`` (runs on the
        batch step), ``presolve_iterations`` (runs on the coarse step), ``converged``,
        ``method`` ("secant", "brentq", "paper", "imposed zone" or "failed") and
        ``error`` (the LaunchError text of a failed launch, else "").
        Failed members have NaN results.
    """
    vehicles = _check_vehicles(vehicles)
    n = len(vehicles)
    profiles = _check_profiles(profiles, n)
    stack = _model_stack(vehicles, step, models)
    temps = _initial_temperatures(vehicles, temperatures)
    inputs = _Inputs(stack, profiles, temps, hold_step)
    if solver not in ("secant", "paper"):
        raise ValueError(f"unknown solver {solver!r}: use 'secant' or 'paper'")
    if zone_durations is None:
        guess = [v.driver.initial_slip_time for v in vehicles] if initial_guess is None else initial_guess
        first = _broadcast(guess, n, "initial_guess")
    else:
        solver, first = "imposed", _broadcast(zone_durations, n, "zone_durations")
    if np.any(~(first > 0)):
        raise ValueError("zone durations and initial guesses must be positive")
    out = _solve(inputs, temps, solver, first, threads, presolve)
    area = stack.friction_area
    return pd.DataFrame({
        "profile": profiles,
        "zone_duration_s": out["zone"],
        "slip_time_s": out["slip"],
        "energy_J": out["energy"],
        "specific_energy_J_per_cm2": clutch.specific_energy(out["energy"], area) / 1e4,
        "iterations": out["iterations"],
        "presolve_iterations": out["presolve_iterations"],
        "converged": out["converged"],
        "method": out["method"],
        "error": out["error"],
    })


@dataclass
class BatchCycles:
    """Duty cycles of many members (see :func:`batch_cycles`)."""

    summary: pd.DataFrame  #: one row per member
    drive_offs: pd.DataFrame  #: one row per member and drive-off


def batch_cycles(vehicles, profiles, drive_offs: int, interval: float, initial_temperatures=None,
                 zone_durations=None, extrapolate=None, threads=None, models=None,
                 solver: str = "secant", step: float = BATCH_STEP,
                 hold_step: float | None = HOLD_STEP, presolve: bool = True) -> BatchCycles:
    """K drive-offs ``interval`` s apart for every member, the members in parallel.

    The batch counterpart of :func:`clutchstudy.cycle.run_cycle`, with the
    same sequence per member: a drive-off (slip-time iteration started from
    the previous drive-off's slip time), cooling with the cooling
    conductances until the next start, the friction coefficient following
    the plate temperature; life and wear from the cycle's mean specific
    friction power (:mod:`clutchstudy.life`).  Only the per-drive-off
    summaries are kept, not the temperature histories.

    Parameters
    ----------
    vehicles : list of VehicleSpec
    profiles : int, list of int (one per member), or array (members, K)
        Pedal profile of every drive-off.
    drive_offs : int
        K.
    interval : float
        Start-to-start spacing of the drive-offs, s.
    initial_temperatures : array_like, shape (3,) or (members, 3), optional
        K; default Eq. 34 (each vehicle file).
    zone_durations : array_like, shape (members, K), optional
        Fixed modulation zones, s, without slip-time iteration (a driver
        whose timing is prescribed per drive-off).
    extrapolate : bool, optional
        Allow the life curve beyond its ends (flagged in
        ``life_extrapolated``); default each vehicle's ``life.extrapolate``.
    models : list of DriveOffModel, optional
        Prebuilt models (e.g. with a what-if thermal network).
    step : float
        Integration step of the models built here, s (see :func:`batch_driveoffs`).
    hold_step : float or None
        Step of the lock-up check, s (see :func:`batch_driveoffs`).
    presolve : bool
        Coarse presolve of each drive-off's zone (see :func:`batch_driveoffs`).

    Returns
    -------
    BatchCycles
        ``summary`` columns: ``first_slip_time_s``,
        ``first_specific_energy_J_per_cm2``, ``final_plate_temp_C``,
        ``final_flywheel_temp_C``, ``final_housing_temp_C``,
        ``mean_specific_friction_power_W_per_cm2``, ``life_h``,
        ``life_extrapolated``, ``wear_mm3``, ``wear_percent``, ``error``;
        ``drive_offs`` columns: ``member``, ``drive_off``, ``profile``,
        ``slip_time_s``, ``specific_energy_J_per_cm2``, ``iterations`` and the
        three temperatures (°C) at the end of the interval.  A member whose
        launch fails, or whose drive-off outlasts the interval, has NaN from
        there on and the reason in ``error``.
    """
    vehicles = _check_vehicles(vehicles)
    n = len(vehicles)
    if drive_offs < 1 or interval <= 0:
        raise ValueError(f"need drive_offs >= 1 and interval > 0, got {drive_offs} and {interval}")
    profiles = np.asarray(profiles, dtype=np.int64)
    profiles = np.broadcast_to(profiles.reshape(-1, 1) if profiles.ndim == 1 else profiles, (n, drive_offs))
    _check_profiles(profiles.ravel(), n * drive_offs)
    stack = _model_stack(vehicles, step, models)
    temps = _initial_temperatures(vehicles, initial_temperatures)
    inputs = _Inputs(stack, profiles[:, 0].copy(), temps, hold_step)
    iterate = zone_durations is None
    zones = None if iterate else np.broadcast_to(np.asarray(zone_durations, dtype=float), (n, drive_offs))
    solver = solver if iterate else "imposed"
    guess = np.array([v.driver.initial_slip_time for v in vehicles])
    energies = np.full((n, drive_offs), np.nan)
    error = np.array([""] * n, dtype=object)
    rows = []
    for k in range(drive_offs):
        inputs.profiles = profiles[:, k].copy()
        out = _solve(inputs, temps, solver, guess if iterate else zones[:, k].copy(), threads, presolve)
        too_long = out["duration"] > interval
        for i in np.flatnonzero(too_long & (error == "")):
            error[i] = (f"drive-off {k + 1} lasts {out['duration'][i]:.1f} s (slip and lock-up check), longer than "
                        f"the {interval:g} s interval")
        for i in np.flatnonzero(out["failed"] & (error == "")):
            error[i] = f"drive-off {k + 1}: {out['error'][i]}"
        alive = error == ""
        cooled = np.full((n, 3), np.nan)
        for i in np.flatnonzero(alive):
            cooled[i] = thermal.cooling(out["end_temps"][i], interval - out["duration"][i],
                                        stack.thermal_a_cooling[i], stack.thermal_b_cooling[i], inputs.ambient[i])
        energies[alive, k] = out["energy"][alive]
        area = stack.friction_area
        for i in range(n):
            rows.append({"member": i, "drive_off": k + 1, "profile": int(profiles[i, k]),
                         "slip_time_s": out["slip"][i] if alive[i] else np.nan,
                         "specific_energy_J_per_cm2": energies[i, k] / area[i] / 1e4,
                         "iterations": int(out["iterations"][i]),
                         "plate_temp_C": cooled[i, 0] - CELSIUS, "flywheel_temp_C": cooled[i, 1] - CELSIUS,
                         "housing_temp_C": cooled[i, 2] - CELSIUS})
        # Keep failed members' inputs finite; their results are discarded.
        temps = np.where(alive[:, None], cooled, temps)
        guess = np.where(alive, out["slip"], guess)
        if not alive.any():
            break
    table = pd.DataFrame(rows)
    summary = []
    duty = drive_offs * interval
    curves = {}
    for i, (v, area) in enumerate(zip(vehicles, stack.friction_area)):
        mine = table[table["member"] == i]
        row = {"first_slip_time_s": mine["slip_time_s"].iloc[0],
               "first_specific_energy_J_per_cm2": mine["specific_energy_J_per_cm2"].iloc[0],
               "final_plate_temp_C": mine["plate_temp_C"].iloc[-1],
               "final_flywheel_temp_C": mine["flywheel_temp_C"].iloc[-1],
               "final_housing_temp_C": mine["housing_temp_C"].iloc[-1],
               "mean_specific_friction_power_W_per_cm2": np.nan, "life_h": np.nan, "life_extrapolated": False,
               "wear_mm3": np.nan, "wear_percent": np.nan, "error": error[i]}
        if error[i] == "":
            power = life.mean_specific_friction_power(energies[i], area, duty)
            if v.life.curve_file not in curves:
                curves[v.life.curve_file] = life.load_life_curve(v.life.curve_file)
            curve = curves[v.life.curve_file]
            try:
                life_s, outside = life.clutch_life(power, curve, v.life.extrapolate if extrapolate is None
                                                   else extrapolate)
            except life.LifeCurveRangeError as exc:
                row["error"] = str(exc)
                life_s, outside = np.nan, False
            c = v.clutch
            allowance = life.wear_allowance(c.faces, v.life.rivet_allowance, area / c.faces)
            wear = life.wear_volume(allowance, duty, life_s)
            row.update({"mean_specific_friction_power_W_per_cm2": power / 1e4, "life_h": life_s / 3600.0,
                        "life_extrapolated": bool(outside), "wear_mm3": wear * 1e9,
                        "wear_percent": life.wear_percent(wear, allowance)})
        summary.append(row)
    return BatchCycles(summary=pd.DataFrame(summary), drive_offs=table)


def batch_benchmark(n: int = 1000, repeats: int = 3, vehicle=None, threads=None, sample: int = 20) -> dict:
    """Figures of :func:`batch_driveoffs` for ``clutchstudy bench``.

    The workload is a parameter sweep: ``n`` members, each its own vehicle
    (the reference truck, or ``vehicle``, its laden mass spread over ±5 %),
    the three profiles in turn, every member a complete drive-off with its
    slip-time fixed point.  The timed call builds the members' models too;
    making the member vehicles (the sweep's input) is not timed.  A warm-up
    batch runs first so that compilation (or loading numba's cache) is not
    timed, and each figure is the best of ``repeats`` runs, the usual way to
    time code on a shared machine.

    Returns
    -------
    dict
        ``batch_driveoffs_per_s`` (the defaults: 4 ms step, long lock-up
        check steps, coarse presolve), ``batch_exact_driveoffs_per_s`` (the
        mode that repeats :func:`~clutchstudy.driveoff.simulate_driveoff` bit
        for bit), ``batch_runs_per_driveoff`` and
        ``batch_presolve_runs_per_driveoff`` (integrations a member needed on
        the batch step and on the coarse one, means), and
        ``batch_max_rel_deviation``: the largest relative difference of slip
        time or energy from :func:`~clutchstudy.driveoff.simulate_driveoff`
        over ``sample`` members spread through the sweep.
    """
    from .book import REFERENCE_VEHICLE, resolve_repo_path
    from .calibration import with_parameters
    from .vehicle import load_vehicle

    base = vehicle if vehicle is not None else load_vehicle(resolve_repo_path(REFERENCE_VEHICLE))
    profiles = [1 + i % 3 for i in range(n)]
    members = [with_parameters(base, {"vehicle.mass": base.body.mass * s})
               for s in 1.0 + 0.05 * np.linspace(-1.0, 1.0, n)]
    def best(options):
        batch_driveoffs(members[:3], profiles[:3], threads=threads, **options)
        times, table = [], None
        for _ in range(repeats):
            start = time.perf_counter()
            table = batch_driveoffs(members, profiles, threads=threads, **options)
            times.append(time.perf_counter() - start)
        return n / min(times), table

    rate, table = best({})
    exact_rate, _ = best(SINGLE_DRIVEOFF_NUMERICS)
    deviation = 0.0
    for i in np.linspace(0, n - 1, min(sample, n)).astype(int):
        single = simulate_driveoff(members[i], profiles[i])
        deviation = max(deviation, abs(table["slip_time_s"].iloc[i] / single.slip_time - 1.0),
                        abs(table["energy_J"].iloc[i] / single.energy - 1.0))
    return {
        "batch_driveoffs_per_s": rate,
        "batch_exact_driveoffs_per_s": exact_rate,
        "batch_runs_per_driveoff": float(table["iterations"].mean()),
        "batch_presolve_runs_per_driveoff": float(table["presolve_iterations"].mean()),
        "batch_max_rel_deviation": deviation,
    }
