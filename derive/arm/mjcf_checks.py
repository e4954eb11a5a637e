"""What an MJCF model may not do to the chain, for :mod:`derive.arm.mjcf` (docs/mjcf.md).

The derived model is ``tau = D(q) qdd + C(q, qd) qd + g(q)`` plus, per joint, rotor inertia,
viscous and Coulomb friction. MuJoCo can add forces that do not fit it; each is refused with
one error naming the file and the element rather than dropped:

- joint stiffness (a spring towards ``springref``), and nonlinear stiffness or damping (more
  than one coefficient, MuJoCo's ``jnt_stiffnesspoly``, ``dof_dampingpoly``);
- gravity compensation (``gravcomp``) of a body moved by the chain;
- fluid forces (``<option density|viscosity>`` above zero);
- tendons with a chain joint among their joints, or with sites on bodies that move relative to
  each other along the chain; equality constraints on chain joints, or welding/connecting
  bodies that move relative to each other (a closed loop);
- actuators that act through a site (also a slider-crank's) or a body moved by the chain (not
  per joint).

Couplings among locked joints (a gripper's fingers tied by a tendon or an equality) are fine:
those joints do not move in the model. ``groups`` maps each body id to the link it is merged
into (``-1`` for the fixed base, ``None`` for bodies that are not part of the arm).
"""

from __future__ import annotations

import numpy as np

from derive.arm.mjcf_model import MjcfTree

__all__ = ["check_chain_joint", "check_gravcomp", "check_options", "check_couplings"]

_WRAP_JOINT, _WRAP_SITE = 1, 3
_TRN_SLIDER_CRANK, _TRN_SITE, _TRN_BODY = 2, 4, 5
_EQ_CONNECT, _EQ_WELD, _EQ_JOINT, _EQ_TENDON = 0, 1, 2, 3
_OBJ_BODY, _OBJ_SITE = 1, 6


def check_chain_joint(tree: MjcfTree, j: int) -> None:
    """Refuse stiffness and nonlinear stiffness or damping on chain joint ``j``."""
    m, name = tree.m, tree.joint_names[j]
    dof = int(m.jnt_dofadr[j])
    if float(m.jnt_stiffness[j]) != 0.0:
        raise tree.error("joint", name, f"joint {name!r} has stiffness "
                         f"{float(m.jnt_stiffness[j]):g} (a spring towards springref); joint "
                         "springs are not part of the derived model: set stiffness to 0")
    for attr, what, idx in (("jnt_stiffnesspoly", "stiffness", j),
                            ("dof_dampingpoly", "damping", dof)):
        values = getattr(m, attr, None)  # the higher coefficients of stiffness/damping="a b"
        if values is not None and np.any(np.asarray(values[idx]) != 0):
            raise tree.error("joint", name, f"joint {name!r} has a nonlinear {what} "
                             f"(higher coefficients {np.asarray(values[idx]).tolist()}, "
                             f"{attr}); only linear damping (viscous friction) and no "
                             "stiffness are part of the derived model: give one value")


def check_gravcomp(tree: MjcfTree, groups: dict) -> None:
    """Refuse ``gravcomp`` on any body merged into a moving link."""
    for b, group in groups.items():
        if group is not None and group >= 0 and float(tree.m.body_gravcomp[b]) != 0.0:
            name = tree.body_names[b]
            raise tree.error("body", name, f"body {name!r} has gravcomp "
                             f"{float(tree.m.body_gravcomp[b]):g}; gravity compensation is "
                             "not part of the derived model (its g(q) is the full gravity "
                             "torque): remove gravcomp")


def check_options(tree: MjcfTree) -> None:
    """Refuse fluid forces (``<option density viscosity>``)."""
    opt = tree.m.opt
    for attr in ("density", "viscosity"):
        if float(getattr(opt, attr)) > 0:
            raise tree.error("option", attr, f"<option {attr}=\"{float(getattr(opt, attr)):g}\">"
                             " adds fluid forces, which the derived model does not have: set "
                             f"{attr} to 0")


def _moving_apart(groups: dict, bodies) -> bool:
    """Whether ``bodies`` touch the arm and do not all belong to one link group."""
    seen = {groups.get(b) for b in bodies}
    return len(seen) > 1 and any(g is not None for g in seen)


def _check_tendons(tree: MjcfTree, chain: set, groups: dict) -> None:
    m = tree.m
    for t in range(m.ntendon):
        wraps = range(int(m.tendon_adr[t]), int(m.tendon_adr[t]) + int(m.tendon_num[t]))
        joints = [int(m.wrap_objid[w]) for w in wraps if int(m.wrap_type[w]) == _WRAP_JOINT]
        sites = [int(m.wrap_objid[w]) for w in wraps if int(m.wrap_type[w]) == _WRAP_SITE]
        coupled = [tree.joint_names[j] for j in joints if j in chain]
        name = tree.tendon_names[t]
        if coupled:
            raise tree.error("tendon", name, f"tendon {name!r} couples chain joint(s) "
                             f"{', '.join(coupled)}; a tendon on the chain is not part of the "
                             "derived model (a tendon between locked joints, such as a "
                             "gripper's fingers, is fine)")
        if _moving_apart(groups, [int(m.site_bodyid[s]) for s in sites]):
            raise tree.error("tendon", name, f"spatial tendon {name!r} runs between bodies "
                             "that move relative to each other along the chain; it is not "
                             "part of the derived model")


def _check_equalities(tree: MjcfTree, chain: set, groups: dict) -> None:
    m = tree.m
    for e in range(m.neq):
        if not bool(m.eq_active0[e]):
            continue
        kind, objs = int(m.eq_type[e]), (int(m.eq_obj1id[e]), int(m.eq_obj2id[e]))
        name = tree.equality_names[e]
        if kind == _EQ_JOINT and any(j in chain for j in objs):
            raise tree.error("equality", name, f"joint equality {name!r} couples chain joint "
                             f"{', '.join(tree.joint_names[j] for j in objs if j in chain)}; "
                             "coupled joints are not part of the derived model")
        if kind in (_EQ_CONNECT, _EQ_WELD):
            bodies = objs
            if int(m.eq_objtype[e]) == _OBJ_SITE:
                bodies = tuple(int(m.site_bodyid[s]) for s in objs if s >= 0)
            bodies = [b if b >= 0 else 0 for b in bodies]
            if _moving_apart(groups, bodies):
                raise tree.error("equality", name, f"equality {name!r} connects bodies that "
                                 "move relative to each other along the chain (a closed "
                                 "loop); only serial chains can be derived")


def _check_actuators(tree: MjcfTree, groups: dict) -> None:
    m = tree.m
    for a in range(m.nu):
        kind, target = int(m.actuator_trntype[a]), int(m.actuator_trnid[a][0])
        body = {_TRN_SITE: lambda: int(m.site_bodyid[target]),
                _TRN_SLIDER_CRANK: lambda: int(m.site_bodyid[target]),
                _TRN_BODY: lambda: target}.get(kind, lambda: None)()
        group = groups.get(body) if body is not None else None
        if group is not None and group >= 0:
            name = tree.actuator_names[a]
            raise tree.error("actuator", name, f"actuator {name!r} acts through a site or body "
                             "moved by the chain; only actuators on a joint (or a tendon off "
                             "the chain) can be mapped to joint torques")


def check_couplings(tree: MjcfTree, chain: set, groups: dict) -> None:
    """Refuse tendons, equalities and actuators that couple the chain (module docstring).

    Parameters
    ----------
    tree : MjcfTree
    chain : set of int
        Joint ids on the chain.
    groups : dict of int to int or None
        Body id -> link index it is merged into (-1: the fixed base; missing or None: not part
        of the arm).
    """
    _check_tendons(tree, chain, groups)
    _check_equalities(tree, chain, groups)
    _check_actuators(tree, groups)
