"""What the lab measures and how: the press test method (§2.4), applied alike to measured press
logs and to simulated plate records, so that both are compared on equal terms.

Below the engine and the protocols (which process their plate record with it) and the readers
of measured curves (``io``); it needs nothing but NumPy.
"""
