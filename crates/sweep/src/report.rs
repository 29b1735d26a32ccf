//! The steps of the pipeline as functions of a scenario, returning serialisable reports.

use serde::Serialize;
use wheelrail_lubrication::{LoadShare, LoadShareSettings};

use crate::error::SweepError;
use crate::scenario::{KN_TO_N, Scenario};

/// The scenario values a report echoes, in the scenario's units.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ScenarioSummary {
    /// RMS roughness σ (µm).
    pub sigma_um: f64,
    /// Running speed (km/h).
    pub speed_kmh: f64,
    /// The liquid.
    pub medium: String,
    /// σ/R, the paper's dimensionless roughness.
    pub sigma_over_radius: f64,
}

impl ScenarioSummary {
    /// The summary of `scenario`.
    pub fn of(scenario: &Scenario) -> Self {
        ScenarioSummary {
            sigma_um: scenario.surface.sigma_um,
            speed_kmh: scenario.operation.speed_kmh,
            medium: scenario.operation.medium.label().to_owned(),
            sigma_over_radius: scenario.surface.sigma_um * 1e-6 / scenario.geometry.wheel_radius_m,
        }
    }
}

/// One load-sharing solve (MODEL.md §3) at the scenario's load.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct LoadShareReport {
    /// The scenario it was computed for.
    pub scenario: ScenarioSummary,
    /// The load (kN).
    pub load_kn: f64,
    /// The solution: γ1, γ2, the load ratios, h, iterations and residual.
    #[serde(flatten)]
    pub share: LoadShare,
}

/// Solves the load sharing at the scenario's load (`operation.load_kn`, default W_s).
///
/// # Errors
/// [`SweepError::InvalidScenario`] for an invalid scenario; [`SweepError::Lubrication`] when the
/// solve fails.
pub fn load_share(scenario: &Scenario) -> Result<LoadShareReport, SweepError> {
    let contact = scenario.contact()?;
    let load_n = scenario.load_n();
    let share = contact.load_share(load_n, &LoadShareSettings::default())?;
    Ok(LoadShareReport {
        scenario: ScenarioSummary::of(scenario),
        load_kn: load_n / KN_TO_N,
        share,
    })
}

/// The load sharing at the scenario's load over a grid of roughnesses (µm) and speeds (km/h),
/// roughness-major: the table of the paper's Fig. 4.
///
/// # Errors
/// The first failing point's error.
pub fn load_share_grid(
    base: &Scenario,
    sigmas_um: &[f64],
    speeds_kmh: &[f64],
) -> Result<Vec<LoadShareReport>, SweepError> {
    let mut out = Vec::with_capacity(sigmas_um.len() * speeds_kmh.len());
    for &sigma in sigmas_um {
        for &speed in speeds_kmh {
            let mut s = base.clone();
            s.surface.sigma_um = sigma;
            s.operation.speed_kmh = speed;
            out.push(load_share(&s)?);
        }
    }
    Ok(out)
}
