"""Linearization of constrained models: the operating point, the reduced state
matrix, eigenvalues over a parameter."""
