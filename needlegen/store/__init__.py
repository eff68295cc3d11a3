"""Stage 4, model folders on disk: where they live, their integrity and staleness, the compiled library."""

from .folders import ModelStatus, list_models, model_status, models_root, read_metadata

__all__ = ["ModelStatus", "list_models", "model_status", "models_root", "read_metadata"]
