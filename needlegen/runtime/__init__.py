"""Stage 5, a loaded model: named C-function buffers, typed NumPy methods, the haptic Stepper. No SymPy."""

from .model import Model, Stepper, identity_base

__all__ = ["Model", "Stepper", "identity_base"]
