"""LaTeX and Markdown renderings of a derived model, for people to read.

Small terms are printed fully expanded and collected by parameter. Terms that would be too long
stay in program form: a list of intermediate variables ``x_k`` followed by the elements, which
is how the derivation computes them anyway. Symbols print as ``q_{1}``, ``\\dot{q}_{1}``,
``m_{2}``, ``I_{xx,2}``; kinematic constants keep their description names.
"""

from __future__ import annotations

import sympy as sp

from derive.latex import reduce_trig, sym_latex, tex_escape, tidy, to_latex

__all__ = ["render_tex", "render_markdown", "term_blocks"]

#: An element whose expansion exceeds this many operations switches its matrix to program form.
EXPAND_LIMIT = 120


def _expanded_elements(matrix, theta, qs, limit):
    out = []
    for idx in range(len(matrix)):
        e = matrix[idx]
        if e == 0:
            out.append(None)
            continue
        e = reduce_trig(tidy(e), qs)
        if e == 0:
            out.append(None)
            continue
        e = sp.collect(e, theta)
        if sp.count_ops(e) > limit:
            return None
        out.append(e)
    return out


def term_blocks(model):
    """Per derived term a dict ``{title, symbol, rows, cols, elements, intermediates}``.

    ``elements`` is a list of ``(i, j, expr)`` for the non-zero entries; ``intermediates`` the
    ``(symbol, expr)`` assignments they use (empty when fully expanded).
    """
    d = model.display
    sym = model.symbols
    theta = list(sym.theta)
    small = model.n <= 3
    terms = [("Inertia matrix", "D", sp.Matrix(d.D)),
             ("Coriolis matrix (Christoffel)", "C", sp.Matrix(d.C)),
             ("Gravity vector", "g", sp.Matrix(d.g)),
             ("Regressor", "Y", d.Y)]
    inputs = [("q", sym.q), ("qd", sym.qd), ("v", sym.v), ("vd", sym.vd), ("theta", theta)]
    blocks = []
    for title, name, M in terms:
        elems = (_expanded_elements(model._expanded(name), theta, sym.q, EXPAND_LIMIT)
                 if small else None)
        if elems is not None:
            entries = [(i // M.cols, i % M.cols, e) for i, e in enumerate(elems) if e is not None]
            inter = []
        else:
            prog = d.program(inputs, [(name, M)])
            Mo = prog.outputs[0][1]
            entries = [(i // Mo.cols, i % Mo.cols, Mo[i]) for i in range(len(Mo)) if Mo[i] != 0]
            inter = list(prog.assignments)
        blocks.append({"title": title, "symbol": name, "rows": M.rows, "cols": M.cols,
                       "elements": entries, "intermediates": inter})
    return blocks


def _param_rows(model):
    names = model.symbols.latex_names
    rows = []
    for s, val in zip(model.symbols.theta, model.theta_nominal):
        rows.append((names[s], f"{val:.6g}"))
    return rows


def _base_rows(model):
    names = model.symbols.latex_names
    out = []
    for nm, e in zip(model.base.names, model.base_params):
        out.append((nm, to_latex(e, names)))
    return out


def _header_facts(model):
    desc = model.desc
    conv = {"standard": "standard DH", "modified": "modified DH (Craig)",
            "urdf": "URDF"}.get(desc.convention, desc.convention)
    src = desc.source.replace("\\", "/").rsplit("/", 1)[-1]
    return conv, src


def render_tex(model) -> str:
    """A standalone LaTeX document (``amsmath``, ``longtable``) with all derived terms."""
    names = model.symbols.latex_names
    conv, src = _header_facts(model)
    L = [r"\documentclass[10pt]{article}",
         r"\usepackage[margin=2cm]{geometry}",
         r"\usepackage{amsmath,amssymb,longtable}",
         r"\allowdisplaybreaks",
         rf"\title{{Dynamic model of \texttt{{{tex_escape(model.name)}}}}}",
         r"\date{}",
         r"\begin{document}", r"\maketitle",
         rf"Description \texttt{{{tex_escape(src)}}}, {model.n} joints, {conv}. "
         r"Model: $D(q)\ddot q + C(q,\dot q)\dot q + g(q) = \tau$, "
         r"$Y(q,\dot q,v,\dot v)\,\theta = D\dot v + C v + g$.",
         r"\section*{Parameters}",
         r"\begin{longtable}{ll}", r"parameter & nominal value \\ \hline"]
    for lat, val in _param_rows(model):
        L.append(rf"${lat}$ & {val} \\")
    L += [r"\end{longtable}", r"\section*{Base parameters}", r"\begin{align*}"]
    for nm, e in _base_rows(model):
        L.append(rf"\theta_{{b}}[\mathrm{{{tex_escape(nm)}}}] &= {e} \\")
    L.append(r"\end{align*}")
    for blk in term_blocks(model):
        L.append(rf"\section*{{{blk['title']} ${blk['symbol']}$ "
                 rf"(${blk['rows']}\times{blk['cols']}$)}}")
        if blk["intermediates"]:
            L.append(r"Intermediate variables:")
            L.append(r"\begin{align*}")
            for s, e in blk["intermediates"]:
                L.append(rf"{to_latex(s, names)} &= {to_latex(e, names)} \\")
            L.append(r"\end{align*}")
        L.append(r"Non-zero elements:")
        L.append(r"\begin{align*}")
        for i, j, e in blk["elements"]:
            jj = None if blk["cols"] == 1 else j
            L.append(rf"{sym_latex(blk['symbol'], i, jj)} &= {to_latex(e, names)} \\")
        L.append(r"\end{align*}")
    L.append(r"\end{document}")
    return "\n".join(L) + "\n"


def render_markdown(model) -> str:
    """Markdown with ``$$`` math blocks: the same content as :func:`render_tex`."""
    names = model.symbols.latex_names
    conv, src = _header_facts(model)
    L = [f"# Dynamic model of `{model.name}`", "",
         f"Description `{src}`, {model.n} joints, {conv}.", "",
         "$$D(q)\\ddot q + C(q,\\dot q)\\dot q + g(q) = \\tau, \\qquad "
         "Y(q,\\dot q,v,\\dot v)\\,\\theta = D\\dot v + C v + g$$", "",
         "## Parameters", "", "| parameter | nominal value |", "|---|---|"]
    for lat, val in _param_rows(model):
        L.append(f"| ${lat}$ | {val} |")
    L += ["", "## Base parameters", ""]
    for nm, e in _base_rows(model):
        L += [f"$$\\theta_{{b}}[\\mathrm{{{tex_escape(nm)}}}] = {e}$$", ""]
    for blk in term_blocks(model):
        L += [f"## {blk['title']} ${blk['symbol']}$ (${blk['rows']}\\times{blk['cols']}$)", ""]
        if blk["intermediates"]:
            L += ["Intermediate variables:", ""]
            for s, e in blk["intermediates"]:
                L += [f"$${to_latex(s, names)} = {to_latex(e, names)}$$", ""]
        L += ["Non-zero elements:", ""]
        for i, j, e in blk["elements"]:
            jj = None if blk["cols"] == 1 else j
            L += [f"$${sym_latex(blk['symbol'], i, jj)} = {to_latex(e, names)}$$", ""]
    return "\n".join(L).rstrip("\n") + "\n"

