# Parameters of Pieralisi, Cavalaro & Aguado, "Discrete element modelling of the fresh state
# behavior of pervious concrete", stated once for every mix. The schema has the same values as
# defaults (tests/config/test_defaults.py checks it); they are written out here so a reader
# sees, in one file, what the paper fixes and where pcdem departs from it (K).
# Values are fitted (Table 2: on the two-sphere test of Shyshko et al.; Table 3: on mix G0.22)
# or measured (geometry, protocol, §2.3-2.4). Fields marked "assumed" are not in the paper.

contact:
  law: burger
  # K scales Table 2 (Carbopol) to the pervious-concrete paste (§6.2); the paper calibrated it on
  # the compaction of G0.22 and prints K = 1000 (Table 3). With Table 2's base coefficients read
  # in SI (N/m^4 times V_u in m^3) K = 1000 leaves the paste forces at millinewtons: the layer
  # does not hold the particles apart, the cores pack in contact and the G0.22 specimen weighs
  # 2.79 kg at a porosity of 0.28 (measured: 2.02 +- 0.07 kg, about 50 %, §3.1) with no
  # low-slope stretch. K = 1e5, re-calibrated on those published figures of G0.22 as the paper
  # did, gives 1.97 kg, 0.49 and the paper's curve shape (docs/run.md). The printed value:
  # configs/variants/G022_K1000.yaml.
  scaling_K: 1.0e5
  burger:                         # Table 2, calibrated at 200 mm/min
    alpha: 0.0
    beta: 1.333
    psi: 0.775
    kelvin_stiffness_base_N_per_m4: 5.23e6       # B_k,kn
    kelvin_viscosity_base_N_s_per_m4: 1.43e6     # B_eta,kn
    maxwell_stiffness_base_N_per_m4: 7.60e7      # B_k,mn
    maxwell_viscosity_base_N_s_per_m4: 6.18e7    # B_eta,mn
  tangential:
    poisson_ratio: 0.25           # assumed: Eqs. 19-20 need it, the paper gives no value
    layer_friction: 0.6           # Table 3, alpha_fric,e
    core_friction: 0.25           # Table 3, alpha_fric,i (glass); limestone overrides it
    yield_base_N_per_m3: 1.0e6    # Table 3, "Yield", read as a base coefficient x V_u
  core:
    stiffness_N_per_m: 5.5e10     # Table 3, k_n,inner
  effects:
    # Not in the paper: the yield stress of the paste in the normal direction, without which a
    # loaded contact creeps for ever and the struck-off bed sinks (docs/run.md). Y is a base
    # coefficient like Table 2's, scaled by K, traced to the two-sphere test as Table 2 is:
    # Carbopol's 42 Pa (section 5) over the test's bridge gives 6.2e4 N/m3
    # (python benchmarks/yield_trace.py). The calibration with K on G0.22's published facts
    # keeps both (configs/sweeps/calibrate_G022.yaml, docs/run.md "Calibration").
    # The bare law: contact.effects: {}.
    paste_yield:
      yield_base_N_per_m3: 6.2e4
      yield_displacement_m: 1.0e-5

geometry:
  mould: {diameter_mm: 100, height_mm: 200}       # §2.3
  funnel: {height_mm: 100, top_diameter_mm: 150}  # assumed: Fig. 13b gives no dimensions
  plate: {diameter_mm: 95}                        # §2.4, Fig. 2c

protocol:
  deposition:
    loose_packing_fraction: 0.52      # assumed: gives the 2.02 kg glass specimens of §3.1
    fill_height_above_mould_mm: 40    # assumed: enough overfill for the strike-off
  compaction:
    press_speed_mm_per_min: 20        # §2.4, 3.33e-4 m/s
    preload_MPa: 0.0127               # §2.4
    stop_load_kN: 10                  # §2.4
    stop_displacement_mm: 40          # §2.4
    sampling_interval_s: 0.2          # §2.4
