"""Load robot descriptions: ``load_description("planar3")`` and friends.

Accepted inputs (formats in robots/README.md):

- a bare robot name, resolved to ``robots/<name>.yaml``, ``.yml``, then ``.urdf``;
- a path to a DH YAML file (:mod:`derive.dh`);
- a path to a YAML wrapper around a URDF file (a document with an ``urdf`` field);
- a path to a bare ``.urdf`` file (:mod:`derive.urdf`).

Every problem with the input raises :class:`~derive.description.DescriptionError` naming the file,
the dotted field path and the offending value; YAML-related errors also give the line number.
"""

from __future__ import annotations

import re
from dataclasses import replace
from pathlib import Path
from typing import Union

import yaml

from derive.description import DescriptionError, RobotDescription
from derive.dh import EXTRA_FIELDS, description_from_dh
from derive.schema import URDF_WRAPPER_SCHEMA, field_path, validate
from derive import urdf as _urdf

__all__ = ["ROBOTS_DIR", "available_robots", "available_systems", "resolve_path",
           "load_description", "description_from_dict", "read_yaml"]

#: Directory of the shipped robot descriptions.
ROBOTS_DIR = Path(__file__).resolve().parents[1] / "robots"
_REPO_ROOT = ROBOTS_DIR.parent
_YAML_SUFFIXES = (".yaml", ".yml")


class _Loader(yaml.SafeLoader):
    """Safe YAML loader that also reads YAML 1.2 floats without a dot (``1e-3``)."""


_Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^[-+]?(?:[0-9][0-9_]*)(?:\.[0-9_]*)?[eE][-+]?[0-9]+$"),
    list("-+0123456789"))


def _display(path: Path) -> str:
    """Path as recorded in descriptions: repository-relative when inside the repository."""
    try:
        return path.resolve().relative_to(_REPO_ROOT).as_posix()
    except ValueError:
        return str(path)


def available_robots() -> list:
    """Names accepted by :func:`load_description` (stems of the robot files in ``robots/``).

    Cooperating-system files (:func:`derive.system.is_system_file`) are listed by
    :func:`available_systems` instead.
    """
    from derive.system import is_system_file

    suffixes = _YAML_SUFFIXES + (".urdf",)
    return sorted({p.stem for p in ROBOTS_DIR.iterdir()
                   if p.suffix in suffixes and not is_system_file(p)})


def available_systems() -> list:
    """Names of the cooperating systems shipped in ``robots/``."""
    from derive.system import is_system_file

    return sorted({p.stem for p in ROBOTS_DIR.iterdir() if is_system_file(p)})


_MAX_NODES = 100_000


def _check_node_tree(root, source: str) -> None:
    """Reject duplicate mapping keys, and alias expansions that are cyclic or huge."""
    def path(link) -> list:  # links are (parent link, key) pairs, so pushing is O(1)
        out = []
        while link is not None:
            link, key = link
            out.append(key)
        return out[::-1]

    stack, count = [(root, None)], 0
    while stack:
        node, link = stack.pop()
        count += 1
        if count > _MAX_NODES:
            raise DescriptionError(source, field_path(path(link)[:1]), "the document expands to "
                                   f"more than {_MAX_NODES} nodes (recursive or nested aliases?)")
        if isinstance(node, yaml.MappingNode):
            seen = set()
            for key_node, value_node in node.value:
                key = key_node.value if isinstance(key_node, yaml.ScalarNode) else None
                if key is not None and key in seen:
                    raise DescriptionError(source, field_path(path((link, key))), "duplicate "
                                           f"key {key!r} (line {key_node.start_mark.line + 1})")
                seen.add(key)
                stack.append((value_node, (link, key)))
        elif isinstance(node, yaml.SequenceNode):
            stack.extend((item, (link, i)) for i, item in enumerate(node.value))


def _line_of(root, field: str) -> int:
    """1-based line of the deepest YAML node found along the dotted ``field`` path."""
    node, line = root, root.start_mark.line + 1
    for token in re.findall(r"\[\d+\]|[^.\[\]]+", field):
        if isinstance(node, yaml.SequenceNode) and token.startswith("[") \
                and int(token[1:-1]) < len(node.value):
            node = node.value[int(token[1:-1])]
            line = node.start_mark.line + 1
            continue
        hit = None
        if isinstance(node, yaml.MappingNode):
            hit = next(((k, v) for k, v in node.value if getattr(k, "value", None) == token),
                       None)
        if hit is None:
            break
        node, line = hit[1], hit[0].start_mark.line + 1
    return line


def read_yaml(path: Path, source: str):
    """Parse a YAML file with the safe loader: ``(document, node tree)``.

    Raises
    ------
    DescriptionError
        For unreadable files, YAML syntax errors (with line and column), duplicate keys.
    """
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise DescriptionError(source, "", f"cannot read the file: {exc}") from None
    loader = _Loader(text)
    try:
        node = loader.get_single_node()
        if node is None:
            raise DescriptionError(source, "", "the file is empty")
        _check_node_tree(node, source)
        return loader.construct_document(node), node
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" (line {mark.line + 1}, column {mark.column + 1})" if mark else ""
        what = getattr(exc, "problem", None) or str(exc)
        raise DescriptionError(source, "", f"invalid YAML: {what}{where}") from None
    finally:
        loader.dispose()


def _wrapper_description(doc: dict, source: str, base_dir: Path) -> RobotDescription:
    validate(doc, URDF_WRAPPER_SCHEMA, source)
    urdf_path = base_dir / doc["urdf"]
    if not urdf_path.is_file():
        raise DescriptionError(source, "urdf", f"URDF file {doc['urdf']!r} not found "
                                               f"(looked in {_display(base_dir)})")
    friction = {joint: {kind: float(values[key]) for key, kind in EXTRA_FIELDS.items()
                        if key in values}
                for joint, values in doc.get("friction", {}).items()}
    desc = _urdf.description_from_urdf(
        urdf_path, source=_display(urdf_path), name=doc["name"], notes=doc["notes"].strip(),
        base_link=doc.get("base_link"), tip_link=doc.get("tip_link"),
        gravity=doc.get("gravity"), actuators=doc.get("actuators"), friction=friction,
        inertia_check=doc.get("inertia_check", "physical"), options_source=source)
    return replace(desc, source=source)  # the file that was loaded: the wrapper


def description_from_dict(doc, source: str = "<memory>",
                          base_dir: Union[str, Path, None] = None) -> RobotDescription:
    """Build a description from an already parsed YAML document.

    Parameters
    ----------
    doc : dict
        A DH document, or a URDF wrapper (recognised by its ``urdf`` field).
    source : str
        Name used in errors and recorded as ``RobotDescription.source``.
    base_dir : str or Path, optional
        Directory a wrapper's ``urdf`` path is relative to (default: current directory).
    """
    if isinstance(doc, dict) and "urdf" in doc:
        return _wrapper_description(doc, source, Path(base_dir or "."))
    return description_from_dh(doc, source)


def _load_yaml(path: Path) -> RobotDescription:
    source = _display(path)
    doc, node = read_yaml(path, source)
    try:
        return description_from_dict(doc, source, path.parent)
    except DescriptionError as err:
        if err.source != source or not err.field or "(line " in err.message:
            raise
        raise DescriptionError(source, err.field,
                               f"{err.message} (line {_line_of(node, err.field)})") from None


def resolve_path(name_or_path: Union[str, Path]) -> Path:
    """The file a robot or system name, or a path, stands for.

    A bare name is looked up in :data:`ROBOTS_DIR` as ``<name>.yaml``, ``<name>.yml``, then
    ``<name>.urdf``.

    Raises
    ------
    DescriptionError
        For unknown names (listing the available robots and systems) and missing files.
    """
    text = str(name_or_path)
    path = Path(text)
    if not isinstance(name_or_path, Path) and path.suffix == "" and "/" not in text \
            and "\\" not in text:
        for suffix in _YAML_SUFFIXES + (".urdf",):
            candidate = ROBOTS_DIR / f"{text}{suffix}"
            if candidate.is_file():
                return candidate
        known = available_robots() + available_systems()
        raise DescriptionError(_display(ROBOTS_DIR), "", f"unknown robot {text!r}; "
                               f"available: {', '.join(known) or 'none'}")
    if not path.is_file():
        raise DescriptionError(text, "", f"file {text!r} not found")
    return path


def load_description(name_or_path: Union[str, Path]) -> RobotDescription:
    """Load a robot description by robot name or file path.

    Parameters
    ----------
    name_or_path : str or Path
        A bare name such as ``"planar3"`` (looked up in :data:`ROBOTS_DIR`: ``<name>.yaml``,
        ``<name>.yml``, then ``<name>.urdf``), or a path to a ``.yaml``/``.yml``/``.urdf`` file.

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
    from derive.system import is_system_file

    if is_system_file(path):
        raise DescriptionError(_display(path), "arms", "this file describes a cooperating "
                               "system, not one robot; load it with derive.system.load_system "
                               "or derive.load")
    if path.suffix.lower() in _YAML_SUFFIXES:
        return _load_yaml(path)
    if path.suffix.lower() == ".urdf":
        return _urdf.description_from_urdf(path, source=_display(path))
    raise DescriptionError(text, "", f"unsupported file type {path.suffix!r}; "
                                     "expected .yaml, .yml or .urdf")
