"""The ``arm`` model kind: one manipulator under the concurrent controller.

Modules
-------
scenario  the single-arm scenario YAML schema (on :mod:`simulate.scenario_fields`)
plant     ``Dynamics``/``Regressor`` protocols, the joint-space plant, backend adapters
mujoco_plant  MuJoCo as the plant: the robot's MJCF/URDF file or its DH chain, payload bodies
loop      :class:`ArmRecorder` on :func:`simulate.loop.sampled_loop`; ``simulate``, ``SimResult``
run       one scenario end to end (adaptive and fixed runs, ``metrics.json``, summary table)
plots     PNG figures of a run

The controller side of the kind is in :mod:`simulate` itself (``controllers``, ``gains``,
``robots``, ``lyapunov``, ``fastloop``, ``sweep``); its campaign is
:mod:`simulate.campaign.concurrent`.
"""
