"""Models for use outside Python: a self-contained C folder (:func:`export_c`)."""

from .c_library import export_c

__all__ = ["export_c"]
