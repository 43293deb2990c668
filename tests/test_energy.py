"""The elastic energy of the Tait equation (parsph.physics.energy) against its definition
de/drho = p/rho^2 (first law, isentropic), and the energy sums against hand sums."""
import numpy as np
import pytest

from parsph.particles import BOUNDARY, FLUID
from parsph.physics.energy import elastic_energy_per_mass, energy_sums

RHO0, B = 1000.0, 1.0e5


@pytest.mark.parametrize("gamma", [1.0, 7.0])
def test_elastic_energy_is_the_integral_of_p_over_rho_squared(gamma):
    rho = np.linspace(950.0, 1050.0, 201)
    e = elastic_energy_per_mass(rho, RHO0, B, gamma)
    p = B * ((rho / RHO0) ** gamma - 1) if gamma != 1.0 else B * (rho / RHO0 - 1)
    centred = np.gradient(e, rho)[1:-1]                 # second-order differences inside
    np.testing.assert_allclose(centred, (p / rho**2)[1:-1], rtol=1e-4, atol=1e-7)
    assert elastic_energy_per_mass(RHO0, RHO0, B, gamma) == pytest.approx(0.0, abs=1e-12)
    assert np.all(e >= -1e-12)                          # minimum 0 at rho0, both sides


def test_energy_sums():
    x = np.array([[0.0, 1.0], [1.0, 2.0], [0.5, 0.0]])
    v = np.array([[1.0, 0.0], [0.0, 2.0], [0.0, 0.0]])
    m = np.array([1.0, 2.0, 3.0])
    rho = np.array([RHO0, RHO0, 1.01 * RHO0])
    kind = np.array([FLUID, FLUID, BOUNDARY], dtype=np.int8)
    k, pot, el = energy_sums(x, v, rho, m, kind, (0.0, -9.81), (0.0, 0.0), RHO0, B, 7.0)
    assert k == pytest.approx(0.5 * 1 * 1 + 0.5 * 2 * 4)
    assert pot == pytest.approx(9.81 * (1 * 1 + 2 * 2))          # the boundary's is left out
    assert el == pytest.approx(3.0 * elastic_energy_per_mass(1.01 * RHO0, RHO0, B, 7.0))
