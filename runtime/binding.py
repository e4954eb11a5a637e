"""The ctypes side of a generated controller: its gains struct and its C entry points.

Both generated controllers (``<robot>_concurrent.h``, ``<robot>_cooperative.h``) lay their
gains struct out the same way, from the law's parameter table: ``int`` flags (the switches,
after any leading ones), then one ``double`` or ``double[size]`` field per parameter, in the
table's order. Their C entry points are the same too: ``<robot>_<controller>_step`` and
``_rhs`` take the state's address and array addresses and return 0 on success, and
``_state_size`` gives ``sizeof`` of the state, which must equal the Python struct's.
:class:`CompiledController` is what both controller classes share on top: which backend runs,
binding on first use; :func:`bound_class` makes the class of one package.
Numpy and the standard library only.
"""

from __future__ import annotations

import ctypes

__all__ = ["gains_struct", "StepFunctions", "CompiledController", "bound_class"]


def gains_struct(parameters, switches, sizes: dict, flags=()):
    """The ``ctypes.Structure`` of a controller's gains, field for field as in its header.

    Parameters
    ----------
    parameters : sequence of dict
        The law's parameter table (``name`` and ``size`` of each), in C order.
    switches : sequence of str
        Names of the ``int`` switches of the struct.
    sizes : dict
        ``{size kind: array length}``; the kind ``"scalar"`` is a plain ``double``.
    flags : sequence of str
        Further ``int`` fields before the switches (``use_base``).

    Returns
    -------
    type
        A ``ctypes.Structure`` subclass named ``Gains``.
    """
    d = ctypes.c_double
    fields = [(name, ctypes.c_int) for name in list(flags) + list(switches)]
    fields += [(prm["name"], d if prm["size"] == "scalar" else d * int(sizes[prm["size"]]))
               for prm in parameters]
    return type("Gains", (ctypes.Structure,), {"_fields_": fields})


class StepFunctions:
    """``<robot>_<controller>_step`` and ``_rhs`` of the compiled library, checked once.

    Parameters
    ----------
    library : Library
        The package's loaded library (``backend() == "c"``).
    controller : str
        The controller's C name (``"concurrent"``, ``"cooperative"``).
    state_type : type
        The Python ``ctypes.Structure`` of the state; its size must match the library's.
    n_step, n_rhs : int
        Number of pointer arguments of the step and the right-hand side (state included).

    Raises
    ------
    RuntimeError
        If the library's state layout differs from ``state_type``.
    """

    def __init__(self, library, controller: str, state_type, n_step: int, n_rhs: int):
        cd, robot = library._cdll, library.robot
        self.robot = robot
        self.functions = []
        for suffix, count in (("step", n_step), ("rhs", n_rhs)):
            fn = getattr(cd, f"{robot}_{controller}_{suffix}")
            fn.argtypes = [ctypes.c_void_p] * count
            fn.restype = ctypes.c_int
            self.functions.append(fn)
        size = getattr(cd, f"{robot}_{controller}_state_size")
        size.restype = ctypes.c_long
        if size() != ctypes.sizeof(state_type):
            raise RuntimeError(f"{robot}: controller state layout differs from the library")

    def call(self, which: int, state, addresses) -> None:
        """Run the step (``which = 0``) or the right-hand side (1) on ``state``.

        Parameters
        ----------
        which : int
        state : ctypes.Structure
            The controller's state.
        addresses : sequence of int
            Addresses of the input and output arrays, in C argument order.

        Raises
        ------
        RuntimeError
            On a non-zero status.
        """
        status = self.functions[which](ctypes.addressof(state), *addresses)
        if status != 0:
            raise RuntimeError(f"{self.robot}: controller returned status {status}")


class CompiledController:
    """Mixin of the generated controller classes: the backend, bound on first use.

    A subclass sets :attr:`FALLBACK` and defines ``_bind()``, which sets ``self._c`` to a
    :class:`StepFunctions` (compiled library) or ``False`` (fallback); ``self._c`` is ``None``
    until then.
    """

    #: Name of the backend without the compiled library.
    FALLBACK = "numpy"
    _c = None

    def backend(self) -> str:
        """``"c"`` (the compiled controller) or :attr:`FALLBACK` (the printed kernels in numpy);
        loads the library on first use."""
        return "c" if self._compiled() else self.FALLBACK

    def _compiled(self) -> bool:
        """Whether the compiled controller runs (binding it on first use)."""
        if self._c is None:
            self._bind()
        return bool(self._c)

    def _bind(self) -> None:
        raise NotImplementedError


def bound_class(base: type, summary: str, attrs: dict) -> type:
    """The subclass of a controller class bound to one package, named and documented like it.

    Parameters
    ----------
    base : type
        ``ConcurrentController`` or ``CooperativeController``.
    summary : str
        First line of the docstring (the package's robot and sizes); the rest is the base
        class's (parameters, notes).
    attrs : dict
        Class attributes (configuration, library, nominal parameters).

    Returns
    -------
    type
    """
    doc = summary + "\n\n" + (base.__doc__ or "").split("\n", 1)[-1].lstrip("\n")
    return type(base.__name__, (base,), {**attrs, "__doc__": doc, "__module__": base.__module__})
