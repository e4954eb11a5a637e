"""Tests of the code generation package (sympy -> CasADi bridge, emitted C and wrappers)."""
