"""Actuator failure injection.

An actuator ``(i, j)`` (joint ``i``, actuator ``j``, both 1-based as in the scenario files and in
docs/algorithms.md) is healthy until its failure time ``t_ij``; from then on it applies a constant
torque regardless of its command:

``stuck``
    a given constant ``value`` (N m or N), the failure model (4.2) of docs/algorithms.md;
``lock``
    lock-in-place: the torque it was applying immediately before the failure instant,
    ``tau_ij(t_ij^-)`` (with a zero-order hold, the command of the last control tick before
    ``t_ij``; a failure at ``t = 0`` locks at the first command);
``float``
    zero torque (the actuator comes loose);
``weak``
    loss of effectiveness: it delivers ``factor * u_ij`` of its command ``u_ij``, with
    ``0 < factor < 1`` (YAML ``{joint, actuator, time, mode: weak, factor: 0.4}``).

The first three are constant after the failure, so the compensation theory (docs/algorithms.md
§4) covers them; ``weak`` is not (the lost torque ``(1 - factor) u_ij`` varies with the
command, see docs/controller_defaults.md, "Loss of effectiveness"). A weak actuator counts as
failing for the ``m_i - 1`` rule, and it is not flagged in ``failed``: the injector's ``gain``
holds its factor.

Time-varying failures (the general failure model, docs/algorithms.md 4.7): a ``stuck``,
``lock`` or ``float`` entry may carry a ``profile`` of basis coefficients added to its constant,
``tau_ij(t) = value + sum_k (sin_k sin(w_k t) + cos_k cos(w_k t))`` for ``t >= t_ij``, with
``t`` the run's clock (the one the controller's own clock follows from 0):
``{joint: 1, actuator: 2, time: 1.0, mode: stuck, value: 5,
profile: {frequencies: [6.0], sin: [2.0], cos: [0.0]}}`` (rad/s and N m | N; ``sin`` and
``cos`` default to zeros).

Actuators are numbered joint-major in arrays: index ``k = sum(m_1..m_{i-1}) + (j - 1)``.
At most ``m_i - 1`` actuators of joint ``i`` may fail (assumption (A.1)); :func:`parse_failures`
rejects anything else with a :class:`~simulate.errors.ScenarioError`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Optional, Sequence

import numpy as np

from derive.description import actuator_table

from .errors import ScenarioError

__all__ = ["FAILURE_MODES", "FailureEvent", "FailureInjector", "parse_failures",
           "actuator_index", "check_admissible", "parse_profile"]

#: Recognised failure modes (their order is the C loop's enum, simulate/fastloop.c).
FAILURE_MODES = ("stuck", "lock", "float", "weak")
#: The modes applying a constant torque (the only ones of cooperating systems).
CONSTANT_MODES = ("stuck", "lock", "float")


@dataclass(frozen=True)
class FailureEvent:
    """One actuator failure.

    Attributes
    ----------
    joint, actuator : int
        1-based joint and actuator numbers.
    time : float
        Failure instant (s), ``>= 0``.
    mode : {"stuck", "lock", "float", "weak"}
    value : float or None
        Stuck torque for ``mode == "stuck"`` (N m or N); ``None`` otherwise.
    factor : float or None
        Effectiveness ``0 < factor < 1`` for ``mode == "weak"``; ``None`` otherwise.
    profile : tuple of (omega, sin, cos) or None
        Oscillations added to the constant torque after the failure: ``sin sin(omega t) +
        cos cos(omega t)`` per entry (rad/s, N m | N), ``t`` the run's clock; ``None``: none.
    """

    joint: int
    actuator: int
    time: float
    mode: str = "stuck"
    value: Optional[float] = None
    factor: Optional[float] = None
    profile: Optional[tuple] = None

    def __post_init__(self):
        if isinstance(self.profile, dict):  # the plain-data form of as_dict
            p = self.profile
            zeros = [0.0] * len(p["frequencies"])
            object.__setattr__(self, "profile", tuple(
                (float(w), float(a), float(b)) for w, a, b in
                zip(p["frequencies"], p.get("sin", zeros), p.get("cos", zeros))) or None)
        elif self.profile is not None:
            object.__setattr__(self, "profile", tuple(
                (float(w), float(a), float(b)) for w, a, b in self.profile) or None)

    def as_dict(self) -> dict:
        """Plain-data form (for JSON); ``factor`` only for a weak actuator, ``profile`` only
        when given."""
        out = {"joint": self.joint, "actuator": self.actuator, "time": self.time,
               "mode": self.mode, "value": self.value}
        if self.factor is not None:
            out["factor"] = self.factor
        if self.profile:
            out["profile"] = {"frequencies": [w for w, _, _ in self.profile],
                              "sin": [a for _, a, _ in self.profile],
                              "cos": [b for _, _, b in self.profile]}
        return out


def actuator_index(actuators: Sequence[int], joint: int, actuator: int) -> int:
    """Joint-major array index of the 1-based actuator ``(joint, actuator)`` (its row in
    :func:`derive.description.actuator_table`)."""
    joint_of, _ = actuator_table(tuple(int(m) for m in actuators))
    return joint_of.index(joint - 1) + actuator - 1


def check_admissible(events: Sequence[FailureEvent], actuators: Sequence[int],
                     source: str = "<memory>", field: str = "failures") -> None:
    """Raise :class:`ScenarioError` unless every joint keeps at least one healthy actuator.

    Parameters
    ----------
    events : sequence of FailureEvent
    actuators : sequence of int
        ``(m_1, ..., m_n)``.
    source, field : str
        Where the events came from, for the message.
    """
    for i, m in enumerate(actuators, start=1):
        failed = sorted({e.actuator for e in events if e.joint == i})
        if len(failed) > m - 1:
            raise ScenarioError(
                source, field,
                f"joint {i} has {m} actuator(s) and {len(failed)} failing ({failed}); at most "
                f"m_i - 1 = {m - 1} may fail so that one healthy actuator remains")


def check_event_keys(item, f: str, source: str, where: Sequence[str],
                     extra: Sequence[str] = ()) -> None:
    """A failure entry ``f`` is a mapping of ``where`` keys (all required), ``time`` (required),
    ``mode``, ``value`` and the ``extra`` keys, and nothing else (single arms and cooperating
    systems alike)."""
    if not isinstance(item, dict):
        raise ScenarioError(source, f, f"expected a mapping, got {item!r}")
    unknown = set(item) - {*where, "time", "mode", "value", *extra}
    if unknown:
        raise ScenarioError(source, f, f"unknown key(s) {sorted(unknown)}")
    for key in (*where, "time"):
        if key not in item:
            raise ScenarioError(source, f"{f}.{key}", "missing")


def event_timing(item, f: str, source: str, modes: Sequence[str] = CONSTANT_MODES) -> tuple:
    """``(time, mode, value)`` of a failure entry ``f``: ``time`` finite and >= 0 (s), ``mode``
    one of ``modes`` (default ``stuck``), ``value`` a finite torque (N m or N) for ``stuck``
    and absent otherwise (``None``)."""
    try:
        time = float(item["time"])
    except (TypeError, ValueError):
        raise ScenarioError(source, f"{f}.time", f"{item['time']!r} is not a number")
    if not np.isfinite(time) or time < 0:
        raise ScenarioError(source, f"{f}.time", f"{time!r} must be finite and >= 0")
    mode = item.get("mode", "stuck")
    if mode not in modes:
        raise ScenarioError(source, f"{f}.mode", f"{mode!r} is not one of {tuple(modes)}")
    value = item.get("value")
    if mode == "stuck":
        if value is None:
            raise ScenarioError(source, f"{f}.value", "a 'stuck' failure needs a value")
        try:
            value = float(value)
        except (TypeError, ValueError):
            raise ScenarioError(source, f"{f}.value", f"{value!r} is not a number")
        if not np.isfinite(value):
            raise ScenarioError(source, f"{f}.value", f"{value!r} is not finite")
    elif value is not None:
        raise ScenarioError(source, f"{f}.value", f"mode {mode!r} takes no value")
    return time, mode, value


def event_factor(item, f: str, source: str, mode: str) -> Optional[float]:
    """The ``factor`` of a failure entry ``f``: required for ``weak`` (a number strictly
    between 0 and 1, the share of its command the actuator still delivers), absent otherwise
    (``None``)."""
    factor = item.get("factor")
    if mode != "weak":
        if factor is not None:
            raise ScenarioError(source, f"{f}.factor", f"mode {mode!r} takes no factor "
                                                       "(only 'weak' does)")
        return None
    if factor is None:
        raise ScenarioError(source, f"{f}.factor", "a 'weak' failure needs a factor, "
                                                   "0 < factor < 1")
    try:
        factor = float(factor)
    except (TypeError, ValueError):
        raise ScenarioError(source, f"{f}.factor", f"{factor!r} is not a number")
    if not 0.0 < factor < 1.0:
        raise ScenarioError(source, f"{f}.factor",
                            f"{factor!r} must lie strictly between 0 and 1 (0: 'float', "
                            "1: healthy)")
    return factor


def _numbers(raw, f: str, source: str, n=None) -> list:
    if isinstance(raw, (str, bytes)) or not isinstance(raw, (list, tuple)):
        raise ScenarioError(source, f, f"expected a list of numbers, got {raw!r}")
    out = []
    for k, x in enumerate(raw):
        try:
            x = float(x)
        except (TypeError, ValueError):
            raise ScenarioError(source, f"{f}[{k}]", f"{x!r} is not a number") from None
        if not np.isfinite(x):
            raise ScenarioError(source, f"{f}[{k}]", f"{x!r} is not finite")
        out.append(x)
    if n is not None and len(out) != n:
        raise ScenarioError(source, f, f"{len(out)} entries for {n} frequencies")
    return out


def parse_profile(item, f: str, source: str, mode: str) -> Optional[tuple]:
    """The ``profile`` of a failure entry ``f``: ``None`` when absent, else a tuple of
    ``(omega, sin, cos)`` (rad/s, N m | N) from ``{frequencies: [...], sin: [...],
    cos: [...]}`` (``sin``/``cos`` default to zeros, frequencies finite, > 0 and distinct);
    only the constant modes take one."""
    prof = item.get("profile")
    if prof is None:
        return None
    where = f"{f}.profile"
    if mode not in CONSTANT_MODES:
        raise ScenarioError(source, where, f"mode {mode!r} takes no profile (only "
                                           f"{', '.join(CONSTANT_MODES)} do)")
    if not isinstance(prof, dict):
        raise ScenarioError(source, where, "expected a mapping {frequencies: [rad/s, ...], "
                                           f"sin: [...], cos: [...]}}, got {prof!r}")
    unknown = set(prof) - {"frequencies", "sin", "cos"}
    if unknown:
        raise ScenarioError(source, where, f"unknown key(s) {sorted(unknown)}")
    if "frequencies" not in prof:
        raise ScenarioError(source, f"{where}.frequencies", "missing")
    freqs = _numbers(prof["frequencies"], f"{where}.frequencies", source)
    for k, w in enumerate(freqs):
        if not w > 0 or w in freqs[:k]:
            raise ScenarioError(source, f"{where}.frequencies[{k}]",
                                f"{w!r} must be > 0 (rad/s) and appear once")
    zeros = [0.0] * len(freqs)
    sin = _numbers(prof.get("sin", zeros), f"{where}.sin", source, len(freqs))
    cos = _numbers(prof.get("cos", zeros), f"{where}.cos", source, len(freqs))
    return tuple(zip(freqs, sin, cos)) or None


def parse_failures(spec, actuators: Sequence[int], source: str = "<memory>",
                   field: str = "failures") -> list:
    """Validate a scenario's failure list and return :class:`FailureEvent` objects.

    Parameters
    ----------
    spec : list of dict or None
        Each entry has ``joint`` and ``actuator`` (1-based), ``time`` (s), optional ``mode``
        (default ``"stuck"``), for ``stuck`` ``value`` (N m), for ``weak`` ``factor`` and
        for the constant modes an optional ``profile`` (:func:`parse_profile`).
    actuators : sequence of int
        ``(m_1, ..., m_n)`` of the robot.
    source, field : str
        Scenario file and field path, used in error messages.

    Returns
    -------
    list of FailureEvent
        Sorted by time (stable).

    Raises
    ------
    ScenarioError
        Malformed entry, unknown joint/actuator, duplicate actuator, or more than ``m_i - 1``
        failures on one joint.
    """
    if spec is None:
        return []
    if not isinstance(spec, (list, tuple)):
        raise ScenarioError(source, field, f"expected a list of failure events, got {spec!r}")
    n = len(actuators)
    events, seen = [], set()
    for k, item in enumerate(spec):
        f = f"{field}[{k}]"
        check_event_keys(item, f, source, ("joint", "actuator"), extra=("factor", "profile"))
        joint, act = item["joint"], item["actuator"]
        if not isinstance(joint, int) or not 1 <= joint <= n:
            raise ScenarioError(source, f"{f}.joint", f"{joint!r} is not a joint number 1..{n}")
        m = actuators[joint - 1]
        if not isinstance(act, int) or not 1 <= act <= m:
            raise ScenarioError(source, f"{f}.actuator",
                                f"{act!r} is not an actuator of joint {joint} (1..{m})")
        time, mode, value = event_timing(item, f, source, FAILURE_MODES)
        factor = event_factor(item, f, source, mode)
        profile = parse_profile(item, f, source, mode)
        if (joint, act) in seen:
            raise ScenarioError(source, f, f"actuator ({joint}, {act}) fails twice")
        seen.add((joint, act))
        events.append(FailureEvent(joint, act, time, mode, value, factor, profile))
    check_admissible(events, actuators, source, field)
    return sorted(events, key=lambda e: e.time)


class FailureInjector:
    """Turns commanded actuator torques into the torques actually applied.

    Parameters
    ----------
    events : sequence of FailureEvent
    actuators : sequence of int
        ``(m_1, ..., m_n)``.

    Notes
    -----
    The integrator calls :meth:`activate` at the start of every integration segment (segments
    are split at failure instants), passing the torques applied during the previous segment so
    that ``lock`` can freeze them, and then :meth:`apply` to get the applied torques. With a
    failure ``profile`` (:attr:`time_varying`) the applied torque depends on the time too:
    :meth:`apply` takes it (default the last activation time).
    """

    def __init__(self, events: Sequence[FailureEvent], actuators: Sequence[int]):
        self.actuators = tuple(int(m) for m in actuators)
        self.events = sorted(events, key=lambda e: e.time)
        check_admissible(self.events, self.actuators)
        self.n_act = sum(self.actuators)
        self.reset()

    def reset(self) -> None:
        """Back to all healthy (before time 0)."""
        self.failed = np.zeros(self.n_act, dtype=bool)
        self.stuck = np.zeros(self.n_act)
        self.gain = np.ones(self.n_act)
        self._next = 0
        self._t = 0.0
        self._profiles = []  # (actuator, omega (K,), sin (K,), cos (K,)) of failed ones

    @property
    def time_varying(self) -> bool:
        """Whether some event carries a ``profile`` (the applied torque then varies in time)."""
        return any(e.profile for e in self.events)

    def oscillation(self, t: float) -> np.ndarray:
        """``(M,)`` the profiles' part of the failed torques at time ``t`` (s), N m | N."""
        out = np.zeros(self.n_act)
        for k, w, a, b in self._profiles:
            out[k] = np.sum(a * np.sin(w * t) + b * np.cos(w * t))
        return out

    @property
    def times(self) -> list:
        """Distinct failure instants, increasing (s)."""
        return sorted({e.time for e in self.events})

    def activate(self, t: float, previous: Optional[np.ndarray], command: np.ndarray,
                 tol: float = 1e-12) -> bool:
        """Fail every actuator whose failure time is ``<= t + tol``.

        Parameters
        ----------
        t : float
            Current time (s).
        previous : (M,) ndarray or None
            Torques applied just before ``t`` (``None`` at the very start).
        command : (M,) ndarray
            Torques commanded now (used by ``lock`` when ``previous`` is ``None``).
        tol : float
            Time tolerance (s).

        Returns
        -------
        bool
            Whether any actuator failed in this call.
        """
        changed = False
        while self._next < len(self.events) and self.events[self._next].time <= t + tol:
            ev = self.events[self._next]
            k = actuator_index(self.actuators, ev.joint, ev.actuator)
            self._next += 1
            changed = True
            if ev.mode == "weak":
                self.gain[k] = float(ev.factor)
                continue
            if ev.mode == "stuck":
                val = ev.value
            elif ev.mode == "float":
                val = 0.0
            else:
                val = (previous if previous is not None else command)[k]
            self.failed[k] = True
            self.stuck[k] = float(val)
            if ev.profile:
                w, a, b = (np.array(x, dtype=float) for x in zip(*ev.profile))
                self._profiles.append((k, w, a, b))
        self._t = float(t)
        return changed

    def next_time(self, after: float, tol: float = 1e-12) -> float:
        """First pending failure instant strictly after ``after`` (``inf`` if none)."""
        for ev in self.events[self._next:]:
            if ev.time > after + tol:
                return ev.time
        return np.inf

    def apply(self, command: np.ndarray, t: Optional[float] = None) -> np.ndarray:
        """Applied torques ``(M,)``: the command for healthy actuators, ``gain * command`` for
        weak ones, the stuck value (plus its profile at ``t``, default the last activation
        time, s) for failed ones."""
        stuck = self.stuck
        if self._profiles:
            stuck = stuck + self.oscillation(self._t if t is None else t)
        return np.where(self.failed, stuck, self.gain * np.asarray(command, dtype=float))
