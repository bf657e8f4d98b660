"""Identification of the joints' friction (eq. 4) and rotor inertia from a logged experiment:
the log format (log.py), the estimate (estimate.py), the excitation experiment on the simulated
plant (excite.py) and the configuration written back (write.py). docs/how-to/identify-friction.md."""
