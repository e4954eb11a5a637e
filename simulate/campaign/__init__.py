"""Failure campaigns on Dask, for either model kind (``docs/campaigns.md``).

The engine (spec, shipping, store, engine, report) does not know the kind; each kind is one
module with its patterns, draws and run function.

Modules
-------
spec         run specs, per-run seeds, the :class:`Campaign` record (the seam between kinds)
shipping     generated packages shipped to workers as bytes, checked by digest
store        the SQLite results store (one row per finished run, crash-safe, resumable)
engine       Dask execution: worker plugin, one task per run, progress bar
report       ``report.md``, figures and ``summary.json`` from the store
concurrent   kind ``arm``: the concurrent controller's patterns, draws, feasibility rule and
             run function
cooperative  kind ``system``: the cooperative controller's patterns, draws and run function

:func:`run_campaign` ties them together: store, client, execution, report.
"""

from __future__ import annotations

import os
from typing import Optional

from .concurrent import admissible_patterns, concurrent_campaign, draw_events, pattern_label
from .report import campaign_table, summarize, write_report
from .shipping import Package
from .spec import Campaign, RunSpec, make_specs, run_seed
from .store import ResultStore

__all__ = ["run_campaign", "Campaign", "RunSpec", "make_specs", "run_seed", "ResultStore",
           "Package", "admissible_patterns", "draw_events", "pattern_label",
           "concurrent_campaign", "write_report", "summarize", "campaign_table"]

STORE_NAME = "results.sqlite"


def run_campaign(campaign: Campaign, out_dir: str, scheduler: Optional[str] = None,
                 workers: Optional[int] = None, resume: bool = False, progress: bool = True,
                 client=None, report: bool = True, on_row=None) -> dict:
    """Run a campaign into ``out_dir/results.sqlite`` and write its report.

    Parameters
    ----------
    campaign : Campaign
    out_dir : str
    scheduler : str, optional
        Address of a running Dask scheduler (``tcp://host:8786``); default a local cluster.
    workers : int, optional
        Worker processes of the local cluster (default: the number of cores).
    resume : bool
        Continue the campaign stored in ``out_dir`` (only missing runs are run).
    progress : bool
    client : distributed.Client, optional
        Use this client (not closed here) instead of ``scheduler``/``workers``.
    report : bool
        Write ``report.md``, figures and ``summary.json``.
    on_row : callable, optional
        See :func:`simulate.campaign.engine.execute`.

    Returns
    -------
    dict
        The summary (:func:`write_report`, or :func:`summarize` without a report) with
        ``engine`` (execution figures), ``store`` (path) and ``out_dir``.

    Raises
    ------
    ScenarioError
        ``out_dir`` holds another campaign, or one with runs and ``resume`` is false.
    """
    from .engine import execute, open_client

    os.makedirs(out_dir, exist_ok=True)
    path = os.path.join(out_dir, STORE_NAME)
    with ResultStore(path, campaign.kind, campaign.definition, campaign.coordinates,
                     resume=resume) as store:
        missing = len(campaign.specs) - len(store.keys() & {s.key for s in campaign.specs})
        stats = {"submitted": 0, "stored": 0, "skipped": len(campaign.specs)}
        if missing:
            own = client is None
            cluster = None
            if own:
                client, cluster = open_client(scheduler, workers)
            try:
                stats = execute(campaign, store, client, progress=progress, on_row=on_row)
                stats["workers"] = len(client.scheduler_info(n_workers=-1)["workers"]) \
                    if _has_n_workers() else len(client.scheduler_info()["workers"])
            finally:
                if own:
                    client.close()
                    if cluster is not None:
                        cluster.close()
        extra = {"engine": stats}
        if report:
            doc = write_report(store, out_dir, extra)
        else:
            doc = {**summarize(store.rows(), store.coordinates), "definition": store.definition,
                   **extra}
    return {**doc, "store": path, "out_dir": out_dir}


def _has_n_workers() -> bool:
    import inspect

    from distributed import Client

    return "n_workers" in inspect.signature(Client.scheduler_info).parameters
