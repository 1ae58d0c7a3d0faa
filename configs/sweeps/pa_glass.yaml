# P/A across the glass mixes of Table 1 (G0.15 ... G0.22 differ only in cement content, hence
# paste-to-aggregate ratio), five specimens each (§6.2).
name: P/A for the glass mixes
axes:
  base: [../G015.yaml, ../G017.yaml, ../G020.yaml, ../G022.yaml]
seeds: 5
metrics: [specimen_mass_kg, initial_porosity, final_porosity, stress_at_strain.0.05,
          stress_at_strain.0.10, stress_at_strain.0.15]
