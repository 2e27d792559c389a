"""Physics checks of the drive-off model: conservation, limits, convergence, trends."""
import dataclasses
from pathlib import Path

import numpy as np
import pytest

from clutchstudy import driveline, pedal
from clutchstudy.driveoff import LaunchError, paper_iteration, simulate, simulate_driveoff, solve_slip_time
from clutchstudy.integrator import COL
from clutchstudy.linear import linear_clutch_energy, linear_model, linear_slip_time
from clutchstudy.model import build_model, reduce_driveline, reduced_resistance
from clutchstudy.statespace import zero_order_hold
from clutchstudy.vehicle import load_vehicle

REFERENCE = Path(__file__).resolve().parents[1] / "data" / "vehicles" / "reference-truck.yaml"


@pytest.fixture(scope="module")
def truck():
    return load_vehicle(REFERENCE)


@pytest.fixture(scope="module")
def model(truck):
    return build_model(truck)


def replace(vehicle, section, **changes):
    return dataclasses.replace(vehicle, **{section: dataclasses.replace(getattr(vehicle, section), **changes)})


def energy_terms(model, history):
    """Each energy of the drive-off from its history (reduced coordinates), J."""
    red, e = model.reduced, model.vehicle.engine
    dt = np.diff(history[:, COL["time_s"]])
    mid = lambda name: 0.5 * (history[1:, COL[name]] + history[:-1, COL[name]])  # noqa: E731
    w_e, w_t, w_d, w_w = (history[:, COL[n]] for n in ("engine_speed_rad_s", "input_shaft_speed_rad_s",
                                                        "final_drive_speed_rad_s", "wheel_speed_rad_s"))
    twist_p, twist_d = history[:, COL["propeller_twist_rad"]], history[:, COL["drive_shaft_twist_rad"]]
    torque_e = history[1:, COL["engine_torque_Nm"]]
    kinetic = lambda i: 0.5 * (e.inertia * w_e[i] ** 2 + red.input_inertia * w_t[i] ** 2  # noqa: E731
                               + red.final_drive_inertia * w_d[i] ** 2 + red.vehicle_inertia * w_w[i] ** 2)
    spring = 0.5 * (red.propeller_stiffness * twist_p[-1] ** 2 + red.drive_stiffness * twist_d[-1] ** 2)
    damping = np.sum(dt * (red.propeller_damping * 0.5 * ((w_t - w_d)[1:] ** 2 + (w_t - w_d)[:-1] ** 2)
                           + red.drive_damping * 0.5 * ((w_d - w_w)[1:] ** 2 + (w_d - w_w)[:-1] ** 2)))
    road = np.sum(dt * history[1:, COL["resistance_torque_Nm"]] * mid("wheel_speed_rad_s"))
    engine_work = np.sum(dt * torque_e * mid("engine_speed_rad_s"))
    heat = history[-1, COL["energy_J"]]
    return engine_work, kinetic(-1) - kinetic(0), spring, damping, road, heat


@pytest.mark.parametrize("profile", [1, 2, 3])
def test_energy_balance_closes(model, profile):
    """Engine work = clutch heat + kinetic and spring energy + damping + road work, within 0.5 %."""
    run = simulate(model, profile, 2.0)
    work, kinetic, spring, damping, road, heat = energy_terms(model, run.history)
    balance = heat + kinetic + spring + damping + road
    assert heat > 0.2 * work  # the clutch takes a large share: the check is not dominated by one term
    assert abs(balance - work) / work < 0.005


def test_trajectory_integral_matches_reported_energy(truck):
    result = simulate_driveoff(truck, 1)
    df = result.to_dataframe()
    slip = df["engine_speed_rad_s"] - df["input_shaft_speed_rad_s"]
    power = df["clutch_torque_Nm"] * slip.clip(lower=0)
    mask = df["time_s"] <= result.slip_time
    integral = np.trapezoid(power[mask], df["time_s"][mask])
    assert abs(integral - result.energy) / result.energy < 0.01


def test_rigid_limit_of_the_reduced_driveline(model):
    """With very stiff shafts the reduced driveline accelerates as one inertia J_eq (NOTES erratum 3)."""
    red = model.reduced
    scale = 1e4
    A, B = driveline.reduced_state_matrices(red.input_inertia, red.final_drive_inertia, red.vehicle_inertia,
                                            scale * red.propeller_stiffness, np.sqrt(scale) * red.propeller_damping,
                                            scale * red.drive_stiffness, np.sqrt(scale) * red.drive_damping)
    phi, gamma = zero_order_hold(A, B, 1e-3)
    x, torque, load = np.zeros(5), 1500.0, 700.0
    for _ in range(2000):
        x = phi @ x + gamma @ np.array([torque, load])
    expected = (torque - load) / red.rigid_inertia * 2.0
    assert x[4] == pytest.approx(expected, rel=2e-3)
    assert x[0] == pytest.approx(expected, rel=2e-3)
    j_eq = driveline.rigid_equivalent_inertia(
        model.vehicle.driveline.input_inertia, model.vehicle.driveline.final_drive_inertia,
        red.vehicle_inertia * red.total_ratio**2, model.vehicle.driveline.gear_ratio,
        model.vehicle.driveline.final_drive_ratio)
    assert red.rigid_inertia == pytest.approx(j_eq, rel=1e-12)


def test_stiffer_shafts_converge(truck):
    """The drive-off approaches a limit as the shafts stiffen (the rigid driveline)."""
    slips = []
    for factor in (1.0, 10.0, 100.0):
        d = truck.driveline
        shafts = {n: dataclasses.replace(getattr(d, n), shear_modulus=getattr(d, n).shear_modulus * factor)
                  for n in ("propeller_shaft", "drive_shaft_left", "drive_shaft_right")}
        stiff = dataclasses.replace(truck, driveline=dataclasses.replace(d, **shafts))
        slips.append(simulate(build_model(stiff), 1, 2.0).slip_time)
    assert abs(slips[2] - slips[1]) < abs(slips[1] - slips[0]) + 1e-3
    assert abs(slips[2] - slips[1]) / slips[2] < 0.02


def test_step_size_convergence(truck):
    """Error against a fine step falls about as the step squared; 2 ms is within 1e-4."""
    runs = {dt: simulate(build_model(truck, step=dt), 1, 2.0) for dt in (4e-3, 2e-3, 0.5e-3)}
    fine = runs[0.5e-3]
    err = {dt: max(abs(r.slip_time - fine.slip_time) / fine.slip_time, abs(r.energy - fine.energy) / fine.energy)
           for dt, r in runs.items() if dt != 0.5e-3}
    assert err[2e-3] < err[4e-3] / 2.5
    assert err[2e-3] < 1e-4


def test_agrees_with_solve_ivp_reference(model):
    from clutchstudy.baseline import simulate_reference
    fast = simulate(model, 1, 2.0)
    slip, energy = simulate_reference(model, 1, 2.0)
    assert fast.slip_time == pytest.approx(slip, rel=2e-4)
    assert fast.energy == pytest.approx(energy, rel=2e-4)


def test_linear_model_closed_form(truck):
    lin = linear_model(truck)
    red = reduce_driveline(truck)
    load = float(reduced_resistance(truck, 0.0))
    torque = float(np.max(truck.engine.full_load_torque))
    w = truck.driver.launch_speed
    assert lin.slip_time == pytest.approx(w * red.rigid_inertia / (torque - load), rel=1e-12)
    assert lin.energy == pytest.approx(w * lin.slip_time * torque / 2, rel=1e-12)
    assert linear_clutch_energy(168.3, 1.07, 1900.0) / 1999.6e-4 / 1e4 == pytest.approx(85.54, rel=1e-3)
    assert linear_slip_time(100.0, 1000.0, 500.0, 5.0) == pytest.approx(1.0)


@pytest.mark.parametrize("section,field,values", [
    ("road", "grade", (0.10, 0.12, 0.14)),
    ("body", "mass", (45e3, 52e3, 58e3)),
])
def test_energy_rises_with_grade_and_mass(truck, section, field, values):
    energies = [simulate_driveoff(replace(truck, section, **{field: v}), 1).energy for v in values]
    assert energies[0] < energies[1] < energies[2]


def test_hotter_plate_slips_longer(truck):
    """Above the fade temperature μ falls, so the clutch slips longer and takes more energy."""
    cool = simulate_driveoff(truck, 1, plate_temperature=120 + 273.15)
    hot = simulate_driveoff(truck, 1, plate_temperature=200 + 273.15)
    assert hot.slip_time > cool.slip_time
    assert hot.energy > cool.energy


@pytest.mark.parametrize("profile", [1, 2, 3])
def test_profile_endpoints_and_monotonic(profile):
    tau = np.linspace(0, 1, 201)
    s = pedal.pedal_position(tau, profile)
    assert s[0] == 0.0 and s[-1] == 1.0
    assert np.all(np.diff(s) >= 0)
    assert pedal.pedal_position(1.5, profile) == 1.0
    assert np.all(pedal.pedal_speed(tau, profile) >= 0)


def test_profiles_differ_in_timing():
    tau = 0.3
    assert pedal.pedal_position(tau, 2) < pedal.pedal_position(tau, 1) < pedal.pedal_position(tau, 3)


def test_fixed_point_solvers_agree(model):
    """Secant and the brentq safeguard find the same fixed point; the paper's 1 % rule stops short of it."""
    fixed, iterations, converged, method, trace = solve_slip_time(model, 1, None)
    assert converged and method == "secant" and iterations == len(trace)
    assumed, calculated = trace[-1]
    assert abs(calculated - assumed) < 1e-4 * calculated  # the stopping rule is stricter still
    assert fixed.zone_duration == assumed
    safe, _, converged_b, method_b, _ = solve_slip_time(model, 1, None, max_iterations=0)
    assert converged_b and method_b == "brentq"
    assert safe.slip_time == pytest.approx(fixed.slip_time, rel=1e-3)
    paper, _, paper_converged, paper_trace = paper_iteration(model, 1, None)
    assert paper_converged
    last_assumed, last_calculated = paper_trace[-1]
    assert abs(last_calculated - last_assumed) < 0.01 * last_calculated
    # The step is below 1 % but the distance to the fixed point is not: the rule's flaw.
    assert abs(paper.slip_time - fixed.slip_time) > 0.01 * fixed.slip_time


@pytest.mark.parametrize("truck_file", ["reference-truck", "medium-truck"])
@pytest.mark.parametrize("profile", [1, 2, 3])
def test_fixed_point_is_solved_to_its_tolerance(truck_file, profile):
    """The accepted zone is within 1e-4 of the fixed point itself (solved to 1e-9), not merely where the
    residual is small: with the slip time growing at up to 0.95 of the zone, a residual of 1e-4 would
    leave the zone 2e-3 away (as the paper's own rule does, erratum 14)."""
    vehicle = load_vehicle(Path(__file__).resolve().parents[1] / "data" / "vehicles" / f"{truck_file}.yaml")
    m = build_model(vehicle)
    hot = vehicle.thermal.initial_temperatures + np.array([200.0, 0.0, 0.0])
    for temps in (None, hot):
        run = solve_slip_time(m, profile, temps)[0]
        tight = solve_slip_time(m, profile, temps, tolerance=1e-9)[0]
        assert run.zone_duration == pytest.approx(tight.zone_duration, rel=1e-4)
        assert run.slip_time == pytest.approx(tight.slip_time, rel=1e-4)


def test_a_slip_time_map_without_fixed_point_is_not_called_converged():
    """The medium truck, 10 % lighter on an 8 % grade, profile 2: near a 1.04 s zone the lock holds for
    one zone and breaks for the next, so the calculated slip time jumps from 1.04 s to 1.23 s and no
    zone equals its slip.  brentq closes in on the jump; the result must say it is not a fixed point."""
    from clutchstudy.calibration import with_parameters
    medium = load_vehicle(Path(__file__).resolve().parents[1] / "data" / "vehicles" / "medium-truck.yaml")
    lighter = with_parameters(medium, {"vehicle.mass": medium.body.mass * 0.9, "road.grade": 0.08})
    result = simulate_driveoff(lighter, 2)
    assert result.method == "brentq" and not result.converged
    assert abs(result.slip_time - result.simulation.zone_duration) > 1e-3 * result.slip_time
    jumps = [calculated for zone, calculated in result.iteration_history
             if abs(zone - result.simulation.zone_duration) < 1e-3]
    assert max(jumps) - min(jumps) > 0.1


def test_stall_is_reported(truck):
    grabby = replace(replace(truck, "clutch", friction_coefficient=0.9), "driver", modulation_end_travel=1.0e-3)
    with pytest.raises(LaunchError) as info:
        simulate(build_model(grabby), 1, 0.2)
    assert info.value.kind == "stall" and "stalls" in str(info.value)


def test_no_synchronisation_is_reported(truck):
    weak = replace(truck, "driver", modulation_end_travel=0.3e-3)
    with pytest.raises(LaunchError) as info:
        simulate_driveoff(weak, 1)
    assert info.value.kind == "no-synchronisation"


def test_vehicle_held_until_drive_torque_exceeds_load(model):
    h = simulate(model, 1, 2.0).history
    held = h[:, COL["held"]] > 0
    assert held[0] and not held[-1]
    assert np.all(h[held, COL["wheel_speed_rad_s"]] == 0.0)
    assert np.all(h[:, COL["wheel_speed_rad_s"]] >= 0.0)  # no roll-back
