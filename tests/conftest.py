"""Shared fixtures: one HTML build of the book, reused by the book and browser tests."""
import os
import shutil

import pytest

from clutchstudy.book import BOOK_SOURCES, REPO_ROOT, build_book, build_html
from clutchstudy.bookext import REPOSITORY_ENV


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
#: name, mass and grade, in a folder of its own.
USER_VEHICLE = {"name": "Test tractor, program-written", "mass": "40 t", "grade": "8 %"}

#: The repository URL the "any truck" book is built with (no network: only shown as a link).
USER_REPOSITORY = "https://github.com/example-owner/clutchstudy"

#: Environment variables through which a build learns the repository's URL (clutchstudy.bookext).
REPOSITORY_VARIABLES = (REPOSITORY_ENV, "GITHUB_SERVER_URL", "GITHUB_REPOSITORY")


@pytest.fixture(scope="session")
def user_vehicle_book(tmp_path_factory):
    """The whole book built for :data:`USER_VEHICLE`; returns (vehicle file, ``_build/html``)."""
    folder = tmp_path_factory.mktemp("elsewhere")
    vehicle = write_program_vehicle(folder, "test-tractor", USER_VEHICLE)
    saved = os.environ.get(REPOSITORY_ENV)
    os.environ[REPOSITORY_ENV] = USER_REPOSITORY
    try:
        html = build_book(vehicle, out_dir=folder / "book", jobs=2)
    finally:
        os.environ.pop(REPOSITORY_ENV)
        if saved is not None:
            os.environ[REPOSITORY_ENV] = saved
    return vehicle, html


#: The light and the heavy truck of the page-claims test: the reference truck as a program would
#: write it, with another name, mass and grade (the light one launches release-limited on all three
#: profiles and ends its cycle cooler than it starts; the heavy one mixes fixed points and a
#: release-limited launch and heats its plate to about 240 °C).
CLAIMS_VEHICLES = {"light": {"name": "Test light truck, program-written", "mass": "20 t", "grade": "6 %"},
                   "heavy": {"name": "Test heavy truck, program-written", "mass": "58 t", "grade": "10 %"}}


def write_program_vehicle(folder, stem, changes):
    """The reference truck as ``yaml.safe_dump`` writes it (no comments, no ``calibrated:``, no ``sources:``),
    with ``changes`` (name, mass, grade), as ``folder/stem.yaml``; returns the path."""
    import yaml

    from clutchstudy.vehicle import REFERENCE_LIFE_CURVE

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


@pytest.fixture(scope="session", params=sorted(CLAIMS_VEHICLES))
def claims_vehicle_book(request, tmp_path_factory):
    """The whole book built for a light and for a heavy truck; returns (vehicle file, ``_build/html``)."""
    folder = tmp_path_factory.mktemp(request.param)
    vehicle = write_program_vehicle(folder, f"{request.param}-truck", CLAIMS_VEHICLES[request.param])
    return vehicle, build_book(vehicle, out_dir=folder / "book", jobs=2)


@pytest.fixture(params=["reference", "other vehicle"])
def built_book(request):
    """The HTML of the reference book, and of another vehicle's book."""
    if request.param == "reference":
        return request.getfixturevalue("book_html")
    return request.getfixturevalue("user_vehicle_book")[1]
