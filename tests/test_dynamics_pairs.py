"""dynamics with interacting spheres (the real inert resistance functions): momentum of a
free pair, reproducibility of a run, invariance under translation in the periodic box."""

import numpy as np

from squirmers import Scene, Simulation


def test_free_pair_in_shear_has_equal_and_opposite_velocities():
    # Two force- and torque-free inert spheres: U*_1 + U*_2 = 0 by symmetry of the pair
    # problem (resistance.md §1 relabelling); round-off 1e-13.
    s = Scene(n=2, Sq=0.0, domain="unbounded", initial="explicit",
              positions=[[0, 0, 0], [2.2, 0.9, 0.3]], orientations=[[1, 0, 0], [0, 1, 0]])
    U, W = Simulation(s).velocities()
    np.testing.assert_allclose(U[0] + U[1], 0, atol=1e-13)
    np.testing.assert_allclose(W[0], W[1], atol=1e-13)
    assert np.abs(U).max() > 1e-3


def test_run_is_bit_for_bit_reproducible():
    s = Scene(n=16, c=0.1, Sq=1.0, beta=5.0, J_sh=1e-2, seed=7, dt=2e-3)
    a, b = Simulation(s).advance(0.1, 10), Simulation(s).advance(0.1, 10)
    np.testing.assert_array_equal(a.positions, b.positions)
    np.testing.assert_array_equal(a.orientations, b.orientations)
    assert a.positions.shape == (5, 16, 3)


def test_translation_in_periodic_box_changes_nothing():
    # U* is relative to u_inf at each particle and pairs use the minimum image, so a
    # common shift (across the Lees-Edwards boundary too) changes U* only by round-off.
    s = Scene(n=16, c=0.1, Sq=1.0, beta=-2.0, J_sh=1e-2, seed=8)
    sim = Simulation(s)
    U0, W0 = sim.velocities()
    st = sim.state
    sim.set_state(st.positions + [0.3, 0.5 * s.side, -1.1], st.orientations)
    U1, W1 = sim.velocities()
    np.testing.assert_allclose(U1, U0, atol=1e-10)
    np.testing.assert_allclose(W1, W0, atol=1e-10)

