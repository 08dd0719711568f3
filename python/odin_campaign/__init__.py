"""Fault campaigns on dask.distributed: the runs of a campaign file (expanded by the Rust
`odin-campaign --plan`, so that both runners run the same runs with the same ids), each run
through OdinPlant.fmu and OdinRegionController.fmu with fmpy, in the call order of the Rust
master (`sim/src/master.rs`, sequential coupling, eta_d set as inputs)."""
