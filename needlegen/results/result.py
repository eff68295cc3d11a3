"""Simulation results: arrays over time, CSV output and the paper-style plot."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .files import atomic_write

__all__ = ["SimulationResult", "CSV_COLUMNS"]

CSV_COLUMNS = ("t", "Fx", "Fy", "Fz", "Mx", "My", "Mz", "tip_x", "tip_y", "tip_z")


@dataclass
class SimulationResult:
    """Outputs at the output times (n_t of them).

    t (n_t,) [s]; F (n_t, 3) [N] and M (n_t, 3) [N m]: the force and the moment about A that the
    base applies to the shaft, in F; tip (n_t, 3) [m]: elastic tip displacement in F; q, qd
    (n_t, nf) elastic coordinates [m] and rates [m/s].
    """

    case: str
    model_id: str
    t: np.ndarray
    F: np.ndarray
    M: np.ndarray
    tip: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    info: dict = field(default_factory=dict)
    #: sensitivities (simulate(..., sensitivities=[...])): sens[column][name] -> (n_t,) d column / d name
    sens: dict = field(default_factory=dict)
    #: values of the parameters the sensitivities are taken with respect to
    param_values: dict = field(default_factory=dict)
    #: the loads' output columns (``model.output_names``): name -> (n_t,), in the CSV after tip_z
    outputs: dict = field(default_factory=dict)

    @property
    def haptic_force(self) -> np.ndarray:
        """The force felt at the hand (the shaft pushing on the base), in F: -F [N]."""
        return -self.F

    @property
    def haptic_moment(self) -> np.ndarray:
        return -self.M

    def column(self, name: str) -> np.ndarray:
        table = self.table()
        return table[:, list(self.columns()).index(name)]

    def columns(self) -> tuple[str, ...]:
        nf = self.q.shape[1]
        return CSV_COLUMNS + tuple(self.outputs) + tuple(f"q{k}" for k in range(nf))

    def table(self) -> np.ndarray:
        return np.column_stack([self.t, self.F, self.M, self.tip, *self.outputs.values(), self.q])

    def to_csv(self, path: Path) -> Path:
        """Write the CSV (header t,Fx,Fy,Fz,Mx,My,Mz,tip_x,tip_y,tip_z,q0..) atomically."""
        return _write_csv(path, list(self.columns()), self.table())
        return path

    def sensitivity_table(self, rel_floor: float = 1e-6) -> tuple[list[str], np.ndarray]:
        """Columns and rows of the sensitivity CSV: t, then per output column c and name n,
        ``d(c)/d(n)`` and the normalised ``(n / c) d(c)/d(n)`` (NaN where |c| < rel_floor max |c|, or
        for initial-value directions)."""
        if not self.sens:
            raise ValueError("no sensitivities: simulate(case, sensitivities=[...]) first")
        heads, cols = ["t"], [self.t]
        for c in self.columns()[1:]:
            y = self.column(c)
            small = np.abs(y) < rel_floor * max(np.abs(y).max(), 1e-300)
            for name, d in self.sens[c].items():
                heads.append(f"d({c})/d({name})")
                cols.append(d)
                pv = self.param_values.get(name)
                norm = np.full_like(d, np.nan)
                if pv is not None:
                    with np.errstate(divide="ignore", invalid="ignore"):
                        norm = np.where(small, np.nan, pv * d / y)
                heads.append(f"rel({c})/rel({name})")
                cols.append(norm)
        return heads, np.column_stack(cols)

    def sensitivities_to_csv(self, path: Path) -> Path:
        """Write the sensitivity CSV (:meth:`sensitivity_table`) atomically."""
        heads, table = self.sensitivity_table()
        return _write_csv(path, heads, table)

    def plot(self, path: Path) -> Path:
        """Reaction force at the handle in z against time (the seed paper's Fig. 2), and tip_z."""
        from .plotting import plot_result

        return plot_result(self, Path(path))


def _write_csv(path: Path, heads: list[str], table: np.ndarray) -> Path:
    def write(tmp: str) -> None:
        np.savetxt(tmp, table, delimiter=",", header=",".join(heads), comments="", fmt="%.10e")

    return atomic_write(Path(path), write)
