"""The ``system`` model kind: several arms holding one object, the cooperative controller.

Modules
-------
scenario  the cooperative scenario YAML schema (on :mod:`simulate.scenario_fields`)
plant     task-space and closed-chain plants, actuator failures (``CoopFailure``, injector)
mujoco_plant  MuJoCo as the plant: the arms, the object a free body, welded grasps
package   the system's generated package, found or generated into a cache
setup     the system, the controller of either implementation (generated, oracle), the run's
          parts (``build_coop``, ``CoopSetup``)
loop      :class:`SystemRecorder` on :func:`simulate.loop.sampled_loop`; ``simulate_coop``
metrics   figures of merit per task coordinate (``coop_metrics``)
run       one scenario end to end (``run_coop_scenario``, ``coop_summary``)
plots     PNG figures of a run

Its campaign is :mod:`simulate.campaign.cooperative`; its command line is
:mod:`simulate.cli`.
"""
