"""Failure campaign: pattern enumeration and a small run."""

from dataclasses import replace

import numpy as np

from simulate.campaign import admissible_patterns, draw_events
from simulate.failures import check_admissible


def test_pattern_counts():
    assert len(admissible_patterns((2, 2, 2))) == 3 ** 3 - 1
    assert len(admissible_patterns((2,) * 6)) == 3 ** 6 - 1
    # three actuators on joint 1 (up to two may fail: 1 + 3 + 3), one on joint 2 (none)
    pats = admissible_patterns((3, 1), include_empty=True)
    assert len(pats) == 7 and () in pats
    assert all(j == 1 for p in pats for j, _ in p)


def test_drawn_events_are_admissible():
    rng = np.random.default_rng(0)
    for pat in admissible_patterns((2, 3)):
        ev = draw_events(pat, rng, np.array([10.0, 5.0]), (1.0, 2.0), 0.5,
                         ("stuck", "lock", "float"))
        check_admissible(ev, (2, 3))
        assert all(1.0 <= e.time <= 2.0 for e in ev)
        assert all(abs(e.value) <= [5.0, 2.5][e.joint - 1] for e in ev if e.mode == "stuck")


def test_small_campaign_reconverges(tmp_path):
    from simulate.campaign import run_campaign
    from simulate.scenario import default_scenario_path, load_scenario

    sc = load_scenario(default_scenario_path("planar3"))
    doc = run_campaign(replace(sc), samples=1, seed=3, duration=8.0, max_patterns=3,
                       progress=False, out_dir=str(tmp_path))
    assert doc["runs"] == 3 and doc["share"] == 1.0
    assert (tmp_path / "campaign.json").exists()
