"""Straight-line programs of a cooperating system's task-space model (docs/cooperative.md).

One :class:`~derive.program.ProgramBuilder` holds the whole system: each arm's programs
(Jacobian, its rate, ``D_i, C_i, g_i, Y_i``) and the object chain's are replayed into it with
their inputs bound to system expressions (:func:`inline`), the closure terms ``A_i, Adot_i``
come from a program over the task coordinates, and the linear solves
``J_i E_i = A_i``, ``J_i Edot_i = Adot_i - Jdot_i E_i`` and ``D xcdd = E^T tau - C xcd - g`` are
unrolled ``LDL^T`` factorisations (for the first two, of the normal matrix ``J_i^T J_i``, which is
symmetric positive definite wherever ``J_i`` is regular). No inverse appears as an expression.

Input symbols (ordered lists): ``xc``, ``xcd``, ``vx``, ``vxd`` (``n_c`` each), ``q`` and
``tau`` (``nm``, arm-major: ``q1 ... q_nm``), ``theta`` (named after
:attr:`~derive.system.SystemDescription.param_names`).
"""

from __future__ import annotations

import time

import sympy as sp

from derive.dynamics import ldlt_solve
from derive.program import Program, ProgramBuilder

__all__ = ["inline", "SystemDerivation"]


def inline(builder: ProgramBuilder, program: Program, args: dict) -> dict:
    """Replay ``program`` into ``builder`` with its inputs bound to ``args``.

    Parameters
    ----------
    builder : ProgramBuilder
    program : Program
    args : dict
        ``{group name: list of expressions}`` for every input group of ``program``.

    Returns
    -------
    dict
        ``{output name: sympy.Matrix}`` over ``builder``'s symbols and the argument symbols.
    """
    env = {}
    for name, group in program.inputs:
        values = args[name]
        if len(values) != len(group):
            raise ValueError(f"input {name!r} needs {len(group)} values, got {len(values)}")
        env.update(zip(group, values))
    for s, e in program.assignments:
        env[s] = builder.bind(e.xreplace(env))
    return {name: M.xreplace(env) for name, M in program.outputs}


def _solve_columns(b: ProgramBuilder, J: sp.Matrix, rhs: sp.Matrix) -> sp.Matrix:
    """``X`` with ``J X = rhs`` for square regular ``J``, via ``J^T J X = J^T rhs`` (LDL^T)."""
    n = J.rows
    N = (J.T * J).applyfunc(b.bind)
    R = (J.T * rhs).applyfunc(b.bind)
    cols = [ldlt_solve(b, N.tolist(), list(R[:, k])) for k in range(rhs.cols)]
    return sp.Matrix(n, rhs.cols, lambda i, k: cols[k][i])


class SystemDerivation:
    """All programs of one system, built in a single builder.

    Parameters
    ----------
    model : SystemModel
        Gives the arm models, the object chain model, the closure program and the symbols.
    """

    def __init__(self, model):
        t0 = time.perf_counter()
        s = model.desc
        self.b = b = ProgramBuilder("s")
        self.symbols = sym = model.symbols
        xc, xcd, vx, vxd, q, tau, theta = (sym[k] for k in
                                           ("xc", "xcd", "vx", "vxd", "q", "tau", "theta"))
        cl = inline(b, model.closure_program, {"xc": xc, "xcd": xcd})
        rows = model.rows
        D, C, g, Yo = self._object_terms(model)
        Ycols = []
        self.E, self.Edot, self.poses, self.tools, self.J = [], [], [], [], []
        xcd_m, vx_m, vxd_m = sp.Matrix(xcd), sp.Matrix(vx), sp.Matrix(vxd)
        k = c = 0
        for i, (m, mount) in enumerate(zip(model.arm_models, s.arms)):
            n, p = mount.n, len(m.param_names)
            qi, th = q[k:k + n], theta[c:c + p]
            J = inline(b, m.program("jacobian"), {"q": qi})["J"][rows, :]
            Ei = _solve_columns(b, J, cl[f"A{i + 1}"])
            qdi = list((Ei * xcd_m).applyfunc(b.bind))
            Jd = inline(b, m.program("jacobian_dot"), {"q": qi, "qd": qdi})["Jdot"][rows, :]
            Edi = _solve_columns(b, J, (cl[f"Adot{i + 1}"] - Jd * Ei).applyfunc(b.bind))
            Di = inline(b, m.program("inertia"), {"q": qi, "theta": th})["D"]
            Ci = inline(b, m.program("coriolis"), {"q": qi, "qd": qdi, "theta": th})["C"]
            gi = inline(b, m.program("gravity"), {"q": qi, "theta": th})["g"]
            v = list((Ei * vx_m).applyfunc(b.bind))
            vd = list((Ei * vxd_m + Edi * vx_m).applyfunc(b.bind))
            Yi = inline(b, m.program("regressor"), {"q": qi, "qd": qdi, "v": v, "vd": vd})["Y"]
            D += (Ei.T * Di * Ei).applyfunc(b.bind)
            C += (Ei.T * (Ci * Ei + Di * Edi)).applyfunc(b.bind)
            g += (Ei.T * gi).applyfunc(b.bind)
            Ycols.append((Ei.T * Yi).applyfunc(b.bind))
            self.E.append(Ei)
            self.Edot.append(Edi)
            self.poses.append(cl[f"T{i + 1}"])
            self.tools.append(inline(b, m.program("fk"), {"q": qi})["T"])
            self.J.append(J)
            k += n
            c += p
        Ycols.append(Yo)
        self.D = D.applyfunc(b.bind)
        self.C = C.applyfunc(b.bind)
        self.g = g.applyfunc(b.bind)
        self.Y = sp.Matrix.hstack(*Ycols)
        Et = sp.Matrix.vstack(*self.E).T
        rhs = (Et * sp.Matrix(tau) - self.C * xcd_m - self.g).applyfunc(b.bind)
        self.xcdd = sp.Matrix(ldlt_solve(b, self.D.tolist(), list(rhs)))
        model.timings["system programs"] = time.perf_counter() - t0

    def _object_terms(self, model) -> tuple:
        """The object's ``D_o, C_o, g_o`` and regressor columns ``Y_o`` in the task coordinates.

        The object chain's coordinates are the task coordinates permuted, ``q_o = P x_c``; its
        parameters are zero but for the last link's 10 (the object's).
        """
        b, sym = self.b, self.symbols
        xc, xcd, vx, vxd, theta = (sym[k] for k in ("xc", "xcd", "vx", "vxd", "theta"))
        nc = model.desc.n_c
        P = sp.eye(nc)[model.perm, :]
        perm = lambda v: list(P * sp.Matrix(v))  # noqa: E731 - q_o = P xc
        om = model.object_model
        n_obj = 10 * (nc - 1)
        t_obj = [sp.Integer(0)] * n_obj + list(theta[-10:])
        obj = {}
        for name, args in (("inertia", {"q": perm(xc), "theta": t_obj}),
                           ("coriolis", {"q": perm(xc), "qd": perm(xcd), "theta": t_obj}),
                           ("gravity", {"q": perm(xc), "theta": t_obj})):
            obj[name] = next(iter(inline(b, om.program(name), args).values()))
        Yo = P.T * inline(b, om.program("regressor"), {"q": perm(xc), "qd": perm(xcd),
                                                        "v": perm(vx), "vd": perm(vxd)})["Y"]
        Yo = Yo[:, n_obj:].applyfunc(b.bind)
        return P.T * obj["inertia"] * P, P.T * obj["coriolis"] * P, P.T * obj["gravity"], Yo

    def program(self, inputs: list, outputs: list) -> Program:
        """A pruned program of this derivation (inputs as ``[(name, symbol list)]``)."""
        return self.b.program(inputs, outputs)
