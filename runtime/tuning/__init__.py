"""`mrmgen tune`: the controller gains searched in closed loop (docs/tuning.md)."""
