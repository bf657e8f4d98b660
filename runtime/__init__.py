"""Runtime: NumPy reference, Pinocchio model, random chains, simulation, build and verification."""
