"""What both nonlinear programs share: the package's CasADi functions and an IPOPT run with
a progress bar over its iterations."""

from __future__ import annotations

import time
from pathlib import Path

import casadi as ca
import numpy as np

__all__ = ["casadi_function", "solve", "NlpResult"]


def casadi_function(pkg, name: str) -> ca.Function:
    """The package's CasADi function ``name`` (e.g. ``"base_regressor"``), from its
    ``<robot>_functions.casadi`` (the same functions the C library was printed from)."""
    path = Path(pkg.__file__).parent / f"{pkg.ROBOT}_functions.casadi"
    functions = ca.StringDeserializer(path.read_text(encoding="ascii")).unpack()
    by_name = {f.name(): f for f in functions}
    return by_name[f"{pkg.ROBOT}_{name}_casadi"]


class _Progress(ca.Callback):
    """IPOPT iteration callback that advances a tqdm bar (one tick per iteration)."""

    def __init__(self, nx: int, ng: int, bar):
        ca.Callback.__init__(self)
        self.nx, self.ng, self.bar = nx, ng, bar
        self.construct("identify_progress", {})

    def get_n_in(self):
        return ca.nlpsol_n_out()

    def get_n_out(self):
        return 1

    def get_name_in(self, i):
        return ca.nlpsol_out(i)

    def get_name_out(self, i):
        return "ret"

    def get_sparsity_in(self, i):
        name = ca.nlpsol_out(i)
        if name == "f":
            return ca.Sparsity.scalar()
        if name in ("x", "lam_x"):
            return ca.Sparsity.dense(self.nx)
        if name in ("g", "lam_g"):
            return ca.Sparsity.dense(self.ng)
        return ca.Sparsity(0, 0)

    def eval(self, arg):
        if self.bar is not None:
            self.bar.update(1)
            self.bar.set_postfix(f=f"{float(arg[1]):.4g}")
        return [0]


class NlpResult(dict):
    """``x`` (ndarray), ``f`` (float), ``iterations``, ``status`` (IPOPT's), ``seconds``."""


def solve(x, f, g, x0, lbg, ubg, max_iter: int = 200, desc: str = "NLP",
          progress: bool = True, tol: float = 1e-6,
          exact_hessian: bool = False, options=None, lbx=None) -> NlpResult:
    """Minimise ``f(x)`` subject to ``lbg <= g(x) <= ubg`` with IPOPT (limited-memory
    Hessian unless ``exact_hessian``), showing a tqdm bar of its iterations when ``progress``.

    Parameters
    ----------
    x : casadi.MX or SX
        Decision variables (column).
    f, g : casadi expressions
        Objective (scalar) and constraints (column, may be empty).
    x0, lbg, ubg : array_like
        Start and constraint bounds.
    max_iter : int
    desc : str
        Label of the progress bar.
    progress : bool
    tol : float
        IPOPT's ``tol``.
    exact_hessian : bool
        Use CasADi's exact Hessian (small problems) instead of L-BFGS.
    options : dict, optional
        Further IPOPT options (without the ``ipopt.`` prefix).
    lbx : array_like, optional
        Lower bounds of the variables.

    Returns
    -------
    NlpResult
    """
    from tqdm import tqdm

    nx = int(x.numel())
    ng = int(g.numel()) if g is not None else 0
    bar = tqdm(total=max_iter, desc=desc, unit="it", leave=False, disable=None) \
        if progress else None
    cb = _Progress(nx, ng, bar)
    opts = {"ipopt.print_level": 0, "print_time": False, "ipopt.sb": "yes",
            "ipopt.max_iter": int(max_iter), "ipopt.tol": tol,
            "ipopt.acceptable_tol": max(tol * 100, 1e-9), "ipopt.acceptable_iter": 10,
            "iteration_callback": cb}
    opts.update({f"ipopt.{k}": v for k, v in (options or {}).items()})
    if not exact_hessian:
        opts["ipopt.hessian_approximation"] = "limited-memory"
    prob = {"x": x, "f": f}
    if ng:
        prob["g"] = g
    solver = ca.nlpsol("solver", "ipopt", prob, opts)
    start = time.perf_counter()
    args = {"x0": np.asarray(x0, dtype=float)}
    if lbx is not None:
        args["lbx"] = np.asarray(lbx, dtype=float)
    if ng:
        args.update(lbg=np.asarray(lbg, dtype=float), ubg=np.asarray(ubg, dtype=float))
    sol = solver(**args)
    seconds = time.perf_counter() - start
    if bar is not None:
        bar.close()
    stats = solver.stats()
    return NlpResult(x=np.asarray(sol["x"], dtype=float).reshape(-1), f=float(sol["f"]),
                     iterations=int(stats.get("iter_count", 0)),
                     status=str(stats.get("return_status", "")), seconds=seconds)
