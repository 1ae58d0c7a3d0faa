"""Parameter sweeps: a base mix config plus axes over its fields, run as independent tasks.

``spec`` (the sweep file), ``metrics`` (the summary figures a sweep tabulates), ``variants``
(points → validated configs named by their hash), ``cost`` (what a specimen will take),
``execute`` (tasks on local worker processes or a Dask cluster, resumable), ``results``
(tables) and ``plots``; ``run`` ties them together for ``pcdem sweep``.
"""
