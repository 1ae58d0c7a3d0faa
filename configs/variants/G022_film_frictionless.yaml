# G022 on the per-area paste in a frictionless mould: what the mould wall's shear does to the
# pour and the curve of the mix the model is calibrated on (docs/run.md, "The mould's own
# friction").
extends: [../G022.yaml, ../models/film_paste.yaml, ../models/frictionless_mould.yaml]
