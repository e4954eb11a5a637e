"""Closed-loop simulation of adaptive actuator-failure compensation, for two model kinds.

``arm`` (:mod:`simulate.arm`): one concurrently actuated manipulator (several actuators per
joint) under the concurrent controller. ``system`` (:mod:`simulate.system`): several arms
holding one object under the cooperative controller. Either controller has two
implementations: ``generated`` (the generated package, compiled C) and ``oracle`` (the
independent numpy reference in ``reference/``).

Modules and folders
-------------------
arm              the single arm: scenario, plant, loop recorder, run, plots
system           the cooperating system: scenario, plant, package, setup, loop recorder,
                 metrics, run, plots
campaign         failure campaigns on Dask for either kind: spec, shipping, store, engine,
                 report, and the kinds ``concurrent`` and ``cooperative``
cli              ``python -m simulate run|campaign ROBOT`` (all argument parsing)
loop             the sampled-loop skeleton of both kinds (RK4, zero-order hold, failures)
scenario_fields  the scenario field reader of both kinds
errors           ``ScenarioError``
failures         failure events (stuck, lock, float), admissibility, injection
noise            measurement noise
trajectories     sums of sines, CSV splines
metrics          figures of merit (``metrics.json``) and their shared pieces
controllers      single arm: the concurrent controller's builder (either implementation),
                 ``FixedController``
gains            single arm: the controller options of a run (robot defaults, scenario)
robots           single arm: where the plant and regressor come from (generated, model,
                 reference)
lyapunov         single arm: ``V(t)`` (4.7) and the ideal estimates after failures
fastloop         single arm: the closed loop in C with the generated controller, long runs
sweep            single arm: robustness sweep and long noisy runs
"""

from .arm.loop import SimResult, simulate
from .arm.plant import Dynamics, Plant, Regressor
from .controllers import FixedController, NumpyConcurrentController
from .errors import ScenarioError
from .failures import FailureEvent, FailureInjector, parse_failures
from .loop import rk4_step

__all__ = ["NumpyConcurrentController", "FixedController", "ScenarioError", "FailureEvent",
           "FailureInjector", "parse_failures", "SimResult", "simulate", "rk4_step", "Plant",
           "Dynamics", "Regressor"]
