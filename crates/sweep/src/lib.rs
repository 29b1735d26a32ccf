//! The wheelrail pipeline: rough contact → load sharing → fitted laws → nonlinear dynamics.
//!
//! This crate composes the core crates behind a stable API, and it is the only layer that does
//! I/O (scenario files, results, plots); the `wheelrail` binary is a thin command line over it.
//!
//! | step | function | report |
//! |---|---|---|
//! | load sharing at one load (MODEL.md §3) | [`load_share`] | [`LoadShareReport`] |
//! | characteristic curve, fits, §5.1 parameters (MODEL.md §4) | [`characterize`] | [`CharacterizeReport`] |
//! | backbone: Eq. 36 beside the numerical one | [`backbone`], [`backbone_symmetric`] | [`BackboneReport`] |
//! | frequency response from dimensionless parameters | [`frequency_response`] | [`FrcReport`] |
//! | the same through the whole chain | [`frequency_response_of`] | ([`CharacterizeReport`], [`FrcReport`]) |
//! | everything for one scenario | [`run_scenario`] | [`RunResult`] |
//! | a grid of scenarios in parallel, with progress | [`run_grid`] + an [`Observer`] | `Vec<Result<RunResult, _>>` |
//! | results.json, CSV and plots | [`outputs::write_run_outputs`] | files |
//! | the paper's tables and figures | [`paper::reproduce`], [`paper::figures`] | [`paper::Reproduction`] |
//!
//! A [`Scenario`] holds every input of MODEL.md §1 in the units users think in (µm, km/h, kN, t),
//! in sections, each default written once (in the section's `impl Default`, or taken from the
//! core crate's settings). It converts to SI once and validates, naming the offending key
//! (`surface.sigma_um`); the command line names the flag after the key (`--sigma-um`). Scenarios
//! read from TOML files reject unknown keys and report the file, the line or key, and the reason.
//!
//! ```
//! use wheelrail_sweep::{Scenario, load_share};
//!
//! let mut scenario = Scenario::default(); // MODEL.md §1: σ = 0.4 µm, 200 km/h, water, W_s
//! scenario.surface.sigma_um = 0.3;
//! let report = load_share(&scenario).unwrap();
//! assert!(report.share.fluid_load_ratio > 0.5);
//! ```
//!
//! A grid, in parallel, with the results in grid order:
//!
//! ```no_run
//! use wheelrail_sweep::{DampingName, GridSpec, Scenario, Silent, run_grid};
//!
//! let mut s = Scenario::default();
//! s.characteristic.damping = DampingName::SolidOnly;
//! s.grid = GridSpec { sigma_um: Some(vec![0.3, 0.4, 0.5]), ..Default::default() };
//! for run in run_grid(&s, &Silent).unwrap() {
//!     let run = run.unwrap();
//!     let frc = run.frc.as_ref().unwrap();
//!     println!("{}: jump up {:?}, jump down {:?}", run.label, frc.sweep.jump_up_omega, frc.sweep.jump_down_omega);
//! }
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
    BackboneReport, BackboneReportPoint, CuspReport, FoldCurvePointReport, FoldReport, FrcReport,
    HbPointReport, HbReport, OscillatorSpec, Peak, backbone, backbone_symmetric, cusp,
    damping_ratio_at_static_deflection, frequency_response, frequency_response_of,
    harmonic_balance, oscillator_of,
};
pub use scenario::{
    BetaNRule, CharacteristicSpec, CustomMedium, DampingName, DynamicsSpec, ExcitationSpec,
    GeometrySpec, GridSpec, IntegratorName, MaterialsSpec, MediumSpec, ModelName, OperationSpec,
    Scenario, SurfaceSpec, VehicleSpec,
};
