"""The three callers of the contact force, the engine's pair loop, the single-contact driver
and the two-sphere test's fast loop, give the same forces bit for bit on the same overlap
history (a Burger contact with four effects on: approach, hold, separation, breakage); and a
contact the law forgets takes its effects' history with it.

The history is on a dyadic grid (overlaps k·2⁻²⁰ m, steps of 2⁻⁷ s), and each overlap is
one at which the engine's unit normal comes out as exactly +z (d·(1/d) = 1 in floating
point), so that every caller's own arithmetic (the engine's u = R_T,i + R_T,j − |x_j − x_i|
and u̇ = v·n, the fast loop's substep u_{k-1} + Δu) gives exactly the same overlap and speed:
only the contact force itself could then make them differ.
"""

import numpy as np

from pcdem_cli.calibrate.two_sphere_sim import burger_response
from pcdem_cli.config.contact import ContactConfig
from pcdem_cli.engine import state
from pcdem_cli.engine.simulation import Simulation
from pcdem_cli.laws import burger, contact_force
from pcdem_cli.laws.contract import contact
from pcdem_cli.laws.driver import Pair, run_overlap_history
from pcdem_cli.laws.effects import registry as effect_registry

R, T = 2.0**-8, 2.0**-10  # core radius 3.9 mm, paste 0.98 mm: dyadic, so sums are exact
DT = 2.0**-7  # s: within the fast loop's one-substep bounds for these coefficients
UNIT = 2.0**-20  # m of overlap per grid step (~1 µm)
EFFECTS = {"paste_yield": {"yield_base_N_per_m3": 2e5},
           "shear_thinning": {"coefficient_N_per_m3": 3e4, "exponent": 0.5},
           "capillary": {"surface_tension_N_per_m": 0.005},
           "normal_dashpot": {"coefficient_N_s_per_m": 0.01}}
CONTACT = ContactConfig(scaling_K=1.0, effects=EFFECTS)


TOUCHING = 2 * (R + T)


def _exact_normal(u_units: int) -> bool:
    d = TOUCHING - u_units * UNIT
    return d * (1.0 / d) == 1.0


def _history():
    """Approach to 0.6 t, hold, separate past the striction's break (steps ≤ 0.02 t)."""
    units = [0]
    for direction, count in ((1, 40), (0, 10), (-1, 120)):
        for _ in range(count):
            step = next(s for s in (15, 14, 16, 13, 17) if _exact_normal(units[-1]
                                                                          + direction * s))
            units.append(units[-1] + direction * step)
    overlap = np.array(units) * UNIT
    return np.arange(len(overlap)) * DT, overlap


def _engine(time, overlap):
    """Two fixed spheres on the z axis moved along the history; fn on the lower one."""
    p = state.spheres(np.array([[0.0, 0.0, 0.0], [0.0, 0.0, TOUCHING - overlap[0]]]), R,
                      2500.0, layer_thickness=T)
    p.flags[:] = state.FLAG_FIXED
    p.mass_inertial[:] = 2.0  # m_eff = 1 kg, as the driver's pair and the two-sphere loop
    sim = Simulation(p, law="burger", params=contact_force.packed_params(CONTACT), dt=DT,
                     skin=4 * T, gravity=(0.0, 0.0, 0.0))
    upper = int(np.flatnonzero(sim.particles.ids == 1)[0])
    forces = [0.0]
    for k in range(1, len(time)):
        sim.particles.position[upper, 2] = TOUCHING - overlap[k]
        sim.particles.velocity[upper, 2] = -(overlap[k] - overlap[k - 1]) / DT
        sim.run(1)
        forces.append(-sim.force[0, 2])  # the pair's owner is the lower sphere; n = +z
    return np.array(forces)


def test_engine_driver_and_two_sphere_loop_give_the_same_forces_bit_for_bit():
    time, overlap = _history()
    driver = run_overlap_history(CONTACT, Pair(R, T, R, T, mass_eff_kg=1.0), time,
                                 overlap).force_N
    row = burger.pack(CONTACT)
    fast = burger_response(time, overlap, R, T, row, effect_registry.pack_effects(
        CONTACT.effects))
    engine = _engine(time, overlap)
    assert driver.max() > 0.0 and driver.min() < 0.0  # loaded, then in tension
    assert driver[-1] == 0.0  # broken
    np.testing.assert_array_equal(fast, driver)
    np.testing.assert_array_equal(engine, driver)


def test_a_forgotten_contact_clears_its_effects_and_they_do_not_act():
    params = contact_force.packed_params(CONTACT)
    hist = np.zeros(contact_force.history_width("burger", params))
    law = contact_force.law_id("burger")
    c = contact(0.3 * T, 1e-3, DT, R, T, R, T)
    contact_force.contact_force(law, c, params, hist)
    assert hist[len(burger.HISTORY):].any()  # the yield element holds a force
    apart = contact(-1e-5, -1e-3, DT, R, T, R, T)  # a fresh gap after breakage: state 0
    hist[0] = 0.0
    assert contact_force.contact_force(law, apart, params, hist) == (0.0,) * 7
    assert not hist.any()
