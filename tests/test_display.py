"""Numbers as printed: their significant digits (clutchstudy.base.display), and a life beyond a truck's service
in words (clutchstudy.study.duty.life_statement)."""
import math

import pytest

from clutchstudy.base.display import SERVICE_LIFE, fixed, signed_deviation, significant
from clutchstudy.base.paths import REPO_ROOT
from clutchstudy.study.duty import life_in, life_statement, load_duty


@pytest.mark.parametrize("value, text", [
    (612_345.0, "612,000"), (42.34, "42.3"), (5.0, "5"), (0.012345, "0.0123"), (99.96, "100"),
    (-1234.5, "-1,230"), (-0.0004, "-0.0004"), (0.0, "0"), (-0.0, "0"),
    # the life: 7.67e30 as a float holds the noise digits 7,670,000,000,000,000,456,508,047,360
    (7.67e30, "7.67e+30"), (9.58273999014131e23, "9.58e+23"), (123_456_789_012_345.0, "123,000,000,000,000"),
    (math.nan, "nan"), (math.inf, "inf"),
])
def test_a_number_is_printed_at_its_significant_digits(value, text):
    assert significant(value) == text


def test_no_digit_beyond_the_significant_ones_is_ever_printed():
    for exponent in range(-5, 40):
        for mantissa in (1.0, 1.234567, 7.67, 9.999):
            digits = [c for c in significant(mantissa * 10.0 ** exponent).split("e")[0] if c.isdigit()]
            assert len("".join(digits).strip("0")) <= 3, (mantissa, exponent)


@pytest.mark.parametrize("value, decimals, text", [(-0.3, 0, "0"), (-0.04, 1, "0.0"), (-0.6, 0, "-1"),
                                                   (12.345, 1, "12.3"), (0.0, 0, "0")])
def test_a_temperature_that_rounds_to_zero_has_no_sign(value, decimals, text):
    assert fixed(value, decimals) == text


def test_a_life_beyond_a_trucks_service_is_said_in_words():
    """The duty's own service life (SERVICE_LIFE's years at its operating hours) decides, in any unit."""
    spec = load_duty(REPO_ROOT / "data" / "duties" / "urban-delivery.yaml")
    service_h = SERVICE_LIFE["years"] * spec.operating_time_per_year / 3600.0
    assert life_statement(0.5 * service_h, "h", spec) == f"{significant(0.5 * service_h)} h"
    for unit in ("h", "km", "years"):
        beyond = life_in(unit, 1.01 * service_h * 3600.0, spec)
        assert life_statement(beyond, unit, spec).startswith("longer than the truck's service life (more than 30 years")
        assert life_statement(beyond, unit, spec, short=True) == "beyond service life (> 30 years)"
    # the lives: 187e12 years and 7.67e30 km are never printed as numbers
    assert "e+" not in life_statement(187e12, "years", spec) and "e+" not in life_statement(7.67e30, "km", spec)
    assert life_statement(math.inf, "km", spec) == "no wear"


def test_a_deviation_that_rounds_to_zero_has_no_sign():
    """Table 1's pages, its markdown and the results page print a deviation one way."""
    assert signed_deviation(-0.0002) == signed_deviation(0.0004) == "0.0"
    assert signed_deviation(-0.06) == "-0.1"
    assert signed_deviation(12.34) == "+12.3"
