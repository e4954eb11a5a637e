"""An independent numeric reading of URDF files, for checking derive/arm/urdf.py.

Shares no code with derive/: the XML is read with ``xml.etree``, transforms and inertias are
built with numpy from the raw numbers (no angle snapping, no sympy), and the result is a
:class:`reference.chain.NumericChain`, on which the numeric reference (``reference.spatial``)
computes D, C, g, tau and the Slotine-Li torques. The rules are those of docs/urdf.md: link
``i`` frame is the child frame of moving joint ``i``; fixed joints are folded into the next
joint origin; everything hanging off moving link ``i`` (fixed joints, and moving joints off the
chain, at 0) is rigidly part of body ``i``; links before the first moving joint are the base;
``<dynamics damping friction>`` are the viscous and Coulomb coefficients where written.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET

import numpy as np

from reference.chain import NumericChain

__all__ = ["read_urdf_chain"]


def _floats(text, default):
    return np.array([float(v) for v in text.split()]) if text else np.array(default, float)


def _rpy(r, p, y):
    cr, sr, cp, sp_, cy, sy = np.cos(r), np.sin(r), np.cos(p), np.sin(p), np.cos(y), np.sin(y)
    Rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    Ry = np.array([[cp, 0, sp_], [0, 1, 0], [-sp_, 0, cp]])
    Rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    return Rz @ Ry @ Rx


def _origin(el):
    T = np.eye(4)
    o = el.find("origin") if el is not None else None
    if o is not None:
        T[:3, :3] = _rpy(*_floats(o.get("rpy"), (0, 0, 0)))
        T[:3, 3] = _floats(o.get("xyz"), (0, 0, 0))
    return T


def _link_params(link, T):
    """10 standard parameters of ``link`` expressed in the frame where ``link`` sits at ``T``."""
    inertial = link.find("inertial")
    if inertial is None:
        return np.zeros(10)
    m = float(inertial.find("mass").get("value"))
    To = T @ _origin(inertial)
    a = inertial.find("inertia").attrib
    g = {k: float(a.get(k, 0.0)) for k in ("ixx", "ixy", "ixz", "iyy", "iyz", "izz")}
    Ic = np.array([[g["ixx"], g["ixy"], g["ixz"]], [g["ixy"], g["iyy"], g["iyz"]],
                   [g["ixz"], g["iyz"], g["izz"]]])
    R, c = To[:3, :3], To[:3, 3]
    Io = R @ Ic @ R.T + m * (c @ c * np.eye(3) - np.outer(c, c))
    h = m * c
    return np.array([m, h[0], h[1], h[2], Io[0, 0], Io[0, 1], Io[1, 1], Io[0, 2], Io[1, 2],
                     Io[2, 2]])


def read_urdf_chain(xml_text: str, base: str, tip: str, friction: bool = True,
                    gravity=(0.0, 0.0, -9.81)) -> NumericChain:
    """NumericChain of the chain ``base`` -> ``tip`` of a URDF document.

    Parameters
    ----------
    xml_text : str
        The URDF (xacro files expanded beforehand).
    base, tip : str
        Link names.
    friction : bool
        Read ``<dynamics>`` as viscous (``fv``) and Coulomb (``fc``) coefficients.
    """
    root = ET.fromstring(xml_text)
    links = {l.get("name"): l for l in root.findall("link")}
    joints = root.findall("joint")
    parent_joint = {j.find("child").get("link"): j for j in joints}
    children = {name: [] for name in links}
    for j in joints:
        children[j.find("parent").get("link")].append(j)
    path, link = [], tip
    while link != base:
        j = parent_joint[link]
        path.append(j)
        link = j.find("parent").get("link")
    path.reverse()
    on_path = {j.get("name") for j in path}

    def body(name, T):
        total = _link_params(links[name], T)
        for j in children[name]:
            if j.get("name") not in on_path:
                total = total + body(j.find("child").get("link"), T @ _origin(j))
        return total

    pre, axes, revolute, params, extras, theta_extras = [], [], [], [], [], []
    X = np.eye(4)
    for j in path:
        T = X @ _origin(j)
        if j.get("type") == "fixed":
            X = T
            if params:  # rigidly part of the current body
                params[-1] = params[-1] + _link_params(links[j.find("child").get("link")], X)
                for k in children[j.find("child").get("link")]:
                    if k.get("name") not in on_path:
                        params[-1] = params[-1] + body(k.find("child").get("link"),
                                                       X @ _origin(k))
            continue
        pre.append(T)
        ax = _floats(j.find("axis").get("xyz") if j.find("axis") is not None else None,
                     (1, 0, 0))
        axes.append(ax / np.linalg.norm(ax))
        revolute.append(j.get("type") in ("revolute", "continuous"))
        X = np.eye(4)
        params.append(body(j.find("child").get("link"), X))
        kinds, values = [], []
        dyn = j.find("dynamics")
        if friction and dyn is not None:
            for attr, kind in (("damping", "fv"), ("friction", "fc")):
                if dyn.get(attr) is not None:
                    kinds.append(kind)
                    values.append(float(dyn.get(attr)))
        extras.append(tuple(kinds))
        theta_extras.extend(values)
    n = len(pre)
    return NumericChain(
        n=n, pre=np.array(pre), axis=np.array(axes), post=np.array([np.eye(4)] * n),
        revolute=np.array(revolute, dtype=bool), base=np.eye(4), tool=X,
        gravity=np.asarray(gravity, float), extras=tuple(extras),
        theta0=np.concatenate([np.concatenate(params), np.array(theta_extras, float)]))
