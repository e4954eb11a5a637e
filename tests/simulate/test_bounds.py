"""Projection boxes from a physical set (docs/controller_defaults.md): a payload bound, an
uncertainty of the nominal link parameters, friction from the effort limits; and the split of
a joint's effort over its actuators in the saturation and the offset boxes."""

from pathlib import Path

import numpy as np
import pytest

from derive.arm import load_description
from derive.sources import LoadOptions
from runtime.concurrent_gains import actuator_limits, default_bounds, payload_bound

UR5 = Path(__file__).resolve().parents[1] / "data" / "urdf_ros" / "ur5_style.urdf"
_GROUPS = (("m",), ("mx", "my", "mz"), ("Ixx", "Ixy", "Iyy", "Ixz", "Iyz", "Izz"))


def _former_pinned(theta, names):
    """The parameters the former rule held at [0, 0]: every entry of their group in their
    link nominally zero."""
    kind = [s.rsplit("_", 1)[0] for s in names]
    link = [s.rsplit("_", 1)[1] for s in names]
    out = []
    for k, name in enumerate(names):
        group = next((g for g in _GROUPS if kind[k] in g), (kind[k],))
        if all(theta[j] == 0 for j in range(theta.size) if kind[j] in group
               and link[j] == link[k]):
            out.append(name)
    return out


def _ur5():
    desc = load_description(UR5, LoadOptions(tip="tool0"))
    return desc, desc.standard_params(), desc.param_names()


def test_ur5_parameters_the_former_rule_pinned_now_move():
    desc, theta, names = _ur5()
    pinned = _former_pinned(theta, names)
    assert {"mx_1", "my_1", "mz_1", "mx_6", "fv_1", "fc_6"} <= set(pinned)
    assert len(pinned) == 18
    effort = [j.limits.get("effort") for j in desc.joints]
    b = default_bounds(theta, names, desc.actuators, np.ones(desc.n), effort,
                       payload={"mass_max": 5.0, "reach": 0.85})
    lo, hi = map(np.asarray, b["theta_bounds"])
    assert np.all(hi > lo)
    at = [names.index(nm) for nm in pinned]
    assert np.all(hi[at] - lo[at] > 0)
    # a payload's first moment is among them: within M r = 4.25 kg m either way, plus the
    # last link's own mass, its centre of mass within 10 % of its radius of gyration
    k, m6 = names.index("mx_6"), theta[names.index("m_6")]
    rho6 = np.sqrt(max(theta[names.index(f"{a}_6")] for a in ("Ixx", "Iyy", "Izz")) / m6)
    own = 1.3 * m6 * 0.1 * rho6
    assert lo[k] == pytest.approx(-4.25 - own) and hi[k] == pytest.approx(4.25 + own)
    # a link without payload: its own share only (UR5's link 1 first moments, nominally 0)
    m1 = theta[names.index("m_1")]
    rho1 = np.sqrt(max(theta[names.index(f"{a}_1")] for a in ("Ixx", "Iyy", "Izz")) / m1)
    assert hi[names.index("my_1")] == pytest.approx(1.3 * m1 * 0.1 * rho1)
    # friction within 10 % of the joint's effort (150 N m at joint 1)
    assert hi[names.index("fc_1")] == pytest.approx(15.0) and lo[names.index("fc_1")] == 0


def test_boxes_contain_the_nominal_values_and_every_ideal_share():
    _, theta, names = _ur5()
    b = default_bounds(theta, names, [2] * 6, np.ones(6), [150.0] * 3 + [28.0] * 3,
                       payload={"mass_max": 5.0, "reach": 0.85})
    lo, hi = map(np.asarray, b["theta_bounds"])
    for share in (theta, theta / 2):
        assert np.all(lo <= share) and np.all(share <= hi)


def test_payload_and_uncertainty_are_honoured():
    _, theta, names = _ur5()
    kw = dict(actuators=[1] * 6, torque_scale=np.ones(6), effort=[150.0] * 6)
    small = default_bounds(theta, names, payload={"mass_max": 1.0, "reach": 0.5}, **kw)
    large = default_bounds(theta, names, payload={"mass_max": 3.0, "reach": 0.5}, **kw)
    k, i = names.index("mx_6"), names.index("Ixx_6")
    assert large["theta_bounds"][1][k] - small["theta_bounds"][1][k] == pytest.approx(1.0)
    assert large["theta_bounds"][1][i] - small["theta_bounds"][1][i] == pytest.approx(0.5)
    # the payload sits on the last link only: the other links' boxes do not move
    j = names.index("mx_3")
    assert large["theta_bounds"][1][j] == small["theta_bounds"][1][j]
    m = names.index("m_2")
    tight = default_bounds(theta, names, uncertainty=0.0, com=0.0,
                           payload={"mass_max": 0.0, "reach": 0.5}, **kw)
    wide = default_bounds(theta, names, uncertainty=1.0,
                          payload={"mass_max": 0.0, "reach": 0.5}, **kw)
    assert tight["theta_bounds"][1][m] == pytest.approx(theta[m])
    assert wide["theta_bounds"][1][m] == pytest.approx(2 * theta[m])
    assert tight["theta_bounds"][1][names.index("mx_2")] == pytest.approx(
        max(theta[names.index("mx_2")], 0.0))  # no uncertainty, no payload: nominal only
    assert wide["theta_bounds"][1][names.index("Ixy_2")] > 0  # the centre of mass: com


def test_the_payload_bound_is_what_the_weakest_loaded_joint_holds():
    # joint 1 vertical (no lever), joint 2 holds 100 - 40 N m at 9.81 x 2 m, joint 3 30 - 5
    # at 9.81 x 0.5 m: joint 2 is the weakest
    mass, reach = payload_bound([200.0, 100.0, 30.0], [0.0, 40.0, 5.0],
                                [0.0, 9.81 * 2.0, 9.81 * 0.5], 9.81)
    assert mass == pytest.approx(60.0 / (9.81 * 2.0))
    assert reach == pytest.approx(2.0)
    # a stated mass wins
    assert payload_bound([1.0] * 3, [0.0] * 3, [1.0] * 3, 9.81, {"mass_max": 2.5})[0] == 2.5


def test_the_joint_effort_is_split_and_the_offset_box_is_the_other_actuators():
    lim = actuator_limits([2, 1, 3], [40.0, 12.0, None], [None, None, None])
    assert lim[:3].tolist() == [20.0, 20.0, 12.0] and np.all(np.isinf(lim[3:]))
    assert actuator_limits([2], [40.0], [[30.0, 10.0]]).tolist() == [30.0, 10.0]
    with pytest.raises(ValueError):
        actuator_limits([2], [40.0], [[30.0]])
    theta = np.ones(20)
    names = [f"{k}_{i}" for i in (1, 2) for k in ("m", "mx", "my", "mz", "Ixx", "Ixy", "Iyy",
                                                  "Ixz", "Iyz", "Izz")]
    b = default_bounds(theta, names, [2, 1], [5.0, 5.0], [None, 12.0], [[30.0, 10.0], None])
    assert b["p_bounds"][1] == [10.0, 30.0, 12.0]


def test_planar3_states_no_limit_so_no_payload_and_no_pinned_parameter():
    from simulate.gains import robot_defaults
    from simulate.robots import load_robot

    d = robot_defaults(load_robot("planar3"), 1e-3)
    lo, hi = map(np.asarray, d["theta_bounds"])
    pay = d["rule"]["payload"]
    assert pay["mass_max"] is None and pay["arm_reach"] == pytest.approx(2.4)  # l1 + l2 + l3
    assert np.all(hi > lo)


def test_panda_derives_its_payload_from_its_effort_limits():
    from simulate.gains import robot_defaults
    from simulate.robots import load_robot

    pay = robot_defaults(load_robot("panda"), 1e-3, actuators=(2,) * 7)["rule"]["payload"]
    assert 3.0 < pay["mass_max"] < 8.0  # Franka states 3 kg; 87 N m at 0.8 m holds more
    assert 0.7 < pay["arm_reach"] < 0.9
