"""The Numba DEM engine: neighbour search, contact history, walls, force assembly, integration.

Kernels (``neighbors``, ``history``, ``forces``, ``integrate``, ``walls``, ``stepper``) take and
return arrays only; ``simulation.Simulation`` is the thin Python driver that owns the arrays.
The algorithm and its measured performance are described in docs/engine.md. Importing the
package compiles and changes nothing; a ``Simulation`` prepares Numba when it is built
(``pcdem_cli.jit.prepare``).
"""
