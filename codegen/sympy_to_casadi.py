"""Translate sympy expressions and :class:`~derive.program.Program` objects into CasADi graphs.

:class:`SympyToCasadi` maps sympy expressions onto CasADi ``SX`` (or ``MX``) scalars. The walk is
iterative (explicit stack, post-order), so deep trees never hit the recursion limit, and memoised
on the sympy expression, so a repeated subtree becomes one CasADi node. :func:`program_to_casadi`
binds each assigned symbol to the node of its expression, which keeps a program's sharing.

Semantics (each checked in ``tests/codegen/test_bridge.py``):

* ``sign(0) == 0``; ``Heaviside(x, H0)`` is ``H0`` at 0 (sympy's default ``H0 = 1/2``).
* ``Piecewise`` becomes nested ``casadi.if_else``; it must end in a ``True`` branch. For ``SX``
  both branches are always evaluated (no short circuit); a NaN/Inf in the untaken branch does
  not leak (``if_else_zero`` gives an exact 0), but its cost is paid.
* Integer powers (``|n| <= 1024``) are ``sq``/``*`` chains by repeated squaring, cached so
  ``x**2, x**3, x**6`` share nodes (negative bases fine, no ``pow`` in C); ``x**-n = 1/x**n``,
  ``x**(k/2) = x**(k//2)*sqrt(x)``. Other exponents use ``pow`` (NaN for a negative base, as in
  numpy; sympy's principal root is complex there).
* ``Min``/``Max`` become ``fmin``/``fmax``, which ignore a NaN operand (numpy propagates it).
* ``nan``, ``zoo``, ``oo``, ``-oo`` and ``I`` raise :class:`ValueError`.
"""

from __future__ import annotations

import gc
import math
from types import SimpleNamespace

import casadi as ca
import sympy as sp
from sympy.logic import boolalg

__all__ = ["SympyToCasadi", "UnknownSymbolError", "UnsupportedConstructError",
           "program_to_casadi", "program_to_function"]


class UnknownSymbolError(ValueError):
    """A sympy symbol has no CasADi value (not in the mapping and not assigned yet)."""


class UnsupportedConstructError(TypeError):
    """A sympy node type (function, number kind, ...) has no CasADi translation."""


def _describe(expr, limit: int = 80) -> str:
    """Short printable form of ``expr`` for error messages (never raises)."""
    try:
        text = str(expr)
    except Exception:  # noqa: BLE001 - printing is best effort (deep trees, odd objects)
        return f"<{type(expr).__name__}>"
    return text if len(text) <= limit else text[:limit - 3] + "..."


_UNARY = {
    sp.sin: ca.OP_SIN, sp.cos: ca.OP_COS, sp.tan: ca.OP_TAN,
    sp.asin: ca.OP_ASIN, sp.acos: ca.OP_ACOS, sp.atan: ca.OP_ATAN,
    sp.sinh: ca.OP_SINH, sp.cosh: ca.OP_COSH, sp.tanh: ca.OP_TANH,
    sp.asinh: ca.OP_ASINH, sp.acosh: ca.OP_ACOSH, sp.atanh: ca.OP_ATANH,
    sp.exp: ca.OP_EXP, sp.log: ca.OP_LOG, sp.sign: ca.OP_SIGN, sp.Abs: ca.OP_FABS,
    sp.floor: ca.OP_FLOOR, sp.ceiling: ca.OP_CEIL, sp.erf: ca.OP_ERF}
_RECIPROCAL = {sp.sec: ca.OP_COS, sp.csc: ca.OP_SIN, sp.cot: ca.OP_TAN}
_COMPARE = {  # relational class -> (casadi op, swap operands)
    sp.StrictLessThan: (ca.OP_LT, False), sp.LessThan: (ca.OP_LE, False),
    sp.StrictGreaterThan: (ca.OP_LT, True), sp.GreaterThan: (ca.OP_LE, True),
    sp.Equality: (ca.OP_EQ, False), sp.Unequality: (ca.OP_NE, False)}
_FOLD = {sp.Add: ca.OP_ADD, sp.Min: ca.OP_FMIN, sp.Max: ca.OP_FMAX,
         boolalg.And: ca.OP_AND, boolalg.Or: ca.OP_OR, boolalg.Xor: ca.OP_NE}
_NON_FINITE = tuple(getattr(sp.core.numbers, n) for n in (
    "NaN", "ComplexInfinity", "Infinity", "NegativeInfinity", "ImaginaryUnit"))


def _is_neg_rational_pow(arg) -> bool:
    """``True`` for ``b**e`` with a negative rational ``e`` (a denominator factor of a Mul)."""
    return arg.is_Pow and arg.exp.is_Rational and arg.exp.p < 0  # no assumption queries


_KIDS = SimpleNamespace(  # children of a node, in the order its combine function gets them
    args=sp.Basic.args.fget,
    none=lambda node: (),
    mul=lambda node: [a.base if _is_neg_rational_pow(a) else a for a in node.args],
    pow=lambda node: ((node.exp,) if node.base is sp.S.Exp1 else
                      (node.base,) if (node.exp.is_Rational or node.exp.is_Float) else node.args),
    piecewise=lambda node: [x for pc in node.args for x in pc.args],
)


class SympyToCasadi:
    """Memoised, iterative sympy -> CasADi expression converter.

    Parameters
    ----------
    mapping : mapping or iterable of (sympy.Symbol, casadi.SX or casadi.MX)
        Explicit, ordered values of the free symbols. Every value is a 1x1 CasADi expression
        and all of them are of the same kind (``SX`` or ``MX``).
    kind : {casadi.SX, casadi.MX}, optional
        Expression type to build; inferred from ``mapping`` and ``SX`` when it is empty.

    Notes
    -----
    The cache lives as long as the converter: expressions converted by one instance share their
    subexpressions. :meth:`assign` binds further symbols (a program's intermediate variables).

    Examples
    --------
    >>> x = sp.Symbol("x")
    >>> print(SympyToCasadi({x: ca.SX.sym("x")}).convert(sp.sin(x) ** 2))
    sq(sin(x))
    """

    def __init__(self, mapping=(), kind=None):
        items = list(mapping.items()) if hasattr(mapping, "items") else list(mapping)
        kinds = {type(v) for _, v in items}
        kind = kind or (kinds.pop() if len(kinds) == 1 else None if kinds else ca.SX)
        if kind not in (ca.SX, ca.MX) or any(k is not kind for k in kinds):
            raise TypeError(f"mapping values must all be casadi.SX or all casadi.MX, got {kinds}")
        self.kind = kind
        self._bin, self._un = kind.binary, kind.unary
        self._one = kind(1.0)
        self._memo, self._pos_pow_cache, self._consts = {}, {}, {}
        for s, v in items:
            if v.shape != (1, 1):
                raise ValueError(f"value of symbol {s} must be 1x1, got shape {v.shape}")
            self._bind(s, v)
        self._handlers, self._tbl = {}, self._table()

    def assign(self, symbol, expr):
        """Convert ``expr`` (over bound symbols) and bind the new ``symbol`` to the result.

        Returns
        -------
        casadi.SX or casadi.MX
            The 1x1 node now standing for ``symbol`` (the node of ``expr`` itself, no copy).
        """
        value = self.convert(expr)
        self._bind(symbol, value)
        return value

    def convert(self, expr):
        """Convert one scalar sympy expression.

        Parameters
        ----------
        expr : sympy.Expr or number
            Expression over bound symbols (relationals and booleans give 0/1 values).

        Returns
        -------
        casadi.SX or casadi.MX
            1x1 expression of kind :attr:`kind`.

        Raises
        ------
        UnknownSymbolError
            A free symbol is not bound.
        UnsupportedConstructError
            A node type has no translation.
        ValueError
            ``nan``, infinities, ``I``, or a ``Piecewise`` without a ``True`` branch.
        """
        expr = expr if isinstance(expr, sp.Basic) else sp.sympify(expr)
        memo, handlers = self._memo, self._handlers
        stack = [(expr, None)]
        pop, push = stack.pop, stack.append
        while stack:
            node, kids = pop()
            if node in memo:            # a DAG node reached twice before it was combined
                continue
            try:
                children, combine = handlers[type(node)]
            except KeyError:
                children, combine = handlers[type(node)] = self._resolve(type(node), node)
            if kids is None:
                kids = children(node)
                todo = [(k, None) for k in kids if k not in memo]
                if todo:
                    push((node, kids))
                    stack += todo
                    continue
            memo[node] = combine(node, [memo[k] for k in kids])
        return memo[expr]

    def convert_matrix(self, M):
        """Convert a sympy matrix (or scalar) into a dense CasADi matrix of the same shape."""
        M = sp.Matrix([[M]]) if not hasattr(M, "shape") else M
        rows, cols = M.shape
        vals = [self.convert(M[i, j]) for j in range(cols) for i in range(rows)]
        return ca.densify(ca.reshape(self.kind(0, 1) if not vals else ca.vertcat(*vals),
                                     rows, cols))

    def _bind(self, symbol, value):
        if not isinstance(symbol, sp.Symbol):
            raise TypeError(f"only sympy Symbols can be bound, got {_describe(symbol)}")
        if symbol in self._memo:       # symbols enter the memo only here
            raise ValueError(f"symbol {symbol} is bound twice")
        self._memo[symbol] = value

    def _const(self, value):
        try:
            value = float(value)
        except OverflowError:          # an Integer or Rational beyond the double range
            value = math.inf
        if not math.isfinite(value):
            raise ValueError(f"non-finite constant {value} cannot be converted")
        if value not in self._consts:
            self._consts[value] = self.kind(value)
        return self._consts[value]

    def _table(self) -> dict:
        """Node class -> (children function, combine function)."""
        un, bi, const, K = self._un, self._bin, self._const, _KIDS
        table = {
            sp.Symbol: (K.none, self._unknown_symbol),
            sp.Integer: (K.none, lambda n, v: const(int(n))),
            sp.Rational: (K.none, lambda n, v: const(n.p / n.q)),
            sp.Float: (K.none, lambda n, v: const(n)),
            sp.NumberSymbol: (K.none, lambda n, v: const(n)),
            boolalg.BooleanTrue: (K.none, lambda n, v: self._one),
            boolalg.BooleanFalse: (K.none, lambda n, v: self.kind(0.0)),
            sp.Mul: (K.mul, self._mul), sp.Pow: (K.pow, self._pow),
            sp.atan2: (K.args, lambda n, v: bi(ca.OP_ATAN2, *v)),
            sp.Heaviside: (K.args, self._heaviside),
            sp.Piecewise: (K.piecewise, self._piecewise),
            boolalg.Not: (K.args, lambda n, v: un(ca.OP_NOT, v[0])),
            boolalg.Implies: (K.args, lambda n, v: bi(ca.OP_OR, un(ca.OP_NOT, v[0]), v[1])),
            boolalg.ITE: (K.args, lambda n, v: ca.if_else(*v)),   # sympy makes these in conds
        }
        table.update({c: (K.args, lambda n, v, op=op: un(op, v[0])) for c, op in _UNARY.items()})
        table.update({c: (K.args, lambda n, v, op=op: bi(ca.OP_DIV, self._one, un(op, v[0])))
                      for c, op in _RECIPROCAL.items()})
        table.update({c: (K.args, lambda n, v, op=op, s=sw: bi(op, v[s], v[not s]))
                      for c, (op, sw) in _COMPARE.items()})
        table.update({c: (K.args, lambda n, v, op=op: self._fold(op, v))
                      for c, op in _FOLD.items()})
        return table

    def _resolve(self, cls, node):
        """Pick (children, combine) for a node class, walking its MRO."""
        if issubclass(cls, _NON_FINITE):
            raise ValueError(f"cannot convert non-finite or complex number {_describe(node)}")
        for base in cls.__mro__:
            if base in self._tbl:
                return self._tbl[base]
        name = getattr(node, "func", cls).__name__ if isinstance(node, sp.Basic) else cls.__name__
        raise UnsupportedConstructError(
            f"cannot convert sympy construct {name!r} ({cls.__name__}) to CasADi: "
            f"{_describe(node)}")

    def _unknown_symbol(self, node, vals):
        raise UnknownSymbolError(f"symbol {node.name!r} has no CasADi value: it is neither in "
                                 f"the mapping nor assigned before use")

    def _fold(self, op, vals):
        acc, b = vals[0], self._bin
        for v in vals[1:]:
            acc = b(op, acc, v)
        return acc

    def _pos_pow(self, base_expr, base, p, q=1):
        """``base**(p/q)``, ``p, q > 0`` coprime, cached per (base, p, q) (see module notes)."""
        key = (base_expr, p, q)
        val = self._pos_pow_cache.get(key)
        if val is None:
            if q == 1 and p <= 1024:
                val = (base if p == 1 else self._bin(ca.OP_MUL, base, self._pos_pow(
                    base_expr, base, p - 1)) if p % 2 else self._un(
                    ca.OP_SQ, self._pos_pow(base_expr, base, p // 2)))
            elif q == 2:
                val = self._un(ca.OP_SQRT, base)
                if p > 1:
                    val = self._bin(ca.OP_MUL, self._pos_pow(base_expr, base, p // 2), val)
            else:
                val = self._bin(ca.OP_CONSTPOW, base, self.kind(p / q))
            self._pos_pow_cache[key] = val
        return val

    def _pow(self, node, vals):
        (b, e), base = node.args, vals[0]
        if b is sp.S.Exp1:
            return self._un(ca.OP_EXP, base)
        if e.is_Rational:
            if e.p == 0:
                return self._one
            if e.p > 0:
                return self._pos_pow(b, base, e.p, e.q)
            return self._bin(ca.OP_DIV, self._one, self._pos_pow(b, base, -e.p, e.q))
        if e.is_Float:
            return self._bin(ca.OP_CONSTPOW, base, self._const(e))
        return self._bin(ca.OP_POW, base, vals[1])

    def _mul(self, node, vals):
        num, den, neg = [], [], False
        for a, v in zip(node.args, vals):
            if a.is_Rational:
                neg, p, q = neg ^ (a.p < 0), abs(a.p), a.q
                if q & (q - 1) == 0:           # power of two: p/q is exact, multiply by it
                    if p != q:
                        num.append(self._const(p / q))
                    continue
                if p != 1:
                    num.append(self._const(p))
                if q != 1:
                    den.append(self._const(q))
            elif _is_neg_rational_pow(a):
                den.append(self._pos_pow(a.base, v, -a.exp.p, a.exp.q))
            else:
                num.append(v)
        out = self._fold(ca.OP_MUL, num) if num else self._one
        if den:
            out = self._bin(ca.OP_DIV, out, self._fold(ca.OP_MUL, den))
        return self._un(ca.OP_NEG, out) if neg else out

    def _heaviside(self, node, vals):
        s = self._un(ca.OP_SIGN, vals[0])
        step = self._bin(ca.OP_MUL, self.kind(0.5), self._bin(ca.OP_ADD, self._one, s))
        if len(vals) == 1 or node.args[1] == sp.S.Half:
            return step                       # (1 + sign(x)) / 2 is exactly 0, 1/2, 1
        return ca.if_else(self._bin(ca.OP_EQ, s, self.kind(0.0)), vals[1], step)

    def _piecewise(self, node, vals):
        conds = [pc.cond for pc in node.args]
        if sp.true not in conds:
            raise ValueError(f"Piecewise without a final True branch is undefined where no "
                             f"condition holds: {_describe(node)}")
        k = conds.index(sp.true)           # branches after an always-true one are dead
        out = vals[2 * k]
        for i in range(k - 1, -1, -1):
            if conds[i] is not sp.false:
                out = ca.if_else(vals[2 * i + 1], vals[2 * i], out)
        return out


def program_to_casadi(program, sx_inputs=None):
    """Convert a :class:`~derive.program.Program` into CasADi input and output expressions.

    Parameters
    ----------
    program : derive.program.Program
        Input groups, ordered assignments and named output matrices.
    sx_inputs : list of casadi.SX or casadi.MX, optional
        Column vectors to use for the input groups (one per group, ``len(group) x 1``).
        Fresh ``casadi.SX.sym(name, len(group))`` symbols are created when omitted.

    Returns
    -------
    inputs : list of casadi.SX
        One column vector per input group (``0 x 1`` for an empty group).
    outputs : list of casadi.SX
        One dense matrix per program output, same shape.

    Raises
    ------
    UnknownSymbolError
        A symbol is used before its assignment (or never assigned).
    ValueError
        Inputs do not match the groups, or a symbol is bound twice.
    """
    groups = list(program.inputs)
    sx_inputs = ([ca.SX.sym(n, len(g)) for n, g in groups] if sx_inputs is None
                 else list(sx_inputs))
    if len(sx_inputs) != len(groups):
        raise ValueError(f"{len(groups)} input groups but {len(sx_inputs)} CasADi inputs")
    pairs = []
    for (name, syms), vec in zip(groups, sx_inputs):
        if vec.shape != (len(syms), 1) and not (len(syms) == 0 and vec.numel() == 0):
            raise ValueError(f"input {name!r}: expected shape ({len(syms)}, 1), got {vec.shape}")
        pairs.extend(zip(syms, ca.vertsplit(vec) if len(syms) else []))
    conv = SympyToCasadi(pairs, kind=type(sx_inputs[0]) if sx_inputs else ca.SX)
    gc_was_enabled = gc.isenabled()
    gc.disable()  # the walk allocates many acyclic objects; cyclic GC passes cost ~30% here
    try:
        for symbol, expr in program.assignments:
            conv.assign(symbol, expr)
        outputs = [conv.convert_matrix(M) for _, M in program.outputs]
    finally:
        if gc_was_enabled:
            gc.enable()
    return sx_inputs, outputs


def program_to_function(name, program, input_names=None, output_names=None):
    """Build a named :class:`casadi.Function` evaluating a program.

    Parameters
    ----------
    name : str
        Function name (a C identifier if C code is generated from it).
    program : derive.program.Program
    input_names, output_names : list of str, optional
        Argument names; default to the program's group and output names.

    Returns
    -------
    casadi.Function
        ``f(*groups) -> outputs`` with dense outputs of the program's shapes.
    """
    inputs, outputs = program_to_casadi(program)
    input_names = [n for n, _ in program.inputs] if input_names is None else list(input_names)
    output_names = [n for n, _ in program.outputs] if output_names is None else list(output_names)
    if len(input_names) != len(inputs) or len(output_names) != len(outputs):
        raise ValueError("number of input/output names does not match the program")
    return ca.Function(name, inputs, outputs, input_names, output_names)
