"""What the book's page on the driver's modulation zone computes and draws.

The page shows the slip-time map s(τ) (calculated slip time against the
assumed zone) with the driver's zone on it, for the vehicle and for a light
and a flat-road variant of it; the regimes (statuses) over mass × grade; and
the specific energy along mass and grade for the three pedal profiles.
"""
from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from .driveoff import HOLD_STATUSES, LaunchError, simulate, simulate_driveoff
from .model import build_model
from .pedal import PROFILES
from .vehicle import with_values

#: Colours of the statuses on the regime map (colour-blind-safe Okabe-Ito).
STATUS_COLOURS = {"fixed_point": "#0072B2", "acceleration_limited": "#56B4E9", "adhesion_limited": "#009E73",
                  "engine_limited": "#F0E442", "release_limited": "#E69F00", "lock_boundary": "#999999",
                  "no_fixed_point": "#D55E00", "not_converged": "#CC79A7", "standstill_lock": "#882255",
                  "wheel_spin": "#AA4499", "shaft_overload": "#661100", "engine_below_idle": "#332288",
                  "imposed_zone": "#44AA99", "cannot launch": "#000000"}


def slip_time_map(vehicle, profile, zones) -> pd.DataFrame:
    """Calculated slip time s(τ) for each assumed zone τ, s; NaN where the launch stalls.

    Columns ``zone_s``, ``slip_time_s``, ``residual_s`` (s − τ) and ``specific_energy_J_per_cm2``.
    """
    model = build_model(vehicle)
    rows = []
    for zone in zones:
        try:
            run = simulate(model, profile, float(zone))
            rows.append((zone, run.slip_time, run.energy / model.friction_area / 1e4))
        except LaunchError:
            rows.append((zone, np.nan, np.nan))
    frame = pd.DataFrame(rows, columns=["zone_s", "slip_time_s", "specific_energy_J_per_cm2"])
    frame["residual_s"] = frame["slip_time_s"] - frame["zone_s"]
    return frame


def zone_feedback(vehicle, profile, relative_step=0.01) -> dict:
    """How the zone-equals-slip feedback amplifies a change of the slip time, at the driver's zone.

    At a fixed point τ* = s(τ*, θ) a parameter θ moves the zone by
    dτ*/dθ = (∂s/∂θ) / (1 − ∂s/∂τ): the direct effect, amplified by
    1 / (1 − ∂s/∂τ).  ∂s/∂τ is taken by central differences of the map.  A
    release-limited zone is τ_min whatever θ does, so there is no feedback
    (gain 1).

    Returns ``{"status", "zone_s", "slope", "gain"}``.
    """
    result = simulate_driveoff(vehicle, profile)
    zone = result.zone_duration
    if result.status not in ("fixed_point", *HOLD_STATUSES):
        return {"status": result.status, "zone_s": zone, "slope": float("nan"), "gain": 1.0}
    model = build_model(vehicle)
    step = relative_step * zone
    up, down = (simulate(model, profile, zone + sign * step).slip_time for sign in (1.0, -1.0))
    slope = (up - down) / (2.0 * step)
    return {"status": result.status, "zone_s": zone, "slope": slope, "gain": 1.0 / (1.0 - slope)}


def regime_grid(vehicle, masses, grades, profiles=(1, 2, 3)) -> pd.DataFrame:
    """One drive-off per mass × grade × profile: status, slip time, energy, lock-speed ratio, traction.

    A launch that cannot happen at all (a physical "cannot launch") gets the
    status ``"cannot launch"`` and NaN numbers.
    """
    rows = []
    for grade in grades:
        for mass in masses:
            variant = with_values(vehicle, {"vehicle.mass": mass, "road.grade": grade})
            model = build_model(variant)
            for profile in profiles:
                try:
                    r = simulate_driveoff(variant, profile, model=model)
                    rows.append((mass, grade, profile, r.status, r.sound, r.slip_time, r.specific_energy / 1e4,
                                 r.lock_speed_ratio, r.limits["traction_over_adhesion"].value,
                                 r.limits["jerk"].value))
                except LaunchError:
                    rows.append((mass, grade, profile, "cannot launch", True) + (np.nan,) * 5)
    return pd.DataFrame(rows, columns=["mass_kg", "grade", "profile", "status", "sound", "slip_time_s",
                                       "specific_energy_J_per_cm2", "lock_speed_ratio", "traction_over_adhesion",
                                       "jerk_m_per_s3"])


def plot_slip_time_maps(maps: dict, minimum_release: float):
    """s(τ) against τ for each case, with the diagonal s = τ and the driver's zone marked.

    ``maps``: case name -> (slip_time_map frame, DriveOffResult at the driver's zone).
    """
    fig, axes = plt.subplots(1, len(maps), figsize=(4.2 * len(maps), 3.8), sharey=False, constrained_layout=True)
    for ax, (name, (frame, result)) in zip(np.atleast_1d(axes), maps.items()):
        top = float(np.nanmax([frame["zone_s"].max(), frame["slip_time_s"].max()]))
        ax.plot([0, top], [0, top], color="0.6", lw=1, ls="--", label="s = τ (zone equals slip)")
        ax.plot(frame["zone_s"], frame["slip_time_s"], color="#0072B2", lw=1.8, label="calculated slip time s(τ)")
        if minimum_release > 0:  # only where the vehicle file sets one, as an override
            ax.axvline(minimum_release, color="#E69F00", lw=1, ls=":", label="shortest release τ_min")
        ax.plot([result.zone_duration], [result.slip_time], "o", color="#D55E00", ms=7,
                label=f"driver's zone ({result.status.replace('_', ' ')})")
        ax.set_title(name, fontsize=10)
        ax.set_xlabel("assumed zone τ (s)")
        ax.set_ylabel("calculated slip time s (s)")
        ax.set_xlim(0, top)
        ax.set_ylim(0, top)
        ax.grid(alpha=0.3)
    np.atleast_1d(axes)[0].legend(fontsize=8, loc="upper left")
    return fig


def plot_regimes(grid: pd.DataFrame):
    """The status of every drive-off over mass × grade, one panel per profile."""
    profiles = sorted(grid["profile"].unique())
    fig, axes = plt.subplots(1, len(profiles), figsize=(4.2 * len(profiles), 3.6), sharey=True,
                             constrained_layout=True)
    for ax, profile in zip(np.atleast_1d(axes), profiles):
        frame = grid[grid["profile"] == profile]
        for status, part in frame.groupby("status"):
            ax.scatter(part["mass_kg"] / 1e3, part["grade"] * 100, s=36, marker="s",
                       color=STATUS_COLOURS.get(status, "0.5"), label=status.replace("_", " "))
        ax.set_title(f"profile {profile}\n{PROFILES[profile]}", fontsize=10)
        ax.set_xlabel("vehicle mass (t)")
        ax.grid(alpha=0.3)
    np.atleast_1d(axes)[0].set_ylabel("grade (%)")
    handles = {}
    for ax in np.atleast_1d(axes):
        for handle, label in zip(*ax.get_legend_handles_labels()):
            handles.setdefault(label, handle)
    fig.legend(handles.values(), handles.keys(), loc="outside lower center", ncol=len(handles), fontsize=9)
    return fig


def plot_energy_lines(grid: pd.DataFrame, grades_shown, masses_shown):
    """Specific energy against mass (lines of constant grade) and against grade (lines of constant mass)."""
    profiles = sorted(grid["profile"].unique())
    fig, axes = plt.subplots(2, len(profiles), figsize=(4.2 * len(profiles), 6.4), constrained_layout=True)
    for column, profile in enumerate(profiles):
        frame = grid[grid["profile"] == profile]
        for grade in grades_shown:
            line = frame[np.isclose(frame["grade"], grade)].sort_values("mass_kg")
            axes[0, column].plot(line["mass_kg"] / 1e3, line["specific_energy_J_per_cm2"], marker=".",
                                 label=f"grade {grade * 100:.0f} %")
        for mass in masses_shown:
            line = frame[np.isclose(frame["mass_kg"], mass)].sort_values("grade")
            axes[1, column].plot(line["grade"] * 100, line["specific_energy_J_per_cm2"], marker=".",
                                 label=f"mass {mass / 1e3:.0f} t")
        axes[0, column].set_title(f"profile {profile}\n{PROFILES[profile]}", fontsize=10)
        axes[0, column].set_xlabel("vehicle mass (t)")
        axes[1, column].set_xlabel("grade (%)")
        for ax in axes[:, column]:
            ax.grid(alpha=0.3)
    for ax in axes[:, 0]:
        ax.set_ylabel("energy (J/cm²)")
    axes[0, 0].legend(title="grade", fontsize=8)
    axes[1, 0].legend(title="mass", fontsize=8)
    return fig
