"""Closed-loop simulation of concurrently actuated manipulators with actuator failures.

Modules
-------
plant         ``Dynamics``/``Regressor`` protocols, the plant, backend adapters
robots        where a robot's plant and regressor come from (generated, model, reference)
failures      failure events (stuck, lock, float), admissibility, injection
trajectories  sums of sines, CSV splines
controllers   ``NumpyConcurrentController`` (docs/algorithms.md §4-6), ``FixedController``
lyapunov      ``V(t)`` (4.7) and the ideal estimates after failures
integrate     RK4 plant, sampled controller with zero-order hold
fastloop      the same closed loop in C with the generated controller, for long runs
sweep         robustness sweep and long noisy runs of the default controller
metrics       figures of merit (``metrics.json``)
plots         PNG figures
scenario      scenario YAML schema and checks
runner        one scenario end to end
campaign      failure campaigns on Dask: every admissible pattern, results store, report
cooperative   closed-loop runs of cooperating arms (coop_scenario, coop_plant, coop_plots)
coop_package  the generated package of a cooperating system, found or generated into a cache
cli           ``python -m simulate run|campaign ROBOT``
"""

from .controllers import FixedController, NumpyConcurrentController
from .errors import ScenarioError
from .failures import FailureEvent, FailureInjector, parse_failures
from .integrate import SimResult, rk4_step, simulate
from .plant import Dynamics, Plant, Regressor

__all__ = ["NumpyConcurrentController", "FixedController", "ScenarioError", "FailureEvent",
           "FailureInjector", "parse_failures", "SimResult", "simulate", "rk4_step", "Plant",
           "Dynamics", "Regressor"]
