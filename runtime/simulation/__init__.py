"""Simulation: the true plant, the simulated human, the closed loop, its metrics and figures."""
