"""Tests of the drive-off, road-test and Table 1 page helpers."""
import dataclasses
import math

import numpy as np
import pytest

from clutchstudy import driveoff_report as dr
from clutchstudy.numerics.model import build_model
from clutchstudy.publishing.book import REFERENCE_VEHICLE, REPO_ROOT
from clutchstudy.publishing.plots import RAD_S_TO_RPM
from clutchstudy.simulation.driveoff import simulate_driveoff
from clutchstudy.study.paperdata import load_table1
from clutchstudy.study.table1 import FIELDS
from clutchstudy.vehicles.vehicle import load_vehicle


@pytest.fixture(scope="module")
def vehicle():
    return load_vehicle(REPO_ROOT / REFERENCE_VEHICLE)


@pytest.fixture(scope="module")
def model(vehicle):
    return build_model(vehicle)


@pytest.fixture(scope="module")
def launch(vehicle, model):
    return simulate_driveoff(vehicle, 1, model=model)


def test_titles_and_figures_follow_the_profiles():
    assert dr.page_title(2) == "Drive-off with increasing pedal speed (profile 2)"
    assert [dr.paper_figure_number(p) for p in (1, 2, 3)] == [12, 13, 14]
    with pytest.raises(ValueError):
        dr.paper_figure_number(4)


def test_paper_driveoff_reads_table1():
    table = load_table1()
    for p in (1, 2, 3):
        values = dr.paper_driveoff(p)
        assert values["slip_time_s"] == table.loc[f"profile {p}", "slip_time_s"]
        assert values["specific_energy_J_per_cm2"] == table.loc[f"profile {p}", "specific_energy_J_per_cm2"]


def test_only_a_calibrated_vehicle_has_calibration_targets(vehicle):
    assert dr.target_status(vehicle, "profile 1", "slip_time_s") == "calibration target"
    assert dr.target_status(vehicle, "profile 2", "slip_time_s") == "prediction"
    assert dr.target_status(vehicle, "profile 1", "plate_temp_100_C") == "prediction"
    uncalibrated = dataclasses.replace(vehicle, calibrated=())
    assert dr.target_status(uncalibrated, "profile 1", "slip_time_s") == "prediction"


def test_status_reason_names_the_fitted_parameters(vehicle):
    assert "by construction" in dr.status_reason(vehicle, 1)
    assert "genuine test" in dr.status_reason(vehicle, 3)
    assert vehicle.calibrated[0] in dr.status_reason(vehicle, 1)
    assert "not calibrated to the paper" in dr.status_reason(dataclasses.replace(vehicle, calibrated=()), 1)


def test_energy_order():
    assert dr.energy_order({"p1": 113.9, "p2": 103.3, "p3": 126.0}) == "p2 < p1 < p3"


def test_iteration_table_ends_within_the_tolerance(launch):
    trace = dr.iteration_table(launch)
    assert len(trace) == launch.iterations
    assert trace["calculated_s"].iloc[-1] == pytest.approx(launch.slip_time)
    assert abs(trace["difference_percent"].iloc[-1]) < 1.0
    assumed, calculated = np.array(launch.iteration_history).T
    np.testing.assert_allclose(trace["difference_percent"], 100 * (calculated - assumed) / calculated)
    assert list(trace.index) == list(range(1, launch.iterations + 1))


def test_events_are_ordered_and_consistent(vehicle, launch):
    df = launch.to_dataframe()
    events = dr.driveoff_events(df)
    assert events["lockup_time_s"] == pytest.approx(launch.slip_time, abs=2e-3)
    assert 0.0 < events["moving_time_s"] < events["lockup_time_s"] < events["end_time_s"]
    assert events["peak_time_s"] < events["lockup_time_s"]
    # The all-speed governor holds the launch speed: the engine never runs above it (no flare).
    assert events["launch_rpm"] == events["peak_rpm"] < dr.governed_speed(vehicle) * RAD_S_TO_RPM
    assert events["dip_rpm"] <= events["lockup_rpm"]
    # Friction power is slip speed times clutch torque; its peak lies inside the slip.
    assert events["peak_power_time_s"] < events["lockup_time_s"]


def test_governed_speed_is_where_wot_torque_vanishes(vehicle):
    speed = dr.governed_speed(vehicle)
    torque = np.interp(speed, vehicle.engine.full_load_speed, vehicle.engine.full_load_torque)
    assert torque == pytest.approx(0.0, abs=1e-9)


def test_shaft_end_speeds_integrate_to_the_twists(vehicle, launch):
    df = launch.to_dataframe()
    speeds = dr.shaft_speeds(df, vehicle)
    t = speeds["time_s"].to_numpy()
    i_t, i_f = vehicle.driveline.gear_ratio, vehicle.driveline.final_drive_ratio
    # The speed gap between a shaft's ends is its rate of twist; the model's twists are reduced to
    # the input shaft (propeller by i_t, drive shafts by i_t i_f).  At a lock-up the engine and input
    # shaft take their common speed within the step (momentum conserved), so the input-shaft speed
    # jumps there and the trapezoid cannot integrate that step: it takes the model's twist instead.
    lock_steps = np.flatnonzero(np.diff(df["locked"].to_numpy().astype(int)) > 0)
    assert lock_steps.size >= 1
    for (a, b), twist, ratio in ((("gearbox_output_rpm", "final_drive_input_rpm"), "propeller_twist_rad", i_t),
                                 (("final_drive_output_rpm", "wheel_rpm"), "drive_shaft_twist_rad", i_t * i_f)):
        gap = (speeds[a] - speeds[b]).to_numpy() / RAD_S_TO_RPM
        physical = (df[twist] - df[twist].iloc[0]).to_numpy() / ratio
        increments = 0.5 * (gap[1:] + gap[:-1]) * np.diff(t)
        increments[lock_steps] = np.diff(physical)[lock_steps]
        integral = np.concatenate([[0.0], np.cumsum(increments)])
        np.testing.assert_allclose(integral, physical, atol=1e-3 * np.abs(physical).max())
    assert speeds["wheel_rpm"].iloc[0] == 0.0
    # at the lasting lock-up (the slip time leaves out the time of a brief first lock that broke loose)
    table = dr.speeds_at(df, vehicle, {"start": 0.0, "lock-up": dr.driveoff_events(df)["lockup_time_s"]})
    assert table.loc["lock-up", "engine_rpm"] == pytest.approx(table.loc["lock-up", "input_shaft_rpm"], rel=1e-3)


def test_zone_search_hits_the_wanted_slip_time(vehicle, model):
    zone = dr.zone_for_slip_time(vehicle, 2, 3.0, model=model)
    result = simulate_driveoff(vehicle, 2, model=model, zone_duration=zone)
    assert result.slip_time == pytest.approx(3.0, abs=0.01)
    with pytest.raises(ValueError):
        dr.zone_for_slip_time(vehicle, 2, 3.0, bracket=(0.5, 1.0), model=model)


def test_comparison_with_the_test():
    frame = dr.compare_with_test({"a": (2.37, 107.0), "b": (1.185, 214.0)}, 2.37, 107.0)
    assert frame.loc["a", "slip time vs test [%]"] == 0.0
    assert frame.loc["b", "slip time vs test [%]"] == pytest.approx(-50.0)
    assert frame.loc["b", "energy vs test [%]"] == pytest.approx(100.0)


def test_paper_error_check_rederives_the_claims():
    check = dr.paper_error_check({"linear model": 24.8, "profile 2": 3.5}, 107.0)
    # Erratum 10: neither reading of the linear model's error gives 24.8 %.
    assert check.loc["linear model", "error vs test [%]"] == pytest.approx(20.06, abs=0.01)
    assert check.loc["linear model", "error vs paper model [%]"] == pytest.approx(25.09, abs=0.01)
    assert check.loc["profile 2", "error vs test [%]"] == pytest.approx(3.46, abs=0.01)


def test_reported_values_keep_every_entry():
    from clutchstudy.study.paperdata import load_section4

    experiment = load_section4()["experiment"]
    frame = dr.reported_values(experiment)
    assert len(frame) == len(experiment)
    assert frame.loc["first slip time", "value"] == f"{experiment['first_slip_time']['value']:g}"
    assert frame.loc["first slip time", "unit"] == "s"


def test_unreproducible_figures_are_the_photographs():
    frame = dr.unreproducible_figures()
    assert list(frame.index) == [18, 20]
    assert set(frame["kind"]) == {"photograph"}


def _table():
    cells = lambda **kw: {k: kw.get(k) for k in FIELDS}  # noqa: E731
    return {"vehicle": "test", "rows": [
        {"name": "profile 1", "model": cells(slip_time_s=2.12, plate_temp_100_C=250.0),
         "paper": cells(slip_time_s=2.10, plate_temp_100_C=230.0, wear_percent=5.1),
         "deviation_percent": cells(slip_time_s=100 * 0.02 / 2.10, plate_temp_100_C=100 * 20 / 230),
         "calibrated": ["slip_time_s"], "note": None},
        {"name": "profile 2", "model": cells(slip_time_s=2.5, plate_temp_100_C=300.0),
         "paper": cells(slip_time_s=2.12),
         "deviation_percent": cells(slip_time_s=100 * 0.38 / 2.12),
         "calibrated": [], "note": None},
    ]}


def test_classify_cells():
    cells = dr.classify_cells(_table())
    verdict = dict(zip(zip(cells["row"], cells["quantity"]), cells["verdict"]))
    assert verdict == {("profile 1", "slip_time_s"): "calibrated",
                       ("profile 1", "plate_temp_100_C"): "prediction within",
                       ("profile 1", "wear_percent"): "not computed",
                       ("profile 2", "slip_time_s"): "prediction misses"}
    assert dr.classify_cells(_table(), calibrated_tolerance=0.5)["verdict"].iloc[0] == "calibration missed"
    assert "profile 2 slip time, first drive-off (+17.9 %)" == dr.describe_cells(cells, "prediction misses")
    assert dr.describe_cells(cells, "calibration missed") == "none"


def test_wide_and_long_tables_round_per_quantity():
    wide = dr.wide_table(_table())
    label = dr.QUANTITY_LABELS["slip_time_s"]
    assert wide.loc["profile 1", label].startswith("2.12 (")
    assert wide.loc["profile 2", dr.QUANTITY_LABELS["wear_percent"]].endswith("(–)")
    long = dr.long_table(_table())
    assert long.loc[("profile 1", dr.QUANTITY_LABELS["plate_temp_100_C"]), "deviation [%]"] == "+8.7"


@pytest.mark.parametrize("text, expected", [
    ("curve /home/someone/repo/data/life/curve.yaml is short", "curve curve.yaml is short"),
    ("see data/life/curve.yaml;", "see curve.yaml;"),
    ("file '/tmp/x/y.yaml'", "file 'y.yaml'"),
    ("~/a/b.txt and ./c/d.csv", "b.txt and d.csv"),
    ("1.203 W/cm^2 is outside 1.957 to 7.896 W/cm^2, 3 km/h", "1.203 W/cm^2 is outside 1.957 to 7.896 W/cm^2, 3 km/h"),
    ("no path here", "no path here"),
])
def test_strip_paths(text, expected):
    assert dr.strip_paths(text) == expected


def test_deviation_percent_handles_missing():
    assert dr.deviation_percent(None, 1.0) is None
    assert dr.deviation_percent(float("nan"), 1.0) is None
    assert math.isclose(dr.deviation_percent(1.1, 1.0), 10.0)
