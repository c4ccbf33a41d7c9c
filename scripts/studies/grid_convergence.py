"""Discretisation error from three systematically refined meshes.

The procedure is Roache's grid convergence index as Celik et al. set it out
for engineering use (J. Fluids Eng. 130 (2008) 078001): the observed order p
from the three solutions, the Richardson-extrapolated value, and the fine
mesh's GCI with a safety factor of 1.25. docs/trust_the_curve.md shows the
formulas; tests/scripts/grid_convergence_test.py checks them against
solutions with a known order.
"""

import dataclasses
import math

SAFETY_FACTOR_THREE_MESHES = 1.25


@dataclasses.dataclass
class GridConvergence:
    """What three meshes say about one quantity (fine, medium, coarse)."""

    spacings: tuple  # h1 < h2 < h3, any length unit
    values: tuple  # phi1 (fine), phi2, phi3 (coarse)
    behaviour: str  # "monotonic", "oscillatory", "divergent" or "converged"
    observed_order: float  # p; nan unless monotonic
    extrapolated: float  # Richardson's phi_ext21; nan unless monotonic
    gci_fine: float  # relative GCI of the fine mesh; oscillatory: half the range over |phi1|; divergent: nan
    gci_medium: float  # relative GCI of the medium mesh, nan unless monotonic
    asymptotic_ratio: float  # GCI32 / (r21^p GCI21): near 1 in the asymptotic range

    def error_bar(self):
        """The fine value's uncertainty in the quantity's own unit."""
        return self.gci_fine * abs(self.values[0])


def _observed_order(r21, r32, ratio, sign, iterations=200, tolerance=1e-14):
    """Solves p = |ln|eps32/eps21| + ln((r21^p - s)/(r32^p - s))| / ln r21.

    With r21 = r32 the correction term vanishes and one pass is exact;
    otherwise the fixed point is found by iteration (Celik et al., eq. 3).
    """
    p = abs(math.log(abs(ratio))) / math.log(r21)
    for _ in range(iterations):
        q = math.log((r21**p - sign) / (r32**p - sign))
        p_next = abs(math.log(abs(ratio)) + q) / math.log(r21)
        if abs(p_next - p) <= tolerance * max(1.0, p):
            return p_next
        p = p_next
    return p


def grid_convergence(spacings, values):
    """The observed order, extrapolation and GCI from three meshes.

    spacings and values are given fine to coarse: h1 < h2 < h3.
    """
    if len(spacings) != 3 or len(values) != 3:
        raise ValueError("grid convergence needs exactly three meshes, got %d" % len(spacings))
    h1, h2, h3 = (float(h) for h in spacings)
    if not 0 < h1 < h2 < h3:
        raise ValueError(
            "mesh spacings must be positive and given fine to coarse (h1 < h2 < h3), got %g, %g, %g"
            % (h1, h2, h3))
    phi1, phi2, phi3 = (float(v) for v in values)
    if phi1 == 0:
        raise ValueError("the fine mesh's value is 0: a relative error bar is undefined")
    r21, r32 = h2 / h1, h3 / h2
    eps21, eps32 = phi2 - phi1, phi3 - phi2
    nan = float("nan")
    if eps21 == 0 and eps32 == 0:
        return GridConvergence((h1, h2, h3), (phi1, phi2, phi3), "converged", nan, phi1, 0.0, 0.0, nan)
    if eps21 == 0 or eps32 / eps21 < 0:
        # No order can be observed: the honest bar is the spread of the meshes.
        spread = (max(phi1, phi2, phi3) - min(phi1, phi2, phi3)) / 2
        return GridConvergence((h1, h2, h3), (phi1, phi2, phi3), "oscillatory", nan, nan,
                               spread / abs(phi1), nan, nan)
    # Monotonic: eps32 / eps21 > 0, so Celik's sign s is +1. The order is
    # positive only if the differences shrink fast enough with h: as p -> 0
    # the ratio tends to ln r32 / ln r21. Below that the meshes move apart
    # as they refine, and no order or error bar can be read from them.
    ratio = eps32 / eps21
    if ratio <= math.log(r32) / math.log(r21):
        return GridConvergence((h1, h2, h3), (phi1, phi2, phi3), "divergent", nan, nan, nan, nan, nan)
    p = _observed_order(r21, r32, ratio, 1.0)
    extrapolated = (r21**p * phi1 - phi2) / (r21**p - 1)
    gci21 = SAFETY_FACTOR_THREE_MESHES * abs(eps21 / phi1) / (r21**p - 1)
    gci32 = SAFETY_FACTOR_THREE_MESHES * abs(eps32 / phi2) / (r32**p - 1)
    return GridConvergence((h1, h2, h3), (phi1, phi2, phi3), "monotonic", p, extrapolated, gci21,
                           gci32, gci32 / (r21**p * gci21))
