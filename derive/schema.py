"""JSON schemas (Draft 2020-12) of the robot-description YAML files, and their validation.

Two document kinds share this module (robots/README.md documents them field by field):

- :data:`DH_SCHEMA`: a Denavit-Hartenberg table with inertial data per link;
- :data:`URDF_WRAPPER_SCHEMA`: a URDF file plus what URDF cannot say (provenance notes, actuator
  counts, friction, the chain's base and tip); :data:`MJCF_WRAPPER_SCHEMA` the same around an
  MJCF file;
- :data:`SYSTEM_SCHEMA`: several arms holding one rigid object (a cooperating system, recognised
  by its ``arms`` field; see :mod:`derive.system`).

Every object sets ``additionalProperties: false``, so a misspelt field is an error rather than a
silently ignored default. :func:`validate` turns the most relevant jsonschema error into a
:class:`~derive.description.DescriptionError` with a dotted field path such as
``joints[2].inertial.mass`` (list indices are 0-based, as in the YAML file).
"""

from __future__ import annotations

from typing import Sequence

from jsonschema import Draft202012Validator
from jsonschema.exceptions import ValidationError, best_match

from derive.checks import C_IDENTIFIER, show
from derive.description import DescriptionError
from derive.names import identifier_problem

__all__ = ["DH_SCHEMA", "URDF_WRAPPER_SCHEMA", "MJCF_WRAPPER_SCHEMA", "SYSTEM_SCHEMA", "validate",
           "field_path"]

_IDENT = {"type": "string", "pattern": C_IDENTIFIER.pattern}
_NUMBER = {"type": "number"}
_NON_NEGATIVE = {"type": "number", "minimum": 0}
_POSITIVE = {"type": "number", "exclusiveMinimum": 0}
#: A number, or an expression string over ``pi`` and the declared symbols.
_EXPR = {"type": ["number", "string"]}


def _triple(item: dict) -> dict:
    return {"type": "array", "items": item, "minItems": 3, "maxItems": 3}


def _record(properties: dict, required: Sequence[str] = ()) -> dict:
    return {"type": "object", "additionalProperties": False, "properties": properties,
            "required": list(required)}


_POSE = _record({"xyz": _triple(_EXPR), "rpy": _triple(_EXPR)})
_LIMITS = _record({"lower": _EXPR, "upper": _EXPR, "velocity": _POSITIVE, "effort": _POSITIVE})
_INERTIA = _record({k: _NUMBER for k in ("ixx", "iyy", "izz", "ixy", "ixz", "iyz")},
                   required=("ixx", "iyy", "izz"))
_INERTIAL = _record({"mass": _NON_NEGATIVE, "com": _triple(_NUMBER), "inertia": _INERTIA},
                    required=("mass", "com", "inertia"))
_PARAMS = {"type": "array", "items": _NUMBER, "minItems": 10, "maxItems": 10}
_EXTRAS = {"rotor_inertia": _NON_NEGATIVE, "viscous": _NON_NEGATIVE,
           "coulomb": _NON_NEGATIVE, "offset_torque": _NUMBER}
_INERTIA_CHECK = {"enum": ["physical", "psd"]}
_NOTES = {"type": "string", "minLength": 1}
_GRAVITY = _triple(_NUMBER)
#: Per-actuator effort limits of one joint (N m or N), one per actuator.
_ACTUATOR_EFFORT = {"type": "array", "items": _POSITIVE, "minItems": 1}
#: The payload the arm may carry (projection boxes, docs/controller_defaults.md).
_PAYLOAD = _record({"mass_max": _NON_NEGATIVE, "reach": _POSITIVE})
#: Relative uncertainty of the nominal link parameters.
_UNCERTAINTY = {"type": "number", "minimum": 0, "maximum": 10}

_DH_JOINT = _record({
    "name": _IDENT,
    "type": {"enum": ["revolute", "prismatic"]},
    "a": _EXPR, "alpha": _EXPR, "d": _EXPR, "theta": _EXPR,
    "inertial": _INERTIAL,
    "params": _PARAMS,
    "inertia_check": _INERTIA_CHECK,
    **_EXTRAS,
    "actuators": {"type": "integer", "minimum": 1},
    "actuator_effort": _ACTUATOR_EFFORT,
    "limits": _LIMITS,
}, required=("type",))

#: Schema of a DH description file.
DH_SCHEMA = {
    "$schema": "https://json-schema.org/draft/2020-12/schema",
    **_record({
        "name": _IDENT,
        "convention": {"enum": ["standard", "modified"]},
        "notes": _NOTES,
        "gravity": _GRAVITY,
        "base": _POSE,
        "tool": _POSE,
        "symbols": {"type": "object", "propertyNames": {"pattern": C_IDENTIFIER.pattern},
                    "additionalProperties": _NUMBER},
        "joints": {"type": "array", "minItems": 1, "items": _DH_JOINT},
        "payload": _PAYLOAD,
        "uncertainty": _UNCERTAINTY,
    }, required=("name", "convention", "notes", "joints")),
}

_COUNT = {"type": "integer", "minimum": 1}

#: Fields of a YAML wrapper besides the file it wraps (``urdf`` or ``mjcf``).
_WRAPPER_FIELDS = {
    "name": _IDENT,
    "notes": _NOTES,
    "base_link": {"type": "string", "minLength": 1},
    "tip_link": {"type": "string", "minLength": 1},
    "gravity": _GRAVITY,
    "inertia_check": _INERTIA_CHECK,
    "actuators": {"anyOf": [_COUNT, {"type": "array", "items": _COUNT},
                            {"type": "object", "additionalProperties": _COUNT}]},
    "friction": {"type": "object", "additionalProperties": _record(_EXTRAS)},
    "actuator_effort": {"type": "object", "additionalProperties": _ACTUATOR_EFFORT},
    "payload": _PAYLOAD,
    "uncertainty": _UNCERTAINTY,
}


def _wrapper_schema(key: str) -> dict:
    return {"$schema": "https://json-schema.org/draft/2020-12/schema",
            **_record({**_WRAPPER_FIELDS, key: {"type": "string", "minLength": 1}},
                      required=("name", "notes", key))}


#: Schema of a YAML wrapper around a URDF file.
URDF_WRAPPER_SCHEMA = _wrapper_schema("urdf")
#: Schema of a YAML wrapper around an MJCF file (the same fields, ``mjcf`` for ``urdf``).
MJCF_WRAPPER_SCHEMA = _wrapper_schema("mjcf")

_NUMBERS = {"type": "array", "items": _NUMBER, "minItems": 1}
_OBJECT = _record({
    "inertial": _INERTIAL,
    "params": _PARAMS,
    "inertia_check": _INERTIA_CHECK,
    "pose": {"type": "array", "items": _NUMBER, "minItems": 3, "maxItems": 6},
})
_ARM = _record({
    "robot": {"type": "string", "minLength": 1},
    "base": _POSE,
    "grasp": _POSE,
    "q0": _NUMBERS,
}, required=("robot", "grasp"))

#: Schema of a cooperating-system file (arms holding one object).
SYSTEM_SCHEMA = {
    "$schema": "https://json-schema.org/draft/2020-12/schema",
    **_record({
        "name": _IDENT,
        "notes": _NOTES,
        "task": {"enum": ["planar", "spatial"]},
        "gravity": _GRAVITY,
        "object": _OBJECT,
        "arms": {"type": "array", "minItems": 2, "items": _ARM},
        "max_failures": {"type": "integer", "minimum": 0},
    }, required=("name", "notes", "task", "object", "arms")),
}

_TYPE_WORDS = {"number": "a number", "string": "an expression string", "integer": "an integer",
               "object": "a mapping", "array": "a list", "boolean": "true or false"}


def field_path(tokens: Sequence) -> str:
    """Dotted field path from path tokens: ``["joints", 2, "mass"]`` gives ``joints[2].mass``."""
    out = ""
    for t in tokens:
        out += f"[{t}]" if isinstance(t, int) else (f".{t}" if out else str(t))
    return out


def _leaf(tokens: list) -> str:
    """The field's own name, with trailing indices (``gravity[1]``), for messages."""
    strings = [i for i, t in enumerate(tokens) if isinstance(t, str)]
    return field_path(tokens[strings[-1]:]) if strings else "the document"


def _translate(err: ValidationError, source: str) -> DescriptionError:
    path, inst, kind, value = list(err.absolute_path), err.instance, err.validator, \
        err.validator_value
    leaf = _leaf(path)
    if kind == "additionalProperties":
        allowed = sorted(err.schema.get("properties", {}))
        extra = next(k for k in inst if k not in allowed)
        return DescriptionError(source, field_path(path + [extra]),
                                f"unknown field {extra!r} (allowed: {', '.join(allowed)})")
    if kind == "required":
        missing = next(k for k in value if k not in inst)
        return DescriptionError(source, field_path(path + [missing]),
                                f"required field {missing!r} is missing")
    if kind == "type":
        if isinstance(value, str):
            value = [value]
        words = " or ".join(_TYPE_WORDS.get(t, t) for t in value)
        if value == ["string"]:
            words = "a string"
        message = f"{leaf} must be {words}, got {show(inst)}"
    elif kind == "enum":
        message = f"{leaf} must be one of {', '.join(map(str, value))}, got {show(inst)}"
    elif kind in ("minimum", "exclusiveMinimum"):
        message = f"{leaf} must be {'>=' if kind == 'minimum' else '>'} {value}, got {inst}"
    elif kind in ("minItems", "maxItems"):
        lo, hi = err.schema.get("minItems"), err.schema.get("maxItems")
        count = f"exactly {lo}" if lo == hi else (f"at least {lo}" if kind == "minItems"
                                                  else f"at most {hi}")
        noun = "entry" if (lo if kind == "minItems" else hi) == 1 else "entries"
        message = f"{leaf} must have {count} {noun}, got {len(inst)}: {show(inst)}"
    elif kind == "pattern" and value == C_IDENTIFIER.pattern:
        message = f"{show(inst)} is not usable as a name: {identifier_problem(inst)}"
    elif kind == "minLength":
        message = f"{leaf} must not be empty"
    else:
        message = err.message
    return DescriptionError(source, field_path(path), message)


def validate(doc, schema: dict, source: str) -> None:
    """Validate ``doc`` against ``schema``.

    Parameters
    ----------
    doc : object
        The parsed YAML document.
    schema : dict
        :data:`DH_SCHEMA` or :data:`URDF_WRAPPER_SCHEMA`.
    source : str
        File name for the error.

    Raises
    ------
    DescriptionError
        For the most relevant violation (``jsonschema.exceptions.best_match``).
    """
    err = best_match(Draft202012Validator(schema).iter_errors(doc))
    if err is not None:
        raise _translate(err, source)
