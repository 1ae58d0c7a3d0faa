# Contact law diagnosed by 'pcdem diagnose shyshko' on the shipped reference (squeeze flow)
# named effects, in the order added: lubrication, film_yield; values absolute (K = 1, the paste of the test)
contact:
  scaling_K: 1.0
  burger:
    alpha: 1.0e-10
    beta: 1.0192805625487797
    psi: 0.6991513284603387
    kelvin_stiffness_base_N_per_m4: 97740862.83066027
    kelvin_viscosity_base_N_s_per_m4: 26743697.180132605
    maxwell_stiffness_base_N_per_m4: 819743164673.9747
    maxwell_viscosity_base_N_s_per_m4: 11455388.243038844
  effects:
    lubrication:
      viscosity_Pa_s: 2.548319487222874
      min_gap_m: 3.856695475621604e-05
    film_yield:
      yield_stress_Pa: 31.492884895702502
      yield_displacement_m: 4.619531097401687e-06
