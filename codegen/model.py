"""What code generation needs from a model: a protocol and the check of its metadata.

Any object with these members can be generated (:func:`codegen.pipeline.generate`); the serial
manipulator model of ``derive.load`` is one kind, a cooperating system another. Adding a model
kind means implementing :class:`GeneratableModel`; the pipeline does not change (see
docs/algorithms.md, "Adding a model kind or a controller").
"""

from __future__ import annotations

import dataclasses
import json
from typing import TYPE_CHECKING, Protocol, Sequence, runtime_checkable

if TYPE_CHECKING:  # types of the contract; derive is not imported at run time
    from derive.contract import ControllerLaw, PackageMetadata
    from derive.program import FunctionSpec

__all__ = ["GeneratableModel", "check_metadata"]


@runtime_checkable
class GeneratableModel(Protocol):
    """A model code generation can turn into a package."""

    @property
    def name(self) -> str:
        """Model name: C prefix of every symbol and the package name."""

    def function_specs(self) -> "Sequence[FunctionSpec]":
        """The model's functions, in the order of the generated files."""

    def controller_laws(self) -> "Sequence[ControllerLaw]":
        """The generated controllers (each names its spec in ``codegen.controllers``)."""

    def metadata(self) -> "PackageMetadata":
        """Facts for ``params.json``, headers and docs."""

    def latex_tex(self) -> str:
        """The model's equations as a LaTeX document."""

    def latex_markdown(self) -> str:
        """The model's equations as Markdown with math."""


_SIZED = (("joint_names", "n"), ("joint_types", "n"), ("actuators", "n"), ("theta", "p"),
          ("param_latex", "p"), ("base_param_expressions", "pb"), ("base_map", "pb"))


def check_metadata(meta, robot: str) -> dict:
    """Check a model's :class:`~derive.contract.PackageMetadata` early; return it as a dict.

    Raises
    ------
    ValueError
        Naming the offending field and value.
    """
    if not dataclasses.is_dataclass(meta) or not hasattr(meta, "as_dict"):
        raise ValueError(f"metadata of {robot!r} is a {type(meta).__name__}, not a "
                         f"PackageMetadata record")
    try:
        d = json.loads(json.dumps(meta.as_dict(), sort_keys=True, allow_nan=False))
    except (TypeError, ValueError) as exc:
        raise ValueError(f"metadata of {robot!r} is not JSON-able: {exc}") from None
    if d["robot"] != robot:
        raise ValueError(f"metadata robot {d['robot']!r} differs from model name {robot!r}")
    sizes = {"n": d["n"], "p": len(d["param_names"]), "pb": len(d["base_param_names"])}
    for key, size in _SIZED:
        if len(d[key]) != sizes[size]:
            raise ValueError(f"metadata of {robot!r}: {key} has {len(d[key])} entries, "
                             f"expected {sizes[size]}")
    p, pb = sizes["p"], sizes["pb"]
    if p < 1 or pb < 1:
        raise ValueError(f"metadata of {robot!r}: needs at least one parameter and one base "
                         f"parameter, got p={p}, pb={pb}")
    bad = [i for i, row in enumerate(d["base_map"]) if len(row) != p]
    if bad:
        raise ValueError(f"metadata of {robot!r}: base_map rows {bad} do not have {p} entries")
    if any(int(m) < 1 for m in d["actuators"]):
        raise ValueError(f"metadata of {robot!r}: actuators {d['actuators']} must be >= 1")
    return d
