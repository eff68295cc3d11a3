"""Natural modes of the clamped needle: classification by family and the closed forms they approach.

Runtime side (NumPy/SciPy only). A mode's family is the kind of elastic coordinate that carries
most of its kinetic energy (M_ff-weighted), so it does not depend on the units of the
coordinates: bending along y_f, bending along z_f, axial (fem) or torsion (fem).

Closed forms for the uniform clamped-free shaft (docs/reference-needle.md; Rao,
*Vibration of Continuous Systems*, 2nd ed., secs. 8.4, 9.3, 11.5):

    bending:  f_k = (beta_k L)^2 / (2 pi) sqrt(E I / (rho A L^4)),  cos(bL) cosh(bL) = -1,
    axial:    f_k = (2k - 1) / (4 L) sqrt(E / rho),
    torsion:  f_k = (2k - 1) / (4 L) sqrt(G / rho),  G = E / (2 (1 + nu)).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..shafts.base import FAMILIES
from ..shafts.cantilever import cantilever_roots
from ..spec.needles import section

__all__ = ["Mode", "FAMILIES", "classify_modes", "closed_form_hz", "family_of_coordinates"]


@dataclass(frozen=True)
class Mode:
    family: str  #: one of FAMILIES
    index: int  #: 1-based order within the family
    f_hz: float  #: natural frequency [Hz]
    purity: float  #: share of the mode's kinetic energy in its family's coordinates (0..1]


def family_of_coordinates(layout: dict) -> np.ndarray:
    """Family index (into FAMILIES) of every elastic coordinate, from the layout the shaft wrote."""
    return np.array([FAMILIES.index(f) for f in layout["families"]])


def classify_modes(M: np.ndarray, K: np.ndarray, layout: dict) -> list[Mode]:
    """Eigen-decompose K x = w^2 M x and sort the modes into families; ascending frequency.

    When M and K do not couple the families (the clamped needle at rest: always, up to round-off),
    each family's block is solved on its own, so the equal y and z bending frequencies of a round
    section cannot mix; otherwise the modes of the whole problem are assigned by energy share.
    """
    from scipy.linalg import eigh

    fam = family_of_coordinates(layout)
    present = [i for i in range(4) if np.any(fam == i)]
    cross = fam[:, None] != fam[None, :]
    if all(np.max(np.abs(A[cross]), initial=0.0) <= 1e-12 * np.max(np.abs(A)) for A in (M, K)):
        blocks: list[Mode] = []
        for i in present:
            sel = fam == i
            w2 = eigh(K[np.ix_(sel, sel)], M[np.ix_(sel, sel)], eigvals_only=True)
            f = np.sqrt(np.maximum(w2, 0.0)) / (2 * np.pi)
            blocks += [Mode(FAMILIES[i], k + 1, float(fk), 1.0) for k, fk in enumerate(f)]
        return sorted(blocks, key=lambda m: (m.f_hz, m.family))
    w2, X = eigh(K, M)
    out: list[Mode] = []
    count = dict.fromkeys(FAMILIES, 0)
    for k in range(w2.size):
        x = X[:, k]
        share = np.array([x[fam == i] @ (M[np.ix_(fam == i, fam == i)] @ x[fam == i]) for i in range(4)])
        share = np.abs(share) / max(np.abs(share).sum(), 1e-300)
        i = int(np.argmax(share))
        name = FAMILIES[i]
        count[name] += 1
        out.append(Mode(name, count[name], float(np.sqrt(max(w2[k], 0.0)) / (2 * np.pi)), float(share[i])))
    return out


def closed_form_hz(family: str, k: int | np.ndarray, p: dict) -> np.ndarray:
    """Closed-form frequency [Hz] of mode(s) k (1-based) of a uniform clamped-free shaft."""
    k = np.atleast_1d(np.asarray(k, dtype=int))
    L, E, rho = p["L"], p["E"], p["rho"]
    if family.startswith("bending"):
        s = section(p["Do"], p["Di"])
        b = cantilever_roots(int(k.max()))[k - 1]
        return b**2 * np.sqrt(E * s.I / (rho * s.A * L**4)) / (2 * np.pi)
    if family == "axial":
        return (2 * k - 1) / (4 * L) * np.sqrt(E / rho)
    if family == "torsion":
        G = E / (2 * (1 + p["nu"]))
        return (2 * k - 1) / (4 * L) * np.sqrt(G / rho)
    raise ValueError(f"unknown mode family {family!r}; one of {FAMILIES}")
