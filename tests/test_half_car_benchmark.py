"""benchmarks/half_car.py in its quick form: every method runs, and the generated
evaluator agrees with SciPy's exact delayed form (Lyapunov + Sylvester + expm) and
with scipy.integrate.quad of |H_f + H_r e^(-jw tau)|^2 (no timing is asserted)."""
from benchmarks import half_car as bench


def test_quick_half_car_benchmark_runs_every_method_and_is_accurate(capsys):
    assert bench.main(["--quick"]) == 0
    rows = {line[:58].strip(): line[58:].split() for line in capsys.readouterr().out.splitlines()[2:]}
    assert len(rows) == 4
    assert float(rows["SciPy Lyapunov + Sylvester + expm per car (unweighted)"][-1]) < 1e-10
    assert float(rows["SciPy quad of |H_f + H_r e^(-jw tau)|^2 (one response)"][-1]) < 1e-9
