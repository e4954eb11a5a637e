"""The cooperative controller's campaign kind on a real 1-worker Dask cluster (short runs)."""

import os
from dataclasses import replace

import numpy as np
import pytest

from simulate.campaign import run_campaign
from simulate.campaign.cooperative import coop_pattern_label, cooperative_campaign
from simulate.campaign.spec import run_seed
from simulate.cli import main
from simulate.system.scenario import load_coop_scenario
from simulate.system.scenario import default_coop_scenario_path

PATTERNS = [(1,), (0, 5)]      # arm 1 joint 2; arm 1 joint 1 with arm 2 joint 3


@pytest.fixture(scope="module")
def scenario():
    sc = load_coop_scenario(default_coop_scenario_path("dual_planar3", "campaign"))
    return replace(sc, duration=2.0, metrics={**sc.metrics, "final_window": 0.5})


def test_labels_name_arm_and_joint():
    assert coop_pattern_label((0, 4), (3, 3)) == "A1J1+A2J2"
    assert coop_pattern_label((), (3, 3)) == "none"


def test_two_patterns_on_one_worker_reconverge(tmp_path, scenario):
    from distributed import Client, LocalCluster

    camp = cooperative_campaign(scenario, seed=3, patterns=PATTERNS, t_range=(0.2, 0.6),
                                fraction=0.5)
    assert camp.definition["controller_patterns"] == 42
    # the generated controller, its package shipped to the worker
    assert camp.definition["controller_impl"] == "generated"
    assert camp.definition["package_digest"] and camp.packages[0].name == "dual_planar3"
    assert camp.coordinates == ("x", "y", "phi")
    cluster = LocalCluster(n_workers=1, threads_per_worker=1, processes=True,
                           dashboard_address=None)
    client = Client(cluster)
    try:
        doc = run_campaign(camp, str(tmp_path / "c"), client=client, progress=False)
    finally:
        client.close()
        cluster.close()
    from simulate.campaign import ResultStore
    with ResultStore(doc["store"], camp.kind, camp.definition, resume=True) as st:
        rows = st.rows()
    assert len(rows) == 2 and doc["reconverged"] == 2
    peak = np.asarray(camp.context.peak)
    for row, pat in zip(sorted(rows, key=lambda r: r["idx"]), PATTERNS):
        assert row["status"] == "ok" and row["reconverged"]
        assert row["seed"] == run_seed(3, coop_pattern_label(pat, (3, 3)), 0)
        fails = row["failures"]
        assert sorted(f["actuator"] - 1 for f in fails) == sorted(pat)
        for f in fails:
            assert 0.2 <= f["time"] <= 0.6 and f["mode"] == "stuck"
            assert 0 < abs(f["value"]) <= 0.5 * peak[f["actuator"] - 1]
            assert (f["arm"] - 1) * 3 + f["joint"] == f["actuator"]
        assert len(row["error_max"]) == 3
        assert row["final_window_max"] == max(row["error_max"]) < 1e-3
        m = row["metrics"]
        assert all(f["reconverged"] for f in m["failures"]) and m["finite"]
        assert row["reconverge_s"] is not None
    assert os.path.isfile(tmp_path / "c" / "report.md")
    assert "A1J2" in (tmp_path / "c" / "report.md").read_text()


def test_command_line_errors_are_located(tmp_path, capsys):
    for argv in (["--modes", "bogus"], ["--plant", "reference"], ["--workers", "0"]):
        rc = main(["campaign", "dual_planar3", "--out", str(tmp_path / "x"), *argv])
        assert rc == 2
        err = capsys.readouterr().err
        assert err.startswith("error: <command line>") and "Traceback" not in err
    assert not os.path.exists(tmp_path / "x" / "results.sqlite")
