"""Python side of the generated cooperative failure-pattern controller.

Part of ``runtime/``, which every generated system package carries as its subpackage
``_runtime``; it depends on numpy, the package's model functions (``E``,
``task_base_regressor``, ``task_regressor``, ``task_inertia``, ``ik``), the keyword resolution
(:mod:`.cooperative_options`: pattern selection by :mod:`.patterns`, default gains by
:mod:`.cooperative_gains`, the rules the numpy oracle of failsafe-dyn's ``reference/`` uses
too) and the ctypes binding (:mod:`.binding`). The class chooses the patterns and gains when
it is built, then runs ``<system>_cooperative_step`` / ``_rhs`` of the C library; without a C
compiler it evaluates the law's kernels printed as numpy code (``config["kernels"]``, each
with the name the law gives it, from the definition the C loops were printed from, derive/system/
law.py of failsafe-dyn), with the model and the projections evaluated after the
kernels :data:`_AFTER` names. No formula of the law is written here; see docs/cooperative.md
of failsafe-dyn.
"""

from __future__ import annotations

import ctypes

import numpy as np

from . import patterns as pat
from .binding import CompiledController, StepFunctions, bound_class, gains_struct
from .cooperative_options import resolve_options
from .identified import is_per_arm, system_start

__all__ = ["CooperativeController", "make_controller_class"]

_SIGNALS = ("xc", "xcd", "q", "xc_ref", "xcd_ref", "xcdd_ref")
#: What the numpy fallback evaluates after the kernel of each name (derive/cooperative_law.py
#: of failsafe-dyn names them): the model after the task errors, the projections after the
#: actuator kernel (its ``s_j = E_(j) r`` needs ``E``; the blocks need ``P``).
_AFTER = {"task": "_model", "actuator": "_projections"}


def _al(x, have: str, want: str):
    """``x`` with axes ``have`` arranged for broadcasting over the axes ``want``."""
    x = np.asarray(x)
    present = [a for a in want if a in have]
    x = np.transpose(x, [have.index(a) for a in present])
    it = iter(x.shape)
    return x.reshape([next(it) if a in have else 1 for a in want])


class CooperativeController(CompiledController):
    """Adaptive failure compensation for the arms of a cooperating system (docs/cooperative.md).

    Parameters
    ----------
    lam, K : float or (n_c,) array_like, optional
        ``λ`` (1/s) and ``K_D``, the initial feedback gain of the no-failure block.
    Gamma : float, (p,), (nm,) or (nm, p) array_like, optional
        Diagonal ``Γ_j`` of the ``θ̂`` laws (times the pattern weight in block ``k``).
    Gamma_rho : float, (nm,) or (nm, nm) array_like, optional
        Diagonal ``Γρ_j`` of the ``ρ̂`` laws.
    gamma : float, (n_c,), (nm,) or (nm, n_c) array_like, optional
        ``γ_jl`` of the ``K̂`` laws. Every gain left out comes from the package's default-gain
        rule along the reference (with the pattern weights it computes).
    theta0 : (p_std,) or (p,) array_like, mapping or list, optional
        Initial estimate of the no-failure blocks: the standard parameters (mapped to the base
        ones by ``BASE_MAP``) or the base parameters themselves; default ``THETA``. Or
        identifications per arm (``identified.json`` paths of ``python -m identify fit``, or
        their records): a mapping ``{"arm1": path, ...}`` (keys also 1, 2, ...) or a list with
        one entry per arm (``None``: that arm's description); each arm's standard parameters
        are taken by name (``arm<k>_`` + the identified ones), the object's and the other
        arms' stay the description's (runtime/identified.py, ``system_start``). The boxes
        (``"auto"``) are then the rule's about this start.
    dt : float
        Control period (s).
    max_failures : int, optional
        Bound of the pattern enumeration; default ``nm - n_c``.
    patterns : sequence of tuple, optional
        Explicit pattern list (must contain ``()``).
    pattern_weights : (N,) array_like, optional
    reference : (S, n_c) array_like or callable, optional
        Samples of ``x_c`` or ``ref(t)``; patterns above ``cond_max`` along it are excluded
        (``excluded_patterns``); default the nominal pose.
    reference_duration : float
        Time span sampled from a callable reference (s).
    xc0, q0 : array_like, optional
        Nominal pose and the inverse-kinematics start along the reference.
    cond_max : float
        Exclusion bound along the reference and online guard.
    theta_bounds, p_bounds : (lo, hi), "auto" or None
        Boxes of ``θ̂`` (scalars or ``(p,)``, base parameters) and ``ρ̂`` (scalars or
        ``(nm,)``); ``"auto"`` (default): the boxes of the rule's ``default_robustness`` (as the
        oracle; the standard box mapped to the base parameters by the rule's ``base_box``);
        ``None``: off.
    K_max : float or None
        Box ``|K̂_jkl| <= K_max K_l``; ``None`` turns it off.
    sigma : float or "auto"
        σ-modification of ``ρ̂``; ``"auto"`` (default): the rule's size; 0: off.
    theta_leak : float or "auto"
        Leak rate of ``θ̂`` (1/s) towards ``theta0`` in the no-failure block and towards zero
        in the others; ``"auto"`` (default): the rule's size; 0: off.
    K_leak : float or "auto"
        Leak rate of ``K̂`` (1/s, times the pattern weight) towards ``K`` in the no-failure
        block and towards zero in the others; ``"auto"`` (default): the rule's size; 0: off.
    deadzone : float
    u_max : float, (nm,) array_like, "auto" or None
        Command saturation (N m | N), with anti-windup; ``"auto"`` (default): the arms'
        effort limits of the description (``EFFORT_LIMITS``, ``ACTUATOR_EFFORT``), five torque
        scales where it gives none (the rule's ``default_u_max``, as the oracle); ``None``: off.
    vd_delay : float
        Weight of the last step's velocity error in the regressor's ``v̇_x`` (1, the default:
        the last step's ``ė``, whose noise is independent of the current ``r``; 0: off).
    e_limit : float, (n_c,) array_like, "auto" or None
        Velocity-limited error (m | rad): ``e`` clipped at ``±e_limit`` in ``r``, ``v_x``,
        ``v̇_x``; ``"auto"`` (default): from the arms' velocity limits (``VELOCITY_LIMITS``)
        and the concurrent rule's 2 rad/s where none is stated (the rule's
        ``default_e_limit``, as the oracle); ``None``: off.

    Notes
    -----
    The estimates are of the task-space base parameters, ``θ_b = BASE_MAP θ`` (``p`` of them,
    ``p_std`` standard ones; docs/cooperative.md "Base parameters" of failsafe-dyn): the law
    run with the base regressor ``Y_b`` (``task_base_regressor``, ``Y_b θ_b = Y_x θ``), so
    ``theta_hat`` is ``(nm, N, p)`` and ``Gamma`` ``(nm, p)`` in base coordinates.
    The pattern list is fixed here and handed to the C controller at init; the projections
    ``P_k`` are recomputed in every step from ``E`` at the measured state.
    """

    _cfg: dict = {}
    _library = None
    _theta_nominal = None
    #: The generated package (its model functions), set by :func:`make_controller_class`.
    _pkg = None
    #: ``(p, p_std)`` ``K`` of ``θ_b = K θ`` (the package's ``BASE_MAP``).
    base_map = None

    def __init__(self, lam=None, K=None, Gamma=None, Gamma_rho=None, gamma=None, theta0=None,
                 dt: float = 1e-3, max_failures=None, patterns=None, pattern_weights=None,
                 reference=None, reference_duration: float = 10.0, xc0=None, q0=None,
                 cond_max: float = 1e3, theta_bounds="auto", p_bounds="auto", K_max=4.0,
                 sigma="auto", deadzone: float = 0.0, u_max="auto", vd_delay: float = 1.0,
                 theta_leak="auto", K_leak="auto", e_limit="auto"):
        pkg = self._pkg
        cfg = self._cfg
        self.nm, self.n_c, self.p = nm, n_c, p = cfg["nm"], cfg["n_c"], cfg["p"]
        self.p_std = cfg["p_std"]
        self.base_columns = list(cfg["base_columns"])
        self.theta0, theta_std = self._initial_estimate(theta0)
        if xc0 is None and reference is None:
            xc0 = pkg.OBJECT_POSE
        o = resolve_options(
            pkg, theta_std, self.base_map, self.base_columns, p, dt=dt, cond_max=cond_max,
            max_failures=max_failures, patterns=patterns, pattern_weights=pattern_weights,
            reference=reference, reference_duration=reference_duration, xc0=xc0, q0=q0,
            lam=lam, K=K, Gamma=Gamma, Gamma_rho=Gamma_rho, gamma=gamma,
            theta_bounds=theta_bounds, p_bounds=p_bounds, sigma=sigma, theta_leak=theta_leak,
            K_leak=K_leak, K_max=K_max, deadzone=deadzone, u_max=u_max, vd_delay=vd_delay,
            e_limit=e_limit)
        for name in ("dt", "cond_max", "max_failures", "patterns", "excluded_patterns", "masks",
                     "N", "default_gains", "pattern_weights", "default_robustness"):
            setattr(self, name, o[name])
        inf = np.inf
        lo_t, hi_t = (np.full(p, -inf), np.full(p, inf)) if o["theta_bounds"] is None \
            else o["theta_bounds"]
        lo_p, hi_p = (np.full(nm, -inf), np.full(nm, inf)) if o["p_bounds"] is None \
            else o["p_bounds"]
        values = {name: o[name] for name in ("lam", "K", "Gamma", "Gamma_rho", "gamma",
                                             "sigma", "theta_leak")}
        values.update({
            "theta_ref": self.theta0.copy(), "K_leak": o["K_leak"], "deadzone": o["deadzone"],
            "theta_min": lo_t, "theta_max": hi_t, "p_min": lo_p, "p_max": hi_p,
            "K_max": inf if o["K_max"] is None else o["K_max"],
            "u_max": np.full(nm, inf) if o["u_max"] is None else o["u_max"],
            "e_limit": np.full(n_c, inf) if o["e_limit"] is None else o["e_limit"],
            "cond_max": self.cond_max, "vd_delay": o["vd_delay"], "dt": self.dt})
        self._values = values
        for name, v in values.items():
            setattr(self, name, v)
        self._bind_struct()
        self._c = None
        self.guarded = 0
        self.reset()

    def _initial_estimate(self, theta0):
        """``(θ_b0 (p,), a standard vector mapping to it (p_std,))`` from ``theta0``: a
        standard vector is mapped by ``base_map``; a base vector is taken as it is, with the
        standard vector that has it at the independent columns and zeros elsewhere
        (``base_map`` is the identity on those columns)."""
        p, p_std = self.p, self.p_std
        if isinstance(theta0, (str, bytes)) or hasattr(theta0, "__fspath__"):
            raise ValueError("theta0: a cooperating system takes one identification per arm "
                             "(a mapping {'arm1': path, ...} or a list of paths), not one file")
        if is_per_arm(theta0):
            theta0 = system_start(theta0, self._pkg.PARAM_NAMES, self._theta_nominal)
        th = np.asarray(self._theta_nominal if theta0 is None else theta0,
                        dtype=float).reshape(-1)
        if th.shape == (p_std,):
            return self.base_map @ th, th
        if th.shape == (p,):
            std = np.zeros(p_std)
            std[self.base_columns] = th
            return th.copy(), std
        raise ValueError(f"theta0 must have {p_std} (standard) or {p} (base) entries, got "
                         f"{th.size}")

    # -- state -----------------------------------------------------------------------------
    def _bind_struct(self):
        d, cfg = ctypes.c_double, self._cfg
        n = {"task": cfg["n_c"], "actuator": cfg["nm"], "act_param": cfg["nm"] * cfg["p"],
             "act_act": cfg["nm"] ** 2, "act_task": cfg["nm"] * cfg["n_c"], "param": cfg["p"]}
        Gains = gains_struct(cfg["parameters"], cfg["switches"], n)
        pd = ctypes.POINTER(d)

        class State(ctypes.Structure):
            _fields_ = [("g", Gains), ("n_patterns", ctypes.c_int), ("guarded", ctypes.c_int),
                        ("boxed", ctypes.c_int), ("theta_hat", pd), ("rho_hat", pd),
                        ("K_hat", pd), ("h", pd),
                        ("w", pd), ("ed_last", d * cfg["n_c"]), ("u_last", d * cfg["nm"])]

        self._State = State
        self._state = State()
        nm, N = self.nm, self.N
        self._store = np.zeros(N * (nm * (self.p + nm + self.n_c) + nm + 1))
        a = 0
        self._views = {}
        for name, shape in (("theta_hat", (nm, N, self.p)), ("rho_hat", (nm, N, nm)),
                            ("K_hat", (nm, N, self.n_c)), ("h", (N, nm)), ("w", (N,))):
            size = int(np.prod(shape))
            self._views[name] = self._store[a:a + size].reshape(shape)
            a += size
        self._views["ed_last"] = np.ctypeslib.as_array(self._state.ed_last)
        self._views["u_last"] = np.ctypeslib.as_array(self._state.u_last)

    def reset(self) -> None:
        """Estimates back to their initial values (``θ̂_j1 = θ_0``, ``K̂_j1 = K``, others 0)."""
        g = self._state.g
        for s_ in self._cfg["switches"]:   # on when one of its fields is not at its off value
            prms = [p_ for p_ in self._cfg["parameters"] if p_["switch"] == s_]
            setattr(g, s_, int(any(np.any(np.asarray(self._values[p_["name"]])
                                          != float(p_["off"])) for p_ in prms)))
        for name, v in self._values.items():
            if np.ndim(v) == 0:
                setattr(g, name, float(v))
            else:
                np.ctypeslib.as_array(getattr(g, name))[:] = np.asarray(v).reshape(-1)
        lib = self._library
        if lib is not None:
            lib.load()
        if lib is not None and lib.backend() == "c":
            init = getattr(lib._cdll, f"{lib.robot}_cooperative_init")
            init.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_int, ctypes.c_void_p,
                             ctypes.c_void_p, ctypes.c_void_p, ctypes.c_void_p, ctypes.c_long]
            init.restype = ctypes.c_int
            masks = np.ascontiguousarray(self.masks, dtype=float)
            w = np.ascontiguousarray(self.pattern_weights, dtype=float)
            status = init(ctypes.addressof(self._state), ctypes.addressof(self._state.g),
                          self.N, masks.ctypes.data, w.ctypes.data, self.theta0.ctypes.data,
                          self._store.ctypes.data, self._store.size)
            if status != 0:
                raise ValueError(f"{lib.robot}_cooperative_init rejected the gains")
            return
        v = self._views
        v["theta_hat"][:] = 0.0
        v["theta_hat"][:, 0, :] = self.theta0
        v["rho_hat"][:] = 0.0
        v["K_hat"][:] = 0.0
        v["K_hat"][:, 0, :] = self.K
        v["h"][:] = self.masks
        v["w"][:] = self.pattern_weights
        v["ed_last"][:] = 0.0
        v["u_last"][:] = 0.0

    @property
    def theta_hat(self) -> np.ndarray:
        """``(nm, N, p)`` copy (base parameters)."""
        return self._views["theta_hat"].copy()

    @property
    def rho_hat(self) -> np.ndarray:
        """``(nm, N, nm)`` copy."""
        return self._views["rho_hat"].copy()

    @property
    def K_hat(self) -> np.ndarray:
        """``(nm, N, n_c)`` copy."""
        return self._views["K_hat"].copy()

    @property
    def state_size(self) -> int:
        """Number of adapted values, ``nm N (p + nm + n_c)``."""
        return self.nm * self.N * (self.p + self.nm + self.n_c)

    def set_state(self, theta_hat, rho_hat, K_hat) -> None:
        """Overwrite the estimates (shapes as the properties)."""
        for name, x in (("theta_hat", theta_hat), ("rho_hat", rho_hat), ("K_hat", K_hat)):
            self._views[name][:] = np.asarray(x, dtype=float).reshape(self._views[name].shape)
        self._state.boxed = 0   # the C step may skip blocks only once it has boxed them

    # -- evaluation ------------------------------------------------------------------------
    def _bind(self):
        lib = self._library
        lib.load()
        self._in = np.zeros((6, max(self.nm, self.n_c)))
        if lib.backend() != "c":
            self._kernels = [(k["name"], [(o, compile(code, f"<{o}>", "eval"), axes)
                                          for o, code, axes in k["outputs"]])
                             for k in self._cfg["kernels"]]
            self._c = False
            return
        self._c = StepFunctions(lib, "cooperative", self._State, 8, 11)

    def _signals(self, args):
        sizes = (self.n_c, self.n_c, self.nm, self.n_c, self.n_c, self.n_c)
        out = []
        for name, x, n in zip(_SIGNALS, args, sizes):
            a = np.ascontiguousarray(x, dtype=float).reshape(-1)
            if a.shape != (n,):
                raise ValueError(f"{name} must have {n} entries, got {a.size}")
            out.append(a)
        return out

    def _call(self, which, sig, outputs):
        if not self._compiled():
            return False
        self._c.call(which, self._state, [a.ctypes.data for a in sig + list(outputs)])
        self.guarded = int(self._state.guarded) if which == 0 else self.guarded
        return True

    def _law_outputs(self, sig) -> dict:
        """The law's outputs at the current state by the numpy kernels (fallback)."""
        ns = {"numpy": np, "_al": _al, **dict(zip(_SIGNALS, sig)), **self._values}
        for name in ("theta_hat", "rho_hat", "K_hat", "ed_last", "u_last"):
            ns[name] = self._views[name].copy()
        ns["w"] = self.pattern_weights
        ns["first"] = (np.arange(self.N) == 0).astype(float)
        ns["u_raw"] = np.zeros(self.nm)
        for kernel, outputs in self._kernels:
            for name, code, axes in outputs:
                val = np.asarray(eval(code, ns), dtype=float)  # noqa: S307 - generated
                ns[name] = np.sum(val, axis=tuple(axes)) if axes else val
            after = _AFTER.get(kernel)
            if after is not None:
                getattr(self, after)(ns)
        ns["u"] = np.broadcast_to(ns["u"], (self.nm,)).copy()
        return ns

    def _model(self, ns: dict) -> None:
        """``E`` (as ``E_j``, ``E_i``), the base regressor ``Y`` and ``rmax`` into ``ns``."""
        pkg = self._pkg
        ns["E_j"] = ns["E_i"] = np.asarray(pkg.E(ns["xc"], ns["q"]), dtype=float)
        ns["Y"] = np.asarray(getattr(pkg, self._cfg["regressor"])(
            ns["xc"], ns["xcd"], ns["q"], ns["v"], ns["vd"]), dtype=float)
        ns["rmax"] = float(np.max(np.abs(ns["r"])))

    def _projections(self, ns: dict) -> None:
        """The projections ``P`` with the online guard (count in ``guarded``) into ``ns``."""
        P, _, guarded = pat.projections(ns["E_j"], self.masks, self.cond_max)
        ns["P"] = P
        ns["guarded"] = int(np.sum(guarded))

    def step(self, xc, xcd, q, xc_ref, xcd_ref, xcdd_ref) -> np.ndarray:
        """Commands ``(nm,)`` (N m, arm-major) at the current estimates, then one Euler step.

        ``xc, xcd``: measured object pose and rate ``(n_c,)``; ``q``: measured joints
        ``(nm,)``; ``xc_ref, xcd_ref, xcdd_ref``: the reference ``(n_c,)`` each.
        """
        sig = self._signals((xc, xcd, q, xc_ref, xcd_ref, xcdd_ref))
        u = np.empty(self.nm)
        if self._call(0, sig, [u]):
            return u
        ns = self._law_outputs(sig)
        for out, state in self._cfg["step"].items():
            if state != "u":
                self._views[state][:] = np.broadcast_to(ns[out], self._views[state].shape)
        self.guarded = ns["guarded"]
        return ns["u"]

    def rhs(self, xc, xcd, q, xc_ref, xcd_ref, xcdd_ref):
        """``(u, theta_hat_dot, rho_hat_dot, K_hat_dot)``; the estimates are not changed."""
        sig = self._signals((xc, xcd, q, xc_ref, xcd_ref, xcdd_ref))
        u = np.empty(self.nm)
        rates = [np.empty(self._views[n].shape) for n in ("theta_hat", "rho_hat", "K_hat")]
        if self._call(1, sig, [u] + rates):
            return (u, *rates)
        ns = self._law_outputs(sig)
        return (ns["u"], *[np.broadcast_to(ns[n], r.shape).copy()
                           for n, r in zip(("dtheta", "drho", "dK"), rates)])

    def command(self, xc, xcd, q, xc_ref, xcd_ref, xcdd_ref) -> np.ndarray:
        """Commands only ``(nm,)``; the state is not changed."""
        return self.rhs(xc, xcd, q, xc_ref, xcd_ref, xcdd_ref)[0]

    def pattern_index(self, failed) -> int:
        """Index in :attr:`patterns` of a set of failed actuators (``LookupError`` if absent)."""
        key = tuple(sorted(int(i) for i in failed))
        try:
            return self.patterns.index(key)
        except ValueError:
            raise LookupError(f"pattern {key} is not among the controller's patterns") from None


def make_controller_class(library, config: dict, theta_nominal, base_map, package):
    """A :class:`CooperativeController` subclass bound to one generated system package.

    Parameters
    ----------
    library : Library
        The package's library.
    config : dict
        The plain-data description rendered into the package's ``__init__.py``: sizes, base
        columns, regressor name, parameter table, switches and the named numpy kernels.
    theta_nominal : (p_std,) array_like
        The package's ``THETA``.
    base_map : (p, p_std) array_like
        The package's ``BASE_MAP``.
    package : module
        The package itself: the model the class evaluates (``E``, ``task_base_regressor``,
        ``task_inertia``, ``task_regressor``, ``ik``, ``OBJECT_POSE``).

    Returns
    -------
    type
        ``CooperativeController`` of the package, documented like its base class.
    """
    doc = (f"{library.robot}: adaptive failure compensation for its {config['nm']} actuators "
           f"holding one object ({config['n_c']} task coordinates).")
    attrs = dict(_cfg=dict(config), _library=library,
                 _theta_nominal=np.asarray(theta_nominal, dtype=float),
                 base_map=np.asarray(base_map, dtype=float), _pkg=package)
    return bound_class(CooperativeController, doc, attrs)
