//! The whole chain for a scenario or a grid of scenarios: load sharing → characteristic curves →
//! fits → dynamic parameters → backbone → frequency response.

use rayon::prelude::*;
use serde::Serialize;

use crate::error::SweepError;
use crate::report::{CharacterizeReport, LoadShareReport, characterize, load_share};
use crate::response::{
    BackboneReport, FrcReport, OscillatorSpec, backbone, damping_ratio_at_static_deflection,
    frequency_response, oscillator_of,
};
use crate::scenario::{DampingName, Scenario};
use wheelrail_lubrication::LubricationError;

/// Progress of a long run. Every method has a no-op default, so a library user pays nothing; the
/// command line hangs a progress bar on it.
pub trait Observer: Sync {
    /// A run of `total` scenarios starts.
    fn started(&self, _total: usize) {}
    /// One scenario finished (in completion order, which varies with the thread count; results
    /// are returned in grid order regardless).
    fn finished_one(&self, _label: &str) {}
    /// The run finished.
    fn finished(&self) {}
}

/// The observer that observes nothing.
#[derive(Clone, Copy, Debug, Default)]
pub struct Silent;

impl Observer for Silent {}

/// Everything the pipeline computed for one scenario.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RunResult {
    /// σ, speed, medium and F_n.
    pub label: String,
    /// [`Scenario::hash`].
    pub scenario_hash: String,
    /// The scenario, in full.
    pub scenario: Scenario,
    /// The load sharing at the scenario's load (default W_s).
    pub load_share: LoadShareReport,
    /// The characteristic curve and fits with the damping model the dynamics used.
    pub characteristic: CharacterizeReport,
    /// The damping model the dynamics used (differs from the scenario's when `paper` is
    /// overdamped or infinite and `characteristic.solid_only_if_overdamped` is set).
    pub damping_used: DampingName,
    /// The characteristic with the scenario's own damping model, when the dynamics used another
    /// and it could be computed.
    pub scenario_damping_characteristic: Option<CharacterizeReport>,
    /// What the reader must know (a damping substitution, an overdamped contact, …).
    pub notes: Vec<String>,
    /// The dimensionless oscillator (`None` when no damping law exists).
    pub oscillator: Option<OscillatorSpec>,
    /// The Eq. 36 and numerical backbone at the oscillator's α and β_n.
    pub backbone: Option<BackboneReport>,
    /// The up and down sweeps.
    pub frc: Option<FrcReport>,
}

/// Runs the whole chain for one scenario (no grid).
///
/// # Errors
/// The first failing step's error (an invalid scenario, a failed solve or fit).
pub fn run_scenario(scenario: &Scenario) -> Result<RunResult, SweepError> {
    scenario.validate()?;
    let load = load_share(scenario)?;
    let paper = scenario.characteristic.damping == DampingName::Paper;
    let fallback = paper && scenario.characteristic.solid_only_if_overdamped;
    let mut notes = Vec::new();
    let mut used = scenario.clone();
    used.characteristic.damping = DampingName::SolidOnly;
    let (characteristic, scenario_damping_characteristic) = match characterize(scenario) {
        Ok(own) if paper => {
            let zeta = damping_ratio_at_static_deflection(&own);
            let no_law = own.damping_fit.is_none();
            if no_law || zeta > 1.0 {
                notes.push(format!(
                    "the paper's damping (Eqs. 14-17 as printed) gives a damping ratio of \
                     {zeta:.3e} at the static deflection{}{}",
                    if zeta > 1.0 {
                        ", an overdamped contact"
                    } else {
                        ""
                    },
                    if no_law {
                        ", and no law c z^n + b follows its curve"
                    } else {
                        ""
                    }
                ));
            }
            if (no_law || zeta > 1.0) && fallback {
                notes.push("the dynamics use solid-only damping (C_t = C_a) instead".to_owned());
                (characterize(&used)?, Some(own))
            } else {
                used = scenario.clone();
                (own, None)
            }
        }
        Ok(own) => {
            used = scenario.clone();
            (own, None)
        }
        Err(SweepError::Lubrication(LubricationError::InfiniteDamping { load_n })) if fallback => {
            notes.push(format!(
                "the paper's damping (Eq. 16) is infinite at {:.1} kN, where the film is full \
                 (A_a = 0); the dynamics use solid-only damping (C_t = C_a) instead",
                load_n / 1e3
            ));
            (characterize(&used)?, None)
        }
        Err(e) => return Err(e),
    };
    let damping_used = used.characteristic.damping;
    let (oscillator, backbone_report, frc) = match oscillator_of(&used) {
        Ok((_, osc)) => {
            let bb = backbone(osc.alpha, osc.beta_n, &used.dynamics)?;
            let frc = frequency_response(&osc, &used.dynamics, "chain")?;
            (Some(osc), Some(bb), Some(frc))
        }
        Err(SweepError::NoDampingLaw { reason }) => {
            notes.push(format!("no dynamics: {reason}"));
            (None, None, None)
        }
        Err(e) => return Err(e),
    };
    Ok(RunResult {
        label: scenario.label(),
        scenario_hash: scenario.hash(),
        scenario: scenario.clone(),
        load_share: load,
        characteristic,
        damping_used,
        scenario_damping_characteristic,
        notes,
        oscillator,
        backbone: backbone_report,
        frc,
    })
}

/// Runs every scenario of `scenario`'s grid in parallel, reporting progress to `observer`.
/// Results come back in grid order whatever the thread count, each point bitwise the same as a
/// sequential run.
///
/// # Errors
/// An invalid grid; the per-scenario errors are returned in place, so one failing point does
/// not lose the others.
pub fn run_grid(
    scenario: &Scenario,
    observer: &dyn Observer,
) -> Result<Vec<Result<RunResult, SweepError>>, SweepError> {
    let scenarios = scenario.expand()?;
    observer.started(scenarios.len());
    let results = scenarios
        .par_iter()
        .map(|s| {
            let r = run_scenario(s);
            observer.finished_one(&s.label());
            r
        })
        .collect();
    observer.finished();
    Ok(results)
}
