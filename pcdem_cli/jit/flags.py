"""The one place that sets the Numba compilation flags of pcdem's kernels.

``cache=True`` keeps compiled kernels on disk, so a warm start skips compilation;
``error_model="numpy"`` lets divisions skip the Python zero-division check (the kernels
guard their own divisions); ``fastmath`` stays off so NaN checks and IEEE results hold and
a run is reproducible bit for bit for a given thread count.

``INLINE`` compiles a function for inlining at Numba-IR level into its callers, under their
flags: a contact law's ``force`` inlined into the engine's pair loop costs 22 ns per Hooke
contact instead of 43 ns as a call (docs/engine.md, "Cost").
"""

JIT = {"cache": True, "nogil": True, "error_model": "numpy"}
PARALLEL_JIT = {**JIT, "parallel": True}
INLINE = {"inline": "always", "error_model": "numpy"}
