# generated from runtime/library.py, do not edit
"""Call a generated package's functions from Python: ctypes on the C library, CasADi fallback.

Part of the project's ``runtime/`` (numpy and the standard library; CasADi only for the
fallback), which every generated package carries as its subpackage ``_runtime``.

A :class:`Library` is created at import of the generated package and does nothing until the
first call. Then it loads ``build/lib<robot>.so``, compiling it first when it is missing or
stale (into the package's ``build/`` directory, or a per-user cache directory when the package
is read-only). Without a C compiler it warns once and evaluates the serialized CasADi functions
of ``<robot>_functions.casadi`` instead.

Calling convention of every function: each argument is one state (1-D, ``(k,)``) or a batch
(``(N, k)``; 1-D arguments are then shared by all states). Vector outputs come back as ``(r,)``
or ``(N, r)``, matrices as ``(r, c)`` or ``(N, r, c)``, always new C-contiguous arrays.

Per-call cost of a single state is kept to about a microsecond: each thread owns preallocated,
contiguous input and output buffers whose addresses are computed once; a call copies the
arguments into them (``buf[...] = arg`` converts lists and dtypes too), calls the C function
with the cached integer addresses, and returns a copy of the output buffer.
"""

from __future__ import annotations

import ctypes
import os
import threading
import warnings
from pathlib import Path

import numpy as np

from . import build

__all__ = ["Library", "Function", "frozen_array", "cache_dir"]


def frozen_array(values) -> np.ndarray:
    """A read-only float64 array (for module constants such as ``THETA``)."""
    a = np.array(values, dtype=float)
    a.flags.writeable = False
    return a


def cache_dir(robot: str, digest: str) -> Path:
    """Per-user build directory for read-only packages (``$XDG_CACHE_HOME`` or ``~/.cache``)."""
    root = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(root) / "failsafe-dyn" / f"{robot}-{digest[:16]}"


def _declare(cdll, robot: str, signatures: dict) -> dict:
    """The one table of ctypes signatures: ``{name: (single, batch)}`` foreign functions.

    ``int <robot>_<fn>(const double *in..., double *out...)`` and
    ``int <robot>_<fn>_batch(long n_states, const double *in..., double *out...)``.
    """
    table = {}
    for name, (inputs, outputs) in signatures.items():
        ptrs = [ctypes.c_void_p] * (len(inputs) + len(outputs))
        single = getattr(cdll, f"{robot}_{name}")
        single.argtypes, single.restype = ptrs, ctypes.c_int
        batch = getattr(cdll, f"{robot}_{name}_batch")
        batch.argtypes, batch.restype = [ctypes.c_long] + ptrs, ctypes.c_int
        table[name] = (single, batch)
    return table


class Library:
    """Lazily loaded functions of one generated package.

    Parameters
    ----------
    package_file : path-like
        Any file of the package (its ``__init__.py``); the package directory is its parent.
    robot : str
        Robot name, the C prefix.
    signatures : dict
        ``{fn: (((in_name, size), ...), ((out_name, rows, cols), ...))}`` in C argument order.
    sources : sequence of str
        File names of the package's C sources, in compile order.
    """

    def __init__(self, package_file, robot: str, signatures: dict, sources):
        self.package_dir = Path(package_file).resolve().parent
        self.robot = robot
        self.sources = tuple(sources)
        self.signatures = dict(signatures)
        self._lock = threading.Lock()
        self._backend = None
        self._table = None
        self._functions = {}

    def backend(self) -> str:
        """``"c"`` (ctypes) or ``"casadi"`` (fallback); loads the library if needed."""
        self.load()
        return self._backend

    def function(self, name: str) -> "Function":
        """The callable for function ``name`` (created once, bound on first call)."""
        if name not in self.signatures:
            raise KeyError(f"{self.robot} has no function {name!r}")
        f = self._functions.get(name)
        if f is None:
            f = self._functions[name] = Function(self, name, *self.signatures[name])
        return f

    def load(self) -> None:
        """Load the C library (building it if needed) or the CasADi fallback; idempotent."""
        if self._backend is not None:
            return
        with self._lock:
            if self._backend is not None:
                return
            try:
                path = self._library_path()
            except build.CompilerNotFound as exc:
                self._table = self._load_casadi()
                warnings.warn(f"{self.robot}: {exc}; evaluating CasADi functions instead "
                              f"(much slower)", RuntimeWarning, stacklevel=4)
                self._backend = "casadi"
                return
            cdll = ctypes.CDLL(str(path))
            self._table = _declare(cdll, self.robot, self.signatures)
            self._cdll = cdll
            self._backend = "c"

    def _library_path(self) -> Path:
        digest = build.source_digest(self.package_dir, self.robot, self.sources)
        name = build.library_name(self.robot)
        local = self.package_dir / "build"
        cached = cache_dir(self.robot, digest)
        for d in (local, cached):
            if build.is_current(d / name, digest):
                return d / name
        try:
            return build.build_shared(self.package_dir, self.robot, self.sources, local,
                                      digest=digest)
        except OSError:  # read-only package (permissions or file system): per-user cache
            return build.build_shared(self.package_dir, self.robot, self.sources, cached,
                                      digest=digest)

    def _load_casadi(self) -> dict:
        import casadi

        path = self.package_dir / f"{self.robot}_functions.casadi"
        functions = casadi.StringDeserializer(path.read_text(encoding="ascii")).unpack()
        by_name = {f.name(): f for f in functions}
        return {n: (by_name[f"{self.robot}_{n}_casadi"], None) for n in self.signatures}


class Function:
    """One generated function; call it like the generated package's wrapper.

    Parameters
    ----------
    library : Library
    name : str
    inputs : tuple of (str, int)
        Argument names and sizes.
    outputs : tuple of (str, int, int)
        Output names and shapes.
    """

    def __init__(self, library: Library, name: str, inputs, outputs):
        self._lib = library
        self.name = name
        self._in = tuple((str(n), int(k)) for n, k in inputs)
        self._out = tuple((str(n), int(r), int(c)) for n, r, c in outputs)
        self._sizes = tuple(k for _, k in self._in)
        self._shapes = tuple((k,) for k in self._sizes)
        self._one_out = len(self._out) == 1
        self._n_in = len(self._in)
        self._single = None  # ctypes function, set when bound to the C backend
        self._batch = None
        self._casadi = None
        self._maps = {}
        self._bound = False
        self._tls = threading.local()
        self.__doc__ = f"{library.robot}.{name}({', '.join(n for n, _ in self._in)})"

    def __repr__(self) -> str:
        return f"<generated function {self._lib.robot}.{self.name}>"

    def _bind(self) -> None:
        self._lib.load()
        single, batch = self._lib._table[self.name]
        if self._lib._backend == "c":
            self._single, self._batch = single, batch
        else:
            self._casadi = single
        self._bound = True

    def _context(self):
        """This thread's input/output buffers and their addresses (as ``c_void_p``)."""
        bufs = [np.empty(k) for k in self._sizes]
        outs = [np.empty(r) if c == 1 else np.empty((r, c), order="F") for _, r, c in self._out]
        ptrs = tuple(ctypes.c_void_p(b.ctypes.data) for b in bufs + outs)
        ctx = self._tls.ctx = (bufs, ptrs, outs)
        return ctx

    def __call__(self, *args):
        fn = self._single
        if fn is not None and len(args) == self._n_in:
            # fast path: one state, every argument an array of the exact shape (k,)
            try:
                bufs, ptrs, outs = self._tls.ctx
            except AttributeError:
                bufs, ptrs, outs = self._context()
            try:
                for b, a, s in zip(bufs, args, self._shapes):
                    if a.shape != s:
                        break
                    b[...] = a
                else:
                    if fn(*ptrs):
                        raise RuntimeError(f"{self.name}: C function returned an error status")
                    if self._one_out:
                        return outs[0].copy()
                    return tuple(o.copy() for o in outs)
            except (AttributeError, TypeError, ValueError):
                pass  # lists, scalars, odd dtypes: the general path converts or explains
        return self._general(args)

    # -- general path: validation, batches, fallback ----------------------------------------------
    def _general(self, args):
        if len(args) != self._n_in:
            raise TypeError(f"{self.name}() takes {self._n_in} arguments "
                            f"({', '.join(n for n, _ in self._in)}), got {len(args)}")
        if not self._bound:
            self._bind()
        arrs, n_states = self._check(args)
        if n_states is None:
            res = self._call_one(arrs)
        else:
            res = self._call_many(arrs, n_states)
        return res[0] if len(res) == 1 else tuple(res)

    def _check(self, args):
        arrs, n_states = [], None
        for (name, k), a in zip(self._in, args):
            a = np.asarray(a, dtype=float)
            if a.ndim == 1 and a.shape[0] == k:
                pass
            elif a.ndim == 2 and a.shape[1] == k:
                if n_states is not None and a.shape[0] != n_states:
                    raise ValueError(f"{self.name}: argument {name!r} has {a.shape[0]} states, "
                                     f"earlier arguments {n_states}")
                n_states = a.shape[0]
            else:
                raise ValueError(f"{self.name}: argument {name!r} has shape {a.shape}; "
                                 f"expected ({k},) or (N, {k})")
            arrs.append(a)
        return arrs, n_states

    def _call_one(self, arrs):
        if self._casadi is not None:
            res = self._casadi.call([a.reshape(-1, 1) for a in arrs])
            return [_as_output(np.array(m, dtype=float), c) for m, (_, _, c) in zip(res, self._out)]
        try:
            bufs, ptrs, outs = self._tls.ctx
        except AttributeError:
            bufs, ptrs, outs = self._context()
        for b, a in zip(bufs, arrs):
            b[...] = a
        if self._single(*ptrs):
            raise RuntimeError(f"{self.name}: C function returned an error status")
        return [o.copy() for o in outs]

    def _call_many(self, arrs, n: int):
        arrs = [np.ascontiguousarray(np.broadcast_to(a, (n, k)) if a.ndim == 1 else a)
                for a, (_, k) in zip(arrs, self._in)]
        if self._casadi is not None:
            return self._casadi_many(arrs, n)
        outs = [np.empty((n, r)) if c == 1 else np.empty((n, c, r)) for _, r, c in self._out]
        if n > 0:
            ptrs = [a.ctypes.data for a in arrs] + [o.ctypes.data for o in outs]
            if self._batch(n, *ptrs):
                raise RuntimeError(f"{self.name}: C function returned an error status")
        return [o if c == 1 else np.ascontiguousarray(o.transpose(0, 2, 1))
                for o, (_, _, c) in zip(outs, self._out)]

    def _casadi_many(self, arrs, n: int):
        if n == 0:
            return [np.empty((0, r)) if c == 1 else np.empty((0, r, c)) for _, r, c in self._out]
        mapped = self._maps.get(n)
        if mapped is None:
            if len(self._maps) >= 8:
                self._maps.clear()
            mapped = self._maps[n] = self._casadi.map(n)
        res = mapped.call([a.T for a in arrs])
        out = []
        for m, (_, r, c) in zip(res, self._out):
            m = np.array(m, dtype=float).reshape(r, n, c).transpose(1, 0, 2)
            out.append(np.ascontiguousarray(m[:, :, 0] if c == 1 else m))
        return out


def _as_output(m: np.ndarray, cols: int) -> np.ndarray:
    return np.ascontiguousarray(m[:, 0] if cols == 1 else m)
