"""Files in, documents out: the input side shared by every description reader.

The readers of an arm (:mod:`derive.arm.dh`, :mod:`derive.arm.urdf`, :mod:`derive.arm.xacro`,
dispatched by :mod:`derive.arm.description`) and of a system (:mod:`derive.system.description`)
take from here, and nothing here imports a reader:

- :data:`ROBOTS_DIR`, :func:`resolve_path` (a bare name to ``robots/<name>.yaml``, ``.yml``,
  ``.urdf``, then ``.xml``), :func:`available_robots`, :func:`available_systems`;
- :func:`is_system_file`, which tells the two model kinds apart (a YAML mapping with an
  ``arms`` list is a cooperating system, anything else one arm);
- :class:`YamlLoader` and :func:`read_yaml` (safe YAML with line numbers, duplicate keys and
  runaway aliases rejected), :func:`line_of` (the line of a dotted field path),
  :func:`display_path` (paths as recorded in descriptions);
- :class:`LoadOptions`, what the command line adds to a description file (docs/urdf.md).

Every problem with the input raises :class:`~derive.description.DescriptionError` naming the file,
the dotted field path and the offending value; YAML-related errors also give the line number.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path
from typing import Optional, Union

import yaml

from derive.description import DescriptionError
from derive.schema import field_path

__all__ = ["ROBOTS_DIR", "REPO_ROOT", "COMMAND_LINE", "YAML_SUFFIXES", "URDF_SUFFIXES",
           "MJCF_SUFFIXES", "NAME_SUFFIXES", "LoadOptions", "YamlLoader", "display_path",
           "read_yaml", "line_of", "resolve_path", "is_system_file", "available_robots",
           "available_systems"]


@dataclass(frozen=True)
class LoadOptions:
    """Choices made outside the description file (the command line's flags).

    Attributes
    ----------
    name : str, optional
        Robot name replacing the file's (``--name``); must obey :mod:`derive.names`.
    base, tip : str, optional
        Chain ends of a URDF or MJCF (``--base``, ``--tip``), replacing a wrapper's
        ``base_link`` and ``tip_link``.
    urdf_friction : bool
        URDF ``<dynamics damping friction>`` (MJCF ``damping``, ``frictionloss``) as viscous
        and Coulomb columns (default on; ``--no-urdf-friction``).
    keep_angles : bool
        Keep URDF angles near a multiple of pi/2 as written (``--keep-angles``).
    package_paths : tuple of str
        ROS package directories for xacro files (``--package-path``, repeatable).
    """

    name: Optional[str] = None
    base: Optional[str] = None
    tip: Optional[str] = None
    urdf_friction: bool = True
    keep_angles: bool = False
    package_paths: tuple = ()

    def urdf_kwargs(self) -> dict:
        """The keywords of :func:`derive.arm.urdf.description_from_urdf` these options set."""
        return dict(urdf_friction=self.urdf_friction, keep_angles=self.keep_angles,
                    package_paths=tuple(self.package_paths))


#: The ``source`` of errors about command-line flags.
COMMAND_LINE = "command line"

#: Directory of the shipped robot descriptions.
ROBOTS_DIR = Path(__file__).resolve().parents[1] / "robots"
#: The repository, which recorded paths are relative to (:func:`display_path`).
REPO_ROOT = ROBOTS_DIR.parent
YAML_SUFFIXES = (".yaml", ".yml")
URDF_SUFFIXES = (".urdf", ".xacro")
MJCF_SUFFIXES = (".xml", ".mjcf")
#: Suffixes a bare robot name is looked up with, in order.
NAME_SUFFIXES = YAML_SUFFIXES + (".urdf", ".xml")


class YamlLoader(yaml.SafeLoader):
    """Safe YAML loader that also reads YAML 1.2 floats without a dot (``1e-3``)."""


YamlLoader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^[-+]?(?:[0-9][0-9_]*)(?:\.[0-9_]*)?[eE][-+]?[0-9]+$"),
    list("-+0123456789"))


def display_path(path: Path) -> str:
    """Path as recorded in descriptions: repository-relative when inside the repository."""
    try:
        return path.resolve().relative_to(REPO_ROOT).as_posix()
    except ValueError:
        return str(path)


def is_system_file(path) -> bool:
    """Whether ``path`` is a YAML mapping with an ``arms`` field (a cooperating system)."""
    p = Path(path)
    if p.suffix.lower() not in YAML_SUFFIXES or not p.is_file():
        return False
    try:
        doc = yaml.load(p.read_text(encoding="utf-8"), Loader=YamlLoader)  # noqa: S506
    except Exception:  # unreadable or invalid: the robot loader reports it
        return False
    return isinstance(doc, dict) and "arms" in doc


def available_robots() -> list:
    """Names of the single robots shipped in ``robots/`` (stems of their files).

    Cooperating-system files (:func:`is_system_file`) are listed by :func:`available_systems`
    instead.
    """
    return sorted({p.stem for p in ROBOTS_DIR.iterdir()
                   if p.suffix in NAME_SUFFIXES and not is_system_file(p)})


def available_systems() -> list:
    """Names of the cooperating systems shipped in ``robots/``."""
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


def line_of(root, field: str) -> int:
    """1-based line of the deepest YAML node found along the dotted ``field`` path.

    Parameters
    ----------
    root : yaml.Node
        The node tree of the document (second item of :func:`read_yaml`).
    field : str
        A dotted path such as ``"arms[1].grasp"``.
    """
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
    loader = YamlLoader(text)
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


def resolve_path(name_or_path: Union[str, Path]) -> Path:
    """The file a robot or system name, or a path, stands for.

    A bare name is looked up in :data:`ROBOTS_DIR` as ``<name>.yaml``, ``<name>.yml``,
    ``<name>.urdf``, then ``<name>.xml`` (MJCF).

    Raises
    ------
    DescriptionError
        For unknown names (listing the available robots and systems) and missing files.
    """
    text = str(name_or_path)
    path = Path(text)
    if not isinstance(name_or_path, Path) and path.suffix == "" and "/" not in text \
            and "\\" not in text:
        for suffix in NAME_SUFFIXES:
            candidate = ROBOTS_DIR / f"{text}{suffix}"
            if candidate.is_file():
                return candidate
        known = available_robots() + available_systems()
        raise DescriptionError(display_path(ROBOTS_DIR), "", f"unknown robot {text!r}; "
                               f"available: {', '.join(known) or 'none'}")
    if not path.is_file():
        raise DescriptionError(text, "", f"file {text!r} not found")
    return path
