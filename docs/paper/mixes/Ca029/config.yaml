name: Ca0.29
description: crushed limestone 5-12 mm, cement 400 kg/m3, w/c 0.29 (Table 1)
aggregate:
  name: crushed limestone
  density_kg_per_m3: 2640.0
  water_absorption_percent: 0.83
  content_kg_per_m3: 1400.0
  grading:
    mono_size: null
    curve:
    - sieve_mm: 5.0
      passing_percent: 0.0
    - sieve_mm: 6.3
      passing_percent: 15.0
    - sieve_mm: 8.0
      passing_percent: 45.0
    - sieve_mm: 10.0
      passing_percent: 78.0
    - sieve_mm: 12.0
      passing_percent: 100.0
  n_classes: 4
paste:
  cement_kg_per_m3: 400.0
  water_cement_ratio: 0.29
  cement_density_kg_per_m3: 3000.0
  water_density_kg_per_m3: 1000.0
  retarder_percent_of_cement: 1.0
  alpha_eq_override: null
contact:
  law: burger
  scaling_K: 100000.0
  burger:
    alpha: 0.0
    elastic_recovery: true
    beta: 1.333
    psi: 0.775
    kelvin_stiffness_base_N_per_m4: 5230000.0
    kelvin_viscosity_base_N_s_per_m4: 1430000.0
    maxwell_stiffness_base_N_per_m4: 76000000.0
    maxwell_viscosity_base_N_s_per_m4: 61800000.0
  kelvin_voigt:
    stiffness_base_N_per_m4: 5230000.0
    viscosity_base_N_s_per_m4: 1430000.0
  hooke:
    stiffness_N_per_m: 10000.0
    restitution: 0.5
    friction: 0.5
    tangential_stiffness_ratio: 0.2857142857142857
  tangential:
    poisson_ratio: 0.25
    layer_friction: 0.6
    core_friction: 0.75
    yield_base_N_per_m3: 1000000.0
  core:
    stiffness_N_per_m: 55000000000.0
  effects:
    paste_yield:
      yield_base_N_per_m3: 62000.0
      yield_displacement_m: 1.0e-05
      cap_frequency_rad_per_s: null
geometry:
  mould:
    diameter_mm: 100.0
    height_mm: 200.0
  funnel:
    height_mm: 100.0
    top_diameter_mm: 150.0
  plate:
    diameter_mm: 95.0
protocol:
  deposition:
    loose_packing_fraction: 0.52
    fill_height_above_mould_mm: 40.0
    placement: funnel
    lifts: 3
    overfill_factor: 1.2
    settled_kinetic_ratio: 0.0001
    min_time_s: 0.2
    max_time_s: 3.0
    sampling_interval_s: 0.01
  strike_off:
    stiffening_time_s: 0.1
    settle_min_time_s: 0.05
    settle_max_time_s: 0.3
  compaction:
    press_speed_mm_per_min: 20.0
    approach_speed_mm_per_min: null
    preload_MPa: 0.0127
    stop_load_kN: 10.0
    stop_displacement_mm: 40.0
    sampling_interval_s: 0.2
  rest_s: 60.0
  specimens: 3
numerics:
  seed: 1
  threads: null
  time_step:
    policy: auto
    safety_factor: 0.2
    fixed_s: null
    from_contacts: true
    settling_from_contacts: true
    contacts_safety_factor: 0.5
    worst_case_floor: true
  mass_scaling:
    policy: auto
    factor: null
    max_inertial_number: 0.001
    by_size: true
  core_stiffness:
    policy: auto
    stiffness_N_per_m: null
    max_core_overlap_fraction: 0.01
    settling_overlap_fraction: null
  deposition_damping: 0.1
  output:
    snapshot_interval_s: 5.0
    xdmf: true
