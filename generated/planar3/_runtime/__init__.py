# generated from runtime/__init__.py, do not edit
"""What every generated package carries beside its generated files (numpy and the standard
library only; relative imports inside).

The code generator copies this folder whole into each package as the subpackage ``_runtime``
(``generated/planar3/_runtime/``); the package's ``__init__.py`` imports it by plain relative
imports. Modules:

- :mod:`~runtime.library`: lazily loaded generated functions (ctypes on the compiled library,
  the serialized CasADi functions as fallback);
- :mod:`~runtime.build`: compiling a package's C sources into its shared library;
- :mod:`~runtime.kinematics`: the inverse kinematics of a system's arms and the rotation
  vector (also used by the numeric reference);
- :mod:`~runtime.binding`: the ctypes gains struct and C entry points both controllers share;
- :mod:`~runtime.concurrent`, :mod:`~runtime.concurrent_gains`: the concurrent-actuation
  controller class and its default-gain rule;
- :mod:`~runtime.cooperative`, :mod:`~runtime.cooperative_options`,
  :mod:`~runtime.cooperative_gains`, :mod:`~runtime.patterns`: the cooperative controller
  class, its keyword resolution (shared with the oracle in ``reference/``), its default-gain
  rule and its failure patterns;
- ``cooperative_projection.h``: the projections of the cooperative C controller (included by
  ``<system>_cooperative.c``).
"""

__all__ = []
