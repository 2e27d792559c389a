"""One drive-off: the pedal over the modulation zone and the slip-time iteration (Eq. 4).

The modulation zone (regions C-D of Fig. 5) spans the *assumed* slip time.
A simulation with that zone gives the *calculated* slip time; the paper
updates the assumption to the mean of the two (Eq. 4 as corrected, NOTES
erratum 2) and stops when they differ by less than 1 % of the calculated
one.  After the zone the driver holds the pedal at the zone's end until the
clutch locks.

That stopping rule tests the step, not the error: for the reference truck
the calculated slip time moves at about 0.8 of the assumed one, so the mean
update crawls and stops some 6 % short of the fixed point, at a place that
depends on the first guess.  This study therefore solves for the fixed point
itself (secant method, 0.01 %; brentq as a safeguard) and keeps the paper's
procedure as :func:`paper_iteration` to show the difference.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pandas as pd
from scipy.optimize import brentq

from . import clutch, pedal
from .integrator import COL, COLUMNS, STALLED, SYNCHRONISED, clamp_forces, integrate_driveoff
from .model import DriveOffModel, build_model
from .parameters import VehicleSpec

#: Give up on a drive-off that has not synchronised after this long, s.
MAX_DRIVEOFF_TIME = 30.0
#: Relative tolerance of the paper's stopping rule, 1 % (Eq. 4).
SLIP_TIME_TOLERANCE = 0.01
#: Relative tolerance on the distance to the fixed point this study solves to.
#: The distance is estimated as residual / slope of the residual (the next
#: secant step), not the residual alone: the calculated slip time grows at up
#: to 0.95 of the assumed one, so a residual of 1e-4 can leave the zone 2e-3
#: from the fixed point (the paper's rule, erratum 14, fails the same way).
FIXED_POINT_TOLERANCE = 1e-4
MAX_ITERATIONS = 50


def fixed_point_settled(residual, slip, gradient, tolerance=FIXED_POINT_TOLERANCE):
    """Whether a fixed-point search is within FIXED_POINT_TOLERANCE of the fixed point.

    ``gradient`` is d(residual)/d(zone) from the last two points; the
    estimated distance ``abs(residual / gradient)`` must be below ``tolerance``
    times the slip time (and the residual itself too, where the slope is
    steeper than 1; a gradient that is not finite leaves the residual test).
    Works on arrays (the batch) as on floats.
    """
    scale = np.minimum(1.0, np.abs(gradient))
    return np.abs(residual) < tolerance * slip * np.where(np.isfinite(scale), scale, 1.0)


class LaunchError(RuntimeError):
    """The truck cannot complete the drive-off (engine stall or no synchronisation)."""

    def __init__(self, reason: str, kind: str):
        super().__init__(reason)
        self.kind = kind  #: "stall" or "no-synchronisation"


@dataclass
class Simulation:
    """One integration with a given modulation-zone duration."""

    zone_duration: float
    slip_time: float
    energy: float
    history: np.ndarray  #: rows x len(COLUMNS)

    @property
    def end_temperatures(self):
        """Plate, flywheel and housing temperatures at the end, K."""
        return self.history[-1, COL["plate_temp_K"]:COL["housing_temp_K"] + 1].copy()


def simulate(model: DriveOffModel, profile: int, zone_duration: float, temperatures=None,
             max_time: float = MAX_DRIVEOFF_TIME) -> Simulation:
    """Integrate one drive-off whose modulation zone lasts ``zone_duration`` s.

    Parameters
    ----------
    model : DriveOffModel
    profile : {1, 2, 3}
        Pedal profile of Fig. 6.
    zone_duration : float
        Duration of the modulation zone, s (the assumed slip time).
    temperatures : array_like of 3, optional
        Plate, flywheel, housing temperatures at the start, K; default the
        vehicle's initial temperatures (Eq. 34).

    Raises
    ------
    LaunchError
        The engine stalls, or the clutch does not lock within ``max_time``.
    """
    v = model.vehicle
    dt = model.step
    temps0 = v.thermal.initial_temperatures if temperatures is None else np.asarray(temperatures, dtype=float)
    pedal.check_profile(profile)
    zone_force, end_force = clamp_forces(profile, zone_duration, dt, v.driver.modulation_end_travel,
                                         v.clutch.cushion_travel, v.clutch.cushion_force)
    max_steps = int(max_time / dt)
    history = np.empty((max_steps + 1, len(COLUMNS)))
    red = model.reduced
    c = v.clutch
    e = v.engine
    # Step by step through the lock-up check too (hold stride 1), so the time series is uniform.
    status, rows, lock_time, energy = integrate_driveoff(
        history, dt, zone_force, end_force, model.torque_per_unit_force,
        c.friction_coefficient, c.fade_temperature, c.fade_rate, c.minimum_friction_coefficient,
        e.inertia, e.full_load_speed, e.full_load_torque, float(e.full_load_speed[0]), v.driver.launch_speed,
        model.driveline_phi, model.driveline_gamma, red.input_inertia,
        red.propeller_stiffness, red.propeller_damping, red.drive_stiffness, red.drive_damping,
        *model.resistance, model.thermal_phi, model.thermal_gamma, temps0, v.road.ambient_temperature,
        int(round(model.lockup_hold_time / dt)), 1, model.driveline_phi[2:], model.driveline_gamma[2:],
        model.thermal_phi, model.thermal_gamma, max_steps, True)
    history = history[:rows]
    if status == STALLED:
        t = history[-1, 0]
        raise LaunchError(
            f"engine stalls {t:.2f} s into the drive-off: its speed fell below the lowest speed of the "
            f"full-load curve ({e.full_load_speed[0] * 30 / np.pi:.0f} rpm); the clutch takes more torque than "
            f"the engine gives at wide-open throttle (modulation zone {zone_duration:.2f} s, profile {profile})",
            kind="stall")
    if status != SYNCHRONISED:
        raise LaunchError(
            f"no synchronisation within {max_time:.0f} s (modulation zone {zone_duration:.2f} s, profile "
            f"{profile}): the clutch capacity at the end of the modulation zone cannot move the truck on this "
            f"grade, or the lock-up never holds", kind="no-synchronisation")
    return Simulation(zone_duration=zone_duration, slip_time=lock_time, energy=float(energy), history=history)


@dataclass
class DriveOffResult:
    """A converged drive-off with its time series."""

    vehicle: VehicleSpec
    profile: int
    slip_time: float  #: s
    energy: float  #: clutch friction energy, J
    friction_area: float  #: m² (Eq. 35)
    iterations: int
    converged: bool
    method: str  #: "secant", "brentq" (safeguarded) or "imposed zone"
    simulation: Simulation
    iteration_history: list = field(default_factory=list)  #: (assumed, calculated) slip times, s

    @property
    def specific_energy(self):
        """Friction energy per unit friction area, J/m² (Eq. 35)."""
        return clutch.specific_energy(self.energy, self.friction_area)

    @property
    def mean_specific_friction_power(self):
        """Specific energy over the slip time, W/m² (the engagement's mean)."""
        return self.specific_energy / self.slip_time

    @property
    def end_temperatures(self):
        return self.simulation.end_temperatures

    def scalars(self) -> dict:
        """Headline numbers, in the units of the paper's Table 1 where it has them."""
        return {
            "profile": self.profile,
            "slip_time_s": self.slip_time,
            "energy_J": self.energy,
            "specific_energy_J_per_cm2": self.specific_energy / 1e4,
            "mean_specific_friction_power_W_per_cm2": self.mean_specific_friction_power / 1e4,
            "iterations": self.iterations,
            "converged": self.converged,
            "method": self.method,
        }

    def to_dataframe(self) -> pd.DataFrame:
        """Time series up to the end of the lock-up hold (columns: see COMMON names)."""
        h = self.simulation.history
        df = pd.DataFrame(h, columns=COLUMNS)
        ratio = self.vehicle.driveline.gear_ratio
        total = ratio * self.vehicle.driveline.final_drive_ratio
        # The integrator's speeds are reduced to the input shaft; report physical ones.
        df["final_drive_speed_rad_s"] = df["final_drive_speed_rad_s"] / ratio
        df["wheel_speed_rad_s"] = df["wheel_speed_rad_s"] / total
        df["pedal_position"] = pedal.pedal_position(df["time_s"] / self.simulation.zone_duration, self.profile)
        for node in ("plate", "flywheel", "housing"):
            df[f"{node}_temp_C"] = df.pop(f"{node}_temp_K") - 273.15
        df["locked"] = df["locked"].astype(bool)
        df["held"] = df["held"].astype(bool)
        return df


def paper_iteration(model: DriveOffModel, profile: int, temperatures=None, initial_guess=None,
                    tolerance: float = SLIP_TIME_TOLERANCE, max_iterations: int = MAX_ITERATIONS):
    """The paper's procedure, Eq. 4 as corrected: mean update, stop below 1 %.

    Returns (simulation, iterations, converged, [(assumed, calculated), ...]).
    The stopping rule tests the step, not the distance to the fixed point:
    when the calculated slip time changes almost as fast as the assumed one,
    it stops well short of the fixed point (the book quantifies this).
    """
    assumed = model.vehicle.driver.initial_slip_time if initial_guess is None else initial_guess
    trace = []
    for iteration in range(1, max_iterations + 1):
        run = simulate(model, profile, assumed, temperatures)
        trace.append((assumed, run.slip_time))
        if abs(run.slip_time - assumed) < tolerance * run.slip_time:
            return run, iteration, True, trace
        assumed = 0.5 * (assumed + run.slip_time)  # Eq. 4, corrected: the mean, not half the difference
    return run, max_iterations, False, trace


def find_fixed_point(calculated, first_guess: float, tolerance: float = FIXED_POINT_TOLERANCE,
                     max_iterations: int = MAX_ITERATIONS):
    """Solve t = calculated(t) for the modulation-zone duration t.

    Secant method on calculated(t) - t, its second point the paper's mean
    update (Eq. 4), stopped when the next step would move the zone by less
    than ``tolerance`` relative (:func:`fixed_point_settled`); brentq on a bracket if a
    secant step fails.

    Returns
    -------
    zone : float
    converged : bool
        Whether ``zone`` is a fixed point (False where the residual jumps
        across zero instead: the slip-time map has no fixed point there).
    method : str
        "secant" or "brentq".
    trace : list of (assumed, calculated)
    """
    trace = []

    def residual_at(zone):
        slip = calculated(zone)
        trace.append((zone, slip))
        return slip - zone

    prev_zone, prev_residual = first_guess, residual_at(first_guess)
    zone = first_guess + 0.5 * prev_residual  # the paper's mean update gives the second point
    for _ in range(max_iterations):
        residual = residual_at(zone)
        moved = residual != prev_residual and zone != prev_zone
        gradient = (residual - prev_residual) / (zone - prev_zone) if moved else np.nan
        if fixed_point_settled(residual, trace[-1][1], gradient, tolerance):
            return zone, True, "secant", trace
        if not moved:
            break
        step = residual / gradient
        prev_zone, prev_residual, zone = zone, residual, zone - step
        if not np.isfinite(zone) or zone <= 0.0:
            break
    high = 2.0 * max(t for pair in trace for t in pair)
    try:
        root = brentq(residual_at, 0.05, high, xtol=1e-5, rtol=tolerance)
    except ValueError:
        return trace[-1][0], False, "secant", trace
    # brentq also closes in on a jump of the residual across zero (the lock holds
    # for one zone and breaks for the next), where no zone equals its slip time.
    # At a true root its bracket leaves the residual well below ten tolerances.
    if not any(zone == root for zone, _ in trace):
        residual_at(root)
    slip = next(calculated_slip for zone, calculated_slip in reversed(trace) if zone == root)
    return root, abs(slip - root) < 10.0 * tolerance * slip, "brentq", trace


def solve_slip_time(model: DriveOffModel, profile: int, temperatures=None, initial_guess=None,
                    tolerance: float = FIXED_POINT_TOLERANCE, max_iterations: int = MAX_ITERATIONS):
    """The drive-off whose modulation zone lasts as long as the slip it produces (Eq. 4's fixed point).

    Returns (simulation, simulations used, converged, method, [(assumed, calculated), ...]).
    """
    runs = {}

    def calculated(zone):
        runs[zone] = simulate(model, profile, zone, temperatures)
        return runs[zone].slip_time

    guess = model.vehicle.driver.initial_slip_time if initial_guess is None else initial_guess
    zone, converged, method, trace = find_fixed_point(calculated, guess, tolerance, max_iterations)
    run = runs[zone] if zone in runs else simulate(model, profile, zone, temperatures)
    return run, len(trace), converged, method, trace


def simulate_driveoff(vehicle: VehicleSpec, profile: int, plate_temperature=None, model: DriveOffModel | None = None,
                      temperatures=None, initial_guess=None, zone_duration=None) -> DriveOffResult:
    """Drive-off from rest with the slip-time iteration (Sections 2.1, 3.1).

    Parameters
    ----------
    vehicle : VehicleSpec
    profile : {1, 2, 3}
    plate_temperature : float, optional
        Pressure-plate temperature at the start, K (the flywheel and housing
        keep their initial values); overrides ``temperatures``' first entry.
    model : DriveOffModel, optional
        Reuse a model already built for this vehicle.
    temperatures : array_like of 3, optional
        Plate, flywheel, housing temperatures at the start, K.
    initial_guess : float, optional
        First assumed slip time, s (default: the vehicle file's).
    zone_duration : float, optional
        Impose the modulation zone's duration, s, instead of iterating: a
        driver who releases the pedal over this time whatever the clutch does
        (e.g. the slow "extraordinary" launches of Section 4.3).
    """
    if profile not in pedal.PROFILES:
        raise ValueError(f"unknown pedal profile {profile!r}: use 1, 2 or 3")
    model = build_model(vehicle) if model is None else model
    temperatures = np.array(vehicle.thermal.initial_temperatures if temperatures is None else temperatures, dtype=float)
    if plate_temperature is not None:
        temperatures[0] = plate_temperature
    if zone_duration is not None:
        run = simulate(model, profile, zone_duration, temperatures)
        iterations, converged, method, trace = 1, True, "imposed zone", [(zone_duration, run.slip_time)]
    else:
        run, iterations, converged, method, trace = solve_slip_time(model, profile, temperatures, initial_guess)
    return DriveOffResult(vehicle=vehicle, profile=profile, slip_time=run.slip_time, energy=run.energy,
                          friction_area=model.friction_area, iterations=iterations, converged=converged,
                          method=method, simulation=run, iteration_history=trace)
