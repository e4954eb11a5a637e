"""Identification of a robot's dynamic parameters on its generated package.

Three stages, each a function returning numpy arrays and dataclasses, and a command of
``python -m identify``:

- :func:`design` (``design``): an excitation trajectory, a periodic Fourier series per joint
  that starts and ends at rest within the joint limits, minimising the conditioning of the
  base regressor (CasADi + IPOPT);
- :func:`fit` (``fit``): base parameters by OLS and WLS with their standard deviations, then
  physically consistent standard parameters, from a CSV of positions and torques;
- :func:`validate` (``validate``): torque prediction errors on another file.

:func:`controller_start` turns an ``identified.json`` into a controller's initial estimate and
projection box. Only the generated package's functions are used at run time (never the
symbolic model); docs/identification.md states the defaults.
"""

from .controller import controller_start
from .errors import IdentifyError
from .excitation import Excitation, design
from .identification import Identification, Validation, fit, load_identified, validate

__all__ = ["design", "fit", "validate", "controller_start", "load_identified", "Excitation",
           "Identification", "Validation", "IdentifyError"]
