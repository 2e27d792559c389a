"""Every page's sentences about a result agree with the statuses the book shows.

The test reads each built page's text, as a reader would, and checks its
claims against what the book itself shows elsewhere:

* **Regimes.** Each drive-off page shows its launch's status in its first
  table (fixed point, release limited, ...).  A claim "profile N (regime)",
  the form :func:`clutchstudy.driveoff_report.regime_claim` writes, must name
  that status; so must any sentence that speaks of one profile only and
  calls it a fixed point or release-limited.
* **Calibrated or predicted.** A page whose banner says the vehicle is not
  calibrated to the paper must not call any of its numbers a calibration
  target.
* **Extrapolated.** A page that flags a result as extrapolated says in words
  that it lies outside the life curve.
* **Another vehicle's book is about that vehicle**: none of its pages names
  the reference truck or its laden mass.

For the reference book, the "any truck" book (``conftest.user_vehicle_book``, a
``yaml.safe_dump`` copy) and a light and a heavy truck
(``conftest.claims_vehicle_book``).
"""
import re

import pytest
from bs4 import BeautifulSoup

from clutchstudy.driveoff_report import REGIME_WORDS

PAGES = [f"book/{name}.html" for name in (
    "intro", "model", "reference_truck", "pedal", "driver_zone", "driveoff_profile_1", "driveoff_profile_2",
    "driveoff_profile_3", "thermal", "life", "experiment", "table1", "compare", "sensitivity",
    "driver_variability", "design", "errata_effects", "example", "provenance", "your_vehicle")]

#: "profile N (regime)", as regime_claim writes it.
CLAIM = re.compile(r"profile (\d) \((" + "|".join(map(re.escape, REGIME_WORDS.values())) + r")\)")

#: Words that call a launch's regime, and the status they claim.
LOOSE = {"fixed point": "fixed_point", "release-limited": "release_limited", "release limited": "release_limited"}

#: Sentences that call a number a calibration target (not "no calibration target", not the explanation of the term).
TARGET_CLAIM = re.compile(r"\b(?:is|are) (?:a |its |their )?\**calibration targets?\b|calibration targets within")

REFERENCE_WORDS = ("Reference 6x4 heavy truck", "51.9 t")


def article_text(path) -> str:
    soup = BeautifulSoup(path.read_text(encoding="utf-8"), "html.parser")
    article = soup.find("article") or soup.body
    return " ".join(article.get_text(" ").split())


def shown_statuses(html) -> dict:
    """Each profile's drive-off status as its page's first table shows it ("release limited" -> release_limited)."""
    statuses = {}
    for profile in (1, 2, 3):
        soup = BeautifulSoup((html / f"book/driveoff_profile_{profile}.html").read_text(encoding="utf-8"),
                             "html.parser")
        for row in soup.find_all("tr"):
            cells = [" ".join(cell.get_text(" ").split()) for cell in row.find_all(["td", "th"])]
            if cells and cells[0] == "status":
                statuses[profile] = cells[2].replace(" ", "_")
                break
    assert sorted(statuses) == [1, 2, 3], "every drive-off page shows its status"
    return statuses


def sentences(text):
    return re.split(r"(?<=[.;])\s+", text)


def claim_problems(html) -> list[str]:
    """Every sentence of the book's pages that contradicts a status the book shows."""
    statuses = shown_statuses(html)
    problems = []
    for page in PAGES:
        path = html / page
        if not path.is_file():
            continue
        text = article_text(path)
        for sentence in sentences(text):
            claims = CLAIM.findall(sentence)
            for profile, words in claims:
                if REGIME_WORDS[statuses[int(profile)]] != words:
                    problems.append(f"{page}: profile {profile} is {statuses[int(profile)]}, the page says "
                                    f"{words!r}: {sentence[:200]}")
            profiles = set(re.findall(r"profile (\d)", sentence))
            if claims or len(profiles) != 1:
                continue
            (profile,) = profiles
            for words, status in LOOSE.items():
                spoken = sentence.replace("no fixed point", "")
                if words in spoken and statuses[int(profile)] != status:
                    problems.append(f"{page}: profile {profile} is {statuses[int(profile)]}, the page calls it "
                                    f"{words!r}: {sentence[:200]}")
        if "not calibrated to the paper" in text:
            for sentence in sentences(text):
                if TARGET_CLAIM.search(sentence):
                    problems.append(f"{page}: a calibration target of a vehicle not calibrated to the paper: "
                                    f"{sentence[:200]}")
        if re.search(r"\bExtrapolated\b", text) and "outside the life curve" not in text:
            problems.append(f"{page}: flags an extrapolated result without saying it lies outside the life curve")
    return problems


def test_reference_book_claims_agree_with_its_statuses(book_html):
    assert claim_problems(book_html) == []


def test_any_truck_book_claims_agree_and_name_no_reference_value(user_vehicle_book):
    html = user_vehicle_book[1]
    assert claim_problems(html) == []
    found = [(page, words) for page in PAGES if (html / page).is_file()
             for words in REFERENCE_WORDS if words in article_text(html / page)]
    assert found == [], "the reference truck's words or values in another vehicle's book"


def test_light_and_heavy_truck_books_claims_agree(claims_vehicle_book):
    html = claims_vehicle_book[1]
    assert claim_problems(html) == []
    found = [(page, words) for page in PAGES if (html / page).is_file()
             for words in REFERENCE_WORDS if words in article_text(html / page)]
    assert found == []
