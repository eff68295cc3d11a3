"""Exceptions raised by needlegen. Every message names the problem and the fix."""

from __future__ import annotations


class NeedlegenError(Exception):
    """Base class of every error needlegen raises on purpose."""


class ParameterError(NeedlegenError, ValueError):
    """A physical parameter is missing, unknown or non-physical."""


class SpecError(NeedlegenError, ValueError):
    """A model specification (basis, mode count, loads) is invalid."""


class CaseError(NeedlegenError, ValueError):
    """A simulation case (built-in or TOML file) is invalid."""


class ExpressionError(NeedlegenError, ValueError):
    """A load or trajectory expression uses something outside the whitelist."""


class ModelNotFoundError(NeedlegenError, FileNotFoundError):
    """No generated model exists for the requested specification."""


class ModelExistsError(NeedlegenError, FileExistsError):
    """A model folder exists already and replacing it was not asked for."""


class StaleModelError(NeedlegenError):
    """A generated model was made from another spec or generator version."""


class CorruptModelError(NeedlegenError):
    """A generated model folder is incomplete or its files do not match their hashes."""


class CompilerError(NeedlegenError, RuntimeError):
    """The C compiler is missing or failed; carries the compiler's message."""


class DivergenceError(NeedlegenError, FloatingPointError):
    """A time step produced NaN, infinity, an unconverged Newton solve or a runaway state."""


class ConcurrentUseError(NeedlegenError, RuntimeError):
    """An object that holds one computation's state (a Stepper) was used from two threads at once."""


class StoreError(NeedlegenError, OSError):
    """The models root (or a model folder in it) cannot be created or written."""


class EquilibriumError(NeedlegenError, ArithmeticError):
    """Newton's method found no static equilibrium (beyond the buckling load, a singular tangent)."""
