"""Names of the robots shipped in robots/ (every YAML description and bare URDF there)."""

from pathlib import Path

ROBOTS_DIR = Path(__file__).resolve().parents[1] / "robots"

SHIPPED_ROBOTS = sorted({p.stem for p in ROBOTS_DIR.glob("*.yaml")}
                        | {p.stem for p in ROBOTS_DIR.glob("*.urdf")})
