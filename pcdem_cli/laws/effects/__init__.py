"""Optional extra physics added on top of a contact law, one module per effect.

Recipe for a new effect ``<name>`` (the contract is in ``laws/contract.py``):

1. ``effects/<name>.py`` declares ``NAME``; a pydantic ``Params`` model (unit-suffixed fields,
   validated from the config's ``contact.effects.<name>``); ``PARAMS`` and ``pack(p)`` (the
   float64 row of its values from a validated ``Params``); ``HISTORY`` (its per-contact slots);
   ``step_limits(p, volume_m3, radius_m) -> (stiffness N/m, explicit dashpot N·s/m)``, what it
   adds to the stiffest spring and the strongest explicit dashpot of a contact with that paste
   overlap between cores of effective radius ``radius_m``, so that the automatic time step
   resolves it (a force that flips with the sign of a speed is written as a stiff spring-slider,
   not a steep rate function: that keeps it finite); ``SIGNATURE`` and ``APPLIES_TO`` (what the
   diagnosis reads; an effect it must never try, a choice rather than a missing force, has an
   empty ``APPLIES_TO`` and says why in ``NOT_A_CANDIDATE``); and an njit
   ``apply(c, f, params, hist) -> f``: ``c`` the contact (``contract.Contact``), ``f`` =
   (fn, ftx, fty, ftz, mx, my, mz) the forces and the effects' torque on i so far, returned
   with its term added. An effect acts on a contact the law keeps
   (while the law's state is not 0). ``FITTING``: for each experiment of ``APPLIES_TO``, a
   ``fitting.Fitting`` of the Params fields the diagnosis and calibration fit, their bounds
   and starts (``fitting.py``). Optional: ``NEEDS_PASTE_LAYER = True`` for a film that ends
   where the paste layers meet (the config refuses it on a law without a paste layer).
2. ``effects/registry.py``: add the module to ``EFFECTS`` (the registry line; a contract test
   fails if a module in this folder is not registered; ``common.py`` and ``fitting.py`` hold
   what several effects share and are not effects).

A config switches it on with ``contact.effects: {<name>: {...its Params...}}``.
"""
