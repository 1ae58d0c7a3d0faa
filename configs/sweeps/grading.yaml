# Grading: limestone 5-12 mm (Ca0.29) against 9-20 mm (Cb0.29), three specimens each as the
# paper averages for limestone (§6.3). Ca0.29 is the expensive one: ~5 min per specimen on 2
# cores, ~6-9 min on one worker.
name: grading Ca vs Cb
axes:
  base: [../Ca029.yaml, ../Cb029.yaml]
seeds: 3
metrics: [n_particles, specimen_mass_kg, initial_porosity, final_porosity,
          stress_at_strain.0.05, stress_at_strain.0.10]
