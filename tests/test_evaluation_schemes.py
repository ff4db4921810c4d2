"""The evaluation schemes and the buffered code behind ``mean_square`` compute exactly
the derived polynomials (symbolic substitution), and the buffered code computes what
its steps say (executed against ``lambdify`` of the same expressions)."""
import numpy as np
import pytest
import sympy as sp

import thesis
from derive import codegen, evaluation, h2, kernels, schemes
from derive.evaluation import S0
from models.printed.quarter_car import alpha, coff, con

SHIPPED = ["quarter_car", "quarter_car_tire_damping", "quarter_car_inerter", "quarter_car_seat"]


def compose(steps):
    """Every target as an expression in the inputs, by substituting the steps in order."""
    values = {}
    for target, expr in steps:
        values[str(target)] = expr.xreplace({x: values.get(str(x), x) for x in expr.free_symbols})
    return values


def test_scheme_reproduces_random_polynomials_and_never_subtracts_for_positive_ones():
    rng = np.random.default_rng(4)
    x = sp.symbols("x0:5", positive=True)
    for trial in range(30):
        scheme = schemes.Scheme(x)
        polys = []
        for k in range(4):
            terms = [
                int(rng.integers(1, 4)) * sp.Mul(*[v ** int(rng.integers(0, 3)) for v in x])
                for _ in range(int(rng.integers(1, 7)))
            ]
            polys.append(sp.expand(sp.Add(*terms)))
        for k, p in enumerate(polys):
            scheme.assign(sp.Symbol(f"p{k}"), p)
        values = compose(scheme.lines)
        for k, p in enumerate(polys):
            assert sp.expand(values[f"p{k}"] - p) == 0, (trial, k)
        for _, expr in scheme.lines:
            assert all(not t.could_extract_minus_sign() for t in sp.Add.make_args(expr)), expr


def test_scheme_reuses_an_earlier_polynomial_times_a_monomial():
    d = sp.symbols("d0:5", positive=True)
    scheme = schemes.Scheme(d)
    scheme.assign(sp.Symbol("q"), d[1] * d[2] - d[0] * d[3])
    scheme.assign(sp.Symbol("delta"), d[1] * d[2] * d[3] - d[0] * d[3] ** 2 - d[1] ** 2 * d[4])
    assert sp.Symbol("q") * d[3] in sp.Add.make_args(scheme.lines[-1][1])
    assert sp.expand(compose(scheme.lines)["delta"] - h2.hurwitz_conditions(list(d))[3]) == 0


@pytest.mark.parametrize("name", SHIPPED)
def test_element_form_of_every_coefficient_has_positive_terms_and_substitutes_back(name):
    """A passive network's coefficients are sums of products of element values (the
    semiactive damper's csky, cgnd, not con and alpha): no term is negative."""
    der = thesis.derivation(thesis.model(name))
    tf, ev = der.transfer, der.element_values
    signs = evaluation.numerator_signs(tf, ev)
    everything = list(tf.denominator) + [signs[k] * c for k, v in tf.numerators.items() for c in v]
    for c in everything:
        form = ev.form(c)
        assert form is not None and sp.expand(form.xreplace(ev.back) - c) == 0
        if form != 0:
            assert all(k >= 0 for k in sp.Poly(form, *ev.parameters).coeffs()), c


def test_the_thesis_numerator_signs_make_every_numerator_positive():
    der = thesis.derivation()
    signs = {k[0]: v for k, v in evaluation.numerator_signs(der.transfer, der.element_values).items()}
    assert signs == {"acceleration": 1, "suspension": -1, "tire": -1, "sprung_velocity": 1,
                     "unsprung_velocity": 1, "unsprung_acceleration": 1, "weighted_acceleration": 1}


def test_element_form_refuses_what_is_not_a_polynomial_in_the_elements():
    ev = thesis.derivation().element_values
    assert ev.form(con / coff) is None


@pytest.mark.parametrize("name", SHIPPED)
def test_coefficient_steps_equal_the_derived_transfer_functions(name):
    der = thesis.derivation(thesis.model(name))
    tf, ev = der.transfer, der.element_values
    signs = evaluation.numerator_signs(tf, ev)
    values = compose(evaluation.coefficient_steps(tf, ev, signs))
    for cname, expr in evaluation.coefficient_outputs(tf, signs):
        assert sp.expand(values[cname].xreplace(ev.back) - expr) == 0, cname


def test_the_thesis_element_values_are_the_passive_representation():
    der = thesis.derivation()
    values = compose(der.element_values.steps)
    assert sp.expand(values["cgnd"] - (1 - alpha) * (con - coff)) == 0
    assert sp.expand(values["csky"] - alpha * (con - coff)) == 0


def run_steps(steps, inputs, module):
    """Evaluate ``(target, expression)`` steps one by one (``module``: "mpmath" or
    "numpy"); returns every target's value."""
    values = dict(inputs)
    for target, expr in steps:
        names = sorted({str(x) for x in expr.free_symbols})
        f = sp.lambdify([sp.Symbol(n) for n in names], expr.xreplace({x: sp.Symbol(str(x)) for x in expr.free_symbols}), module)
        values[str(target)] = f(*[values[n] for n in names])
    return values


def random_point(model, rng, n=None):
    """A point (or n points) of the model's realistic box, semiactive pairs ordered."""
    point = {}
    for p in model.parameters:
        low = p.low if p.low > 0 else p.high * 1e-3
        size = () if n is None else (n,)
        point[p.name] = (rng.uniform(0, 1, size) if p.domain == "unit"
                         else np.exp(rng.uniform(np.log(low), np.log(p.high), size)))
    for e in model.elements:
        if hasattr(e, "con"):
            on, off = str(sp.sympify(e.con)), str(sp.sympify(e.coff))
            point[on], point[off] = np.maximum(point[on], point[off]), np.minimum(point[on], point[off])
    return point


@pytest.mark.parametrize("name", SHIPPED)
def test_every_kernel_computes_s0_times_the_integral_of_its_responses(name):
    """Each kernel's steps, evaluated one by one at 30 digits, give S0 I_n(N_y, D) of
    the derived coefficients (weighted: of their products with the filter's), the
    integral by the residue sum over the numeric poles."""
    import mpmath as mp

    from derive import verify

    der = thesis.derivation(thesis.model(name))
    tf, model = der.transfer, der.model
    point = random_point(model, np.random.default_rng(5))
    with mp.workdps(30):
        inputs = {k: mp.mpf(float(v)) for k, v in point.items()} | {"S0": mp.mpf("1.5")}
        symbols = {p.symbol: inputs[p.name] for p in model.parameters}
        for kernel in kernels.kernels(der, "D(s)"):
            values = run_steps(kernel.steps, inputs, "mpmath")
            for rname in kernel.keys:
                if rname in der.infinite:
                    continue
                num = [sp.sympify(c).xreplace(symbols) for c in tf.numerators[rname, tf.roads[0]]]
                den = [sp.sympify(c).xreplace(symbols) for c in tf.denominator]
                if rname in der.weighted:
                    w = der.weighted[rname]
                    num = evaluation.convolution([sp.N(c, 30) for c in w.numerator], num)
                    den = evaluation.convolution([sp.N(c, 30) for c in w.denominator], den)
                exact = 1.5 * verify.residue_sum([mp.mpf(str(sp.N(c, 30))) for c in num], [mp.mpf(str(sp.N(c, 30))) for c in den])
                tolerance = 1e-12 if rname in der.weighted else 1e-20
                assert abs(values[rname] / exact - 1) < tolerance, rname


def test_the_thesis_kernel_tests_only_the_last_hurwitz_minor():
    """d0 = ks ku and d4 = ms mu are positive monomials; Delta_3's only positive term
    d1 d2 d3 carries the other coefficients."""
    (base, _) = kernels.kernels(thesis.derivation(), "D_SA(s)")
    assert base.labels == ["Hurwitz minor Delta_3"]


def run_buffered(block, inputs, results, width):
    """Execute a BufferedBlock on NumPy arrays; return the result arrays."""
    namespace = {"_add": np.add, "_subtract": np.subtract, "_multiply": np.multiply,
                 "_divide": np.divide, "_negative": np.negative, "_positive": np.positive,
                 "pi": np.pi, **inputs}
    namespace.update({f"_b{k}": np.full(width, np.nan) for k in range(block.buffers)})
    namespace.update({target: np.full(width, np.nan) for target in results.values()})
    exec("\n".join(block.lines), namespace)
    return {name: namespace[target] for name, target in results.items()}


def test_buffered_code_computes_its_steps_while_reusing_buffers():
    x = sp.symbols("x0:4", positive=True)
    steps = [
        (sp.Symbol("a"), x[0] * x[1] + x[2]),
        (sp.Symbol("b"), sp.Symbol("a") * x[3] - 2 * x[0] ** 2),
        (sp.Symbol("c"), sp.Symbol("a")),  # an alias costs nothing
        (sp.Symbol("e"), sp.pi * S0 / sp.Symbol("b")),
        (sp.Symbol("f"), sp.Symbol("e") * (x[1] + x[2]) / x[3] + sp.Symbol("c") * sp.Symbol("b")),
        (sp.Symbol("g"), sp.Symbol("f") * sp.Symbol("f") - sp.Symbol("e")),
    ]
    results = {"f": "out_f", "g": "out_g"}
    block = codegen.buffered_block(steps, results, scalars=("S0",))
    assert block.buffers < sum(int(sp.count_ops(e)) for _, e in steps)  # buffers are reused
    rng = np.random.default_rng(9)
    width = 50
    inputs = {str(v): rng.uniform(0.5, 2.0, width) for v in x}
    inputs["S0"] = np.asarray(1.7)
    got = run_buffered(block, inputs, results, width)
    composed = compose(steps)
    for name in results:
        f = sp.lambdify([*x, S0], composed[name], "numpy")
        np.testing.assert_allclose(got[name], f(*[inputs[str(v)] for v in x], 1.7), rtol=1e-13)


_x, _y, _z = sp.symbols("x y z", positive=True)
_a, _b, _c, _r = sp.symbols("a b c r")
EDGE_CASES = {
    "a result that is an alias": [(_a, _x * _y + _z), (_r, _a)],
    "a result collapsed by an alias of zero": [(_c, sp.Integer(0)), (_r, _c * _x + _y)],
    "a step in scalars only": [(_a, _x * _y + _z), (_c, 2 * S0), (_r, _c * _x + _a)],
    "a first step in scalars only": [(_c, 2 * S0), (_r, _c * _x + _y)],
    "a result in scalars only": [(_r, 2 * S0)],
    "a product with only a denominator": [(_r, 1 / _x + _y)],
    "a redefined alias": [(_c, _x), (_c, _y * _z), (_r, _c + _x)],
    "a negation": [(_a, _x * _y + _z), (_r, -_a)],
    "a sum without a positive term": [(_r, _z + _x * (-_y - _z) + 10)],
    "pi as a step": [(_c, sp.pi), (_r, _c * _x + _y)],
    "a result read back later": [(_a, _x * _y), (_b, _a * _z + _x), (_r, _a + _b)],
}


@pytest.mark.parametrize("case", sorted(EDGE_CASES))
def test_buffered_code_handles_edge_cases_found_in_review(case):
    steps = EDGE_CASES[case]
    results = {"r": "out_r", "a": "out_a"} if case == "a result read back later" else {"r": "out_r"}
    block = codegen.buffered_block(steps, results, after={"r": ["assert r.shape == x.shape"]}, scalars=("S0",))
    rng = np.random.default_rng(3)
    inputs = {"x": rng.uniform(0.5, 2, 7), "y": rng.uniform(0.5, 2, 7), "z": rng.uniform(0.5, 2, 7), "S0": np.asarray(1.7)}
    got = run_buffered(block, inputs, results, 7)
    composed = {}
    for target, expr in steps:  # later definitions win, as in Python
        composed[str(target)] = expr.xreplace({v: composed.get(str(v), v) for v in expr.free_symbols})
    for name in results:
        f = sp.lambdify([_x, _y, _z, S0], composed[name], "numpy")
        np.testing.assert_allclose(got[name], np.broadcast_to(f(inputs["x"], inputs["y"], inputs["z"], 1.7), (7,)), rtol=1e-14)


def test_a_temporary_handed_out_by_build_keeps_its_name_when_assigned():
    x = sp.symbols("x0:4", positive=True)
    scheme = schemes.Scheme(x)
    value = scheme.build(scheme.poly(x[0] * x[1] + x[2] * x[3]))
    scheme.assign(sp.Symbol("p"), x[0] * x[1] + x[2] * x[3])
    scheme.assign(sp.Symbol("q"), x[0] * x[2] + x[1] * x[3] + x[0])
    values = compose(scheme.lines)
    assert sp.expand(values[str(value)] - (x[0] * x[1] + x[2] * x[3])) == 0


@pytest.mark.parametrize("name", SHIPPED)
def test_buffered_kernels_compute_what_their_steps_say(name):
    """The fused ufunc code of every kernel equals its steps evaluated one by one."""
    import importlib

    der = thesis.derivation(thesis.model(name))
    module = importlib.import_module(f"generated.{name}")
    model = der.model
    point = random_point(model, np.random.default_rng(21), n=300)
    columns = [point[p.name] for p in model.parameters]
    all_kernels = kernels.kernels(der, "D(s)")
    for kernel in all_kernels + ([kernels.fused(all_kernels)] if kernels.fused(all_kernels) else []):
        # a kernel alone: ask for its responses only (the fused kernel: for everything)
        fused = module.mean_square(*columns, S0=1.3, responses=None if kernel.name == "all" else kernel.keys)
        values = run_steps(kernel.steps, {**point, "S0": 1.3}, "numpy")
        for rname in kernel.keys:
            if rname in der.infinite and der.infinite[rname].always:
                continue
            finite = np.isfinite(fused[rname])
            expected = np.broadcast_to(values[rname], (300,))
            np.testing.assert_allclose(fused[rname][finite], expected[finite], rtol=1e-12)


def test_generation_refuses_an_expression_that_uses_a_symbol_that_is_not_an_argument():
    """SymForce's Codegen assertion: a broken module is caught when it is generated,
    not when a user calls it."""
    x, y = sp.symbols("x y")
    with pytest.raises(codegen.UndeclaredSymbol, match=r"f: a uses \['y'\]"):
        codegen.check_arguments("f", [(sp.Symbol("a"), x + y)], [x])
    codegen.check_arguments("f", [(sp.Symbol("a"), x * x), (sp.Symbol("b"), sp.Symbol("a") + x)], [x])
