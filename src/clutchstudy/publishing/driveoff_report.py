"""Tables, searches and figures for the book's drive-off, road-test and Table 1 pages.

Everything here reads model results (:class:`~clutchstudy.simulation.driveoff.DriveOffResult`,
the dict of :func:`clutchstudy.study.table1.compute_table1`) and the paper's numbers
(:mod:`clutchstudy.study.paperdata`) and arranges them for reading: no physics.
One function runs the drive-off model: :func:`zone_for_slip_time`, a search
with an imposed modulation-zone duration.  A drive-off page runs its launches
itself and hands them to :class:`DriveoffPage`.
"""
from __future__ import annotations

import os
import re
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd
from matplotlib.figure import Figure
from scipy.optimize import brentq

from ..base.display import signed_deviation
from ..base.parameters import VehicleSpec
from ..numerics.integrator import OUT
from ..numerics.limits import limits_table
from ..physics import pedal
from ..simulation.driveoff import COMMON_RELEASE_PROFILE, DriveOffResult, simulate_driveoff
from ..study.paperdata import deviation_percent, load_figures, load_table1
from ..study.table1 import FIELDS, ROWS, to_frame
from .plots import MEASURED_COLOUR, MODEL_COLOURS, RAD_S_TO_RPM, plot_driveoff
from .report import QuestionDoesNotApply, calibrated_to_paper, driveoff_statuses, with_article

#: Readable names of Table 1's columns, with the paper's units.
QUANTITY_LABELS = {
    "slip_time_s": "slip time, first drive-off [s]",
    "specific_energy_J_per_cm2": "specific energy, first drive-off [J/cm²]",
    "plate_temp_100_C": "pressure plate after 100 drive-offs [°C]",
    "housing_temp_100_C": "housing after 100 drive-offs [°C]",
    "wear_100_mm3": "wear volume after 100 drive-offs [mm³]",
    "wear_percent": "wear after 100 drive-offs, share of allowance [%]",
}
#: Decimals the book shows for each Table 1 quantity (about the paper's own precision).
QUANTITY_DECIMALS = {
    "slip_time_s": 2,
    "specific_energy_J_per_cm2": 1,
    "plate_temp_100_C": 1,
    "housing_temp_100_C": 1,
    "wear_100_mm3": 0,
    "wear_percent": 1,
}


# --- the drive-off page ----------------------------------------------------------------------

def role_admonition(vehicle: VehicleSpec, profile: int) -> str:
    """The drive-off page's admonition: whether its slip time and energy are calibration targets or predictions
    (a vehicle calibrated to the paper), or what the paper's numbers beside them are (any other vehicle)."""
    status = target_status(vehicle, f"profile {profile}", "slip_time_s")
    if calibrated_to_paper(vehicle):
        return f"""```{{admonition}} Calibration target or prediction?
The model's slip time and specific energy on this page are **{status}s**: {status_reason(vehicle, profile)}.
```"""
    return f"""```{{admonition}} The paper's numbers on this page
The paper's slip time and specific energy marked on this page are those of the paper's truck (its Table 1),
shown for context: {status_reason(vehicle, profile)}.
```"""


def driveoff_figure_block(profile: int, area_cm2: float) -> str:
    """The MyST figure of a drive-off page's launch (glued under ``driveoff-p<profile>-fig``), its data and the
    sentence that leads into the panel-by-panel reading."""
    return f"""
```{{glue:figure}} driveoff-p{profile}-fig
:name: fig-driveoff-p{profile}

Counterpart of the paper's Fig. {paper_figure_number(profile)}(a)-(d), computed for profile {profile}
({pedal.PROFILES[profile]}): (a) speeds of the flywheel and the gearbox input shaft,
(b) torque transmitted by the clutch, with the engine's wide-open-throttle torque,
(c) friction power, (d) energy dissipated in the clutch, in kJ and (right axis)
per unit friction area over both faces ({area_cm2:.0f} cm², Eq. 35). Dashed red:
the paper's slip time; dash-dotted red: the paper's specific energy.
```

```{{glue:md}} driveoff-p{profile}-fig-data
:format: myst
```

The launch in {{numref}}`fig-driveoff-p{profile}`, read panel by panel:
"""


def shafts_figure_block(profile: int) -> str:
    """The MyST figure of a drive-off page's shaft speeds (glued under ``driveoff-p<profile>-shafts``)."""
    return f"""
```{{glue:figure}} driveoff-p{profile}-shafts
:name: fig-driveoff-p{profile}-shafts

The rest of the driveline in the launch of {{numref}}`fig-driveoff-p{profile}` (model result,
no counterpart in the paper): speeds at the two ends of (a) the propeller shaft and (b) the
drive shafts, the gearbox side reduced by the gear ratio and the final-drive side by the
final-drive ratio, so that equal curves mean a shaft that is not twisting.
```

```{{glue:md}} driveoff-p{profile}-shafts-data
:format: myst
```
"""


def rounded_deviation(model: float, reference: float) -> float:
    """:func:`~clutchstudy.study.paperdata.deviation_percent` rounded as the page prints it, to one decimal; a deviation
    that rounds to zero is +0.0, never -0.0."""
    return round(deviation_percent(model, reference), 1) + 0.0


#: Landmarks of :func:`driveoff_events` that the drive-off page quotes.
QUOTED_EVENTS = ("launch_rpm", "peak_rpm", "peak_time_s", "moving_time_s", "lockup_time_s", "lockup_rpm",
                 "dip_rpm", "dip_time_s", "peak_torque_Nm", "peak_power_kW", "peak_power_time_s")


#: The row of a drive-off page's first table that names the status of the profile's launch at its own fixed
#: point (the paper's rule as printed), where the page's launch is the common release.
PRINTED_RULE_STATUS = "status under the printed rule"


@dataclass
class DriveoffPage:
    """What a drive-off page shows: one profile's launch and all profiles' first drive-offs against Table 1."""

    vehicle: VehicleSpec
    vehicle_file: str | os.PathLike  #: the vehicle file, as the page names it
    profile: int
    fixed: dict  #: profile -> DriveOffResult at its own driver's zone (the printed rule)
    common: dict  #: profile -> DriveOffResult under the common release (Table 1's reading)

    @property
    def result(self) -> DriveOffResult:
        """This page's profile under the book's reading (the common release)."""
        return self.common[self.profile]

    @property
    def frame(self) -> pd.DataFrame:
        return self.result.to_dataframe()

    @property
    def paper(self) -> dict:
        return paper_driveoff(self.profile)

    @property
    def area_cm2(self) -> float:
        return self.result.friction_area * 1e4

    def values(self) -> dict:
        """Every value the page's text glues, by glue name."""
        from IPython.display import Markdown

        vehicle, profile, result, paper = self.vehicle, self.profile, self.result, self.paper
        events = driveoff_events(self.frame)
        profiles = sorted(pedal.PROFILES)
        table1 = load_table1()
        paper_slips = table1.loc[[f"profile {p}" for p in profiles], "slip_time_s"]
        paper_order = energy_order({f"profile {p}": table1.loc[f"profile {p}", "specific_energy_J_per_cm2"]
                                    for p in profiles})
        common_order = energy_order({f"profile {p}": self.common[p].specific_energy for p in profiles})
        values = {
            "driveoff-title": page_title(profile),
            "driveoff-profile": profile,
            "driveoff-profile-name": pedal.PROFILES[profile],
            "driveoff-paper-figure": paper_figure_number(profile),
            "driveoff-vehicle-file": Path(self.vehicle_file).name,
            "driveoff-vehicle-name": vehicle.name,
            "driveoff-mass-t": vehicle.body.mass / 1000,
            "driveoff-grade": with_article(f"{vehicle.road.grade * 100:.4g}"),
            "driveoff-role": Markdown(role_admonition(vehicle, profile)),
            "driveoff-status": target_status(vehicle, f"profile {profile}", "slip_time_s") + "s",
            "driveoff-status-reason": status_reason(vehicle, profile),
            "driveoff-regime": regime_claim(result),
            "driveoff-figure-block": Markdown(driveoff_figure_block(profile, self.area_cm2)),
            "driveoff-shafts-block": Markdown(shafts_figure_block(profile)),
            **{f"driveoff-{key.replace('_', '-')}": events[key] for key in QUOTED_EVENTS},
            "driveoff-hold-time": events["end_time_s"] - events["lockup_time_s"],
            "driveoff-governed-rpm": governed_speed(vehicle) * RAD_S_TO_RPM,
            "driveoff-slip-time": result.slip_time,
            "driveoff-energy-kJ": result.energy / 1e3,
            "driveoff-specific-energy": result.specific_energy / 1e4,
            "driveoff-area": self.area_cm2,
            "driveoff-paper-slip-time": paper["slip_time_s"],
            "driveoff-paper-specific-energy": paper["specific_energy_J_per_cm2"],
            "driveoff-slip-deviation": rounded_deviation(result.slip_time, paper["slip_time_s"]),
            "driveoff-energy-deviation": rounded_deviation(result.specific_energy / 1e4,
                                                           paper["specific_energy_J_per_cm2"]),
            "driveoff-paper-slip-min": float(paper_slips.min()),
            "driveoff-paper-slip-max": float(paper_slips.max()),
            "driveoff-zone": self.fixed[1].zone_duration,
        }
        for p in profiles:
            values[f"driveoff-fixed-slip-{p}"] = self.fixed[p].slip_time
            values[f"driveoff-fixed-energy-{p}"] = self.fixed[p].specific_energy / 1e4
            values[f"driveoff-imposed-slip-{p}"] = self.common[p].slip_time
            values[f"driveoff-imposed-energy-{p}"] = self.common[p].specific_energy / 1e4
        claims = [capitalised(regime_claim(self.fixed[p])) for p in profiles]
        values.update({
            "driveoff-paper-order": paper_order,
            "driveoff-imposed-order": common_order,
            "driveoff-regimes": Markdown("\n".join(f"- {claim}." for claim in claims)),
            "driveoff-regime-consequence": regime_consequence([self.fixed[p] for p in profiles]),
            "driveoff-order-verdict": "the same as" if common_order == paper_order else "still not",
        })
        return values

    def statuses(self) -> list:
        return driveoff_statuses(self.result, f"profile {self.profile} drive-off")

    def scalars_table(self) -> pd.DataFrame:
        """The launch's headline numbers; under the common release also the status the printed rule gives the
        profile (its own fixed point), which the page's list of what set each zone speaks of."""
        table = scalars_table(self.result, self.paper)
        if self.result.status == "common_release":
            printed = self.fixed[self.profile].status.replace("_", " ")
            table.loc[PRINTED_RULE_STATUS] = ["-", printed, ""]
        return table

    def iteration_table(self) -> pd.DataFrame:
        """The zone search of this page's launch; under the common release, profile 1's, whose zone it uses."""
        shared = self.result.status == "common_release"
        searched = self.fixed[COMMON_RELEASE_PROFILE] if shared else self.result
        return iteration_table(searched).round(3)

    def limits_table(self) -> pd.DataFrame:
        return limits_table(self.result.limits)

    def figure(self) -> Figure:
        """The launch in four panels; the reference truck's shows the paper's lines however far off, another
        truck's follows its own curves."""
        return plot_driveoff(self.frame, paper=self.paper, friction_area_cm2=self.area_cm2,
                             paper_in_view=calibrated_to_paper(self.vehicle),
                             title=f"{page_title(self.profile)}: model result")

    def shafts_figure(self) -> Figure:
        moving_time = driveoff_events(self.frame)["moving_time_s"]
        return plot_shaft_speeds(self.frame, self.vehicle, self.result.slip_time, moving_time)

    def speeds_table(self) -> pd.DataFrame:
        """The state speeds at the launch's main instants."""
        events = driveoff_events(self.frame)
        instants = {"start": 0.0, "engine peak": events["peak_time_s"],
                    "vehicle starts moving": events["moving_time_s"], "lock-up": events["lockup_time_s"],
                    "lowest speed after lock-up": events["dip_time_s"], "end of lock-up hold": events["end_time_s"]}
        return speeds_at(self.frame, self.vehicle, instants).round(2)

    def comparison_table(self) -> pd.DataFrame:
        return compare_profiles(self.fixed, self.common).round(2)


# --- one drive-off ---------------------------------------------------------------------------

def page_title(profile: int) -> str:
    """Title of the drive-off page of a pedal profile, e.g. "Drive-off with constant pedal speed (profile 1)"."""
    return f"Drive-off with {pedal.PROFILES[profile]} (profile {profile})"


def paper_figure_number(profile: int) -> int:
    """The paper's figure (12, 13 or 14) that shows the drive-off of ``profile``."""
    tag = f"(profile {profile})"
    for figure in load_figures():
        if tag in figure["title"]:
            return int(figure["number"])
    raise ValueError(f"no figure of the paper shows profile {profile!r}")


def paper_driveoff(profile: int) -> dict:
    """The paper's first-drive-off slip time (s) and specific energy (J/cm²) for ``profile`` (Table 1)."""
    row = load_table1().loc[f"profile {profile}"]
    return {"slip_time_s": float(row["slip_time_s"]),
            "specific_energy_J_per_cm2": float(row["specific_energy_J_per_cm2"])}


def target_status(vehicle: VehicleSpec, row: str, quantity: str) -> str:
    """"calibration target" or "prediction" for one Table 1 cell of ``vehicle``.

    A cell is a calibration target only if ``vehicle`` is calibrated to the
    paper (:func:`clutchstudy.publishing.report.calibrated_to_paper`: fitted values and
    their report beside the file) and the cell is one the calibration fits
    (:data:`clutchstudy.study.table1.ROWS`); for any other vehicle every model value
    is a prediction.
    """
    return "calibration target" if calibrated_to_paper(vehicle) and quantity in ROWS[row][1] else "prediction"


def status_reason(vehicle: VehicleSpec, profile: int) -> str:
    """Why a profile's first-drive-off slip time and energy are calibration targets or predictions (one sentence)."""
    if not calibrated_to_paper(vehicle):
        return ("this vehicle is not calibrated to the paper, so every model number on this page is a prediction "
                "and the paper's numbers are those of the paper's truck")
    fitted = ", ".join(vehicle.calibrated)
    if target_status(vehicle, f"profile {profile}", "slip_time_s") == "calibration target":
        return (f"the calibration fitted {fitted} so that the linear model and this launch reproduce the paper's "
                "values, so agreement here holds by construction and tests nothing")
    return (f"nothing was fitted to them: the calibration ({fitted}) used the linear model, profile 1 and the "
            "10-drive-off thermal cases only, so the gap to the paper is a genuine test of the model")


#: A drive-off's regime (its ``status``) as the book names it in a claim "profile N (regime)".
REGIME_WORDS = {
    "fixed_point": "a fixed point",
    "release_limited": "release-limited",
    "lock_boundary": "at the lock boundary",
    "imposed_zone": "an imposed zone",
    "common_release": "the common release",
    "no_fixed_point": "no fixed point",
    "not_converged": "not converged",
    "no_lock": "no lock within the drive-off",
    "acceleration_limited": "a fixed point held at the launch acceleration",
    "adhesion_limited": "a fixed point held at the adhesion",
    "engine_limited": "a fixed point held at the engine's torque",
    "jerk_limited": "locked while the automated clutch's torque rose at the jerk limit",
    "ramp_limited": "locked during the automated clutch's shortest torque ramp (an override)",
    "standstill_lock": "a lock with the truck standing",
    "wheel_spin": "wheel spin",
    "shaft_overload": "shaft overload",
    "engine_below_idle": "the engine below idle",
}

#: What the driver's hold of each hold status is, as a page names it.
HOLD_WORDS = {
    "acceleration_limited": "the torque of the largest launch acceleration the driver accepts "
                            "(driver.launch_acceleration)",
    "adhesion_limited": "the torque the driven axles' adhesion transmits",
    "engine_limited": "the most the engine sustains above its idle speed",
}


def regime_claim(result) -> str:
    """What set a drive-off's modulation zone, as one clause that starts "profile N (regime)".

    The regime is the result's own ``status`` in :data:`REGIME_WORDS`, so a
    page can never call a release-limited launch a fixed point; a
    release-limited clause names the driver's shortest release and where
    the vehicle file says it comes from.
    """
    head = f"profile {result.profile} ({REGIME_WORDS[result.status]})"
    if result.status == "fixed_point":
        return f"{head}: its zone lasts as long as the slip it produces, {result.slip_time:.2f} s"
    if result.status in HOLD_WORDS:
        held = result.simulation.summary[OUT["hold_time_s"]]
        return (f"{head}: its zone lasts as long as the slip it produces, {result.slip_time:.2f} s, and for "
                f"{held:.2f} s of it the driver held the slipping clutch at {HOLD_WORDS[result.status]}")
    if result.status == "release_limited":
        from .report import source_entry

        source = (source_entry(result.vehicle.sources, "driver.minimum_release_time") or {}).get("status")
        origin = f"a value the vehicle file marks as {source}" if source else "a value the vehicle file gives"
        return (f"{head}: the clutch locks after {result.slip_time:.2f} s, within the driver's shortest release, "
                f"so the zone is that release, {result.zone_duration:.2f} s (driver.minimum_release_time, "
                f"{origin})")
    if result.status == "common_release":
        return (f"{head}: released over profile 1's zone of {result.zone_duration:.2f} s, it slips "
                f"{result.slip_time:.2f} s")
    return f"{head}: zone {result.zone_duration:.2f} s, slip {result.slip_time:.2f} s"


def capitalised(text: str) -> str:
    """``text`` with its first letter upper-case, to open a sentence or a list item."""
    return text[:1].upper() + text[1:]


def regime_consequence(results) -> str:
    """What the profiles' regimes mean for their slip times against the paper's (one or two sentences)."""
    limited = [r.profile for r in results if r.status == "release_limited"]
    fixed = [r.profile for r in results if r.status == "fixed_point" or r.status in HOLD_WORDS]
    common = [r.profile for r in results if r.status == "common_release"]
    held = [r for r in results if r.status in HOLD_WORDS
            or (r.status == "common_release" and r.simulation.summary[OUT["hold_time_s"]] > 0.0)]
    sentences = []
    if fixed:
        names = " and ".join(f"profile {p}" for p in fixed)
        sentences.append(f"For {names} the slip time is the fixed point of the paper's Eq. 4, set by the profile's "
                         "shape: a slow-start pedal needs a longer zone to synchronise, a fast-start pedal a "
                         "shorter one, so nearly equal slip times for all three could only come from profiles that "
                         "differ slightly")
    if common:
        names = " and ".join(f"profile {p}" for p in common)
        sentences.append(f"For {names} the release lasts as long as profile 1's (the common release), so the slip "
                         "time differs from profile 1's only through the release's shape within that time: a "
                         "slow-start pedal locks later, a fast-start pedal sooner")
    if held:
        shares = ", ".join(f"{100 * r.simulation.summary[OUT['hold_time_s']] / r.slip_time:.0f} % of profile "
                           f"{r.profile}'s" for r in held)
        sentences.append(f"The driver's torque hold carried {shares} slip: where it holds, the clutch torque is the "
                         "hold's, whatever the pedal's schedule")
    if limited:
        names = " and ".join(f"profile {p}" for p in limited)
        zones = "The zone of" if len(limited) == 1 else "The zones of"
        verb = "is" if len(limited) == 1 else "are"
        sentences.append(f"{zones} {names} {verb} set by the driver's shortest release instead, an input of the "
                         "vehicle file rather than of the paper, so a gap to the paper's slip time there says more "
                         "about that value than about the model")
    return ". ".join(sentences) + "." if sentences else ""


def fade_claim(start_C: float, final_C: float, cold_slip: float, hot_slip: float) -> str:
    """What the plate temperature of a duty cycle does to its later launches, from the numbers (one sentence).

    Parameters: the plate at the first and after the last drive-off (°C), and
    the slip time (s) of one launch from each of those plate temperatures.
    """
    if final_C <= start_C:
        return (f"The plate ends the cycle at {final_C:.1f} °C, no hotter than its {start_C:.1f} °C at the start, "
                "so the friction coefficient does not fade and later launches do not slip longer")
    if round(hot_slip, 2) > round(cold_slip, 2):
        return (f"The temperatures also feed back: the plate heats from {start_C:.1f} to {final_C:.1f} °C and its "
                "friction coefficient fades, so later launches slip longer and heat more")
    return (f"The plate heats from {start_C:.1f} to {final_C:.1f} °C, not enough for its friction coefficient to "
            "fade: later launches slip no longer than the first")


def energy_order(energies: Mapping[str, float]) -> str:
    """The labels sorted by rising energy and joined by " < ", e.g. "profile 2 < profile 1 < profile 3"."""
    return " < ".join(sorted(energies, key=energies.get))


def scalars_table(result, paper: Mapping | None = None) -> pd.DataFrame:
    """The drive-off's headline numbers as a table (quantity, unit, model, paper).

    Parameters
    ----------
    result : DriveOffResult
    paper : mapping, optional
        ``slip_time_s`` and ``specific_energy_J_per_cm2`` reported by the paper.
    """
    paper = dict(paper or {})
    s = result.scalars()
    rows = [
        ("slip time", "s", f"{s['slip_time_s']:.3f}", format_quantity(paper.get("slip_time_s"), "slip_time_s")),
        ("friction energy", "kJ", f"{s['energy_J'] / 1e3:.1f}", ""),
        ("specific energy (Eq. 35)", "J/cm²", f"{s['specific_energy_J_per_cm2']:.1f}",
         format_quantity(paper.get("specific_energy_J_per_cm2"), "specific_energy_J_per_cm2")),
        ("mean specific friction power", "W/cm²", f"{s['mean_specific_friction_power_W_per_cm2']:.2f}", ""),
        ("modulation zone (the driver's)", "s", f"{s['zone_duration_s']:.3f}", ""),
        ("status", "-", s["status"].replace("_", " "), ""),
        ("lock-speed ratio", "-", f"{s['lock_speed_ratio']:.3f}", ""),
        ("simulations of the zone search", "-", f"{s['iterations']}", ""),
    ]
    return pd.DataFrame(rows, columns=["quantity", "unit", "model", "paper"]).set_index("quantity")


def iteration_table(result) -> pd.DataFrame:
    """The slip-time iteration (Eq. 4): assumed and calculated slip time per iteration, s.

    ``difference_percent`` is (calculated - assumed) / calculated; it
    vanishes at the fixed point.
    """
    trace = np.asarray(result.iteration_history, dtype=float).reshape(-1, 2)
    frame = pd.DataFrame({"assumed_s": trace[:, 0], "calculated_s": trace[:, 1]},
                         index=pd.RangeIndex(1, len(trace) + 1, name="iteration"))
    frame["difference_percent"] = 100.0 * (frame["calculated_s"] - frame["assumed_s"]) / frame["calculated_s"]
    return frame


def compare_profiles(fixed: Mapping[int, object], common: Mapping[int, object]) -> pd.DataFrame:
    """The profiles' first drive-offs against Table 1, each at its own fixed point and under the common release.

    Parameters
    ----------
    fixed : mapping
        Profile -> DriveOffResult from the slip-time iteration.
    common : mapping
        Profile -> DriveOffResult under the common release (profile 1's zone for every profile).

    Returns
    -------
    pandas.DataFrame
        Index ``profile N``; slip times (s) and specific energies (J/cm²) of
        the paper, of the model under the common release (the book's reading)
        with its deviation (%), and of the model at the profile's own fixed
        point (the printed rule); the common release's zone (s).
    """
    table = load_table1()
    rows = {}
    for p, result in fixed.items():
        paper = table.loc[f"profile {p}"]
        energy = common[p].specific_energy / 1e4
        rows[f"profile {p}"] = {
            "paper slip [s]": paper["slip_time_s"],
            "slip [s]": common[p].slip_time,
            "slip dev. [%]": deviation_percent(common[p].slip_time, paper["slip_time_s"]),
            "slip, printed rule [s]": result.slip_time,
            "paper energy [J/cm²]": paper["specific_energy_J_per_cm2"],
            "energy [J/cm²]": energy,
            "energy dev. [%]": deviation_percent(energy, paper["specific_energy_J_per_cm2"]),
            "energy, printed rule [J/cm²]": result.specific_energy / 1e4,
            "zone [s]": common[p].zone_duration,
        }
    frame = pd.DataFrame(rows).T.astype(float)
    frame.index.name = "profile"
    return frame


def governed_speed(vehicle: VehicleSpec) -> float:
    """Engine speed at which the wide-open-throttle torque first falls to zero, rad/s (the governor)."""
    speed, torque = vehicle.engine.full_load_speed, vehicle.engine.full_load_torque
    cut = np.flatnonzero(torque <= 0.0)
    return float(speed[cut[0]] if cut.size else speed[-1])


def driveoff_events(df: pd.DataFrame) -> dict:
    """Landmarks of one drive-off read from its time series (speeds in rpm, times in s).

    Parameters
    ----------
    df : pandas.DataFrame
        ``DriveOffResult.to_dataframe()``.

    Returns
    -------
    dict
        ``launch_rpm`` (engine speed at the start), ``peak_rpm`` and
        ``peak_time_s`` (highest engine speed before lock-up), ``moving_time_s``
        (first instant the vehicle is no longer held by the road load),
        ``lockup_time_s`` and ``lockup_rpm`` (the lock-up that holds),
        ``dip_rpm`` and ``dip_time_s`` (lowest engine speed after lock-up),
        ``end_time_s`` and ``end_rpm`` (end of the lock-up hold),
        ``peak_torque_Nm``, ``peak_power_kW`` and ``peak_power_time_s``.
    """
    t = df["time_s"].to_numpy()
    engine = df["engine_speed_rad_s"].to_numpy() * RAD_S_TO_RPM
    locked = df["locked"].to_numpy(dtype=bool)
    held = df["held"].to_numpy(dtype=bool)
    # The last unlocked row ends the slip: the lock-up that holds comes after it.
    slipping = np.flatnonzero(~locked)
    lock_row = slipping[-1] + 1 if slipping.size and slipping[-1] + 1 < len(t) else len(t) - 1
    moving = np.flatnonzero(~held)
    peak_row = int(np.argmax(engine[:lock_row + 1]))
    dip_row = lock_row + int(np.argmin(engine[lock_row:]))
    power_row = int(np.argmax(df["friction_power_W"].to_numpy()))
    return {
        "launch_rpm": float(engine[0]),
        "peak_rpm": float(engine[peak_row]),
        "peak_time_s": float(t[peak_row]),
        "moving_time_s": float(t[moving[0]]) if moving.size else float("nan"),
        "lockup_time_s": float(t[lock_row]),
        "lockup_rpm": float(engine[lock_row]),
        "dip_rpm": float(engine[dip_row]),
        "dip_time_s": float(t[dip_row]),
        "end_time_s": float(t[-1]),
        "end_rpm": float(engine[-1]),
        "peak_torque_Nm": float(df["clutch_torque_Nm"].max()),
        "peak_power_kW": float(df["friction_power_W"].iloc[power_row] / 1e3),
        "peak_power_time_s": float(t[power_row]),
    }


def shaft_speeds(df: pd.DataFrame, vehicle: VehicleSpec) -> pd.DataFrame:
    """The driveline's speeds on both ends of each compliant shaft, rpm.

    Columns: ``time_s``; ``gearbox_output_rpm`` (input shaft / gear ratio) and
    ``final_drive_input_rpm`` at the two ends of the propeller shaft;
    ``final_drive_output_rpm`` (final-drive input / final-drive ratio) and
    ``wheel_rpm`` at the two ends of the drive shafts.  Equal ends mean an
    untwisting shaft; a gap is the shaft winding up (or unwinding).
    """
    d = vehicle.driveline
    return pd.DataFrame({
        "time_s": df["time_s"],
        "gearbox_output_rpm": df["input_shaft_speed_rad_s"] / d.gear_ratio * RAD_S_TO_RPM,
        "final_drive_input_rpm": df["final_drive_speed_rad_s"] * RAD_S_TO_RPM,
        "final_drive_output_rpm": df["final_drive_speed_rad_s"] / d.final_drive_ratio * RAD_S_TO_RPM,
        "wheel_rpm": df["wheel_speed_rad_s"] * RAD_S_TO_RPM,
    })


def speeds_at(df: pd.DataFrame, vehicle: VehicleSpec, times: Mapping[str, float]) -> pd.DataFrame:
    """The four state speeds (rpm) at named instants of the drive-off (nearest recorded step)."""
    speeds = shaft_speeds(df, vehicle)
    speeds.insert(1, "engine_rpm", df["engine_speed_rad_s"] * RAD_S_TO_RPM)
    speeds.insert(2, "input_shaft_rpm", df["input_shaft_speed_rad_s"] * RAD_S_TO_RPM)
    t = speeds["time_s"].to_numpy()
    rows = {label: speeds.iloc[int(np.argmin(np.abs(t - time)))] for label, time in times.items()}
    frame = pd.DataFrame(rows).T[["time_s", "engine_rpm", "input_shaft_rpm", "final_drive_input_rpm", "wheel_rpm"]]
    frame.index.name = "instant"
    return frame


def plot_shaft_speeds(df: pd.DataFrame, vehicle: VehicleSpec, slip_time: float | None = None,
                      moving_time: float | None = None) -> Figure:
    """Speeds at both ends of the propeller shaft (a) and of the drive shafts (b), rpm.

    ``slip_time`` and ``moving_time`` (when the vehicle starts to move), s,
    are marked if given.
    """
    speeds = shaft_speeds(df, vehicle)
    t = speeds["time_s"]
    fig = Figure(figsize=(10.0, 4.0), layout="constrained")
    a, b = fig.subplots(1, 2, sharex=True)
    a.plot(t, speeds["gearbox_output_rpm"], color=MODEL_COLOURS[1], label="gearbox output (input shaft / $i_t$)")
    a.plot(t, speeds["final_drive_input_rpm"], color=MODEL_COLOURS[2], ls="--", label="final-drive input")
    a.set_title("(a) ends of the propeller shaft", loc="left")
    b.plot(t, speeds["final_drive_output_rpm"], color=MODEL_COLOURS[2], label="final-drive output (input / $i_f$)")
    b.plot(t, speeds["wheel_rpm"], color=MODEL_COLOURS[3], ls="--", label="wheel")
    b.set_title("(b) ends of the drive shafts", loc="left")
    for ax in (a, b):
        if slip_time is not None:
            ax.axvline(slip_time, color="black", lw=0.8, ls=":", label=f"model lock-up {slip_time:.2f} s")
        if moving_time is not None:
            ax.axvline(moving_time, color="grey", lw=0.8, ls="-.", label=f"vehicle starts moving {moving_time:.2f} s")
        ax.set_xlabel("time [s]")
        ax.set_ylabel("speed [rpm]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=9, loc="upper left")
    return fig


# --- the road test (Section 4.3) ---------------------------------------------------------------

def zone_for_slip_time(vehicle: VehicleSpec, profile: int, slip_time: float, bracket=None, model=None,
                       xtol: float = 1e-4) -> float:
    """Modulation-zone duration (release time) whose drive-off slips ``slip_time``, s.

    Solves ``simulate_driveoff(vehicle, profile, zone_duration=Z).slip_time =
    slip_time`` for Z with Brent's method: a driver who releases the pedal
    over Z seconds whatever the clutch does, as in the paper's long
    "extraordinary" road-test launches (Section 4.3).

    Parameters
    ----------
    vehicle : VehicleSpec
    profile : {1, 2, 3}
        Pedal profile (shape of the release).
    slip_time : float
        Wanted slip time, s.
    bracket : (float, float), optional
        Zone durations enclosing the answer, s; default half and twice
        ``slip_time``.
    model : DriveOffModel, optional
        Reuse a model built for ``vehicle``.

    Raises
    ------
    QuestionDoesNotApply
        A ValueError: the slip time does not cross ``slip_time`` inside ``bracket`` (the paper's test
        truck's slip is not this truck's to reach).
    """
    low, high = bracket if bracket is not None else (0.5 * slip_time, 2.0 * slip_time)

    def excess(zone):
        return simulate_driveoff(vehicle, profile, model=model, zone_duration=zone).slip_time - slip_time

    try:
        return float(brentq(excess, low, high, xtol=xtol))
    except ValueError:
        raise QuestionDoesNotApply(f"no release time between {low:.2f} and {high:.2f} s gives a {slip_time:.2f} s "
                                   f"slip with profile {profile}") from None


def compare_with_test(values: Mapping[str, tuple], measured_slip_time: float,
                      measured_specific_energy: float) -> pd.DataFrame:
    """First-drive-off slip time and specific energy against the road test.

    Parameters
    ----------
    values : mapping
        Label -> (slip time s, specific energy J/cm²).
    measured_slip_time, measured_specific_energy : float
        The test's values (s, J/cm²).

    Returns
    -------
    pandas.DataFrame
        Index: the labels; columns ``slip time [s]``, ``slip time vs test [%]``,
        ``specific energy [J/cm²]``, ``energy vs test [%]``.
    """
    rows = {label: {"slip time [s]": slip,
                    "slip time vs test [%]": deviation_percent(slip, measured_slip_time),
                    "specific energy [J/cm²]": energy,
                    "energy vs test [%]": deviation_percent(energy, measured_specific_energy)}
            for label, (slip, energy) in values.items()}
    return pd.DataFrame(rows).T.astype(float)


def paper_error_check(claims: Mapping[str, float], measured_specific_energy: float) -> pd.DataFrame:
    """The paper's claimed specific-energy errors against the test, re-derived from Table 1.

    Parameters
    ----------
    claims : mapping
        Table 1 row name -> error the paper claims for it, %.
    measured_specific_energy : float
        The test's specific energy, J/cm².

    Returns
    -------
    pandas.DataFrame
        Per row: the paper's model value (J/cm²), the claimed error, the error
        relative to the measurement |e - e_test| / e_test and relative to the
        paper's model value |e - e_test| / e, %.
    """
    table = load_table1()
    rows = {}
    for row, claimed in claims.items():
        energy = float(table.loc[row, "specific_energy_J_per_cm2"])
        gap = abs(energy - measured_specific_energy)
        rows[row] = {"paper specific energy [J/cm²]": energy, "claimed error [%]": claimed,
                     "error vs test [%]": 100.0 * gap / measured_specific_energy,
                     "error vs paper model [%]": 100.0 * gap / energy}
    return pd.DataFrame(rows).T.astype(float)


def reported_values(entries: Mapping[str, Mapping]) -> pd.DataFrame:
    """A section of :func:`~clutchstudy.study.paperdata.load_section4` as a table: value, unit, where, note."""
    rows = {name.replace("_", " "): {"value": f"{entry['value']:g}" if isinstance(entry["value"], (int, float))
                                     else str(entry["value"]),
                                     "unit": entry.get("unit") or "", "where": entry.get("where", ""),
                                     "note": entry.get("note", "")}
            for name, entry in entries.items()}
    frame = pd.DataFrame(rows).T
    frame.index.name = "quantity"
    return frame


def plot_launch_speeds(df: pd.DataFrame, measured_slip_time: float | None = None, title: str | None = None,
                       measured_label: str = "measured slip time") -> Figure:
    """Flywheel and input-shaft speeds of one model launch, rpm (counterpart of Figs. 19, 21).

    The figure is a MODEL RESULT (said in its corner); a measured slip time,
    if given, is marked with a line labelled ``measured_label``.
    """
    fig = Figure(figsize=(8.0, 4.5), layout="constrained")
    ax = fig.subplots()
    t = df["time_s"]
    ax.plot(t, df["engine_speed_rad_s"] * RAD_S_TO_RPM, color=MODEL_COLOURS[0], label="flywheel (engine), model")
    ax.plot(t, df["input_shaft_speed_rad_s"] * RAD_S_TO_RPM, color=MODEL_COLOURS[1],
            label="gearbox input shaft, model")
    if measured_slip_time is not None:
        ax.axvline(measured_slip_time, color=MEASURED_COLOUR, ls="--", lw=1.3,
                   label=f"{measured_label} {measured_slip_time:g} s")
    # Left middle: the engine runs near its governed speed at the top and the input shaft
    # crawls near zero at the bottom early in a launch, so this band is free.
    ax.text(0.02, 0.30, "MODEL RESULT, not a measurement", transform=ax.transAxes, ha="left", va="center",
            fontsize=10, weight="bold", color=MEASURED_COLOUR)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("speed [rpm]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=9, loc="center left", bbox_to_anchor=(0.0, 0.55))
    if title:
        ax.set_title(title)
    return fig


def unreproducible_figures() -> pd.DataFrame:
    """The paper's figures this study cannot reproduce (photographs).

    Read from :func:`~clutchstudy.study.paperdata.load_figures` (``reproducible: "no"``).
    """
    rows = [{"figure": f["number"], "panels": ", ".join(f["panels"]) or "-", "kind": f["kind"], "title": f["title"]}
            for f in load_figures() if f["reproducible"] == "no"]
    return pd.DataFrame(rows).set_index("figure")


# --- Table 1 -----------------------------------------------------------------------------------

def format_quantity(value, quantity) -> str:
    return "–" if value is None or pd.isna(value) else f"{value:.{QUANTITY_DECIMALS[quantity]}f}"


def long_table(table: dict) -> pd.DataFrame:
    """:func:`clutchstudy.study.table1.to_frame` with readable quantities, each rounded to its own decimals
    (as text)."""
    frame = to_frame(table)
    out = pd.DataFrame({
        "row": frame["row"],
        "quantity": frame["quantity"].map(QUANTITY_LABELS),
        "paper": [format_quantity(v, q) for v, q in zip(frame["paper"], frame["quantity"])],
        "model": [format_quantity(v, q) for v, q in zip(frame["model"], frame["quantity"])],
        "deviation [%]": ["–" if pd.isna(v) else signed_deviation(v) for v in frame["deviation_percent"]],
        "status": frame["status"],
    })
    return out.set_index(["row", "quantity"])


def wide_table(table: dict) -> pd.DataFrame:
    """Table 1 laid out like the paper's, one column per quantity, each cell "model (paper)" (as text).

    One column per quantity, not two, so that the table fits the page.
    """
    rows = [[f"{format_quantity(row['model'][k], k)} ({format_quantity(row['paper'][k], k)})" for k in FIELDS]
            for row in table["rows"]]
    return pd.DataFrame(rows, index=pd.Index([r["name"] for r in table["rows"]], name="row"),
                        columns=[QUANTITY_LABELS[k] for k in FIELDS])


def classify_cells(table: dict, calibrated_tolerance: float = 2.0, prediction_tolerance: float = 10.0) -> pd.DataFrame:
    """Sort Table 1's comparable cells by how close the model comes to the paper.

    Verdicts: ``"calibrated"`` (a calibration target within
    ``calibrated_tolerance`` %), ``"calibration missed"`` (a target outside it),
    ``"prediction within"`` (within ``prediction_tolerance`` %),
    ``"prediction misses"`` and ``"not computed"`` (the paper has a value, the
    model none).  Cells without a paper value are left out.

    Returns
    -------
    pandas.DataFrame
        Columns ``row``, ``quantity``, ``model``, ``paper``, ``deviation_percent``, ``verdict``.
    """
    lines = []
    for row in table["rows"]:
        for k in FIELDS:
            paper, model, dev = row["paper"][k], row["model"][k], row["deviation_percent"][k]
            if paper is None:
                continue
            if model is None:
                verdict = "not computed"
            elif k in row["calibrated"]:
                verdict = "calibrated" if abs(dev) <= calibrated_tolerance else "calibration missed"
            else:
                verdict = "prediction within" if abs(dev) <= prediction_tolerance else "prediction misses"
            lines.append({"row": row["name"], "quantity": k, "model": model, "paper": paper,
                          "deviation_percent": dev, "verdict": verdict})
    return pd.DataFrame(lines, columns=["row", "quantity", "model", "paper", "deviation_percent", "verdict"])


def describe_cells(cells: pd.DataFrame, verdict: str) -> str:
    """The cells of one verdict as prose, e.g. "profile 1 slip time (-0.1 %), ..."; "none" if there are none."""
    chosen = cells[cells["verdict"] == verdict]
    if chosen.empty:
        return "none"
    names = [f"{r.row} {QUANTITY_LABELS[r.quantity].split(' [')[0]}"
             + ("" if pd.isna(r.deviation_percent) else f" ({signed_deviation(r.deviation_percent)} %)")
             for r in chosen.itertuples()]
    return "; ".join(names)


# A path: a slash not preceded by a word character (absolute, ./, ../, ~/), or a
# relative path whose last component has an extension.  Unit ratios (W/cm^2,
# km/h) have a word character before the slash and no extension, and stay.
_PATH = re.compile(r"(?:(?<![\w^/.~])(?:~|\.{1,2})?/(?:[^\s/'\"]+/)*|(?<![\w/])(?:[\w.\-]+/)+(?=[\w\-]+\.[A-Za-z]))"
                   r"(?P<name>[^\s/'\"]+)")


def strip_paths(text: str) -> str:
    """Replace file paths in ``text`` by their file names (for output that must not depend on the clone)."""
    return _PATH.sub(lambda match: match.group("name"), text)
