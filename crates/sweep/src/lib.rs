//! The wheelrail pipeline: rough contact → load sharing → fitted laws → nonlinear dynamics.
//!
//! This crate composes the core crates behind a stable API: a [`Scenario`] holds every input of
//! MODEL.md §1 in the units users think in (µm, km/h, kN, t), converts them once to SI and
//! validates them, naming the offending key; the functions of this crate run the steps of the
//! pipeline on it and return typed, serialisable reports. The `wheelrail` binary is a thin
//! command line over them.
//!
//! ```
//! use wheelrail_sweep::{Scenario, load_share};
//!
//! let mut scenario = Scenario::default(); // MODEL.md §1: σ = 0.4 µm, 200 km/h, water, W_s
//! scenario.surface.sigma_um = 0.3;
//! let report = load_share(&scenario).unwrap();
//! assert!(report.share.fluid_load_ratio > 0.5);
//! ```
#![warn(missing_docs)]

mod error;
pub mod figures;
pub mod outputs;
pub mod paper;
mod pipeline;
pub mod plot;
mod report;
mod response;
pub mod scenario;

pub use error::SweepError;
pub use pipeline::{Observer, RunResult, Silent, run_grid, run_scenario};
pub use report::{
    CharacterizeReport, CurvePointReport, DampingFitReport, LoadShareReport, ParameterErrors,
    ParameterIntervals, ScenarioSummary, StiffnessFitReport, characterize, load_share,
    load_share_grid,
};
pub use response::{
    BackboneReport, BackboneReportPoint, FrcReport, OscillatorSpec, Peak, backbone,
    backbone_symmetric, damping_ratio_at_static_deflection, frequency_response,
    frequency_response_of, oscillator_of,
};
pub use scenario::{
    BetaNRule, CharacteristicSpec, CustomMedium, DampingName, DynamicsSpec, ExcitationSpec,
    GeometrySpec, GridSpec, IntegratorName, MaterialsSpec, MediumSpec, ModelName, OperationSpec,
    Scenario, SurfaceSpec, VehicleSpec,
};
