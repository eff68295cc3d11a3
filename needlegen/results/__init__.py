"""Stage 7, what a run returns: time histories, CSV files and plots."""

from .result import CSV_COLUMNS, SimulationResult

__all__ = ["CSV_COLUMNS", "SimulationResult"]
