"""Numerical shape-function bases of the flexible shaft (NumPy only, no SymPy)."""

from .ritz import CantileverModes, cantilever_roots

__all__ = ["CantileverModes", "cantilever_roots"]
