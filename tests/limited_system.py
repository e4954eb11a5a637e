"""A cooperating system whose arms state effort and velocity limits (the shipped ones state
none): dual_planar3 with planar3 arms of one actuator per joint, written into a directory."""

from __future__ import annotations

from pathlib import Path

import yaml

__all__ = ["limited_system", "EFFORT", "PER_ACTUATOR", "VELOCITY"]

ROBOTS = Path(__file__).resolve().parents[1] / "robots"
#: The limits of the arm's joints (N m, rad/s; ``None``: none stated): joint 1 with a
#: per-actuator limit below its effort, joint 2 with an effort limit only, joint 3 with none
#: (the protective rule applies); 2 rad/s on every joint, which the dual_planar3 start 3 cm
#: off the reference exceeds without the velocity-limited error (3.65 rad/s).
EFFORT = [120.0, 60.0, None]
PER_ACTUATOR = [[100.0], None, None]
VELOCITY = [2.0, 2.0, 2.0]


def limited_system(root: Path) -> Path:
    """Write the arm ``planar3lim.yaml`` and the system ``dual_planar3lim.yaml`` into ``root``
    (created); returns the system file's path.

    The system is dual_planar3 (geometry, object, seeds) with planar3 arms of one actuator
    per joint and the limits :data:`EFFORT`, :data:`PER_ACTUATOR`, :data:`VELOCITY`.
    """
    arm = yaml.safe_load((ROBOTS / "planar3.yaml").read_text())
    arm["name"] = "planar3lim"
    for j, eff, per, vel in zip(arm["joints"], EFFORT, PER_ACTUATOR, VELOCITY):
        j["actuators"] = 1
        limits = {k: v for k, v in (("effort", eff), ("velocity", vel)) if v is not None}
        if limits:
            j["limits"] = limits
        if per is not None:
            j["actuator_effort"] = per
    root.mkdir(parents=True, exist_ok=True)
    (root / "planar3lim.yaml").write_text(yaml.safe_dump(arm))
    system = yaml.safe_load((ROBOTS / "dual_planar3.yaml").read_text())
    system["name"] = "dual_planar3lim"
    for a in system["arms"]:
        a["robot"] = "planar3lim.yaml"
    path = root / "dual_planar3lim.yaml"
    path.write_text(yaml.safe_dump(system))
    return path
