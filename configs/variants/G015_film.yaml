# G0.15 with the paste in its own units (configs/models/film_paste.yaml): with
# G022_film.yaml, the P/A series of §6.2 on that model (docs/run.md, "The paste in its own units").
extends: [../G015.yaml, ../models/film_paste.yaml]
