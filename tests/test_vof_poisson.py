"""The pressure solves of vof2d.poisson agree with each other on a sloshing tank's 1000:1
operator, and multigrid-CG converges at a rate independent of the grid."""
import numpy as np
import pytest

from vof2d import Tank
from vof2d.multigrid import AggregationMultigrid
from vof2d.poisson import PressureSolver, apply


def _operator(cells, dims):
    b, height, h = dims
    t = Tank(b, height, h, cells=cells, initial_surface=lambda x: 0.05 * height * np.sin(np.pi * x / b))
    ru, rv = t._face_densities(t.density())
    bu = 1.0 / ru[1:-1] / t.dx**2
    bv = 1.0 / rv[:, 1:-1] / t.dy**2
    rhs = np.random.default_rng(0).standard_normal(cells)
    return bu, bv, rhs - rhs.mean(), int(np.argmin(t.vof.c))


@pytest.mark.parametrize("cells,dims", [((24, 17), (46.92, 32.23, 11.93)), ((100, 70), (1.0, 0.7, 0.35)),
                                        ((190, 130), (46.92, 32.23, 11.93))])
def test_multigrid_agrees_with_the_direct_solve(cells, dims):
    bu, bv, rhs, k = _operator(cells, dims)
    direct = PressureSolver(*cells, "banded" if min(cells) <= 64 else "lu").solve(bu, bv, rhs, k)
    direct -= direct.mean()
    mg = AggregationMultigrid(*cells)
    p = mg.solve(bu, bv, rhs)
    assert np.max(np.abs(p - direct)) < 1e-12 * np.max(np.abs(direct))
    assert np.max(np.abs(apply(p, bu, bv) - rhs)) < 1e-11 * np.max(np.abs(rhs))
    # aggregation with the over-corrected coarse step: 11-14 iterations from 24 x 17 to 190 x 130
    assert mg.iterations <= 16
