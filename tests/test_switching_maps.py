"""The section 6.2 comparison (studies/switching_maps.py) on a small plane, against the closed
forms evaluated here, the (2.16) optimum of the passive damper, and the stored study."""
import math
import struct

import numpy as np
import pytest

import studies.comfort as comfort
import studies.switching as sw
import studies.switching_maps as sm
from studies import figure_style
from generated.quarter_car import mean_square

CAR = dict(sw.STUDY_CAR)
SMALL = {"grid": {"zeta_off": (0.05, 0.1, 2), "zeta_difference": (0.1, 0.6, 2)},
         "variants": (("on-off", 0.01), ("continuous", 0.0)),
         "run": {**sm.RUN, "first": 32.0, "fine": 16.0, "cap": 64.0}}


@pytest.fixture(scope="module")
def study():
    return sm.map_study(**SMALL)


def test_every_point_of_the_plane_is_compared_with_the_closed_forms_there(study):
    assert len(study["points"]) == len(sm.CONFIGURATIONS) * 2 * 4
    scale = 2 * math.sqrt(CAR["ks"] * CAR["ms"])
    for p in study["points"]:
        assert p["coff"] == pytest.approx(p["zeta_off"] * scale)  # (5.24)
        assert p["con"] == pytest.approx((p["zeta_off"] + p["zeta_difference"]) * scale)  # (5.23)
        closed = mean_square(**CAR, coff=p["coff"], con=p["con"], alpha=p["alpha"], S0=1.0)
        for key, r in p["responses"].items():
            value = float(closed[key]) if key in closed else comfort.linear_weighted_acceleration(
                **CAR, coff=p["coff"], con=p["con"], alpha=p["alpha"])
            assert r["closed"] == pytest.approx(value, rel=1e-12)
            assert r["rms"] == pytest.approx(math.sqrt(r["mean"]), rel=1e-12)
            assert r["verdict"] == sw.verdict(r["rel_diff"], r["rel_uncertainty"])
        assert p["chains"] >= 8 and p["duration"] >= 32.0
    assert {p["lag"] for p in study["points"]} == {0.0, 0.01}


def test_trust_counts_every_cell_once(study):
    for row in sm.trust(study):
        for key in sm.INDICES:
            assert sum(row[key].values()) == row["points"] == 4
        assert row["all_within"] <= min(row[key]["within"] for key in sm.INDICES)


def test_linear_maps_are_the_closed_forms_on_the_fine_grid():
    maps = sm.linear_maps()
    scale = 2 * math.sqrt(CAR["ks"] * CAR["ms"])
    for i, j in [(0, 0), (7, 30), (40, 40)]:
        zo, zd = maps["zeta_off"][j], maps["zeta_difference"][i]
        closed = mean_square(**CAR, coff=zo * scale, con=(zo + zd) * scale, alpha=0.5)
        assert maps["hybrid"]["tire"][i, j] == pytest.approx(float(closed["tire"]), rel=1e-12)
    assert maps["zeta_off"][0] == 0.01 and maps["zeta_difference"][-1] == 0.6  # section 5.4.1's plane


def test_best_points_are_the_smallest_indices(study):
    maps = sm.linear_maps()
    for b in sm.best_points(study):
        cells = [p for p in study["points"]
                 if (p["configuration"], p["policy"], p["lag"]) == (b["configuration"], b["policy"], b["lag"])]
        smallest = min(math.sqrt(p["responses"][b["response"]]["mean"]) for p in cells)
        assert b["real"]["rms"] == pytest.approx(smallest, rel=1e-12)
        assert b["linear"]["rms"] == pytest.approx(math.sqrt(np.min(maps[b["configuration"]][b["response"]])))


def test_best_passive_damper_for_comfort_is_the_2_16_optimum_and_the_weighted_one_a_minimum():
    best = sm.passive_optimum()
    # (2.16): E[a^2] is smallest at cs = ks sqrt((ms + mu) / ku), Table 5.2's 664.53 N s/m
    assert best["acceleration"]["cs"] == pytest.approx(CAR["ks"] * math.sqrt((CAR["ms"] + CAR["mu"]) / CAR["ku"]),
                                                       rel=1e-9)
    cs = best["weighted_acceleration"]["cs"]
    value = comfort.linear_weighted_acceleration(**CAR, coff=cs, con=cs, alpha=0.5)
    for factor in (0.98, 1.02):
        c = cs * factor
        assert comfort.linear_weighted_acceleration(**CAR, coff=c, con=c, alpha=0.5) > value
    assert best["weighted_acceleration"]["rms"] == pytest.approx(math.sqrt(value), rel=1e-12)


def test_comfort_gain_is_the_best_real_point_over_the_best_passive_damper(study):
    gain = sm.comfort_gain(study)
    for response in ("acceleration", "weighted_acceleration"):
        g = gain[response]
        for r in g["real"]:
            assert r["ratio"] == pytest.approx(r["rms"] / g["passive"]["rms"], rel=1e-12)
        assert g["best"]["ratio"] == min(r["ratio"] for r in g["real"])
        assert g["linear"]["ratio"] < 1  # the linear model promises better than passive on the plane
    text = sm.summary(study)
    assert f"{gain['acceleration']['best']['ratio']:.3f}" in text
    assert f"{gain['weighted_acceleration']['best']['ratio']:.3f}" in text


def test_claims_count_the_points_where_the_hybrid_is_best(study):
    """The linear model's fractions from the generated closed forms evaluated here; the real
    dampers' from the estimates; every fraction is of the simulated points."""
    checks = sm.claims(study)
    positions = {(p["zeta_off"], p["zeta_difference"]) for p in study["points"]}
    for c in checks:
        assert c["points"] == len(positions) and 0.0 <= c["fraction"] <= 1.0
    scale = 2 * math.sqrt(CAR["ks"] * CAR["ms"])
    for response in ("acceleration", "tire"):
        count = 0
        for zo, zd in positions:
            values = {name: float(mean_square(**CAR, coff=zo * scale, con=(zo + zd) * scale, alpha=alpha)[response])
                      for name, alpha in sm.CONFIGURATIONS.items()}
            count += values["hybrid"] < min(values["skyhook"], values["groundhook"])
        linear = next(c for c in checks if (c["claim"], c["damper"], c["response"]) == ("hybrid_best", "linear model",
                                                                                         response))
        assert linear["fraction"] == count / len(positions)


def test_stored_study_was_made_by_the_current_settings_and_is_consistent():
    """results/switching_maps.json (make reproduce) matches the code's settings, its closed forms
    are those of the generated evaluators and its verdicts follow the two-standard-error rule."""
    stored = sm.load()
    assert stored is not None, "results/switching_maps.json is missing or stale: run python -m studies.switching_maps"
    assert len(stored["points"]) == len(sm.CONFIGURATIONS) * len(sm.VARIANTS) * sm.GRID["zeta_off"][2] ** 2
    for p in stored["points"][::37]:
        closed = sw.closed_forms(**CAR, coff=p["coff"], con=p["con"], alpha=p["alpha"])
        for key, r in p["responses"].items():
            assert r["closed"] == pytest.approx(closed[key], rel=1e-8)  # stored to 9 digits
            # the verdict is the run's, from unrounded values: the rule on the stored ones (the
            # uncertainty to 2 digits) agrees unless they sit within that rounding of a boundary
            if r["verdict"] != sw.verdict(r["rel_diff"], r["rel_uncertainty"]):
                margin = abs(abs(abs(r["rel_diff"]) - 0.05) - 2 * r["rel_uncertainty"])
                assert margin <= 2 * 0.05 * r["rel_uncertainty"] + 1e-5, (p["i"], p["j"], key)


def png_size(path):
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and data[12:16] == b"IHDR"
    return struct.unpack(">II", data[16:24])


def test_figures_are_the_four_maps_written_as_pngs(study, tmp_path, monkeypatch):
    monkeypatch.setattr(sm, "_current_study", lambda: study)  # the small study: this checks the drawing
    builders = sm.figures()
    assert set(builders) == {"switching-map-acceleration", "switching-map-weighted-acceleration",
                             "switching-map-suspension", "switching-map-tire"}
    for name, build in builders.items():
        path = tmp_path / f"{name}.png"
        with figure_style.formats("png"):
            build(path)
        width, height = png_size(path)
        assert width > 800 and height > 600 and path.stat().st_size > 30_000


def test_figures_run_the_study_when_none_is_stored_for_the_settings(tmp_path, monkeypatch):
    monkeypatch.setattr(sm, "RESULTS", tmp_path / "missing.json")
    monkeypatch.setattr(sm, "map_study", lambda *args, **kwargs: {"computed": True})
    sm._figure_study.cache_clear()
    assert sm._current_study() == {"computed": True}
    sm._figure_study.cache_clear()
