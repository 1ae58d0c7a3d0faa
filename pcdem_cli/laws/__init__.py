"""Contact laws as Numba functions (paper §4.2-4.3), shared by the DEM engine, the single-contact
driver and the two-sphere calibration.

One module per law (``burger``, ``kelvin_voigt``, ``hooke``), listed in ``registry.LAWS``;
what a law declares is the contract of ``contract.py``, checked when the registry is imported.
Optional extra physics lives in ``effects/`` (its own registry). ``contact_force`` is the one
compiled function that applies a law and then its effects; ``driver`` runs one contact through
an imposed history. The pieces the laws share: ``geometry`` (paste-overlap volume, Eqs. 3-4),
``tangential`` (§4.3.2), ``burgers_step`` (the corrected Eq. 5).
"""
