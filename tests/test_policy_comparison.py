"""Item 7 of issue 23: the policy table's coefficient-lag rows, the shares of the
achievable gain and the ``policy-comparison`` figure, from short runs."""
from __future__ import annotations

import json
import math

import numpy as np
import pytest

import studies.switching as sw
from studies import policy_comparison as pc

CAR = {"ms": 240.0, "mu": 36.0, "ks": 16000.0, "ku": 160000.0}
SHORT = dict(pc.RUN, first=16.0, fine=4.0, coefficient_first=8.0)


@pytest.fixture(scope="module")
def short_table():
    return pc.policy_table(run=SHORT, controllers={"skyhook continuous": ("continuous", 1.0),
                                                   "ADD": ("add", 1.0)}, lags=(0.0,))


def test_coefficient_lag_row_agrees_with_an_independent_run(short_table):
    """A coefficient-lagged row against random_road_rms(coefficient_lag=0.01) on another road
    (its own step extrapolation), within 4 combined standard errors; the rows are labelled
    by damper and the coefficient rows ran their own, shorter road."""
    rows = {(r["controller"], r["damper"]): r for r in short_table}
    assert set(rows) == {("passive", "passive"), ("skyhook continuous", "ideal"), ("ADD", "ideal"),
                         ("skyhook continuous", "10 ms coefficient lag"), ("ADD", "10 ms coefficient lag")}
    row = rows[("skyhook continuous", "10 ms coefficient lag")]
    assert row["road"] == 8.0 and row["coefficient_lag"] == 0.01 and row["lag"] == 0.0
    coff, con = 0.2 * 2 * 0.25 * math.sqrt(CAR["ks"] * CAR["ms"]), 2.2 * 2 * 0.25 * math.sqrt(CAR["ks"] * CAR["ms"])
    other = sw.random_road_rms("continuous", **CAR, coff=coff, con=con, alpha=1.0, duration=32.0, seed=11,
                               coefficient_lag=0.01)
    passive = pc.best_passive()
    for index in pc.INDICES:
        rms = math.sqrt(other[index])
        se = 0.5 * other["uncertainty"][index] / rms
        assert abs(row[index]["rms"] - rms) < 4 * math.hypot(row[index]["ratio_se"] * passive[index]["rms"], se)
    assert "| skyhook continuous | 10 ms coefficient |" in pc.format_table(short_table)


def test_share_and_its_error_against_sampling():
    """(1 - ratio) / (1 - bound): 1 at the bound, 0 at passive; its standard error against the
    spread of the share over normal draws of the ratio and the bound."""
    bound = {i: {"ratio": 0.62, "se": 0.013} for i in pc.BOUND_INDICES}
    record = {i: {"ratio": 0.80, "ratio_se": 0.004} for i in pc.BOUND_INDICES}
    share, se = pc.shares(record, bound)["acceleration"]
    assert share == pytest.approx(0.2 / 0.38, rel=1e-15)
    rng = np.random.default_rng(1)
    r = 0.80 + 0.004 * rng.standard_normal(200_000)
    b = 0.62 + 0.013 * rng.standard_normal(200_000)
    assert se == pytest.approx(np.std((1 - r) / (1 - b)), rel=0.03)
    at_bound = {i: {"ratio": 0.62, "ratio_se": 0.0} for i in pc.BOUND_INDICES}
    passive = {i: {"ratio": 1.0, "ratio_se": 0.0} for i in pc.BOUND_INDICES}
    assert pc.shares(at_bound, bound)["weighted_acceleration"][0] == pytest.approx(1.0, rel=1e-15)
    assert pc.shares(passive, bound)["weighted_acceleration"][0] == 0.0


def test_summary_names_the_most_comfortable_controller_per_damper(short_table):
    bound = {i: {"ratio": 0.62, "se": 0.013} for i in pc.BOUND_INDICES}
    text = pc.summary(short_table, bound)
    rows = [r for r in short_table if r["damper"] == "ideal"]
    best = min(rows, key=lambda r: r["acceleration"]["ratio"])
    share = (1 - best["acceleration"]["ratio"]) / 0.38
    line = next(line for line in text.splitlines() if line.startswith("- ideal damper:"))
    assert f"raw acceleration: {best['controller']}, {best['acceleration']['ratio']:.3f}" in line
    assert f"{100 * share:.0f} +- " in line
    assert any(line.startswith("- damper with a 10 ms coefficient lag:") for line in text.splitlines())


def test_policy_figure_renders_from_a_short_run(short_table, tmp_path):
    """The figure of the short table: PDF and PNG written, two panels, one point per row and
    panel, the bound's line at the bound given."""
    bound = {i: {"ratio": 0.62 + 0.05 * k, "se": 0.01} for k, i in enumerate(pc.BOUND_INDICES)}
    fig = pc._figure(tmp_path / "policy-comparison.png", short_table, bound)
    assert (tmp_path / "policy-comparison.pdf").read_bytes()[:5] == b"%PDF-"
    assert (tmp_path / "policy-comparison.png").stat().st_size > 10_000
    axes = [ax for ax in fig.axes]
    assert len(axes) == 2
    rows = [r for r in short_table if r["controller"] != "passive"]
    for ax, index in zip(axes, pc.BOUND_INDICES):
        points = sorted((line.get_xdata()[0], line.get_ydata()[0]) for line in ax.lines
                        if line.get_marker() in set(pc._MARKERS.values()))
        assert points == sorted((r["tire"]["ratio"], r[index]["ratio"]) for r in rows)
        dashed = [line for line in ax.lines if line.get_linestyle() == "--"]
        assert [line.get_ydata()[0] for line in dashed] == [bound[index]["ratio"]]


def test_checked_in_table_has_every_damper_and_the_report_answers():
    table = json.loads(pc.RESULTS.read_text())
    dampers = [r["damper"] for r in table[1:]]
    assert dampers == [pc.damper_name(lag=lag) for lag in pc.LAGS for _ in pc.CONTROLLERS] + \
        [pc.damper_name(coefficient_lag=tau) for tau in pc.COEFFICIENT_LAGS for _ in pc.CONTROLLERS]
    from studies.report import _policy_lines

    lines = _policy_lines()
    assert sum(line.startswith("- ") for line in lines) == len(pc.LAGS) + len(pc.COEFFICIENT_LAGS)
