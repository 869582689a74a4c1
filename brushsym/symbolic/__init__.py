"""Symbolic objects of the model shared by the derivations, the solvers and the generated code."""
