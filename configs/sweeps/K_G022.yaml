# K (Table 3's scaling of the Carbopol paste law) for G0.22 over two decades, five specimens per
# value as the paper averages for glass (§6.2). About 12 minutes of one core (--dry-run).
name: K for G0.22
base: ../G022.yaml
axes:
  contact.scaling_K: {range: {start: 1.0e4, stop: 1.0e6, num: 5, scale: log}}
seeds: 5
metrics: [specimen_mass_kg, initial_porosity, final_porosity, max_stress_MPa,
          stress_at_strain.0.05, stress_at_strain.0.10, stress_at_strain.0.15]
