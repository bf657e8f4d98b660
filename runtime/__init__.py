"""Runtime: what runs numbers. Here: the NumPy reference model and controller, the compiled C
controller, the compiler driver. Below: validation/, simulation/, testdata/."""
