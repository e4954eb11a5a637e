"""The derived model of one robot, and the function specs handed to code generation.

>>> import derive
>>> m = derive.load("planar3")
>>> m.D            # sympy Matrix, renders as LaTeX in Jupyter
>>> m.base.names   # base parameters

Two derivations are kept apart: one with kinematic constants substituted (numbers; structural
zeros vanish; used for code generation, numeric evaluation and base parameters) and one with
the description's kinematic symbols kept (for display). Both are built lazily and cached.
"""

from __future__ import annotations

import time
from functools import cached_property

import numpy as np
import sympy as sp

from derive.base_params import BaseParameters, find_base_parameters
from derive.description import RobotDescription
from derive.dynamics import Recursion, joint_extras, ldlt_solve
from derive.kinematics import Chain
from derive.program import Program, ProgramBuilder
from derive.symbols import RobotSymbols, make_symbols

__all__ = ["Model"]


class _Derivation:
    """All programs of one robot built in a single builder (shared intermediate symbols)."""

    def __init__(self, desc: RobotDescription, sym: RobotSymbols, timings: dict, tag: str):
        t0 = time.perf_counter()
        b = self.builder = ProgramBuilder("x")
        n = desc.n
        q, qd, qdd, v, vd, tau = sym.q, sym.qd, sym.qdd, sym.v, sym.vd, sym.tau
        zero = [sp.Integer(0)] * n
        chain = self.chain = Chain(desc, q, b)
        self.tool = chain.tool_pose()
        self.J = chain.frame_jacobian(self.tool)
        rates = dict(zip(q, qd))
        self.Jdot = self.J.applyfunc(lambda e: b.time_derivative(e, rates))
        self.link_poses = chain.world_poses()[1:]
        t1 = time.perf_counter()
        rec = Recursion(chain)
        blocks = sym.theta_blocks
        # inverse dynamics with symbolic parameters
        tid = rec.torques(blocks, qd, qdd, gravity=True)
        ex, _ = joint_extras(sym, qd, qd, qdd)
        self.tau = [b.bind(a + e) for a, e in zip(tid, ex)]
        # gravity, inertia (lower triangle, column by column), Coriolis columns
        self.g = rec.torques(blocks, zero, zero, gravity=True)
        D = rec.inertia_matrix(blocks)
        for i, exd in enumerate(sym.extras):
            if "Ia" in exd:
                D[i][i] = b.bind(D[i][i] + exd["Ia"])
        self.D = D
        t2 = time.perf_counter()
        self.C = rec.coriolis_columns(blocks, qd)
        t3 = time.perf_counter()
        # forward dynamics: D qdd = tau - h, h = C qd + g + friction
        h = rec.torques(blocks, qd, zero, gravity=True)
        exh, _ = joint_extras(sym, qd, qd, zero)
        rhs = [b.bind(t - a - e) for t, a, e in zip(tau, h, exh)]
        self.qdd = ldlt_solve(b, D, rhs)
        t4 = time.perf_counter()
        # Slotine-Li regressor
        Yl = rec.regressor(qd, v, vd, gravity=True)
        _, excols = joint_extras(sym, qd, v, vd)
        Y = sp.zeros(n, len(sym.theta))
        for i in range(n):
            for c in range(10 * n):
                Y[i, c] = Yl[i][c]
        for k, (row, entry) in enumerate(excols):
            Y[row, 10 * n + k] = entry
        self.Y = Y
        t5 = time.perf_counter()
        timings[f"{tag}kinematics"] = t1 - t0
        timings[f"{tag}inverse dynamics, g, D"] = t2 - t1
        timings[f"{tag}C"] = t3 - t2
        timings[f"{tag}forward dynamics"] = t4 - t3
        timings[f"{tag}regressor"] = t5 - t4

    def program(self, inputs, outputs) -> Program:
        return self.builder.program(inputs, outputs)


class Model:
    """Symbolic dynamic model of a serial manipulator.

    Parameters
    ----------
    desc : RobotDescription
        As loaded by :func:`derive.arm.description.load_description`.

    Attributes
    ----------
    desc : RobotDescription
    symbols : RobotSymbols
        Ordered symbol lists (``q``, ``qd``, ``v``, ``vd``, ``theta``, ...).
    timings : dict
        Seconds spent per derivation stage, filled as stages run.
    """

    def __init__(self, desc: RobotDescription):
        self.desc = desc
        self.symbols = make_symbols(desc)
        self.timings: dict = {}

    # -- basic facts ---------------------------------------------------------------------------
    @property
    def name(self) -> str:
        """The robot's name (a C identifier)."""
        return self.desc.name

    @property
    def n(self) -> int:
        """Number of joints."""
        return self.desc.n

    @property
    def params(self) -> list:
        """Standard parameter symbols ``theta`` (p), model order."""
        return list(self.symbols.theta)

    @property
    def param_names(self) -> list:
        """Names of the standard parameters, in the order of :attr:`theta_nominal`."""
        return [s.name for s in self.symbols.theta]

    @property
    def theta_nominal(self) -> np.ndarray:
        """Nominal standard parameters (p,) from the description."""
        return self.desc.standard_params()

    # -- derivations ---------------------------------------------------------------------------
    @cached_property
    def numeric(self) -> _Derivation:
        """Derivation with kinematic constants substituted (code generation)."""
        return _Derivation(self.desc.numeric(), self.symbols, self.timings, "")

    @cached_property
    def display(self) -> _Derivation:
        """Derivation with the description's kinematic symbols kept (display)."""
        if not self.desc.kinematic_symbols:
            return self.numeric
        return _Derivation(self.desc, self.symbols, self.timings, "display ")

    def programs(self, numeric: bool = True) -> dict:
        """Programs by function name (see :meth:`function_specs` for their signatures)."""
        d = self.numeric if numeric else self.display
        s = self.symbols
        q, qd, qdd, v, vd, tau, th = s.q, s.qd, s.qdd, s.v, s.vd, s.tau, s.theta
        mat = sp.Matrix
        progs = {
            "fk": d.program([("q", q)], [("T", d.tool)]),
            "jacobian": d.program([("q", q)], [("J", d.J)]),
            "jacobian_dot": d.program([("q", q), ("qd", qd)], [("Jdot", d.Jdot)]),
            "link_poses": d.program([("q", q)], [(f"T{i + 1}", T)
                                                 for i, T in enumerate(d.link_poses)]),
            "inertia": d.program([("q", q), ("theta", th)], [("D", mat(d.D))]),
            "coriolis": d.program([("q", q), ("qd", qd), ("theta", th)], [("C", mat(d.C))]),
            "gravity": d.program([("q", q), ("theta", th)], [("g", mat(d.g))]),
            "inverse_dynamics": d.program([("q", q), ("qd", qd), ("qdd", qdd), ("theta", th)],
                                          [("tau", mat(d.tau))]),
            "forward_dynamics": d.program([("q", q), ("qd", qd), ("tau", tau), ("theta", th)],
                                          [("qdd", mat(d.qdd))]),
            "regressor": (self._regressor_program if numeric else
                          d.program([("q", q), ("qd", qd), ("v", v), ("vd", vd)], [("Y", d.Y)])),
        }
        if numeric:
            Yb = d.Y[:, list(self.base.independent)]
            progs["base_regressor"] = d.program([("q", q), ("qd", qd), ("v", v), ("vd", vd)],
                                                [("Yb", Yb)])
        return progs

    @cached_property
    def _numeric_programs(self) -> dict:
        return self.programs(numeric=True)

    def program(self, name: str) -> Program:
        """Numeric-kinematics program of one function, e.g. ``"regressor"``."""
        return self._numeric_programs[name]

    @cached_property
    def _regressor_program(self) -> Program:
        """Numeric-kinematics ``Y(q, qd, v, vd)``, shared by base parameters and code generation."""
        s, d = self.symbols, self.numeric
        return d.program([("q", s.q), ("qd", s.qd), ("v", s.v), ("vd", s.vd)], [("Y", d.Y)])

    @cached_property
    def base(self) -> BaseParameters:
        """Base (minimal identifiable) parameters, see :class:`BaseParameters`."""
        t0 = time.perf_counter()
        res = find_base_parameters(self._regressor_program, self.desc, self.param_names)
        self.timings["base parameters"] = time.perf_counter() - t0
        return res

    # -- display matrices ---------------------------------------------------------------------
    def _expanded(self, key: str) -> sp.Matrix:
        """A display matrix with its intermediate symbols substituted back (cached)."""
        cache = self.__dict__.setdefault("_expanded_cache", {})
        if key not in cache:
            d = self.display
            mats = {"D": lambda: sp.Matrix(d.D), "C": lambda: sp.Matrix(d.C),
                    "g": lambda: sp.Matrix(d.g), "Y": lambda: d.Y, "T": lambda: d.tool,
                    "J": lambda: d.J, "Jdot": lambda: d.Jdot}
            if key in mats:
                M = mats[key]()
            else:  # "T<k>": pose of link k
                M = d.link_poses[int(key[1:]) - 1]
            cache[key] = d.program(self._all_inputs(), [(key, M)]).expand()[key]
        return cache[key]

    def _all_inputs(self) -> list:
        s = self.symbols
        return [("q", s.q), ("qd", s.qd), ("qdd", s.qdd), ("v", s.v), ("vd", s.vd),
                ("tau", s.tau), ("theta", s.theta)]

    @property
    def D(self) -> sp.Matrix:
        """Inertia matrix ``D(q)`` (n, n) with symbolic parameters, fully expanded."""
        return self._expanded("D")

    @property
    def C(self) -> sp.Matrix:
        """Christoffel Coriolis/centrifugal matrix ``C(q, qd)`` (n, n)."""
        return self._expanded("C")

    @property
    def g(self) -> sp.Matrix:
        """Gravity vector ``g(q)`` (n, 1)."""
        return self._expanded("g")

    @property
    def Y(self) -> sp.Matrix:
        """Regressor ``Y(q, qd, v, vd)`` (n, p)."""
        return self._expanded("Y")

    def Y_row(self, i: int) -> sp.Matrix:
        """Row ``Y_i`` (1, p) of the regressor, ``i`` 1-based as in the paper."""
        return self.Y[i - 1, :]

    @property
    def tool_pose(self) -> sp.Matrix:
        """Tool pose in the world frame (4, 4)."""
        return self._expanded("T")

    @property
    def jacobian(self) -> sp.Matrix:
        """Geometric tool Jacobian (6, n), rows ``[linear; angular]``, world frame."""
        return self._expanded("J")

    @property
    def jacobian_dot(self) -> sp.Matrix:
        """Time derivative of :attr:`jacobian` (6, n), a function of ``q`` and ``qd``."""
        return self._expanded("Jdot")

    def link_pose(self, k: int) -> sp.Matrix:
        """World pose (4, 4) of link frame ``k`` (1-based)."""
        return self._expanded(f"T{k}")

    @property
    def base_params(self) -> list:
        """Base parameters as sympy expressions of the standard ones."""
        return self.base.expressions(self.symbols.theta)

    # -- code generation contract -------------------------------------------------------------
    def function_specs(self) -> list:
        """Function specs in generation order (see :mod:`derive.arm.specs`)."""
        from derive.arm.specs import build_specs

        return build_specs(self)

    def controller_laws(self) -> list:
        """The generated controllers of the model: the concurrent-actuation law."""
        return [self._concurrent_law]

    @cached_property
    def _concurrent_law(self):
        from derive.arm.law import concurrent_law

        return concurrent_law(self.desc.actuators, len(self.params), self.base.count)

    def metadata(self):
        """Facts about the model for generated files (:class:`derive.contract.PackageMetadata`)."""
        from derive.arm.specs import build_metadata

        return build_metadata(self)

    def latex_tex(self) -> str:
        """Standalone LaTeX document with the derived terms."""
        from derive.arm.latex import render_tex

        return render_tex(self)

    def latex_markdown(self) -> str:
        """Markdown with math blocks (renders on common code hosts)."""
        from derive.arm.latex import render_markdown

        return render_markdown(self)

    def __repr__(self) -> str:
        return f"<Model {self.name}: {self.n} joints, {len(self.params)} parameters>"
