"""Diagnosis: where model and measurement disagree, which candidate effect explains it.

``disagreement`` (residual regions, noise, words), ``candidates`` (the effects of
``laws/effects`` that apply to an experiment, with what is fitted), ``two_sphere_fit`` (the
Burger law plus one effect fitted jointly on several speeds), ``select`` (held-out scoring and
the decision), ``shyshko`` (the contact-level workflow) and ``outputs`` (files).
"""
