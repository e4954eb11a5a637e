"""Generated robot packages (output of ``make gen ROBOT=<name>``): ``from generated import planar3``.

Each subdirectory is a self-contained package made by :func:`codegen.pipeline.generate`; do not
edit them by hand.
"""
