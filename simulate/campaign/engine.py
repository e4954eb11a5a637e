"""Running a campaign on Dask: one task per run, each result stored as it arrives.

The client registers a worker plugin holding the campaign (its draw and run functions, the
context and the shipped packages); every worker, including one that joins or restarts later,
unpacks the packages and keeps the campaign in this process. A task then carries only its
:class:`~simulate.campaign.spec.RunSpec`. A worker process that dies mid-run makes the
scheduler run the task again on another worker (``distributed.scheduler.allowed-failures``
times, then the run is stored as an error). Exceptions of a run are caught on the worker and
stored as error rows. See ``docs/campaigns.md``.
"""

from __future__ import annotations

import os
import time
import traceback
import uuid
from typing import Optional

from distributed.diagnostics.plugin import WorkerPlugin

from .spec import Campaign, RunSpec
from .store import ResultStore

__all__ = ["execute", "CampaignPlugin", "run_task", "open_client"]

#: Campaigns set up in this (worker) process: token -> (campaign parts, package dirs).
_ACTIVE: dict = {}


class CampaignPlugin(WorkerPlugin):
    """Worker plugin: unpack the campaign's packages and keep the campaign on the worker.

    Parameters
    ----------
    token : str
    campaign : Campaign
        Its specs are not shipped (each task carries its own).
    """

    idempotent = False  # a re-registration (resume after a crash) replaces a stale copy

    def __init__(self, token: str, campaign: Campaign):
        self.token = token
        self.draw, self.run, self.prepare = campaign.draw, campaign.run, campaign.prepare
        self.context, self.packages = campaign.context, tuple(campaign.packages)

    def setup(self, worker=None):
        """Unpack every package (digest-checked), prepare, register the campaign here."""
        dirs = {p.name: str(p.unpack()) for p in self.packages}
        if self.prepare is not None:
            self.prepare(self.context, dirs)
        _ACTIVE[self.token] = (self.draw, self.run, self.context, dirs)

    def teardown(self, worker=None):
        _ACTIVE.pop(self.token, None)


def _worker_name() -> str:
    try:
        from distributed import get_worker

        return get_worker().address
    except (ImportError, ValueError):
        return f"pid:{os.getpid()}"


def _error_text(exc: BaseException) -> str:
    tb = traceback.extract_tb(exc.__traceback__)
    where = f" (at {os.path.basename(tb[-1].filename)}:{tb[-1].lineno})" if tb else ""
    return f"{type(exc).__name__}: {exc}{where}"


def run_task(token: str, spec: RunSpec) -> dict:
    """Task body on a worker: draw the failures, run, time it; an exception becomes an error row.

    Returns
    -------
    dict
        ``status`` (``"ok"``/``"error"``), ``error``, ``failures``, ``wall_s``, ``worker`` and,
        for ``"ok"``, the kind's result fields.
    """
    if token not in _ACTIVE:
        raise RuntimeError(f"campaign {token} is not set up on this worker (plugin missing)")
    draw, run, context, dirs = _ACTIVE[token]
    t0 = time.perf_counter()
    failures = []
    try:
        failures = draw(context, spec)
        row = dict(run(context, spec, failures, dirs))
        row.update(status="ok", error=None)
    except Exception as exc:  # noqa: BLE001 - a failing run is a result, not a crash
        row = {"status": "error", "error": _error_text(exc), "reconverged": False}
    row["failures"] = failures
    row["wall_s"] = time.perf_counter() - t0
    row["worker"] = _worker_name()
    return row


def _draw_here(campaign: Campaign, spec: RunSpec) -> list:
    try:
        return campaign.draw(campaign.context, spec)
    except Exception:  # noqa: BLE001 - the row is stored anyway
        return []


def open_client(scheduler: Optional[str] = None, workers: Optional[int] = None):
    """A Dask client: on ``scheduler`` (``tcp://host:8786``) or on a new local cluster.

    The local cluster has ``workers`` single-threaded worker processes (default: the number of
    cores) and no dashboard. Returns ``(client, cluster)``; ``cluster`` is ``None`` for an
    external scheduler. Close both when done.
    """
    from distributed import Client, LocalCluster

    if scheduler:
        return Client(scheduler, timeout="30s"), None
    n = int(workers or os.cpu_count() or 1)
    cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True,
                           dashboard_address=None)
    try:
        return Client(cluster), cluster
    except BaseException:
        cluster.close()
        raise


def execute(campaign: Campaign, store: ResultStore, client, progress: bool = True,
            on_row=None) -> dict:
    """Run every spec of ``campaign`` missing from ``store`` on ``client``.

    Parameters
    ----------
    campaign : Campaign
    store : ResultStore
        Open store of this campaign; each result is added as soon as it arrives.
    client : distributed.Client
    progress : bool
        tqdm bar (runs, ETA, running share re-converged).
    on_row : callable, optional
        ``on_row(spec, row)`` after each stored run (tests use it to stop mid-way).

    Returns
    -------
    dict
        ``submitted`` (runs sent), ``stored`` (new rows), ``skipped`` (already in the store),
        ``not_stored`` (tasks that failed outside the run, e.g. a worker without the campaign;
        ``--resume`` runs them again) with ``first_problem``, ``elapsed_s`` (first submission
        to last result), ``task_s`` (sum of the runs' own wall times).

    Raises
    ------
    RuntimeError
        A worker could not set the campaign up (e.g. the package does not compile there).
    """
    from distributed import as_completed
    from distributed.scheduler import KilledWorker

    done = store.keys()
    todo = [s for s in campaign.specs if s.key not in done]
    stats = {"submitted": len(todo), "stored": 0, "skipped": len(campaign.specs) - len(todo),
             "not_stored": 0, "first_problem": None, "elapsed_s": 0.0, "task_s": 0.0}
    if not todo:
        return stats
    token = campaign.token
    name = f"failsafe-campaign-{token}"
    try:
        client.register_plugin(CampaignPlugin(token, campaign), name=name)
    except Exception as exc:  # noqa: BLE001 - any worker-side failure of the setup
        raise RuntimeError(f"a worker could not set up the campaign: {_error_text(exc)}") \
            from exc
    ok, seen = store.reconverged(), store.count()
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=len(campaign.specs), initial=stats["skipped"], unit="run",
                   desc=f"campaign {campaign.definition.get('robot', campaign.kind)}",
                   smoothing=0.05, dynamic_ncols=True)
    session = uuid.uuid4().hex[:8]
    by_key, futures = {}, []
    t0 = time.perf_counter()
    try:
        for spec in todo:
            fut = client.submit(run_task, token, spec, pure=False,
                                key=f"run-{token}-{session}-{spec.index}")
            by_key[fut.key] = spec
            futures.append(fut)
        for fut, row in as_completed(futures, with_results=True, raise_errors=False):
            spec = by_key.pop(fut.key)
            if fut.status == "error":  # the task itself failed, not the run
                if not isinstance(row[1], KilledWorker):   # infrastructure: not a result
                    stats["not_stored"] += 1
                    stats["first_problem"] = stats["first_problem"] or _error_text(row[1])
                    fut.release()
                    continue
                row = {"status": "error", "error": _error_text(row[1]), "reconverged": False,
                       "failures": _draw_here(campaign, spec), "wall_s": 0.0, "worker": ""}
            stats["stored"] += store.add(spec, row)
            stats["task_s"] += float(row.get("wall_s", 0.0))
            ok += bool(row.get("reconverged"))
            seen += 1
            fut.release()
            if bar is not None:
                bar.set_postfix_str(f"re-converged {100 * ok / seen:.1f} %", refresh=False)
                bar.update(1)
            if on_row is not None:
                on_row(spec, row)
    finally:
        stats["elapsed_s"] = time.perf_counter() - t0
        if bar is not None:
            bar.close()
        for fut in futures:
            if fut.key in by_key:
                fut.cancel()
        try:
            client.unregister_worker_plugin(name)
        except Exception:  # noqa: BLE001 - the client may already be gone
            pass
    return stats
