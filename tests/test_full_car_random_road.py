"""The full car on a random road (studies/full_car_random_road.py) against computations
of its own: a frequency-domain quadrature of the delayed, partially coherent road written
from ``state_matrices``/``output_matrices``, the ISO 8608 density by hand, the quarter
car by SciPy's Lyapunov solver in absolute coordinates, the eigenvalues by SciPy."""
from __future__ import annotations

import math

import numpy as np
import pytest
import scipy.linalg

import reference
from full_car_road_reference import quadrature
from generated import full_car
from studies import full_car_random_road as study

@pytest.mark.parametrize("tracks", ["isotropic", "identical"])
@pytest.mark.parametrize("config", ["hybrid", "skyhook"])
def test_study_rms_matches_a_frequency_domain_quadrature_with_the_delay(config, tracks):
    speed_kmh = 72.0
    got = study.unit_rms(config, tracks, np.array([speed_kmh]))
    outputs = ["driver_seat_acceleration", "pitch", "front_left_tire", "rear_right_tire"]
    if tracks == "isotropic":
        outputs.append("roll")
    ref = quadrature(config, outputs, speed_kmh / 3.6, tracks)
    ku = full_car.NOMINAL
    assert got["seat_acceleration"][0] == pytest.approx(math.sqrt(ref["driver_seat_acceleration"]), rel=1e-6)
    assert got["pitch"][0] == pytest.approx(math.sqrt(ref["pitch"]), rel=1e-6)
    assert got["front_left_tire_load"][0] == pytest.approx(ku["ku1"] * math.sqrt(ref["front_left_tire"]), rel=1e-6)
    assert got["rear_right_tire_load"][0] == pytest.approx(ku["ku3"] * math.sqrt(ref["rear_right_tire"]), rel=1e-6)
    if tracks == "isotropic":
        assert got["roll"][0] == pytest.approx(math.sqrt(ref["roll"]), rel=1e-6)
    else:
        assert got["roll"][0] < study.ROLL_NOT_EXCITED  # one profile under a symmetric car: no roll


def test_weighted_seat_acceleration_matches_the_quadrature_with_iso_2631_wk():
    got = study.unit_rms("hybrid", "isotropic", np.array([100.0]))
    ref = quadrature("hybrid", ["driver_seat_acceleration"], 100.0 / 3.6, "isotropic", weighted=True)
    assert got["seat_weighted_acceleration"][0] == pytest.approx(math.sqrt(ref["driver_seat_acceleration"]), rel=1e-6)


def test_class_scaling_and_ratios_do_not_depend_on_the_class():
    speeds = np.array([40.0, 72.0, 120.0])
    units = {(c, "isotropic"): study.unit_rms(c, "isotropic", speeds) for c in study.CONFIGURATIONS}
    for road_class, gd in (("A", 16e-6), ("B", 64e-6), ("C", 256e-6), ("D", 1024e-6)):
        s0 = math.pi * 0.1**2 * (speeds / 3.6) * gd  # ISO 8608, waviness 2, by hand
        rms = study.class_rms(units["hybrid", "isotropic"], road_class, speeds)
        np.testing.assert_allclose(rms["pitch"], np.sqrt(s0) * units["hybrid", "isotropic"]["pitch"], rtol=1e-14)
    b = study.class_rms(units["hybrid", "isotropic"], "B", speeds)
    c = study.class_rms(units["hybrid", "isotropic"], "C", speeds)
    np.testing.assert_allclose(b["worst_tire_load"] / c["worst_tire_load"], 0.5, rtol=1e-14)
    passive_b = study.class_rms(units["passive", "isotropic"], "B", speeds)
    passive_d = study.class_rms(units["passive", "isotropic"], "D", speeds)
    hybrid_d = study.class_rms(units["hybrid", "isotropic"], "D", speeds)
    np.testing.assert_allclose(b["seat_weighted_acceleration"] / passive_b["seat_weighted_acceleration"],
                               hybrid_d["seat_weighted_acceleration"] / passive_d["seat_weighted_acceleration"],
                               rtol=1e-13)


def test_summary_table_is_the_unit_rms_times_the_class_density():
    speeds = np.array([40.0, 72.0, 120.0])
    units = study.study(speeds)
    data = study.summary(units, speeds)
    s0 = math.pi * 0.01 * (72.0 / 3.6) * 1024e-6
    row = data["isotropic"]["rms_table"]["groundhook"]["D"]["72"]
    assert row["roll"] == pytest.approx(math.sqrt(s0) * units["groundhook", "isotropic"]["roll"][1], rel=1e-3)
    assert data["identical"]["ratio_to_passive"]["hybrid"]["roll"] is None
    def worst(config):
        return np.max([units[config, "identical"][f"{c}_tire_load"] for c in study.CORNERS], axis=0)
    assert data["identical"]["ratio_range"]["skyhook"]["worst_tire_load"] == pytest.approx(
        [np.min(worst("skyhook") / worst("passive")), np.max(worst("skyhook") / worst("passive"))], rel=1e-3)
    # the passenger seat is the driver's mirror image: same rms on both tracks models
    for tracks in study.TRACKS:
        np.testing.assert_allclose(units["hybrid", tracks]["passenger_seat_weighted_acceleration"],
                                   units["hybrid", tracks]["seat_weighted_acceleration"], rtol=1e-9)


def test_corner_quarter_cars_match_scipy_lyapunov_in_absolute_coordinates():
    q = study.corner_quarter_cars()
    p = full_car.NOMINAL
    ms = p["ms"] * p["lr"] / (2 * (p["lf"] + p["lr"]))
    args = (ms, p["mu1"], p["ks1"], p["ku1"])
    for name in ("acceleration", "tire", "suspension"):
        hybrid = reference.mean_square_lyapunov(name, *args, p["coff1"], p["con1"], 0.5)
        passive = reference.mean_square_lyapunov(name, *args, p["cs1"], p["cs1"], 0.5)
        assert q["front"]["hybrid"][name] == pytest.approx(math.sqrt(hybrid / passive), rel=1e-9)
    assert q["front"]["sprung_mass_kg"] == pytest.approx(ms)


def test_dip_speeds_follow_the_eigenvalues_and_show_in_the_curves():
    A, _ = full_car.state_matrices("passive")
    lam = scipy.linalg.eigvals(A)
    freqs = np.sort(lam[lam.imag > 0].imag) / (2 * math.pi)
    modes = study.body_modes()
    np.testing.assert_allclose([m["frequency_hz"] for m in modes], freqs, rtol=1e-10)
    assert len(modes) == 7 and 0.9 < freqs[0] and freqs[2] < 2.0 and freqs[3] > 10.0  # 3 body, 4 wheel hop
    wheelbase = full_car.NOMINAL["lf"] + full_car.NOMINAL["lr"]
    marks = study.dip_speeds(freqs)
    for m in marks:
        assert m["speed_kmh"] == pytest.approx(3.6 * wheelbase * m["frequency_hz"] / m["k"], rel=1e-12)
        assert 40.0 <= m["speed_kmh"] <= 120.0
    # the body modes' k = 1 lies below 40 km/h: no body-mode mark in the range
    assert all(m["frequency_hz"] > 10.0 for m in marks)
    assert 3.6 * wheelbase * freqs[2] < 40.0
    # a dip of the skyhook car's seat acceleration sits at a heave-type (k = 3/2) mark:
    # the wheel-hop frequency cancelled between front and rear wheels
    speeds = np.arange(60.0, 85.0, 0.5)
    seat = study.unit_rms("skyhook", "identical", speeds)["seat_weighted_acceleration"]
    inner = np.flatnonzero((seat[1:-1] < seat[:-2]) & (seat[1:-1] < seat[2:])) + 1
    assert inner.size == 1
    heave_marks = [m["speed_kmh"] for m in marks if m["k"] == 1.5]
    assert min(abs(speeds[inner[0]] - v) for v in heave_marks) < 0.06 * speeds[inner[0]]


def test_figure_renders_from_a_short_grid(tmp_path):
    pytest.importorskip("matplotlib")
    from studies.figure_style import printed

    with printed():
        fig = study.figure_builder([40.0, 80.0, 120.0])(tmp_path / "full-car-random-road.png")
    assert (tmp_path / "full-car-random-road.png").stat().st_size > 0
    assert (tmp_path / "full-car-random-road.pdf").stat().st_size > 0
    assert len(fig.axes) == 4 and all(len(ax.lines) >= 4 for ax in fig.axes)
