"""``--write-urdf``: a copy of a URDF robot's description with the identified inertials.

The identified body ``i`` is everything the description merged into link ``i`` (the child
link of moving joint ``i`` and the links hanging off it by fixed joints or by joints off the
chain, locked), expressed in the child link's frame (docs/urdf.md). The copy gives that child
link one ``<inertial>``: mass ``m``, centre of mass ``c = h / m`` as its origin (``rpy`` zero)
and the inertia about the centre of mass ``Ī − m (cᵀc 1 − c cᵀ)``; the merged links lose
theirs, so that reading the copy back gives the identified parameters. Friction and rotor
inertias stay where the description had them (the YAML wrapper).
"""

from __future__ import annotations

import json
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

from .errors import IdentifyError

__all__ = ["write_urdf", "source_urdf", "ROBOTS_DIR"]

#: Where robot names are looked up (the project's ``robots/``).
ROBOTS_DIR = Path(__file__).resolve().parents[1] / "robots"


def source_urdf(pkg) -> Path:
    """The URDF file a package was generated from (directly or through a YAML wrapper's
    ``urdf:``) in ``robots/``."""
    import yaml

    meta = json.loads((Path(pkg.__file__).parent / "params.json").read_text(encoding="utf-8"))
    src = ROBOTS_DIR / str(meta.get("source", ""))
    if src.suffix in (".yaml", ".yml") and src.is_file():
        wrapper = yaml.safe_load(src.read_text(encoding="utf-8")) or {}
        if isinstance(wrapper, dict) and "urdf" in wrapper:
            src = (src.parent / str(wrapper["urdf"])).resolve()
    if src.suffix != ".urdf" or not src.is_file():
        raise IdentifyError(meta.get("source", pkg.ROBOT), "urdf", "--write-urdf needs a "
                            f"robot described by a URDF file under {ROBOTS_DIR}; {pkg.ROBOT} "
                            f"comes from {meta.get('source')!r}")
    return src


def _inertial(params) -> ET.Element:
    m, h = float(params[0]), np.asarray(params[1:4], dtype=float)
    ixx, ixy, iyy, ixz, iyz, izz = (float(v) for v in params[4:10])
    I_o = np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]])
    c = h / m if m > 0 else np.zeros(3)
    I_c = I_o - m * (c @ c * np.eye(3) - np.outer(c, c))
    el = ET.Element("inertial")
    ET.SubElement(el, "origin", xyz=" ".join(repr(float(x)) for x in c), rpy="0 0 0")
    ET.SubElement(el, "mass", value=repr(m))
    ET.SubElement(el, "inertia", ixx=repr(float(I_c[0, 0])), ixy=repr(float(I_c[0, 1])),
                  ixz=repr(float(I_c[0, 2])),
                  iyy=repr(float(I_c[1, 1])), iyz=repr(float(I_c[1, 2])),
                  izz=repr(float(I_c[2, 2])))
    el.tail = "\n    "
    return el


def _groups(root, chain: list) -> dict:
    """Per chain joint, the links of its body: its child and what hangs off it by joints
    that are not on the chain."""
    children: dict = {}
    child_of = {}
    for j in root.findall("joint"):
        parent, child = j.find("parent").get("link"), j.find("child").get("link")
        children.setdefault(parent, []).append((j.get("name"), child))
        child_of[j.get("name")] = child
    groups = {}
    for name in chain:
        if name not in child_of:
            raise IdentifyError("<urdf>", name, "joint of the package not in the URDF")
        todo, links = [child_of[name]], []
        while todo:
            link = todo.pop()
            links.append(link)
            todo += [c for jn, c in children.get(link, []) if jn not in chain]
        groups[name] = links
    return groups


def write_urdf(out: Path, pkg, theta) -> str:
    """Write ``<robot>_identified.urdf`` into ``out``; returns its file name.

    Parameters
    ----------
    out : pathlib.Path
    pkg : module
        The generated package (its ``JOINT_NAMES`` are the URDF's moving chain joints).
    theta : (p,) array_like
        Identified standard parameters (physically consistent).
    """
    src = source_urdf(pkg)
    tree = ET.parse(src)
    root = tree.getroot()
    links = {el.get("name"): el for el in root.findall("link")}
    theta = np.asarray(theta, dtype=float)
    chain = list(pkg.JOINT_NAMES)
    for i, group in enumerate(_groups(root, chain).values()):
        for name in group:
            for old in links[name].findall("inertial"):
                links[name].remove(old)
        links[group[0]].insert(0, _inertial(theta[10 * i:10 * i + 10]))
    root.insert(0, ET.Comment(" link inertials identified by python -m identify fit "))
    name = f"{pkg.ROBOT}_identified.urdf"
    tree.write(Path(out) / name, encoding="utf-8", xml_declaration=True)
    return name
