"""Validation: the generated C against the independent NumPy reference, on the host and on a Cortex-M4 under QEMU."""
