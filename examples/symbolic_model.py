"""The symbolic model of a robot: D, C, g, the regressor and the base parameters (sympy).

The README's notebook snippet, as a script; run from the project root:

    .venv/bin/python examples/symbolic_model.py
"""

import sympy as sp

import derive

model = derive.load("planar3")      # a name under robots/, or a path to a .yaml/.urdf
print(f"{model.name}: {model.n} joints, {len(model.param_names)} parameters, "
      f"{len(model.base.names)} base parameters")
D, C, g, Y = model.D, model.C, model.g, model.Y   # sympy matrices (LaTeX in Jupyter)
print(f"D {D.shape}, C {C.shape}, g {g.shape}, Y {Y.shape}")
Y2 = model.Y_row(2)                               # Y_2, the second joint's row
print(f"Y_2 has {sum(1 for y in Y2 if y != 0)} non-zero columns; the one of "
      f"{model.param_names[10]}: {sp.sstr(Y2[10])}")
print("first base parameters:", ", ".join(model.base.names[:4]))
markdown = model.latex_markdown()
print(f"LaTeX/Markdown of every term: {len(markdown)} characters")
