"""Straight-line symbolic programs and function specs: the contract between derive/ and codegen/.

The derivation never builds huge expression trees. Every non-trivial intermediate quantity of a
recursion is bound to a fresh symbol (``x0, x1, ...``) by an *assignment*; the outputs are small
expressions over the inputs and those symbols. A :class:`Program` is that ordered list of
assignments plus named output matrices. Code generation walks it in order (the sharing is kept),
numeric evaluation compiles it to one Python function, and :meth:`Program.expand` substitutes
everything back for display of small models.

A :class:`FunctionSpec` names a program's input groups and outputs with shapes, units and docs;
it is everything code generation needs to emit one C function and its Python wrapper.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

import numpy as np
import sympy as sp

__all__ = ["Program", "ProgramBuilder", "Arg", "FunctionSpec"]


class ProgramBuilder:
    """Collects assignments while a recursion runs.

    Parameters
    ----------
    prefix : str
        Name prefix of the intermediate symbols (``"x"`` gives ``x0, x1, ...``).

    Notes
    -----
    :meth:`bind` returns atoms and numbers unchanged, so structural zeros and ones stay exact and
    vanish from later products; any other expression gets a new symbol.
    """

    def __init__(self, prefix: str = "x"):
        self.prefix = prefix
        self.assignments: list = []
        self._cache: dict = {}
        self._expr_of: dict = {}
        self._rate_of: dict = {}

    def bind(self, expr) -> sp.Expr:
        """Return a symbol standing for ``expr`` (or ``expr`` itself when it is trivial)."""
        expr = sp.sympify(expr)
        if expr.is_Atom or (expr.is_Mul and len(expr.args) == 2 and expr.args[0] == -1
                            and expr.args[1].is_Atom):
            return expr
        hit = self._cache.get(expr)
        if hit is not None:
            return hit
        s = sp.Symbol(f"{self.prefix}{len(self.assignments)}", real=True)
        self.assignments.append((s, expr))
        self._expr_of[s] = expr
        self._cache[expr] = s
        self._cache[-expr] = -s
        return s

    def time_derivative(self, expr, rates: dict):
        """Time derivative of ``expr`` by forward-mode differentiation through the bindings.

        Parameters
        ----------
        expr : sympy.Expr
            Over inputs and symbols bound by this builder.
        rates : dict
            ``{input_symbol: its time derivative}``, e.g. ``{q1: qd1}``; other inputs are
            constant.

        Returns
        -------
        sympy.Expr
            Bound expression of ``d expr / dt``; intermediate rates are memoised per builder
            (call with the same ``rates`` each time).
        """
        expr = sp.sympify(expr)
        terms = []
        for s in sorted(expr.free_symbols, key=lambda x: x.name):
            rate = self._rate(s, rates)
            if rate != 0:
                terms.append(sp.diff(expr, s) * rate)
        return self.bind(sp.Add(*terms))

    def _rate(self, s, rates):
        if s in rates:
            return rates[s]
        if s not in self._expr_of:
            return sp.Integer(0)
        hit = self._rate_of.get(s)
        if hit is None:
            # iterative over the dependency chain to avoid deep recursion
            stack = [s]
            while stack:
                top = stack[-1]
                pending = [x for x in self._expr_of[top].free_symbols
                           if x in self._expr_of and x not in self._rate_of and x not in rates]
                if pending:
                    stack.extend(sorted(pending, key=lambda x: x.name))
                    continue
                stack.pop()
                if top in self._rate_of:
                    continue
                e = self._expr_of[top]
                terms = []
                for x in sorted(e.free_symbols, key=lambda y: y.name):
                    r = rates.get(x, self._rate_of.get(x, sp.Integer(0)))
                    if r != 0:
                        terms.append(sp.diff(e, x) * r)
                self._rate_of[top] = self.bind(sp.Add(*terms))
            hit = self._rate_of[s]
        return hit

    def program(self, inputs, outputs) -> "Program":
        """Freeze into a :class:`Program` (dead assignments pruned)."""
        return Program(list(inputs), list(self.assignments), list(outputs)).pruned()


@dataclass
class Program:
    """Ordered assignments and named outputs.

    Attributes
    ----------
    inputs : list of (str, list of sympy.Symbol)
        Input groups in call order, e.g. ``[("q", [q1, q2]), ("qd", [...])]``.
    assignments : list of (sympy.Symbol, sympy.Expr)
        ``symbol = expr`` in evaluation order; ``expr`` uses inputs and earlier symbols only.
    outputs : list of (str, sympy.Matrix)
        Output matrices over inputs and assigned symbols.
    """

    inputs: list
    assignments: list
    outputs: list

    # -- structure ---------------------------------------------------------------------------
    def pruned(self) -> "Program":
        """A copy without assignments that no output depends on."""
        needed = set()
        for _, M in self.outputs:
            for e in M:
                needed |= e.free_symbols
        keep = []
        for s, e in reversed(self.assignments):
            if s in needed:
                keep.append((s, e))
                needed |= e.free_symbols
        keep.reverse()
        return Program(self.inputs, keep, self.outputs)

    def op_count(self) -> int:
        """Arithmetic operation count of assignments and outputs (sympy ``count_ops``)."""
        total = sum(sp.count_ops(e) for _, e in self.assignments)
        total += sum(sp.count_ops(e) for _, M in self.outputs for e in M)
        return int(total)

    # -- evaluation ---------------------------------------------------------------------------
    def expand(self) -> dict:
        """Outputs with every assignment substituted back: ``{name: sympy.Matrix}``.

        Only sensible for small models; large ones stay in program form.
        """
        env: dict = {}
        for s, e in self.assignments:
            env[s] = e.xreplace(env)
        return {n: M.xreplace(env) for n, M in self.outputs}

    def lambdify(self) -> Callable:
        """Compile to ``f(*groups) -> tuple of ndarray`` evaluating all outputs with numpy.

        Each argument is an array whose first axis indexes the group's symbols; any trailing
        axes broadcast, so ``f(q[:, None] ...)``-style batches evaluate in one call. Outputs have
        shape ``(rows, cols, *batch)``.
        """
        names = {}
        lines = []
        args = []
        for k, (_, group) in enumerate(self.inputs):
            a = f"_in{k}"
            args.append(a)
            for i, sym in enumerate(group):
                names[sym] = f"{a}[{i}]"
        pr = _PyPrinter(names)
        for sym, e in self.assignments:
            names[sym] = sym.name
            lines.append(f"    {sym.name} = {pr(e)}")
        outs = []
        for _, M in self.outputs:
            rows = []
            for i in range(M.rows):
                row = []
                for j in range(M.cols):
                    row.append(f"_b({pr(M[i, j])})")
                rows.append("[" + ", ".join(row) + "]")
            outs.append("_np.array([" + ", ".join(rows) + "])")
        src = (f"def _f({', '.join(args)}):\n"
               f"    _shape = _np.broadcast_shapes(*[_np.shape(a)[1:] for a in ({', '.join(args)},)"
               f" if _np.ndim(a) > 0])\n"
               f"    _b = lambda v: _np.broadcast_to(v, _shape)\n"
               + "\n".join(lines) + "\n"
               f"    return ({', '.join(outs)}{',' if len(outs) == 1 else ''})\n")
        ns = {"_np": np, "numpy": np}
        exec(compile(src, "<program>", "exec"), ns)  # noqa: S102 - generated from sympy
        fn = ns["_f"]

        def call(*groups):
            arrs = [np.asarray(g, dtype=float) for g in groups]
            return fn(*arrs)

        return call


_NP_FUNCS = {sp.sin: "sin", sp.cos: "cos", sp.tan: "tan", sp.asin: "arcsin",
             sp.acos: "arccos", sp.atan: "arctan", sp.exp: "exp", sp.log: "log",
             sp.sign: "sign", sp.Abs: "abs", sp.sinh: "sinh", sp.cosh: "cosh",
             sp.tanh: "tanh", sp.atan2: "arctan2"}


class _PyPrinter:
    """Minimal, fast numpy source printer for the constructs programs contain.

    sympy's printers order terms canonically, which dominates their cost on large programs;
    evaluation does not need that, so this one prints operands in their stored order.
    """

    def __init__(self, names: dict):
        self.names = names
        self.memo: dict = {}

    def __call__(self, e) -> str:
        hit = self.memo.get(e)
        if hit is not None:
            return hit
        out = self._print(e)
        self.memo[e] = out
        return out

    def _print(self, e) -> str:
        if e.is_Symbol:
            try:
                return self.names[e]
            except KeyError:
                raise ValueError(f"symbol {e} is neither an input nor assigned") from None
        if e.is_Integer:
            return f"{int(e)}.0"
        if e.is_Rational:
            return f"({int(e.p)}.0/{int(e.q)}.0)"
        if e.is_Float:
            return repr(float(e))
        if e is sp.pi:
            return repr(float(sp.pi))
        if e.is_Add:
            return "(" + " + ".join(self(a) for a in e.args) + ")"
        if e.is_Mul:
            return "(" + "*".join(self(a) for a in e.args) + ")"
        if e.is_Pow:
            return f"({self(e.base)}**{self(e.exp)})"
        f = _NP_FUNCS.get(e.func)
        if f is not None:
            return f"_np.{f}(" + ", ".join(self(a) for a in e.args) + ")"
        if e.is_Number:
            return repr(float(e))
        raise ValueError(f"cannot evaluate construct {e.func.__name__} numerically")


@dataclass(frozen=True)
class Arg:
    """One input or output of a generated function.

    Attributes
    ----------
    name : str
        C and Python argument name (``"q"``, ``"tau"``, ...).
    shape : tuple of int
        ``(rows, cols)``; stored column-major in C (CasADi convention), vectors are ``(n, 1)``.
    doc : str
        One line for the header: meaning, frame.
    units : str
        Units, e.g. ``"rad | m"``, ``"N m | N"``.
    """

    name: str
    shape: tuple
    doc: str = ""
    units: str = ""


@dataclass
class FunctionSpec:
    """Everything needed to generate one function.

    Attributes
    ----------
    name : str
        Function name without robot prefix (``"inverse_dynamics"``).
    doc : str
        Paragraph for the header and the Python docstring.
    inputs : list of Arg
        In call order; ``program.inputs`` has a group of the same name for each.
    outputs : list of Arg
        In return order; ``program.outputs`` has a matrix of the same name for each.
    program : Program
    """

    name: str
    doc: str
    inputs: list
    outputs: list
    program: Program = field(repr=False, default=None)

