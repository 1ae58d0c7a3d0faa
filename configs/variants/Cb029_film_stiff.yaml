# Cb029 on the per-area paste with cores as stiff as elastic aggregates in the press: the core
# overlap at the largest force 0.3 % of d̄ (two Hertzian limestone cores of the mean size,
# E = 50 GPa: benchmarks/hertz_core.py), the pour's cores as shipped (docs/run.md, "The paste in
# its own units").
extends: [Cb029_film.yaml]
numerics:
  core_stiffness: {max_core_overlap_fraction: 0.003, settling_overlap_fraction: 0.01}
