"""``pcdem paper``: every table and figure of the paper pcdem reproduces, run as tasks of the
sweep's executor and written as one report beside the paper's published values."""
