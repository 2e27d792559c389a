"""Shared fixtures: one HTML build of the book, reused by the book and browser tests.

The run also stands in for a machine whose numpy takes other SIMD paths
(:func:`pytest_configure`): nbval's kernels, and every other process the tests
start, run with numpy's dispatched CPU features turned off, and the kernels
with the package's calls of numpy's transcendental functions moved by a few ulp
(``tests/ulp_shift``).  The committed notebooks were executed without either,
so nbval passing means the published records do not depend on them.
"""
import os
import shutil
from pathlib import Path

# xdist's two workers share the machine's two cores with each other and with the processes they start
# (notebook kernels, a book's build, the commands under test): numba's parallel loops then spend more time
# at their barriers than they save (200 trucks' lives took 27.6 s on two threads and 17.4 s on one, the
# other core busy).  One thread each, set before numba is imported; results do not depend on the thread
# count (tests/simulation/test_batch.py runs a batch on two threads in a process of its own).
if os.environ.get("PYTEST_XDIST_WORKER"):
    os.environ.setdefault("NUMBA_NUM_THREADS", "1")

import pytest  # noqa: E402

from clutchstudy.publishing.book import BOOK_SOURCES, REPO_ROOT, build_book, build_html  # noqa: E402
from clutchstudy.publishing.bookext import REPOSITORY_ENV  # noqa: E402

#: The folder whose ``sitecustomize`` moves the kernels' numpy results by a few ulp.
ULP_SHIFT = Path(__file__).parent / "ulp_shift"


def dispatched_cpu_features() -> list[str]:
    """The CPU features numpy chooses kernels by at run time (its build's dispatch list)."""
    try:
        from numpy._core._multiarray_umath import __cpu_dispatch__
    except ImportError:  # numpy 1.x
        from numpy.core._multiarray_umath import __cpu_dispatch__
    return list(__cpu_dispatch__)


def pytest_configure(config):
    """Processes the tests start take numpy's baseline kernels, and kernels the few-ulp shift.

    This process keeps the numpy it has imported; environment variables reach
    only what it starts.  On a machine with AVX-512 this turns off the
    kernels whose last bits differ from other machines'; everywhere it
    switches from the machine's own path to numpy's baseline one.
    """
    os.environ["NPY_DISABLE_CPU_FEATURES"] = " ".join(dispatched_cpu_features())
    paths = os.environ.get("PYTHONPATH", "").split(os.pathsep)
    if str(ULP_SHIFT) not in paths:  # xdist's workers inherit the controller's setting
        os.environ["PYTHONPATH"] = os.pathsep.join(filter(None, [str(ULP_SHIFT), *paths]))


def built_book_group(item) -> str | None:
    """Which built book a test needs ("reference book", "other vehicle's book"), or None."""
    names = set(getattr(item, "fixturenames", ()))
    if "built_book" in names:
        return "reference book" if item.callspec.params["built_book"] == "reference" else "other vehicle's book"
    if "user_vehicle_book" in names:
        return "other vehicle's book"
    if "book_html" in names:
        return "reference book"
    if "heavy_vehicle_book" in names:
        return "heavy truck's book"
    return None


def pytest_collection_modifyitems(items):
    """Mark ``book`` every test that needs a built book and nbval's cells, so that ``-m "not book"`` is the fast loop.

    Also groups the tests for ``pytest -n 2 --dist loadgroup`` (``make test``):
    the tests of each built book in one group, so that each book is built
    once (and the two books on different workers), and the rest by file, so
    that a notebook's cells run in order in one kernel and a module's
    fixtures are made once.
    """
    for item in items:
        book = built_book_group(item)
        if book is not None or item.path.suffix == ".ipynb":
            item.add_marker(pytest.mark.book)
        item.add_marker(pytest.mark.xdist_group(book or item.path.name))


@pytest.fixture(scope="session")
def truck():
    """The reference truck, from its vehicle file (the specs are frozen: one object serves every test)."""
    from clutchstudy.base.paths import REFERENCE_VEHICLE
    from clutchstudy.vehicles.vehicle import load_vehicle

    return load_vehicle(REPO_ROOT / REFERENCE_VEHICLE)


@pytest.fixture(scope="session")
def reference(truck):
    """The reference truck, under the name the tests that compare it with another vehicle use."""
    return truck


@pytest.fixture(scope="session")
def book_html(tmp_path_factory):
    """The book built from the committed notebooks (nothing executed), in a temporary folder.

    Built from a copy of the sources so that the tests neither need nor touch
    the repository's own ``_build``.  Returns the ``_build/html`` folder.
    """
    root = tmp_path_factory.mktemp("book")
    # the repository URL as a local build knows it: from the checkout alone, whatever CI sets
    hidden = {name: os.environ.pop(name) for name in REPOSITORY_VARIABLES if name in os.environ}
    for source in BOOK_SOURCES:
        path = REPO_ROOT / source
        if path.is_dir():
            shutil.copytree(path, root / source,
                            ignore=shutil.ignore_patterns("_build", ".ipynb_checkpoints"))
        else:
            shutil.copy2(path, root / source)
    try:
        return build_html(root)
    finally:
        os.environ.update(hidden)


#: The vehicle of the "any truck" book: the reference truck as a program would write
#: it (yaml.safe_dump: no comments, no `calibrated:` list, no `sources:`), with another
#: name, mass and grade, in a folder of its own.  A light truck: it launches
#: release-limited on all three profiles and ends its cycle cooler than it starts.
USER_VEHICLE = {"name": "Test light truck, program-written", "mass": "20 t", "grade": "6 %"}

#: The repository URL the "any truck" book is built with (no network: only shown as a link).
USER_REPOSITORY = "https://github.com/example-owner/clutchstudy"

#: Environment variables through which a build learns the repository's URL (clutchstudy.publishing.bookext).
REPOSITORY_VARIABLES = (REPOSITORY_ENV, "GITHUB_SERVER_URL", "GITHUB_REPOSITORY")


#: What an earlier build of the "any truck" book left in its output folder (see ``user_vehicle_book``).
EARLIER_OUTPUT = "earlier-build.txt"


@pytest.fixture(scope="session")
def committed_notebooks():
    """The bytes of every committed notebook, read before any test builds a book."""
    from clutchstudy.publishing.book import NOTEBOOKS

    return {nb.output: (REPO_ROOT / nb.output).read_bytes() for nb in NOTEBOOKS}


@pytest.fixture(scope="session")
def user_vehicle_book(tmp_path_factory, committed_notebooks):
    """The whole book built for :data:`USER_VEHICLE`; returns (vehicle file, ``_build/html``).

    Built once per run, into the output folder of an earlier build (marked,
    holding :data:`EARLIER_OUTPUT`), so that the same build shows that a
    complete build replaces what was there.
    """
    from clutchstudy.publishing.book import MARKER

    folder = tmp_path_factory.mktemp("elsewhere")
    vehicle = write_program_vehicle(folder, "light-truck", USER_VEHICLE)
    earlier = folder / "book"
    earlier.mkdir()
    (earlier / MARKER).write_text("written by clutchstudy book\n")
    (earlier / EARLIER_OUTPUT).write_text("an earlier build")
    saved = os.environ.get(REPOSITORY_ENV)
    os.environ[REPOSITORY_ENV] = USER_REPOSITORY
    try:
        html = build_book(vehicle, out_dir=earlier, jobs=2)
    finally:
        os.environ.pop(REPOSITORY_ENV)
        if saved is not None:
            os.environ[REPOSITORY_ENV] = saved
    return vehicle, html


#: The heavy truck of the page-claims test, written like :data:`USER_VEHICLE`: it mixes fixed
#: points and a release-limited launch and heats its plate to about 240 °C.  Its book is a
#: third build, too long for ``make test`` (``pytest -m extra_books`` builds it).
HEAVY_VEHICLE = {"name": "Test heavy truck, program-written", "mass": "58 t", "grade": "10 %"}


def write_program_vehicle(folder, stem, changes):
    """The reference truck as ``yaml.safe_dump`` writes it (no comments, no ``calibrated:``, no ``sources:``),
    with ``changes`` (name, mass, grade), as ``folder/stem.yaml``; returns the path."""
    import yaml

    from clutchstudy.vehicles.vehicle import REFERENCE_LIFE_CURVE

    document = yaml.safe_load((REPO_ROOT / "data/vehicles/reference-truck.yaml").read_text(encoding="utf-8"))
    for key in ("calibrated", "sources"):
        document.pop(key)
    document["name"] = changes["name"]
    document["vehicle"]["mass"] = changes["mass"]
    document["road"]["grade"] = changes["grade"]
    # Absolute: the file lives far from the repository's life curve.
    document["life"]["curve_file"] = str(REFERENCE_LIFE_CURVE)
    vehicle = folder / f"{stem}.yaml"
    vehicle.write_text(yaml.safe_dump(document, sort_keys=False), encoding="utf-8")
    return vehicle


@pytest.fixture(scope="session")
def heavy_vehicle_book(tmp_path_factory):
    """The whole book built for :data:`HEAVY_VEHICLE`; returns (vehicle file, ``_build/html``)."""
    folder = tmp_path_factory.mktemp("heavy")
    vehicle = write_program_vehicle(folder, "heavy-truck", HEAVY_VEHICLE)
    return vehicle, build_book(vehicle, out_dir=folder / "book", jobs=2)


@pytest.fixture(params=["reference", "other vehicle"])
def built_book(request):
    """The HTML of the reference book, and of another vehicle's book."""
    if request.param == "reference":
        return request.getfixturevalue("book_html")
    return request.getfixturevalue("user_vehicle_book")[1]
