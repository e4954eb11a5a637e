"""A compiled MuJoCo model read as a kinematic tree, for :mod:`derive.arm.mjcf`.

MuJoCo itself parses and compiles the MJCF file (``mujoco.MjModel.from_xml_path``): defaults
classes, ``childclass``, ``compiler angle``, every orientation form (``quat``, ``euler``,
``axisangle``, ``xyaxes``, ``zaxis``), ``inertiafromgeom`` and includes are resolved there.
This module imports ``mujoco`` lazily, turns compile failures into
:class:`~derive.description.DescriptionError`, and offers the compiled arrays by body and
joint name: parents, children, joints of a body, numeric transforms. Nothing here is sympy.

Frames and units are MuJoCo's: a body's ``body_pos`` (m) and ``body_quat`` (w, x, y, z) place
it in its parent's frame with its joints at their reference positions ``qpos0``; angles in
rad whatever ``compiler angle`` says.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np

from derive.description import DescriptionError

__all__ = ["HINGE", "SLIDE", "BALL", "FREE", "JOINT_TYPES", "import_mujoco", "MjcfTree",
           "quat_matrix", "compile_mjcf"]

FREE, BALL, SLIDE, HINGE = 0, 1, 2, 3
#: The name MuJoCo gives a model without ``<mujoco model>``.
_DEFAULT_MODEL_NAME = "MuJoCo Model"
#: MuJoCo joint type numbers to the words of MJCF.
JOINT_TYPES = {FREE: "free", BALL: "ball", SLIDE: "slide", HINGE: "hinge"}


def import_mujoco(source: str = "command line"):
    """The ``mujoco`` module, or a DescriptionError saying how to install it."""
    try:
        import mujoco
    except ImportError:
        raise DescriptionError(source, "", "reading MJCF files needs the mujoco package, "
                               "which is not installed; install it with "
                               "'pip install mujoco' (or the project's optional group: "
                               "pip install -e '.[mujoco]')") from None
    return mujoco


def quat_matrix(quat) -> np.ndarray:
    """3x3 rotation of a unit quaternion ``(w, x, y, z)`` (MuJoCo's order)."""
    w, x, y, z = (float(v) for v in quat)
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ])


def _compile_message(message: str) -> str:
    """MuJoCo's compiler message in one sentence, missing files said as such."""
    text = " ".join(message.replace("Error:", " ").split())
    missing = re.search(r"(?:opening|open|read) file '([^']+)'", text)
    if missing:
        return (f"file {missing.group(1)!r} referenced by the model (a mesh, height field, "
                "texture or include) was not found; MuJoCo looks for it relative to the model "
                "file and to <compiler meshdir/assetdir> (MuJoCo: " + text + ")")
    return f"MuJoCo cannot compile the model: {text}"


def compile_mjcf(path: Path, source: str):
    """Compile an MJCF file with MuJoCo: the ``mujoco.MjModel``.

    Raises
    ------
    DescriptionError
        When mujoco is missing, the file is unreadable, or MuJoCo rejects it (schema
        violations, missing meshes, ...), with MuJoCo's own message and line.
    """
    mujoco = import_mujoco(source)
    if not Path(path).is_file():
        raise DescriptionError(source, "", f"file {str(path)!r} not found")
    try:
        return mujoco.MjModel.from_xml_path(str(path))
    except Exception as exc:  # mujoco raises ValueError with the compiler's text
        raise DescriptionError(source, "", _compile_message(str(exc))) from None


class MjcfTree:
    """Bodies, joints and sites of a compiled model by name.

    Parameters
    ----------
    model : mujoco.MjModel
    source : str
        The file, named in errors.
    path : path-like, optional
        The file itself, searched for the line of an element named in an error.

    Attributes
    ----------
    body_names, joint_names, site_names, tendon_names, equality_names, actuator_names : list
        Per id; an unnamed element gets its kind and id: ``"body3"``, ``"joint0"``, ...
    children : dict of int to list of int
        Child body ids of each body, in id order (document order).
    model_name : str
        ``<mujoco model>``, ``""`` when the file has none.
    """

    def __init__(self, model, source: str, path=None):
        mujoco = import_mujoco(source)
        self.m, self.source, self.file = model, source, path
        obj = mujoco.mjtObj

        def names(kind, count, word):
            out = []
            for i in range(count):
                name = mujoco.mj_id2name(model, kind, i)
                out.append(name if name else f"{word}{i}")
            return out

        self.body_names = names(obj.mjOBJ_BODY, model.nbody, "body")
        self.body_names[0] = self.body_names[0] or "world"
        self.joint_names = names(obj.mjOBJ_JOINT, model.njnt, "joint")
        self.site_names = names(obj.mjOBJ_SITE, model.nsite, "site")
        self.tendon_names = names(obj.mjOBJ_TENDON, model.ntendon, "tendon")
        self.equality_names = names(obj.mjOBJ_EQUALITY, model.neq, "equality")
        self.actuator_names = names(obj.mjOBJ_ACTUATOR, model.nu, "actuator")
        self.children = {b: [] for b in range(model.nbody)}
        for b in range(1, model.nbody):
            self.children[int(model.body_parentid[b])].append(b)
        self.model_name = bytes(model.names).split(b"\0", 1)[0].decode("utf-8", "replace")
        if self.model_name == _DEFAULT_MODEL_NAME and self._root_get("model") is None:
            self.model_name = ""  # no <mujoco model>: MuJoCo's placeholder is not a name

    def error(self, kind: str, name: str, message: str) -> DescriptionError:
        """DescriptionError about element ``<kind name=...>`` of the file (with its line in
        the main file where it is found there)."""
        return DescriptionError(self.source, f"{kind}[{name}]", message + self._line(kind, name))

    def _root(self):
        """The main file's lxml root element, or ``None`` (no file, or unreadable)."""
        if self.file is None:
            return None
        try:
            from lxml import etree

            return etree.parse(str(self.file), etree.XMLParser(resolve_entities=False,
                                                               no_network=True)).getroot()
        except Exception:  # an unreadable file was reported by MuJoCo already
            return None

    def _root_get(self, attr: str):
        root = self._root()
        return None if root is None else root.get(attr)

    def _line(self, kind: str, name: str) -> str:
        """`` (line N)`` of the named element in the main file, or ``""``."""
        root = self._root()
        where = f"//{kind}" if kind in ("body", "joint", "site") else f"//{kind}/*"
        hits = [] if root is None else root.xpath(f"{where}[@name=$n]", n=name)
        return f" (line {hits[0].sourceline})" if hits else ""

    def body_id(self, name: str):
        """Id of the body called ``name``, or ``None``."""
        return self.body_names.index(name) if name in self.body_names else None

    def joints_of(self, body: int) -> list:
        """Joint ids of ``body``, in the order MuJoCo applies them."""
        start, count = int(self.m.body_jntadr[body]), int(self.m.body_jntnum[body])
        return list(range(start, start + count)) if count > 0 else []

    def subtree(self, body: int) -> list:
        """Body ids of the subtree rooted at ``body``, depth first in document order."""
        out, stack = [], [body]
        while stack:
            b = stack.pop()
            out.append(b)
            stack.extend(reversed(self.children[b]))
        return out

    def has_joints(self, body: int) -> bool:
        """Whether any body of the subtree of ``body`` below it has a joint."""
        return any(self.joints_of(b) for b in self.subtree(body)[1:])

    def path(self, base: int, tip: int) -> list:
        """Body ids from ``base`` (excluded) down to ``tip`` (included); ``None`` if ``tip``
        is not below ``base``."""
        out, b = [], tip
        while b != base:
            if b == 0:
                return None
            out.append(b)
            b = int(self.m.body_parentid[b])
        return out[::-1]

    def body_transform(self, body: int) -> np.ndarray:
        """4x4 parent frame -> body frame with its joints at ``qpos0`` (m)."""
        T = np.eye(4)
        T[:3, :3] = quat_matrix(self.m.body_quat[body])
        T[:3, 3] = self.m.body_pos[body]
        return T

    def site_transform(self, site: int) -> np.ndarray:
        """4x4 body frame -> site frame (m)."""
        T = np.eye(4)
        T[:3, :3] = quat_matrix(self.m.site_quat[site])
        T[:3, 3] = self.m.site_pos[site]
        return T

    def body_params(self, body: int) -> tuple:
        """``(mass (kg), COM (3,) m, inertia about the COM (3, 3) kg m^2)`` in the body frame,
        from ``body_mass``, ``body_ipos``, ``body_iquat`` and the principal ``body_inertia``."""
        R = quat_matrix(self.m.body_iquat[body])
        Ic = R @ np.diag(np.asarray(self.m.body_inertia[body], dtype=float)) @ R.T
        return float(self.m.body_mass[body]), np.array(self.m.body_ipos[body], float), Ic
