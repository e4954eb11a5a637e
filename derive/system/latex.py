"""LaTeX and Markdown renderings of a cooperating system's model, for people to read.

The same layout as a single robot's (:mod:`derive.arm.latex`): the composition of the task-space
terms, the parameters, then per term its non-zero elements, fully expanded when small (the
closure maps ``A_i``, the object's ``D_o, C_o, g_o``) and otherwise named by their definition
(each arm's own terms are in that arm's generated ``model.md``).
"""

from __future__ import annotations

from derive.latex import reduce_trig, sym_latex, tex_escape, tidy, to_latex
from derive.symbols import param_latex

__all__ = ["system_term_blocks", "render_system_tex", "render_system_markdown", "latex_names"]

_COMPOSITION = [
    r"E_i = J_i^{-1} A_i,\quad \dot E_i = J_i^{-1}(\dot A_i - \dot J_i E_i)",
    r"D = \sum_i E_i^\top D_i E_i + D_o",
    r"C = \sum_i \left(E_i^\top C_i E_i + E_i^\top D_i \dot E_i\right) + C_o",
    r"g = \sum_i E_i^\top g_i + g_o",
    r"Y_x(x_c,\dot x_c,v_x,\dot v_x)\,\theta = D \dot v_x + C v_x + g",
]


def latex_names(model) -> dict:
    """``{symbol: latex}`` for the task coordinates, joints and parameters of a system."""
    out = {}
    tex = {"x": "x", "y": "y", "z": "z", "phi": r"\varphi", "roll": r"\phi",
           "pitch": r"\vartheta", "yaw": r"\psi"}
    for s, d in zip(model.xc, model.xcd):
        base = tex[s.name.split("_", 1)[1]]
        out[s], out[d] = base, rf"\dot{{{base}}}"
    for k, s in enumerate(model.q):
        out[s] = f"q_{{{k + 1}}}"
    for s in model.theta:
        head, _, rest = s.name.partition("_")
        if head == "obj":
            out[s] = param_latex(f"{rest}_o")
        else:  # arm k's parameter: its own name with the arm as a superscript
            out[s] = f"{param_latex(rest)}^{{({head[3:]})}}"
    return out


def _elements(M, qs):
    out = []
    for idx in range(len(M)):
        e = reduce_trig(tidy(M[idx]), qs)
        if e != 0:
            out.append((idx // M.cols, idx % M.cols, e))
    return out


def system_term_blocks(model) -> list:
    """Per term ``{title, symbol, rows, cols, elements}``.

    As :func:`derive.arm.latex.term_blocks` for one arm.
    """
    s = model.desc
    angles = [model.xc[2]] if s.task == "planar" else list(model.xc[3:])
    blocks = []
    for i in range(1, s.n_arms + 1):
        A = model.A(i)
        blocks.append({"title": f"Closure map of arm {i}", "symbol": f"A^{{({i})}}",
                       "rows": A.rows, "cols": A.cols, "elements": _elements(A, angles)})
    for title, sym, M in (("Object inertia", "D^{(o)}", model.D_o),
                          ("Object Coriolis matrix", "C^{(o)}", model.C_o),
                          ("Object gravity", "g^{(o)}", model.g_o)):
        blocks.append({"title": title, "symbol": sym, "rows": M.rows, "cols": M.cols,
                       "elements": _elements(M, angles)})
    return blocks


def _facts(model) -> str:
    s = model.desc
    arms = ", ".join(f"`{a.description.name}`" for a in s.arms)
    src = s.source.replace("\\", "/").rsplit("/", 1)[-1]
    coords = r"(x, y, \varphi)" if s.task == "planar" else \
        r"(x, y, z, \phi, \vartheta, \psi)"
    return src, arms, coords


def render_system_markdown(model) -> str:
    """Markdown with ``$$`` math blocks."""
    s, names = model.desc, latex_names(model)
    src, arms, coords = _facts(model)
    L = [f"# Task-space model of `{model.name}`", "",
         f"System `{src}`: {s.n_arms} arms ({arms}) holding one object, {s.task} task "
         f"$x_c = {coords}$, {s.n_joints} joints stacked arm-major.", "",
         "$$D(x_c)\\ddot x_c + C(x_c,\\dot x_c)\\dot x_c + g(x_c) = E^\\top \\tau$$", ""]
    L += [f"$${line}$$" for line in _COMPOSITION] + [""]
    L += ["## Parameters", "", "| parameter | nominal value |", "|---|---|"]
    for sym, val in zip(model.theta, s.theta):
        L.append(f"| ${names[sym]}$ | {val:.6g} |")
    L.append("")
    for blk in system_term_blocks(model):
        L += [f"## {blk['title']} ${blk['symbol']}$ (${blk['rows']}\\times{blk['cols']}$)", ""]
        for i, j, e in blk["elements"]:
            jj = None if blk["cols"] == 1 else j
            L += [f"$${sym_latex(blk['symbol'], i, jj)} = {to_latex(e, names)}$$", ""]
    return "\n".join(L).rstrip("\n") + "\n"


def render_system_tex(model) -> str:
    """A standalone LaTeX document with the same content as :func:`render_system_markdown`."""
    s, names = model.desc, latex_names(model)
    src, arms, coords = _facts(model)
    L = [r"\documentclass[10pt]{article}", r"\usepackage[margin=2cm]{geometry}",
         r"\usepackage{amsmath,amssymb,longtable}", r"\allowdisplaybreaks",
         rf"\title{{Task-space model of \texttt{{{tex_escape(model.name)}}}}}", r"\date{}",
         r"\begin{document}", r"\maketitle",
         rf"System \texttt{{{tex_escape(src)}}}: {s.n_arms} arms "
         rf"({tex_escape(arms.replace('`', ''))}) holding one object, {s.task} task "
         rf"$x_c = {coords}$.", r"\begin{align*}",
         r"D(x_c)\ddot x_c + C(x_c,\dot x_c)\dot x_c + g(x_c) &= E^\top \tau \\"]
    L += [rf"&{line} \\" for line in _COMPOSITION]
    L += [r"\end{align*}", r"\section*{Parameters}", r"\begin{longtable}{ll}",
          r"parameter & nominal value \\ \hline"]
    for sym, val in zip(model.theta, s.theta):
        L.append(rf"${names[sym]}$ & {val:.6g} \\")
    L.append(r"\end{longtable}")
    for blk in system_term_blocks(model):
        L += [rf"\section*{{{blk['title']} ${blk['symbol']}$ "
              rf"(${blk['rows']}\times{blk['cols']}$)}}", r"\begin{align*}"]
        for i, j, e in blk["elements"]:
            jj = None if blk["cols"] == 1 else j
            L.append(rf"{sym_latex(blk['symbol'], i, jj)} &= {to_latex(e, names)} \\")
        L.append(r"\end{align*}")
    L.append(r"\end{document}")
    return "\n".join(L) + "\n"

