"""The concurrent-actuation failure-compensation law, defined once (docs/algorithms.md §4-6).

This module is the only definition of the errors (4.3), the controller (4.4), the update laws
(4.5), their options (5.1)-(5.4) and the discrete step (6.1). Code generation prints its
kernels into the generated C controller (loops over joints, actuators and estimate entries)
and into the package's numpy fallback (the same kernels vectorised over those index ranges);
the regressor between the stages is the model's generated ``regressor`` or
``base_regressor``. The independent numpy implementation used as test oracle is
:class:`reference.concurrent.NumpyConcurrentController`.

Why kernels and not one straight-line program: the law is element-wise over ``n_act x np``
estimates (720 for a 6-joint arm with two actuators per joint). As straight-line code it
would be tens of thousands of instructions (about 10 us per step); as a loop body it is a
handful, and the step stays well under a microsecond.

Layout (shared by the generated C struct, the Python class and the kernels)
-------------------------------------------------------------------------
Actuators are numbered joint-major, ``a = 0 .. n_act - 1``; actuator ``a`` drives joint
``joint_of[a]`` (:func:`derive.description.actuator_table`). The estimates of actuator ``a``
are row ``a`` of an ``(n_act, NP)`` row-major block, ``NP = max(p, pb)``; a law estimating
``np <= NP`` parameters (the standard ``p`` or the base ``pb``) uses the first ``np`` columns
of each row and leaves the others unchanged (zero rates). Likewise the failure estimates
of actuator ``a`` are row ``a`` of an ``(n_act, NB)`` block, ``NB = MAX_BASIS``, of which the
first ``nb`` (the basis in use, set at run time) are used.

Kernels
-------
:data:`KERNELS` is an ordered tuple of :class:`Kernel`; each computes named outputs from
scalar symbols, for every index of its domain:

``frequency`` (``j < n_freq``)
    the known signals ``f_sin = sin(omega_j t)``, ``f_cos = cos(omega_j t)`` of the failure
    basis (docs/algorithms.md 4.7); the caller arranges them into ``f``: ``1`` first when
    the constant is in the basis, then ``sin, cos`` per frequency (``nb`` entries);
``joint`` (``i``)
    the velocity-limited error ``e_sat`` (``e`` itself while ``e_limit`` is off), the
    errors ``r``, ``v``, ``vd`` and the dead-zoned ``rho``; then the regressor
    ``y = Y(q, qd, v, vd)`` is evaluated (glue);
``actuator_sum`` (``a``, summed over ``k < np``)
    the regressor-estimate product ``Y_theta``;
``basis_sum`` (``a``, summed over ``b < nb``)
    the failure term ``p_f = p_hat_ij^T f(t)`` and ``gff = gamma_ij |f(t)|^2``;
``actuator`` (``a``, with ``i = joint_of[a]``)
    the command ``u`` and the step length ``h``;
``basis`` (``a``, ``b < nb``)
    the failure estimates' rate ``dp`` and step ``p_next``;
``estimate`` (``a``, ``k < np``)
    the parameter estimates' rate ``dtheta`` and step ``theta_next``;
``clock`` (once, last)
    the controller's clock after the step, ``t_next = t + dt``.

With the constant basis alone (``f = (1)``, the model (3.5)) every formula reduces exactly,
in floating point, to the law without a basis (products with 1.0 and sums with one term).

A symbol in a kernel is a signal (:data:`SIGNALS`), a state (:data:`STATE`), a parameter
(:data:`PARAMETERS`) or an output of an earlier kernel, indexed by its own size: ``rho`` in
the ``estimate`` domain means ``rho[joint_of[a]]``, ``theta_min`` means ``theta_min[k]``,
``f`` in the ``basis`` domain ``f[b]``. The C step replaces the estimates as it goes
(:data:`STEP`: ``p_hat`` in the ``basis`` kernel, ``theta_hat`` entry by entry in the
``estimate`` kernel, the clock ``t`` last), so a kernel reads a state only up to the kernel
that replaces it; the commands see the estimates before the step.

Adding an option
----------------
1. Append a :class:`LawParameter` to :data:`PARAMETERS` (name, size, meaning, units, default,
   check, and ``switch``/``off`` if it can be turned off in the C struct).
2. Use its symbol (:func:`sym`) in the kernels. A new quantity that a later kernel reads
   (a second per-actuator sum such as ``Y_i Gamma_ij Y_i^T`` for a normalisation, or the
   unsaturated command for an anti-windup rule in the ``estimate`` kernel) is an output of
   its kernel listed in :data:`INTERMEDIATE` with its size; any other output is a temporary
   of its kernel.
3. Give the oracle (``reference/concurrent.py``) the same option and describe it in
   docs/algorithms.md. The C struct, its validation, the Python class's keywords and both
   evaluations are rendered or derived from :data:`PARAMETERS` and :data:`KERNELS`.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from derive.contract import ControllerLaw
from derive.law import LawParameter, clip, sym

__all__ = ["Kernel", "PARAMETERS", "SIGNALS", "STATE", "OUTPUTS", "KERNELS", "INTERMEDIATE",
           "STEP", "RHS", "SIZES", "MAX_FREQUENCIES", "MAX_BASIS", "concurrent_law"]


@dataclass(frozen=True)
class Kernel:
    """Scalar formulas evaluated for every index of a domain (see the module docstring).

    Attributes
    ----------
    domain : {"clock", "frequency", "joint", "actuator_sum", "basis_sum", "actuator", \
"basis", "estimate"}
    outputs : tuple of (str, sympy.Expr)
        In evaluation order; a later formula may use an earlier output of the same kernel.
        Outputs that are not among the law's quantities (``OUTPUTS``, ``INTERMEDIATE``) are
        temporaries local to the kernel.
    """

    domain: str
    outputs: tuple


_INF = float("inf")

#: Named sizes of the law's quantities (see :class:`LawParameter`): ``coef`` is one entry per
#: basis function per actuator (``(n_act, NB)`` row-major, the first ``nb`` in use),
#: ``basis`` one per basis function (``NB``), ``frequency`` one per frequency (``NF``).
SIZES = ("joint", "actuator", "estimate", "param", "scalar", "coef", "basis", "frequency")
#: Most frequencies of the failure basis, ``NF``: the basis is ``1`` (optional), then
#: ``sin(omega_j t), cos(omega_j t)`` for ``j < n_freq <= NF``.
MAX_FREQUENCIES = 4
#: Most basis functions, ``NB = 1 + 2 NF``.
MAX_BASIS = 1 + 2 * MAX_FREQUENCIES

#: Gains and options of the law, in the order of the C struct.
PARAMETERS = (
    LawParameter("lam", "joint", "lambda of r = de/dt + lambda sat(e)", "1/s", 5.0, "positive"),
    LawParameter("e_limit", "joint",
                 "velocity-limited error: e in r, v and vd is e itself up to e_limit / 2 "
                 "and bends towards e_limit beyond (lambda e_limit caps the error rate "
                 "asked for)",
                 "rad | m", _INF, "positive", "limit_error", _INF),
    LawParameter("K", "actuator", "feedback gain K_ij", "N m s/rad | N s/m", 10.0, "positive"),
    LawParameter("Gamma", "estimate", "diagonal of the adaptation gain Gamma_ij", "mixed", 1.0,
                 "positive"),
    LawParameter("gamma", "actuator", "adaptation gain gamma_ij of p_hat_ij", "mixed", 1.0,
                 "positive"),
    LawParameter("sigma", "scalar", "sigma-modification leakage (0: off)", "1", 0.0,
                 "nonnegative", off=0.0),
    LawParameter("leak", "scalar",
                 "leak rate of theta_hat_ij towards theta_init_ij and of p_hat_ij towards 0 "
                 "(0: off)", "1/s", 0.0, "nonnegative", off=0.0),
    LawParameter("deadzone", "scalar", "no adaptation while |r_i| <= deadzone (0: off)",
                 "rad/s | m/s", 0.0, "nonnegative", off=0.0),
    LawParameter("adapt_limit", "joint",
                 "theta_hat learns from r_i saturated at adapt_limit (a transient's large r "
                 "drives the parameter estimates no faster than an error of that size)",
                 "rad/s | m/s", _INF, "positive", "limit_adaptation", _INF),
    LawParameter("theta_min", "param", "lower bound of every theta_hat_ij", "mixed", -_INF,
                 "", "project_theta", -_INF),
    LawParameter("theta_max", "param", "upper bound of every theta_hat_ij", "mixed", _INF,
                 "", "project_theta", _INF),
    LawParameter("p_min", "coef", "lower bound of p_hat_ijk", "N m | N", -_INF,
                 "", "project_p", -_INF),
    LawParameter("p_max", "coef", "upper bound of p_hat_ijk", "N m | N", _INF,
                 "", "project_p", _INF),
    LawParameter("u_max", "actuator", "torque saturation |u_ij| <= u_max, with anti-windup",
                 "N m | N", _INF, "positive", "saturate", _INF),
    LawParameter("step_limit", "scalar",
                 "cap of the step ratio dt (Y_i Gamma_ij Y_i^T + gamma_ij |f|^2) / K_ij", "1",
                 _INF,
                 "positive", "limit_step", _INF),
    LawParameter("vd_delay", "scalar",
                 "weight of the last step's velocity error in vd (0: off, 1: delayed)", "1",
                 0.0, "nonnegative", off=0.0),
    LawParameter("dt", "scalar", "control period (forward-Euler step)", "s", 1e-3, "positive"),
    LawParameter("omega", "frequency",
                 "frequencies of the failure basis sin(omega_j t), cos(omega_j t), j < n_freq",
                 "rad/s", 1.0, "positive"),
)

#: Measured and reference signals, each ``(n,)``: ``(name, meaning, units)``.
SIGNALS = (("q", "joint positions", "rad | m"),
           ("qd", "joint velocities", "rad/s | m/s"),
           ("q_ref", "reference positions", "rad | m"),
           ("qd_ref", "reference velocities", "rad/s | m/s"),
           ("qdd_ref", "reference accelerations", "rad/s^2 | m/s^2"))
#: Estimates: ``(name, size, meaning)``.
STATE = (("theta_hat", "estimate", "parameter estimates, one row of NP per actuator"),
         ("p_hat", "coef", "failure-compensation estimates, one row of NB per actuator: the "
                           "coefficient of each basis function"),
         ("theta_init", "estimate", "initial estimates theta_hat_ij(0), the leak's target"),
         ("ed_last", "joint", "velocity error qd - qd_ref of the last step (rad/s | m/s)"),
         ("t", "scalar", "the controller's clock (s), advanced by dt each step"))
#: Results of one evaluation: ``(name, size, meaning)``.
OUTPUTS = (("u", "actuator", "actuator commands at the current estimates (N m | N)"),
           ("theta_next", "estimate", "theta_hat after one forward-Euler step, projected"),
           ("p_next", "coef", "p_hat after one forward-Euler step, projected"),
           ("dtheta", "estimate", "continuous-time rate of theta_hat (rhs)"),
           ("dp", "coef", "continuous-time rate of p_hat (rhs)"),
           ("r", "joint", "filtered tracking error r (rad/s | m/s)"),
           ("ed", "joint", "velocity error qd - qd_ref (rad/s | m/s), kept as ed_last"),
           ("t_next", "scalar", "the clock after the step (s)"))
#: Intermediate quantities of the kernels: ``(name, size)``; ``y`` is row ``joint_of[a]`` of
#: the regressor (size "row": ``np`` entries that depend on the actuator through its joint).
#: ``f`` is the basis at the clock, arranged by the caller from ``f_sin``, ``f_cos``
#: (``1`` first when the constant is in the basis, then ``sin, cos`` per frequency).
INTERMEDIATE = (("v", "joint"), ("vd", "joint"), ("rho_sat", "joint"), ("rho_p", "joint"),
                ("y", "row"),
                ("f_sin", "frequency"), ("f_cos", "frequency"), ("f", "basis"),
                ("Y_theta", "actuator"), ("YGY", "actuator"), ("p_f", "actuator"),
                ("gff", "actuator"), ("h", "actuator"))


#: What one discrete step keeps: ``{output: where it goes}`` (a state, or the ``r`` and ``u``
#: the caller reads); the estimates are replaced by their projected Euler step.
STEP = {"u": "u", "theta_next": "theta_hat", "p_next": "p_hat", "r": "r", "ed": "ed_last",
        "t_next": "t"}
#: What the continuous-time right-hand side returns (the state is not changed).
RHS = ("u", "dtheta", "dp")


def _joint_kernel(s: dict) -> Kernel:
    """The errors of one joint (4.3), (5.3), (5.5), (6.2)."""
    ed, es, cap = s["ed"], sym("e_sat"), s["e_limit"]
    e, w = s["q"] - s["q_ref"], sym("e_slope")
    # velocity-limited error (docs/algorithms.md (5.5)): e itself while |e| <= e_limit / 2,
    # beyond that sign(e) e_limit - e_limit^2 / (4 e), which approaches e_limit with a
    # continuous slope w, so that r -> 0 asks for |de/dt| < lambda e_limit and vd (the
    # derivative of v) has no jump; e_limit = inf keeps the first branch: the law as written
    core = sp.LessThan(sp.Abs(e), cap / 2, evaluate=False)
    return Kernel("joint", (
        ("ed", s["qd"] - s["qd_ref"]),
        ("e_sat", sp.Piecewise((e, core), (sp.sign(e) * cap - cap * cap / (4 * e), True),
                               evaluate=False)),
        ("e_slope", sp.Piecewise((sp.Integer(1), core), (cap * cap / (4 * e * e), True),
                                 evaluate=False)),
        ("r", ed + s["lam"] * es),
        ("v", s["qd_ref"] - s["lam"] * es),
        # delayed velocity error in vd (docs/controller_defaults.md): vd_delay = 1 uses the
        # last step's e_dot, whose noise is independent of this step's r; 0 is the law as
        # written (the term vanishes); d e_sat/dt = w e_dot
        ("vd", s["qdd_ref"] - s["lam"] * w * (ed + s["vd_delay"] * (s["ed_last"] - ed))),
        # dead-zone: no adaptation while |r_i| <= deadzone; deadzone = 0 leaves r unchanged
        # (at r_i = 0 both branches are 0), so 0 is exactly "off"
        ("rho", sp.Piecewise((sp.Integer(0), sp.LessThan(sp.Abs(s["r"]), s["deadzone"],
                                                         evaluate=False)),
                             (s["r"], True), evaluate=False)),
        # adaptation limit (docs/algorithms.md (5.6)): theta_hat learns from rho saturated at
        # adapt_limit, p_hat from rho saturated at lam e_limit (the largest error rate the
        # velocity-limited error asks for); either at inf is the law as written
        *clip("rho_sat", sym("rho"), -s["adapt_limit"], s["adapt_limit"]),
        *clip("rho_p", sym("rho"), -s["lam"] * cap, s["lam"] * cap),
    ))


def _kernels() -> tuple:
    s = {name: sym(name) for name in
         [n for n, _, _ in SIGNALS] + [n for n, _, _ in STATE] + [p.name for p in PARAMETERS]
         + [n for n, _, _ in OUTPUTS] + [n for n, _ in INTERMEDIATE]}
    joint = _joint_kernel(s)
    dot = Kernel("actuator_sum", (("Y_theta", s["y"] * s["theta_hat"]),
                                   ("YGY", sp.Mul(s["Gamma"], s["y"], s["y"],
                                                  evaluate=False))))
    # the failure term p_hat_ij^T f(t) and gamma_ij |f(t)|^2 (the step ratio's share of
    # p_hat); with the constant basis alone (f = 1) both are exactly p_hat_ij and gamma_ij
    fsum = Kernel("basis_sum", (("p_f", s["p_hat"] * s["f"]),
                                ("gff", sp.Mul(s["gamma"], s["f"], s["f"], evaluate=False))))
    ratio, u_raw = sym("ratio"), sym("u_raw")
    # anti-windup: no integration while the unsaturated command is beyond its limit and r_i
    # has the sign that pushes it further out (u_max = inf when saturation is off)
    high = sp.And(sp.GreaterThan(u_raw, s["u_max"], evaluate=False),
                  sp.StrictLessThan(s["r"], 0, evaluate=False), evaluate=False)
    low = sp.And(sp.LessThan(u_raw, -s["u_max"], evaluate=False),
                 sp.StrictGreaterThan(s["r"], 0, evaluate=False), evaluate=False)
    actuator = Kernel("actuator", (
        *clip("u", s["Y_theta"] + s["p_f"] - s["K"] * s["r"], -s["u_max"], s["u_max"]),
        # step-ratio limit of the sampled update (docs/controller_defaults.md): the Euler step
        # is dt * min(1, step_limit / ratio); step_limit = inf leaves it dt
        ("ratio", s["dt"] * (s["YGY"] + s["gff"]) / s["K"]),
        ("h", sp.Piecewise((sp.Integer(0), high), (sp.Integer(0), low),
                           (s["dt"] * s["step_limit"] / ratio,
                            sp.StrictGreaterThan(ratio, s["step_limit"], evaluate=False)),
                           (s["dt"], True), evaluate=False)),
    ))
    basis = Kernel("basis", (
        # p_hat_ijk' = -gamma_ij (f_k(t) rho_i + sigma p_hat_ijk) - leak p_hat_ijk: the
        # general failure model (docs/algorithms.md 4.7); the leak pulls every coefficient
        # towards 0 at the rate leak (1/s, not scaled by gamma); leak = 0 is the law as written
        ("dp", -s["gamma"] * (s["f"] * s["rho_p"] + s["sigma"] * s["p_hat"])
         - s["leak"] * s["p_hat"]),
        *clip("p_next", s["p_hat"] + s["h"] * s["dp"], s["p_min"], s["p_max"]),
    ))
    estimate = Kernel("estimate", (
        # leak of theta_hat_ij towards its initial share theta_init_ij (1/s, not scaled by Gamma)
        ("dtheta", -s["Gamma"] * (s["y"] * s["rho_sat"] + s["sigma"] * s["theta_hat"])
         - s["leak"] * (s["theta_hat"] - s["theta_init"])),
        *clip("theta_next", s["theta_hat"] + s["h"] * s["dtheta"], s["theta_min"],
               s["theta_max"]),
    ))
    # the known signals of the failure basis at the controller's clock, and the clock's step
    freq = Kernel("frequency", (("f_sin", sp.sin(s["omega"] * s["t"])),
                                ("f_cos", sp.cos(s["omega"] * s["t"]))))
    clock = Kernel("clock", (("t_next", s["t"] + s["dt"]),))
    return freq, joint, dot, fsum, actuator, basis, estimate, clock


#: The law, kernel by kernel, in evaluation order.
KERNELS = _kernels()


def concurrent_law(actuators, p: int, pb: int) -> ControllerLaw:
    """The concurrent-actuation controller of a model.

    Parameters
    ----------
    actuators : sequence of int
        ``(m_1, ..., m_n)``, each >= 1.
    p, pb : int
        Columns of the model's ``regressor`` and ``base_regressor``.
    """
    from derive.description import actuator_table

    acts = tuple(int(m) for m in actuators)
    joint_of, m_of = actuator_table(acts)
    return ControllerLaw(
        name="concurrent", parameters=PARAMETERS, kernels=KERNELS,
        signals=SIGNALS, state=STATE, outputs=OUTPUTS, intermediate=INTERMEDIATE,
        regressors=(("regressor", int(p)), ("base_regressor", int(pb))),
        step=dict(STEP), rhs=RHS,
        sizes={"n": len(acts), "n_act": len(joint_of), "p": int(p), "pb": int(pb),
               "n_max": max(int(p), int(pb)), "n_basis": MAX_BASIS,
               "n_freq": MAX_FREQUENCIES},
        actuators=acts, joint_of=joint_of, m_of=m_of)
