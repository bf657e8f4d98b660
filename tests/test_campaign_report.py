"""Acceptance rates per bin come with their Wilson score intervals."""

from __future__ import annotations

import pandas as pd
import pytest

from mrmgen.runtime.campaign import report
from mrmgen.runtime.campaign.spec import parse_vary


@pytest.mark.parametrize(
    "accepted, samples, low, high",
    # Wilson (1927) score intervals at 95 %, z = 1.959964, from the closed form
    # (p + z^2/2n -+ z sqrt(p(1-p)/n + z^2/4n^2)) / (1 + z^2/n)
    [
        (0, 10, 0.0, 0.277533),
        (5, 10, 0.236593, 0.763407),
        (10, 10, 0.722467, 1.0),
        (97, 100, 0.915481, 0.989745),
    ],
)
def test_wilson_interval_matches_the_closed_form(accepted, samples, low, high):
    lo, hi = report.wilson_interval(accepted, samples)
    assert lo == pytest.approx(low, abs=1e-6) and hi == pytest.approx(high, abs=1e-6)


def test_every_bin_and_the_total_carry_their_interval():
    v = parse_vary("human.stiffness=0:10")
    df = pd.DataFrame({"human.stiffness": [0.5, 1.5, 9.0, 9.5, 9.9], "accepted": [True, False, True, True, False]})
    bins = report._bins(df, v)
    assert [b["samples"] for b in bins] == [2, 0, 0, 0, 3]
    assert bins[1]["interval"] is None and bins[1]["rate"] is None  # an empty bin claims nothing
    assert bins[0]["interval"] == pytest.approx(report.wilson_interval(1, 2))
    assert bins[4]["rate"] == pytest.approx(2 / 3)
    low, high = bins[4]["interval"]
    assert low < 2 / 3 < high and high - low > 0.5  # three samples say little
    text = report.table(
        {
            "samples_finished": 5,
            "samples_requested": 5,
            "computed_this_run": 5,
            "accepted": 3,
            "acceptance_rate": 0.6,
            "acceptance_interval": report.wilson_interval(3, 5),
            "diverged": 0,
            "criteria": {},
            "by_key": {v.key: bins},
            "worst": {},
        }
    )
    assert "60.0 % (23-88 %)" in text and "66.7 % (21-94 %)" in text
