//! Workspace-level tests, in one test binary: the composed pipeline, regression snapshots, the
//! freshness of `docs/reproduction.md`, and the crate graph of `docs/architecture.md`.

mod architecture;
mod calibration_fresh;
mod pipeline;
mod reproduction_fresh;
mod snapshots;
