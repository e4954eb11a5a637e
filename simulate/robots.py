"""Where a robot's numbers come from: plant dynamics and controller regressor backends.

A :class:`RobotModel` bundles what a scenario needs: joint and actuator counts, nominal
parameters, a regressor for the controller and a factory for the plant dynamics with given true
parameters. Three backends provide them; each can serve the plant or the regressor:

``generated``
    the generated package ``generated/<robot>`` of the project, loaded with
    :func:`codegen.load` (``forward_dynamics(q, qd, tau, theta)``, ``regressor(q, qd, v, vd)``,
    ``THETA``, ``PARAM_NAMES``, ``ACTUATORS``).
``model``
    the symbolic model of :mod:`derive` compiled to numpy (``Program.lambdify``).
``reference``
    the numeric test oracle: :class:`reference.fast_chain.FastChain` (one batched pass over
    the links for ``D``, ``C q̇ + g`` and the regressor; checked to machine precision against
    the plain recursions of :mod:`reference.spatial`) when the description's only extra
    parameters are rotor inertias, else :mod:`reference.spatial` itself (CRBA/RNEA, its
    regressor column by column, ``Y[:, k] = (D vd + C v + g)(theta = e_k)``), slow but
    independent.

``auto`` picks the first available of generated, model, reference for both. The generated
functions are compiled C (microseconds per call); ``reference`` is the independent oracle
(plant and controller then share no code) at a few hundred microseconds per call.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import numpy as np

from .arm.plant import ParametricDynamics, numeric_regressor

__all__ = ["RobotModel", "load_robot", "load_generated", "BACKENDS", "GENERATED_DIR"]

BACKENDS = ("auto", "generated", "model", "reference")
#: Where the generated packages of the project live (``generated/<robot>``).
GENERATED_DIR = Path(__file__).resolve().parents[1] / "generated"
_LOADED: dict = {}


@dataclass
class RobotModel:
    """A robot as the simulator uses it.

    Attributes
    ----------
    name : str
    n : int
        Joints.
    actuators : tuple of int
        ``(m_1, ..., m_n)``.
    theta_nominal : (p,) ndarray
        Nominal (true by default) parameters.
    param_names : list of str
    regressor : callable
        ``Y(q, qd, v, vd) -> (n, p)``.
    make_dynamics : callable
        ``make_dynamics(theta) -> Dynamics`` with those true parameters.
    plant_backend, regressor_backend : str
        Which backends served them.
    package : module or None
        The generated package, when there is one.
    """

    name: str
    n: int
    actuators: tuple
    theta_nominal: np.ndarray
    param_names: list
    regressor: Callable
    make_dynamics: Callable
    plant_backend: str = ""
    regressor_backend: str = ""
    package: object = None


def load_generated(name: str):
    """The generated package ``GENERATED_DIR/<name>`` (loaded once), or ``None`` if absent.

    Loaded with :func:`codegen.load`, never imported as ``generated.<name>``.
    """
    path = GENERATED_DIR / name
    key = str(path)
    if key not in _LOADED:
        if not (path / "__init__.py").is_file():
            return None
        import codegen

        _LOADED[key] = codegen.load(path)
    return _LOADED[key]


def _generated(name: str):
    mod = load_generated(name)
    needed = ("forward_dynamics", "regressor", "THETA", "ACTUATORS")
    return mod if mod is not None and all(hasattr(mod, a) for a in needed) else None


class _SymbolicModel:
    """The symbolic :class:`derive.arm.model.Model` of a description, built on first use only.

    A run on the generated (or reference) backends never builds it; the ``model`` backend
    does, when it first evaluates a program.
    """

    def __init__(self, desc):
        self.desc, self._model = desc, None

    def program(self, name: str):
        if self._model is None:
            from derive.arm.model import Model
            self._model = Model(self.desc)
        return self._model.program(name)


class _Lazy:
    """Compile a derive program on first use (derivation takes seconds)."""

    def __init__(self, model, prog: str):
        self.model, self.prog, self.fn = model, prog, None

    def __call__(self, *args):
        if self.fn is None:
            self.fn = self.model.program(self.prog).lambdify()
        return self.fn(*args)[0]


def _regressor(backend: str, name: str, desc, gen, derive_model):
    n = desc.n if desc is not None else len(gen.ACTUATORS)
    if backend == "generated":
        return lambda q, qd, v, vd: np.asarray(gen.regressor(q, qd, v, vd),
                                               dtype=float).reshape(n, -1)
    if backend == "model":
        fn = _Lazy(derive_model, "regressor")
        return lambda q, qd, v, vd: np.asarray(fn(q, qd, v, vd), dtype=float).reshape(n, -1)
    fast = _fast_chain(desc)
    if fast is not None:
        return fast.regressor
    from reference import spatial
    chain = spatial.as_chain(desc)
    p = desc.standard_params().size
    return numeric_regressor(lambda q, qd, v, vd, th: spatial.rnea_slotine_li(chain, q, qd, v,
                                                                              vd, th), p)


def _fast_chain(desc):
    """:class:`reference.fast_chain.FastChain` of ``desc``, or ``None`` when it cannot take the
    description's extra parameters (friction, offsets)."""
    from reference.fast_chain import FastChain
    try:
        return FastChain(desc)
    except ValueError:
        return None


def _fast_forward(fast):
    def forward(q, qd, tau, th):
        D, h = fast.dynamics(q, qd, th)[:2]
        return np.linalg.solve(D, np.asarray(tau, dtype=float) - h)
    return forward


def _dynamics_factory(backend: str, desc, gen, derive_model, n: int):
    if backend == "generated":
        mass = getattr(gen, "inertia", None)
        return lambda th: ParametricDynamics(gen.forward_dynamics, th, n,
                                             (lambda q, t: mass(q, t)) if mass else None)
    if backend == "model":
        fd, dm = _Lazy(derive_model, "forward_dynamics"), _Lazy(derive_model, "inertia")
        return lambda th: ParametricDynamics(lambda q, qd, tau, t: fd(q, qd, tau, t), th, n,
                                             lambda q, t: dm(q, t))
    fast = _fast_chain(desc)
    if fast is not None:
        return lambda th: ParametricDynamics(_fast_forward(fast), th, n,
                                             lambda q, t: fast.dynamics(q, np.zeros(n), t)[0])
    from reference import spatial
    chain = spatial.as_chain(desc)
    return lambda th: ParametricDynamics(
        lambda q, qd, tau, t: spatial.forward_dynamics(chain, q, qd, tau, t), th, n,
        lambda q, t: spatial.crba(chain, q, t))


def load_robot(name: str, plant: str = "auto", regressor: str = "auto",
               package=None) -> RobotModel:
    """Assemble a :class:`RobotModel` for a robot shipped in ``robots/`` (or generated).

    Parameters
    ----------
    name : str
        Robot name, e.g. ``"planar3"``.
    plant, regressor : {"auto", "generated", "model", "reference"}
        Backends, see the module docstring.
    package : module, optional
        The generated package to use as the ``generated`` backend (e.g. from
        :func:`codegen.load`); default ``generated.<name>`` when importable.

    Raises
    ------
    LookupError
        The robot is unknown to every requested backend.
    """
    for which, val in (("plant", plant), ("regressor", regressor)):
        if val not in BACKENDS:
            raise ValueError(f"{which} backend {val!r} is not one of {BACKENDS}")
    gen = package if package is not None else _generated(name)
    desc = derive_model = None
    try:
        from derive.arm import load_description
        desc = load_description(name)
    except Exception as exc:  # noqa: BLE001 - any loader failure means "not available"
        if gen is None:
            raise LookupError(f"robot {name!r}: no generated package and no description "
                              f"({exc})") from exc
    if desc is not None:   # the sympy Model itself only when the `model` backend evaluates
        derive_model = _SymbolicModel(desc)
    if regressor == "auto":
        regressor = "generated" if gen is not None else "model"
    if plant == "auto":
        plant = "generated" if gen is not None else "model"
    for which, val in (("plant", plant), ("regressor", regressor)):
        if val == "generated" and gen is None:
            raise LookupError(f"{which} backend 'generated': no package {GENERATED_DIR / name}")
        if val in ("model", "reference") and desc is None:
            raise LookupError(f"{which} backend {val!r}: no description for {name!r}")
    if desc is not None:
        n, actuators = desc.n, desc.actuators
        theta, names = desc.standard_params(), desc.param_names()
    else:
        theta = np.asarray(gen.THETA, dtype=float)
        actuators = tuple(int(a) for a in gen.ACTUATORS)
        n, names = len(actuators), list(getattr(gen, "PARAM_NAMES", []))
    return RobotModel(name=name, n=n, actuators=tuple(actuators), theta_nominal=theta,
                      param_names=names,
                      regressor=_regressor(regressor, name, desc, gen, derive_model),
                      make_dynamics=_dynamics_factory(plant, desc, gen, derive_model, n),
                      plant_backend=plant, regressor_backend=regressor, package=gen)
