"""Batch drive-offs and duty cycles reproduce the single drive-off (issues 7 and 11)."""
import dataclasses
import os
import subprocess
import sys

import numpy as np
import pandas as pd
import pytest

from clutchstudy import automated
from clutchstudy.numerics.model import DEFAULT_STEP, build_model, launch_vehicle
from clutchstudy.simulation.batch import (
    BATCH_STATUSES,
    LIMIT_COLUMNS,
    RESULT_COLUMNS,
    SINGLE_DRIVEOFF_NUMERICS,
    batch_benchmark,
    batch_cycles,
    batch_driveoffs,
)
from clutchstudy.simulation.cycle import run_cycle
from clutchstudy.simulation.driveoff import (
    HOLD_STATUSES,
    LaunchError,
    Numerics,
    Starts,
    simulate,
    simulate_driveoff,
    solve_launches,
)
from clutchstudy.study.calibration import with_parameters
from clutchstudy.vehicles.vehicle import load_vehicle

REFERENCE = "data/vehicles/reference-truck.yaml"
MEDIUM = "data/vehicles/medium-truck.yaml"
AGREEMENT = 1e-3  # the 0.1 %, on slip time and energy
PEAK_AGREEMENT = 5e-3  # peaks of the batch step against the single drive-off's (1.3e-3 measured)


def _load(path):
    from clutchstudy.publishing.book import resolve_repo_path
    return load_vehicle(resolve_repo_path(path))


#: A very light truck whose wheels spin with the load-adaptive driver's first hold: 10 t on 4 %, with a
#: less of its weight on the driven axles (0.43) than the reference truck.
SPINNING_TRUCK = {"vehicle.mass": 10e3, "road.grade": 0.04, "vehicle.driven_axle_share": 0.43}


@pytest.fixture(scope="module")
def variants(truck):
    """Members of every regime: the three profiles (the engine's hold), a flatter, a heavier, a light
    (the launch acceleration's hold) and a flat-road truck, a very light truck whose driver backs off after
    the wheels spin (the adhesion's hold), a pedal whose schedule stays below every hold (fixed point) and
    a driver's shortest release as an override (release limited)."""
    vehicles = [truck, truck, truck, with_parameters(truck, {"road.grade": 0.10}),
                with_parameters(truck, {"vehicle.mass": truck.body.mass * 1.1}),
                with_parameters(truck, {"vehicle.mass": 20e3}), with_parameters(truck, {"road.grade": 0.0}),
                with_parameters(truck, SPINNING_TRUCK),
                with_parameters(truck, {"driver.modulation_end_travel": 0.6e-3}),
                with_parameters(truck, {"driver.minimum_release_time": 3.0})]
    return vehicles, [1, 2, 3, 3, 2, 1, 1, 3, 1, 1]


def test_exact_mode_repeats_simulate_driveoff_bit_for_bit(variants):
    """The single drive-off's numerics: the same zones searched, the same numbers to the last bit."""
    vehicles, profiles = variants
    table = batch_driveoffs(vehicles, profiles, **SINGLE_DRIVEOFF_NUMERICS)
    assert list(table.columns) == list(RESULT_COLUMNS)
    assert {"fixed_point", "release_limited", *HOLD_STATUSES} <= set(table["status"])
    for (_, row), v, p in zip(table.iterrows(), vehicles, profiles):
        single = simulate_driveoff(v, p)
        assert row["status"] == single.status and row["sound"] == single.sound and row["error"] == ""
        assert row["zone_duration_s"] == single.zone_duration
        assert row["slip_time_s"] == single.slip_time
        assert row["energy_J"] == single.energy
        assert row["specific_energy_J_per_cm2"] == single.specific_energy / 1e4
        assert row["lock_speed_ratio"] == single.lock_speed_ratio
        for column, name in LIMIT_COLUMNS.items():
            assert row[column] == single.limits[name].value
        assert row["limits_exceeded"].split() == single.limits_exceeded
        assert row["iterations"] == single.iterations and row["presolve_iterations"] == 0


@pytest.mark.parametrize("case", ["profile 1", "profile 2", "profile 3", "automated", "hot plate", "backs off",
                                  "common release", "imposed zone"])
def test_single_drive_off_is_a_batch_of_one(truck, case):
    """simulate_driveoff and a batch of one on the single drive-off's numerics: the same status, zone, slip
    time, energy, limits and runs to the last bit, and the run the single drive-off repeats for its time
    series has the batch's numbers to the last bit."""
    vehicle, profile, options = {
        "profile 1": (truck, 1, {}), "profile 2": (truck, 2, {}), "profile 3": (truck, 3, {}),
        "automated": (truck, "automated", {}),
        "hot plate": (truck, 2, {"temperatures": [573.15, *truck.thermal.initial_temperatures[1:]]}),
        "backs off": (with_parameters(truck, SPINNING_TRUCK), 3, {}),
        "common release": (truck, 3, {"reading": "common_release"}),
        "imposed zone": (truck, 2, {"zone_durations": 2.5}),
    }[case]
    single_options = {"zone_duration" if k == "zone_durations" else k: v for k, v in options.items()}
    single = simulate_driveoff(vehicle, profile, **single_options)
    row = batch_driveoffs([vehicle], [profile], **options, **SINGLE_DRIVEOFF_NUMERICS).iloc[0]
    assert row["status"] == single.status and row["error"] == ""
    assert (row["zone_duration_s"] == single.zone_duration
            or np.isnan(row["zone_duration_s"]) and np.isnan(single.zone_duration))
    assert row["slip_time_s"] == single.slip_time and row["energy_J"] == single.energy
    assert row["iterations"] == single.iterations == len(single.iteration_history)
    for column, name in LIMIT_COLUMNS.items():
        assert row[column] == single.limits[name].value
    model = build_model(launch_vehicle(vehicle, profile))
    temperatures = np.array(options.get("temperatures", vehicle.thermal.initial_temperatures), dtype=float)
    zone = options.get("zone_durations", np.nan)
    found = solve_launches(Numerics.of_model(model), Starts(np.array([automated.launch_code(profile)]),
                                                            temperatures[None, :],
                                                            np.array([vehicle.driver.initial_slip_time]),
                                                            np.array([zone])),
                           options.get("reading", "fixed_point"))
    np.testing.assert_array_equal(found.summary[0], single.simulation.summary)
    if case == "backs off":
        assert found.hold[0] < model.launch.hold and single.status == "adhesion_limited"


@pytest.fixture(scope="module")
def sample():
    """Both trucks, laden mass -10 % to +10 %, three profiles, a cold and a 300 °C plate."""
    vehicles, profiles, temperatures = [], [], []
    for path in (REFERENCE, MEDIUM):
        base = _load(path)
        for scale in (0.9, 1.0, 1.1):
            v = with_parameters(base, {"vehicle.mass": base.body.mass * scale})
            for p in (1, 2, 3):
                for plate in (None, 573.15):
                    t = v.thermal.initial_temperatures
                    vehicles.append(v)
                    profiles.append(p)
                    temperatures.append(t if plate is None else [plate, *t[1:]])
    return vehicles, profiles, np.array(temperatures)


def test_batch_matches_simulate_driveoff_within_a_tenth_of_a_percent(sample):
    """The default batch (4 ms step, long lock-up check steps, seeded by a coarse presolve) against the
    single drive-off, both trucks, cold and hot plate: the same status, slip time and energy within 0.1 %."""
    vehicles, profiles, temperatures = sample
    table = batch_driveoffs(vehicles, profiles, temperatures=temperatures)
    assert table["sound"].all() and (table["error"] == "").all()
    for (_, row), v, p, t in zip(table.iterrows(), vehicles, profiles, temperatures):
        single = simulate_driveoff(v, p, temperatures=t)
        assert row["status"] == single.status
        assert row["slip_time_s"] == pytest.approx(single.slip_time, rel=AGREEMENT)
        assert row["energy_J"] == pytest.approx(single.energy, rel=AGREEMENT)
        # A peak is sampled at the ends of the steps, so the longer step moves it more than the integrals.
        assert row["peak_traction_over_adhesion"] == pytest.approx(
            single.limits["traction_over_adhesion"].value, rel=PEAK_AGREEMENT)
    # The presolve is what makes the batch cheap: it saves runs on the batch step.
    plain = batch_driveoffs(vehicles, profiles, temperatures=temperatures, presolve=False)
    assert table["iterations"].mean() < 0.6 * plain["iterations"].mean()


def test_long_lock_up_steps_change_nothing_where_the_lock_holds(truck):
    """Once the pedal is fully up the reference truck's lock holds: checking it in long steps gives the
    same numbers as checking every step, and the same lock-up end within one long step."""
    held = batch_driveoffs([truck] * 3, [1, 2, 3], step=DEFAULT_STEP, presolve=False)
    every = batch_driveoffs([truck] * 3, [1, 2, 3], **SINGLE_DRIVEOFF_NUMERICS)
    np.testing.assert_array_equal(held["slip_time_s"], every["slip_time_s"])
    np.testing.assert_array_equal(held["energy_J"], every["energy_J"])
    np.testing.assert_array_equal(held["iterations"], every["iterations"])


def test_imposed_zone_matches_simulate(truck):
    model = build_model(truck)
    zones = [1.5, 2.5, 3.5]
    table = batch_driveoffs([truck] * 3, [2, 1, 3], zone_durations=zones)
    for (_, row), zone, p in zip(table.iterrows(), zones, [2, 1, 3]):
        run = simulate(model, p, zone)
        assert row["status"] == "imposed_zone" and row["iterations"] == 1 and row["zone_duration_s"] == zone
        assert row["slip_time_s"] == pytest.approx(run.slip_time, rel=AGREEMENT)
        assert row["energy_J"] == pytest.approx(run.energy, rel=AGREEMENT)


#: A batch of the reference truck's regimes on one thread and on two, in a process whose numba has two (the
#: suite's workers run on one: tests/conftest.py); prints whether every number agrees to the last bit.
TWO_THREADS = """
import numba, numpy as np
from clutchstudy.base.paths import REFERENCE_VEHICLE, resolve_repo_path
from clutchstudy.simulation.batch import batch_driveoffs
from clutchstudy.study.calibration import with_parameters
from clutchstudy.vehicles.vehicle import load_vehicle
truck = load_vehicle(resolve_repo_path(REFERENCE_VEHICLE))
vehicles = [with_parameters(truck, {"vehicle.mass": truck.body.mass * s, "road.grade": g})
            for s in (0.6, 0.8, 1.0, 1.1) for g in (0.0, 0.05, 0.12)] * 3
profiles = [1 + i % 3 for i in range(len(vehicles))]
assert numba.config.NUMBA_NUM_THREADS == 2
one = batch_driveoffs(vehicles, profiles, threads=1)
two = batch_driveoffs(vehicles, profiles, threads=2)
numbers = one.select_dtypes("number").columns
print(len(one), bool(np.array_equal(one[numbers].to_numpy(), two[numbers].to_numpy(), equal_nan=True)))
"""


def test_results_do_not_depend_on_threads():
    env = {**os.environ, "NUMBA_NUM_THREADS": "2"}
    done = subprocess.run([sys.executable, "-c", TWO_THREADS], env=env, capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr[-2000:]
    assert done.stdout.split() == ["36", "True"]


def test_results_do_not_depend_on_member_order(variants):
    """A member's search starts from its own first guess and presolve, never from its neighbours': the batch
    shuffled gives every member the same numbers to the last bit."""
    vehicles, profiles = variants
    table = batch_driveoffs(vehicles, profiles)
    order = np.random.default_rng(7).permutation(len(vehicles))
    shuffled = batch_driveoffs([vehicles[i] for i in order], [profiles[i] for i in order])
    restored = shuffled.iloc[np.argsort(order)].reset_index(drop=True)
    pd.testing.assert_frame_equal(restored, table)


def test_launch_that_fails_is_reported_and_isolated(truck):
    """A grade no clamp load can climb: the member says it cannot launch, with the single drive-off's
    own message, and its neighbours are untouched."""
    too_steep = with_parameters(truck, {"road.grade": 0.5})
    with pytest.raises(LaunchError) as single:
        simulate_driveoff(too_steep, 1)
    table = batch_driveoffs([truck, too_steep, truck], 1, **SINGLE_DRIVEOFF_NUMERICS)
    assert table.loc[1, "status"] == "cannot_launch" and not table.loc[1, "sound"]
    assert "cannot_launch" in BATCH_STATUSES
    assert table.loc[1, "error"] == str(single.value)
    assert np.isnan(table.loc[1, "slip_time_s"]) and table.loc[1, "limits_exceeded"] == ""
    assert table.loc[0, "error"] == table.loc[2, "error"] == ""
    assert table.loc[0, "slip_time_s"] == table.loc[2, "slip_time_s"]


def test_prebuilt_model_is_used(truck):
    """A what-if model (more torque per clamp force) changes the result; the vehicle alone would not."""
    model = build_model(truck)
    stronger = dataclasses.replace(model, torque_per_unit_force=model.torque_per_unit_force * 1.05)
    table = batch_driveoffs([truck, truck], 2, models=[model, stronger])
    assert table.loc[1, "slip_time_s"] < table.loc[0, "slip_time_s"]


def test_batch_cycles_match_run_cycle(truck):
    # 15 s apart the plate passes the fade temperature: mu and the slip times change.
    th = truck.thermal
    start = [120.0 + 273.15, th.initial_flywheel_temperature, th.initial_housing_temperature]
    single = run_cycle(truck, 1, 6, 15.0, initial_temperatures=start)
    exact = batch_cycles([truck], 1, 6, 15.0, initial_temperatures=start, **SINGLE_DRIVEOFF_NUMERICS)
    np.testing.assert_array_equal(exact.drive_offs["slip_time_s"], single.drive_offs["slip_time_s"])
    np.testing.assert_array_equal(exact.drive_offs["status"], single.drive_offs["status"])
    np.testing.assert_array_equal(exact.drive_offs["plate_temp_C"], single.drive_offs["plate_temp_C"])
    assert exact.summary.iloc[0]["life_h"] * 3600 == single.life_s
    batch = batch_cycles([truck], 1, 6, 15.0, initial_temperatures=start)
    s = batch.summary.iloc[0]
    assert single.drive_offs["plate_temp_C"].iloc[-1] > 150.0
    np.testing.assert_allclose(batch.drive_offs["slip_time_s"], single.drive_offs["slip_time_s"], rtol=AGREEMENT)
    np.testing.assert_allclose(batch.drive_offs["plate_temp_C"], single.drive_offs["plate_temp_C"], rtol=AGREEMENT)
    assert s["final_housing_temp_C"] == pytest.approx(single.drive_offs["housing_temp_C"].iloc[-1], rel=AGREEMENT)
    assert s["life_h"] * 3600 == pytest.approx(single.life_s, rel=AGREEMENT)
    assert s["wear_mm3"] == pytest.approx(single.wear_m3 * 1e9, rel=AGREEMENT)


def test_run_cycle_and_batch_cycles_give_the_same_life_and_wear(truck):
    """One duty-cycle loop: on the single drive-off's numerics the batch's member has run_cycle's life, wear and
    mean friction power to the last bit, under either reading of the profiles, and stops at the same drive-off
    with the same reason."""
    for profile, reading in ((2, "fixed_point"), (3, "common_release")):
        single = run_cycle(truck, profile, 4, 30.0, reading=reading)
        s = batch_cycles([truck], profile, 4, 30.0, reading=reading, **SINGLE_DRIVEOFF_NUMERICS).summary.iloc[0]
        assert s["error"] == ""
        assert s["life_h"] == single.life_s / 3600.0 and s["wear_mm3"] == single.wear_m3 * 1e9
        assert s["wear_percent"] == single.wear_percent
        assert s["mean_specific_friction_power_W_per_cm2"] == single.mean_specific_friction_power / 1e4
    weak = dataclasses.replace(truck, clutch=dataclasses.replace(truck.clutch, fade_rate=0.004))
    stopped = run_cycle(weak, 1, 30, 6.0, allow_incomplete=True)
    batch = batch_cycles([weak], 1, 30, 6.0, **SINGLE_DRIVEOFF_NUMERICS)
    assert batch.summary["error"].iloc[0] == stopped.failure and np.isnan(batch.summary["life_h"].iloc[0])
    completed = batch.drive_offs["slip_time_s"].notna().sum()
    assert completed == len(stopped.drive_offs)
    np.testing.assert_array_equal(batch.drive_offs["slip_time_s"].iloc[:completed], stopped.drive_offs["slip_time_s"])


def test_cycle_longer_than_interval_is_an_error(truck):
    s = batch_cycles([truck], 1, 2, 2.0).summary.iloc[0]
    assert "longer than the 2 s interval" in s["error"] and np.isnan(s["life_h"])


def test_stopped_member_is_not_launched_again(truck):
    """A member whose drive-off outlasts the interval stops there: its later drive-offs run nothing
    (``iterations`` 0) and repeat the drive-off it stopped at, and the member that goes on has the numbers
    it has alone."""
    cycles = batch_cycles([truck, truck], [2, 3], 3, 4.0)  # profile 2's drive-off lasts about 4.9 s
    stopped, going = (cycles.drive_offs[cycles.drive_offs["member"] == i] for i in (0, 1))
    assert "longer than the 4 s interval" in cycles.summary["error"].iloc[0] and cycles.summary["error"].iloc[1] == ""
    assert stopped["iterations"].iloc[0] > 0 and (stopped["iterations"].iloc[1:] == 0).all()
    assert (stopped["status"] == stopped["status"].iloc[0]).all() and stopped["slip_time_s"].iloc[1:].isna().all()
    alone = batch_cycles([truck], 3, 3, 4.0).drive_offs
    assert (going["iterations"] > 0).all()
    for column in ("status", "slip_time_s", "specific_energy_J_per_cm2", "iterations", "plate_temp_C"):
        np.testing.assert_array_equal(going[column], alone[column])


def test_bad_inputs(truck):
    with pytest.raises(ValueError, match="profile"):
        batch_driveoffs([truck], 4)
    with pytest.raises(ValueError, match="entries"):
        batch_driveoffs([truck, truck], [1, 2, 3])
    with pytest.raises(TypeError):
        batch_driveoffs([], 1)
    with pytest.raises(ValueError, match="positive"):
        batch_driveoffs([truck], 1, zone_durations=0.0)


def test_benchmark_reports_its_figures(truck):
    figures = batch_benchmark(n=6, repeats=2, vehicle=truck, sample=2)
    assert {"batch_driveoffs_per_s", "batch_driveoffs_per_s_median", "batch_exact_driveoffs_per_s",
            "batch_one_run_driveoffs_per_s"} <= set(figures)
    assert figures["batch_runs_per_driveoff"] >= 1 and figures["batch_presolve_runs_per_driveoff"] >= 2
    assert 0 <= figures["batch_max_rel_deviation"] < AGREEMENT
