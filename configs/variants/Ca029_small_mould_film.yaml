# Ca0.29 on the paste per area (configs/models/film_paste.yaml) in the mould of the scaling
# test (Cb029_scaled.yaml): the mould, funnel, plate, fill, press speed, stop load and stop
# travel scaled by 0.5627, the grading unchanged. The grains then stand in the mould as
# Cb0.29's do in the real one (mould-to-grain ratio 6.9 instead of 12.3), so this specimen
# against Ca0.29 measures the mould-to-grain ratio alone, and against Cb029_scaled_film.yaml
# (the same mould and mean diameter) the grading's shape alone (docs/run.md, "The scaling
# test").
extends: [../Ca029.yaml, ../models/film_paste.yaml]
name: Ca0.29-small-mould
description: Ca0.29, the paste per area, in the mould scaled by 0.5627 (mould-to-grain test)
geometry:
  mould: {diameter_mm: 56.27, height_mm: 112.53}
  funnel: {height_mm: 56.27, top_diameter_mm: 84.40}
  plate: {diameter_mm: 53.45}
protocol:
  deposition:
    fill_height_above_mould_mm: 22.51
  compaction:
    press_speed_mm_per_min: 11.253
    stop_load_kN: 3.166
    stop_displacement_mm: 22.51
