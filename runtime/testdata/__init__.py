"""Test data: random and named chains for tests and benchmarks."""
