"""A hand-made two-link planar arm that duck-types ``derive.load(...)``'s ``Model``.

It exists so that code generation can be tested without the derivation: every function of the
standard set is built with :class:`derive.program.ProgramBuilder` from a small closed-form
Lagrangian (fine for two joints, hopeless for six), the base parameters come from a numeric QR
of the stacked regressor. Standard DH, ``T_{i-1,i} = Rz(q_i) Tx(a_i)``, gravity ``-9.81`` along
world ``y``; parameters per link in the order of docs/conventions.md.
"""

from __future__ import annotations

import numpy as np
import sympy as sp

from derive.arm.law import concurrent_law
from derive.contract import PackageMetadata
from derive.program import Arg, FunctionSpec, ProgramBuilder

__all__ = ["ToyModel", "toy_model"]

_KINDS = ("m", "mx", "my", "mz", "Ixx", "Ixy", "Iyy", "Ixz", "Iyz", "Izz")
_LENGTHS = (sp.Rational(1), sp.Rational(7, 10))
_GRAVITY = (0.0, -9.81, 0.0)
#: Actuators per joint.
ACTUATORS = (2, 1)


def _nominal_theta() -> list:
    """Two slender rods of 2 kg and 1.5 kg with a little out-of-plane inertia."""
    theta = []
    for mass, a in ((2.0, 1.0), (1.5, 0.7)):
        cx = -a / 2.0  # COM in the middle of the link, link frame at its distal end
        izz_c = mass * a * a / 12.0
        izz = izz_c + mass * cx * cx
        iyy = izz
        ixx = 0.01
        theta += [mass, mass * cx, 0.0, 0.0, ixx, 0.0, iyy, 0.0, 0.0, izz]
    return theta


class ToyModel:
    """Two-link planar arm with the interface code generation consumes.

    Parameters
    ----------
    name : str
        Robot name, used as C prefix.
    """

    def __init__(self, name: str = "toy2"):
        self.name = name
        n = 2
        self.q = list(sp.symbols(f"q1:{n + 1}", real=True))
        self.qd = list(sp.symbols(f"qd1:{n + 1}", real=True))
        self.qdd = list(sp.symbols(f"qdd1:{n + 1}", real=True))
        self.v = list(sp.symbols(f"v1:{n + 1}", real=True))
        self.vd = list(sp.symbols(f"vd1:{n + 1}", real=True))
        self.tau = list(sp.symbols(f"tau1:{n + 1}", real=True))
        self.param_names = [f"{k}_{i + 1}" for i in range(n) for k in _KINDS]
        self.theta = [sp.Symbol(s, real=True) for s in self.param_names]
        self.n = n
        self._derive()

    # -- closed-form Lagrangian ----------------------------------------------------------------
    def _derive(self):
        q, qd = self.q, self.qd
        T = sp.eye(4)
        poses = []
        for qi, a in zip(q, _LENGTHS):
            c, s = sp.cos(qi), sp.sin(qi)
            T = T * sp.Matrix([[c, -s, 0, a * c], [s, c, 0, a * s], [0, 0, 1, 0], [0, 0, 0, 1]])
            T = T.applyfunc(lambda e: sp.expand(sp.trigsimp(e)))
            poses.append(T)
        self.tool = poses[-1]
        qdv = sp.Matrix(qd)
        gvec = sp.Matrix(_GRAVITY)
        ke, pe = 0, 0
        for i, Ti in enumerate(poses):
            R, p = Ti[:3, :3], Ti[:3, 3]
            th = self.theta[10 * i:10 * i + 10]
            m, mc = th[0], sp.Matrix(th[1:4])
            I = sp.Matrix([[th[4], th[5], th[7]], [th[5], th[6], th[8]], [th[7], th[8], th[9]]])
            vo = p.jacobian(q) * qdv
            w = sp.Matrix([0, 0, sum(qd[: i + 1])])
            ke += (m * vo.dot(vo) / 2 + vo.dot(w.cross(R * mc))
                   + (w.T * R * I * R.T * w)[0] / 2)
            pe += -gvec.dot(m * p + R * mc)
        D = sp.Matrix(sp.hessian(ke, qd)).applyfunc(sp.expand)
        n = self.n
        C = sp.zeros(n, n)
        for k in range(n):
            for j in range(n):
                C[k, j] = sp.expand(sum(
                    (sp.diff(D[k, j], q[i]) + sp.diff(D[k, i], q[j]) - sp.diff(D[i, j], q[k]))
                    * qd[i] / 2 for i in range(n)))
        g = sp.Matrix([sp.expand(sp.diff(pe, qi)) for qi in q])
        self.D, self.C, self.g = D, C, g
        Jv = self.tool[:3, 3].jacobian(q)
        Jw = sp.Matrix([[0] * n, [0] * n, [1] * n])
        self.J = Jv.col_join(Jw)
        rhs = D * sp.Matrix(self.vd) + C * sp.Matrix(self.v) + g
        self.Y = sp.Matrix(rhs).jacobian(self.theta).applyfunc(sp.expand)
        self._base_params()

    def _base_params(self):
        """Independent regressor columns by pivoted QR over random states, and ``K``."""
        f = sp.lambdify([self.q, self.qd, self.v, self.vd], self.Y, "numpy")
        rng = np.random.default_rng(0)
        W = np.vstack([np.asarray(f(*rng.uniform(-2, 2, (4, self.n))), dtype=float)
                       for _ in range(40)])
        p = W.shape[1]
        _, R, perm = _qr_pivoted(W)
        rank = int(np.sum(np.abs(np.diag(R)) > 1e-9 * abs(R[0, 0])))
        ind = sorted(perm[:rank].tolist())
        dep = [j for j in range(p) if j not in ind]
        beta = np.linalg.lstsq(W[:, ind], W[:, dep], rcond=None)[0]
        beta = np.round(beta, 12) + 0.0
        K = np.zeros((rank, p))
        for r, j in enumerate(ind):
            K[r, j] = 1.0
        for c, j in enumerate(dep):
            K[:, j] = beta[:, c]
        self.base_cols = ind
        self.K = K
        self.base_param_names = [f"b{r + 1}_{self.param_names[j]}" for r, j in enumerate(ind)]
        self.base_param_expressions = [
            " + ".join(_term(K[r, j], self.param_names[j]) for j in range(p) if K[r, j] != 0)
            for r in range(rank)]
        self.Yb = self.Y[:, ind]

    # -- the Model interface -------------------------------------------------------------------
    def function_specs(self) -> list:
        """The nine functions of the standard set, as :class:`FunctionSpec`."""
        n, p, pb = self.n, len(self.theta), len(self.base_cols)

        def vec(name, doc, units, size=n):
            return Arg(name, (size, 1), doc, units)

        q = vec("q", "joint positions", "rad")
        qd = vec("qd", "joint velocities", "rad/s")
        qdd = vec("qdd", "joint accelerations", "rad/s^2")
        v = vec("v", "reference velocity", "rad/s")
        vd = vec("vd", "reference acceleration", "rad/s^2")
        tau = vec("tau", "joint torques", "N m")
        theta = vec("theta", "standard dynamic parameters", "kg, kg m, kg m^2", p)
        groups = {"q": self.q, "qd": self.qd, "qdd": self.qdd, "v": self.v, "vd": self.vd,
                  "tau": self.tau, "theta": self.theta}

        def spec(name, doc, ins, outs):
            b = ProgramBuilder()
            bound = {}
            # bind the trigonometric terms so the programs have real assignments
            for qi in self.q:
                bound[sp.sin(qi)] = b.bind(sp.sin(qi))
                bound[sp.cos(qi)] = b.bind(sp.cos(qi))
            outputs = []
            for arg, M in outs:
                outputs.append((arg.name, sp.Matrix(M).xreplace(bound)))
            prog = b.program([(a.name, groups[a.name]) for a in ins], outputs)
            return FunctionSpec(name, doc, list(ins), [a for a, _ in outs], prog)

        D, C, g = self.D, self.C, self.g
        tau_id = D * sp.Matrix(self.qdd) + C * sp.Matrix(self.qd) + g
        adj = sp.Matrix([[D[1, 1], -D[0, 1]], [-D[1, 0], D[0, 0]]])
        det = D[0, 0] * D[1, 1] - D[0, 1] * D[1, 0]
        qdd_fd = adj * (sp.Matrix(self.tau) - C * sp.Matrix(self.qd) - g) / det
        return [
            spec("fk", "Tool pose in the world frame.", [q],
                 [(Arg("T", (4, 4), "homogeneous tool pose in world", "m"), self.tool)]),
            spec("jacobian", "Geometric tool Jacobian, [linear; angular], world frame.", [q],
                 [(Arg("J", (6, n), "tool Jacobian", "m/rad | 1"), self.J)]),
            spec("inertia", "Joint-space inertia matrix.", [q, theta],
                 [(Arg("D", (n, n), "inertia matrix", "kg m^2"), D)]),
            spec("coriolis", "Christoffel Coriolis matrix.", [q, qd, theta],
                 [(Arg("C", (n, n), "Coriolis matrix", "kg m^2/s"), C)]),
            spec("gravity", "Gravity torques.", [q, theta],
                 [(Arg("g", (n, 1), "gravity torques", "N m"), g)]),
            spec("inverse_dynamics", "Joint torques for a motion.", [q, qd, qdd, theta],
                 [(Arg("tau", (n, 1), "joint torques", "N m"), tau_id)]),
            spec("forward_dynamics", "Joint accelerations for torques.", [q, qd, tau, theta],
                 [(Arg("qdd", (n, 1), "joint accelerations", "rad/s^2"), qdd_fd)]),
            spec("regressor", "Slotine-Li regressor.", [q, qd, v, vd],
                 [(Arg("Y", (n, p), "regressor", "mixed"), self.Y)]),
            spec("base_regressor", "Regressor of the base parameters.", [q, qd, v, vd],
                 [(Arg("Yb", (n, pb), "base regressor", "mixed"), self.Yb)]),
        ]

    def controller_laws(self) -> list:
        """The concurrent-actuation controller over the toy's regressors."""
        return [concurrent_law(ACTUATORS, len(self.theta), len(self.base_cols))]

    def metadata(self) -> PackageMetadata:
        """Names, nominal values and base parameters of the toy."""
        return PackageMetadata(
            robot=self.name,
            n=self.n,
            convention="standard DH",
            source="tests/codegen/toy_model.py",
            joint_names=[f"joint{i + 1}" for i in range(self.n)],
            joint_types=["revolute"] * self.n,
            actuators=list(ACTUATORS),
            gravity=list(_GRAVITY),
            param_names=list(self.param_names),
            param_latex=[sp.latex(s) for s in self.theta],
            theta=_nominal_theta(),
            base_param_names=list(self.base_param_names),
            base_map=self.K.tolist(),
            base_param_expressions=list(self.base_param_expressions),
            limits={"q": [[-3.0, 3.0]] * self.n, "qd": [[-5.0, 5.0]] * self.n},
        )

    def latex_tex(self) -> str:
        """A small LaTeX document with the inertia matrix."""
        return ("\\documentclass{article}\n\\begin{document}\n"
                f"$$D(q) = {sp.latex(self.D)}$$\n\\end{{document}}\n")

    def latex_markdown(self) -> str:
        """The same as Markdown with math."""
        return f"# {self.name}\n\n$$D(q) = {sp.latex(self.D)}$$\n"


def _qr_pivoted(W):
    """Householder QR with column pivoting (numpy only; greedy largest remaining norm)."""
    A = np.array(W, dtype=float)
    m, p = A.shape
    perm = np.arange(p)
    R = np.zeros((min(m, p), p))
    for k in range(min(m, p)):
        norms = np.linalg.norm(A[k:, k:], axis=0)
        j = k + int(np.argmax(norms))
        A[:, [k, j]] = A[:, [j, k]]
        R[:, [k, j]] = R[:, [j, k]]
        perm[[k, j]] = perm[[j, k]]
        x = A[k:, k]
        nx = np.linalg.norm(x)
        if nx == 0:
            break
        v = x.copy()
        v[0] += np.copysign(nx, x[0])
        v /= np.linalg.norm(v)
        A[k:, k:] -= 2.0 * np.outer(v, v @ A[k:, k:])
        R[k, k:] = A[k, k:]
    return None, R, perm


def _term(c: float, name: str) -> str:
    return name if c == 1.0 else f"{float(c)!r}*{name}"


def toy_model(name: str = "toy2") -> ToyModel:
    """Build the toy model (about a second of sympy)."""
    return ToyModel(name)
