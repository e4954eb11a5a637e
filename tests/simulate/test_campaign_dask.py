"""Campaigns on real Dask clusters (tiny: 1-2 single-threaded worker processes, short runs)."""

import os
import shutil
import signal
import sqlite3
import subprocess
import sys
import time
from dataclasses import replace

import dask
import pytest
import yaml

from simulate.campaign import concurrent_campaign, run_campaign
from simulate.cli import main
from simulate.arm.scenario import default_scenario_path, load_scenario

from . import campaign_toy

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
VOLATILE = ("wall_s", "worker", "finished_at")


def _cluster(n, **config):
    from distributed import Client, LocalCluster

    with dask.config.set(config):
        cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True,
                               dashboard_address=None)
    return cluster, Client(cluster)


@pytest.fixture(scope="module")
def cache(tmp_path_factory):
    """Workers unpack shipped packages here (the variable is inherited by worker processes)."""
    d = tmp_path_factory.mktemp("pkgcache")
    old = os.environ.get("FAILSAFE_DYN_PACKAGE_CACHE")
    os.environ["FAILSAFE_DYN_PACKAGE_CACHE"] = str(d)
    yield d
    if old is None:
        os.environ.pop("FAILSAFE_DYN_PACKAGE_CACHE", None)
    else:
        os.environ["FAILSAFE_DYN_PACKAGE_CACHE"] = old


@pytest.fixture(scope="module")
def client1(cache):
    cluster, client = _cluster(1)
    yield client
    client.close()
    cluster.close()


@pytest.fixture(scope="module")
def client2(cache):
    cluster, client = _cluster(2)
    yield client
    client.close()
    cluster.close()


def short_scenario():
    """planar3 default, 1.5 s, re-convergence judged on the last 0.5 s."""
    sc = load_scenario(default_scenario_path("planar3"))
    return replace(sc, duration=1.5, metrics={**sc.metrics, "final_window": 0.5})


def stable(rows):
    return {r["run_key"]: {k: v for k, v in r.items() if k not in VOLATILE} for r in rows}


def test_records_identical_with_1_and_2_workers(tmp_path, client1, client2, cache):
    camp = concurrent_campaign(short_scenario(), samples=2, seed=5, max_patterns=3)
    one = run_campaign(camp, str(tmp_path / "one"), client=client1, progress=False,
                       report=False)
    two = run_campaign(camp, str(tmp_path / "two"), client=client2, progress=False)
    assert one["runs"] == two["runs"] == 6 and one["errors"] == 0
    rows1 = _rows(one["store"])
    rows2 = _rows(two["store"])
    assert len({r["worker"] for r in rows2}) == 2           # both workers took runs
    assert stable(rows1) == stable(rows2)
    assert all(r["metrics"]["final_window"]["max"] == r["error_max"] for r in rows1)
    # the workers loaded the package they were sent, unpacked under the digest
    digest = camp.definition["package_digest"]
    assert (cache / digest / "planar3" / "__init__.py").is_file()
    for name in ("report.md", "summary.json", "heatmap.png", "share_by_failures.png",
                 "share_by_joint.png", "reconvergence_times.png"):
        assert (tmp_path / "two" / name).stat().st_size > 0
    report = (tmp_path / "two" / "report.md").read_text()
    ok = sum(r["reconverged"] for r in rows2)
    assert two["feasible"] <= 6 and two["reconverged"] <= ok
    assert f"{two['reconverged']} of {two['feasible']} feasible runs re-converged" in report


def _rows(path):
    from simulate.campaign import ResultStore

    db = sqlite3.connect(path)
    kind, = db.execute("SELECT value FROM meta WHERE key = 'kind'").fetchone()
    import json

    definition = json.loads(db.execute("SELECT value FROM meta WHERE key = 'definition'")
                            .fetchone()[0])
    db.close()
    with ResultStore(path, kind, definition, resume=True) as st:
        return st.rows()


def test_workers_do_not_read_the_clients_package_directory(tmp_path, client1):
    src = tmp_path / "pkg" / "planar3"
    shutil.copytree(os.path.join(ROOT, "generated", "planar3"), src,
                    ignore=shutil.ignore_patterns("build", "__pycache__"))
    with open(src / "README.md", "a") as fh:
        fh.write("\nA copy only this test uses.\n")        # a digest no worker has seen
    camp = concurrent_campaign(short_scenario(), max_patterns=2, package_dir=str(src))
    shutil.rmtree(tmp_path / "pkg")                      # gone before any run starts
    doc = run_campaign(camp, str(tmp_path / "out"), client=client1, progress=False,
                       report=False)
    assert doc["runs"] == 2 and doc["errors"] == 0


def test_a_run_with_nan_in_the_plant_is_an_error_row(tmp_path, client2):
    camp = concurrent_campaign(short_scenario(), seed=1, max_patterns=8, fraction=1e300,
                               modes=("stuck", "float"))
    doc = run_campaign(camp, str(tmp_path), client=client2, progress=False, report=False)
    rows = _rows(doc["store"])
    assert len(rows) == 8
    nan = [r for r in rows if any(f["mode"] == "stuck" for f in r["failures"])]
    fine = [r for r in rows if r not in nan]
    assert nan and fine
    assert all(r["status"] == "error" and "FloatingPointError" in r["error"]
               and "not finite" in r["error"] and not r["reconverged"] for r in nan)
    assert all(r["status"] == "ok" and r["error"] is None for r in fine)
    assert doc["errors"] == len(nan)


def test_killed_worker_is_retried_elsewhere_and_raising_run_is_recorded(tmp_path, client2):
    victim = campaign_toy.label(campaign_toy.PATTERNS[2])
    raiser = campaign_toy.label(campaign_toy.PATTERNS[4])
    actions = {victim: "die_once", raiser: "raise"}
    actions.update({campaign_toy.label(p): "sleep" for p in campaign_toy.PATTERNS[:2]})
    camp = campaign_toy.toy_campaign(actions, tmp_path, samples=1)
    doc = run_campaign(camp, str(tmp_path / "out"), client=client2, progress=False,
                       report=False)
    rows = {r["pattern"]: r for r in _rows(doc["store"])}
    assert sorted(rows) == sorted(campaign_toy.label(p) for p in campaign_toy.PATTERNS)
    died_on = (tmp_path / f"{victim}.died").read_text()
    assert rows[victim]["status"] == "ok" and rows[victim]["worker"] != died_on
    assert rows[raiser]["status"] == "error" and "not finite" in rows[raiser]["error"]
    assert rows[raiser]["failures"] == campaign_toy.draw(camp.context, camp.specs[4])
    # the toy's own rule for the other rows
    for spec in camp.specs:
        if spec.label != raiser:
            f = campaign_toy.draw(camp.context, spec)
            assert rows[spec.label]["reconverged"] == (sum(x["value"] for x in f) > 0)


def test_a_run_that_keeps_killing_workers_is_an_error_row(tmp_path, cache):
    cluster, client = _cluster(1, **{"distributed.scheduler.allowed-failures": 0})
    victim = campaign_toy.label(campaign_toy.PATTERNS[0])
    out = str(tmp_path / "out")
    try:
        camp = campaign_toy.toy_campaign({victim: "die_always"}, tmp_path, samples=1)
        doc = run_campaign(camp, out, client=client, progress=False, report=False)
        rows = {r["pattern"]: r for r in _rows(doc["store"])}
        # every run has its row; the victim, and any run queued on the dying worker with it,
        # is a KilledWorker error; the others ran
        assert len(rows) == 6 and rows[victim]["status"] == "error"
        assert "KilledWorker" in rows[victim]["error"]
        assert all(r["status"] == "ok" or r["error"].startswith("KilledWorker")
                   for r in rows.values())
        # --resume runs the lost ones again (here the worker survives) and replaces their rows
        healed = campaign_toy.toy_campaign({}, tmp_path, samples=1)
        doc = run_campaign(healed, out, client=client, progress=False, report=False,
                           resume=True)
        assert doc["engine"]["submitted"] == sum(r["status"] == "error" for r in rows.values())
    finally:
        client.close()
        cluster.close()
    after = {r["pattern"]: r for r in _rows(doc["store"])}
    assert len(after) == 6 and all(r["status"] == "ok" for r in after.values())
    assert all(after[k] == r for k, r in rows.items() if r["status"] == "ok")


def _scenario_file(tmp_path):
    doc = yaml.safe_load(open(default_scenario_path("planar3")))
    doc["duration"] = 1.5
    doc["metrics"]["final_window"] = 0.5
    path = tmp_path / "short.yaml"
    path.write_text(yaml.safe_dump(doc))
    return str(path)


def test_client_sigkilled_mid_way_then_resume_completes(tmp_path, client2):
    scen, out = _scenario_file(tmp_path), str(tmp_path / "out")
    args = ["planar3", "--scenario", scen, "--max-patterns", "8", "--seed", "3",
            "--no-progress", "--out", out]
    env = {**os.environ, "PYTHONPATH": ROOT}
    cmd = [sys.executable, "-m", "simulate", "campaign", *args, "--workers", "1"]
    proc = subprocess.Popen(cmd, cwd=ROOT, env=env, start_new_session=True,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    store = os.path.join(out, "results.sqlite")
    try:
        deadline = time.monotonic() + 120
        n = 0
        while time.monotonic() < deadline and proc.poll() is None:
            if os.path.exists(store):
                try:
                    with sqlite3.connect(store, timeout=1) as db:
                        n = db.execute("SELECT COUNT(*) FROM runs").fetchone()[0]
                except sqlite3.OperationalError:
                    n = 0
                if n >= 2:
                    break
            time.sleep(0.05)
        assert proc.poll() is None and n >= 2, "the campaign ended or never started"
        os.kill(proc.pid, signal.SIGKILL)                 # the client dies mid-way
        proc.wait(timeout=30)
    finally:
        try:                                              # and its orphaned workers
            os.killpg(proc.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
    before = {r["run_key"]: r for r in _rows(store)}
    assert 2 <= len(before) < 8
    code = subprocess.run([sys.executable, "-m", "simulate", "campaign", *args, "--resume",
                           "--workers", "1"], cwd=ROOT, env=env, capture_output=True,
                          timeout=300).returncode
    with sqlite3.connect(store) as db:
        assert db.execute("PRAGMA integrity_check").fetchone()[0] == "ok"
        assert db.execute("SELECT COUNT(*), COUNT(DISTINCT run_key) FROM runs").fetchone() \
            == (8, 8)
    after = {r["run_key"]: r for r in _rows(store)}
    assert all(after[k] == r for k, r in before.items())  # stored runs were not re-run
    # the same campaign uninterrupted, in process, gives the same records
    sc = load_scenario(scen)
    camp = concurrent_campaign(sc, seed=3, max_patterns=8)
    ref = run_campaign(camp, str(tmp_path / "ref"), client=client2, progress=False,
                       report=False)
    assert stable(_rows(ref["store"])) == stable(after.values())
    assert code == (0 if ref["reconverged"] == 8 else 1)


def test_command_line_refuses_to_overwrite_and_bad_workers(tmp_path, capsys):
    scen = _scenario_file(tmp_path)
    assert main(["campaign", "planar3", "--scenario", scen, "--workers", "0"]) == 2
    out = tmp_path / "out"
    out.mkdir()
    camp = concurrent_campaign(load_scenario(scen), max_patterns=1)
    from simulate.campaign import ResultStore

    with ResultStore(str(out / "results.sqlite"), camp.kind, camp.definition) as st:
        st.add(camp.specs[0], {"status": "ok", "reconverged": True, "wall_s": 0.0})
    capsys.readouterr()
    assert main(["campaign", "planar3", "--scenario", scen, "--max-patterns", "1",
                 "--out", str(out), "--no-progress"]) == 2
    err = capsys.readouterr().err
    assert "results.sqlite" in err and "--resume" in err and "Traceback" not in err
    assert main(["campaign", "planar3", "--scenario", scen, "--max-patterns", "2",
                 "--out", str(out), "--no-progress", "--resume"]) == 2
    assert "max_patterns" in capsys.readouterr().err


def test_csv_trajectory_travels_with_the_job(tmp_path, client1):
    from simulate.trajectories import make_trajectory

    doc = yaml.safe_load(open(default_scenario_path("planar3")))
    sines = make_trajectory(doc["trajectory"], 3)
    t = [-0.1 + k * 0.002 for k in range(1001)]       # t = 0 inside: the ends hold still
    rows = [",".join(repr(float(x)) for x in [tk, *sines(tk)[0], *sines(tk)[1], *sines(tk)[2]])
            for tk in t]
    scen_dir = tmp_path / "scen"
    scen_dir.mkdir()
    (scen_dir / "ref.csv").write_text("\n".join(rows) + "\n")
    doc.update(duration=1.5, trajectory={"type": "csv", "file": "ref.csv"})
    doc["metrics"]["final_window"] = 0.5
    (scen_dir / "csv.yaml").write_text(yaml.safe_dump(doc))
    camp = concurrent_campaign(load_scenario(str(scen_dir / "csv.yaml")), max_patterns=2)
    shutil.rmtree(scen_dir)                              # workers cannot read it any more
    out = run_campaign(camp, str(tmp_path / "out"), client=client1, progress=False,
                       report=False)
    assert out["runs"] == 2 and out["errors"] == 0, _rows(out["store"])[0]["error"]
    assert camp.definition["trajectory_csv_digest"]


def test_command_line_on_an_existing_scheduler_with_progress(tmp_path, client2, capsys):
    scen, out = _scenario_file(tmp_path), tmp_path / "out"
    address = client2.scheduler.address
    code = main(["campaign", "planar3", "--scenario", scen, "--max-patterns", "3",
                 "--out", str(out), "--scheduler", address, "--parquet"])
    err = capsys.readouterr().err
    rows = _rows(str(out / "results.sqlite"))
    assert len(rows) == 3
    assert {r["worker"] for r in rows} <= set(client2.scheduler_info()["workers"])
    assert code == (0 if all(r["reconverged"] for r in rows) else 1)
    ok = sum(r["reconverged"] for r in rows)
    assert "3/3" in err and f"re-converged {100 * ok / 3:.1f} %" in err
    import pyarrow.parquet as pq

    table = pq.read_table(str(out / "results.parquet"))
    assert sorted(table.column("run_key").to_pylist()) == sorted(r["run_key"] for r in rows)


def test_a_campaign_runs_on_the_mujoco_plant(tmp_path, client1):
    """plant: mujoco (mjarm's default scenario): the workers build MuJoCo's plant themselves."""
    pytest.importorskip("mujoco")
    sc = load_scenario(default_scenario_path("mjarm"))
    assert sc.plant == "mujoco"
    sc = replace(sc, duration=1.5, metrics={**sc.metrics, "final_window": 0.5})
    camp = concurrent_campaign(sc, max_patterns=2)
    assert camp.definition["scenario"]["plant"] == "mujoco"
    out = run_campaign(camp, str(tmp_path / "out"), client=client1, progress=False,
                       report=False)
    assert out["runs"] == 2 and out["errors"] == 0, _rows(out["store"])[0]["error"]
