# Press speed for G0.22: the lab's 20 mm/min (§2.4) against slower and faster presses (the
# paper's two-sphere tests span 10-200 mm/min, §5). Slower presses take longer to simulate.
name: press speed for G0.22
base: ../G022.yaml
axes:
  protocol.compaction.press_speed_mm_per_min: [10, 20, 50, 100, 200]
seeds: 3
metrics: [final_porosity, max_stress_MPa, stress_at_strain.0.05, stress_at_strain.0.10,
          inertial_number_max]
