"""Compiled time stepping of one drive-off: engine, stick-slip clutch, driveline, heat.

The step is small and fixed.  The reduced driveline is linear between the
clutch and the road, so it advances with its exact zero-order-hold matrices
(one per clutch/vehicle mode, see :func:`clutchstudy.model.driveline_modes`);
the engine's WOT curve is the only nonlinearity while slipping and is
advanced with Heun's method.  The thermal network advances exactly for the
step's mean friction power, so μ follows the plate temperature as it rises.

Synchronisation is a lock-up that *holds*: the clutch locks when the slip
speed crosses zero and the torque needed to keep engine and input shaft
together is within the clutch's capacity; the drive-off ends once it has stayed
locked for ``hold_steps``.  A brief touch that breaks loose again (a light
input shaft winding the compliant drive shafts) does not count.  The vehicle
is held, not rolling back, while the drive-shaft torque is below the road load
at rest.
"""
from __future__ import annotations

import numpy as np
from numba import njit

from . import clutch, pedal

#: Columns of the history array the integrator fills, one row per step end.
COLUMNS = (
    "time_s", "engine_speed_rad_s", "input_shaft_speed_rad_s", "propeller_twist_rad",
    "final_drive_speed_rad_s", "drive_shaft_twist_rad", "wheel_speed_rad_s",
    "clutch_torque_Nm", "engine_torque_Nm", "friction_power_W", "energy_J",
    "clamp_force_N", "plate_temp_K", "flywheel_temp_K", "housing_temp_K",
    "locked", "held", "resistance_torque_Nm",
)
COL = {name: i for i, name in enumerate(COLUMNS)}

SYNCHRONISED, STALLED, TIMED_OUT = 0, 1, 2

_friction_coefficient = njit(cache=True)(clutch.friction_coefficient)
_cushion_force = njit(cache=True)(clutch.cushion_force)
_position_in_zone = njit(cache=True)(pedal.position_in_zone)
_pressure_plate_travel = njit(cache=True)(pedal.pressure_plate_travel)


@njit(cache=True)
def clamp_forces(profile, zone_duration, dt, modulation_end_travel, cushion_travel, cushion_force):
    """Clamp force at each step's midpoint over the modulation zone, and after it, N.

    Midpoints make the force second-order accurate in time.  The single
    drive-off and the batch both build their forces here.

    Returns
    -------
    zone_force : ndarray, shape (ceil(zone_duration / dt),)
    end_force : float
        At the end of the zone (``modulation_end_travel``), held after it.
    """
    n_zone = int(np.ceil(zone_duration / dt))
    travel = np.empty(n_zone)
    for k in range(n_zone):
        tau = min(1.0, (k + 0.5) * dt / zone_duration)
        travel[k] = _pressure_plate_travel(_position_in_zone(tau, profile), modulation_end_travel)
    return (_cushion_force(travel, cushion_travel, cushion_force),
            _cushion_force(modulation_end_travel, cushion_travel, cushion_force))


@njit(cache=True)
def _interp(x, xs, ys):
    """Linear interpolation in a table, ends held (numpy.interp for one scalar, without its allocation)."""
    n = xs.shape[0]
    if x <= xs[0]:
        return ys[0]
    if x >= xs[n - 1]:
        return ys[n - 1]
    low, high = 0, n - 1
    while high - low > 1:
        mid = (low + high) // 2
        if xs[mid] <= x:
            low = mid
        else:
            high = mid
    return ys[low] + (ys[high] - ys[low]) * (x - xs[low]) / (xs[high] - xs[low])


@njit(cache=True)
def _advance(phi, gamma, x, u0, u1, out):
    for i in range(5):
        acc = gamma[i, 0] * u0 + gamma[i, 1] * u1
        for j in range(5):
            acc += phi[i, j] * x[j]
        out[i] = acc


@njit(cache=True)
def _record(history, row, t, w_e, x, t_clutch, t_engine, power, energy, force, temps, locked, held, t_res):
    history[row, 0] = t
    history[row, 1] = w_e
    for i in range(5):
        history[row, 2 + i] = x[i]
    history[row, 7] = t_clutch
    history[row, 8] = t_engine
    history[row, 9] = power
    history[row, 10] = energy
    history[row, 11] = force
    history[row, 12] = temps[0]
    history[row, 13] = temps[1]
    history[row, 14] = temps[2]
    history[row, 15] = 1.0 if locked else 0.0
    history[row, 16] = 1.0 if held else 0.0
    history[row, 17] = t_res


@njit(cache=True)
def integrate_driveoff(history, dt, zone_force, end_force, torque_per_force,
                       mu_nominal, fade_temperature, fade_rate, mu_minimum,
                       engine_inertia, wot_speed, wot_torque, stall_speed, launch_speed,
                       phi, gamma, input_inertia, k_p, c_p, k_d, c_d,
                       res0, res1, res2, th_phi, th_gamma, temps0, ambient, hold_steps,
                       hold_stride, hold_phi, hold_gamma, hold_th_phi, hold_th_gamma, max_steps, every_step):
    """Integrate one drive-off from rest, at most ``max_steps`` steps; fill ``history``.

    With ``every_step`` a row per step end (the time series, ``max_steps``
    + 1 rows needed); without, only the start and the final state (rows 0
    and 1), which is all a batch keeps.

    Once the modulation zone is over and the clutch is locked, the lock-up
    check may advance ``hold_stride`` steps at a time with ``hold_phi`` and
    ``hold_gamma`` (the locked modes, moving and held, discretised over the
    longer step) and ``hold_th_phi``/``hold_th_gamma`` (the thermal network
    over it).  A long step whose end breaks the lock is not taken: the
    integration goes on step by step from its start, as with
    ``hold_stride`` 1, so the break is found at the step where it happens.

    Returns
    -------
    status : int
        SYNCHRONISED, STALLED (engine below its lowest mapped speed) or
        TIMED_OUT (no lasting lock-up within ``max_steps`` steps).
    rows : int
        Rows of ``history`` filled.
    lock_time : float
        Time the lasting lock-up began, s (interpolated within the step).
    lock_energy : float
        Friction energy at the end of the step after the lock began, J
        (the clutch energy of the drive-off).
    """
    n_zone = zone_force.shape[0]
    x = np.zeros(5)
    x_new = np.zeros(5)
    temps = temps0.copy()
    temps_new = np.zeros(3)
    w_e = launch_speed
    locked = False
    held = True
    lock_time = -1.0
    lock_energy = np.nan
    locked_steps = 0
    energy = 0.0
    inertia_sum = engine_inertia + input_inertia
    fine_until = 0  # a long hold step broke the lock: step by step until here
    _record(history, 0, 0.0, w_e, x, 0.0, _interp(w_e, wot_speed, wot_torque), 0.0, 0.0,
            zone_force[0] if n_zone > 0 else end_force, temps, locked, held, res0)
    row = 0
    k = 0
    while k < max_steps:
        t = k * dt
        force = zone_force[k] if k < n_zone else end_force
        mu = _friction_coefficient(temps[0], mu_nominal, fade_temperature, fade_rate, mu_minimum)
        capacity = mu * force * torque_per_force
        w_w = x[4]
        t_res = res0 + res1 * w_w + res2 * w_w * w_w
        t_engine = _interp(w_e, wot_speed, wot_torque)
        mode = (2 if locked else 0) + (1 if held else 0)
        power = 0.0
        energy_before = energy
        steps = 1
        if locked and hold_stride > 1 and k >= n_zone and k >= fine_until and k + hold_stride <= max_steps:
            _advance(hold_phi[mode - 2], hold_gamma[mode - 2], x, t_engine, t_res, x_new)
            torque_prop = k_p * x_new[1] + c_p * (x_new[0] - x_new[2])
            t_clutch = (input_inertia * t_engine + engine_inertia * torque_prop) / inertia_sum
            if abs(t_clutch) > capacity:
                fine_until = k + hold_stride
                continue
            steps = hold_stride
            w_e_new = x_new[0]
            locked_steps += hold_stride
        elif locked:
            _advance(phi[mode], gamma[mode], x, t_engine, t_res, x_new)
            w_e_new = x_new[0]
            torque_prop = k_p * x_new[1] + c_p * (x_new[0] - x_new[2])
            t_clutch = (input_inertia * t_engine + engine_inertia * torque_prop) / inertia_sum
            if abs(t_clutch) > capacity:
                locked = False
                locked_steps = 0
                lock_time = -1.0
            else:
                locked_steps += 1
        else:
            slip_old = w_e - x[0]
            t_clutch = capacity if slip_old >= 0.0 else -capacity
            a1 = (t_engine - t_clutch) / engine_inertia
            a2 = (_interp(w_e + dt * a1, wot_speed, wot_torque) - t_clutch) / engine_inertia
            w_e_new = w_e + 0.5 * dt * (a1 + a2)
            _advance(phi[mode], gamma[mode], x, t_clutch, t_res, x_new)
            slip_new = w_e_new - x_new[0]
            if slip_old * slip_new <= 0.0 and slip_old != slip_new:
                # Slip crosses zero inside the step: the friction power falls
                # linearly to zero at the crossing.
                frac = slip_old / (slip_old - slip_new)
                power = 0.5 * abs(t_clutch) * (abs(slip_old) * frac + abs(slip_new) * (1.0 - frac))
                t_engine_new = _interp(w_e_new, wot_speed, wot_torque)
                torque_prop = k_p * x_new[1] + c_p * (x_new[0] - x_new[2])
                needed = (input_inertia * t_engine_new + engine_inertia * torque_prop) / inertia_sum
                if abs(needed) <= capacity:
                    locked = True
                    locked_steps = 0
                    lock_time = t + frac * dt
                    common = (engine_inertia * w_e_new + input_inertia * x_new[0]) / inertia_sum
                    w_e_new = common
                    x_new[0] = common
            else:
                power = 0.5 * t_clutch * (slip_old + slip_new)
        energy += power * dt
        if locked and locked_steps == 0:
            # The energy at the end of the step after the lock (locked, no more
            # friction power), rounding the lock time down to its step.
            lock_energy = energy_before if int(lock_time / dt) + 1 <= k else energy
        if steps == 1:
            for i in range(3):
                temps_new[i] = th_phi[i, 0] * temps[0] + th_phi[i, 1] * temps[1] + th_phi[i, 2] * temps[2] \
                    + th_gamma[i, 0] * power + th_gamma[i, 1] * ambient
        else:
            for i in range(3):
                temps_new[i] = hold_th_phi[i, 0] * temps[0] + hold_th_phi[i, 1] * temps[1] \
                    + hold_th_phi[i, 2] * temps[2] + hold_th_gamma[i, 1] * ambient
        for i in range(3):
            temps[i] = temps_new[i]
        if held:
            torque_drive = k_d * x_new[3] + c_d * (x_new[2] - x_new[4])
            if torque_drive > res0:
                held = False
        elif x_new[4] < 0.0:
            # No roll-back: the driver's brake (or hill-start aid) holds the truck.
            x_new[4] = 0.0
            held = True
        for i in range(5):
            x[i] = x_new[i]
        w_e = w_e_new
        k += steps
        row = row + 1 if every_step else 1
        _record(history, row, t + steps * dt, w_e, x, t_clutch, t_engine, power, energy, force, temps, locked, held,
                t_res)
        if w_e < stall_speed:
            return STALLED, row + 1, lock_time, lock_energy
        if locked and locked_steps >= hold_steps:
            return SYNCHRONISED, row + 1, lock_time, lock_energy
    return TIMED_OUT, row + 1, lock_time, lock_energy
