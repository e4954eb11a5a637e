"""Identifications per arm as a cooperating system's start: ``CooperativeController(theta0=
{"arm1": identified.json, ...})`` takes each arm's parameters by name and keeps the object's
(and unidentified arms') description values; mismatched names are refused, named."""

import json

import numpy as np
import pytest

from identify import fit

from .plant import measurements, package


@pytest.fixture(scope="module")
def system(generated_package):
    return package(generated_package, "dual_planar3")


@pytest.fixture(scope="module")
def identified(generated_package, tmp_path_factory):
    arm = package(generated_package, "planar3")
    ident = fit(arm, measurements(arm, seconds=5.0, rate=200.0, noise=0.01), progress=False)
    path = tmp_path_factory.mktemp("coop_ident") / "identified.json"
    rec = ident.as_dict()
    rec["theta"] = (np.asarray(rec["theta"]) * 1.1).tolist()   # told apart from THETA
    path.write_text(json.dumps(rec), encoding="utf-8")
    return path, rec


def _expected(system, rec, arms):
    names, theta = list(system.PARAM_NAMES), np.array(system.THETA, dtype=float)
    for k in arms:
        for s, v in zip(rec["param_names"], rec["theta"]):
            theta[names.index(f"arm{k}_{s}")] = v
    return theta


def test_per_arm_identifications_by_name(system, identified):
    path, rec = identified
    K = np.asarray(system.BASE_MAP)
    for theta0, arms in (({"arm1": path}, [1]), ({2: str(path)}, [2]), ([path, path], [1, 2]),
                         ([None, rec], [2])):
        ctrl = system.CooperativeController(theta0=theta0, dt=1e-3)
        np.testing.assert_allclose(ctrl.theta0, K @ _expected(system, rec, arms), rtol=1e-14)
    # the object keeps the description's parameters
    obj = [k for k, s in enumerate(system.PARAM_NAMES) if s.startswith("obj_")]
    assert _expected(system, rec, [1, 2])[obj] == pytest.approx(np.asarray(system.THETA)[obj])


def test_mismatched_identifications_are_refused(system, identified):
    path, rec = identified
    other = dict(rec, param_names=[s.replace("_3", "_4") for s in rec["param_names"]],
                 robot="other", _source="other/identified.json")
    cases = (({"arm3": path}, "no arm 'arm3'"), ([path], "1 identifications for 2 arms"),
             (path, "one identification per arm"),
             ({"arm1": other}, "other/identified.json: the identified parameters do not "
                               "match arm arm1"))
    for theta0, message in cases:
        with pytest.raises(ValueError, match=message):
            system.CooperativeController(theta0=theta0, dt=1e-3)
