"""Robustness campaigns: many seeded closed-loop runs with configuration keys drawn, on Dask."""
