"""Symbolic task-space model of a cooperating system (docs/cooperative.md).

>>> import derive
>>> model = derive.load("dual_planar3")   # a system file gives a SystemModel
>>> model.A(1), model.J(1)                # sympy matrices of arm 1's closure
>>> model.D, model.g                      # planar systems: the totals, for display

The model is built from straight-line programs (:mod:`derive.program`):

- each arm's own :class:`~derive.arm.model.Model`, with the mount folded into its base and the
  system's gravity, gives ``J_i, Jdot_i`` (rows of the task), ``D_i, C_i, g_i`` and the
  Slotine-Li regressor ``Y_i``;
- the object is the last link of a virtual chain (planar: slide x, slide y, turn z; spatial:
  slide x, y, z, turn z, y, x) whose :class:`Model` gives ``D_o, C_o, g_o, Y_o`` in the task
  coordinates (after the fixed permutation of the spatial angles);
- ``A_i(x_c)`` and ``Adot_i(x_c, xcd)`` are one small program over the task coordinates.

``E_i = J_i^-1 A_i`` is never inverted symbolically: :mod:`derive.system.programs` composes
all of them into one straight-line program whose linear solves are unrolled ``LDL^T``
factorisations, and :meth:`SystemModel.evaluate` evaluates those programs with numpy.
"""

from __future__ import annotations

from dataclasses import replace
from functools import cached_property

import numpy as np
import sympy as sp

from derive.checks import rot_y
from derive.description import Joint, RobotDescription, rot_x, rot_z
from derive.program import ProgramBuilder
from derive.arm.model import Model
from derive.system.description import SystemDescription

__all__ = ["SystemModel"]


def _skew(r) -> sp.Matrix:
    return sp.Matrix([[0, -r[2], r[1]], [r[2], 0, -r[0]], [-r[1], r[0], 0]])


class SystemModel:
    """Task-space model of arms holding one object.

    Parameters
    ----------
    desc : SystemDescription
        As loaded by :func:`derive.system.load_system`.

    Attributes
    ----------
    desc : SystemDescription
    xc, xcd, vx, vxd : list of sympy.Symbol
        Task coordinates (``x, y, phi`` or ``x, y, z, roll, pitch, yaw``; m, rad), their
        rates, and the regressor's reference velocity and acceleration (``n_c`` each).
    q, tau : list of sympy.Symbol
        Every arm's joints and torques, arm-major (``nm`` each).
    theta : list of sympy.Symbol
        System parameters, named as :attr:`SystemDescription.param_names`.
    rows : list of int
        Rows of a twist ``[v; omega]`` the task keeps (planar ``[0, 1, 5]``).
    perm : list of int
        Object-chain coordinates ``q_o = xc[perm]`` (spatial: angles in yaw, pitch, roll order).
    """

    kind = "system"

    def __init__(self, desc: SystemDescription):
        self.desc = desc
        self.timings: dict = {}
        names = ["x", "y", "phi"] if desc.task == "planar" else \
            ["x", "y", "z", "roll", "pitch", "yaw"]
        self.xc = [sp.Symbol(f"xc_{nm}", real=True) for nm in names]
        self.xcd = [sp.Symbol(f"xcd_{nm}", real=True) for nm in names]
        self.vx = [sp.Symbol(f"vx_{nm}", real=True) for nm in names]
        self.vxd = [sp.Symbol(f"vxd_{nm}", real=True) for nm in names]
        nm_ = desc.n_joints
        self.q = [sp.Symbol(f"q{k + 1}", real=True) for k in range(nm_)]
        self.tau = [sp.Symbol(f"tau{k + 1}", real=True) for k in range(nm_)]
        self.theta = [sp.Symbol(nm, real=True) for nm in desc.param_names]
        self.rows = [0, 1, 5] if desc.task == "planar" else list(range(6))
        # object chain coordinates q_o = xc[perm]
        self.perm = [0, 1, 2] if desc.task == "planar" else [0, 1, 2, 5, 4, 3]

    @property
    def symbols(self) -> dict:
        """Ordered input symbol lists by name: xc, xcd, vx, vxd, q, tau, theta."""
        return {"xc": self.xc, "xcd": self.xcd, "vx": self.vx, "vxd": self.vxd, "q": self.q,
                "tau": self.tau, "theta": self.theta}

    # -- facts ------------------------------------------------------------------------------------
    @property
    def name(self) -> str:
        """The system's name (a C identifier)."""
        return self.desc.name

    @property
    def n_c(self) -> int:
        """Task-space dimension."""
        return self.desc.n_c

    @property
    def param_names(self) -> list:
        """Names of the system parameters (:attr:`SystemDescription.param_names`)."""
        return self.desc.param_names

    @property
    def theta_nominal(self) -> np.ndarray:
        """Nominal system parameters (p,): the arms' standard vectors, then the object's."""
        return self.desc.theta

    # -- the pieces -------------------------------------------------------------------------------
    @cached_property
    def arm_models(self) -> list:
        """Each arm's :class:`Model`, its mount folded into the base, the system's gravity."""
        out = []
        for i, mount in enumerate(self.desc.arms):
            d = mount.description
            base = sp.Matrix(mount.base.tolist()) * d.base
            out.append(Model(replace(d, base=base, gravity=tuple(float(g) for g in
                                                                 self.desc.gravity),
                                     name=f"{self.name}_arm{i + 1}")))
        return out

    @cached_property
    def object_model(self) -> Model:
        """The virtual chain whose last link is the object (coordinates ``xc[perm]``)."""
        if self.desc.task == "planar":
            kinds = [("prismatic", (1, 0, 0)), ("prismatic", (0, 1, 0)), ("revolute", (0, 0, 1))]
        else:
            kinds = [("prismatic", (1, 0, 0)), ("prismatic", (0, 1, 0)), ("prismatic", (0, 0, 1)),
                     ("revolute", (0, 0, 1)), ("revolute", (0, 1, 0)), ("revolute", (1, 0, 0))]
        joints = []
        for k, (kind, axis) in enumerate(kinds):
            inertial = tuple(float(v) for v in self.desc.object_params) if k == len(kinds) - 1 \
                else (0.0,) * 10
            joints.append(Joint(name=f"o{k + 1}", type=kind, pre=sp.eye(4), axis=axis,
                                post=sp.eye(4), inertial=inertial))
        return Model(RobotDescription(name=f"{self.name}_object", joints=tuple(joints),
                                      gravity=tuple(float(g) for g in self.desc.gravity),
                                      convention="urdf", source=self.desc.source))

    @cached_property
    def closure_program(self):
        """Program ``(xc, xcd) -> A_1, Adot_1, T_1, ..., A_m, Adot_m, T_m``.

        ``A_i, Adot_i`` are ``n_c x n_c``; ``T_i`` (4, 4) is the world pose tool ``i`` must take.
        """
        b = ProgramBuilder("a")
        xc, xcd = self.xc, self.xcd
        if self.desc.task == "planar":
            R = rot_z(xc[2])[:3, :3]
            B = sp.zeros(6, 3)
            B[0, 0] = B[1, 1] = B[5, 2] = 1
        else:
            R = (rot_z(xc[5]) * rot_y(xc[4]) * rot_x(xc[3]))[:3, :3]
            B = sp.zeros(6, 6)
            B[:3, :3] = sp.eye(3)
            Rz, Rzy = rot_z(xc[5])[:3, :3], (rot_z(xc[5]) * rot_y(xc[4]))[:3, :3]
            B[3:, 3] = Rzy[:, 0]
            B[3:, 4] = Rz[:, 1]
            B[3:, 5] = sp.Matrix([0, 0, 1])
        R = R.applyfunc(b.bind)
        To = sp.eye(4)
        To[:3, :3] = R
        To[:2 if self.desc.task == "planar" else 3, 3] = sp.Matrix(
            xc[:2] if self.desc.task == "planar" else xc[:3])
        rates = dict(zip(xc, xcd))
        outs = []
        for i, mount in enumerate(self.desc.arms):
            p = sp.Matrix([sp.Float(v) if v != 0 else sp.Integer(0) for v in mount.grasp[:3, 3]])
            r = (R * p).applyfunc(b.bind)
            G = sp.eye(6)
            G[:3, 3:] = -_skew(r)
            A = (G * B)[self.rows, :].applyfunc(b.bind)
            Ad = A.applyfunc(lambda e: b.time_derivative(e, rates))
            grasp = sp.Matrix(4, 4, [sp.Float(v) if v not in (0, 1, -1) else sp.Integer(int(v))
                                     for v in mount.grasp.ravel()])
            outs += [(f"A{i + 1}", A), (f"Adot{i + 1}", Ad),
                     (f"T{i + 1}", (To * grasp).applyfunc(b.bind))]
        return b.program([("xc", list(xc)), ("xcd", list(xcd))], outs)

    def A(self, i: int) -> sp.Matrix:
        """``A_i(x_c)`` (n_c, n_c), arm ``i`` 1-based: tool twist per unit ``xcd``."""
        return self.closure_program.expand()[f"A{i}"]

    def J(self, i: int) -> sp.Matrix:
        """``J_i(q_i)`` (n_c, n): arm ``i``'s tool Jacobian rows of the task, world frame."""
        am = self.arm_models[i - 1]
        k0 = sum(self.desc.arm_joints[:i - 1])
        return am.jacobian[self.rows, :].xreplace(dict(zip(am.symbols.q,
                                                           self.q[k0:k0 + am.n])))

    def _display(self, i: int):
        from derive.system.display import arm_display

        return arm_display(self, i)

    def E(self, i: int) -> sp.Matrix:
        """``E_i = J_i^-1 A_i`` for display (planar systems only: a 3x3 solve)."""
        return self._display(i).E

    def h(self, i: int) -> sp.Matrix:
        """World tool pose ``h_i(q_i)`` (4, 4) of arm ``i`` (planar display)."""
        return self._display(i).h

    def pi(self, i: int) -> sp.Matrix:
        """World pose ``pi_i(x_c)`` (4, 4) the grasp of arm ``i`` demands."""
        return self.closure_program.expand()[f"T{i}"]

    def E_dot(self, i: int) -> sp.Matrix:
        """``Edot_i`` (3, 3) along ``xcd`` (planar display)."""
        return self._display(i).Edot

    def D_bar(self, i: int) -> sp.Matrix:
        """Arm ``i``'s inertia in task coordinates ``E_i^T D_i E_i`` (planar display)."""
        return self._display(i).Dbar

    def g_bar(self, i: int) -> sp.Matrix:
        """``E_i^T g_i`` (planar display)."""
        return self._display(i).gbar

    @property
    def D(self) -> sp.Matrix:
        """Task-space inertia ``sum_i D_bar_i + D_o`` (planar display)."""
        return sum((self.D_bar(i) for i in range(1, self.desc.n_arms + 1)), self.D_o)

    @property
    def g(self) -> sp.Matrix:
        """Task-space gravity ``sum_i g_bar_i + g_o`` (planar display)."""
        return sum((self.g_bar(i) for i in range(1, self.desc.n_arms + 1)), self.g_o)

    def _object_term(self, key: str) -> sp.Matrix:
        """The object chain's expanded ``D``, ``C`` or ``g`` in task coordinates and symbols."""
        om, n = self.object_model, self.n_c
        subs = {}
        for k, j in enumerate(self.perm):  # q_o[k] = xc[perm[k]]
            subs[om.symbols.q[k]], subs[om.symbols.qd[k]] = self.xc[j], self.xcd[j]
        th = om.symbols.theta
        subs.update({t: sp.Integer(0) for t in th[:-10]})
        subs.update(zip(th[-10:], self.theta[-10:]))
        M = om._expanded(key).xreplace(subs)
        P = sp.eye(n)[self.perm, :]
        return P.T * M * P if M.cols == n else P.T * M

    @property
    def D_o(self) -> sp.Matrix:
        """Object inertia ``D_o(x_c)`` (n_c, n_c) with the object's parameter symbols."""
        return self._object_term("D")

    @property
    def C_o(self) -> sp.Matrix:
        """Object Coriolis matrix ``C_o(x_c, xcd)`` (n_c, n_c), Christoffel form."""
        return self._object_term("C")

    @property
    def g_o(self) -> sp.Matrix:
        """Object gravity ``g_o(x_c)`` (n_c, 1)."""
        return self._object_term("g")

    def latex_markdown(self) -> str:
        """Markdown with math blocks (see :mod:`derive.system.latex`)."""
        from derive.system.latex import render_system_markdown

        return render_system_markdown(self)

    def latex_tex(self) -> str:
        """Standalone LaTeX document (see :mod:`derive.system.latex`)."""
        from derive.system.latex import render_system_tex

        return render_system_tex(self)

    # -- numeric evaluation of the programs -------------------------------------------------------
    @cached_property
    def _functions(self) -> dict:
        return {name: prog.lambdify() for name, prog in self.programs.items()}

    def evaluate(self, xc, xcd, q, theta=None, vx=None, vxd=None, tau=None) -> dict:
        """All task-space terms at one state, evaluated from :attr:`programs` with numpy.

        Parameters
        ----------
        xc, xcd : (n_c,) array_like
            Task coordinates and rates (m, rad; m/s, rad/s).
        q : (nm,) array_like
            Every arm's joints, arm-major, on the closure.
        theta : (p,) array_like, optional
            System parameters (default the description's).
        vx, vxd : (n_c,) array_like, optional
            Reference velocity and acceleration of the regressor (default ``xcd`` and 0).
        tau : (nm,) array_like, optional
            Joint torques for ``xcdd`` (default zeros).

        Returns
        -------
        dict
            ``E, E_dot`` (nm, n_c); ``D, C`` (n_c, n_c); ``g`` (n_c,); ``Y`` (n_c, p);
            ``xcdd`` (n_c,); ``T`` (m, 4, 4) the grasp poses.
        """
        s = self.desc
        f = self._functions
        xc, xcd, q = (np.asarray(a, dtype=float) for a in (xc, xcd, q))
        theta = s.theta if theta is None else np.asarray(theta, dtype=float)
        vx = xcd if vx is None else np.asarray(vx, dtype=float)
        vxd = np.zeros(s.n_c) if vxd is None else np.asarray(vxd, dtype=float)
        tau = np.zeros(s.n_joints) if tau is None else np.asarray(tau, dtype=float)
        return {"E": f["E"](xc, q)[0], "E_dot": f["E_dot"](xc, xcd, q)[0],
                "D": f["task_inertia"](xc, q, theta)[0],
                "C": f["task_coriolis"](xc, xcd, q, theta)[0],
                "g": f["task_gravity"](xc, q, theta)[0][:, 0],
                "Y": f["task_regressor"](xc, xcd, q, vx, vxd)[0],
                "xcdd": f["task_forward_dynamics"](xc, xcd, q, tau, theta)[0][:, 0],
                "T": np.array(f["grasp_frames"](xc))}

    # -- straight-line programs (code generation) -------------------------------------------
    @cached_property
    def derivation(self):
        """The :class:`~derive.system.programs.SystemDerivation` (built once)."""
        from derive.system.programs import SystemDerivation

        return SystemDerivation(self)

    @cached_property
    def programs(self) -> dict:
        """Programs by generated-function name (signatures in :mod:`derive.system.specs`)."""
        d, y = self.derivation, self.symbols
        M = sp.Matrix
        xc, xcd, q, th = ("xc", y["xc"]), ("xcd", y["xcd"]), ("q", y["q"]), ("theta", y["theta"])
        return {
            "E": d.program([xc, q], [("E", M.vstack(*d.E))]),
            "E_dot": d.program([xc, xcd, q], [("E_dot", M.vstack(*d.Edot))]),
            "task_inertia": d.program([xc, q, th], [("D", d.D)]),
            "task_coriolis": d.program([xc, xcd, q, th], [("C", d.C)]),
            "task_gravity": d.program([xc, q, th], [("g", d.g)]),
            "task_regressor": self._task_regressor_program,
            # only the independent columns: the rest of Y is pruned from the generated code
            "task_base_regressor": d.program(
                [xc, xcd, q, ("vx", y["vx"]), ("vxd", y["vxd"])],
                [("Yb", d.Y[:, list(self.base.independent)])]),
            "task_forward_dynamics": d.program([xc, xcd, q, ("tau", y["tau"]), th],
                                               [("xcdd", d.xcdd)]),
            "grasp_frames": d.program([xc], [(f"T{i + 1}", T) for i, T in enumerate(d.poses)]),
            "tool_frames": d.program([q], [(f"T{i + 1}", T) for i, T in enumerate(d.tools)]),
            "tool_jacobians": d.program([q], [(f"J{i + 1}", J) for i, J in enumerate(d.J)]),
        }

    @cached_property
    def _task_regressor_program(self):
        """``Y_x(xc, xcd, q, vx, vxd)``, shared by the base parameters and code generation."""
        d, y = self.derivation, self.symbols
        return d.program([("xc", y["xc"]), ("xcd", y["xcd"]), ("q", y["q"]), ("vx", y["vx"]),
                          ("vxd", y["vxd"])], [("Y", d.Y)])

    def program(self, name: str):
        """One program of :attr:`programs`."""
        return self.programs[name]

    @cached_property
    def base(self):
        """Base parameters of the task-space regressor (a :class:`BaseParameters`).

        The regressor is stacked over random states on the closure near the nominal pose
        (object offsets up to 0.05 m and 0.1 rad, joints by the loader's inverse kinematics,
        rates uniform in [-2, 2]); leaders are offered link by link as for single robots.
        """
        import time

        from derive.base_params import LEADER_PRIORITY, base_parameters_from_samples
        from derive.system.ik import ArmKinematics, object_frame, solve_ik

        t0 = time.perf_counter()
        s = self.desc
        f = self._task_regressor_program.lambdify()
        rng = np.random.default_rng(0)
        count = max(40, int(np.ceil(4 * s.n_params / s.n_c)))
        amp = np.array([0.05] * (s.n_c // 2) + [0.1] * (s.n_c - s.n_c // 2))
        kins = [ArmKinematics(a.base, a.description) for a in s.arms]
        seeds = [a.q0 if a.q0 is not None else np.zeros(a.n) for a in s.arms]
        rows = []
        for _ in range(count):
            xc = s.object_pose + rng.uniform(-1, 1, s.n_c) * amp
            To = object_frame(s.task, xc)
            q = []
            for k, (kin, mount) in enumerate(zip(kins, s.arms)):
                qk, res = solve_ik(kin, To @ mount.grasp, self.rows, [seeds[k]])
                if res > 1e-9:
                    raise ValueError(f"{s.name}: no closure near the nominal pose for the base "
                                     f"parameters (residual {res:.3g})")
                seeds[k] = qk
                q.append(qk)
            xcd, vx, vxd = (rng.uniform(-2, 2, s.n_c) for _ in range(3))
            rows.append(f(xc, xcd, np.concatenate(q), vx, vxd)[0])
        order, c = [], 0
        for size in s.arm_param_sizes + (10,):
            links = size // 10
            order += [c + 10 * i + k for i in range(links) for k in LEADER_PRIORITY]
            order += list(range(c + 10 * links, c + size))
            c += size
        base = base_parameters_from_samples(np.vstack(rows), s.param_names, order, s.name)
        self.timings["base parameters"] = time.perf_counter() - t0
        return base

    def function_specs(self) -> list:
        """Function specs in generation order (see :mod:`derive.system.specs`)."""
        from derive.system.specs import build_system_specs

        return build_system_specs(self)

    def controller_laws(self) -> list:
        """Generated controllers of the system: the cooperative law (derive/system/law.py)."""
        from derive.system.law import cooperative_law

        d = self.desc
        return [cooperative_law(d.n_joints, d.n_c, d.n_params, self.base.independent)]

    def metadata(self):
        """The :class:`~derive.contract.PackageMetadata` of the system's package."""
        from derive.system.specs import build_system_metadata

        return build_system_metadata(self)

    def __repr__(self) -> str:
        return (f"<SystemModel {self.name}: {self.desc.n_arms} arms, {self.desc.task} task, "
                f"{self.desc.n_params} parameters>")
