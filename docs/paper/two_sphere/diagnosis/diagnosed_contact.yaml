# Contact law diagnosed by 'pcdem diagnose shyshko' on the shipped reference (squeeze flow)
# named effects, in the order added: lubrication, film_yield; values absolute (K = 1, the paste of the test)
contact:
  scaling_K: 1.0
  burger:
    alpha: 1.0e-10
    beta: 1.0192806271007813
    psi: 0.6991507342447529
    kelvin_stiffness_base_N_per_m4: 97740895.65419918
    kelvin_viscosity_base_N_s_per_m4: 26743608.037447724
    maxwell_stiffness_base_N_per_m4: 819741861011.7451
    maxwell_viscosity_base_N_s_per_m4: 11455370.428922089
  effects:
    lubrication:
      viscosity_Pa_s: 2.5483197847788417
      min_gap_m: 3.8566958135106516e-05
    film_yield:
      yield_stress_Pa: 31.492885514512043
      yield_displacement_m: 4.619530539584867e-06
