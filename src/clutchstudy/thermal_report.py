"""Tables for the book's thermal and life pages (Sections 2.2, 3.2, 4.2; Figs. 11, 15-17).

Small, pure helpers that turn the model's objects (vehicle, thermal network,
:class:`~clutchstudy.cycle.CycleResult`, life curve) into the tables and
figure inputs the pages show, so that the notebooks only call the package.
Temperatures are K and powers W/m^2 in the arguments; the returned tables
carry display units in their column names (``_C``, ``_W_per_cm2``, ``_h``,
``_mm3``), like ``CycleResult.drive_offs``.
"""
from __future__ import annotations

import textwrap

import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from . import clutch, life, thermal
from .calibration import load_report, section42_paper
from .cycle import CycleError, run_cycle
from .driveoff import LaunchError
from .model import build_model
from .paperdata import deviation_percent
from .plots import MEASURED_COLOUR, PAPER_COLOUR, _temperature_figure, plot_life_curve
from .thermal import CELSIUS

_W_PER_CM2 = 1e4  # W/m^2 per W/cm^2
_MM3 = 1e-9  # m^3 per mm^3
_HOUR = 3600.0
_BODIES = ("plate", "flywheel", "housing")

#: What a duty-cycle run may raise for a vehicle the model cannot launch or assess:
#: a hot plate that cannot lock (LaunchError), a drive-off longer than its
#: interval (CycleError), a mean power outside the life curve (LifeCurveRangeError).
RUN_ERRORS = (LaunchError, CycleError, life.LifeCurveRangeError)


def attempt(run, *args, **kwargs):
    """Call ``run(*args, **kwargs)``; return ``(result, None)``, or ``(None, reason)`` on a :data:`RUN_ERRORS`.

    Lets a book page skip what depends on a failed run and say why instead
    of crashing.  Other exceptions propagate.
    """
    try:
        return run(*args, **kwargs), None
    except RUN_ERRORS as error:
        return None, f"{type(error).__name__}: {error}"


def attempt_cycle(vehicle, profile, drive_offs, interval, **kwargs):
    """:func:`~clutchstudy.cycle.run_cycle`, keeping the drive-offs completed before a failure.

    A drive-off that cannot launch (a plate too hot for the clutch to lock)
    ends the cycle there (``allow_incomplete``), so that a page can show how
    the failure came about.  A failure of the life assessment after the last
    drive-off gives the full cycle without life (``assess_life=False``).

    Returns
    -------
    cycle : CycleResult or None
        The full cycle, the truncated one, or None if the first drive-off failed.
    reason : str or None
        None if the whole cycle ran, else which drive-off failed and why.
    """
    try:
        cycle = run_cycle(vehicle, profile, drive_offs, interval, allow_incomplete=True, **kwargs)
    except life.LifeCurveRangeError as error:
        cycle = run_cycle(vehicle, profile, drive_offs, interval, **{**kwargs, "assess_life": False})
        return cycle, f"{type(error).__name__} in the life assessment: {error}"
    except RUN_ERRORS as error:
        return None, f"{type(error).__name__} in drive-off 1 of {drive_offs}: {error}"
    if cycle.failure:
        return cycle, f"LaunchError in {cycle.failure}"
    return cycle, None


def unavailable_figure(title, reason) -> Figure:
    """A placeholder figure that says which figure could not be computed and why."""
    fig = Figure(figsize=(8.0, 2.0), layout="constrained")
    ax = fig.subplots()
    ax.set_axis_off()
    text = textwrap.fill(f"{title}: not computed for this vehicle. {reason}", width=90)
    ax.text(0.5, 0.5, text, ha="center", va="center", fontsize=10)
    return fig


def cycle_temperatures_figure(history, paper_plate_C=None, paper_housing_C=None, measured_housing_C=None,
                              title=None) -> Figure:
    """Plate, flywheel and housing temperatures over a duty cycle, with reported end values marked.

    Parameters
    ----------
    history : pandas.DataFrame
        ``CycleResult.history``.
    paper_plate_C, paper_housing_C : float, optional
        The paper's model values at the end of the cycle (Table 1), degC.
    measured_housing_C : float, optional
        The vehicle test's housing temperature at the end, degC.
    """
    marks = []
    if paper_plate_C is not None:
        marks.append((paper_plate_C, f"paper model, plate {paper_plate_C:g} °C", PAPER_COLOUR))
    if paper_housing_C is not None:
        marks.append((paper_housing_C, f"paper model, housing {paper_housing_C:g} °C", "#8e44ad"))
    if measured_housing_C is not None:
        marks.append((measured_housing_C, f"measured, housing {measured_housing_C:g} °C", MEASURED_COLOUR))
    columns = [(f"{b}_temp_C", f"{'pressure plate' if b == 'plate' else b} (model)") for b in _BODIES]
    return _temperature_figure(history, columns, marks, title)


def network_table(vehicle) -> pd.DataFrame:
    """Heat capacities and conductances of the three masses, as the vehicle file gives them.

    Parameters
    ----------
    vehicle : VehicleSpec

    Returns
    -------
    pandas.DataFrame
        Index plate, flywheel, housing; columns ``heat_capacity_kJ_per_K``
        (m C of Eqs. 22-24), ``conductance_W_per_K`` and
        ``conductance_cooling_W_per_K`` (to the housing for plate and
        flywheel, to the ambient air for the housing) and
        ``share_of_friction_power`` (the split f, 1 - f, 0).
    """
    th = vehicle.thermal
    f = th.plate_heat_fraction
    return pd.DataFrame(
        {
            "heat_capacity_kJ_per_K": np.array(thermal.heat_capacities(th)) / 1e3,
            "conductance_W_per_K": [th.plate_conductance, th.flywheel_conductance, th.housing_conductance],
            "conductance_cooling_W_per_K": [th.plate_conductance_cooling, th.flywheel_conductance_cooling,
                                            th.housing_conductance_cooling],
            "share_of_friction_power": [f, 1.0 - f, 0.0],
        },
        index=pd.Index(_BODIES, name="mass"),
    )


def time_constants(A) -> pd.DataFrame:
    """Eigenvalues of the network's state matrix and their time constants.

    The network's A equals -C^-1 L with C the diagonal heat capacities and L a
    symmetric conductance (graph Laplacian plus ambient) matrix, so its
    eigenvalues are real and not positive; each mode decays as exp(lambda t)
    with time constant -1/lambda (infinite for an insulated housing,
    lambda = 0).

    Parameters
    ----------
    A : array_like, shape (3, 3)
        State matrix, 1/s (``build_model(vehicle).thermal_a_cooling``).

    Returns
    -------
    pandas.DataFrame
        One row per mode, fastest first: ``eigenvalue_per_s``,
        ``time_constant_s``, ``time_constant_min`` and the mode shape
        ``plate``, ``flywheel``, ``housing`` (eigenvector scaled to a largest
        component of +1).

    Raises
    ------
    ValueError
        If an eigenvalue has a positive real part or a noticeable imaginary
        part (not a passive heat network).
    """
    eigenvalues, vectors = np.linalg.eig(np.asarray(A, dtype=float))
    scale = np.max(np.abs(eigenvalues)) or 1.0
    if np.any(np.abs(eigenvalues.imag) > 1e-9 * scale) or np.any(eigenvalues.real > 1e-12 * scale):
        raise ValueError(f"not a passive heat network: eigenvalues {eigenvalues}")
    eigenvalues, vectors = eigenvalues.real, vectors.real
    order = np.argsort(eigenvalues)  # most negative (fastest) first
    eigenvalues, vectors = eigenvalues[order], vectors[:, order]
    largest = vectors[np.argmax(np.abs(vectors), axis=0), np.arange(vectors.shape[1])]
    shapes = vectors / largest
    tau = np.full_like(eigenvalues, np.inf)
    decaying = eigenvalues < 0.0
    tau[decaying] = -1.0 / eigenvalues[decaying]
    table = pd.DataFrame({"eigenvalue_per_s": eigenvalues, "time_constant_s": tau,
                          "time_constant_min": tau / 60.0},
                         index=pd.Index(np.arange(1, eigenvalues.size + 1), name="mode"))
    for k, body in enumerate(_BODIES):
        table[body] = shapes[k]
    return table


def cooling_history(vehicle, initial_temperatures, duration, step=10.0) -> pd.DataFrame:
    """The network cooling with no friction power, closed form (Fig. 11's model curve).

    Parameters
    ----------
    vehicle : VehicleSpec
    initial_temperatures : array_like of 3
        Plate, flywheel, housing at the start, K.
    duration : float
        Length of the cooling, s.
    step : float
        Sample spacing, s.

    Returns
    -------
    pandas.DataFrame
        ``time_s``, ``plate_temp_C``, ``flywheel_temp_C``, ``housing_temp_C``
        (the columns of ``CycleResult.history``), from ``clutchstudy.thermal.cooling``
        with the cooling conductances.
    """
    model = build_model(vehicle)
    time = np.arange(0.0, duration + 0.5 * step, step)
    T = thermal.cooling(initial_temperatures, time, model.thermal_a_cooling, model.thermal_b_cooling,
                        vehicle.road.ambient_temperature)
    return pd.DataFrame({"time_s": time, **{f"{b}_temp_C": T[k] - CELSIUS for k, b in enumerate(_BODIES)}})


def heritage_table(cycle, vehicle, every=10) -> pd.DataFrame:
    """Per-drive-off slip time and energy against the plate temperature at its start.

    Shows the paper's "thermal heritage": a plate heated by the earlier
    drive-offs has a lower friction coefficient, so the later slips last
    longer and dissipate more.

    Parameters
    ----------
    cycle : CycleResult
    vehicle : VehicleSpec
        The vehicle the cycle was run for (its friction law).
    every : int
        Keep drive-off 1 and every ``every``-th one.

    Returns
    -------
    pandas.DataFrame
        Index ``drive_off``; columns ``plate_start_C`` (plate temperature when
        the drive-off starts), ``mu_start`` (friction coefficient there),
        ``slip_time_s``, ``specific_energy_J_per_cm2`` and ``energy_ratio``
        (energy relative to drive-off 1).
    """
    d = cycle.drive_offs.set_index("drive_off")
    start_C = cycle.history.groupby("drive_off")["plate_temp_C"].first()
    c = vehicle.clutch
    mu = clutch.friction_coefficient(start_C.to_numpy() + CELSIUS, c.friction_coefficient, c.fade_temperature,
                                     c.fade_rate, c.minimum_friction_coefficient)
    table = pd.DataFrame({"plate_start_C": start_C, "mu_start": mu, "slip_time_s": d["slip_time_s"],
                          "specific_energy_J_per_cm2": d["specific_energy_J_per_cm2"]})
    table["energy_ratio"] = table["specific_energy_J_per_cm2"] / table["specific_energy_J_per_cm2"].iloc[0]
    keep = (table.index == table.index[0]) | (table.index % every == 0)
    return table[keep]


def calibration_targets(vehicle_file, contains="") -> pd.DataFrame | None:
    """The calibration report's targets whose name contains ``contains``, or None without a report.

    Parameters
    ----------
    vehicle_file : path-like
        The vehicle file; its report is ``<stem>.calibration.yaml`` beside it.
    contains : str
        Keep targets whose name contains this text ("" keeps all).

    Returns
    -------
    pandas.DataFrame or None
        Index: target name; columns ``paper``, ``model_at_calibration`` and
        ``residual_percent``.  None if the vehicle has no report.
    """
    try:
        report = load_report(vehicle_file)
    except FileNotFoundError:
        return None
    rows = {name: {"paper": t["paper"], "model_at_calibration": t["model"], "residual_percent": t["residual_percent"]}
            for name, t in report["targets"].items() if contains in name}
    return pd.DataFrame.from_dict(rows, orient="index").rename_axis("target")


def assess_cycle(cycle, curve, extrapolate=False) -> dict:
    """Life and wear of a duty cycle, flagged when its power lies outside the life curve.

    The cycle may have been run with ``assess_life=False``; its mean specific
    friction power (averaged over the duty time) is read off ``curve``.  A
    power outside the curve gets the end power law's life for orientation,
    with ``inside_curve`` False and, unless ``extrapolate``, ``life_h``,
    ``wear_mm3`` and ``wear_percent`` NaN: the model itself gives no life
    there (:class:`clutchstudy.life.LifeCurveRangeError`).

    Parameters
    ----------
    cycle : CycleResult
    curve : LifeCurve
    extrapolate : bool
        The vehicle's ``life.extrapolate``.

    Returns
    -------
    dict
        ``drive_offs``, ``interval_s``, ``duty_time_s``,
        ``mean_power_W_per_cm2`` (over the duty time),
        ``slip_power_W_per_cm2`` (the same energy over the slip time only),
        ``inside_curve``, ``life_h``, ``extrapolated_life_h``, ``wear_mm3``,
        ``wear_percent``, ``allowance_mm3``, ``final_plate_C``,
        ``final_housing_C``.
    """
    power = cycle.mean_specific_friction_power
    guess_h, outside = life.clutch_life(power, curve, extrapolate=True)
    guess_h /= _HOUR
    usable = (not outside) or extrapolate
    life_h = guess_h if usable else float("nan")
    wear = life.wear_volume(cycle.wear_allowance_m3, cycle.duty_time, life_h * _HOUR)
    c = cycle.vehicle.clutch
    area = clutch.friction_area(c.outer_radius, c.inner_radius, c.faces)
    slip_time = cycle.drive_offs["slip_time_s"].sum()
    d = cycle.drive_offs
    return {
        "drive_offs": len(cycle.energies),
        "interval_s": cycle.interval,
        "duty_time_s": cycle.duty_time,
        "mean_power_W_per_cm2": power / _W_PER_CM2,
        "slip_power_W_per_cm2": cycle.energies.sum() / (area * slip_time) / _W_PER_CM2,
        "inside_curve": not outside,
        "life_h": life_h,
        "extrapolated_life_h": guess_h,
        "wear_mm3": float(wear) / _MM3,
        "wear_percent": float(life.wear_percent(wear, cycle.wear_allowance_m3)),
        "allowance_mm3": cycle.wear_allowance_m3 / _MM3,
        "final_plate_C": float(d["plate_temp_C"].iloc[-1]),
        "final_housing_C": float(d["housing_temp_C"].iloc[-1]),
    }


#: Columns of :func:`summary_table`.
SUMMARY_COLUMNS = ("mean_power_W_per_cm2", "slip_power_W_per_cm2", "inside_curve", "life_h", "wear_mm3",
                   "wear_percent", "final_plate_C")


def summary_table(assessed) -> pd.DataFrame:
    """One row per duty cycle from :func:`assess_cycle` results; NaN rows for cycles that could not be run.

    Parameters
    ----------
    assessed : mapping
        Cycle name -> :func:`assess_cycle` dict, or None for a failed run.

    Returns
    -------
    pandas.DataFrame
        Index: cycle name; columns :data:`SUMMARY_COLUMNS` (``inside_curve``
        is True, False or NaN).
    """
    rows = {name: ({c: a[c] for c in SUMMARY_COLUMNS} if a is not None else dict.fromkeys(SUMMARY_COLUMNS, np.nan))
            for name, a in assessed.items()}
    table = pd.DataFrame.from_dict(rows, orient="index", columns=list(SUMMARY_COLUMNS)).rename_axis("cycle")
    numeric = [c for c in SUMMARY_COLUMNS if c != "inside_curve"]
    table[numeric] = table[numeric].astype(float)
    return table


def comparison_table(rows) -> pd.DataFrame:
    """Model against paper, one row per quantity, with the deviation.

    Parameters
    ----------
    rows : iterable of tuple
        ``(quantity, unit, model, paper, role)``; ``role`` says whether the
        paper's value is a calibration target or the model's value a
        prediction.

    Returns
    -------
    pandas.DataFrame
        Index ``quantity``; columns ``unit``, ``model``, ``paper``,
        ``deviation_percent`` (NaN where either is missing) and ``role``.
    """
    frame = pd.DataFrame(list(rows), columns=["quantity", "unit", "model", "paper", "role"]).set_index("quantity")
    frame["deviation_percent"] = deviation_percent(frame["model"].astype(float), frame["paper"].astype(float))
    return frame[["unit", "model", "paper", "deviation_percent", "role"]]


def implied_allowance(table1) -> pd.DataFrame:
    """Wear allowance implied by each Table 1 row: wear / wear share.

    Parameters
    ----------
    table1 : pandas.DataFrame
        ``clutchstudy.paperdata.load_table1()``.

    Returns
    -------
    pandas.DataFrame
        Rows with a wear; columns ``wear_mm3``, ``wear_percent`` and
        ``implied_allowance_mm3``.  The printed percentages have two
        significant digits, so the implied allowances scatter by about
        +-1 % around the geometric one.
    """
    rows = table1.dropna(subset=["wear_100_mm3", "wear_percent"])
    return pd.DataFrame({"wear_mm3": rows["wear_100_mm3"], "wear_percent": rows["wear_percent"],
                         "implied_allowance_mm3": rows["wear_100_mm3"] / (rows["wear_percent"] / 100.0)})


def paper_duty_time_check(allowance_m3) -> pd.DataFrame:
    """The duty time the paper's Section 4.2 life and wear imply, against drive-offs x interval.

    If wear = allowance x duty time / life (the reading of Section 4.2 on
    the life page), the paper's own life and wear give duty time = wear x life / allowance; it matches drive-offs
    x interval (the whole cycle, cooling included), not the time spent
    slipping.

    Parameters
    ----------
    allowance_m3 : float
        Wear allowance, m^3.

    Returns
    -------
    pandas.DataFrame
        Index ``interval_s`` (60, 15); columns ``paper_life_s``,
        ``paper_wear_mm3``, ``implied_duty_time_s``,
        ``drive_offs_times_interval_s`` and ``wear_from_paper_life_mm3``
        (allowance x drive-offs x interval / paper's life).
    """
    rows = {}
    for interval in (60, 15):
        case = section42_paper(interval)
        duty = case["drive_offs"] * interval
        rows[interval] = {
            "paper_life_s": case["life_s"],
            "paper_wear_mm3": case["wear_m3"] / _MM3,
            "implied_duty_time_s": case["wear_m3"] * case["life_s"] / allowance_m3,
            "drive_offs_times_interval_s": float(duty),
            "wear_from_paper_life_mm3": life.wear_volume(allowance_m3, duty, case["life_s"]) / _MM3,
        }
    return pd.DataFrame.from_dict(rows, orient="index").rename_axis("interval_s")


_MODEL_MARKERS = ("o", "^", "v", "D", "P", "X")
#: Distinct from the curve (blue) and from plot_life_curve's paper-point colours (red, purple).
_MODEL_POINT_COLOURS = ("#ff7f0e", "#2ca02c", "#8c564b", "#17becf", "#bcbd22", "#e377c2")


def life_curve_figure(curve, paper_points=(), model_points=()):
    """Fig. 15 counterpart: the life curve, log-log, with reported and modelled duty cycles marked.

    Where a point lies beyond the curve, the end power laws are drawn
    dotted up to it; such model points are drawn hollow.

    Parameters
    ----------
    curve : LifeCurve
    paper_points : iterable of mapping
        As :func:`clutchstudy.plots.plot_life_curve` (``label`` starting with
        "paper", ``life_h``, optional ``power_W_per_cm2``); at most four.
    model_points : iterable of mapping
        ``label``, ``power_W_per_cm2``, ``life_h`` and ``inside_curve``.

    Returns
    -------
    matplotlib.figure.Figure
    """
    paper_points, model_points = list(paper_points), list(model_points)
    fig = plot_life_curve(curve.power / _W_PER_CM2, curve.life / _HOUR, paper_points)
    ax = fig.axes[0]
    curve_colour = ax.lines[0].get_color()
    for point, marker, colour in zip(model_points, _MODEL_MARKERS, _MODEL_POINT_COLOURS):
        face = colour if point["inside_curve"] else "none"
        ax.plot([point["power_W_per_cm2"]], [point["life_h"]], marker=marker, ms=8, ls="none", color=colour,
                markerfacecolor=face, markeredgewidth=1.5, label=point["label"])
    powers = [p["power_W_per_cm2"] for p in paper_points + model_points if p.get("power_W_per_cm2") is not None]
    low, high = curve.power[0] / _W_PER_CM2, curve.power[-1] / _W_PER_CM2
    beyond = []
    if powers and min(powers) < low:
        beyond.append((min(powers) / 1.2, low))
    if powers and max(powers) > high:
        beyond.append((high, max(powers) * 1.2))
    for k, (start, end) in enumerate(beyond):
        x = np.geomspace(start, end, 20)
        y, _ = life.clutch_life(x * _W_PER_CM2, curve, extrapolate=True)
        ax.loglog(x, y / _HOUR, color=curve_colour, ls=":", lw=1.5,
                  label="end power law extended (outside the curve)" if k == 0 else None)
    ax.legend(fontsize=9)
    return fig


def trend_words(values, unit: str, digits: int = 1) -> str:
    """What a series does, in words computed from it: "rises steadily from 80.0 to 142.3 °C".

    "steadily" when no step goes against the overall direction, "overall"
    otherwise (it dips on the way); "stays at" when first and last agree to
    ``digits`` decimals.  Used for sentences that state a trend, so that the
    words cannot contradict the numbers.
    """
    values = np.asarray(values, dtype=float)
    values = values[np.isfinite(values)]
    if values.size < 2:
        return "cannot be followed (no completed launches)"
    first, last = round(float(values[0]), digits), round(float(values[-1]), digits)
    if first == last:
        return f"stays at {first:.{digits}f} {unit}"
    steps = np.diff(values)
    rising = last > first
    against = steps < 0 if rising else steps > 0
    manner = "steadily" if not against.any() else "overall, with dips on the way," if rising else \
        "overall, with rises on the way,"
    return f"{'rises' if rising else 'falls'} {manner} from {first:.{digits}f} to {last:.{digits}f} {unit}"
