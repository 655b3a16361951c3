"""`agdi campaign`: seeded Monte Carlo studies over a grid of scenario keys, on Dask.

spec (the campaign file and its plan of runs), block (one block of runs inside a worker),
engine (the Dask cluster and the flow of blocks), table (runs.parquet and the aggregate),
laws (a grid over controller.law as agdi compare's compare.json), figures, and command
(the CLI glue). The format is documented in scenarios/README.md.
"""
