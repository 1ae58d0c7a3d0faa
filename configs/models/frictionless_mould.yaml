# A frictionless mould (docs/run.md, "The mould's own friction"): at every wall contact the
# paste's shear and the law's friction give way to the mould's Coulomb friction, here 0, the
# bound on what the wall's shear does to a curve. Use it as a further base file:
# extends: [../Ca029.yaml, ../models/film_paste.yaml, ../models/frictionless_mould.yaml].
contact:
  effects:
    wall_friction: {friction_coefficient: 0.0}
