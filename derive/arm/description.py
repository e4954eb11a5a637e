"""Read one arm's description: ``load_description("planar3")`` and friends.

Accepted inputs (formats in robots/README.md):

- a bare robot name, resolved to ``robots/<name>.yaml``, ``.yml``, then ``.urdf``
  (:func:`derive.sources.resolve_path`);
- a path to a DH YAML file (:mod:`derive.arm.dh`);
- a path to a YAML wrapper around a URDF file (a document with an ``urdf`` field);
- a path to a bare ``.urdf`` file (:mod:`derive.arm.urdf`), or a xacro file (``.xacro``,
  :mod:`derive.arm.xacro`);
- a path to an MJCF file (``.xml``, ``.mjcf``, :mod:`derive.arm.mjcf`, read through MuJoCo),
  bare or in a YAML wrapper with an ``mjcf`` field.

This is the dispatch above the three readers; the file handling they share (YAML with line
numbers, paths, :class:`~derive.sources.LoadOptions`) is :mod:`derive.sources`. Every problem
with the input raises :class:`~derive.description.DescriptionError` naming the file, the dotted
field path and the offending value; YAML-related errors also give the line number.
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path
from typing import Optional, Union

from derive.checks import check_identifier
from derive.description import DescriptionError, RobotDescription, with_actuator_effort
from derive.schema import MJCF_WRAPPER_SCHEMA, URDF_WRAPPER_SCHEMA, validate
from derive.sources import (COMMAND_LINE, MJCF_SUFFIXES, URDF_SUFFIXES, YAML_SUFFIXES,
                            LoadOptions, display_path, is_system_file, line_of, read_yaml,
                            resolve_path)
from derive.arm.dh import EXTRA_FIELDS, description_from_dh
from derive.arm import mjcf as _mjcf
from derive.arm import urdf as _urdf

__all__ = ["load_description", "description_from_dict"]


#: The wrapped file's field: its schema and the word for it in errors.
_WRAPPED = {"urdf": (URDF_WRAPPER_SCHEMA, "URDF"), "mjcf": (MJCF_WRAPPER_SCHEMA, "MJCF")}


def _wrapper_description(doc: dict, source: str, base_dir: Path,
                         options: LoadOptions) -> RobotDescription:
    if "urdf" in doc and "mjcf" in doc:
        raise DescriptionError(source, "mjcf", "a wrapper names one file: give urdf or mjcf, "
                                               "not both")
    key = "urdf" if "urdf" in doc else "mjcf"
    schema, word = _WRAPPED[key]
    validate(doc, schema, source)
    wrapped = base_dir / doc[key]
    if not wrapped.is_file():
        raise DescriptionError(source, key, f"{word} file {doc[key]!r} not found "
                                            f"(looked in {display_path(base_dir)})")
    friction = {joint: {kind: float(values[key]) for key, kind in EXTRA_FIELDS.items()
                        if key in values}
                for joint, values in doc.get("friction", {}).items()}
    desc = _from_urdf(
        options, wrapped, source=display_path(wrapped), name=doc["name"],
        notes=doc["notes"].strip(),
        base_link=options.base or doc.get("base_link"), tip_link=options.tip or doc.get("tip_link"),
        gravity=doc.get("gravity"), actuators=doc.get("actuators"), friction=friction,
        inertia_check=doc.get("inertia_check", "physical"), options_source=source,
        **options.urdf_kwargs())
    names = [j.name for j in desc.joints]
    efforts = doc.get("actuator_effort", {})
    for joint in efforts:
        if joint not in names:
            raise DescriptionError(source, f"actuator_effort.{joint}", f"unknown moving joint "
                                   f"{joint!r} (moving joints: {', '.join(names)})")
    joints = tuple(with_actuator_effort(j, efforts.get(j.name), source,
                                        f"actuator_effort.{j.name}") for j in desc.joints)
    return replace(desc, source=source, joints=joints, payload=dict(doc.get("payload", {})),
                   uncertainty=doc.get("uncertainty"))  # source: the file loaded, the wrapper


def description_from_dict(doc, source: str = "<memory>",
                          base_dir: Union[str, Path, None] = None,
                          options: Optional[LoadOptions] = None) -> RobotDescription:
    """Build a description from an already parsed YAML document.

    Parameters
    ----------
    doc : dict
        A DH document, or a URDF wrapper (recognised by its ``urdf`` field).
    source : str
        Name used in errors and recorded as ``RobotDescription.source``.
    base_dir : str or Path, optional
        Directory a wrapper's ``urdf`` path is relative to (default: current directory).
    options : LoadOptions, optional
        Command-line choices; ``name`` replaces the document's ``name``.
    """
    options = options or LoadOptions()
    if options.name is not None:
        _check_name(options.name)
        if isinstance(doc, dict):
            doc = {**doc, "name": options.name}
    if isinstance(doc, dict) and ("urdf" in doc or "mjcf" in doc):
        return _wrapper_description(doc, source, Path(base_dir or "."), options)
    for flag, value in (("--base", options.base), ("--tip", options.tip)):
        if value is not None:
            raise DescriptionError(COMMAND_LINE, flag, f"{flag} {value!r} applies to URDF and "
                                   f"MJCF descriptions only; {source} is a DH table")
    return description_from_dh(doc, source, keep_angles=options.keep_angles)


def _from_urdf(options: LoadOptions, path, *args, **kwargs) -> RobotDescription:
    """:func:`derive.arm.urdf.description_from_urdf` (or, for an MJCF ``path``,
    :func:`derive.arm.mjcf.description_from_mjcf`), with errors about chain ends given on the
    command line blamed on the command line (``--base``, ``--tip``)."""
    reader = (_mjcf.description_from_mjcf if Path(path).suffix.lower() in MJCF_SUFFIXES
              else _urdf.description_from_urdf)
    try:
        return reader(path, *args, **kwargs)
    except DescriptionError as err:
        flag = {"base_link": ("--base", options.base), "tip_link": ("--tip", options.tip)}
        name, given = flag.get(err.field, (None, None))
        if given is None:
            raise
        raise DescriptionError(COMMAND_LINE, name, err.message) from None


def _check_name(name: str) -> str:
    return check_identifier(name, COMMAND_LINE, "--name")


def _load_yaml(path: Path, options: LoadOptions) -> RobotDescription:
    source = display_path(path)
    doc, node = read_yaml(path, source)
    try:
        return description_from_dict(doc, source, path.parent, options)
    except DescriptionError as err:
        if err.source != source or not err.field or "(line " in err.message:
            raise
        raise DescriptionError(source, err.field,
                               f"{err.message} (line {line_of(node, err.field)})") from None


def load_description(name_or_path: Union[str, Path],
                     options: Optional[LoadOptions] = None) -> RobotDescription:
    """Load a robot description by robot name or file path.

    Parameters
    ----------
    name_or_path : str or Path
        A bare name such as ``"planar3"`` (looked up in :data:`~derive.sources.ROBOTS_DIR`:
        ``<name>.yaml``, ``<name>.yml``, then ``<name>.urdf``), or a path to a
        ``.yaml``/``.yml``/``.urdf``/``.xacro`` file.
    options : LoadOptions, optional
        Command-line choices (default none).

    Returns
    -------
    RobotDescription
        With ``source`` the file it came from (repository-relative when inside it).

    Raises
    ------
    DescriptionError
        For unknown names (listing the available robots) and for any malformed input.
    """
    text = str(name_or_path)
    path = resolve_path(name_or_path)
    if is_system_file(path):
        raise DescriptionError(display_path(path), "arms", "this file describes a cooperating "
                               "system, not one robot; load it with derive.system.load_system "
                               "or derive.load")
    options = options or LoadOptions()
    if path.suffix.lower() in YAML_SUFFIXES:
        return _load_yaml(path, options)
    if path.suffix.lower() in URDF_SUFFIXES + MJCF_SUFFIXES:
        name = _check_name(options.name) if options.name is not None else None
        return _from_urdf(options, path, source=display_path(path), name=name,
                          base_link=options.base, tip_link=options.tip,
                          options_source=display_path(path), **options.urdf_kwargs())
    raise DescriptionError(text, "", f"unsupported file type {path.suffix!r}; "
                                     "expected .yaml, .yml, .urdf, .xacro or .xml (MJCF)")
