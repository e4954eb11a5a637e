"""The one-paragraph error of ``python -m codegen gen``, whatever stage fails.

Generation runs through six user-visible stages (docs/urdf.md, "Errors"): ``description``
(reading the file), ``derivation`` (the symbolic model, its function specs and equations),
``CasADi conversion``, ``emission`` (C source and rendered files), ``compilation`` (the
compile check) and ``writing the output``. A failure in any of them becomes one paragraph on
stderr naming the robot, the stage, the exception and what to do, and exit status
:data:`EXIT_FAILURE`. The previous output is never touched (the pipeline writes into a
temporary directory and swaps it in last).
"""

from __future__ import annotations

import textwrap

__all__ = ["EXIT_FAILURE", "STAGES", "PIPELINE_STAGES", "stage_of", "mark_stage", "paragraph"]

#: Exit status of every failed generation.
EXIT_FAILURE = 2

#: User-visible stages, in order.
STAGES = ("description", "derivation", "CasADi conversion", "emission", "compilation",
          "writing the output")

#: Stage of each timed pipeline step (``codegen.pipeline.generate`` progress names).
PIPELINE_STAGES = {"derive": "derivation", "specs": "derivation", "latex": "derivation",
                   "casadi": "CasADi conversion", "C": "emission", "render": "emission",
                   "compile check": "compilation"}

_ADVICE = {
    "description": "Fix the description, or give the name of a robot under robots/ or the "
                   "path of a description file, and run again.",
    "derivation": "If the description is right, this is a defect of the derivation: please "
                  "report it with the description file.",
    "CasADi conversion": "This is a defect of code generation: please report it with the "
                         "description file.",
    "emission": "This is a defect of code generation: please report it with the description "
                "file.",
    "compilation": "Install a C compiler or set CC to one, or pass --no-compile to skip the "
                   "check (the package then builds on first use or runs on its CasADi "
                   "fallback).",
    "writing the output": "Choose with --out a directory whose parent is writable and that is "
                          "missing, empty or a package generated earlier.",
}
_INPUT_ADVICE = _ADVICE["description"]
_MAX_MESSAGE = 700


def mark_stage(exc: BaseException, stage: str) -> BaseException:
    """Record on ``exc`` the stage it escaped from (the first mark wins); returns ``exc``."""
    if getattr(exc, "codegen_stage", None) is None:
        try:
            exc.codegen_stage = stage
        except AttributeError:  # exceptions without a __dict__
            pass
    return exc


def stage_of(exc: BaseException, default: str) -> str:
    """The user-visible stage recorded on ``exc`` (:func:`mark_stage`), else ``default``."""
    stage = getattr(exc, "codegen_stage", None)
    return PIPELINE_STAGES.get(stage, stage) if stage else default


def paragraph(robot: str, stage: str, exc: BaseException) -> str:
    """The error paragraph (wrapped at 100 columns, no blank line inside).

    Lines break at spaces only: a file path or any other long word stays whole, so that it can
    be copied from the terminal.

    Input errors (``ValueError`` subclasses such as ``DescriptionError``) get the advice of
    the description stage wherever they were found; everything else the advice of its stage.
    """
    message = " ".join(str(exc).split()) or "(no message)"
    if len(message) > _MAX_MESSAGE:
        message = message[:_MAX_MESSAGE - 3] + "..."
    advice = _INPUT_ADVICE if isinstance(exc, ValueError) and stage in (
        "description", "derivation") else _ADVICE.get(stage, "")
    text = (f"error: robot {robot!r}: {stage} failed ({type(exc).__name__}): "
            f"{message.rstrip('.')}. {advice}")
    return textwrap.fill(text, 100, break_long_words=False, break_on_hyphens=False)
