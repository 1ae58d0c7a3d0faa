# Ca029 on the per-area paste in a frictionless mould: what the mould wall's shear does to the
# curve and to §3.2's grading order (docs/run.md, "The mould's own friction").
extends: [../Ca029.yaml, ../models/film_paste.yaml, ../models/frictionless_mould.yaml]
