"""Command line: ``clutchstudy <command> ...`` (also ``python -m clutchstudy``).

Exit codes: 0 success; 1 a book build failed; 2 invalid input (the message
names the field or option); 3 no sound answer: the vehicle cannot launch
(static physics, stall or no synchronisation), or the launch is not one a
truck makes (its status names the physical check it fails); 4 a sweep with
rows the model has no answer for, for numerical reasons (a sweep's physical
refusals are rows with their status, and exit 0; so are a fleet's trucks without a
life, bad inputs included, while a fleet table that cannot be read is exit 2); 130
interrupted (Ctrl-C).
A sound launch that exceeds a comfort or thermal limit (jerk, engine
overspeed, plate temperature) exits 0 with one warning line per limit on
stderr.  Expected failures print one message on
stderr, never a traceback.  Options are checked like vehicle-file values,
and output paths before anything runs.  A file a command writes is written
only when the command succeeds, and an existing file is replaced only with
``--force``; ``fleet`` appends each finished row to its lives file, keeps
them when interrupted and resumes from them (:mod:`clutchstudy.study.fleet`).
Standard output closed by its reader (``| head``) ends the
command quietly, exit 0, as Unix tools do; standard output that cannot be
written otherwise (a full disk) is exit 2.  SIGTERM is exit 143, its
temporary files removed.  Text a file brings (a vehicle's or a duty's name)
is printed with its control characters escaped.

Ctrl-C and SIGTERM are taken by a thread of their own (:class:`SignalWatch`),
not by the interpreter's handler in the main thread: an exception raised at an
arbitrary instruction is swallowed or garbled where the main thread is inside
a library's import (numpy turns it into an ImportError) or numba's loading of
a compiled kernel (which then fails for good).  Outputs are only ever replaced
by a rename (:mod:`clutchstudy.base.outputs`), so until the command begins to
write one the watch ends the process at once with the promised code and one
line; from then on it hands the signal to the main thread as an exception,
which removes the temporary files on its way out.  The book's build has
workers of its own to stop, and takes the signal in its main thread.
"""
from __future__ import annotations

import _thread
import argparse
import contextlib
import errno
import json
import math
import os
import signal
import sys
import threading
from pathlib import Path

from .base.display import fixed, printable, significant
from .base.outputs import OutputError, check_distinct, check_new_output, check_output, write_atomically, writes_begun

EXIT_OK, EXIT_BUILD, EXIT_INVALID, EXIT_LAUNCH, EXIT_NUMERICAL, EXIT_INTERRUPTED, EXIT_TERMINATED = \
    0, 1, 2, 3, 4, 130, 143

#: Largest duty cycle run from the command line: drive-offs, and seconds between them
#: (an hour apart the clutch is cold; the history keeps one sample per second).
MAX_DRIVE_OFFS, MAX_INTERVAL_S = 1000, 3600.0
#: Largest repetition count of `bench`, and worker count of `book`.
MAX_REPEATS, MAX_JOBS = 1000, 64



class UsageError(ValueError):
    """Command-line input that is not valid (exit 2)."""


class NumericalFailure(RuntimeError):
    """Sweep rows the model has no answer for, for numerical reasons (exit 4)."""


class Terminated(BaseException):
    """SIGTERM, raised where the process is, so that temporary files are removed on the way out."""


def _jsonable(value):
    import numpy as np

    if isinstance(value, dict):
        return {k: _jsonable(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_jsonable(v) for v in value]
    if isinstance(value, (np.floating, float)):
        return None if not math.isfinite(float(value)) else float(value)
    if isinstance(value, (np.integer,)):
        return int(value)
    if isinstance(value, np.bool_):
        return bool(value)
    return value


def _emit(data: dict, as_json: bool, lines=None):
    import numpy as np

    if as_json:
        print(json.dumps(_jsonable(data), indent=2))
    else:
        for key, value in (lines or data).items():
            print(f"{key:>42}: {value:.6g}" if isinstance(value, (float, np.floating)) else
                  f"{key:>42}: {printable(value)}")


def _count(value, option, low, high):
    """A whole-number option within [low, high], or UsageError naming the bounds."""
    if not low <= value <= high:
        raise UsageError(f"{option}: got {value}, expected a whole number from {low} to {high}")
    return value


def _seconds(value, option, high):
    """A finite, positive time option of at most ``high`` seconds."""
    if not (math.isfinite(value) and 0.0 < value <= high):
        raise UsageError(f"{option}: got {value:g}, expected a time in s above 0 and at most {high:g}")
    return value


def _temperature(value_c, key, option):
    """A temperature option in degC, checked like the vehicle-file value ``key``; kelvin."""
    from .vehicles.vehicle import validate_value
    return validate_value(key, f"{value_c} degC", option)


def _write_csv(frame, path):
    """Write a CSV through a temporary file, so a failure never leaves half a file."""
    try:
        write_atomically(path, lambda tmp: frame.to_csv(tmp, index=False))
    except OSError as error:
        raise OutputError(f"--csv {path}: cannot write: {error.strerror or error}") from None


def _vehicle(path):
    from .vehicles.vehicle import load_vehicle
    return load_vehicle(path)


def _settings(args):
    """The ``--set KEY=VALUE`` one-off values of a command, as axes of one point (exit 2 on a bad one)."""
    from .study.sweep import SweepError, check_distinct, parse_setting
    try:
        settings = [parse_setting(text) for text in args.set or ()]
        check_distinct(settings, "--set")
    except SweepError as error:
        raise UsageError(str(error)) from None
    return settings


def _set_vehicle(args):
    """The command's vehicle: its file with the ``--set`` values (checked as a sweep checks its points)."""
    from .study.sweep import SweepError, with_settings
    vehicle = _vehicle(args.vehicle)
    try:
        return with_settings(vehicle, _settings(args))
    except SweepError as error:
        raise UsageError(str(error)) from None


def _warn_limits(command, result):
    """One stderr line per physical limit a sound launch exceeds."""
    for name in result.limits_exceeded:
        print(f"clutchstudy {command}: warning: profile {result.profile}: {result.limits[name].message()}",
              file=sys.stderr)


def _launch(args, vehicle):
    """The launch a command runs: ``--profile``, else the vehicle file's (``driver.model: automated``)."""
    from .physics.automated import NAME, default_launch
    if args.profile is not None:
        return args.profile if args.profile == NAME else int(args.profile)
    launch = default_launch(vehicle)
    if launch is None:
        raise UsageError(f"--profile: required for a pedal driver (driver.model: pedal in {args.vehicle}): "
                         f"give 1, 2, 3 or {NAME}")
    return launch


def _inputs(args, vehicle=None):
    """Files a command reads: the vehicle file and its life curve."""
    return [args.vehicle] + ([vehicle.life.curve_file] if vehicle is not None else [])


def cmd_driveoff(args):
    from .simulation.driveoff import require_sound, simulate_driveoff
    vehicle = _set_vehicle(args)
    plate = None if args.plate_temp is None else _temperature(
        args.plate_temp, "thermal.initial_plate_temperature", "--plate-temp")
    if args.csv:
        check_new_output(args.csv, "--csv", args.force, _inputs(args, vehicle))
    result = require_sound(simulate_driveoff(vehicle, _launch(args, vehicle), plate_temperature=plate))
    if args.csv:
        _write_csv(result.to_dataframe(), args.csv)  # column names carry their SI units
    data = result.scalars()
    if args.json:
        _emit(data, True)
    else:
        _emit({k: v for k, v in data.items() if k != "limits"}, False)
        for limit in result.limits.values():
            state = "within" if limit.within else "EXCEEDED"
            print(f"{limit.what:>42}: {limit.value:.4g} {limit.unit} ({state}: limit {limit.limit:.4g} {limit.unit})")
    _warn_limits(args.command, result)


def cmd_linear(args):
    from .simulation.linear import linear_model
    _emit(linear_model(_vehicle(args.vehicle)).scalars(), args.json)


def _parse_temps(text):
    parts = text.split(",")
    if len(parts) != 3:
        raise UsageError(f"--initial-temps: got {len(parts)} values, expected three (plate, flywheel, housing) in degC "
                         f"(e.g. 120,90,80)")
    return [_temperature(part.strip(), f"thermal.initial_{part_name}_temperature", f"--initial-temps ({part_name})")
            for part, part_name in zip(parts, ("plate", "flywheel", "housing"))]


def _show_progress(done, total):
    print(f"\rdrive-off {done}/{total}", end="" if done < total else "\n", file=sys.stderr, flush=True)


def cmd_cycle(args):
    from .simulation.cycle import run_cycle
    vehicle = _set_vehicle(args)
    _count(args.drive_offs, "--drive-offs", 1, MAX_DRIVE_OFFS)
    _seconds(args.interval, "--interval", MAX_INTERVAL_S)
    temps = None if args.initial_temps is None else _parse_temps(args.initial_temps)
    if args.csv:
        check_new_output(args.csv, "--csv", args.force, _inputs(args, vehicle))
    result = run_cycle(vehicle, _launch(args, vehicle), args.drive_offs, args.interval, initial_temperatures=temps,
                       progress=_show_progress if sys.stderr.isatty() else None)
    if args.csv:
        _write_csv(result.history, args.csv)
    data = result.scalars()
    if args.json:
        _emit(data, True)
    else:
        print(result.drive_offs.round(3).to_string(index=False))
        _emit({k: v for k, v in data.items() if k != "drive_offs"}, False)


def cmd_table1(args):
    from .publishing.report import paper_role
    from .study.table1 import compute_table1, to_frame, to_markdown
    # targets only for a vehicle calibrated to the paper
    table = compute_table1(paper_role(_set_vehicle(args)), reading=args.reading)
    if args.json:
        print(json.dumps(_jsonable(table), indent=2))
    elif args.csv:
        print(to_frame(table).to_csv(index=False), end="")
    else:
        print(to_markdown(table), end="")


def cmd_calibrate(args):
    from .study.calibration import calibrate, curve_path, report_path
    curve, curve_label = (args.out, "--out") if args.out else (curve_path(args.vehicle), "the fitted life curve")
    # The vehicle file is rewritten in place: it must be a writable regular file in a writable folder.
    check_output(args.vehicle, "--vehicle")
    check_output(curve, curve_label, [args.vehicle])
    check_output(report_path(args.vehicle), "the calibration report", [args.vehicle])
    check_distinct({"--vehicle": args.vehicle, curve_label: curve, "the calibration report": report_path(args.vehicle)})
    if args.out:  # a file the user names, like every command's --out, is replaced only with --force
        check_new_output(args.out, "--out", args.force, [args.vehicle])
    report = calibrate(args.vehicle, args.out)
    for name, target in report["targets"].items():
        print(f"{name:>46}: paper {target['paper']:.6g}, model {target['model']:.6g} "
              f"({target['residual_percent']:+.3f} %)")
    for path, p in report["parameters"].items():
        print(f"{path:>46}: {p['value']:g} {p['unit']}")


def cmd_book(args):
    from .publishing.book import build_book
    _count(args.jobs, "--jobs", 1, MAX_JOBS)
    settings = _settings(args)
    if settings:  # checked against the vehicle as a sweep's point, before anything is built
        from .base.paths import REFERENCE_VEHICLE, REPO_ROOT
        from .study.sweep import SweepError, with_settings
        try:
            with_settings(_vehicle(args.vehicle or REPO_ROOT / REFERENCE_VEHICLE), settings)
        except SweepError as error:
            raise UsageError(str(error)) from None
    result = build_book(vehicle_file=args.vehicle, out_dir=args.out, jobs=args.jobs, duty_file=args.duty,
                        settings=settings)
    if result is not None:
        print(f"book built: {result}")


def _write_template(target, option, force, text, then):
    """Write a commented template to ``target`` (refused if it exists, unless ``force``); ``then`` is the
    command the user runs next on the file."""
    path = check_new_output(target, option, force)
    try:
        write_atomically(path, lambda tmp: Path(tmp).write_text(text, encoding="utf-8"))
    except OSError as error:
        raise OutputError(f"{option} {path}: cannot write: {error.strerror or error}") from None
    print(f"wrote {path}: edit every value (each is commented with its unit and where to find it), then run "
          f"`{then.format(path)}`")


def cmd_new_vehicle(args):
    from .vehicles.template import vehicle_template
    _write_template(args.file, "FILE", args.force, vehicle_template(), "clutchstudy check --vehicle {}")


def cmd_import_vecto(args):
    from .vehicles.vecto import read_job, vehicle_file_text
    from .vehicles.vehicle import launch_gear_number, load_vehicle_text
    path = check_new_output(args.out, "--out", args.force, [args.job])
    launch = args.launch_gear if args.launch_gear == "vecto" else _count(int(args.launch_gear), "--launch-gear", 1, 99)
    truck = read_job(args.job)
    if launch != "vecto" and launch > len(truck.gears):
        raise UsageError(f"--launch-gear: got {launch}, the gearbox has {len(truck.gears)} gears")
    text = vehicle_file_text(truck, mass=args.mass, launch_gear=launch)
    vehicle = load_vehicle_text(text, path)  # what is written loads
    try:
        write_atomically(path, lambda tmp: Path(tmp).write_text(text, encoding="utf-8"))
    except OSError as error:
        raise OutputError(f"--out {path}: cannot write: {error.strerror or error}") from None
    gear = launch_gear_number(vehicle)
    print(f"wrote {path}: {vehicle.name}; launch gear {gear} of {len(truck.gears)} (ratio "
          f"{vehicle.driveline.gear_ratio:g}); the clutch, thermal masses and shafts are estimates (see its "
          f"sources:); then run `clutchstudy check --vehicle {path}`")


def cmd_check(args):
    from .study.checks import format_summary
    if args.file and args.vehicle:
        raise UsageError(f"got the vehicle file twice ({args.file} and --vehicle {args.vehicle}); give one")
    if not (args.file or args.vehicle):
        raise UsageError("expected the vehicle file: clutchstudy check --vehicle FILE")
    print(format_summary(_vehicle(args.vehicle or args.file)))


def _sweep_progress(done, total):
    print(f"\rsweep: {done}/{total} drive-offs", end="" if done < total else "\n", file=sys.stderr, flush=True)


def cmd_sweep(args):
    from .simulation.driveoff import NUMERICAL_STATUSES
    from .study.sweep import (
        SweepError,
        check_grid,
        default_profiles,
        parse_axis,
        parse_profiles,
        run_sweep,
        status_counts,
    )
    try:
        axes = [parse_axis(text) for text in args.vary]
        profiles = None if args.profile is None else parse_profiles(args.profile)
        if profiles is not None:
            check_grid(axes, profiles)
    except SweepError as error:
        raise UsageError(str(error)) from None
    vehicle = _vehicle(args.vehicle)
    if profiles is None:
        profiles = default_profiles(vehicle)
        try:
            check_grid(axes, profiles)
        except SweepError as error:
            raise UsageError(str(error)) from None
    if args.csv:
        check_new_output(args.csv, "--csv", args.force, _inputs(args, vehicle))
    try:
        table = run_sweep(vehicle, axes, profiles, progress=_sweep_progress if sys.stderr.isatty() else None)
    except SweepError as error:
        raise UsageError(str(error)) from None
    counts = status_counts(table)
    numerical = int(table["status"].isin(NUMERICAL_STATUSES).sum())
    # A failed run (exit 4) replaces no file, but writes its rows, whose status names the failures, to a new one.
    kept = bool(args.csv and numerical and Path(args.csv).exists())
    if args.csv and not kept:
        _write_csv(table, args.csv)
    if args.json:
        print(json.dumps(_jsonable({"vehicle": vehicle.name, "varied": [a.column for a in axes],
                                    "profiles": profiles, "status_counts": counts,
                                    "rows": table.to_dict(orient="records")}), indent=2))
    elif not args.csv:
        print(table.to_csv(index=False), end="")
    print(f"clutchstudy sweep: {len(table)} drive-offs: " + ", ".join(f"{k} {v}" for k, v in counts.items()),
          file=sys.stderr)
    if numerical:
        see = (f"--csv {args.csv} left as it was; rerun without --csv for the rows" if kept else
               "see the status column")
        raise NumericalFailure(f"{numerical} of {len(table)} drive-offs have no answer for numerical reasons "
                               f"({', '.join(NUMERICAL_STATUSES)}; {see})")


def _signed_percent(share):
    """A margin (a share) as printed: its significant digits, with its sign."""
    return ("+" if share > 0 else "") + f"{significant(100.0 * share)} %"


def _life_lines(result, duty):
    """The ``life`` command's text: the law, the life with its band, the fleet's B10 and B50 lives and the
    margin, the other law's life, the classes that wear most, the temperatures reached and the flags."""
    from .study.duty import life_statement
    unit = result.unit
    said = lambda value, in_unit=unit: life_statement(value, in_unit, duty)  # noqa: E731
    law = ("wear (the study's wear law: a wear rate per joule that rises above the facing's transition temperature)"
           if result.law == "wear" else "curve (the paper's reading of its life curve, Fig. 15)")
    typical = "the typical driver, the median clutch" if result.law == "wear" else "the typical driver"
    lines = [f"{'duty':>28}: {printable(result.duty)}", f"{'vehicle':>28}: {printable(result.vehicle)}",
             f"{'launch':>28}: {result.launch}, {significant(result.interval_s)} s apart",
             f"{'life law':>28}: {law}",
             f"{'life':>28}: {said(result.life)} ({typical}; driver's timing -/+ one spread: "
             f"{said(result.band[0])} to {said(result.band[1])})"]
    if result.b_lives:
        b10, b50 = result.b_lives["B10"], result.b_lives["B50"]
        lines.append(f"{'B10 / B50 of the fleet':>28}: " + "; ".join(
            f"{said(b10[u], u)} / {said(b50[u], u)}" for u in ("km", "h", "years") if math.isfinite(b10[u]))
            + f" ({result.samples_h.size} lives: drivers' timing x the wear rate's scatter)")
    else:
        others = [said(value, u) for value, u in ((result.life_h, "h"), (result.life_km, "km"),
                                                  (result.life_years, "years")) if u != unit and math.isfinite(value)]
        if others:
            lines.append(f"{'in other units':>28}: " + ", ".join(others))
    if result.target is not None:
        lines.append(f"{'target':>28}: {significant(result.target[0])} {result.target[1]}, margin "
                     f"{_signed_percent(result.margin)} (against the {'B10 life' if result.law == 'wear' else 'life'})")
    other_law, other = (("by the paper's life curve", result.curve_life) if result.law == "wear"
                        else ("by the study's wear law", result.wear_life))
    lines.append(f"{other_law:>28}: " + (said(other) if math.isfinite(other) else "outside the curve"))
    lines.append(f"{'mean specific friction power':>28}: {result.mean_specific_friction_power / 1e4:.4g} W/cm^2"
                 + (" (beyond the life curve: the curve's life is extrapolated)" if result.extrapolated else "")
                 + f"; the wear law wears {result.wear_rate_mm3_per_h:.3g} mm^3 an hour")
    c = result.classes
    lines.append(f"{'start plate temperature':>28}: {fixed(c['start_plate_temp_C'].min())} to "
                 f"{fixed(c['start_plate_temp_C'].max())} degC; peak {fixed(c['max_plate_temp_C'].max())} degC"
                 + (" (ABOVE the facing's degradation temperature)" if result.facing_overheated else ""))
    lines.append("classes that wear most:")
    top = result.top_classes()[["grade_percent", "mass_t", "ambient_C", "launches_per_hour", "slip_time_s",
                                "specific_energy_J_per_cm2", "max_plate_temp_C", "wear_share_percent"]]
    lines.append(top.round(2).to_string(index=False))
    return lines


def cmd_life(args):
    from .study.duty import DutyRefused, duty_life, load_duty
    vehicle = _set_vehicle(args)
    duty = load_duty(args.duty)
    if args.csv:
        check_new_output(args.csv, "--csv", args.force, _inputs(args, vehicle) + [args.duty])
    result = duty_life(vehicle, duty)
    if result.refused is not None:
        raise DutyRefused(result.refused)
    if args.csv:
        _write_csv(result.classes, args.csv)
    if args.json:
        _emit(result.scalars(), True)
    else:
        print("\n".join(_life_lines(result, duty)))


def _design_lines(table, question, duty, target, law):
    """The ``design`` command's text: the question, then one line per value across (``law``: the vehicle's
    life law, whose life the target is held to: the B10 life under the wear law)."""
    from .study.duty import life_statement, outlasts_truck
    searched, across = question.searched, question.across
    held = "B10 life" if law == "wear" else "life"
    lines = [f"{'duty':>18}: {printable(duty.name)}",
             f"{'target':>18}: {significant(target.value)} {target.unit} (held to the {held}, {law} law)",
             f"{'searched':>18}: {searched.key} from {searched.typed(searched.values.min()):.4g} to "
             f"{searched.typed(searched.values.max()):.4g} {searched.typed_unit_or_si}"]
    for row in table.itertuples():
        head = "" if across is None else f"{across.key} = {across.typed(row.across):.4g} {across.typed_unit_or_si}: "
        value = f"{searched.key} = {searched.typed(row.value):.4g} {searched.typed_unit_or_si}"
        side = "at least" if row.feasible_side > 0 else "at most"
        margin = "" if outlasts_truck(row.life, target.unit, duty) else f" ({_signed_percent(row.margin)})"
        life = f"{held} {life_statement(row.life, target.unit, duty)}{margin}"
        if row.outcome == "boundary":
            text = f"{side} {value}: {life}, decided by {row.deciding}, plate peak {fixed(row.max_plate_temp_C)} degC"
        elif row.outcome == "all_meet":
            text = f"every value meets the duty; at the range's end {value}: {life}"
        elif row.outcome == "none_meet" and math.isfinite(row.life):
            text = f"{row.reason}; the best, {value}: {life}"
        else:
            text = row.reason
        lines.append(head + text)
    return lines


def cmd_design(args):
    from .study.design import DesignError, DesignRefused, design_boundary, duty_question, require_a_design
    from .study.duty import load_duty, parse_target
    from .study.sweep import SweepError, parse_axis
    if len(args.vary) > 2:
        raise UsageError("--vary: give one value to search, and at most one more to search it across")
    try:
        axes = [parse_axis(text) for text in args.vary]
    except SweepError as error:
        raise UsageError(str(error)) from None
    vehicle = _vehicle(args.vehicle)
    duty = load_duty(args.duty)
    target = parse_target(args.target_life, duty) if args.target_life is not None else None
    if args.csv:
        check_new_output(args.csv, "--csv", args.force, _inputs(args, vehicle) + [args.duty])
    try:
        question = duty_question(duty, axes[0], axes[1] if len(axes) > 1 else None, target)
        table = design_boundary(vehicle, question)
    except (DesignError, SweepError) as error:
        raise UsageError(str(error)) from None
    target = target or duty.target
    try:
        require_a_design(table, question)
        refusal = None
    except DesignRefused as error:
        refusal = error
    if args.csv and refusal is None:  # a failed run replaces no file
        _write_csv(table, args.csv)
    if args.json:
        _emit({"vehicle": vehicle.name, "duty": duty.name, "target": {"value": target.value, "unit": target.unit},
               "searched": axes[0].key, "across": axes[1].key if len(axes) > 1 else None,
               "rows": table.to_dict(orient="records")}, True)
    elif not args.csv:
        print("\n".join(_design_lines(table, question, duty, target, vehicle.life.law)))
    if refusal is not None:
        raise refusal


def cmd_new_duty(args):
    from .study.duty import duty_template
    if args.from_cycle is None:
        if args.name is not None or args.cycle_source is not None:
            raise UsageError("--name and --cycle-source go with --from-cycle CYCLE")
        text = duty_template()
    else:
        from .study.mission import duty_text, read_cycle
        check_output(args.out, "--out", inputs=[args.from_cycle])
        text = duty_text(read_cycle(args.from_cycle), name=args.name, cycle_source=args.cycle_source)
    _write_template(args.out, "--out", args.force, text, "clutchstudy life --vehicle VEHICLE --duty {}")


#: Width of the fleet's progress bar, characters.
BAR_WIDTH = 30


def _fleet_progress(row, done, total):
    filled = BAR_WIDTH * done // total
    print(f"\rfleet [{'#' * filled}{'.' * (BAR_WIDTH - filled)}] {done}/{total} trucks", end="" if done < total
          else "\n", file=sys.stderr, flush=True)


def _fleet_lines(run, table, replaced, out):
    """The ``fleet`` command's text: the trucks done, those without a life, the first to wear out, and the
    replacements next year."""
    from .study.fleet import first_to_wear_out
    bad = table[table["status"] != "sound"]
    lines = [f"{'trucks':>28}: {len(table)} in {printable(out)} ({run.computed} computed, {run.resumed} kept from "
             f"the file); {len(table) - len(bad)} with a life, {len(bad)} without (see status and reason)"]
    first = first_to_wear_out(table)
    if len(first):
        lines.append(f"{'first to wear out (B10)':>28}: " + "; ".join(
            f"{printable(r.truck)} {significant(r.B10_years if math.isfinite(r.B10_years) else r.life_years)} years"
            for r in first.itertuples()))
    if replaced["trucks"]:
        lines.append(f"{'replaced next year':>28}: {significant(replaced['expected_trucks'])} trucks expected "
                     f"(10/50/90 %: {replaced['q10']}, {replaced['q50']}, {replaced['q90']}) of the "
                     f"{replaced['trucks']} with a life and hours a year; "
                     f"{significant(replaced['expected_replacements'])} clutches a year")
    return lines


def cmd_fleet(args):
    from .base.outputs import check_output
    from .study.fleet import connected, fleet_replacements, input_files, lives_table, read_fleet, run_fleet
    trucks = read_fleet(args.fleet)
    if args.workers is not None:
        _count(args.workers, "--workers", 1, MAX_JOBS)
    out = check_output(args.out, "--out", [args.fleet] + input_files(trucks))
    done = []
    args.interrupted_note = lambda: (f"the {len(done)} rows finished are kept in {out}; run the command again to "
                                     f"resume" if done else "outputs left as they were")
    shown = sys.stderr.isatty()

    def finished(row, count, total):
        done.append(row)
        if shown:
            _fleet_progress(row, count, total)

    global _HAND_OVER
    _HAND_OVER = args.workers is not None
    with contextlib.ExitStack() as stack:
        try:
            client = stack.enter_context(connected(args.workers, args.scheduler))
        except OSError as error:  # distributed's timeout is one
            raise UsageError(f"--scheduler {args.scheduler}: cannot connect: {error}") from None
        run = run_fleet(trucks, out, force=args.force, client=client, on_row=finished)
    table = lives_table(run.rows)
    replaced = fleet_replacements(table)
    if args.json:
        _emit({"lives": str(out), "trucks": len(table), "computed": run.computed, "kept": run.resumed,
               "status_counts": table["status"].value_counts().to_dict(), "replacements_next_year": replaced}, True)
    else:
        print("\n".join(_fleet_lines(run, table, replaced, out)))
    bad = int((table["status"] != "sound").sum())
    if bad:
        print(f"clutchstudy fleet: {bad} of {len(table)} trucks have no life; their rows in {out} say why",
              file=sys.stderr)


def cmd_bench(args):
    from .bench import run_benchmarks
    _count(args.repeats, "--repeats", 1, MAX_REPEATS)
    figures = run_benchmarks(repeats=args.repeats)
    _emit(figures, args.json)


#: What ``--profile`` of a single launch takes: a pedal profile, or the automated clutch.
LAUNCHES = ("1", "2", "3", "automated")


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="clutchstudy", description=__doc__.split("\n")[0] + " Clutch energy, "
                                     "temperatures and life of a heavy-duty vehicle's drive-off "
                                     "(Akkurt, Anlas & Bedir 2018), reproduced.")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    def force_arg(p):
        p.add_argument("--force", action="store_true", help="replace the output FILE if it exists")

    def vehicle_arg(p):
        p.add_argument("--vehicle", required=True, metavar="FILE",
                       help="vehicle file (YAML, every quantity with its unit; see `clutchstudy new-vehicle`)")

    def set_arg(p):
        p.add_argument("--set", action="append", metavar="KEY=VALUE",
                       help="a one-off value instead of the vehicle file's: KEY a dotted number of the file (as for "
                            "sweep --vary), VALUE with its unit, e.g. --set road.grade=5%% --set vehicle.mass=30t; "
                            "repeat for more")

    p = sub.add_parser("driveoff", help="one drive-off with the slip-time iteration (Sections 2.1, 3.1)")
    vehicle_arg(p)
    p.add_argument("--profile", choices=LAUNCHES,
                   help="pedal profile: 1 constant, 2 increasing, 3 decreasing pedal speed (Fig. 6), or automated "
                        "(an AMT's clutch); default: automated where the file says driver.model: automated")
    p.add_argument("--plate-temp", type=float, metavar="CELSIUS",
                   help="pressure-plate temperature at the start, degC (default: the vehicle file's, Eq. 34)")
    p.add_argument("--json", action="store_true", help="print the results as JSON")
    p.add_argument("--csv", metavar="FILE", help="write the time series (SI units, named in each column) to FILE")
    set_arg(p)
    force_arg(p)
    p.set_defaults(func=cmd_driveoff)

    p = sub.add_parser("linear", help="the literature's linear model (Eq. 1, Section 4.1.1)")
    vehicle_arg(p)
    p.add_argument("--json", action="store_true", help="print the results as JSON")
    p.set_defaults(func=cmd_linear)

    p = sub.add_parser("cycle", help="repeated drive-offs with cooling, temperatures, life and wear (Section 4.2)")
    vehicle_arg(p)
    p.add_argument("--profile", choices=LAUNCHES,
                   help="pedal profile (1, 2 or 3) or automated; default: automated where the file says "
                        "driver.model: automated")
    p.add_argument("--drive-offs", type=int, required=True, metavar="K", help="number of drive-offs")
    p.add_argument("--interval", type=float, required=True, metavar="SECONDS",
                   help="time from one drive-off's start to the next, s")
    p.add_argument("--initial-temps", metavar="P,F,H",
                   help="plate, flywheel, housing temperatures at the start, degC (default: Eq. 34, 101,90,80)")
    p.add_argument("--json", action="store_true", help="print the results as JSON")
    p.add_argument("--csv", metavar="FILE", help="write the temperature histories (degC) to FILE")
    set_arg(p)
    force_arg(p)
    p.set_defaults(func=cmd_cycle)

    p = sub.add_parser("table1", help="Table 1 of the paper computed for a vehicle, beside the paper's values")
    vehicle_arg(p)
    fmt = p.add_mutually_exclusive_group()
    fmt.add_argument("--json", action="store_true", help="JSON")
    fmt.add_argument("--csv", action="store_true",
                     help="CSV (long form: row, quantity, paper, model, deviation, status)")
    fmt.add_argument("--markdown", action="store_true", help="Markdown (the default)")
    # The names of clutchstudy.simulation.driveoff.READINGS, spelled out so that the parser imports no model.
    p.add_argument("--reading", choices=("common_release", "fixed_point"), default="common_release",
                   help="how the paper's pedal profiles are read: common_release (the default: every profile "
                        "released over profile 1's fixed-point time, the profile only its shape) or fixed_point "
                        "(each profile at its own fixed point, the rule as printed)")
    set_arg(p)
    p.set_defaults(func=cmd_table1)

    p = sub.add_parser("calibrate", help="fit the vehicle's free parameters to the paper's targets (rewrites FILE)")
    vehicle_arg(p)
    p.add_argument("--out", metavar="CURVE",
                   help="file for the fitted life curve (default: <FILE stem>.life-curve.yaml "
                   "beside FILE); FILE's life.curve_file is pointed at it")
    force_arg(p)
    p.set_defaults(func=cmd_calibrate)

    p = sub.add_parser("book", help="execute every notebook with papermill and build the HTML book")
    p.add_argument("--vehicle", metavar="FILE",
                   help="build the whole book for this vehicle into its own folder (default: the reference truck, "
                        "into book/ and _build/html)")
    p.add_argument("--duty", metavar="FILE",
                   help="the duty the design-for-life page designs for (default the shipped construction duty); "
                        "builds into its own folder as --vehicle does")
    p.add_argument("--out", metavar="DIR", help="output folder for --vehicle (default _build/vehicles/<file stem>)")
    p.add_argument("--jobs", type=int, default=2, help="notebooks executed in parallel (default 2)")
    set_arg(p)
    p.set_defaults(func=cmd_book)

    p = sub.add_parser("new-vehicle", help="write a commented vehicle-file template")
    p.add_argument("file", metavar="FILE")
    force_arg(p)
    p.set_defaults(func=cmd_new_vehicle)

    p = sub.add_parser("import-vecto", help="write a vehicle file from a truck's VECTO job (.vecto and the "
                                            ".vveh, .veng, .vfld and .vgbx files it names)")
    p.add_argument("job", metavar="JOB", help="VECTO job file (.vecto, JSON)")
    p.add_argument("--out", required=True, metavar="FILE", help="the vehicle file to write (YAML)")
    p.add_argument("--mass", choices=("curb", "loaded", "max"), default="max",
                   help="the mass launched: curb (empty), loaded (curb + the file's Loading) or max (the maximum "
                        "laden mass, the default: VECTO's declaration files carry no loading)")
    p.add_argument("--launch-gear", default="vecto", metavar="N|vecto",
                   help="the launch gear: vecto (VECTO's start-gear rule on the file's road, the default) or a "
                        "gear's number")
    force_arg(p)
    p.set_defaults(func=cmd_import_vecto)

    p = sub.add_parser("check", help="validate a vehicle file and print derived quantities and warnings")
    p.add_argument("--vehicle", metavar="FILE", help="vehicle file (YAML); `check FILE` works too")
    p.add_argument("file", metavar="FILE", nargs="?", help=argparse.SUPPRESS)
    p.set_defaults(func=cmd_check)

    p = sub.add_parser("sweep", help="drive-offs over a grid of vehicle-file values, on the batch path (CSV out)")
    vehicle_arg(p)
    p.add_argument("--vary", action="append", required=True, metavar="KEY=START:STOP:N",
                   help="vary the vehicle-file value KEY (dotted, e.g. vehicle.mass) over N evenly spaced values "
                        "from START to STOP, both with units (e.g. vehicle.mass=10t:60t:101, road.grade=0%%:20%%:41); "
                        "repeat for a full grid")
    p.add_argument("--profile", "--profiles", metavar="P,P,...",
                   help="pedal profiles and the automated launch, e.g. 1,2,3,automated (default 1,2,3, or "
                        "automated where the file says driver.model: automated)")
    p.add_argument("--csv", metavar="FILE", help="write one row per drive-off to FILE (default: CSV on stdout)")
    force_arg(p)
    p.add_argument("--json", action="store_true", help="print the rows and the counts per status as JSON")
    p.set_defaults(func=cmd_sweep)

    p = sub.add_parser("life", help="clutch life on a duty: launch classes, their thermal steady state, the life "
                                    "against its target")
    vehicle_arg(p)
    p.add_argument("--duty", required=True, metavar="FILE",
                   help="duty file (YAML: launches, grades, payloads, temperatures, target; see clutchstudy new-duty)")
    p.add_argument("--json", action="store_true", help="print the results, every class included, as JSON")
    p.add_argument("--csv", metavar="FILE", help="write one row per launch class to FILE")
    set_arg(p)
    force_arg(p)
    p.set_defaults(func=cmd_life)

    p = sub.add_parser("design", help="the designs on the boundary of a target life on a duty: the least (or most) "
                                      "of one value that meets it, across another")
    vehicle_arg(p)
    p.add_argument("--duty", required=True, metavar="FILE", help="duty file (see clutchstudy new-duty)")
    p.add_argument("--target-life", metavar="LIFE",
                   help="life wanted, e.g. 500000km, 15000h or '5 years' (default: the duty file's target)")
    p.add_argument("--vary", action="append", required=True, metavar="KEY=START:STOP:N",
                   help="the value searched (first --vary; N values check that the life is monotone in it) and, "
                        "optionally, one to search it across (second --vary), e.g. clutch.outer_radius=180mm:230mm:7")
    p.add_argument("--json", action="store_true", help="print the boundary as JSON")
    p.add_argument("--csv", metavar="FILE", help="write one row per value across to FILE")
    force_arg(p)
    p.set_defaults(func=cmd_design)

    p = sub.add_parser("new-duty", help="write a commented duty-file template, or a duty counted from a VECTO "
                                        "driving cycle")
    p.add_argument("--out", default="duty.yaml", metavar="FILE", help="the file to write (default duty.yaml)")
    p.add_argument("--from-cycle", metavar="CYCLE", help="a VECTO driving cycle (.vdri, distance- or time-based): "
                   "the duty's launches, distance and average speed counted from it")
    p.add_argument("--name", help="the duty's name (with --from-cycle; default from the cycle's file name)")
    p.add_argument("--cycle-source", metavar="TEXT", help="how the duty's sources name the cycle, e.g. its "
                   "repository, commit and file (with --from-cycle; default its file name and SHA-256)")
    force_arg(p)
    p.set_defaults(func=cmd_new_duty)

    p = sub.add_parser("fleet", help="the clutch life of every truck of a fleet table, and the fleet's "
                                     "replacements a year (resumes an unfinished --out)")
    p.add_argument("--fleet", required=True, metavar="FLEET.csv",
                   help="fleet table (CSV): one row per truck, columns truck, vehicle (a vehicle file or a VECTO "
                        ".vecto job), duty (a duty file or a VECTO .vdri cycle), and optionally target (e.g. "
                        "'800000 km') and set (KEY=VALUE;KEY=VALUE, vehicle-file numbers or duty usage values)")
    p.add_argument("--out", required=True, metavar="LIVES.csv",
                   help="the lives file: one row per truck, appended as each is done; an existing one of the same "
                        "fleet is resumed (only the trucks it lacks are computed)")
    where = p.add_mutually_exclusive_group()
    where.add_argument("--workers", type=int, metavar="N",
                       help="run the trucks on a local dask.distributed cluster of N worker processes")
    where.add_argument("--scheduler", metavar="ADDRESS",
                       help="run the trucks on the dask.distributed cluster at ADDRESS (e.g. tcp://host:8786); its "
                            "workers need clutchstudy installed and the fleet's files at the same paths")
    p.add_argument("--json", action="store_true", help="print the summary as JSON")
    p.add_argument("--force", action="store_true",
                   help="compute every truck again: the lives file is replaced when the first truck is done")
    p.set_defaults(func=cmd_fleet)

    p = sub.add_parser("bench", help="time the model against a solve_ivp baseline (prints figures)")
    p.add_argument("--json", action="store_true", help="print the figures as JSON")
    p.add_argument("--repeats", type=int, default=21,
                   help="timed repetitions of a drive-off (default 21); the other timings repeat fewer times. "
                   "Each timing is reported as its best and its median")
    p.set_defaults(func=cmd_bench)
    return parser


def _terminate(signum, frame):
    # Once only: where the exception cannot propagate (a callback from compiled code swallows it),
    # a second SIGTERM then ends the process at once.
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    raise Terminated()


def _check_working_folder():
    """Refuse to run in a working folder that was deleted (relative paths and some imports need it)."""
    try:
        os.getcwd()
    except OSError as error:
        raise UsageError(f"the working folder cannot be read ({error.strerror}): it was deleted or moved; "
                         "change to an existing folder") from None


class StdoutError(OSError):
    """Standard output cannot be written: a closed pipe (``| head``: exit 0), a full disk (exit 2)."""


class _CheckedStdout:
    """Standard output whose write errors are :class:`StdoutError`, told apart from the files a command writes."""

    def __init__(self, stream):
        self._stream = stream

    def write(self, text):
        try:
            return self._stream.write(text)
        except OSError as error:
            raise StdoutError(error.errno, error.strerror) from None

    def flush(self):
        try:
            self._stream.flush()
        except OSError as error:
            raise StdoutError(error.errno, error.strerror) from None

    def __getattr__(self, name):
        return getattr(self._stream, name)


def _silence_stdout():
    """Point standard output at the null device: what is still buffered can then never fail at exit."""
    try:
        null = os.open(os.devnull, os.O_WRONLY)
        os.dup2(null, sys.stdout.fileno())
        os.close(null)
    except (OSError, ValueError, AttributeError):  # not a real file (captured in tests)
        pass


#: The exceptions of expected failures, by module, with their exit code and the start of their message.
#: A command raises one only from a module it imported, so only imported modules are looked in: a
#: command that needs neither the book nor scipy's optimiser does not wait for them to load.
EXPECTED_FAILURES = (
    ("clutchstudy.vehicles.vehicle", "VehicleFileError", EXIT_INVALID, "invalid input: "),
    ("clutchstudy.vehicles.vecto", "VectoJobError", EXIT_INVALID, "invalid input: "),
    ("clutchstudy.base.units", "QuantityError", EXIT_INVALID, "invalid input: "),
    ("clutchstudy.study.mission", "CycleFileError", EXIT_INVALID, "invalid input: "),
    ("clutchstudy.study.fleet", "FleetTableError", EXIT_INVALID, "invalid input: "),
    ("clutchstudy.physics.life", "LifeCurveError", EXIT_INVALID, "invalid input: "),
    ("clutchstudy.physics.life", "LifeCurveRangeError", EXIT_INVALID, "invalid input: "),
    ("clutchstudy.simulation.cycle", "CycleError", EXIT_INVALID, "invalid input: "),
    ("clutchstudy.base.outputs", "OutputError", EXIT_INVALID, "invalid input: "),
    ("clutchstudy.publishing.book", "BookOutputError", EXIT_INVALID, "invalid input: "),
    ("clutchstudy.publishing.book", "BookInputError", EXIT_INVALID, "invalid input: "),
    ("clutchstudy.study.calibration", "CalibrationError", EXIT_INVALID, "invalid input: "),
    ("clutchstudy.simulation.driveoff", "LaunchError", EXIT_LAUNCH, "the vehicle cannot launch: "),
    ("clutchstudy.simulation.driveoff", "UnsoundResult", EXIT_LAUNCH, "not sound: "),
    ("clutchstudy.study.duty", "DutyRefused", EXIT_LAUNCH, "no life on this duty: "),
    ("clutchstudy.study.design", "DesignRefused", EXIT_LAUNCH, "no design meets the duty: "),
    ("clutchstudy.cli", "NumericalFailure", EXIT_NUMERICAL, "no answer: "),
    ("clutchstudy.publishing.book", "BookBuildError", EXIT_BUILD, ""),
)


def _expected(error):
    """(exit code, message prefix) of an expected failure, or None."""
    for module, name, code, prefix in EXPECTED_FAILURES:
        if module in sys.modules and isinstance(error, getattr(sys.modules[module], name)):
            return code, prefix
    return None


#: Whether the command has started something of its own to end on its way out (a local cluster's workers):
#: from then on a signal is handed to the main thread, as once an output is being written.
_HAND_OVER = False


class SignalWatch:
    """SIGINT and SIGTERM taken by a thread while a command runs (see the module's docstring).

    Used as a context manager from the main thread.  On a signal before the
    command has begun to write an output, it prints the command's one line
    and ends the process with the signal's exit code; after, it raises the
    signal's exception in the main thread, whose handlers remove temporary
    files and report.
    """

    SIGNALS = {signal.SIGINT, signal.SIGTERM}
    _STOP = signal.SIGUSR1  #: sent by the main thread to end the watch

    def __init__(self, command: str):
        self.command = command
        self._thread = threading.Thread(target=self._watch, name="clutchstudy-signals", daemon=True)

    def __enter__(self):
        # Blocked here, before the thread starts, so that the thread inherits the mask and sigwait sees them.
        signal.pthread_sigmask(signal.SIG_BLOCK, self.SIGNALS | {self._STOP})
        self._thread.start()
        return self

    def __exit__(self, *exc):
        if self._thread.is_alive():  # not when it has handed a signal to the main thread
            signal.pthread_kill(self._thread.ident, self._STOP)
        self._thread.join()
        # A signal that came after the watch ended is pending: delivered here, to the main thread's handler.
        signal.pthread_sigmask(signal.SIG_UNBLOCK, self.SIGNALS | {self._STOP})
        return False

    def _watch(self):
        received = signal.sigwait(self.SIGNALS | {self._STOP})
        if received == self._STOP:
            return
        if writes_begun() or _HAND_OVER:
            _thread.interrupt_main(received)  # the main thread's handler raises KeyboardInterrupt or Terminated
            return
        interrupted = received == signal.SIGINT
        message = "interrupted" if interrupted else "terminated (SIGTERM)"
        sys.stderr.write(f"clutchstudy {self.command}: {message}; outputs left as they were\n")
        sys.stderr.flush()
        os._exit(EXIT_INTERRUPTED if interrupted else EXIT_TERMINATED)


def _run(args) -> int:
    """Run one parsed command; its expected failures become an exit code and one line on stderr."""
    try:
        args.func(args)
        sys.stdout.flush()  # a full disk or a closed pipe is reported here, not at exit
    except Exception as error:
        expected = _expected(error)
        if expected is None:
            raise
        code, prefix = expected
        return _fail(args, f"{prefix}{error}", code)
    return EXIT_OK


def _signal_behind(error):
    """The KeyboardInterrupt or :class:`Terminated` in ``error``'s chain of causes, or None."""
    seen = set()
    while error is not None and id(error) not in seen:
        if isinstance(error, (KeyboardInterrupt, Terminated)):
            return error
        seen.add(id(error))
        error = error.__cause__ or error.__context__
    return None


def _interrupted(args, signalled):
    # a command that keeps what it finished (fleet: the rows written) says so instead
    left = getattr(args, "interrupted_note", lambda: "outputs left as they were")()
    if isinstance(signalled, Terminated):
        return _fail(args, f"terminated (SIGTERM); {left}", EXIT_TERMINATED)
    return _fail(args, f"interrupted; {left}", EXIT_INTERRUPTED)


def _fail(args, message, code):
    # a file's name or text quoted in the message reaches the terminal with its control characters escaped
    text = "\n".join(printable(line) for line in f"clutchstudy {args.command}: {message}".split("\n"))
    print(text, file=sys.stderr)
    return code


def entry_point():
    """The ``clutchstudy`` command: :func:`main` on the process's arguments, then exit with its code."""
    code = main()
    # The command has finished and settled its outputs: a Ctrl-C or SIGTERM from here on would only
    # replace its exit code with the signal's, so the process's last instructions ignore them.
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_IGN)
    sys.exit(code)


def main(argv=None) -> int:
    """The command line: parse ``argv`` (default ``sys.argv[1:]``), run the command, return the exit code."""
    for stream in (sys.stdout, sys.stderr):
        if hasattr(stream, "reconfigure"):  # an encoding without '–' or 'ü' (PYTHONIOENCODING=ascii) escapes them
            stream.reconfigure(errors="backslashreplace")
    args = build_parser().parse_args(argv)
    global _HAND_OVER
    _HAND_OVER = False
    in_main_thread = threading.current_thread() is threading.main_thread()  # signal handlers live there only
    previous = signal.signal(signal.SIGTERM, _terminate) if in_main_thread else None
    stdout, sys.stdout = sys.stdout, _CheckedStdout(sys.stdout)
    try:
        _check_working_folder()
        if not in_main_thread or args.command == "book":
            return _run(args)
        with SignalWatch(args.command):
            return _run(args)
    except UsageError as error:
        return _fail(args, f"invalid input: {error}", EXIT_INVALID)
    except StdoutError as error:
        sys.stdout = stdout
        _silence_stdout()
        if error.errno == errno.EPIPE:  # the reader has what it wanted (| head): the end of the output
            return EXIT_OK
        return _fail(args, f"invalid input: cannot write the standard output: {error.strerror}", EXIT_INVALID)
    except (KeyboardInterrupt, Terminated) as signalled:
        return _interrupted(args, signalled)
    except Exception as error:
        # A signal whose exception surfaced inside compiled code comes back wrapped: numba's dispatcher
        # reports "returned a result with an exception set", a SystemError caused by it.
        signalled = _signal_behind(error)
        if signalled is None:
            raise
        return _interrupted(args, signalled)
    finally:
        sys.stdout = stdout
        if in_main_thread:
            signal.signal(signal.SIGTERM, previous)
