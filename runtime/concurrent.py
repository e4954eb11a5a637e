"""Python side of the generated concurrent-actuation controller.

Part of ``runtime/``, which every generated package carries as its subpackage ``_runtime``; it
depends on numpy, the package's library (:mod:`.library`), the ctypes binding
(:mod:`.binding`) and the default-gain rule (:mod:`.concurrent_gains`) only.
:class:`ConcurrentController` owns a state struct laid out, like the C header, from the law's
parameter table (``config["parameters"]``). With the compiled library it calls
``<robot>_concurrent_step`` / ``_rhs`` of the C controller. Without a C compiler it evaluates
the law's kernels printed as numpy code (``config["kernels"]``, from the same definition the C
loops were printed from) around the package's regressor, which then comes from the CasADi
fallback (so the fallback needs casadi for the regressor, numpy for the law). No formula of
the law is written here: see docs/algorithms.md of failsafe-dyn and ``derive/arm/law.py``,
where it is defined.
"""

from __future__ import annotations

import ctypes
import json
import os

import numpy as np

from . import concurrent_gains as gains_rule
from .binding import CompiledController, StepFunctions, bound_class, gains_struct
from .failure_basis import coefficient_box, parse_failure_basis
from .identified import identified_start, read_identified, union_box

__all__ = ["ConcurrentController", "make_controller_class"]

_SIGNALS = ("q", "qd", "q_ref", "qd_ref", "qdd_ref")
#: Keywords that :meth:`ConcurrentController.default_gains` supplies when left out.
_RULE_GAINS = ("lam", "K", "Gamma", "gamma", "sigma", "leak", "step_limit", "vd_delay",
               "e_limit", "adapt_limit")
_UNSET = object()  # "not given": distinct from None, which turns an option off


def _sizes(cfg: dict) -> dict:
    n, na, nmax, nb = cfg["n"], cfg["n_act"], cfg["n_max"], cfg["n_basis"]
    return {"joint": n, "actuator": na, "estimate": na * nmax, "param": nmax, "scalar": 1,
            "coef": na * nb, "basis": nb, "frequency": cfg["n_freq"]}


def _struct_types(cfg: dict):
    """``(Gains, State)`` ctypes structures, field for field as in ``<robot>_concurrent.h``."""
    d = ctypes.c_double
    size = _sizes(cfg)
    Gains = gains_struct(cfg["parameters"], cfg["switches"], size,
                         flags=("use_base", "no_constant", "n_freq"))

    class State(ctypes.Structure):
        _fields_ = [("g", Gains), ("theta_hat", d * size["estimate"]),
                    ("p_hat", d * size["coef"]), ("r", d * size["joint"]),
                    ("ed_last", d * size["joint"]), ("theta_init", d * size["estimate"]),
                    ("t", d)]

    return Gains, State


def _broadcast(value, shape, name):
    a = np.asarray(value, dtype=float)
    try:
        return np.broadcast_to(a, shape).copy()
    except ValueError:
        raise ValueError(f"{name} must be a scalar or have shape {shape}, got {a.shape}") \
            from None


class ConcurrentController(CompiledController):
    """Adaptive failure-compensation controller for concurrently actuated joints.

    Parameters
    ----------
    theta0 : (np,) array_like or path-like, optional
        Initial estimate of the whole parameter vector (default the nominal ``THETA``, or its
        base parameters when ``use_base``); each actuator starts with ``theta0 / m_i``. The
        path of an ``identified.json`` (``python -m identify fit``) starts from its ``theta``
        (``BASE_MAP @ theta`` when ``use_base``) and, unless ``theta_bounds`` is given, sizes
        the projection box from the identified values and standard deviations
        (runtime/identified.py; joined with the model rule's box for standard parameters).
    use_base : bool
        Estimate the base parameters (``np = pb``) instead of the standard ones (``np = p``).
    theta_bounds : (lo, hi) of scalars or (np,) arrays, or None, optional
        Box projection of each actuator's estimate (sets ``theta_min``, ``theta_max``);
        ``None`` turns it off.
    p_bounds : (lo, hi) floats, (n_act,) or (n_act, nb) arrays, or None, optional
        Bounds of each ``p_hat_ijk`` (sets ``p_min``, ``p_max``), independent of
        ``theta_bounds``; ``None`` turns them off. Per actuator they bound the constant
        coefficient and give each ``sin``/``cos`` coefficient ``+-(hi - lo) / 2``
        (:func:`.failure_basis.coefficient_box`).
    failure_basis : None, "constant" or dict, optional
        The known signals ``f(t)`` of the general failure model ``tau_ij(t) = sum_k
        taubar_ijk f_k(t)`` (docs/algorithms.md 4.7 of failsafe-dyn): ``{"constant": True,
        "frequencies": [omega_1, ...]}`` (rad/s, at most :attr:`MAX_FREQUENCIES`) is the
        basis ``1, sin omega_1 t, cos omega_1 t, ...``; ``None`` or ``"constant"`` (default)
        the constant alone, the law as without a basis. ``p_hat`` then holds one estimate
        per basis function per actuator and the controller keeps its own clock (``t``,
        advanced by ``dt`` each step, set by :meth:`reset`).
    u_max : float or (n_act,) array_like, or None, optional
        Per-actuator torque saturation; ``None`` turns it off.
    defaults : {"model", "law"}
        Where what is not given comes from. ``"model"`` (default): the robot's defaults of
        :meth:`default_gains` at ``dt`` (gains from the nominal model, saturation at the effort
        limits, projection boxes from the nominal parameters; docs/controller_defaults.md of
        failsafe-dyn). ``"law"``: the law's neutral values (every option off, unit gains; the
        plain update law, as the independent oracle takes it).
    velocity_noise : float
        Standard deviation of the measured joint rates (rad/s or m/s), 0 when not stated;
        passed to :meth:`default_gains` (from about 3e-3 rad/s on it picks the rule's slower
        constants for noisy rates, docs/controller_defaults.md of failsafe-dyn).
    **gains
        The law's other parameters by name (see :attr:`PARAMETERS`: ``lam``, ``K``, ``Gamma``
        (diagonal, scalar, ``(np,)`` or ``(n_act, np)``), ``gamma``, ``sigma``, ``leak``
        (1/s: ``theta_hat_ij`` towards its initial share, ``p_hat_ij`` towards 0), ``deadzone``,
        ``step_limit``, ``vd_delay``, ``e_limit`` (rad or m: the velocity-limited error),
        ``adapt_limit`` (rad/s or m/s: ``theta_hat`` learns from ``r`` saturated there),
        ``dt``); each a scalar or an array of its size.

    Notes
    -----
    ``step`` returns the commands ``u`` (n_act,) ordered joint-major. ``p_hat`` (and
    ``p_min``, ``p_max``, the ``dp`` of :meth:`rhs`) are ``(n_act,)`` with the constant basis
    alone, as for the paper's model, and ``(n_act, nb)`` otherwise (``p_hat_basis`` is
    always ``(n_act, nb)``). Every actuator keeps
    integrating its estimates whether it failed or not. Each law parameter is also a read-only
    attribute (``ctrl.lam`` (n,), ``ctrl.Gamma`` (n_act, np), ``ctrl.sigma`` float, ...).
    """

    # filled in by make_controller_class for one robot
    _cfg: dict = {}
    _library = None
    _theta_nominal = None
    _base_map = None
    #: Backend without the compiled library: the law's kernels in numpy around the CasADi
    #: regressor.
    FALLBACK = "casadi"
    #: ``{name: (size, default, check, switch)}`` of the law's parameters.
    PARAMETERS: dict = {}
    #: Most frequencies of ``failure_basis`` the generated C holds (``<ROBOT>_CC_NF``).
    MAX_FREQUENCIES: int = 0

    def __init__(self, theta0=None, use_base=False, theta_bounds=_UNSET, p_bounds=_UNSET,
                 u_max=_UNSET, defaults="model", velocity_noise=0.0, failure_basis=None,
                 **gains):
        cfg = self._cfg
        self._set_basis(failure_basis, gains)
        self.velocity_noise = float(velocity_noise)
        self.use_base = bool(use_base)
        self.np = cfg["pb"] if self.use_base else cfg["p"]
        self._Gains, self._State = _struct_types(cfg)
        if defaults not in ("model", "law"):
            raise ValueError(f"defaults must be 'model' or 'law', got {defaults!r}")
        options = {"theta_bounds": theta_bounds, "p_bounds": p_bounds, "u_max": u_max}
        box = None
        if isinstance(theta0, (str, os.PathLike)):   # an identified.json (runtime/identified.py)
            theta0, box = identified_start(read_identified(theta0), self._base_map,
                                           self.use_base)
        if defaults == "model":
            self._model_defaults(gains, options)
        if box is not None and theta_bounds is _UNSET:
            options["theta_bounds"] = union_box(None if options["theta_bounds"] is _UNSET
                                                else options["theta_bounds"], box)
        theta_bounds, p_bounds, u_max = (None if options[k] is _UNSET else options[k]
                                         for k in ("theta_bounds", "p_bounds", "u_max"))
        explicit = {"theta_min": None, "theta_max": None, "p_min": None, "p_max": None}
        if theta_bounds is not None:
            explicit["theta_min"], explicit["theta_max"] = theta_bounds
        if p_bounds is not None:
            explicit["p_min"], explicit["p_max"] = coefficient_box(
                *p_bounds, cfg["n_act"], self.failure_basis)
        explicit["u_max"] = u_max
        clash = sorted(k for k in explicit if k in gains)
        if clash:
            raise TypeError(f"give {clash} through theta_bounds, p_bounds or u_max")
        size = _sizes(cfg)
        self._values = {}
        self._on = {s: False for s in cfg["switches"]}
        for prm in cfg["parameters"]:
            name = prm["name"]
            value = explicit.get(name) if name in explicit else gains.get(name)
            if value is None:
                value = float(prm["default"])
            elif prm["switch"]:
                self._on[prm["switch"]] = True
            self._values[name] = self._shaped(name, prm["size"], value, size)
        for prm in cfg["parameters"]:
            in_use = prm["switch"] is None or self._on[prm["switch"]]
            if in_use and prm["check"]:
                used = self._used(prm["size"], self._values[prm["name"]])
                ok = used > 0 if prm["check"] == "positive" else used >= 0
                if not np.all(ok):
                    word = "positive" if prm["check"] == "positive" else "non-negative"
                    raise ValueError(f"{prm['name']} must be {word}")
        for prm in cfg["parameters"]:  # read-only attributes in the caller's shapes
            value = self._used(prm["size"], self._values[prm["name"]])
            value = (self._coef(value) if prm["size"] == "coef" else value).copy()
            value.flags.writeable = False
            setattr(self, prm["name"], float(value[0]) if prm["size"] == "scalar" else value)
        self._state = self._State()
        self._c = None
        self.reset(theta0)

    def _coef(self, a):
        """A ``(n_act, nb)`` coefficient array in the caller's shape (``(n_act,)`` for the
        constant basis alone)."""
        return a[:, 0] if self.failure_basis.is_constant else a

    def _set_basis(self, failure_basis, gains: dict) -> None:
        """Resolve ``failure_basis`` (``self.failure_basis``, ``self.nb``), check the other
        keywords' names and put the basis frequencies into ``gains["omega"]`` (padded)."""
        nf = self._cfg["n_freq"]
        self.failure_basis = parse_failure_basis(failure_basis, nf)
        self.nb = self.failure_basis.size
        if "omega" in gains:
            raise TypeError("give the basis frequencies through failure_basis="
                            "{'frequencies': [...]}")
        unknown = sorted(set(gains) - set(self.PARAMETERS))
        if unknown:
            raise TypeError(f"unknown controller parameters {unknown}; known: "
                            f"{sorted(self.PARAMETERS)}, theta_bounds, p_bounds, "
                            f"failure_basis")
        freqs = list(self.failure_basis.frequencies)
        gains["omega"] = freqs + [1.0] * (nf - len(freqs))

    def _model_defaults(self, gains: dict, options: dict) -> None:
        """Fill what the caller left out (in place) from :meth:`default_gains`."""
        missing = [k for k in _RULE_GAINS if k not in gains]
        unset = [k for k, v in options.items() if v is _UNSET]
        if not missing and not unset:
            return
        dt = gains.get("dt", self.PARAMETERS["dt"][1])
        d = self.default_gains(dt, velocity_noise=self.velocity_noise)
        if self.use_base:  # the rule's boxes are per standard parameter; its Gamma per actuator
            d["Gamma"] = np.asarray(d["Gamma"])[:, :1]
            d["theta_bounds"] = None
        for k in missing:
            gains[k] = d[k]
        for k in unset:
            options[k] = d[k]

    @classmethod
    def default_gains(cls, dt, **rule) -> dict:
        """The robot's default gains and options at the control period ``dt`` (s).

        The rule of :mod:`.concurrent_gains` (docs/controller_defaults.md of
        failsafe-dyn) on the nominal model, the joint ranges and effort limits of
        ``params.json`` and the actuator counts; ``rule`` overrides its constants. For the
        standard parameters (``use_base=False``).

        Returns
        -------
        dict
            Constructor keywords: ``lam``, ``K``, ``Gamma`` (n_act, p), ``gamma``, ``sigma``,
            ``leak``, ``step_limit``, ``vd_delay``, ``e_limit``, ``adapt_limit``, ``u_max`` (``None`` without effort limits), ``theta_bounds``,
            ``p_bounds`` and ``dt``; ``ConcurrentController(**defaults)`` uses them all.
        """
        cfg = cls._cfg
        with open(os.path.join(cls._library.package_dir, "params.json"), encoding="utf-8") as fh:
            meta = json.load(fh)
        lim = gains_rule.limits_from_metadata(meta, cfg["n"])
        theta = cls._theta_nominal
        inertia = cls._library.function("inertia")
        regressor = cls._library.function(cfg["regressors"][0])
        g = gains_rule.default_gains(lambda q: inertia(q, theta), regressor, theta,
                                     cfg["actuators"], dt, lim["lower"], lim["upper"],
                                     lim["effort"], lim["actuator_effort"], lim["velocity"],
                                     **rule)
        b = gains_rule.default_bounds(theta, meta["param_names"], cfg["actuators"],
                                      g["torque_scale"], lim["effort"], lim["actuator_effort"],
                                      g["gravity_scale"], g["tip_lever"],
                                      float(np.linalg.norm(meta.get("gravity", [0, 0, 9.81]))),
                                      meta.get("payload"), meta.get("uncertainty"))
        return {"lam": g["lam"], "K": g["K"], "gamma": g["gamma"],
                "Gamma": np.outer(g["Gamma"], np.ones(cfg["p"])), "sigma": g["sigma"],
                "leak": g["leak"], "step_limit": g["step_limit"], "vd_delay": g["vd_delay"],
                "e_limit": g["e_limit"], "adapt_limit": g["adapt_limit"], "u_max": g["u_max"],
                "theta_bounds": b["theta_bounds"], "p_bounds": b["p_bounds"], "dt": float(dt)}

    def _shaped(self, name, kind, value, size):
        """The full-size float64 array of one parameter (``(n_act, NP)`` for estimates,
        ``(n_act, NB)`` for basis coefficients)."""
        nmax = self._cfg["n_max"]
        if kind == "coef":
            a = np.zeros((self._cfg["n_act"], self._cfg["n_basis"]))
            v = np.asarray(value, dtype=float)
            if self.failure_basis.is_constant and v.shape == (self._cfg["n_act"],):
                v = v[:, None]
            a[:, :self.nb] = _broadcast(v, (self._cfg["n_act"], self.nb), name)
            return a
        if kind == "estimate":
            a = np.zeros((self._cfg["n_act"], nmax))
            a[:, :self.np] = _broadcast(value, (self._cfg["n_act"], self.np), name)
            a[:, self.np:] = 1.0  # unused padding, any valid value
            return a
        if kind == "param":
            a = np.zeros(nmax)
            a[:self.np] = _broadcast(value, (self.np,), name)
            return a
        return _broadcast(value, (size[kind],), name)

    def _used(self, kind, a):
        if kind == "estimate":
            return a[:, :self.np]
        if kind == "param":
            return a[:self.np]
        if kind == "coef":
            return a[:, :self.nb]
        if kind == "frequency":
            return a[:len(self.failure_basis.frequencies)]
        return a

    # -- state -----------------------------------------------------------------------------
    def reset(self, theta0=None, t0=0.0):
        """Restart from ``theta0`` (see the class parameters); ``p_hat = 0``. The initial
        shares ``theta0 / m_i`` are also the leak's target.

        Parameters
        ----------
        theta0 : (np,) array_like, optional
        t0 : float
            The controller's clock (s) at the next step, the time of the failure basis.
        """
        t0 = float(t0)
        if not np.isfinite(t0):
            raise ValueError(f"t0 must be a finite time (s), got {t0}")
        if theta0 is None:
            theta0 = self._theta_nominal
            if self.use_base:
                theta0 = self._base_map @ theta0
        theta0 = np.asarray(theta0, dtype=float)
        if theta0.shape != (self.np,):
            raise ValueError(f"theta0 must have shape ({self.np},), got {theta0.shape}")
        g = self._state.g
        g.use_base = int(self.use_base)
        g.no_constant = int(not self.failure_basis.constant)
        g.n_freq = len(self.failure_basis.frequencies)
        for s, on in self._on.items():
            setattr(g, s, int(on))
        for name, value in self._values.items():
            field = getattr(g, name)
            if isinstance(field, float):
                setattr(g, name, float(value.reshape(-1)[0]))
            else:
                self._view(field)[:] = value.reshape(-1)
        m_of = np.asarray(self._cfg["m_of"], dtype=float)
        th = self._theta_block()
        th[:] = 0.0
        th[:, :self.np] = theta0[None, :] / m_of[:, None]
        self._view(self._state.theta_init)[:] = th.reshape(-1)
        self._view(self._state.p_hat)[:] = 0.0
        self._view(self._state.r)[:] = 0.0
        self._view(self._state.ed_last)[:] = 0.0
        self._state.t = t0

    @staticmethod
    def _view(carray) -> np.ndarray:
        return np.ctypeslib.as_array(carray)

    def _theta_block(self) -> np.ndarray:
        return self._view(self._state.theta_hat).reshape(self._cfg["n_act"], self._cfg["n_max"])

    @property
    def theta_hat(self) -> np.ndarray:
        """Estimates (n_act, np), one row per actuator (a copy)."""
        return self._theta_block()[:, :self.np].copy()

    def _p_block(self) -> np.ndarray:
        return self._view(self._state.p_hat).reshape(self._cfg["n_act"], self._cfg["n_basis"])

    @property
    def p_hat_basis(self) -> np.ndarray:
        """Failure estimates (n_act, nb): the coefficient of each basis function (a copy)."""
        return self._p_block()[:, :self.nb].copy()

    @property
    def p_hat(self) -> np.ndarray:
        """Failure estimates (a copy): (n_act,) with the constant basis alone, else
        (n_act, nb)."""
        return self._coef(self.p_hat_basis)

    @property
    def t(self) -> float:
        """The controller's clock (s): the time of the next step."""
        return float(self._state.t)

    # -- stepping --------------------------------------------------------------------------
    def _bind(self):
        lib = self._library
        lib.load()
        n = self._cfg["n"]
        self._in = np.zeros((5, n))
        if lib.backend() != "c":
            name = self._cfg["regressors"][1 if self.use_base else 0]
            self._regressor = lib.function(name)
            self._kernels = [(k["domain"], [(o, compile(code, f"<{o}>", "eval"))
                                            for o, code in k["outputs"]])
                             for k in self._cfg["kernels"]]
            self._c = False
            return
        self._addr = [self._in[k].ctypes.data for k in range(5)]
        self._c = StepFunctions(lib, "concurrent", self._State, 7, 9)

    def _law_outputs(self, signals):
        """The law's outputs at the current state, by the numpy kernels (fallback).

        Returns ``u, theta_next (n_act * NP), p_next (n_act * NB), dtheta (n_act * NP),
        dp (n_act * NB), r, ed, t_next``.
        """
        cfg, npu = self._cfg, self.np
        ns = {"numpy": np, "J": np.asarray(cfg["joint_of"]), "t": float(self._state.t)}
        for name, x in zip(_SIGNALS, signals):
            ns[name] = np.asarray(x, dtype=float).reshape(cfg["n"])
        th = self._theta_block()
        ns["theta_hat"] = th[:, :npu].copy()
        pb = self._p_block()
        ns["p_hat"] = pb[:, :self.nb].copy()
        ns["ed_last"] = self._view(self._state.ed_last).copy()
        ns["theta_init"] = self._view(self._state.theta_init).reshape(th.shape)[:, :npu].copy()
        for prm in cfg["parameters"]:
            value = self._used(prm["size"], self._values[prm["name"]])
            if prm["switch"] and not self._on[prm["switch"]]:
                value = np.full(value.shape, float(prm["off"]))
            ns[prm["name"]] = float(value[0]) if prm["size"] == "scalar" else value
        for domain, outputs in self._kernels:
            # a selection evaluates every branch; one not taken may be inf - inf (e_limit off)
            with np.errstate(invalid="ignore", divide="ignore"):
                for name, code in outputs:
                    ns[name] = np.asarray(eval(code, ns), dtype=float)  # noqa: S307 - generated
            if domain == "frequency":  # the basis f(t): 1 (in use), then sin, cos per omega
                pairs = np.stack([np.broadcast_to(ns[k], ns["omega"].shape)
                                  for k in ("f_sin", "f_cos")], axis=1).reshape(-1)
                ns["f"] = np.concatenate([[1.0] if self.failure_basis.constant else [], pairs])
            if domain == "joint":
                ns["Y"] = np.asarray(self._regressor(ns["q"], ns["qd"], ns["v"], ns["vd"]),
                                     dtype=float).reshape(cfg["n"], npu)
        full = []
        for name, fill, used in (("theta_next", th, npu), ("dtheta", np.zeros_like(th), npu),
                                 ("p_next", pb, self.nb), ("dp", np.zeros_like(pb), self.nb)):
            block = fill.copy()
            block[:, :used] = ns[name]
            full.append(block.reshape(-1))
        u = np.broadcast_to(ns["u"], (cfg["n_act"],)).copy()
        return (u, full[0], full[2], full[1], full[3], ns["r"].copy(), ns["ed"].copy(),
                float(ns["t_next"]))

    def _call(self, which, signals, outputs):
        if not self._compiled():
            return False
        for k, x in enumerate(signals):
            self._in[k] = x
        self._c.call(which, self._state, self._addr + [o.ctypes.data for o in outputs])
        return True

    def step(self, q, qd, q_ref, qd_ref, qdd_ref) -> np.ndarray:
        """Commands ``u`` (n_act,) at the current estimates, then advance them over ``dt``."""
        u = np.empty(self._cfg["n_act"])
        if self._call(0, (q, qd, q_ref, qd_ref, qdd_ref), [u]):
            return u
        u, th, ph, _, _, r, ed, t_next = self._law_outputs((q, qd, q_ref, qd_ref, qdd_ref))
        self._view(self._state.theta_hat)[:] = th
        self._view(self._state.p_hat)[:] = ph
        self._view(self._state.r)[:] = r
        self._view(self._state.ed_last)[:] = ed
        self._state.t = t_next
        return u

    def rhs(self, q, qd, q_ref, qd_ref, qdd_ref):
        """Continuous-time right-hand side at the clock: ``(u (n_act,), dtheta (n_act, np),
        dp)``, ``dp`` shaped like :attr:`p_hat`.

        The estimates are not changed.
        """
        na, nmax, nbm = self._cfg["n_act"], self._cfg["n_max"], self._cfg["n_basis"]
        u, dth, dp = np.empty(na), np.empty(na * nmax), np.empty(na * nbm)
        if not self._call(1, (q, qd, q_ref, qd_ref, qdd_ref), [u, dth, dp]):
            u, _, _, dth, dp, _, _, _ = self._law_outputs((q, qd, q_ref, qd_ref, qdd_ref))
        return (u, dth.reshape(na, nmax)[:, :self.np].copy(),
                self._coef(dp.reshape(na, nbm)[:, :self.nb].copy()))


def make_controller_class(library, config: dict, theta_nominal, base_map, package=None):
    """A :class:`ConcurrentController` subclass bound to one generated package.

    Parameters
    ----------
    library : Library
        The package's library.
    config : dict
        The plain-data description rendered into the package's ``__init__.py``: sizes,
        actuators, law function names, switches and the parameter table.
    theta_nominal : (p,) array_like
        The package's ``THETA``.
    base_map : (pb, p) array_like
        The package's ``BASE_MAP``.
    package : module, optional
        The package itself (not used: the controller calls the library's functions).

    Returns
    -------
    type
        ``ConcurrentController`` of the package, documented like its base class.
    """
    params = {p["name"]: (p["size"], float(p["default"]), p["check"], p["switch"])
              for p in config["parameters"]}
    params.pop("omega", None)  # set through failure_basis
    doc = (f"{library.robot}: adaptive failure-compensation controller of its "
           f"{config['n']} joints, {config['n_act']} actuators.")
    attrs = dict(_cfg=dict(config), _library=library,
                 _theta_nominal=np.asarray(theta_nominal, dtype=float),
                 _base_map=np.asarray(base_map, dtype=float), PARAMETERS=params,
                 MAX_FREQUENCIES=int(config["n_freq"]))
    return bound_class(ConcurrentController, doc, attrs)
