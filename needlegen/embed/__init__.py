"""Models for use outside Python: a self-contained C folder (:func:`export_c`) and an FMI 2.0
Co-Simulation unit built from it (:func:`export_fmu`)."""

from .c_library import export_c
from .fmu import export_fmu

__all__ = ["export_c", "export_fmu"]
