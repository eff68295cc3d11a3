"""Stage 6, running a model: cases, base trajectories, the run loop, the reference, sensitivities."""
