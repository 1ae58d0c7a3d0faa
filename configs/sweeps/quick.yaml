# The quick example: K (the paste law's scaling, Table 3) for G0.22, three values x two
# specimens. A few minutes on 2 cores:  pcdem sweep configs/sweeps/quick.yaml
name: quick K for G0.22
description: the paste law's scaling K around the re-calibrated 1e5 (docs/run.md)
base: ../G022.yaml
axes:
  contact.scaling_K: [3.0e4, 1.0e5, 3.0e5]
seeds: 2
metrics: [specimen_mass_kg, initial_porosity, final_porosity, stress_at_strain.0.05,
          stress_at_strain.0.10]
