"""Plan -> timed program: tool paths, IK, timing, transfers, and the checks on them."""
