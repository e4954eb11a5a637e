"""The cooperative failure-pattern law, defined once (docs/cooperative.md, "The controller").

This module is the only definition of the generated cooperative controller's formulas: the
task-space errors, the command summed over the pattern blocks, the update laws of every
block, their options and the forward-Euler step. Code generation
(``codegen/controllers/cooperative.py``) prints the kernels below as the loop bodies of the C
controller and as numpy code for the package's fallback. The independent numpy oracle is
:class:`reference.cooperative_controller.NumpyCooperativeController`.

Index letters
-------------
``j`` actuator (``nm``, arm-major), ``i`` actuator as a column index (``nm``, of ``ρ̂_jk`` and
of ``E``'s rows), ``k`` pattern (``N``, the no-failure one first), ``c`` task coordinate
(``n_c``), ``p`` parameter (the ``p_b`` base parameters, docs/cooperative.md "Base
parameters"). Every symbol has the letters it is indexed by
(:data:`LETTERS`): ``theta_hat`` is ``jkp``, ``Y`` (the task-space base regressor) ``cp``, ``E_j``
and ``E_i`` are ``E`` read at row ``j`` or ``i``, ``P`` the projections ``P_k[j, c]`` is
``kjc``.

The law in the kernels' form
----------------------------
With ``PY_jkp = Σ_c P_k[j,c] Y_cp`` and ``PE_jki = Σ_c P_k[j,c] E_ic`` the command of the
oracle, ``u_j = Σ_k P_k[j,:] (Y θ̂_jk − Eᵀ ρ̂_jk − K̂_jk ∘ r)``, is
``Σ_k (Σ_p PY_jkp θ̂_jkp − Σ_i PE_jki ρ̂_jki − Σ_c P_k[j,c] K̂_jkc r_c)``, and the
rates
``−Γ Y_xᵀ P_k[j,:]ᵀ s_j``, ``Γρ E P_k[j,:]ᵀ s_j``, ``γ P_k[j,c] r_c s_j`` are
``−Γ s_j PY_jkp``, ``Γρ s_j PE_jki``, ``γ s_j P_k[j,c] r_c``: every estimate entry costs
``n_c`` multiply-adds and one update, and the ``nm × N p`` stacked matrix is never formed.
The velocity-limited error ``sat(e)`` (``e`` clipped at ``±e_limit``, off at ``inf``) replaces
``e`` in ``r = ė + λ sat(e)``, ``v_x = xcd_ref − λ sat(e)`` and, through its rate (``ė`` inside
the cap, 0 outside), in ``v̇_x``. The regressor's
``v̇_x = xcdd_ref − λ (ė + vd_delay (ė_last − ė))`` takes, with ``vd_delay = 1``
(the default), the velocity error ``ė_last`` of the last step, kept in the state (``ed_last``,
zero after initialisation); ``vd_delay = 0`` is the law as written (docs/cooperative.md,
"Bounded estimates under noise"). The leakages: ``θ̂_jk`` leaks at the rate ``theta_leak``
(1/s, not scaled by ``Γ``) towards ``theta_ref`` (the initial estimate) in the no-failure block
and towards zero in the others, ``K̂_jk`` at the rate ``w_k K_leak`` (1/s, the pattern weight
times ``K_leak``) towards ``K̂_jk(0)`` (``K`` in the no-failure block, zero elsewhere) and
``ρ̂_jk`` at ``σ Γρ`` towards zero; each is off at zero. Anti-windup: while the last step's
unsaturated command ``u_last_j`` is at or beyond its saturation ``±u_max_j`` and ``s_j`` has the
sign that would push it further out, actuator ``j``'s gradient terms are held (``sa_j = 0``,
:func:`_windup`); ``u_last`` is kept in the state (zero after initialisation).

Kernels
-------
:data:`KERNELS` is an ordered tuple of :class:`Kernel`. A kernel computes its outputs for every
index of its domain; an output with ``over`` letters is the sum of its formula over those
letters (an inner loop); an output listed in ``accumulate`` is added into the named array
(whose letters are a subset of the domain: the sum over the missing letters). Between the
``actuator`` kernel and the block kernels the glue evaluates the model (``E``, ``Y``), the
largest ``|r_c|`` (``rmax``), and the projections ``P_k`` with the online guard
(:mod:`runtime.patterns`, docs/cooperative.md "Online guard"; numeric linear algebra, not a
formula of the law). The block kernels (domains ``jkp``, ``jki``, ``jkc``) run for one pattern
``k`` and one actuator ``j`` at a time in C.

The pattern list is fixed when the controller is initialised (it depends on the reference,
``max_failures`` and ``cond_max`` given then); ``P_k`` is recomputed in every evaluation from
``E`` at the measured state.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import sympy as sp

from derive.contract import ControllerLaw
from derive.law import LawParameter, clip, sym

__all__ = ["Kernel", "PARAMETERS", "SIGNALS", "STATE", "OUTPUTS", "LETTERS", "KERNELS",
           "STEP", "RHS", "LEAKAGES", "cooperative_law"]

_INF = float("inf")


@dataclass(frozen=True)
class Kernel:
    """Scalar formulas evaluated for every index of a domain (see the module docstring).

    Attributes
    ----------
    domain : str
        Index letters of the loop (``"c"``, ``"j"``, ``"jkp"``, ...).
    outputs : tuple of (str, sympy.Expr, str)
        ``(name, formula, over)`` in evaluation order; ``over`` is ``""`` or the letters the
        formula is summed over.
    accumulate : dict
        ``{output: array}``: the output is added into the array (zero before the first
        kernel that adds to it).
    name : str
        What the kernel computes (``"task"``, ``"actuator"``, ``"theta"``, ``"rho"``,
        ``"gain"``, ``"command"``); code generation and the generated glue find kernels by it.
    """

    domain: str
    outputs: tuple
    accumulate: dict = field(default_factory=dict)
    name: str = ""


#: Gains and options, in the order of the C struct. Sizes: ``task`` (n_c), ``actuator``
#: (nm), ``act_param`` (nm × p), ``act_act`` (nm × nm), ``act_task`` (nm × n_c), ``param``
#: (p), ``scalar``. An option is off at its ``off`` value (infinite bounds, zero leakage);
#: the bounds and the saturation also have a C switch (``int``, 0: off, the fields ignored),
#: on which the generated loops are specialised, as are ``sigma`` and ``deadzone`` on 0.
PARAMETERS = (
    LawParameter("lam", "task", "lambda of r = de/dt + lambda sat(e)", "1/s", 1.0, "positive"),
    LawParameter("e_limit", "task",
                 "velocity-limited error: e saturated at e_limit in r, v and vd (lambda "
                 "e_limit caps the task-space error rate asked for)", "m | rad", _INF,
                 "positive", "limit_error", _INF),
    LawParameter("K", "task", "K_D, initial feedback gain of the no-failure block",
                 "N s/m | N m s/rad", 1.0, "positive"),
    LawParameter("Gamma", "act_param", "diagonal Gamma_j of the theta_hat laws", "mixed", 1.0,
                 "positive"),
    LawParameter("Gamma_rho", "act_act", "diagonal Gamma_rho_j of the rho_hat laws", "mixed",
                 1.0, "positive"),
    LawParameter("gamma", "act_task", "gamma_jl of the K_hat laws", "mixed", 1.0, "positive"),
    LawParameter("sigma", "scalar", "sigma-modification leakage of rho_hat (0: off)",
                 "1", 0.0, "nonnegative", off=0.0),
    LawParameter("theta_leak", "scalar",
                 "leak rate of theta_hat towards theta_ref (no-failure block) or 0 (0: off)",
                 "1/s", 0.0, "nonnegative", off=0.0),
    LawParameter("theta_ref", "param", "leakage target of the no-failure block's theta_hat "
                 "(usually theta0 of init; the Python class sets it so)", "mixed", 0.0, ""),
    LawParameter("K_leak", "scalar",
                 "leak rate of K_hat towards K (no-failure block) or 0 (0: off)", "1/s", 0.0,
                 "nonnegative", off=0.0),
    LawParameter("deadzone", "scalar", "no adaptation while max |r_l| < deadzone (0: off)",
                 "m/s | rad/s", 0.0, "nonnegative", off=0.0),
    LawParameter("theta_min", "param", "lower bound of every theta_hat_jk", "mixed", -_INF,
                 "", "project_theta", -_INF),
    LawParameter("theta_max", "param", "upper bound of every theta_hat_jk", "mixed", _INF,
                 "", "project_theta", _INF),
    LawParameter("p_min", "actuator", "lower bound of rho_hat_jk[i]", "N m | N", -_INF, "",
                 "project_p", -_INF),
    LawParameter("p_max", "actuator", "upper bound of rho_hat_jk[i]", "N m | N", _INF, "",
                 "project_p", _INF),
    LawParameter("K_max", "scalar", "box |K_hat_jkl| <= K_max K_l (inf: off)", "1", 4.0,
                 "positive", off=_INF),
    LawParameter("u_max", "actuator",
                 "command saturation |u_j| <= u_max_j, with anti-windup (inf: off)",
                 "N m | N", _INF, "positive", "saturate", _INF),
    LawParameter("cond_max", "scalar", "online guard: bound on cond(Ebar_k^T Ebar_k)", "1",
                 1e3, "positive"),
    LawParameter("vd_delay", "scalar",
                 "weight of the last step's velocity error in vd (0: off, 1: delayed)", "1",
                 1.0, "nonnegative", off=0.0),
    LawParameter("dt", "scalar", "control period (forward-Euler step)", "s", 1e-3, "positive"),
)

#: Measured and reference signals, each ``(n_c,)`` but ``q`` ``(nm,)``.
SIGNALS = (("xc", "task", "measured object pose", "m | rad"),
           ("xcd", "task", "its rate", "m/s | rad/s"),
           ("q", "actuator", "measured joint positions, arm-major", "rad"),
           ("xc_ref", "task", "reference pose", "m | rad"),
           ("xcd_ref", "task", "reference rate", "m/s | rad/s"),
           ("xcdd_ref", "task", "reference acceleration", "m/s^2 | rad/s^2"))
#: Estimates: ``(name, letters, meaning)``.
STATE = (("theta_hat", "jkp", "parameter estimates of actuator j in pattern block k"),
         ("rho_hat", "jki", "failure-torque estimates of actuator j in block k"),
         ("K_hat", "jkc", "feedback gains of actuator j in block k"),
         ("ed_last", "c", "velocity error xcd - xcd_ref of the last step (m/s | rad/s)"),
         ("u_last", "j", "unsaturated command of the last step (N m | N), for the "
                         "anti-windup"))
#: Results: ``(name, letters, meaning)``.
OUTPUTS = (("u", "j", "commands at the current estimates (N m)"),
           ("theta_next", "jkp", "theta_hat after one Euler step, projected"),
           ("rho_next", "jki", "rho_hat after one Euler step, projected"),
           ("K_next", "jkc", "K_hat after one Euler step, boxed"),
           ("dtheta", "jkp", "rate of theta_hat (rhs)"),
           ("drho", "jki", "rate of rho_hat (rhs)"),
           ("dK", "jkc", "rate of K_hat (rhs)"))

#: Index letters of every symbol a kernel reads or writes (outputs of the kernels included).
LETTERS = {
    "xc": "c", "xcd": "c", "xc_ref": "c", "xcd_ref": "c", "xcdd_ref": "c",
    "lam": "c", "e_limit": "c", "K": "c", "Gamma": "jp", "Gamma_rho": "ji", "gamma": "jc",
    "sigma": "", "theta_leak": "", "theta_ref": "p", "K_leak": "", "deadzone": "",
    "theta_min": "p", "theta_max": "p", "p_min": "i", "p_max": "i", "K_max": "", "u_max": "j", "vd_delay": "", "dt": "",
    "theta_hat": "jkp", "rho_hat": "jki", "K_hat": "jkc", "ed_last": "c", "u_last": "j",
    # glue: the model, the largest |r_c|, the projections, pattern weights, first-block flag
    "E_j": "jc", "E_i": "ic", "Y": "cp", "rmax": "", "P": "kjc", "w": "k", "first": "k",
    # kernel outputs
    "ed": "c", "e_sat": "c", "r": "c", "v": "c", "vd": "c", "s": "j", "sa": "j", "u_raw": "j",
    "u_unsat": "j", "u": "j",
    "PY": "jkp", "PE": "jki", "dtheta": "jkp", "drho": "jki", "dK": "jkc",
    "theta_next": "jkp", "rho_next": "jki", "K_next": "jkc",
    "u_th": "jkp", "u_rho": "jki", "u_K": "jkc",
}

#: Options whose terms move the estimates of a block whose row of ``P_k`` is zero (a failed
#: actuator's): with all of them at their ``off`` value and the estimates inside their boxes,
#: such a block does not change and the C step skips it.
LEAKAGES = ("sigma", "theta_leak", "K_leak")

#: What one discrete step keeps: ``{output: state or result}``.
STEP = {"u": "u", "theta_next": "theta_hat", "rho_next": "rho_hat", "K_next": "K_hat",
        "ed": "ed_last", "u_unsat": "u_last"}
#: What the continuous-time right-hand side returns (the state is not changed).
RHS = ("u", "dtheta", "drho", "dK")
#: Outputs the glue reads after the kernel that computes them (kept in arrays).
INTERMEDIATE = (("r", "c"), ("v", "c"), ("vd", "c"), ("sa", "j"), ("u_raw", "j"))


def _windup(s: dict) -> tuple:
    """The anti-windup branches of ``sa_j`` (docs/cooperative.md, "Torque and speed limits").

    Every gradient term of actuator ``j``'s blocks moves its command along ``−s_j``
    (``Σ_k (Γ w_k |PY_jk|² + Γρ w_k |PE_jk|² + γ w_k (P_k[j,:] ∘ r)²)`` times ``−s_j``), so
    while the unsaturated command of the last step ``u_last_j`` is at or beyond ``+u_max_j``
    and ``s_j < 0``, or at or beyond ``−u_max_j`` and ``s_j > 0``, the adaptation would push
    it further out: ``sa_j = 0`` then (the leakages and boxes still act). ``u_max = inf``
    (saturation off) never holds back. The last step's command is used because this step's
    is the sum over every block, known only after the blocks' updates.
    """
    high = sp.And(sp.GreaterThan(s["u_last"], s["u_max"], evaluate=False),
                  sp.StrictLessThan(s["s"], 0, evaluate=False), evaluate=False)
    low = sp.And(sp.LessThan(s["u_last"], -s["u_max"], evaluate=False),
                 sp.StrictGreaterThan(s["s"], 0, evaluate=False), evaluate=False)
    return (sp.Integer(0), high), (sp.Integer(0), low)


def _kernels() -> tuple:
    s = {name: sym(name) for name in LETTERS}
    ed, es, cap = s["ed"], s["e_sat"], s["e_limit"]
    inside = sp.StrictLessThan(sp.Abs(s["xc"] - s["xc_ref"]), cap)
    # velocity-limited error (docs/cooperative.md, "Torque and speed limits"): e saturated at
    # e_limit, so that r -> 0 asks for |de/dt| <= lambda e_limit and the joints for at most
    # |E| lambda e_limit more than the reference; e_limit = inf is the law as written.
    # delayed velocity error in vd (docs/cooperative.md, "Bounded estimates under noise"):
    # vd_delay = 1 uses the last step's e_dot, whose noise is independent of this step's r;
    # 0 is the law as written (the term vanishes); d sat(e)/dt is e_dot inside the cap, 0
    # outside
    task = Kernel("c", (("ed", s["xcd"] - s["xcd_ref"], ""),
                        *((n, x, "") for n, x in clip("e_sat", s["xc"] - s["xc_ref"], -cap,
                                                      cap)),
                        ("r", ed + s["lam"] * es, ""),
                        ("v", s["xcd_ref"] - s["lam"] * es, ""),
                        ("vd", s["xcdd_ref"] - s["lam"] * sp.Piecewise(
                            (ed + s["vd_delay"] * (s["ed_last"] - ed), inside),
                            (sp.Integer(0), True), evaluate=False), "")),
                  name="task")
    # s_j = E_(j) r, then the dead-zone: no adaptation while max |r_c| < deadzone (the
    # leakage still acts); deadzone = 0 never holds back (rmax < 0 is false)
    actuator = Kernel("j", (("s", s["E_j"] * s["r"], "c"),
                            ("sa", sp.Piecewise((sp.Integer(0), sp.StrictLessThan(
                                s["rmax"], s["deadzone"], evaluate=False)),
                                *_windup(s), (s["s"], True), evaluate=False), "")),
                      name="actuator")
    w = s["w"]
    theta = Kernel("jkp", (
        ("PY", s["P"] * s["Y"], "c"),
        ("u_th", s["PY"] * s["theta_hat"], ""),
        ("dtheta", -s["Gamma"] * w * s["sa"] * s["PY"]
         - s["theta_leak"] * (s["theta_hat"] - s["first"] * s["theta_ref"]), ""),
        *((n, x, "") for n, x in clip("theta_next", s["theta_hat"] + s["dt"] * s["dtheta"],
                                       s["theta_min"], s["theta_max"]))),
        {"u_th": "u_raw"}, name="theta")
    rho = Kernel("jki", (
        ("PE", s["P"] * s["E_i"], "c"),
        ("u_rho", -s["PE"] * s["rho_hat"], ""),
        ("drho", s["Gamma_rho"] * w * (s["sa"] * s["PE"] - s["sigma"] * s["rho_hat"]), ""),
        *((n, x, "") for n, x in clip("rho_next", s["rho_hat"] + s["dt"] * s["drho"],
                                       s["p_min"], s["p_max"]))),
        {"u_rho": "u_raw"}, name="rho")
    # K_hat(0) is K in the no-failure block (first = 1) and zero elsewhere
    gain = Kernel("jkc", (
        ("u_K", -s["P"] * s["K_hat"] * s["r"], ""),
        ("dK", w * (s["gamma"] * s["sa"] * s["P"] * s["r"]
                    - s["K_leak"] * (s["K_hat"] - s["first"] * s["K"])), ""),
        *((n, x, "") for n, x in clip("K_next", s["K_hat"] + s["dt"] * s["dK"],
                                       -s["K_max"] * s["K"], s["K_max"] * s["K"]))),
        {"u_K": "u_raw"}, name="gain")
    command = Kernel("j", (("u_unsat", s["u_raw"], ""),
                           *((n, x, "") for n, x in clip("u", s["u_raw"], -s["u_max"],
                                                         s["u_max"]))), name="command")
    return task, actuator, theta, rho, gain, command


#: The law, kernel by kernel, in evaluation order: ``task`` over ``c`` (errors), ``actuator``
#: over ``j`` (``s``, dead-zone), the block kernels ``theta`` (``jkp``), ``rho`` (``jki``),
#: ``gain`` (``jkc``), then ``command`` over ``j`` (saturated command).
KERNELS = _kernels()


def cooperative_law(nm: int, n_c: int, p: int, base_columns) -> ControllerLaw:
    """The cooperative controller of a system of ``nm`` actuators (one per joint), ``n_c``
    task coordinates and ``p`` standard parameters, run on the task-space base parameters.

    ``base_columns`` are the independent columns of ``Y_x`` (``SystemModel.base.independent``):
    the law's ``p`` letter runs over them, ``Y`` is the base regressor ``Y_b`` (the generated
    ``task_base_regressor``) and ``θ̂_jk`` estimates ``θ_b = K θ`` (docs/cooperative.md, "Base
    parameters"). ``sizes``: ``nm``, ``n_c``, ``p`` (= ``len(base_columns)``), ``p_std``
    (= ``p``), ``base_columns``.
    """
    nm, n_c, p = int(nm), int(n_c), int(p)
    cols = tuple(int(c) for c in base_columns)
    if not cols or len(set(cols)) != len(cols) or not all(0 <= c < p for c in cols):
        raise ValueError(f"base_columns {cols} must be distinct indices below {p}")
    pb = len(cols)
    return ControllerLaw(
        name="cooperative", parameters=PARAMETERS, kernels=KERNELS,
        signals=SIGNALS, state=STATE, outputs=OUTPUTS, intermediate=INTERMEDIATE,
        regressors=(("E", n_c), ("task_base_regressor", pb)),
        step=dict(STEP), rhs=RHS,
        sizes={"nm": nm, "n_c": n_c, "p": pb, "p_std": p, "base_columns": cols},
        actuators=(1,) * nm, joint_of=tuple(range(nm)), m_of=(1,) * nm)
