"""The evaluation schemes and the buffered code behind ``mean_square`` compute exactly
the derived polynomials (symbolic substitution), and the buffered code computes what
its steps say (executed against ``lambdify`` of the same expressions)."""
import numpy as np
import pytest
import sympy as sp

from derive import artifacts, codegen, h2, indices, models, schemes
from derive.symbols import S0, alpha, cgnd, coff, con, csky, switched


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


def test_element_form_of_every_coefficient_has_positive_terms_and_substitutes_back():
    tf = indices.quarter_car().transfer
    signs = artifacts.numerator_signs(tf)
    assert signs == {"acceleration": 1, "suspension": -1, "tire": -1, "sprung_velocity": 1,
                     "unsprung_velocity": 1, "unsprung_acceleration": 1}
    everything = list(tf.denominator) + [signs[k] * c for k, v in tf.numerators.items() for c in v]
    back = {csky: alpha * (con - coff), cgnd: (1 - alpha) * (con - coff)}
    for c in everything:
        form = models.in_elements(c)
        assert sp.expand(form.xreplace(back) - c) == 0
        assert all(k >= 0 for k in sp.Poly(form, *models.ELEMENT_PARAMETERS).coeffs()) if form != 0 else True


def test_in_elements_refuses_what_is_not_a_polynomial_in_the_elements():
    with pytest.raises(RuntimeError, match="not a polynomial"):
        models.in_elements(con / coff)


def test_evaluator_coefficients_equal_the_derived_transfer_functions():
    tf = indices.quarter_car().transfer
    signs = artifacts.numerator_signs(tf)
    values = compose(artifacts.evaluator_coefficients(tf))
    # the element values, in the user's parameters
    assert sp.expand(values["cgnd"] - (1 - alpha) * (con - coff)) == 0
    assert sp.expand(values["csky"] - alpha * (con - coff)) == 0
    for k, c in enumerate(tf.denominator):
        assert sp.expand(values[f"d{k}"] - c) == 0, k
    for name, coeffs in tf.numerators.items():
        for k, c in enumerate(coeffs):
            assert sp.expand(values[f"{name}_n{k}"] - signs[name] * c) == 0, (name, k)


def test_evaluator_integrals_are_s0_times_the_residue_closed_form():
    tf = indices.quarter_car().transfer
    signs = artifacts.numerator_signs(tf)
    steps, labels = artifacts.evaluator_integrals(tf)
    d = sp.symbols("d0:5", positive=True)
    names = {str(x): x for x in d}
    numerators = {
        name: [sp.Symbol(f"{name}_n{k}") for k in range(len(c))] for name, c in tf.numerators.items()
    }
    values = compose(steps)
    # the coefficients a response shares with the denominator or another response
    # are read from there; put the shared values back before comparing
    shared = {}
    first = {sp.expand(c): names[f"d{k}"] for k, c in enumerate(tf.denominator)}
    for name, coeffs in tf.numerators.items():
        for k, c in enumerate(coeffs):
            key = sp.expand(signs[name] * c)
            if c != 0:
                first.setdefault(key, sp.Symbol(f"{name}_n{k}"))
                shared[sp.Symbol(f"{name}_n{k}")] = first[key]
    for name, coeffs in numerators.items():
        n = [0 if c == 0 else shared[s] for s, c in zip(coeffs, tf.numerators[name])]
        exact = S0 * h2.substitute(h2.residue_integral(4), 4, n, list(d))
        got = values[name].xreplace({sp.Symbol(str(x)): x for x in d})
        assert sp.cancel(got - exact) == 0, name
    # the one condition left: the last Hurwitz minor (d0, d4 are positive monomials;
    # its only positive term d1 d2 d3 carries the other coefficients)
    assert labels == ["Hurwitz minor Delta_3"]
    minor = values["stable_0"].xreplace({sp.Symbol(str(x)): x for x in d})
    assert sp.expand(minor - h2.hurwitz_conditions(list(d))[3]) == 0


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


def test_buffered_mean_square_equals_the_staged_functions():
    """The fused kernel and the plain ``_coefficients``/``_integrals`` come from the
    same steps (summed in another order); they must agree to rounding."""
    from generated import quarter_car as qc

    rng = np.random.default_rng(21)
    n = 1000
    ms = rng.uniform(200, 600, n)
    ks = ms * rng.uniform(25, 144, n)
    car = [ms, ms * rng.uniform(0.1, 0.25, n), ks, ks * rng.uniform(5, 20, n)]
    c = 2 * np.sqrt(ks * ms)
    z = np.sort(rng.uniform(0.01, 2.2, (2, n)), axis=0)
    car += [z[0] * c, z[1] * c, rng.uniform(0, 1, n)]
    d, num = qc._coefficients(*car)
    conditions, plain = qc._integrals(d, num, 1.0)
    fused = qc.mean_square(*car)
    for name in qc.RESPONSES:
        np.testing.assert_allclose(fused[name], plain[name], rtol=4e-15)
    assert all(np.all(x > 0) for x in conditions)
