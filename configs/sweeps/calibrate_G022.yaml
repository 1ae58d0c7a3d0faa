# The standing bed's calibration on G0.22 (docs/run.md, "Calibration"): the paste's scaling K
# and the yield base Y of the normal yield, against every published fact at once: specimen
# mass 2.02 +- 0.07 kg, about 50 % initial porosity (section 3.1), settlement at rest <= 1 mm,
# plate travel to the pre-load about one aggregate, a long low-slope stretch then an abrupt
# rise. K scales Table 2, Table 3's tangential Yield and Y alike; Y = 6.2e4 N/m3 is the trace
# of Carbopol's 42 Pa (benchmarks/yield_trace.py). One specimen per point (the scatter of the
# facts over seeds is measured at the chosen point, docs/run.md). About 25 minutes of one core
# (--dry-run).
name: standing bed, G0.22
base: ../G022.yaml
axes:
  contact.scaling_K: [5.0e4, 1.0e5, 2.0e5]
  contact.effects.paste_yield.yield_base_N_per_m3: [6.2e4, 1.24e5, 2.48e5]
seeds: 1
metrics: [specimen_mass_kg, initial_porosity, settlement_at_rest_mm, plate_travel_to_preload_mm,
          final_porosity, final_porosity_discounted, stress_at_strain.0.05,
          stress_at_strain.0.10, stress_at_strain.0.15, final_strain, wall_time_s]
