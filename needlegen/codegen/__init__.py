"""Stage 3, SymPy -> CasADi -> C: the model's named functions, its time step, the C text and metadata.

Imports SymPy and CasADi's code generator; the runtime never imports this package.
"""
