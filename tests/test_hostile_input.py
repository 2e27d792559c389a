"""Hostile input: malformed files, hostile paths and failing writes, with the loader's and the CLI's cases.

Every reproducer runs the command line in a process of its own, in a folder
of its own that starts with ``v.yaml`` (a copy of the reference truck's file)
and whatever the case adds.  Each must exit with the promised code, print one
line on stderr and no traceback, end within :data:`HANG_BOUND` seconds
(a hang is killed and fails the test), and leave every file it did not
create as it was: names, bytes and permissions.

The cases that need no environment of their own run in processes forked from
one that has imported the package already (:func:`run`), so that the bound
measures the command, not the interpreter's start; the signal, pipe,
encoding and environment cases start a real ``python -m clutchstudy``
(:func:`run_fresh`), whose bound adds the measured start-up time.
"""
from __future__ import annotations

import multiprocessing
import os
import re
import shutil
import signal
import stat
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml

REPO = Path(__file__).resolve().parents[1]
REFERENCE = REPO / "data" / "vehicles" / "reference-truck.yaml"
REFERENCE_TEXT = REFERENCE.read_text(encoding="utf-8")

#: Longest a failing command may take, s: anything longer counts as a hang.
HANG_BOUND = 10.0
#: Longest a command that runs the model may take, s (the first run after an edit compiles its kernels).
COMPUTE_BOUND = 600.0

#: A name longer than any file system allows (255 bytes).
LONG = "x" * 300


# --------------------------------------------------------------------------- running the command line

def _child(argv, folder, out_path, err_path):
    """Run ``clutchstudy argv`` in ``folder`` with stdout and stderr in files; exit with its code."""
    os.chdir(folder)
    for fd, path in ((1, out_path), (2, err_path)):
        handle = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o600)
        os.dup2(handle, fd)
        os.close(handle)
    sys.stdout = open(1, "w", encoding="utf-8", closefd=False)
    sys.stderr = open(2, "w", encoding="utf-8", closefd=False)
    from clutchstudy.cli import main
    code = main(argv)
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(code)


@pytest.fixture(scope="module")
def forks():
    """A fork server that has imported the package: each case is a fresh process without the start-up."""
    context = multiprocessing.get_context("forkserver")
    context.set_forkserver_preload(["clutchstudy.cli", "clutchstudy.simulation.driveoff", "clutchstudy.study.sweep",
                                    "clutchstudy.study.calibration", "clutchstudy.publishing.book",
                                    "clutchstudy.study.checks"])
    return context


class Outcome:
    def __init__(self, code, out, err, seconds):
        self.code, self.out, self.err, self.seconds = code, out, err, seconds

    def __repr__(self):
        return f"Outcome(code={self.code}, {self.seconds:.1f} s, err={self.err!r})"


def run(forks, folder, *argv, bound=HANG_BOUND):
    """``clutchstudy argv`` in ``folder``, in a process forked from :func:`forks`; killed after ``bound`` s."""
    logs = folder.parent / f".{folder.name}-logs"
    logs.mkdir(exist_ok=True)
    out, err = logs / "out", logs / "err"
    process = forks.Process(target=_child, args=([str(a) for a in argv], str(folder), str(out), str(err)))
    start = time.monotonic()
    process.start()
    process.join(bound)
    seconds = time.monotonic() - start
    if process.is_alive():
        process.kill()
        process.join()
        pytest.fail(f"clutchstudy {' '.join(map(str, argv))}: still running after {bound:g} s (a hang)")
    return Outcome(process.exitcode, out.read_text(errors="replace"), err.read_text(errors="replace"), seconds)


@pytest.fixture(scope="module")
def start_up():
    """Seconds a fresh interpreter takes to import the command line and the model (added to the bound)."""
    start = time.monotonic()
    subprocess.run([sys.executable, "-c",
                    "import clutchstudy.cli, clutchstudy.simulation.driveoff, clutchstudy.study.sweep"],
                   check=True, timeout=300)
    return time.monotonic() - start


def run_fresh(start_up, folder, *argv, env=None, bound=HANG_BOUND):
    """``python -m clutchstudy argv`` in ``folder`` as a new interpreter; the bound adds :func:`start_up`."""
    environment = dict(os.environ, **(env or {}))
    bound += 2 * start_up
    start = time.monotonic()
    try:
        # read back in the encoding the command was told to write
        done = subprocess.run([sys.executable, "-m", "clutchstudy", *map(str, argv)], cwd=folder,
                              env=environment, capture_output=True, timeout=bound,
                              encoding=environment.get("PYTHONIOENCODING", "utf-8"))
    except subprocess.TimeoutExpired:
        pytest.fail(f"clutchstudy {' '.join(map(str, argv))}: still running after {bound:.0f} s (a hang)")
    return Outcome(done.returncode, done.stdout, done.stderr, time.monotonic() - start)


def snapshot(folder):
    """Every file and folder under ``folder``: kind, permissions and bytes."""
    found = {}
    for path in sorted(Path(folder).rglob("*")):
        info = path.lstat()
        content = path.read_bytes() if stat.S_ISREG(info.st_mode) else None
        found[str(path.relative_to(folder))] = (stat.S_IFMT(info.st_mode), stat.S_IMODE(info.st_mode), content)
    return found


def refused(outcome, code, *fragments):
    """The promised exit code, one line on stderr naming ``fragments``, no traceback."""
    lines = outcome.err.strip().splitlines()
    assert outcome.code == code, outcome
    assert len(lines) == 1 and lines[0].startswith("clutchstudy "), outcome
    assert "Traceback" not in outcome.err, outcome
    for fragment in fragments:
        assert fragment in lines[0], (fragment, outcome)


@pytest.fixture
def folder(tmp_path):
    """A folder of its own holding ``v.yaml``, the reference truck's file."""
    work = tmp_path / "case"
    work.mkdir()
    (work / "v.yaml").write_text(REFERENCE_TEXT, encoding="utf-8")
    return work


def edit(folder, old, new, name="v.yaml"):
    """Replace the first line matching the regex ``old`` in the folder's file (``new`` is literal)."""
    path = folder / name
    text, count = re.subn(old, lambda m: new, path.read_text(encoding="utf-8"), count=1, flags=re.M)
    assert count == 1, old
    path.write_text(text, encoding="utf-8")


def own_curve(folder, points=None, life_unit="h"):
    """Give ``v.yaml`` a life curve of its own, ``curve.yaml`` (the reference curve, or ``points``)."""
    from clutchstudy.vehicles.vehicle import REFERENCE_LIFE_CURVE
    document = yaml.safe_load(REFERENCE_LIFE_CURVE.read_text(encoding="utf-8"))
    document["life_unit"] = life_unit
    text = yaml.safe_dump(document, sort_keys=False)
    if points is not None:
        text = re.sub(r"(?s)points:.*", lambda m: f"points: {points}\n", text)
    (folder / "curve.yaml").write_text(text, encoding="utf-8")
    edit(folder, r"^  curve_file:.*$", "  curve_file: curve.yaml")


def replay(forks, folder, argv, code, *fragments, bound=HANG_BOUND):
    """Run a case and check it: code, one line, no traceback, no hang, every file as it was."""
    before = snapshot(folder)
    outcome = run(forks, folder, *argv, bound=bound)
    refused(outcome, code, *fragments)
    assert snapshot(folder) == before, "files changed"
    return outcome


SWEEP = ["sweep", "--vehicle", "v.yaml", "--vary", "vehicle.mass=40t:50t:2", "--profile", "1"]


# --------------------------------------------------------------------------- 1. outputs

def test_sweep_csv_onto_the_vehicle_file(forks, folder):
    replay(forks, folder, [*SWEEP, "--csv", "v.yaml"], 2, "is an input of this command")


def test_sweep_csv_onto_the_life_curve(forks, folder):
    own_curve(folder)
    replay(forks, folder, [*SWEEP, "--csv", "curve.yaml"], 2, "is an input of this command")


def test_sweep_csv_onto_a_fifo(forks, folder):
    os.mkfifo(folder / "fifo")
    replay(forks, folder, [*SWEEP, "--csv", "fifo"], 2, "not a regular file")


def test_sweep_csv_onto_a_character_device(forks, folder):
    outcome = run(forks, folder, *SWEEP, "--csv", "/dev/null")
    refused(outcome, 2, "not a regular file")
    assert stat.S_ISCHR(os.stat("/dev/null").st_mode)


def test_sweep_csv_onto_a_folder_or_into_a_missing_one_before_any_work(forks, folder):
    (folder / "out").mkdir()
    big = [*SWEEP[:4], "vehicle.mass=10t:60t:3000", "--profile", "1,2,3"]  # 9000 drive-offs: a minute's work
    assert replay(forks, folder, [*big, "--csv", "out"], 2, "is a folder").seconds < HANG_BOUND
    replay(forks, folder, [*big, "--csv", "no/such/out.csv"], 2, "does not exist")


@pytest.mark.parametrize("argv", [
    ["driveoff", "--vehicle", "v.yaml", "--profile", "1", "--csv", LONG],
    ["cycle", "--vehicle", "v.yaml", "--profile", "1", "--drive-offs", "2", "--interval", "60", "--csv", LONG],
    [*SWEEP, "--csv", LONG],
    ["new-vehicle", LONG],
    ["new-vehicle", f"{LONG}/v.yaml"],
    ["book", "--vehicle", "v.yaml", "--out", LONG],
    ["calibrate", "--vehicle", "v.yaml", "--out", LONG],
], ids=["driveoff", "cycle", "sweep", "new-vehicle", "new-vehicle-folder", "book", "calibrate"])
def test_names_too_long_for_the_file_system(forks, folder, argv):
    replay(forks, folder, argv, 2, "at most 255")


def test_an_existing_private_output_keeps_its_permissions(forks, folder):
    out = folder / "run.csv"
    out.write_text("old\n")
    out.chmod(0o600)
    outcome = run(forks, folder, "driveoff", "--vehicle", "v.yaml", "--profile", "1", "--csv", "run.csv",
                  "--force", bound=COMPUTE_BOUND)
    assert outcome.code == 0, outcome
    assert stat.S_IMODE(out.stat().st_mode) == 0o600
    assert out.read_text().startswith("t_s") or "," in out.read_text().splitlines()[0]


#: Every command that writes a file the user names, onto an existing file without --force.
DUTY = REPO / "data" / "duties" / "regional-delivery.yaml"
OVERWRITES = [
    ["driveoff", "--vehicle", "v.yaml", "--profile", "1", "--csv", "notes.txt"],
    ["cycle", "--vehicle", "v.yaml", "--profile", "1", "--drive-offs", "2", "--interval", "60", "--csv", "notes.txt"],
    [*SWEEP, "--csv", "notes.txt"],
    ["life", "--vehicle", "v.yaml", "--duty", DUTY, "--csv", "notes.txt"],
    ["design", "--vehicle", "v.yaml", "--duty", DUTY, "--vary", "clutch.outer_radius=170mm:230mm:3", "--csv",
     "notes.txt"],
    ["new-duty", "--out", "notes.txt"],
    ["new-vehicle", "notes.txt"],
]


@pytest.mark.parametrize("argv", OVERWRITES, ids=[argv[0] for argv in OVERWRITES])
def test_one_overwrite_rule_for_every_output(forks, folder, argv):
    """An unrelated file is replaced by no command without --force, and refused before any work."""
    (folder / "notes.txt").write_text("my notes\n")
    replay(forks, folder, argv, 2, "notes.txt: exists", "--force")


# --------------------------------------------------------------------------- 2. units

#: Units that would hang pint or pass as plain numbers: (line, its replacement, what the message says).
UNIT_CASES = [
    (r"^  outer_radius:.*$", "  outer_radius: 215 mm**9**9**9", "exponent"),
    (r"^  outer_radius:.*$", "  outer_radius: 215 mm**(2**2**2**2**2)", "exponent"),
    (r"^  mass:.*$", "  mass: 51.9 t*rad", "angle"),
    (r"^  friction_coefficient:.*$", "  friction_coefficient: 17 deg", "angle"),
    (r"^  grade:.*$", "  grade: 1200 %%", "'%' is a unit only on its own"),
    (r"^  outer_radius:.*$", "  outer_radius: 215 m^-99", "exponent"),
]


def test_a_life_unit_that_would_hang(forks, folder):
    own_curve(folder, life_unit="h**9**9**9")
    replay(forks, folder, ["check", "v.yaml"], 2, "life_unit", "exponent")


def test_a_vary_value_that_would_hang(forks, folder):
    replay(forks, folder, ["sweep", "--vehicle", "v.yaml", "--vary", "vehicle.mass=40t**9**9**9:50t:2"], 2,
           "--vary vehicle.mass", "exponent")


def test_a_typographic_unit_is_read(forks, folder):
    edit(folder, r"^  inertia:.*$", "  inertia: 5.15 kg·m²")
    edit(folder, r"^  launch_acceleration:.*$", "  launch_acceleration: 2.0 m/s²")
    outcome = run(forks, folder, "check", "v.yaml")
    assert outcome.code == 0 and "Traceback" not in outcome.err, outcome


def test_a_grade_in_degrees_is_its_tangent():
    import math

    from clutchstudy.vehicles.vehicle import validate_value
    assert validate_value("road.grade", "12 deg") == pytest.approx(math.tan(math.radians(12)), rel=1e-12)
    assert validate_value("road.grade", "12 %") == pytest.approx(0.12)


def test_a_grade_in_degrees_in_a_vehicle_file_is_its_tangent(folder):
    import math

    from clutchstudy.vehicles.vehicle import load_vehicle
    edit(folder, r"^  grade:.*$", "  grade: 12 deg")
    assert load_vehicle(folder / "v.yaml").road.grade == pytest.approx(math.tan(math.radians(12)), rel=1e-12)


# --------------------------------------------------------------------------- 3. markup and escape sequences

HOSTILE_NAME = "Medium truck <img src=x onerror=alert(1)> <script>alert(2)</script> \x1b[2J\x1b[31mred ü"


def test_check_shows_escape_sequences_as_text(forks, folder):
    edit(folder, r"^name:.*$", "name: " + yaml.safe_dump(HOSTILE_NAME, default_style='"', width=1000).strip())
    outcome = run(forks, folder, "check", "v.yaml")
    assert outcome.code == 0, outcome
    assert "\x1b" not in outcome.out and "\\x1b[2J" in outcome.out
    assert "<script>alert(2)</script>" in outcome.out  # a terminal shows markup as text anyway


def test_a_file_name_with_escape_sequences_is_shown_as_text(forks, folder):
    outcome = replay(forks, folder, ["check", "missing\x1b[2J\x1b[31m.yaml"], 2, "file not found")
    assert "\x1b" not in outcome.err and "\\x1b[2J" in outcome.err


def test_life_shows_a_duty_name_with_escape_sequences_as_text(forks, folder):
    duty = DUTY.read_text(encoding="utf-8")
    duty = re.sub(r"(?m)^name:.*$", lambda m: "name: " + yaml.safe_dump(HOSTILE_NAME, default_style='"',
                                                                        width=1000).strip(), duty, count=1)
    (folder / "d.yaml").write_text(duty, encoding="utf-8")
    outcome = run(forks, folder, "life", "--vehicle", "v.yaml", "--duty", "d.yaml", bound=COMPUTE_BOUND)
    assert outcome.code == 0, outcome
    assert "\x1b" not in outcome.out and "\\x1b[2J" in outcome.out


def _render(markdown):
    """HTML of MyST Markdown, as the book renders it (docutils, with the book's fence extension)."""
    from docutils.core import publish_string
    from myst_parser.parsers.docutils_ import Parser
    return publish_string(markdown, parser=Parser(), writer_name="html5",
                          settings_overrides={"myst_enable_extensions": ["colon_fence", "dollarmath"],
                                              "output_encoding": "unicode", "line_length_limit": 10**8,
                                              "report_level": 5})


def test_a_page_shows_markup_from_the_vehicle_file_as_text(folder):
    from clutchstudy import report
    name = HOSTILE_NAME + "\n:::{raw} html\n<b>injected</b>\n:::"
    edit(folder, r"^name:.*$", "name: " + yaml.safe_dump(name, default_style='"', width=1000).strip())
    page = _render(report.vehicle_banner(str(folder / "v.yaml"), "intro.ipynb"))
    rows = report.markdown_table(__import__("pandas").DataFrame(
        {"note": ["<img src=x onerror=alert(3)>", "`code` <script>alert(4)</script>"]}, index=["a", "b"]))
    page += _render(rows) + _render(report.markdown_text("a note <img src=x onerror=alert(5)> `x` *y*"))
    assert not re.search(r"<(img|script|b)\b", page), page
    for text in ("&lt;img src=x onerror=alert(1)&gt;", "&lt;script&gt;alert(2)&lt;/script&gt;", "\\x1b[31mred",
                 "&lt;img src=x onerror=alert(3)&gt;", "&lt;script&gt;alert(4)&lt;/",
                 "&lt;img src=x onerror=alert(5)&gt; `x` *y*"):
        assert text in page, text
    assert "\x1b" not in page


# --------------------------------------------------------------------------- 4. calibrate

def _calibrate(forks, folder, *extra, code=2, fragments=(), bound=HANG_BOUND):
    return replay(forks, folder, ["calibrate", "--vehicle", "v.yaml", *extra], code, *fragments, bound=bound)


def test_calibrate_refuses_a_block_calibrated_list(forks, folder):
    edit(folder, r"^calibrated:.*$", "calibrated:\n  - driver.launch_speed\n  - vehicle.mass")
    _calibrate(forks, folder, fragments=["two-space", "nothing was written"])


def test_calibrate_refuses_a_flow_life_section(forks, folder):
    text = (folder / "v.yaml").read_text()
    text = re.sub(r"(?ms)^life:\n(?:  .*\n)+", "life: {curve_file: reference, rivet_allowance: 1.5 mm, "
                  "extrapolate: true}\n", text)
    (folder / "v.yaml").write_text(text)
    _calibrate(forks, folder, fragments=["life", "nothing was written"])


def test_calibrate_refuses_four_space_indentation(forks, folder):
    text = re.sub(r"(?m)^( +)", lambda m: m.group(1) * 2, (folder / "v.yaml").read_text())
    (folder / "v.yaml").write_text(text)
    _calibrate(forks, folder, fragments=["two-space", "nothing was written"])


def test_calibrate_report_cannot_be_the_curve(forks, folder):
    _calibrate(forks, folder, "--out", "v.calibration.yaml", fragments=["the calibration report"])


def test_calibrate_out_keeps_an_existing_file_without_force(forks, folder):
    (folder / "my-curve.yaml").write_text("a curve fitted earlier\n")
    _calibrate(forks, folder, "--out", "my-curve.yaml", fragments=["exists", "--force"])
    assert (folder / "my-curve.yaml").read_text() == "a curve fitted earlier\n"


def test_calibrate_without_a_mass_that_fits(forks, folder):
    edit(folder, r"^  gear_ratio:.*$", "  gear_ratio: 30")
    _calibrate(forks, folder, fragments=["vehicle.mass", "nothing was written"], bound=COMPUTE_BOUND)


@pytest.mark.skipif(os.geteuid() == 0, reason="root writes into read-only folders")
def test_calibrate_in_a_read_only_folder(forks, folder):
    folder.chmod(0o555)
    try:
        _calibrate(forks, folder, fragments=["cannot write"])
    finally:
        folder.chmod(0o755)


def test_calibrate_refuses_its_own_residuals_beyond_tolerance(forks, folder):
    """The cooling conductance is not fitted: at 10 W/K the plate temperatures miss by 15 % and 4 %."""
    edit(folder, r"^thermal:.*$", "thermal:\n  plate_conductance_cooling: 10 W/K")
    before = snapshot(folder)
    outcome = run(forks, folder, "calibrate", "--vehicle", "v.yaml", bound=COMPUTE_BOUND)  # a whole fit
    refused(outcome, 2, "misses", "nothing was written")
    assert snapshot(folder) == before


def test_write_together_keeps_permissions_and_leaves_nothing_on_failure(tmp_path):
    from clutchstudy.base.outputs import write_together
    first, second = tmp_path / "a.yaml", tmp_path / "b.yaml"
    first.write_text("a\n")
    first.chmod(0o600)

    def fail(tmp):
        raise OSError("disk full")
    with pytest.raises(OSError):
        write_together([(first, lambda tmp: Path(tmp).write_text("new a\n")), (second, fail)])
    assert first.read_text() == "a\n" and sorted(p.name for p in tmp_path.iterdir()) == ["a.yaml"]
    write_together([(first, lambda tmp: Path(tmp).write_text("new a\n")),
                    (second, lambda tmp: Path(tmp).write_text("b\n"))])
    assert first.read_text() == "new a\n" and stat.S_IMODE(first.stat().st_mode) == 0o600


# --------------------------------------------------------------------------- 5. bounds

@pytest.mark.parametrize("vary, fragment", [
    (["vehicle.mass=10t:60t:10000000"], "to 100,000"),
    (["vehicle.mass=10t:60t:10000", "road.grade=0%:20%:10000"], "300,000,000 drive-offs"),
    (["vehicle.mass=10t:60t:99999999999999999999999"], "to 100,000"),
    (["thermal.plate_mass=1e-300kg:1e-300kg:1"], "within a factor of 1000"),
    (["thermal.plate_specific_heat=1e-300J/(kg*K):1e-300J/(kg*K):1"], "within a factor of 1000"),
    (["engine.idle_speed=1e-300rpm:1e-300rpm:1"], "within a factor of 1000"),
    (["vehicle.mass=40t:50t:2", "vehicle.mass=30t:35t:2"], "given 2 times"),
])
def test_sweep_bounds(forks, folder, vary, fragment):
    argv = ["sweep", "--vehicle", "v.yaml"] + [item for text in vary for item in ("--vary", text)]
    replay(forks, folder, argv, 2, fragment)


#: Values beyond the file's bounds, as :data:`UNIT_CASES`.
BOUND_CASES = [
    (r"^  driven_axles:.*$", "  driven_axles: 100000", "between 1 and 4"),
    (r"^  faces:.*$", "  faces: " + "9" * 401, "between 2 and 8"),
    (r"^  faces:.*$", "  faces: 3", "an even number"),
    (r"^  driven_wheels:.*$", "  driven_wheels: 010", "YAML 1.1"),
    (r"^  faces:.*$", "  faces: 1:00", "YAML 1.1"),
    (r"^  inner_radius:.*$", "  inner_radius: 214.9999 mm", "a facing at least 10% of the outer radius"),
    (r"^calibrated:.*$", "calibrated: [sources, name]", "no such number"),
]


@pytest.mark.parametrize("line, value, fragment", UNIT_CASES + BOUND_CASES)
def test_file_values_refused(forks, folder, line, value, fragment):
    edit(folder, line, value)
    replay(forks, folder, ["check", "v.yaml"], 2, fragment)


@pytest.mark.parametrize("points, fragment", [
    ("[[1.8, 54], [1.8000000000000003, 0.2]]", "at least 1% apart"),
    ("[[1.8, 54], [" + "9" * 401 + ", 0.2]]", "positive finite"),
])
def test_life_curve_bounds(forks, folder, points, fragment):
    own_curve(folder, points=points)
    replay(forks, folder, ["check", "v.yaml"], 2, fragment)


def test_a_life_curve_that_is_a_symlink_loop(forks, folder):
    (folder / "loop.yaml").symlink_to("loop.yaml")
    edit(folder, r"^  curve_file:.*$", "  curve_file: loop.yaml")
    replay(forks, folder, ["check", "v.yaml"], 2, "life.curve_file")


# --------------------------------------------------------------------------- 6. exit codes of book

def test_book_exits_2_for_an_invalid_or_missing_vehicle(forks, folder):
    edit(folder, r"^  mass:.*$", "  mass: -5 t")
    replay(forks, folder, ["book", "--vehicle", "v.yaml", "--out", "site"], 2, "vehicle.mass")
    replay(forks, folder, ["book", "--vehicle", "missing.yaml", "--out", "site"], 2, "file not found")


def test_book_exits_3_for_a_vehicle_that_cannot_launch(forks, folder):
    edit(folder, r"^  grade:.*$", "  grade: 50 %")
    replay(forks, folder, ["book", "--vehicle", "v.yaml", "--out", "site"], 3, "cannot launch", bound=COMPUTE_BOUND)


# --------------------------------------------------------------------------- 7. signals, pipes, encodings, environment

def test_sweep_into_a_pipe_closed_early(start_up, folder):
    """As `sweep ... | head -c 10` once head has its bytes: the reading end is closed before the rows come,
    and the command ends quietly, exit 0, as Unix tools do."""
    before = snapshot(folder)
    process = subprocess.Popen([sys.executable, "-m", "clutchstudy", *SWEEP], cwd=folder,
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    process.stdout.close()
    try:
        err = process.stderr.read().decode()
        code = process.wait(timeout=COMPUTE_BOUND)
    except subprocess.TimeoutExpired:
        process.kill()
        pytest.fail("sweep into a closed pipe: a hang")
    assert code == 0 and "Traceback" not in err and "Broken pipe" not in err, (code, err)
    assert snapshot(folder) == before


def test_standard_output_on_a_full_disk(start_up, folder):
    with open("/dev/full", "w") as full:
        done = subprocess.run([sys.executable, "-m", "clutchstudy", "linear", "--vehicle", "v.yaml"], cwd=folder,
                              stdout=full, stderr=subprocess.PIPE, text=True, timeout=HANG_BOUND + 2 * start_up)
    refused(Outcome(done.returncode, "", done.stderr, 0), 2, "No space left on device")


def _wait_for_library(process, name, bound):
    """Wait until ``process`` has loaded the shared library ``name`` (seen in /proc/PID/maps)."""
    deadline = time.monotonic() + bound
    while time.monotonic() < deadline and process.poll() is None:
        try:
            if name in Path(f"/proc/{process.pid}/maps").read_text():
                return
        except OSError:
            pass
        time.sleep(0.005)
    pytest.fail(f"the command never loaded {name}")


@pytest.mark.skipif(not Path("/proc/self/maps").exists(), reason="needs /proc to see what a process has loaded")
@pytest.mark.parametrize("signum, library, delay, code, message", [
    (signal.SIGINT, "_multiarray_umath", 0.0, 130, "interrupted"),  # while numpy loads, before any command
    (signal.SIGINT, "llvmlite", 0.0, 130, "interrupted"),  # while numba loads
    (signal.SIGINT, "llvmlite", 1.0, 130, "interrupted"),  # while numba loads the compiled kernels
    (signal.SIGINT, "llvmlite", 2.0, 130, "interrupted"),  # while the kernels load or the model runs
    (signal.SIGINT, "llvmlite", 3.0, 130, "interrupted"),
    (signal.SIGTERM, "_multiarray_umath", 0.0, 143, "terminated"),
    (signal.SIGTERM, "llvmlite", 1.0, 143, "terminated"),
    (signal.SIGTERM, "llvmlite", 3.0, 143, "terminated"),
])
def test_signals_at_any_moment(start_up, folder, signum, library, delay, code, message):
    """Ctrl-C or SIGTERM during a sweep that writes a CSV, from the moment the package loads numpy:
    the promised code, one message, no temporary file (.out.csv.*.tmp) and no output left.

    (Before Python runs the package at all, the interpreter's own start-up is the interpreter's.)
    """
    before = snapshot(folder)
    # The largest sweep a command accepts (about 10 s of work on a fast machine), so that a signal sent
    # two seconds after numba loads still finds it running.
    process = subprocess.Popen([sys.executable, "-m", "clutchstudy", *SWEEP[:4], "vehicle.mass=10t:60t:33333",
                                "--csv", "out.csv"], cwd=folder, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    _wait_for_library(process, library, COMPUTE_BOUND)
    time.sleep(delay)
    process.send_signal(signum)
    try:
        _, err = process.communicate(timeout=HANG_BOUND + 2 * start_up)
    except subprocess.TimeoutExpired:
        process.kill()
        pytest.fail(f"signal {signum}: a hang")
    refused(Outcome(process.returncode, "", err.decode(), 0), code, message)
    assert snapshot(folder) == before


@pytest.mark.parametrize("encoding, argv", [("latin-1", ["table1", "--vehicle", "v.yaml"]),
                                            ("ascii", ["check", "v.yaml"])])
def test_narrow_output_encodings(start_up, folder, encoding, argv):
    edit(folder, r"^name:.*$", "name: Lkw für Prüfungen – 40 t")
    outcome = run_fresh(start_up, folder, *argv, env={"PYTHONIOENCODING": encoding}, bound=COMPUTE_BOUND)
    assert outcome.code == 0 and "Traceback" not in outcome.err, outcome


def test_a_deleted_working_folder(start_up, folder, tmp_path):
    gone = tmp_path / "gone"
    gone.mkdir()
    # the shell's way: change into the folder, remove it, then run
    done = subprocess.run(["sh", "-c", f'cd "{gone}" && rmdir "{gone}" && exec "{sys.executable}" -m clutchstudy '
                           f'check "{folder / "v.yaml"}"'], capture_output=True, text=True,
                          timeout=HANG_BOUND + 2 * start_up)
    refused(Outcome(done.returncode, done.stdout, done.stderr, 0), 2, "working folder")


def test_a_relative_cache_home_is_ignored(start_up, folder):
    outcome = run_fresh(start_up, folder, "check", "v.yaml", env={"XDG_CACHE_HOME": "relative-cache"},
                        bound=COMPUTE_BOUND)
    assert outcome.code == 0, outcome
    assert not (folder / "relative-cache").exists()


def test_no_home_at_all(start_up, folder):
    env = {k: v for k, v in os.environ.items() if k not in ("HOME", "XDG_CACHE_HOME", "NUMBA_CACHE_DIR")}
    done = subprocess.run([sys.executable, "-m", "clutchstudy", "check", "v.yaml"], cwd=folder, env=env,
                          capture_output=True, text=True, timeout=COMPUTE_BOUND)  # may compile the kernels
    assert done.returncode == 0 and "Traceback" not in done.stderr, done.stderr


def _can_bind_mount():
    if not shutil.which("unshare"):
        return False
    return subprocess.run(["unshare", "-m", "true"], capture_output=True).returncode == 0


@pytest.mark.skipif(not _can_bind_mount(), reason="needs unshare -m for a read-only mount of the package")
def test_a_read_only_install_with_a_read_only_home(tmp_path, folder):
    """The package's source and HOME mounted read-only (in a mount namespace of this process only)."""
    import clutchstudy
    source, home = Path(clutchstudy.__file__).resolve().parent, tmp_path / "home"
    home.mkdir()
    script = (f'mount -o bind,ro "{source}" "{source}" && mount -o bind,ro "{home}" "{home}" && '
              f'exec env -u NUMBA_CACHE_DIR -u XDG_CACHE_HOME HOME="{home}" TMPDIR="{tmp_path}" '
              f'"{sys.executable}" -c "import clutchstudy, numba; from clutchstudy.cli import main; '
              f'print(numba.config.CACHE_DIR); raise SystemExit(main([\'linear\', \'--vehicle\', \'v.yaml\']))"')
    done = subprocess.run(["unshare", "-m", "sh", "-c", script], cwd=folder, capture_output=True, text=True,
                          timeout=900)  # compiling the kernels afresh
    assert done.returncode == 0 and "Traceback" not in done.stderr, done.stderr
    assert done.stdout.splitlines()[0].startswith(str(tmp_path / f"clutchstudy-{os.getuid()}"))
