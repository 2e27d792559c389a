"""Execute the book's notebooks with papermill and build the Jupyter Book.

The book's computed pages are notebooks generated from templates in
``book/templates`` (see :data:`NOTEBOOKS`).  For the reference truck they are
written into ``book/`` and committed, so the committed pages carry the
reference outputs and the HTML build itself executes nothing
(``execute_notebooks: off`` in ``_config.yml``).  For any other vehicle file
the whole book is staged, executed and built in a separate folder; ``book/``
is never touched.

Outputs are guarded (nothing lost, nothing crashes): a build writes
only into a folder it made (it holds the ``MARKER`` file) or an empty or absent
one, never inside the repository's sources; one build at a time per output
(a lock file beside it); leftovers of killed builds are removed by the next;
workers die with their parent; Ctrl-C stops at once.

Notebook conventions: the first code cell is tagged ``parameters`` (and
``remove-cell``) and defines ``vehicle_file``; code cells that produce content
are tagged ``remove-input`` (only their output appears) or ``remove-cell``
(glue-only cells), or ``hide-input`` where the code is worth a reader's look.
"""
from __future__ import annotations

import contextlib
import fcntl
import json
import multiprocessing
import os
import re
import shlex
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
from concurrent.futures import ProcessPoolExecutor, as_completed
from concurrent.futures.process import BrokenProcessPool
from pathlib import Path
from typing import NamedTuple

import yaml

from ..base.paths import REFERENCE_VEHICLE, REPO_ROOT, resolve_repo_path  # noqa: F401 (the pages import them from here)

#: Book sources copied when staging a build for another vehicle.
BOOK_SOURCES = ("_config.yml", "_toc.yml", "book")

#: Jupyter kernel used by papermill.  ``python3`` is ipykernel's native kernel;
#: jupyter_client starts it with the interpreter running this code
#: (``sys.executable``), so notebooks see the same environment as the caller.
KERNEL_NAME = "python3"

#: Seconds one notebook cell may run before the execution fails.
CELL_TIMEOUT = 600

#: File that marks a folder as written by :func:`build_book` (and so safe to replace).
MARKER = ".clutchstudy-book"

#: Seconds between a worker's checks that the build that started it is still alive.
PARENT_POLL = 0.5


class Notebook(NamedTuple):
    """One notebook to execute for the book."""

    template: str  #: template notebook, relative to the repository root
    output: str  #: executed notebook, relative to the book root
    parameters: dict  #: papermill parameters besides ``vehicle_file``


#: Environment variable naming the JSON file of per-notebook execution records, which the build passes to
#: the book's Sphinx extension (:mod:`clutchstudy.publishing.bookext`) for the provenance page.
PROVENANCE_ENV = "CLUTCHSTUDY_PROVENANCE"

#: The duty the "Designing for a clutch life" page designs for unless the build names another (``--duty``).
REFERENCE_DUTY = "data/duties/construction-hilly.yaml"

#: What the book executes, in toc order.  A notebook run once per case gets one
#: entry per case, e.g. the drive-off template once per driver profile:
#: ``Notebook("book/templates/driveoff.ipynb", f"book/driveoff_profile_{p}.ipynb",
#: {"profile": p}) for p in (1, 2, 3)``.
NOTEBOOKS: tuple[Notebook, ...] = (
    Notebook("book/templates/intro.ipynb", "book/intro.ipynb", {}),
    Notebook("book/templates/model.ipynb", "book/model.ipynb", {}),
    Notebook("book/templates/reference_truck.ipynb", "book/reference_truck.ipynb", {}),
    Notebook("book/templates/pedal.ipynb", "book/pedal.ipynb", {}),
    Notebook("book/templates/driver_zone.ipynb", "book/driver_zone.ipynb", {}),
    *(Notebook("book/templates/driveoff.ipynb", f"book/driveoff_profile_{p}.ipynb", {"profile": p}) for p in (1, 2, 3)),
    Notebook("book/templates/thermal.ipynb", "book/thermal.ipynb", {}),
    Notebook("book/templates/life.ipynb", "book/life.ipynb", {}),
    Notebook("book/templates/experiment.ipynb", "book/experiment.ipynb", {}),
    Notebook("book/templates/readings.ipynb", "book/readings.ipynb", {}),
    Notebook("book/templates/table1.ipynb", "book/table1.ipynb", {}),
    Notebook("book/templates/results.ipynb", "book/results.ipynb", {}),
    Notebook("book/templates/compare.ipynb", "book/compare.ipynb", {}),
    Notebook("book/templates/sensitivity.ipynb", "book/sensitivity.ipynb", {}),
    Notebook("book/templates/driver_variability.ipynb", "book/driver_variability.ipynb", {}),
    Notebook("book/templates/design.ipynb", "book/design.ipynb", {}),
    Notebook("book/templates/design_life.ipynb", "book/design_life.ipynb", {"duty_file": REFERENCE_DUTY}),
    Notebook("book/templates/fleet_life.ipynb", "book/fleet_life.ipynb", {}),
    Notebook("book/templates/fleet.ipynb", "book/fleet.ipynb", {}),
    Notebook("book/templates/errata_effects.ipynb", "book/errata_effects.ipynb", {}),
    Notebook("book/templates/example.ipynb", "book/example.ipynb", {}),
)


def with_duty(notebooks, duty_file) -> tuple[Notebook, ...]:
    """``notebooks`` with every page that takes a ``duty_file`` given ``duty_file`` (the others as they are)."""
    if duty_file is None:
        return tuple(notebooks)
    return tuple(nb._replace(parameters={**nb.parameters, "duty_file": str(duty_file)})
                 if "duty_file" in nb.parameters else nb for nb in notebooks)


class BookBuildError(Exception):
    """The book could not be built; the message says for which vehicle, where and why."""


class BookOutputError(ValueError):
    """An output folder the build must not write into (exit 2); the message names it."""


class BookInputError(ValueError):
    """A vehicle whose book cannot be built (exit 2): the message names the file, the page and why."""


def strip_volatile_metadata(nb) -> None:
    """Remove run-dependent metadata from an executed notebook, in place.

    Papermill and nbclient record timestamps, durations and the paths of each
    run; without them re-executing an unchanged notebook gives an identical
    file, so committed notebooks only show real changes in their diffs.  The
    parameters papermill injected are kept (they say which vehicle the outputs
    belong to) and the injected cell is hidden from the book like the
    ``parameters`` cell it overrides, with a fixed cell id instead of
    papermill's random one.

    Parameters
    ----------
    nb : nbformat.NotebookNode
        A notebook written by :func:`papermill.execute_notebook`.
    """
    _merge_streams(nb)
    run = nb.metadata.pop("papermill", {})
    if "parameters" in run:
        nb.metadata["papermill"] = {"parameters": run["parameters"]}
    for cell in nb.cells:
        cell.metadata.pop("papermill", None)
        cell.metadata.pop("execution", None)
        tags = cell.metadata.get("tags", [])
        if "injected-parameters" in tags:
            cell.id = "injected-parameters"
            if "remove-cell" not in tags:
                cell.metadata["tags"] = [*tags, "remove-cell"]


def _children(parents: set[int]) -> set[int]:
    """The processes whose parent is one of ``parents`` (from ``/proc``; none where it is missing)."""
    children = set()
    with contextlib.suppress(FileNotFoundError):
        for entry in os.listdir("/proc"):
            if not entry.isdigit():
                continue
            try:
                with open(f"/proc/{entry}/stat", encoding="ascii", errors="replace") as stat:
                    parent = int(stat.read().rpartition(")")[2].split()[1])
            except (OSError, ValueError, IndexError):
                continue  # the process ended while the table was read
            if parent in parents:
                children.add(int(entry))
    return children


def _kill_tree(roots: set[int]) -> None:
    """Kill ``roots`` and every process they started, directly or not.

    Each generation is stopped (SIGSTOP) before its children are looked up,
    so that none of them can start another process in between; then all are
    killed.  A notebook's kernel must be killed here rather than left to
    ipykernel's watch on its parent: a kernel whose parent dies while it is
    still starting up never starts watching, and would live on.
    """
    frozen, generation = set(), set(roots)
    while generation:
        for pid in generation:
            with contextlib.suppress(OSError):
                os.kill(pid, signal.SIGSTOP)
        frozen |= generation
        generation = _children(generation) - frozen
    for pid in frozen:
        with contextlib.suppress(OSError):
            os.kill(pid, signal.SIGKILL)


def _start_worker(parent_pid: int, jobs: int) -> None:
    """Set up a worker process: quiet, deaf to Ctrl-C, dying with the build, its kernels on their share of
    the cores.

    Ctrl-C reaches the whole terminal process group; the build itself stops
    the workers, so they ignore it rather than print their own tracebacks.
    Their standard output and error, and so their kernels' (whose start-up
    warnings would repeat once per notebook), go to the null device: a
    failure is reported through the returned reason, and no kernel holds the
    caller's terminal or pipes.  A thread ends the worker and its kernels
    once the build that started it is gone (even killed with SIGKILL).

    The ``jobs`` kernels run side by side, so each one's numba loops get ``cores / jobs`` threads (unless
    the user's ``NUMBA_NUM_THREADS`` says otherwise): more would wait at their barriers for a core another
    kernel holds.  The numbers do not depend on the thread count.
    """
    os.environ.setdefault("NUMBA_NUM_THREADS", str(max(1, (os.cpu_count() or 1) // max(1, jobs))))
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    null = os.open(os.devnull, os.O_WRONLY)
    os.dup2(null, 1)
    os.dup2(null, 2)
    os.close(null)

    def exit_with_parent():
        while os.getppid() == parent_pid:
            time.sleep(PARENT_POLL)
        _kill_tree(_children({os.getpid()}))
        os._exit(1)

    threading.Thread(target=exit_with_parent, daemon=True).start()


def _merge_streams(nb) -> None:
    """Join consecutive outputs of one stream (stdout, stderr) of each cell, in place.

    How the kernel splits a cell's printed text into messages depends on
    timing; joined, the same output gives the same file on every run.
    """
    for cell in nb.cells:
        merged = []
        for output in cell.get("outputs", []):
            previous = merged[-1] if merged else None
            if (output.get("output_type") == "stream" and previous is not None
                    and previous.get("output_type") == "stream" and previous.get("name") == output.get("name")):
                previous["text"] = "".join(previous["text"]) + "".join(output["text"])
            else:
                merged.append(output)
        if "outputs" in cell:
            cell.outputs = merged


#: Exceptions of a page's question that has no answer for the vehicle (its name as the kernel reports it):
#: the page is replaced by its title and the reason (:func:`notice_page`), and the book is built.
DOES_NOT_APPLY = ("QuestionDoesNotApply", "LaunchError", "UnsoundResult")


def notice_page(template: Path, vehicle_file: str, reason: str, parameters: dict):
    """The page of a notebook whose question does not apply to the vehicle: the template's title (with the
    labels before it, so that links to the page hold) and a note giving the vehicle and the reason."""
    import nbformat

    from ..vehicles.vehicle import load_vehicle

    source = nbformat.read(template, as_version=4)
    title = "# (this page)"
    for cell in source.cells:
        if cell.cell_type == "markdown":
            lines = cell.source.splitlines()
            heading = next((i for i, line in enumerate(lines) if line.startswith("# ")), None)
            if heading is not None:
                labels = [line for line in lines[:heading] if re.fullmatch(r"\(\S+\)=", line.strip())]
                title = "\n".join(labels + [lines[heading]])
                break
    name = load_vehicle(resolve_repo_path(vehicle_file)).name
    page = nbformat.v4.new_notebook(metadata=source.metadata)
    page.metadata["papermill"] = {"parameters": {"vehicle_file": vehicle_file, **parameters}}
    page.cells = [nbformat.v4.new_markdown_cell(
        f"{title}\n\n```{{note}}\nThis page's question does not apply to {name}: {reason.rstrip('.')}.  The "
        "rest of the book is about this truck as usual.\n```\n")]
    return page


def _execute_one(notebook: Notebook, book_root: str, output_root: str,
                 vehicle_file: str) -> tuple[str | None, float, str | None]:
    """Execute one notebook; return (None on success, else the reason it failed; its wall time in s; the reason
    its question does not apply, where it does not: the page is then :func:`notice_page`).

    Runs in a worker process.  The reason is returned as one line of text
    (exception name and message) because papermill's own exception text is
    the whole coloured traceback, which the caller's message must not carry.
    """
    import nbformat
    import papermill
    from papermill.exceptions import PapermillExecutionError

    output = Path(output_root) / notebook.output
    output.parent.mkdir(parents=True, exist_ok=True)
    started = time.perf_counter()
    try:
        papermill.execute_notebook(
            str(REPO_ROOT / notebook.template),
            str(output),
            parameters={"vehicle_file": vehicle_file, **notebook.parameters},
            kernel_name=KERNEL_NAME,
            language="python",
            # The folder the notebook will live in, as for nbval and Jupyter.
            cwd=str(Path(book_root) / Path(notebook.output).parent),
            progress_bar=False,
            execution_timeout=CELL_TIMEOUT,
        )
    except PapermillExecutionError as exc:
        if exc.ename in DOES_NOT_APPLY:
            nbformat.write(notice_page(REPO_ROOT / notebook.template, vehicle_file, exc.evalue, notebook.parameters),
                           output)
            return None, time.perf_counter() - started, exc.evalue
        return f"{exc.ename}: {exc.evalue} (cell [{exc.exec_count}])", time.perf_counter() - started, None
    except Exception as exc:  # kernel death, bad template, timeout...: report, don't crash the pool
        return f"{type(exc).__name__}: {exc}", time.perf_counter() - started, None
    seconds = time.perf_counter() - started
    nb = nbformat.read(output, as_version=4)
    strip_volatile_metadata(nb)
    nbformat.write(nb, output)
    return None, seconds, None


class Executed(NamedTuple):
    """What the notebooks' execution did, by ``Notebook.output`` (for the provenance page)."""

    seconds: dict  #: wall time of each notebook's execution, s
    not_applicable: dict  #: the reason of each page whose question does not apply to the vehicle


def execute_notebooks(notebooks, book_root, output_root, vehicle_file: str,
                      jobs: int = 2) -> Executed:
    """Execute notebooks in parallel with papermill.

    Parameters
    ----------
    notebooks : iterable of Notebook
        What to execute.
    book_root : path-like
        The book the notebooks belong to; each runs with the folder of its
        output path inside ``book_root`` as working directory.
    output_root : path-like
        Where the executed notebooks are written (``Notebook.output`` relative
        to it); may differ from ``book_root`` so that failed runs leave the
        book untouched.
    vehicle_file : str
        The ``vehicle_file`` parameter given to every notebook.
    jobs : int
        Number of worker processes.

    Returns
    -------
    Executed
        Wall time of each notebook's execution, s, and the reason of each page
        whose question does not apply to the vehicle (:data:`DOES_NOT_APPLY`;
        its page is :func:`notice_page`), by ``Notebook.output``.

    Raises
    ------
    BookBuildError
        If a notebook fails, or no page's question applies; the message names
        the vehicle file, the first failing notebook (in the given order) and
        its exception.
    """
    notebooks = list(notebooks)
    # spawn: workers must not inherit the caller's threads or open kernels.
    context = multiprocessing.get_context("spawn")
    pool = ProcessPoolExecutor(max_workers=max(1, jobs), mp_context=context,
                               initializer=_start_worker, initargs=(os.getpid(), jobs))
    reasons, seconds, notices, start = {}, {}, {}, time.monotonic()
    try:
        futures = {pool.submit(_execute_one, nb, str(book_root), str(output_root), vehicle_file): index
                   for index, nb in enumerate(notebooks)}
        for future in as_completed(futures):
            index = futures[future]
            try:
                reasons[index], seconds[index], notices[index] = future.result()
            except BrokenProcessPool:
                raise BookBuildError(f"vehicle file {vehicle_file}: a worker process died while executing "
                                     f"{notebooks[index].template} (killed, or out of memory)") from None
            state = "FAILED" if reasons[index] is not None else (
                "executed" if notices[index] is None else "does not apply: " + notices[index])
            print(f"book: [{len(reasons)}/{len(notebooks)}] {notebooks[index].output} {state} "
                  f"({time.monotonic() - start:.0f} s)", file=sys.stderr, flush=True)
    except BaseException:
        _stop(pool)
        raise
    pool.shutdown()
    failures = [(nb, reasons[index]) for index, nb in enumerate(notebooks) if reasons[index] is not None]
    if failures:
        notebook, reason = failures[0]
        more = f" ({len(failures) - 1} more notebook(s) failed)" if len(failures) > 1 else ""
        raise BookBuildError(
            f"vehicle file {vehicle_file}: notebook {notebook.template} failed: {reason}{more}"
        )
    if notebooks and all(notices[index] is not None for index in range(len(notebooks))):
        raise BookBuildError(f"vehicle file {vehicle_file}: no page's question applies to it (first: "
                             f"{notebooks[0].template}: {notices[0]}); no book")
    return Executed({nb.output: seconds[index] for index, nb in enumerate(notebooks)},
                    {nb.output: notices[index] for index, nb in enumerate(notebooks) if notices[index] is not None})


def rebuild_command(vehicle_file=None, out_dir=None, duty_file=None, settings=()) -> str:
    """The one command that rebuilds a whole book: ``clutchstudy book`` with the build's vehicle, one-off values
    (``settings``, ``KEY=VALUE`` texts), duty and output."""
    words = ["clutchstudy", "book"]
    if vehicle_file is not None:
        words += ["--vehicle", shlex.quote(str(vehicle_file))]
    for setting in settings:
        words += ["--set", shlex.quote(setting)]
    if duty_file is not None:
        words += ["--duty", shlex.quote(str(duty_file))]
    if out_dir is not None:
        words += ["--out", shlex.quote(str(out_dir))]
    return " ".join(words)


def _provenance_file(folder: Path, vehicle_file, executed: Executed, jobs: int, started: float, command: str,
                     settings=()) -> Path:
    """Write the execution records the provenance page shows (:mod:`clutchstudy.publishing.bookext`);
    return the file.  ``settings`` are the ``--set`` values (``KEY=VALUE`` texts) the vehicle was run with."""
    path = folder / "provenance.json"
    path.write_text(json.dumps({"vehicle_file": str(vehicle_file), "pages": executed.seconds,
                                "not_applicable": executed.not_applicable, "jobs": jobs,
                                "wall_time_s": time.perf_counter() - started, "command": command,
                                "settings": list(settings)}),
                    encoding="utf-8")
    return path


def _vehicle_with_settings(folder: Path, vehicle: Path, settings) -> Path:
    """The vehicle file ``vehicle`` with the one-off values ``settings`` (axes of
    :func:`clutchstudy.study.sweep.parse_setting`) written in, in SI, as ``folder/<stem>.set.yaml``, its life
    curve named by its absolute path: the file the book's pages are executed for."""
    from ..vehicles.vehicle import SCHEMA, VehicleFileError, read_yaml

    document = read_yaml(vehicle, VehicleFileError)
    for axis in settings:
        *sections, name = axis.key.split(".")
        mapping = document
        for section in sections:
            mapping = mapping[section]
        unit = SCHEMA[axis.key].unit
        mapping[name] = f"{float(axis.values[0])!r} {unit}".strip()
    life = document.get("life", {})
    if isinstance(life, dict) and life.get("curve_file", "reference") != "reference":
        life["curve_file"] = str((vehicle.parent / life["curve_file"]).resolve())
    path = folder / f"{vehicle.stem}.set.yaml"
    path.write_text(f"# {vehicle} with --set " + " ".join(settings_texts(settings)) + "\n"
                    + yaml.safe_dump(document, sort_keys=False, allow_unicode=True), encoding="utf-8")
    return path


def settings_texts(settings) -> list:
    """The ``--set`` values of a build as ``KEY=VALUE`` texts (:func:`clutchstudy.study.sweep.settings_record`)."""
    from ..study.sweep import settings_record

    return settings_record(settings)


def _stop(pool) -> None:
    """Stop a pool at once: queued notebooks are dropped, running workers and their kernels killed.

    ``shutdown`` alone would wait for every running notebook; the executor has
    no public handle on its processes, hence ``_processes``.
    """
    workers = list(getattr(pool, "_processes", {}).values())
    pool.shutdown(wait=False, cancel_futures=True)
    _kill_tree({worker.pid for worker in workers if worker.pid is not None})
    for worker in workers:
        worker.join(timeout=5)


def build_html(book_root, path_output=None, label: str = "", provenance=None) -> Path:
    """Build a Jupyter Book's HTML with warnings as errors, executing nothing.

    Equivalent to ``jupyter-book build BOOK_ROOT --all -W -n --keep-going``,
    run with the current interpreter.  ``--all`` re-reads every page: an
    incremental build would not repeat the warnings of unchanged pages.

    Parameters
    ----------
    book_root : path-like
        Folder holding ``_config.yml`` and ``_toc.yml``.
    path_output : path-like, optional
        The HTML goes to ``path_output/_build/html``; default ``book_root``.
    label : str
        Prefix for the error message (e.g. which vehicle file).
    provenance : path-like, optional
        The execution records of this build, shown on the provenance page.

    Returns
    -------
    pathlib.Path
        The ``_build/html`` folder.

    Raises
    ------
    BookBuildError
        If Sphinx reports any warning or error; the message quotes the first.
    """
    book_root = Path(book_root)
    path_output = Path(path_output) if path_output is not None else book_root
    command = [
        sys.executable, "-c", "from jupyter_book.cli.main import main; main()",
        "build", str(book_root), "--all", "-W", "-n", "--keep-going",
        "--path-output", str(path_output),
    ]
    env = {key: value for key, value in os.environ.items() if key != PROVENANCE_ENV}
    if provenance is not None:
        env[PROVENANCE_ENV] = str(provenance)
    done = subprocess.run(command, capture_output=True, text=True, env=env)
    if done.returncode != 0:
        # Sphinx colours its messages even when they are captured.
        lines = re.sub(r"\x1b\[[0-9;]*m", "", done.stderr + done.stdout).splitlines()
        problems = [line for line in lines if "WARNING" in line or "ERROR" in line]
        first = problems[0] if problems else (lines[-1] if lines else "no output")
        count = f" ({len(problems)} warning(s)/error(s))" if problems else ""
        raise BookBuildError(
            f"{label}jupyter-book build of {book_root} failed{count}: {first.strip()}"
        )
    return path_output / "_build" / "html"


#: The PDF of the whole book, written into the HTML folder (the introduction links to it).
PDF_NAME = "clutchstudy.pdf"

#: Debian's Chromium, which prints the PDF.
CHROMIUM = "/usr/bin/chromium"


def printable_page(singlehtml: Path) -> Path:
    """The single-page build's page, placed where the links it holds resolve.

    Sphinx writes the single page under the root document's name
    (``book/intro.html``) but with links relative to the build's root
    (``_images/…``, ``_static/…``); printed from there, every figure and
    the style sheets are missing.  A copy beside ``index.html`` finds them.

    Raises
    ------
    BookBuildError
        If the build holds no single page.
    """
    redirect = singlehtml / "index.html"
    target = re.search(r'url=([^"\s>]+)', redirect.read_text(encoding="utf-8")) if redirect.is_file() else None
    source = singlehtml / target.group(1) if target else redirect
    if not source.is_file():
        raise BookBuildError(f"the single-page build in {singlehtml} holds no page")
    page = singlehtml / "whole-book.html"
    page.write_bytes(source.read_bytes())
    return page


#: The table of contents' entry whose sections (the API reference, generated from the docstrings) the PDF
#: leaves out: its own page stays, a short appendix that points to the HTML book for the reference.
PDF_OMITTED_SECTIONS = "book/api"


def printed_toc(toc_text: str) -> str:
    """The book's ``_toc.yml`` as the PDF prints it: :data:`PDF_OMITTED_SECTIONS`' sections left out."""
    toc = yaml.safe_load(toc_text)
    for part in toc.get("parts", []):
        for chapter in part.get("chapters", []):
            if chapter.get("file") == PDF_OMITTED_SECTIONS:
                chapter.pop("sections", None)
    return yaml.safe_dump(toc, sort_keys=False)


def build_pdf(book_root=REPO_ROOT, html_dir=None) -> Path:
    """Print the whole book into one PDF, offline: a single-page HTML build printed by headless Chromium.

    The single page is built from the same sources as the HTML (the executed
    notebooks, nothing executed) into a temporary folder, without the API
    reference's pages (:func:`printed_toc`); Chromium waits for
    the equations to be typeset (virtual time) and prints it without the
    browser's headers and footers.

    Parameters
    ----------
    book_root : path-like
        Folder holding ``_config.yml`` and ``_toc.yml``.
    html_dir : path-like, optional
        Where the PDF goes; default ``book_root/_build/html`` (beside the HTML book).

    Returns
    -------
    pathlib.Path
        The PDF, :data:`PDF_NAME`.

    Raises
    ------
    BookBuildError
        If the single-page build or Chromium fails, or Chromium is missing.
    """
    book_root = Path(book_root)
    html_dir = Path(html_dir) if html_dir is not None else book_root / "_build" / "html"
    if not Path(CHROMIUM).is_file():
        raise BookBuildError(f"the PDF needs Debian's chromium ({CHROMIUM}): apt-get install chromium")
    with tempfile.TemporaryDirectory(prefix="clutchstudy-pdf-") as scratch:
        toc = Path(scratch) / "_toc.yml"
        toc.write_text(printed_toc((book_root / "_toc.yml").read_text(encoding="utf-8")), encoding="utf-8")
        command = [sys.executable, "-c", "from jupyter_book.cli.main import main; main()", "build", str(book_root),
                   "--all", "--builder", "singlehtml", "--path-output", scratch, "--toc", str(toc)]
        done = subprocess.run(command, capture_output=True, text=True)
        if done.returncode != 0:
            raise BookBuildError(f"single-page build of {book_root} failed: {(done.stderr or done.stdout)[-500:]}")
        page = printable_page(Path(scratch) / "_build" / "singlehtml")
        target = html_dir / PDF_NAME
        html_dir.mkdir(parents=True, exist_ok=True)
        printed = subprocess.run(
            [CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
             "--disable-component-update", "--no-first-run", f"--user-data-dir={Path(scratch) / 'profile'}",
             "--host-resolver-rules=MAP * ~NOTFOUND", "--virtual-time-budget=60000", "--no-pdf-header-footer",
             f"--print-to-pdf={target}", page.as_uri()], capture_output=True, text=True, timeout=600)
        if printed.returncode != 0 or not target.is_file():
            raise BookBuildError(f"chromium could not print {page}: {printed.stderr[-500:]}")
    return target


def _validate_vehicle(path: Path) -> None:
    """Check the vehicle before any notebook runs, so a build that must fail fails at once.

    The file must load; a pedal profile must launch (the pages of one that
    cannot say so); and the 100-drive-off duty cycle must stay within the life
    curve unless the file allows extrapolation (the life and Table 1 pages
    need it).  Each failure names the vehicle file, the notebook and the reason.

    Raises
    ------
    VehicleFileError
        The file does not load (the command line's exit 2).
    LaunchError
        No pedal profile can launch (exit 3).
    LifeCurveRangeError
        The duty cycle lies beyond the life curve (exit 2).
    """
    from ..physics.life import LifeCurveRangeError
    from ..simulation.cycle import run_cycle
    from ..simulation.driveoff import LaunchError, simulate_driveoff
    from ..vehicles.vehicle import load_vehicle

    vehicle = load_vehicle(path)
    refusals = {}
    for profile in (1, 2, 3):
        try:
            simulate_driveoff(vehicle, profile)
        except LaunchError as exc:
            refusals[profile] = exc
    if len(refusals) == 3:  # a profile that cannot launch is a page that says so; none that can is no book
        exc = refusals[1]
        raise LaunchError(f"vehicle file {path}: no pedal profile launches it, so no book: profile 1: {exc}",
                          exc.kind)
    launching = min({1, 2, 3} - set(refusals))
    try:
        run_cycle(vehicle, launching, 100, 60.0, allow_incomplete=True)
    except LifeCurveRangeError as exc:
        raise BookInputError(f"vehicle file {path}: notebook book/templates/life.ipynb cannot run: the "
                             f"100-drive-off duty cycle (profile 1, 60 s apart) is beyond the life curve: "
                             f"{exc}") from None


def check_out_dir(out_dir) -> Path:
    """The output folder of a book build, refused unless writing there loses nothing.

    Accepted: an absent folder (its parent writable), an empty folder, or a
    folder holding :data:`MARKER` (an earlier build's output).  Refused: any
    other folder, anything that is not a folder, the repository or a folder
    holding it, and any path inside the repository except under ``_build``.

    Returns
    -------
    pathlib.Path
        The absolute, resolved folder.

    Raises
    ------
    BookOutputError
        Naming the folder and why; nothing has been touched.
    """
    from ..base.outputs import OutputError, check_name

    try:
        check_name(out_dir, "--out")
        out = Path(out_dir).expanduser().resolve()
    except (OutputError, OSError, RuntimeError) as error:  # RuntimeError: a symlink loop
        raise BookOutputError(str(error) if isinstance(error, OutputError) else
                              f"--out {out_dir}: not a usable path: {getattr(error, 'strerror', None) or error}") \
            from None
    repo, build = REPO_ROOT.resolve(), (REPO_ROOT / "_build").resolve()
    if repo.is_relative_to(out):
        raise BookOutputError(f"--out {out}: holds the repository's sources ({repo}); choose a folder of its own")
    if out.is_relative_to(repo) and not out.is_relative_to(build):
        raise BookOutputError(f"--out {out}: is inside the repository's sources; choose a folder outside "
                              f"{repo} or under {build}")
    if out.exists() or out.is_symlink():
        if not out.is_dir():
            raise BookOutputError(f"--out {out}: exists and is not a folder")
        if not (out / MARKER).is_file() and any(out.iterdir()):
            raise BookOutputError(f"--out {out}: exists, is not empty and is not the output of an earlier book "
                                  f"build (it has no {MARKER} file); nothing was changed. Choose a new or empty "
                                  "folder")
    ancestor = out.parent
    while not ancestor.exists():
        ancestor = ancestor.parent
    if not ancestor.is_dir() or not os.access(ancestor, os.W_OK | os.X_OK):
        raise BookOutputError(f"--out {out}: cannot write in {ancestor}")
    return out


@contextlib.contextmanager
def _locked(lock_file: Path, what: str):
    """Hold ``lock_file`` (an advisory lock, released even if the process is killed) for one build.

    Raises
    ------
    BookOutputError
        If another build holds it: two builds to one output would mix their files.
    """
    while True:
        try:
            handle = os.open(lock_file, os.O_RDWR | os.O_CREAT, 0o644)
        except OSError as error:
            raise BookOutputError(f"{what}: cannot write in {lock_file.parent}: {error.strerror}") from None
        try:
            fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            holder = os.read(handle, 32).decode(errors="replace").strip() or "unknown"
            os.close(handle)
            raise BookOutputError(f"{what}: another book build (process {holder}) is writing there; "
                                  "wait for it to finish or choose another folder") from None
        # The previous holder removes the file on release: lock the file that is there now.
        with contextlib.suppress(FileNotFoundError):
            if os.stat(lock_file).st_ino == os.fstat(handle).st_ino:
                break
        os.close(handle)
    os.ftruncate(handle, 0)
    os.write(handle, f"{os.getpid()}\n".encode())
    try:
        yield
    finally:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(lock_file)
        os.close(handle)


def _new_work_folder(parent: Path, prefix: str) -> Path:
    """A marked work folder (removable by a later build if this one is killed) with the usual permissions."""
    folder = Path(tempfile.mkdtemp(dir=parent, prefix=prefix))
    mask = os.umask(0)
    os.umask(mask)
    os.chmod(folder, 0o777 & ~mask)  # mkdtemp's 0700 would become the output's mode
    (folder / MARKER).write_text("written by clutchstudy book\n", encoding="utf-8")
    return folder


def _remove_stale(parent: Path, pattern: str) -> None:
    """Remove work folders of killed builds (marked ones only); the caller holds the output's lock."""
    for folder in parent.glob(pattern):
        if folder.is_dir() and not folder.is_symlink() and (folder / MARKER).is_file():
            shutil.rmtree(folder, ignore_errors=True)


def _stage_sources(staging: Path) -> None:
    """Copy the book sources into the existing folder ``staging``, leaving out executed notebooks."""
    outputs = {(REPO_ROOT / nb.output).resolve() for nb in NOTEBOOKS}

    def ignore(folder, names):
        return {name for name in names
                if (Path(folder) / name).resolve() in outputs
                or name in ("_build", ".ipynb_checkpoints", "__pycache__")}

    for source in BOOK_SOURCES:
        source_path = REPO_ROOT / source
        if source_path.is_dir():
            shutil.copytree(source_path, staging / source, ignore=ignore)
        else:
            shutil.copy2(source_path, staging / source)


def _retitle(config: Path, vehicle_name: str) -> None:
    """Give a staged book the title of its vehicle (site title, browser tab), in place.

    The ``title:`` line of the staged ``_config.yml`` is replaced by a JSON
    string, which YAML reads as written whatever characters the name holds.
    """
    title = json.dumps(f"Clutch energy and clutch life: {vehicle_name}", ensure_ascii=False)
    text = config.read_text(encoding="utf-8")
    config.write_text(re.sub(r"(?m)^title: .*$", lambda _: f"title: {title}", text, count=1), encoding="utf-8")


def build_book(vehicle_file=None, out_dir=None, jobs: int = 2, duty_file=None, settings=()) -> Path:
    """Execute the book's notebooks for a vehicle and build the HTML book.

    Without ``vehicle_file`` the notebooks are executed for the reference
    truck and written into ``book/`` (the committed pages; they are replaced
    only when every notebook succeeded), then the HTML is built into
    ``out_dir/_build/html`` (``out_dir`` defaults to the repository root).

    With ``vehicle_file`` the book sources are copied into a staging folder
    beside ``out_dir`` (default ``_build/vehicles/<vehicle file stem>``), the
    notebooks are executed and the book is built there, and only then does
    the staging folder replace ``out_dir``: a failure leaves the previous
    ``out_dir`` as it was.  ``book/`` is never modified.

    A given ``out_dir`` must be absent, empty, or an earlier build's output
    (``check_out_dir``); one build at a time writes to it (a lock file
    beside it), and the staging folders of killed builds are removed first.

    Parameters
    ----------
    vehicle_file : path-like, optional
        Vehicle YAML file; default the reference truck.
    out_dir : path-like, optional
        See above.  The HTML ends up in ``out_dir/_build/html``.
    jobs : int
        Notebooks executed in parallel.
    duty_file : path-like, optional
        Duty YAML file of the design-for-life page; default :data:`REFERENCE_DUTY`.
        With it the build goes to ``out_dir`` as for a vehicle (``book/`` is
        never modified), the reference truck's unless ``vehicle_file`` is given.
    settings : sequence of clutchstudy.study.sweep.Axis
        One-off values (``--set``): the pages are executed for the vehicle file with them written in
        (written into the staging folder), and the provenance page records them; with them the build goes to
        ``out_dir`` as for a vehicle.

    Returns
    -------
    pathlib.Path
        The folder of the built HTML (holding ``index.html``).

    Raises
    ------
    BookBuildError
        With one message naming the vehicle file, the notebook or build step,
        and the reason.
    ValueError
        A ``BookOutputError`` if ``out_dir`` must not be written, or another
        build is writing it; nothing has been touched.
    KeyboardInterrupt
        On Ctrl-C, once the workers are stopped and the staging folder removed.
    """
    if vehicle_file is None and duty_file is None and not settings:
        return _build_reference(out_dir, jobs)
    vehicle = Path(vehicle_file if vehicle_file is not None else REPO_ROOT / REFERENCE_VEHICLE).resolve()
    duty = None if duty_file is None else Path(duty_file).resolve()
    stem = (vehicle.stem if duty is None else f"{vehicle.stem}-{duty.stem}") + ("-set" if settings else "")
    out_dir = check_out_dir(out_dir if out_dir is not None else REPO_ROOT / "_build" / "vehicles" / stem)
    _validate_vehicle(vehicle)
    if duty is not None:
        from ..study.duty import load_duty

        load_duty(duty)
    try:
        out_dir.parent.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise BookOutputError(f"--out {out_dir}: cannot create {out_dir.parent}: {error.strerror}") from None
    with _locked(out_dir.with_name(f".{out_dir.name}.lock"), f"--out {out_dir}"):
        out_dir = check_out_dir(out_dir)  # again, now that no other build can change it
        _remove_stale(out_dir.parent, f".{out_dir.name}.staging-*")
        _remove_stale(out_dir.parent, f".{out_dir.name}.previous")
        staging = _new_work_folder(out_dir.parent, f".{out_dir.name}.staging-")
        try:
            _stage_sources(staging)
            from ..vehicles.vehicle import load_vehicle

            run = _vehicle_with_settings(staging, vehicle, settings) if settings else vehicle
            _retitle(staging / "_config.yml", load_vehicle(run).name)
            started = time.perf_counter()
            executed = execute_notebooks(with_duty(NOTEBOOKS, duty), staging, staging, str(run), jobs)
            (staging / "_build").mkdir(exist_ok=True)
            texts = settings_texts(settings)
            records = _provenance_file(staging / "_build", vehicle, executed, jobs, started,
                                       rebuild_command(vehicle, out_dir, duty, texts), texts)
            build_html(staging, label=f"vehicle file {vehicle}: ", provenance=records)
            # Swap: the previous output is removed only once the new one is complete.
            previous = out_dir.with_name(f".{out_dir.name}.previous")
            if out_dir.exists():
                os.replace(out_dir, previous)
            os.replace(staging, out_dir)
        except BaseException:
            shutil.rmtree(staging, ignore_errors=True)
            raise
        shutil.rmtree(previous, ignore_errors=True)
    return out_dir / "_build" / "html"


def _build_reference(out_dir, jobs: int) -> Path:
    """The reference build: notebooks executed into ``book/`` (all or none), HTML into ``out_dir``."""
    vehicle = REPO_ROOT / REFERENCE_VEHICLE
    if out_dir is not None:
        out_dir = check_out_dir(out_dir)
    _validate_vehicle(vehicle)
    build_dir = REPO_ROOT / "_build"
    build_dir.mkdir(exist_ok=True)
    with _locked(build_dir / ".book.lock", f"{REPO_ROOT / 'book'}"):
        _remove_stale(build_dir, ".executing-*")
        scratch = _new_work_folder(build_dir, ".executing-")
        try:
            # The committed notebooks keep the repository-relative path: the
            # same file in every clone.
            started = time.perf_counter()
            executed = execute_notebooks(NOTEBOOKS, REPO_ROOT, scratch, REFERENCE_VEHICLE, jobs)
            for nb in NOTEBOOKS:
                target = REPO_ROOT / nb.output
                target.parent.mkdir(parents=True, exist_ok=True)
                os.replace(scratch / nb.output, target)
            records = _provenance_file(scratch, REFERENCE_VEHICLE, executed, jobs, started,
                                       rebuild_command(out_dir=out_dir))
            if out_dir is None:
                return build_html(REPO_ROOT, label=f"vehicle file {vehicle}: ", provenance=records)
            out_dir.mkdir(parents=True, exist_ok=True)
            (out_dir / MARKER).write_text("written by clutchstudy book\n", encoding="utf-8")
            return build_html(REPO_ROOT, out_dir, label=f"vehicle file {vehicle}: ", provenance=records)
        finally:
            shutil.rmtree(scratch, ignore_errors=True)
