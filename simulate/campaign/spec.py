"""What a campaign is, independent of the controller kind: run specs, seeds, the campaign record.

A campaign is a list of :class:`RunSpec` (one per pattern and sample) and two functions of a
controller *kind* (see ``docs/campaigns.md``, "Adding a controller kind"):

``draw(context, spec) -> list of dict``
    the failures of the run (each with at least ``time``, ``mode`` and ``value``, plus where the
    failure is, e.g. ``joint`` and ``actuator``), drawn from ``numpy.random.default_rng(spec.seed)``
    only, so that a run is the same wherever and whenever it executes;
``run(context, spec, failures, packages) -> dict``
    simulates the run and returns the result fields of :data:`RESULT_FIELDS`; ``packages`` maps
    each shipped package name to its directory on the worker.

and optionally ``prepare(context, packages)``, called once per worker process before its first
run (load and compile what every run needs, so that a run's wall time is the run alone).
All are module-level functions (pickled by reference) and ``context`` is plain picklable data
shipped once to every worker.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass, field
from typing import Any, Callable, Optional, Sequence

__all__ = ["RunSpec", "Campaign", "run_seed", "make_specs", "pattern_subset", "RESULT_FIELDS",
           "definition_digest"]

#: What ``run`` returns (the engine adds ``status``, ``error``, ``wall_s`` and ``worker``):
#: ``reconverged`` (bool), ``reconverge_s`` (s after the last failure, or None),
#: ``final_window_max`` (max over coordinates of ``error_max``), ``error_max`` (per tracked
#: coordinate: max ``|e_i|`` over the final window), ``failed_coordinates`` (1-based indices of
#: the coordinates that lost an actuator), ``feasible`` (bool: the kind's rule found the drawn
#: failures within what the remaining actuators can carry; such a run that does not re-converge
#: is not counted as the controller's failure) and ``metrics`` (every other figure, JSON-able).
RESULT_FIELDS = ("reconverged", "reconverge_s", "final_window_max", "error_max",
                 "failed_coordinates", "feasible", "metrics")


def run_seed(campaign_seed: int, label: str, sample: int) -> int:
    """Seed of one run from the campaign seed, the pattern and the sample number.

    ``sha256("<campaign_seed>/<label>/<sample>")``, first 8 bytes, big-endian, shifted right
    once (a non-negative 63-bit integer, storable as an SQLite INTEGER). It depends on the
    pattern's label, not on its position, so a run keeps its seed when the pattern list is
    filtered or reordered.

    Parameters
    ----------
    campaign_seed : int
    label : str
        The pattern's text key (:attr:`RunSpec.label`).
    sample : int
        0-based sample number.

    Returns
    -------
    int
        In ``[0, 2**63)``.
    """
    text = f"{int(campaign_seed)}/{label}/{int(sample)}".encode()
    return int.from_bytes(hashlib.sha256(text).digest()[:8], "big") >> 1


@dataclass(frozen=True)
class RunSpec:
    """One run of a campaign.

    Attributes
    ----------
    index : int
        Position in the campaign (pattern-major, then sample).
    pattern_id : int
        Position of the pattern in the campaign's pattern list.
    pattern : tuple
        The kind's pattern (hashable plain data, e.g. ``((1, 1), (3, 2))``: joint 1 actuator 1
        and joint 3 actuator 2 fail).
    label : str
        Text key of the pattern, unique in the campaign (e.g. ``"J1A1+J3A2"``).
    sample : int
        0-based sample number.
    seed : int
        :func:`run_seed` of (campaign seed, label, sample).
    """

    index: int
    pattern_id: int
    pattern: tuple
    label: str
    sample: int
    seed: int

    @property
    def key(self) -> str:
        """Unique key of the run in its campaign (the results store's primary key)."""
        return f"{self.label}#{self.sample}"


def make_specs(patterns: Sequence[tuple], labels: Sequence[str], samples: int,
               campaign_seed: int) -> tuple:
    """All runs of ``patterns x range(samples)``, pattern-major.

    Raises
    ------
    ValueError
        Two patterns share a label.
    """
    if len(set(labels)) != len(labels):
        raise ValueError("pattern labels are not unique")
    specs, k = [], 0
    for pid, (pat, lab) in enumerate(zip(patterns, labels)):
        for s in range(samples):
            specs.append(RunSpec(k, pid, tuple(pat), lab, s, run_seed(campaign_seed, lab, s)))
            k += 1
    return tuple(specs)


def pattern_subset(patterns: Sequence, max_patterns: Optional[int], seed: int) -> list:
    """``max_patterns`` of ``patterns`` drawn without replacement with ``seed`` (in their
    order), or all of them when ``max_patterns`` is ``None`` or not smaller (either kind)."""
    patterns = list(patterns)
    if max_patterns is not None and max_patterns < len(patterns):
        import numpy as np

        keep = sorted(np.random.default_rng(seed).choice(len(patterns), size=max_patterns,
                                                         replace=False))
        patterns = [patterns[k] for k in keep]
    return patterns


def definition_digest(definition: dict) -> str:
    """sha256 (hex) of a campaign definition in canonical JSON."""
    text = json.dumps(definition, sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(text.encode()).hexdigest()


@dataclass(frozen=True)
class Campaign:
    """A campaign of one controller kind, ready for :func:`simulate.campaign.engine.execute`.

    Attributes
    ----------
    kind : str
        Controller kind, e.g. ``"concurrent"``.
    definition : dict
        JSON-able; everything that determines the records (robot, scenario, seed, samples,
        draw ranges, package digests, ...). Stored with the results and compared on resume.
    specs : tuple of RunSpec
    draw, run : callable
        Module-level functions of the kind (see the module docstring).
    context : object
        Picklable data both functions take; shipped once to every worker.
    packages : tuple of Package
        Generated packages the runs load (shipped with the job, checked by digest).
    prepare : callable, optional
        ``prepare(context, packages)`` once per worker process (see the module docstring).
    coordinates : tuple of str
        Labels of the tracked coordinates (``error_max`` entries), e.g. ``("q1", "q2")``.
    """

    kind: str
    definition: dict
    specs: tuple
    draw: Callable[[Any, RunSpec], list]
    run: Callable[[Any, RunSpec, list, dict], dict]
    context: Any
    packages: tuple = ()
    coordinates: tuple = field(default_factory=tuple)
    prepare: Optional[Callable[[Any, dict], None]] = None

    @property
    def token(self) -> str:
        """Short digest identifying the campaign (its definition) on the workers."""
        return definition_digest({"kind": self.kind, **self.definition})[:16]
