"""The sympy -> CasADi bridge, construct by construct.

Each construct is converted, wrapped in a :class:`casadi.Function` and evaluated at seeded random
points against ``sympy.lambdify(..., "numpy")`` to 1e-12 relative. Then edge values, deep and
DAG-shaped trees, programs (sharing, empty groups), errors, speed, and the generated C.
"""

from __future__ import annotations

import inspect
import math
import random
import re
import shutil
import subprocess
import sys
import time
from functools import partial, reduce

import casadi as ca
import numpy as np
import pytest
import sympy as sp
from hypothesis import given
from hypothesis import strategies as st

from codegen.sympy_to_casadi import (SympyToCasadi, UnknownSymbolError,
                                     UnsupportedConstructError, program_to_casadi,
                                     program_to_function)
from derive.program import Program

X, Y, Z = SYMS = sp.symbols("x y z", real=True)
R, RTOL = sp.Rational, 1e-12


_DOMAINS = {  # name -> sampler(rng, shape); "grid" has exact zeros, ties and integers
    "any": lambda r, s: r.uniform(-3.0, 3.0, s), "pos": lambda r, s: r.uniform(0.05, 4.0, s),
    "unit": lambda r, s: r.uniform(-0.99, 0.99, s), "ge1": lambda r, s: r.uniform(1.01, 4.0, s),
    "nonzero": lambda r, s: r.choice([-1.0, 1.0], s) * r.uniform(0.2, 3.0, s),
    "grid": lambda r, s: r.choice([-2.0, -1.0, -0.5, 0.0, 0.5, 1.0, 2.0], s)}


def _points(domain: str, n: int = 64, seed: int = 0) -> np.ndarray:
    """``(n, 3)`` sample points of a named domain."""
    return _DOMAINS[domain](np.random.default_rng(seed), (n, 3))


def _casadi_function(expr, syms=SYMS, kind=ca.SX):
    """``f(*syms)`` of one expression, or of a column of them for a list."""
    xs = [kind.sym(s.name) for s in syms]
    conv = SympyToCasadi(dict(zip(syms, xs)))
    out = ca.vertcat(*map(conv.convert, expr)) if isinstance(expr, list) else conv.convert(expr)
    return ca.Function("f", xs, [out])


def _casadi_eval(expr, pts, syms=SYMS, kind=ca.SX) -> np.ndarray:
    f = _casadi_function(expr, syms, kind).map(len(pts))
    return np.asarray(f(*[ca.DM(pts[:, i]).T for i in range(len(syms))])).ravel()


def _numpy_eval(expr, pts, syms=SYMS) -> np.ndarray:
    modules = [{"erf": np.vectorize(math.erf)}, "numpy"]
    with np.errstate(all="ignore"):
        out = sp.lambdify(syms, expr, modules)(*[pts[:, i] for i in range(len(syms))])
    return np.broadcast_to(np.asarray(out, dtype=float), (len(pts),))


def _check(expr, domain="any", kind=ca.SX):
    pts = _points(domain)
    got, want = _casadi_eval(expr, pts, SYMS, kind), _numpy_eval(expr, pts)
    np.testing.assert_allclose(got, want, rtol=RTOL, atol=1e-300, err_msg=str(expr))


ZOO = [  # (id, expression, sample domain)
    ("add", X + Y + Z, "any"), ("sub", X - 2 * Y, "any"), ("neg", -X, "any"),
    ("mul", X * Y * Z, "any"), ("mul_rational", R(3, 7) * X * Y, "any"),
    ("mul_neg_rational", -R(5, 3) * X + Z, "any"), ("div", X / Y, "nonzero"),
    ("div_pow", X * Z / Y ** 2, "nonzero"), ("div_sqrt", X / sp.sqrt(Y), "pos"),
    ("pow2", X ** 2, "any"), ("pow3_neg_base", X ** 3, "any"), ("pow4", (X - Y) ** 4, "any"),
    ("pow7", X ** 7, "any"), ("pow10", X ** 10, "any"), ("pow_m1", 1 / X, "nonzero"),
    ("pow_m2", X ** -2, "nonzero"), ("pow_m3", X ** -3, "nonzero"), ("sqrt", sp.sqrt(X), "pos"),
    ("pow_m5", (X + 4) ** -5, "any"), ("rsqrt", 1 / sp.sqrt(X), "pos"),
    ("pow_3_2", X ** R(3, 2), "pos"), ("pow_m3_2", X ** R(-3, 2), "pos"),
    ("pow_5_2", X ** R(5, 2), "pos"), ("pow_1_3", X ** R(1, 3), "pos"),
    ("pow_m2_3", X ** R(-2, 3), "pos"),
    ("pow_float", X ** 2.5, "pos"), ("pow_float_int", X ** sp.Float(3.0), "any"),
    ("pow_symbolic", X ** Y, "pos"), ("pow_number_base", 2 ** X, "any"),
    ("sin", sp.sin(X), "any"), ("cos", sp.cos(X), "any"), ("tan", sp.tan(X), "unit"),
    ("asin", sp.asin(X), "unit"), ("acos", sp.acos(X), "unit"), ("atan", sp.atan(X), "any"),
    ("atan2", sp.atan2(Y, X), "any"), ("atan2_axes", sp.atan2(Y, X), "grid"),
    ("sinh", sp.sinh(X), "any"), ("cosh", sp.cosh(X), "any"), ("tanh", sp.tanh(X), "any"),
    ("asinh", sp.asinh(X), "any"), ("acosh", sp.acosh(X), "ge1"),
    ("atanh", sp.atanh(X), "unit"), ("exp", sp.exp(X), "any"), ("log", sp.log(X), "pos"),
    ("sec", sp.sec(X), "unit"), ("csc", sp.csc(X), "pos"), ("cot", sp.cot(X), "pos"),
    ("erf", sp.erf(X), "any"), ("sign", sp.sign(X), "any"), ("sign_grid", sp.sign(X), "grid"),
    ("abs", sp.Abs(X), "any"), ("abs_grid", sp.Abs(X - Y), "grid"),
    ("floor", sp.floor(X), "any"), ("floor_grid", sp.floor(X), "grid"),
    ("ceiling", sp.ceiling(X), "any"), ("ceiling_grid", sp.ceiling(X), "grid"),
    ("heaviside", sp.Heaviside(X), "grid"), ("heaviside_h0_1", sp.Heaviside(X, 1), "grid"),
    ("heaviside_h0_0", sp.Heaviside(X, 0), "grid"), ("min3", sp.Min(X, Y, Z), "any"),
    ("max3", sp.Max(X, Y, Z), "any"), ("max4_const", sp.Max(X, 2 * Y, -Z, 1), "any"),
    ("min_grid", sp.Min(X, Y, Z), "grid"),
    ("piecewise", sp.Piecewise((X ** 2, X < 0), (sp.sin(X), X <= 1), (Y, True)), "any"),
    ("piecewise_gt_ge", sp.Piecewise((X, X > Y), (Z, X >= Y), (-1, True)), "grid"),
    ("piecewise_eq", sp.Piecewise((1, sp.Eq(X, Y)), (X - Y, True)), "grid"),
    ("piecewise_ne", sp.Piecewise((X / Y, sp.Ne(Y, 0)), (0, True)), "grid"),
    ("piecewise_and", sp.Piecewise((X, sp.And(X > 0, Y > 0)), (Y, True)), "any"),
    ("piecewise_or_not", sp.Piecewise((X, sp.Or(X > 1, sp.Not(Y < 0))), (Z, True)), "any"),
    ("piecewise_xor", sp.Piecewise((X, sp.Xor(X > 0, Y > 0)), (Z, True)), "any"),
    ("piecewise_ite", sp.Piecewise((X, sp.ITE(X > Y, Y > 0, Z > 0)), (Y, True)), "any"),
    ("piecewise_implies", sp.Piecewise((X, sp.Implies(X > 0, Y > 0)), (Z, True)), "any"),
    ("piecewise_bool_consts", sp.Piecewise((X, sp.false), (2 * X, X > 0), (3, sp.true),
                                           evaluate=False), "any"),
    # untaken branches that are NaN or Inf on the grid (log/sqrt of negatives, 1/0) must not leak
    ("guard_log", sp.Piecewise((sp.log(X), X > 0), (0, True)), "grid"),
    ("guard_sqrt", sp.Piecewise((sp.sqrt(X), X >= 0), (-1, True)), "grid"),
    ("guard_div", sp.Piecewise((1 / X, sp.Ne(X, 0)), (5, True)), "grid"),
    ("piecewise_nested", sp.Piecewise((sp.Piecewise((1, Y > 0), (2, True)), X > 0),
                                      (3, True)), "any"),
    ("integer", X + 7, "any"), ("big_integer", X * 10 ** 15, "any"),
    ("rational", X + R(1, 3), "any"), ("float", sp.Float("0.1") * X + 2.5, "any"),
    ("pi_e", sp.pi * X + sp.E, "any"), ("exp_base_e", sp.Pow(sp.E, X, evaluate=False), "any"),
    ("nested", sp.sin(sp.cos(X) ** 2 + sp.exp(-Y ** 2)) * sp.atan2(Z, 1 + X ** 2)
     / sp.sqrt(1 + Y ** 2) - sp.log(1 + sp.Abs(Z)) ** R(3, 2), "any"),
    ("nested_trig_chain", sp.tanh(sp.sinh(sp.cos(sp.sin(X) * Y) + Z) / 3), "any"),
]


@pytest.mark.parametrize("kind", [ca.SX, ca.MX], ids=["SX", "MX"])
@pytest.mark.parametrize("expr, domain", [(e, d) for _, e, d in ZOO], ids=[i for i, _, _ in ZOO])
def test_zoo_matches_numpy(expr, domain, kind):
    _check(expr, domain, kind)


_UNARY_OPS = [sp.sin, sp.cos, sp.tanh, sp.atan, sp.Abs, sp.sign, sp.floor,
              lambda a: a ** 2, lambda a: a ** 3, lambda a: sp.sqrt(1 + a ** 2),
              lambda a: 1 / (1 + a ** 2), lambda a: (2 + sp.sin(a)) ** R(-3, 2)]
_BINARY_OPS = [lambda a, b: a + b, lambda a, b: a - b, lambda a, b: a * b, sp.Min, sp.Max,
               lambda a, b: a / (2 + sp.cos(b)),
               lambda a, b: sp.Piecewise((a, a > b), (b - a, True), evaluate=False)]


_EXPR_TREES = st.recursive(
    st.sampled_from([X, Y, Z, sp.Integer(2), R(-1, 3), sp.Float(0.75), sp.pi]),
    lambda kids: st.one_of(
        st.tuples(st.sampled_from(_UNARY_OPS), kids).map(lambda t: t[0](t[1])),
        st.tuples(st.sampled_from(_BINARY_OPS), kids, kids).map(lambda t: t[0](t[1], t[2]))),
    max_leaves=12)


@given(_EXPR_TREES)
def test_random_expression_trees(expr):
    """Random compositions of bounded operations agree with numpy (absolute floor 1e-12)."""
    pts = _points("any", 8, seed=3)
    got, want = _casadi_eval(expr, pts), _numpy_eval(expr, pts)
    np.testing.assert_allclose(got, want, rtol=RTOL, atol=1e-12, err_msg=str(expr))


@given(st.integers(-12, 12), st.floats(-4, 4, allow_nan=False).filter(lambda v: abs(v) > 1e-3))
def test_integer_powers_property(n, x):
    got = float(_casadi_function(X ** n, (X,))(x))
    assert got == pytest.approx(x ** n, rel=RTOL)


def test_exact_edge_values():
    g = _casadi_function([sp.sign(X), sp.Abs(X), sp.Heaviside(X), sp.Heaviside(X, 1), X ** 3,
                          X ** -3, X ** 10, sp.Min(X, Y, Z), sp.Max(X, Y, Z), sp.floor(X),
                          sp.ceiling(X), sp.true, sp.false])

    def at(*v):
        return np.asarray(g(*v)).ravel().tolist()

    assert at(0.0, 1.0, 2.0)[:4] == [0.0, 0.0, 0.5, 1.0]
    assert at(-1.5, 1.0, 2.0) == [-1.0, 1.5, 0.0, 0.0, -3.375, 1 / -3.375, 1.5 ** 10, -1.5,
                                  2.0, -2.0, -1.0, 1.0, 0.0]
    assert at(-2.0, 5.0, -7.0)[4:9] == [-8.0, -0.125, 1024.0, -7.0, 5.0]
    assert math.isnan(at(math.nan, 0.0, 0.0)[0])                  # sign(nan) is nan


def test_piecewise_hits_every_branch_and_boundaries():
    pw = sp.Piecewise((X ** 2, X < 0), (sp.sin(X), X <= 1), (Y, True))
    f = _casadi_function(pw, (X, Y))
    for x, want in [(-2.0, 4.0), (-0.5, 0.25), (0.0, 0.0), (0.5, math.sin(0.5)),
                    (1.0, math.sin(1.0)), (1.0 + 1e-15, 7.0), (3.0, 7.0)]:
        assert float(f(x, 7.0)) == want


def test_memo_shares_subtrees():
    xs = ca.SX.sym("x")
    conv = SympyToCasadi({X: xs})
    assert ca.is_equal(conv.convert(sp.sin(X) * sp.cos(X)), conv.convert(sp.cos(X) * sp.sin(X)), 0)
    f = ca.Function("f", [xs], [conv.convert(sp.sin(X) * sp.cos(X) + sp.sin(X) ** 2)])
    assert f.n_instructions() == 7                        # in, sin, cos, *, sq, +, out


def test_dag_tree_does_not_blow_up():
    e = X
    for _ in range(60):                                   # tree size 2**60, DAG size 180
        e = (e + Y) * (e - Y)
    xs, ys = ca.SX.sym("x"), ca.SX.sym("y")
    t0 = time.perf_counter()
    f = ca.Function("f", [xs, ys], [SympyToCasadi({X: xs, Y: ys}).convert(e)])
    assert time.perf_counter() - t0 < 1.0
    assert f.n_instructions() < 4 * 60 + 10
    v = reduce(lambda v, _: (v + 0.2) * (v - 0.2), range(60), 0.3)
    assert float(f(0.3, 0.2)) == pytest.approx(v, rel=RTOL, abs=1e-300)


def test_deep_chain_of_5000_nested_additions():
    terms = [sp.Symbol(f"a{i}", real=True) for i in range(7)]
    e, vals = X, np.linspace(-1.0, 1.0, 7)
    for i in range(5000):
        e = sp.Add(e, terms[i % 7] * (i % 3 + 1), evaluate=False)
    depth, node = 0, e
    while node.is_Add:
        depth, node = depth + 1, node.args[0]
    assert depth == 5000
    xs = [ca.SX.sym(s.name) for s in [X, *terms]]
    conv = SympyToCasadi(dict(zip([X, *terms], xs)))
    limit = sys.getrecursionlimit()
    sys.setrecursionlimit(len(inspect.stack(0)) + 100)   # far below the depth: no recursion
    try:
        out = conv.convert(e)
    finally:
        sys.setrecursionlimit(limit)
    f = ca.Function("f", xs, [out])
    want = 0.25 + sum(vals[i % 7] * (i % 3 + 1) for i in range(5000))
    assert float(f(0.25, *vals)) == pytest.approx(want, rel=RTOL)


def _shared_program(n: int = 200) -> Program:
    """Assignments that each use the previous symbol several times (exponential if expanded)."""
    q, p = list(sp.symbols("q1:4", real=True)), [sp.Symbol("m", real=True)]
    assign = [(sp.Symbol("x0", real=True), sp.sin(q[0]) * sp.cos(q[1]))]
    for k in range(1, n):
        prev = assign[-1][0]
        e = R(1, 2) * prev ** 2 - prev * sp.cos(q[k % 3]) + p[0] * prev / (1 + prev ** 2)
        assign.append((sp.Symbol(f"x{k}", real=True), e))
    last = [s for s, _ in assign[-4:]]
    outputs = [("M", sp.Matrix([[last[0], last[1]], [last[1], q[2] * last[3]]])),
               ("g", sp.Matrix([last[2] + 1, 0, sp.pi]))]
    return Program([("q", q), ("theta", p), ("unused", [])], assign, outputs)


def test_program_sharing_is_linear_and_values_match():
    prog = _shared_program(200)
    f = program_to_function("shared", prog)
    assert f.name_in() == ["q", "theta", "unused"] and f.name_out() == ["M", "g"]
    assert f.size_in(2) == (0, 1) and f.size_out(0) == (2, 2) and f.size_out(1) == (3, 1)
    assert f.sparsity_out(1).is_dense() and f.sparsity_out(0).is_dense()
    counts = [program_to_function("s", _shared_program(n)).n_instructions() for n in (50, 100)]
    assert f.n_instructions() - counts[1] == 2 * (counts[1] - counts[0])   # exactly linear
    assert f.n_instructions() < 10 * 200
    args = (np.array([0.3, -0.7, 1.1]), np.array([0.8]), np.zeros(0))
    for got, want in zip(f(*args[:2], ca.DM.zeros(0, 1)), prog.lambdify()(*args)):
        np.testing.assert_allclose(np.asarray(got), want, rtol=RTOL)


def test_program_with_only_empty_groups_and_custom_names():
    prog = Program([("a", []), ("b", [])], [(sp.Symbol("x0"), sp.sqrt(2) + sp.pi)],
                   [("c", sp.Matrix([[sp.Symbol("x0"), 1], [0, sp.Rational(1, 4)]])),
                    ("none", sp.zeros(0, 3))])
    f = program_to_function("consts", prog, ["u", "v"], ["out", "empty"])
    assert f.name_in() == ["u", "v"] and f.size_in(0) == (0, 1) and f.size_out(1) == (0, 3)
    res = np.asarray(f(ca.DM.zeros(0, 1), ca.DM.zeros(0, 1))[0])
    np.testing.assert_allclose(res, [[math.sqrt(2) + math.pi, 1], [0, 0.25]], rtol=RTOL)
    ins, outs = program_to_casadi(prog)
    assert [v.shape for v in ins] == [(0, 1), (0, 1)] and outs[1].shape == (0, 3)


def test_program_with_given_mx_inputs():
    prog = _shared_program(20)
    ins, outs = program_to_casadi(prog, [ca.MX.sym("q", 3), ca.MX.sym("m"), ca.MX.sym("e", 0)])
    assert all(isinstance(o, ca.MX) for o in outs)
    args = ([0.1, 0.2, 0.3], [1.5], ca.DM.zeros(0, 1))
    for a, b in zip(ca.Function("f", ins, outs)(*args), program_to_function("f", prog)(*args)):
        np.testing.assert_allclose(np.asarray(a), np.asarray(b), rtol=RTOL)


_X0, _X1 = sp.symbols("x0 x1")
_ERRORS = {  # id -> (call on a converter binding X only, exception, message pattern)
    "unknown_symbol": (lambda c: c.convert(X + sp.Symbol("w")), UnknownSymbolError, "'w'"),
    "undef": (lambda c: c.convert(sp.sin(sp.Function("f")(X))), UnsupportedConstructError, "'f'"),
    "mod": (lambda c: c.convert(sp.Mod(X, 3)), UnsupportedConstructError, "Mod"),
    **{f"non_finite_{i}": (lambda c, b=b: c.convert(b), ValueError, "non-finite or complex")
       for i, b in enumerate((sp.nan, sp.zoo, sp.oo, -sp.oo, X + sp.I, X * sp.zoo))},
    "no_default": (lambda c: c.convert(sp.Piecewise((X, X > 0))), ValueError, "True branch"),
    "rebind": (lambda c: c.assign(X, X + 1), ValueError, "bound twice"),
    "mixed_kinds": (lambda c: SympyToCasadi({X: ca.SX.sym("x"), Y: ca.MX.sym("y")}), TypeError,
                    "casadi.SX or all casadi.MX"),
    "not_scalar": (lambda c: SympyToCasadi({X: ca.SX.sym("x", 2)}), ValueError, "1x1"),
    "use_before_assign": (lambda c: program_to_casadi(Program(
        [("q", [X])], [(_X0, _X1 + X), (_X1, X)], [("o", sp.Matrix([_X0]))])),
        UnknownSymbolError, "'x1'"),
    "input_shape": (lambda c: program_to_casadi(Program([("q", [X])], [], [("o", sp.Matrix([X]))]),
                                                [ca.SX.sym("q", 2)]), ValueError, "expected shape"),
}


@pytest.mark.parametrize("call, exc, match", list(_ERRORS.values()), ids=list(_ERRORS))
def test_errors_name_the_construct(call, exc, match):
    with pytest.raises(exc, match=match):
        call(SympyToCasadi({X: ca.SX.sym("x")}))


def _random_program(n: int, seed: int = 0, evaluate: bool = True) -> Program:
    """A recursion-like program; every step maps ``[-1, 1]`` into itself (values stay finite).

    ``evaluate=False`` builds the same node types unevaluated, several times faster to set up.
    """
    rng = random.Random(seed)
    q, qd, p = (list(sp.symbols(f"{s}1:{k + 1}", real=True)) for s, k in
                (("q", 6), ("qd", 6), ("p", 60)))
    pool, assign, ev, half = q + qd + p, [], {"evaluate": evaluate}, R(1, 2)
    add, mul = partial(sp.Add, **ev), partial(sp.Mul, **ev)
    for k in range(n):
        a, b, c, d = (rng.choice(pool[-200:]) if rng.random() < 0.7 else rng.choice(pool)
                      for _ in range(4))
        r = rng.random()
        e = (sp.sin(a, **ev) if r < 0.1 else sp.cos(a, **ev) if r < 0.2
             else mul(half, add(mul(a, b), c)) if r < 0.5
             else mul(half, add(mul(a, b), mul(-1, c, d))) if r < 0.8
             else mul(half, add(a, sp.Pow(b, 2, **ev))) if r < 0.9
             else mul(half, add(mul(a, b, c), mul(R(981, 1000), d))))
        assign.append((sp.Symbol(f"x{k}", real=True), e))
        pool.append(assign[-1][0])
    return Program([("q", q), ("qd", qd), ("p", p), ("e", [])], assign,
                   [("M", sp.Matrix(6, 6, pool[-36:]))])


def test_random_program_values():
    prog = _random_program(1500)
    args = [np.random.default_rng(1).uniform(-1, 1, len(g)) for _, g in prog.inputs]
    got = program_to_function("rand", prog).call([ca.DM(a.reshape(-1, 1)) for a in args])
    np.testing.assert_allclose(np.asarray(got[0]), prog.lambdify()(*args)[0], rtol=RTOL, atol=1e-14)


def test_conversion_speed_20k_assignments():
    prog = _random_program(20000, seed=2, evaluate=False)
    t0 = time.perf_counter()
    ins, outs = program_to_casadi(prog)
    t1 = time.perf_counter()
    f = ca.Function("big", ins, outs)
    t_convert, t_function = t1 - t0, time.perf_counter() - t1
    print(f"\n20k assignments: convert {t_convert:.3f} s, Function {t_function:.3f} s, "
          f"{f.n_instructions()} instructions")
    assert t_convert < 3.0                                # typically 0.3-0.6 s
    assert f.n_instructions() < 5 * 20000
    assert np.all(np.isfinite(np.asarray(f(*[np.full(len(g), 0.5) for _, g in prog.inputs])[0])))


STRICT = ["-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic"]


@pytest.fixture
def cc(tmp_path, monkeypatch):
    """Path of a C compiler (the test is skipped without one); cwd is ``tmp_path``."""
    path = shutil.which("cc") or shutil.which("gcc")
    if path is None:
        pytest.skip("no C compiler")
    monkeypatch.chdir(tmp_path)
    return path


def _compile(cc, args):
    return subprocess.run([cc, *args], capture_output=True, text=True)


def _zoo_function(name, exprs):
    xs = [ca.SX.sym(s.name) for s in SYMS]
    conv = SympyToCasadi(dict(zip(SYMS, xs)))
    return ca.Function(name, [ca.vertcat(*xs)], [ca.vertcat(*map(conv.convert, exprs))],
                       ["xyz"], ["zoo"])


def test_generated_c_compiles_and_matches_casadi(cc, tmp_path):
    """Generated C compiles with the strict flags, but for CasADi's own unused parameters.

    CasADi functions always take ``(arg, res, iw, w, mem)``, so ``-Wextra -Werror`` fails on
    ``-Wunused-parameter`` (CasADi #1875/#2014). That must be the *only* diagnostic, and the file
    must compile once ``-Wno-unused-parameter`` is added. The zoo compiled into a shared library
    and loaded back with ``casadi.external`` must agree with the CasADi VM.
    """
    f = _zoo_function("bridge_zoo", [e for _, e, _ in ZOO])
    f.generate("zoo.c", {"with_header": True})
    program_to_function("bridge_prog", _shared_program(30)).generate("prog.c")
    for src in ("zoo.c", "prog.c"):
        proc = _compile(cc, [*STRICT, "-c", src])
        if proc.returncode != 0:
            assert set(re.findall(r"\[-Werror=([\w-]+)\]", proc.stderr)) == {"unused-parameter"}, \
                proc.stderr
            proc = _compile(cc, [*STRICT, "-Wno-unused-parameter", "-c", src])
        assert proc.returncode == 0, proc.stderr
    proc = _compile(cc, ["-std=c99", "-O1", "-fPIC", "-shared", "zoo.c", "-o", "zoo.so", "-lm"])
    assert proc.returncode == 0, proc.stderr
    g = ca.external("bridge_zoo", str(tmp_path / "zoo.so"))
    for p in [*_points("any", 16), *_points("pos", 16), *_points("grid", 16)]:
        np.testing.assert_allclose(np.asarray(g(p)), np.asarray(f(p)), rtol=RTOL, atol=1e-300)
