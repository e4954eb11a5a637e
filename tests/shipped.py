"""Names of the robots and cooperating systems shipped in robots/.

Robots: every YAML description, bare URDF and MJCF file there; systems: the YAML files with an ``arms``
list (a system file is recognised by that key, read here without the project's loaders).
"""

from pathlib import Path

import yaml

ROBOTS_DIR = Path(__file__).resolve().parents[1] / "robots"


def _is_system(path: Path) -> bool:
    doc = yaml.safe_load(path.read_text())
    return isinstance(doc, dict) and "arms" in doc


SHIPPED_SYSTEMS = sorted(p.stem for p in ROBOTS_DIR.glob("*.yaml") if _is_system(p))
SHIPPED_ROBOTS = sorted(({p.stem for p in ROBOTS_DIR.glob("*.yaml")}
                         | {p.stem for p in ROBOTS_DIR.glob("*.urdf")}
                         | {p.stem for p in ROBOTS_DIR.glob("*.xml")}) - set(SHIPPED_SYSTEMS))
