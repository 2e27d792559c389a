"""Batch drive-offs and duty cycles reproduce the single-member model (issue 7)."""
import dataclasses

import numpy as np
import pytest

from clutchstudy.batch import batch_benchmark, batch_cycles, batch_driveoffs
from clutchstudy.calibration import with_parameters
from clutchstudy.cycle import run_cycle
from clutchstudy.driveoff import LaunchError, simulate, simulate_driveoff
from clutchstudy.integrator import COL
from clutchstudy.model import DEFAULT_STEP, build_model
from clutchstudy.vehicle import load_vehicle

REFERENCE = "data/vehicles/reference-truck.yaml"
AGREEMENT = 1e-3  # the 0.1 %


@pytest.fixture(scope="module")
def truck():
    from clutchstudy.book import resolve_repo_path
    return load_vehicle(resolve_repo_path(REFERENCE))


@pytest.fixture(scope="module")
def variants(truck):
    """Vehicles x profiles: the three profiles of the truck and two changed trucks."""
    lighter_grade = with_parameters(truck, {"road.grade": 0.10})
    heavier = with_parameters(truck, {"vehicle.mass": truck.body.mass * 1.1})
    return [truck, truck, truck, lighter_grade, heavier], [1, 2, 3, 3, 2]


def test_exact_mode_repeats_simulate_driveoff_bit_for_bit(variants):
    """On the single drive-off's step, checking every step, without presolve: the same numbers."""
    vehicles, profiles = variants
    table = batch_driveoffs(vehicles, profiles, step=DEFAULT_STEP, hold_step=None, presolve=False)
    for (_, row), v, p in zip(table.iterrows(), vehicles, profiles):
        single = simulate_driveoff(v, p)
        assert row["error"] == "" and row["converged"] and single.converged
        assert row["slip_time_s"] == single.slip_time
        assert row["energy_J"] == single.energy
        assert row["iterations"] == single.iterations and row["presolve_iterations"] == 0


@pytest.fixture(scope="module")
def sweep():
    """Both trucks, laden mass -10 % to +10 %, three profiles, a cold and a 300 °C plate."""
    vehicles, profiles, temperatures = [], [], []
    for path in (REFERENCE, "data/vehicles/medium-truck.yaml"):
        from clutchstudy.book import resolve_repo_path
        base = load_vehicle(resolve_repo_path(path))
        for scale in (0.9, 1.0, 1.1):
            v = with_parameters(base, {"vehicle.mass": base.body.mass * scale})
            for p in (1, 2, 3):
                for plate in (None, 573.15):
                    t = v.thermal.initial_temperatures
                    vehicles.append(v)
                    profiles.append(p)
                    temperatures.append(t if plate is None else [plate, *t[1:]])
    return vehicles, profiles, np.array(temperatures)


def test_batch_matches_simulate_driveoff_within_a_tenth_of_a_percent(sweep):
    """The default batch (4 ms step, long lock-up check steps, coarse presolve) against the single drive-off."""
    vehicles, profiles, temperatures = sweep
    table = batch_driveoffs(vehicles, profiles, temperatures=temperatures)
    assert (table["error"] == "").all() and table["converged"].all()
    for (_, row), v, p, t in zip(table.iterrows(), vehicles, profiles, temperatures):
        single = simulate_driveoff(v, p, temperatures=t)
        assert row["slip_time_s"] == pytest.approx(single.slip_time, rel=AGREEMENT)
        assert row["energy_J"] == pytest.approx(single.energy, rel=AGREEMENT)
    # The presolve is what makes the batch cheap: it saves runs on the batch step.
    plain = batch_driveoffs(vehicles, profiles, temperatures=temperatures, presolve=False)
    assert table["iterations"].mean() < 0.6 * plain["iterations"].mean()


def test_long_lock_up_steps_only_matter_where_a_lock_breaks(truck):
    """Where the first lock holds, checking it in long steps changes nothing; where a quick release
    (a 0.3 s zone) lets it break, the break is still found, the slip time within 0.1 %."""
    held = batch_driveoffs([truck] * 3, [1, 2, 3], step=DEFAULT_STEP, presolve=False)
    every = batch_driveoffs([truck] * 3, [1, 2, 3], step=DEFAULT_STEP, presolve=False, hold_step=None)
    np.testing.assert_array_equal(held["slip_time_s"], every["slip_time_s"])
    np.testing.assert_array_equal(held["energy_J"], every["energy_J"])
    model = build_model(truck)
    quick = batch_driveoffs([truck] * 3, [1, 2, 3], zone_durations=0.3, step=DEFAULT_STEP)
    for (_, row), p in zip(quick.iterrows(), [1, 2, 3]):
        run = simulate(model, p, 0.3)
        assert np.count_nonzero(np.diff(run.history[:, COL["locked"]]) > 0) == 2  # locked, broke, locked again
        assert row["slip_time_s"] == pytest.approx(run.slip_time, rel=AGREEMENT)
        assert row["slip_time_s"] > 2 * 0.3


def test_fixed_zone_matches_simulate(truck):
    model = build_model(truck)
    zones = [1.5, 2.5, 3.5]
    table = batch_driveoffs([truck] * 3, [2, 1, 3], zone_durations=zones)
    for (_, row), zone, p in zip(table.iterrows(), zones, [2, 1, 3]):
        run = simulate(model, p, zone)
        assert row["method"] == "imposed zone" and row["iterations"] == 1
        assert row["slip_time_s"] == pytest.approx(run.slip_time, rel=AGREEMENT)
        assert row["energy_J"] == pytest.approx(run.energy, rel=AGREEMENT)


def test_results_do_not_depend_on_threads(variants):
    vehicles, profiles = variants
    one = batch_driveoffs(vehicles, profiles, threads=1)
    two = batch_driveoffs(vehicles, profiles, threads=2)
    np.testing.assert_array_equal(one["slip_time_s"], two["slip_time_s"])
    np.testing.assert_array_equal(one["energy_J"], two["energy_J"])


def test_failed_launch_is_reported_and_isolated(truck):
    too_steep = with_parameters(truck, {"road.grade": 0.6})
    with pytest.raises(LaunchError) as single:
        simulate_driveoff(too_steep, 1)
    table = batch_driveoffs([truck, too_steep, truck], 1)
    assert table.loc[1, "method"] == "failed"
    assert table.loc[1, "error"] == str(single.value)
    assert np.isnan(table.loc[1, "slip_time_s"])
    assert table.loc[0, "error"] == table.loc[2, "error"] == ""
    assert table.loc[0, "slip_time_s"] == table.loc[2, "slip_time_s"]


def test_prebuilt_model_is_used(truck):
    """A what-if model (more torque per clamp force) changes the result; the vehicle alone would not."""
    model = build_model(truck)
    stronger = dataclasses.replace(model, torque_per_unit_force=model.torque_per_unit_force * 1.05)
    table = batch_driveoffs([truck, truck], 1, models=[model, stronger])
    assert table.loc[1, "slip_time_s"] < table.loc[0, "slip_time_s"]


def test_batch_cycles_match_run_cycle(truck):
    # 15 s apart the plate passes the fade temperature: mu and the slip times change.
    th = truck.thermal
    start = [120.0 + 273.15, th.initial_flywheel_temperature, th.initial_housing_temperature]
    single = run_cycle(truck, 1, 6, 15.0, initial_temperatures=start)
    batch = batch_cycles([truck], 1, 6, 15.0, initial_temperatures=start)
    s = batch.summary.iloc[0]
    assert single.drive_offs["plate_temp_C"].iloc[-1] > 150.0
    np.testing.assert_allclose(batch.drive_offs["slip_time_s"], single.drive_offs["slip_time_s"], rtol=AGREEMENT)
    np.testing.assert_allclose(batch.drive_offs["plate_temp_C"], single.drive_offs["plate_temp_C"], rtol=AGREEMENT)
    assert s["final_housing_temp_C"] == pytest.approx(single.drive_offs["housing_temp_C"].iloc[-1], rel=AGREEMENT)
    assert s["life_h"] * 3600 == pytest.approx(single.life_s, rel=AGREEMENT)
    assert s["wear_mm3"] == pytest.approx(single.wear_m3 * 1e9, rel=AGREEMENT)


def test_cycle_longer_than_interval_is_an_error(truck):
    s = batch_cycles([truck], 1, 2, 3.0).summary.iloc[0]
    assert "longer than the 3 s interval" in s["error"] and np.isnan(s["life_h"])


def test_bad_inputs(truck):
    with pytest.raises(ValueError, match="profile"):
        batch_driveoffs([truck], 4)
    with pytest.raises(ValueError, match="entries"):
        batch_driveoffs([truck, truck], [1, 2, 3])
    with pytest.raises(TypeError):
        batch_driveoffs([], 1)


def test_benchmark_reports_its_figures(truck):
    figures = batch_benchmark(n=6, repeats=1, vehicle=truck, sample=2)
    assert figures["batch_driveoffs_per_s"] > 0 and figures["batch_exact_driveoffs_per_s"] > 0
    assert figures["batch_runs_per_driveoff"] >= 2 and figures["batch_presolve_runs_per_driveoff"] >= 2
    assert 0 <= figures["batch_max_rel_deviation"] < AGREEMENT


def test_paper_solver_matches_paper_iteration(truck):
    from clutchstudy.driveoff import paper_iteration
    model = build_model(truck)
    table = batch_driveoffs([truck] * 2, [1, 3], solver="paper")
    for (_, row), p in zip(table.iterrows(), [1, 3]):
        run, iterations, converged, _ = paper_iteration(model, p)
        assert row["slip_time_s"] == pytest.approx(run.slip_time, rel=AGREEMENT)
        assert row["iterations"] == iterations and row["converged"] == converged
