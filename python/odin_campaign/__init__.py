"""Fault campaigns on dask.distributed: the runs of a campaign file (expanded by the Rust
`odin-sim campaign FILE --plan`, so that both runners run the same runs with the same ids), a few
per task through `odin-sim campaign --run-json` (the local runner's code: native.py), or, with the fmpy engine,
each through OdinPlant.fmu and OdinRegionController.fmu with fmpy, in the call order of the Rust
master (`sim/src/master.rs`, sequential coupling, eta_d set as inputs: loop.py)."""
