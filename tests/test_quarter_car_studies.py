"""Quarter-car studies (studies/quarter_car.py) against independent computations.

The figures' data are recomputed here from their definitions: dimensional mean squares of
``generated.quarter_car.mean_square`` for the dimensionless trade-offs and the contour maps,
the equations of motion (2.1) solved directly for the chapter 2 transmissibilities, and
quadrature for one contour point.
"""
import doctest
import json
import math
import struct

import numpy as np
import pytest
import scipy.integrate

import studies.quarter_car as study
from studies import figure_style
from generated.quarter_car import frequency_response, mean_square

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
POLICIES = ("passive", "groundhook", "hybrid", "skyhook")


# ----------------------------------------------------------------------------
# Independent models
# ----------------------------------------------------------------------------
def direct_transmissibility(omega, ms, mu, ks, ku, coff, con, alpha):
    """(x2, x1)/x_in from (2.1) with the hooked dampers added to the diagonal of C."""
    dc = con - coff
    M = np.diag([ms, mu])
    C = np.array([[coff + alpha * dc, -coff], [-coff, coff + (1 - alpha) * dc]])
    K = np.array([[ks, -ks], [-ks, ks + ku]])
    out = np.empty((len(omega), 2), dtype=complex)
    for i, w in enumerate(omega):
        out[i] = np.linalg.solve(K - w * w * M + 1j * w * C, [0.0, ku])
    return out[:, 0], out[:, 1]


def chapter_2_dampers():
    """Every damper drawn in Figs 2.3, 2.5, 2.9, 2.11, 2.12 (``coff, con, alpha``)."""
    c = 2 * math.sqrt(study.TABLE_2_1["ks"] * study.TABLE_2_1["ms"])
    dampers = []
    for zeta in (0.1, 0.3, 0.5, 1.0):
        dampers += [(zeta * c, zeta * c, 0.5), (0.0, zeta * c, 1.0), (0.0, zeta * c, 0.0)]
    dampers += [(0.0, 0.3 * c, a) for a in (0.0, 0.25, 0.5, 0.75, 1.0)]
    return dampers


def png_size(path):
    """(width, height) from the IHDR chunk, after checking the signature."""
    data = path.read_bytes()
    assert data[:8] == PNG_SIGNATURE
    assert data[12:16] == b"IHDR"
    return struct.unpack(">II", data[16:24])


# ----------------------------------------------------------------------------
# Figures
# ----------------------------------------------------------------------------
@pytest.mark.parametrize("name", sorted(study.figures()))
def test_figure_is_written_as_a_valid_png(name, tmp_path):
    path = tmp_path / f"{name}.png"
    with figure_style.formats("png"):  # the PDF of a sample of figures: tests/test_figures.py
        study.figures()[name](path)
    width, height = png_size(path)
    assert width > 300 and height > 200
    assert path.stat().st_size > 10_000


def test_figures_cover_the_thesis_figures_of_the_issue():
    expected = {f"fig-2.{n}" for n in (3, 5, 9, 11, 12)}
    expected |= {f"fig-3.{n}" for n in range(2, 9)} | {f"fig-5.{n}" for n in range(2, 11)}
    expected |= {"optimal-alpha-map"}
    assert set(study.figures()) == expected


def test_section_5_3_3_dampers_are_the_table_5_2_optima():
    dampers = study.table_5_2_dampers()
    ms, mu, ks, ku = (study.TABLE_5_1[k] for k in ("ms", "mu", "ks", "ku"))
    assert dampers["comfort optimum"] == pytest.approx(ks * math.sqrt((ms + mu) / ku), rel=1e-14)
    assert math.isinf(dampers["suspension optimum (infinite)"]) and dampers["compromise"] == 980.0
    # the rigid stand-in for infinite damping: suspension deflection is negligible
    omega = np.geomspace(1, 1000, 50)
    h = frequency_response("suspension", omega, ms, mu, ks, ku, study.CS_RIGID, study.CS_RIGID, 0.5)
    assert np.max(np.abs(h)) < 1e-5 * np.max(np.abs(frequency_response("suspension", omega, ms, mu, ks, ku, 980.0, 980.0, 0.5)))


def test_optimal_alpha_map_minimises_each_index_at_sampled_points():
    data = study.optimal_alpha_map(n=40)
    car = study.TABLE_5_1
    c = 2 * math.sqrt(car["ks"] * car["ms"])
    for i, j in ((0, 0), (39, 39), (10, 30)):
        coff = data["zeta_off"][j] * c
        con = coff + data["zeta_difference"][i] * c
        for name in ("acceleration", "suspension", "tire"):
            best = float(data[name][i, j])
            grid = np.linspace(0, 1, 201)
            values = mean_square(car["ms"], car["mu"], car["ks"], car["ku"], coff, con, grid)[name]
            assert float(mean_square(car["ms"], car["mu"], car["ks"], car["ku"], coff, con, best)[name]) <= values.min() * (1 + 1e-12)


def test_fig_3_8_caption_data_holds_the_section_3_4_ratios(tmp_path):
    path = tmp_path / "fig-3.8.png"
    with figure_style.formats("png"):
        study.figures()["fig-3.8"](path)
    caption = json.loads(path.with_suffix(".json").read_text())
    expected = study.section_3_4_ratios()
    assert caption["ratios"] == pytest.approx(expected["ratios"], rel=1e-8)  # stored to 9 digits
    assert caption["inputs"] == expected["inputs"]
    assert caption["section"] == "3.4"


# ----------------------------------------------------------------------------
# Chapter 2: Table 2.1 and the transmissibilities
# ----------------------------------------------------------------------------
def test_table_2_1_is_converted_to_si_with_pound_mass_and_pound_force_per_inch():
    pound = 0.45359237  # kg, exact
    pound_force_per_inch = 0.45359237 * 9.80665 / 0.0254  # N/m, exact: lbf = lb * g_n
    assert study.TABLE_2_1["ms"] == pytest.approx(950 * pound, rel=1e-15)
    assert study.TABLE_2_1["mu"] == pytest.approx(100 * pound, rel=1e-15)
    assert study.TABLE_2_1["ks"] == pytest.approx(200 * pound_force_per_inch, rel=1e-15)
    assert study.TABLE_2_1["ku"] == pytest.approx(1085 * pound_force_per_inch, rel=1e-15)
    assert study.LBF_PER_IN_TO_N_PER_M == pytest.approx(175.126835, abs=5e-7)
    assert study.TABLE_2_1["ms"] == pytest.approx(430.9127515, abs=1e-7)
    assert study.TABLE_2_1["ks"] == pytest.approx(35025.367, abs=1e-3)


@pytest.mark.parametrize("coff, con, alpha", chapter_2_dampers())
def test_transmissibility_equals_the_equations_of_motion_2_1(coff, con, alpha):
    omega = 2 * np.pi * np.geomspace(0.1, 100.0, 60)
    car = study.TABLE_2_1
    got = study.transmissibility(omega, **car, coff=coff, con=con, alpha=alpha)
    x2, x1 = direct_transmissibility(omega, **car, coff=coff, con=con, alpha=alpha)
    np.testing.assert_allclose(got["sprung"], x2, rtol=1e-9)
    np.testing.assert_allclose(got["unsprung"], x1, rtol=1e-9)


@pytest.mark.parametrize("coff, con, alpha", chapter_2_dampers())
def test_transmissibility_tends_to_one_at_low_frequency(coff, con, alpha):
    t = study.transmissibility(1e-5, **study.TABLE_2_1, coff=coff, con=con, alpha=alpha)
    assert abs(t["sprung"] - 1) < 1e-5
    assert abs(t["unsprung"] - 1) < 1e-5


@pytest.mark.parametrize("coff, con, alpha", chapter_2_dampers())
def test_sprung_transmissibility_falls_off_at_high_frequency(coff, con, alpha):
    """x2/x_in ~ ku (ks + coff s) / (ms mu s^4): slope -3 with a damper between the
    masses (passive), -4 without one (the ideal hooks)."""
    hz = np.geomspace(30.0, 100.0, 50)
    t = np.abs(study.transmissibility(2 * np.pi * hz, **study.TABLE_2_1, coff=coff, con=con, alpha=alpha)["sprung"])
    assert np.all(np.diff(t) < 0)
    assert t[-1] < 1e-3
    slope = math.log(t[-1] / t[-2]) / math.log(hz[-1] / hz[-2])
    assert slope == pytest.approx(-3.0 if coff > 0 else -4.0, abs=0.1)


def test_ideal_dampers_follow_the_damping_ratio_2_2():
    car = study.TABLE_2_1
    c = 2 * 0.3 * math.sqrt(car["ks"] * car["ms"])
    assert study.ideal_damper("passive", 0.3) == pytest.approx({"coff": c, "con": c, "alpha": 0.5})
    assert study.ideal_damper("skyhook", 0.3) == pytest.approx({"coff": 0.0, "con": c, "alpha": 1.0})
    assert study.ideal_damper("groundhook", 0.3) == pytest.approx({"coff": 0.0, "con": c, "alpha": 0.0})
    assert study.ideal_damper("hybrid", 0.3, alpha=0.25) == pytest.approx({"coff": 0.0, "con": c, "alpha": 0.25})


# ----------------------------------------------------------------------------
# Chapter 3
# ----------------------------------------------------------------------------
def test_section_3_3_coefficients_are_the_damping_ratios_of_table_3_1():
    car = study.TABLE_3_1
    critical = 2 * math.sqrt(car["ks"] * car["ms"])
    for level in study.CONFIGURATIONS.values():
        # the thesis rounds 2 sqrt(ks ms) = 3919.18 N s/m to 3920
        assert level["cs"] / critical == pytest.approx(level["zeta_s"], rel=3e-4)
        assert level["coff"] == pytest.approx(0.2 * level["cs"], rel=1e-12)
        assert level["con"] == pytest.approx(2.2 * level["cs"], rel=1e-12)


@pytest.mark.parametrize("policy", POLICIES)
def test_frequency_responses_are_the_printed_dampers_of_section_3_3(policy):
    omega = np.array([3.0, 8.0, 70.0])
    got = study.frequency_responses("tire", omega, policy)
    car = study.TABLE_3_1
    for name, level in study.CONFIGURATIONS.items():
        if policy == "passive":
            coff, con, alpha = level["cs"], level["cs"], 0.5
        else:
            coff, con, alpha = level["coff"], level["con"], {"groundhook": 0.0, "hybrid": 0.5, "skyhook": 1.0}[policy]
        x2, x1 = direct_transmissibility(omega, **car, coff=coff, con=con, alpha=alpha)
        # tire deflection per road velocity: (x1 - x_in)/v_in = (x1/x_in - 1)/(j w)
        np.testing.assert_allclose(got[name], (x1 - 1) / (1j * omega), rtol=1e-9)


@pytest.mark.parametrize("policy", POLICIES)
def test_fig_3_5_data_are_the_dimensionless_mean_squares_3_20_to_3_22(policy):
    """Each sampled point, turned back into a dimensional car (not Table 3.1, to show the
    form is dimensionless), reproduces (3.20)-(3.22) from the dimensional mean squares."""
    curves = study.tradeoff_curves(policy)  # the data behind Fig 3.5, as plotted
    ms, ks, S0 = 310.0, 21000.0, 0.7
    critical = 2 * math.sqrt(ks * ms)
    for i, j in [(0, 0), (2, 57), (2, 199), (4, 120), (6, 10), (6, 199)]:
        rk, zeta_s = curves["rk"][i], curves["zeta_s"][j]
        if policy == "passive":
            zeta_off = zeta_on = zeta_s
            alpha = 0.5
        else:
            zeta_off, zeta_on = 0.2 * zeta_s, 2.2 * zeta_s
            alpha = {"groundhook": 0.0, "hybrid": 0.5, "skyhook": 1.0}[policy]
        mu, ku = 0.15 * ms, rk * ks
        e = mean_square(ms, mu, ks, ku, zeta_off * critical, zeta_on * critical, alpha, S0=S0)
        wu = math.sqrt(ku / mu)
        expected = {
            "acceleration": math.sqrt(e["acceleration"] / (math.pi * S0 * wu**3)),  # (3.20)
            "suspension": math.sqrt(e["suspension"] * wu / (math.pi * S0)),  # (3.21)
            "tire": math.sqrt(e["tire"] * wu / (math.pi * S0)),  # (3.22)
        }
        for name, value in expected.items():
            assert curves[name][i, j] == pytest.approx(value, rel=1e-10), (name, rk, zeta_s)


def test_fig_3_5_curves_span_the_damping_and_stiffness_of_section_3_3():
    curves = study.tradeoff_curves("hybrid")
    assert curves["zeta_s"][0] == pytest.approx(0.05) and curves["zeta_s"][-1] == pytest.approx(1.0)
    assert curves["rk"][0] == 5.0 and curves["rk"][-1] == 20.0 and 10.0 in curves["rk"]
    assert (curves["zeta_off"][0], curves["zeta_on"][0]) == pytest.approx((0.010, 0.110))
    assert (curves["zeta_off"][-1], curves["zeta_on"][-1]) == pytest.approx((0.200, 2.200))


def test_section_3_4_ratios_recomputed_from_dimensional_mean_squares():
    car = study.TABLE_3_1
    cs = 2 * 0.25 * math.sqrt(car["ks"] * car["ms"])
    passive = mean_square(**car, coff=cs, con=cs, alpha=0.5)
    hybrid = mean_square(**car, coff=0.2 * cs, con=2.2 * cs, alpha=0.5)
    printed_passive = mean_square(**car, coff=980.0, con=980.0, alpha=0.5)
    printed_hybrid = mean_square(**car, coff=196.0, con=2156.0, alpha=0.5)
    got = study.section_3_4_ratios()
    for name in ("acceleration", "suspension", "tire"):
        assert got["ratios"][name] == pytest.approx(math.sqrt(hybrid[name] / passive[name]), rel=1e-10)
        assert got["table_3_1"]["ratios"][name] == pytest.approx(
            math.sqrt(printed_hybrid[name] / printed_passive[name]), rel=1e-12
        )
    # Section 3.4: acceleration halved, suspension travel and tire deflection reduced less.
    r = got["ratios"]
    assert r["acceleration"] == pytest.approx(0.5, abs=0.02)
    assert r["acceleration"] < r["suspension"] < 1 and r["acceleration"] < r["tire"] < 1


# ----------------------------------------------------------------------------
# Section 5.4 contour maps
# ----------------------------------------------------------------------------
def test_fig_5_5_grid_matches_pointwise_mean_squares():
    data = study.contour_data()  # the data behind Figs 5.5-5.7, as plotted
    assert data["acceleration"].shape == (3, 200, 200)
    assert list(data["alpha"]) == [0.0, 0.5, 1.0]
    assert (data["zeta_off"][0], data["zeta_off"][-1]) == pytest.approx((0.01, 0.1))
    assert (data["zeta_difference"][0], data["zeta_difference"][-1]) == pytest.approx((0.1, 0.6))
    car = study.TABLE_5_1
    critical = 2 * math.sqrt(car["ks"] * car["ms"])
    for k, i, j in [(0, 0, 0), (1, 199, 0), (1, 100, 37), (2, 0, 199), (2, 199, 199)]:
        coff = data["zeta_off"][j] * critical
        con = coff + data["zeta_difference"][i] * critical
        e = mean_square(**car, coff=coff, con=con, alpha=data["alpha"][k], S0=1.0)
        for name in ("acceleration", "suspension", "tire"):
            assert data[name][k, i, j] == pytest.approx(math.log10(e[name]), rel=1e-12, abs=1e-12)


def test_fig_5_5_comfort_index_equals_quadrature_at_the_grid_centre():
    """log10 of the integral of |x2''/x_in'|^2 = w^2 |x2/x_in|^2, integrated numerically
    from the equations of motion (5.19)-(5.20), at the centre of a 3 x 3 grid
    (zeta_off = 0.055, zeta_on - zeta_off = 0.35) for each alpha."""
    data = study.contour_data(n=3)
    assert data["zeta_off"][1] == pytest.approx(0.055) and data["zeta_difference"][1] == pytest.approx(0.35)
    car = study.TABLE_5_1
    critical = 2 * math.sqrt(car["ks"] * car["ms"])
    coff, con = 0.055 * critical, (0.055 + 0.35) * critical
    for k, alpha in enumerate(data["alpha"]):

        def integrand(w):
            x2, _ = direct_transmissibility([w], **car, coff=coff, con=con, alpha=alpha)
            return (w * abs(x2[0])) ** 2

        low, _ = scipy.integrate.quad(integrand, 0.0, 300.0, points=[8.0, 70.0], limit=400, epsabs=0, epsrel=1e-11)
        high, _ = scipy.integrate.quad(integrand, 300.0, np.inf, limit=400, epsabs=0, epsrel=1e-11)
        quadrature = 2 * (low + high)  # the integrand is even in w
        assert data["acceleration"][k, 1, 1] == pytest.approx(math.log10(quadrature), rel=1e-8)


def test_contour_maps_use_one_vectorised_mean_square_call(monkeypatch):
    calls = []

    def counting(*args, **kwargs):
        calls.append(np.broadcast_shapes(*[np.shape(a) for a in args]))
        return mean_square(*args, **kwargs)

    import studies.quarter_car_damping_plane as plane

    monkeypatch.setattr(plane, "mean_square", counting)
    study.contour_data()
    assert calls == [(3, 200, 200)]


# ----------------------------------------------------------------------------
# The module's own examples
# ----------------------------------------------------------------------------
def test_docstring_examples_hold():
    result = doctest.testmod(study, optionflags=doctest.ELLIPSIS)
    assert result.attempted > 0 and result.failed == 0
