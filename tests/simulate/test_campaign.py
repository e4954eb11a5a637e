"""Campaign pieces without a cluster: patterns, seeds, draws, results store, shipping, report."""

import hashlib
import io
import json
import os
import signal
import sqlite3
import subprocess
import sys
import zipfile

import numpy as np
import pytest

from simulate.campaign import (Package, ResultStore, admissible_patterns, draw_events,
                               make_specs, pattern_label, run_seed, summarize)
from simulate.campaign.shipping import tree_digest
from simulate.errors import ScenarioError
from simulate.failures import check_admissible

from . import campaign_toy

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def test_pattern_counts():
    assert len(admissible_patterns((2, 2, 2))) == 3 ** 3 - 1
    assert len(admissible_patterns((2,) * 6)) == 3 ** 6 - 1
    # three actuators on joint 1 (up to two may fail: 1 + 3 + 3), one on joint 2 (none)
    pats = admissible_patterns((3, 1), include_empty=True)
    assert len(pats) == 7 and () in pats
    assert all(j == 1 for p in pats for j, _ in p)
    labels = [pattern_label(p) for p in admissible_patterns((2, 3))]
    assert len(set(labels)) == len(labels) and "J1A1+J2A3" in labels


def test_drawn_events_are_admissible():
    rng = np.random.default_rng(0)
    for pat in admissible_patterns((2, 3)):
        ev = draw_events(pat, rng, np.array([10.0, 5.0]), (1.0, 2.0), 0.5,
                         ("stuck", "lock", "float"))
        check_admissible(ev, (2, 3))
        assert all(1.0 <= e.time <= 2.0 for e in ev)
        assert all(abs(e.value) <= [5.0, 2.5][e.joint - 1] for e in ev if e.mode == "stuck")


def test_drawn_weak_failures_have_a_factor_in_the_stated_range():
    from simulate.campaign.concurrent import WEAK_FACTORS
    rng = np.random.default_rng(1)
    ev = [e for pat in admissible_patterns((2, 3)) for e in
          draw_events(pat, rng, np.array([10.0, 5.0]), (1.0, 2.0), 0.5, ("weak",))]
    assert ev and all(e.mode == "weak" and e.value is None for e in ev)
    assert all(WEAK_FACTORS[0] <= e.factor <= WEAK_FACTORS[1] for e in ev)
    assert np.ptp([e.factor for e in ev]) > 0.3


def test_run_seeds_depend_on_campaign_seed_pattern_and_sample_only():
    pats = admissible_patterns((2, 2, 2))
    labels = [pattern_label(p) for p in pats]
    full = {s.key: s.seed for s in make_specs(pats, labels, 3, 11)}
    assert len(set(full.values())) == len(full) == 26 * 3
    # a reversed subset keeps every run's seed
    sub = make_specs(pats[::-3], labels[::-3], 3, 11)
    assert all(full[s.key] == s.seed for s in sub)
    assert all(0 <= s.seed < 2 ** 63 for s in sub)
    assert run_seed(12, labels[0], 0) != full[f"{labels[0]}#0"]
    # the documented rule, written out independently
    h = hashlib.sha256(f"11/{labels[4]}/2".encode()).digest()
    assert full[f"{labels[4]}#2"] == int.from_bytes(h[:8], "big") // 2
    with pytest.raises(ValueError):
        make_specs(pats[:2], ["a", "a"], 1, 0)


def _row(v):
    return {"status": "ok", "error": None, "reconverged": v > 0, "reconverge_s": 0.5,
            "final_window_max": float("inf") if v == 99 else abs(v), "error_max": [v, 1.0],
            "failed_coordinates": [1], "metrics": {"x": [v, float("nan")]},
            "failures": [{"joint": 1, "actuator": 1, "time": 0.2, "mode": "stuck", "value": v}],
            "wall_s": 0.1, "worker": "w"}


def test_store_one_row_per_run_and_resume_rules(tmp_path):
    camp = campaign_toy.toy_campaign(samples=1)
    path = str(tmp_path / "r.sqlite")
    with ResultStore(path, camp.kind, camp.definition, camp.coordinates) as st:
        assert st.add(camp.specs[0], _row(1.5)) and st.add(camp.specs[1], _row(99))
        assert not st.add(camp.specs[0], _row(-3.0))          # a duplicate keeps the first
        rows = st.rows()
    assert [r["run_key"] for r in rows] == [camp.specs[0].key, camp.specs[1].key]
    assert rows[0]["failures"][0]["value"] == 1.5 and rows[0]["reconverged"] is True
    assert rows[1]["final_window_max"] is None                # non-finite stored as NULL
    assert rows[0]["metrics"] == {"x": [1.5, None]}
    with pytest.raises(ScenarioError, match="--resume"):
        ResultStore(path, camp.kind, camp.definition)
    other = campaign_toy.toy_campaign(samples=1, seed=8)
    with pytest.raises(ScenarioError) as err:
        ResultStore(path, other.kind, other.definition, resume=True)
    assert err.value.field == "definition.seed" and path in str(err.value)
    with ResultStore(path, camp.kind, camp.definition, resume=True) as st:
        assert st.keys() == {camp.specs[0].key, camp.specs[1].key}
        lost = {**_row(2.0), "status": "error", "error": "KilledWorker: died"}
        assert st.add(camp.specs[2], lost) and camp.specs[2].key not in st.keys()
        assert st.add(camp.specs[2], _row(4.0))               # a lost run's row is replaced
        assert camp.specs[2].key in st.keys() and st.count() == 3
        assert st.rows()[2]["status"] == "ok" and st.rows()[2]["failures"][0]["value"] == 4.0
        st.add(camp.specs[3], {**_row(2.0), "status": "error", "error": "ValueError: x"})
        assert not st.add(camp.specs[3], _row(5.0))           # a run's own error stays
        assert st.coordinates == ("joint 1", "joint 2")
        out = st.to_parquet(str(tmp_path / "r.parquet"))
    import pyarrow.parquet as pq

    table = pq.read_table(out)
    assert table.num_rows == 4 and table.column("run_key").to_pylist()[1] == camp.specs[1].key


def test_not_a_store_is_a_located_error(tmp_path):
    bad = tmp_path / "junk.sqlite"
    bad.write_bytes(b"this is not a database" * 100)
    camp = campaign_toy.toy_campaign(samples=1)
    with pytest.raises(ScenarioError) as err:
        ResultStore(str(bad), camp.kind, camp.definition)
    assert str(bad) in str(err.value)


WRITER = """
import sys
from simulate.campaign import ResultStore
from tests.simulate import campaign_toy
from tests.simulate.test_campaign import _row
camp = campaign_toy.toy_campaign(samples=5000)
st = ResultStore(sys.argv[1], camp.kind, camp.definition, camp.coordinates)
for k, spec in enumerate(camp.specs):
    st.add(spec, _row(float(k)))
    if k == 30:
        print("go", flush=True)
"""


def test_store_survives_sigkill_mid_write(tmp_path):
    path = str(tmp_path / "r.sqlite")
    env = {**os.environ, "PYTHONPATH": ROOT}
    proc = subprocess.Popen([sys.executable, "-c", WRITER, path], stdout=subprocess.PIPE,
                            env=env, cwd=ROOT)
    try:
        assert proc.stdout.readline().strip() == b"go"
        proc.send_signal(signal.SIGKILL)
        proc.wait(timeout=30)
    finally:
        if proc.poll() is None:
            proc.kill()
    db = sqlite3.connect(path)
    assert db.execute("PRAGMA integrity_check").fetchone()[0] == "ok"
    rows = db.execute("SELECT idx, failures, metrics FROM runs ORDER BY idx").fetchall()
    db.close()
    assert 31 <= len(rows) < 30000                          # killed mid-way
    assert [r[0] for r in rows] == list(range(len(rows)))   # a prefix, no holes, no duplicates
    for idx, failures, metrics in rows:                     # every stored row complete
        assert json.loads(failures)[0]["value"] == float(idx)
        assert json.loads(metrics) == {"x": [float(idx), None]}


def test_package_ships_as_bytes_checked_by_digest(tmp_path):
    src = os.path.join(ROOT, "generated", "planar3")
    pkg = Package.from_dir(src)
    assert pkg.name == "planar3" and pkg.digest == tree_digest(src)
    names = zipfile.ZipFile(io.BytesIO(pkg.blob)).namelist()
    assert "__init__.py" in names and "planar3.c" in names
    assert not any(n.startswith("build/") or "__pycache__" in n for n in names)
    assert Package.from_dir(src).blob == pkg.blob             # deterministic bytes
    where = pkg.unpack(tmp_path / "cache")
    assert where == tmp_path / "cache" / pkg.digest / "planar3"
    assert tree_digest(where) == pkg.digest
    for rel in ("planar3.c", "planar3.h", "__init__.py"):
        assert (where / rel).read_bytes() == open(os.path.join(src, rel), "rb").read()
    assert pkg.unpack(tmp_path / "cache") == where            # reused
    # a corrupted blob is refused, and so is a tampered cache
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w") as zf:
        for n in names:
            data = zipfile.ZipFile(io.BytesIO(pkg.blob)).read(n)
            zf.writestr(n, data + b"\n" if n == "planar3.c" else data)
    bad = Package(pkg.name, pkg.digest, buf.getvalue())
    with pytest.raises(ValueError, match="digest"):
        bad.unpack(tmp_path / "other")
    assert not (tmp_path / "other" / pkg.digest / "planar3").exists()
    (where / "planar3.c").write_text("int x;\n")
    with pytest.raises(ValueError, match="digest"):
        pkg.unpack(tmp_path / "cache")


def test_summary_counts_by_failures_and_joint():
    camp = campaign_toy.toy_campaign(samples=2)
    rows = []
    for spec in camp.specs:
        f = campaign_toy.draw(camp.context, spec)
        res = campaign_toy.run(camp.context, spec, f, {})
        rows.append({**res, "status": "ok", "error": None, "failures": f,
                     "n_failed": len(f), "pattern": spec.label, "pattern_id": spec.pattern_id,
                     "sample": spec.sample, "seed": spec.seed})
    s = summarize(rows, camp.coordinates)
    for n in (1, 2):
        sel = [r for r in rows if len(r["failures"]) == n]
        assert s["by_failures"][n] == [len(sel), sum(r["metrics"]["total"] > 0 for r in sel)]
    for j in (1, 2):
        sel = [r for r in rows if any(f["joint"] == j for f in r["failures"])]
        assert s["by_coordinate"][j - 1] == [len(sel),
                                             sum(r["metrics"]["total"] > 0 for r in sel)]
    worst = max(rows, key=lambda r: abs(r["metrics"]["total"]))
    assert s["worst"][0]["pattern"] == worst["pattern"]
    assert s["runs"] == 12 and s["share"] == sum(r["metrics"]["total"] > 0 for r in rows) / 12


def test_summary_of_a_cooperative_campaign_counts_failed_actuators():
    """Cooperating systems fail actuators ``A<arm>J<joint>``: the per-failure table counts
    those, not the task coordinates (whose failure counts would all be zero)."""
    def row(failed, ok):
        return {"status": "ok", "error": None, "n_failed": len(failed), "reconverged": ok,
                "reconverge_s": 0.5 if ok else None, "final_window_max": 1e-4,
                "error_max": [1e-4, 1e-4, 1e-4], "failed_coordinates": [],
                "failures": [{"arm": a, "joint": j, "time": 1.0, "mode": "stuck", "value": 1.0}
                             for a, j in failed],
                "pattern": "+".join(f"A{a}J{j}" for a, j in failed), "pattern_id": 0,
                "sample": 0, "seed": 0}
    rows = [row([(1, 2)], True), row([(1, 2), (2, 1)], False), row([(2, 3)], True)]
    s = summarize(rows, ("x", "y", "phi"))
    assert s["failed_kind"] == "actuator"
    assert s["by_failed"] == {"A1J2": [2, 1], "A2J1": [1, 0], "A2J3": [1, 1]}
    single = summarize([{**rows[0], "failures": [{"joint": 2, "actuator": 1, "time": 1.0,
                                                  "mode": "stuck", "value": 1.0}]}], ("q1", "q2"))
    assert single["failed_kind"] == "joint" and single["by_failed"] == {"q1": [0, 0],
                                                                        "q2": [1, 1]}


def test_summary_counts_infeasible_runs_apart(tmp_path):
    """A run the sampler marked infeasible is stored with the flag and left out of the share
    and of every breakdown; the report says how many there were."""
    camp = campaign_toy.toy_campaign(samples=2)
    rows = []
    with ResultStore(str(tmp_path / "r.sqlite"), camp.kind, camp.definition,
                     camp.coordinates) as st:
        for k, spec in enumerate(camp.specs):
            f = campaign_toy.draw(camp.context, spec)
            res = {**campaign_toy.run(camp.context, spec, f, {}), "feasible": k % 3 != 0}
            st.add(spec, {**res, "status": "ok", "error": None, "failures": f, "wall_s": 0.0})
        rows = st.rows()
        from simulate.campaign import write_report
        doc = write_report(st, str(tmp_path))
    assert [r["feasible"] for r in rows] == [k % 3 != 0 for k in range(len(rows))]
    s = summarize(rows, camp.coordinates)
    good = [r for r in rows if r["feasible"]]
    bad = [r for r in rows if not r["feasible"]]
    assert s["runs"] == len(rows) and s["feasible"] == len(good) and s["infeasible"] == len(bad)
    assert s["reconverged"] == sum(r["reconverged"] for r in good)
    assert s["infeasible_reconverged"] == sum(r["reconverged"] for r in bad)
    assert s["share"] == s["reconverged"] / len(good)
    assert sum(n for n, _ in s["by_failures"].values()) == len(good)
    assert doc["infeasible"] == len(bad)
    text = (tmp_path / "report.md").read_text()
    assert f"of {len(good)} feasible runs re-converged" in text
    assert f"{len(bad)} run(s) infeasible" in text
