//! The steps of the pipeline as functions of a scenario, returning serialisable reports.

use serde::Serialize;
use wheelrail_lubrication::{
    DampingLaw, InterfaceLaws, LoadShare, LoadShareSettings, dynamic_parameters, static_equilibrium,
};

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

/// The stiffness law F_k = k z_a^α (Eq. 12) as reported.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct StiffnessFitReport {
    /// k (N/m^α).
    pub k: f64,
    /// α.
    pub alpha: f64,
    /// R² of ln F_k.
    pub r_squared: f64,
    /// RMS of the log residuals.
    pub rms_log_residual: f64,
    /// max |F̂ − F|/F over the curve.
    pub max_relative_error: f64,
    /// Standard errors of k and α.
    pub std_errors: ParameterErrors,
    /// 95 % intervals of k (exp(ln k ± t se)) and α.
    pub ci95: ParameterIntervals,
}

/// Standard errors by parameter name.
pub type ParameterErrors = std::collections::BTreeMap<&'static str, f64>;
/// 95 % intervals by parameter name, as [low, high].
pub type ParameterIntervals = std::collections::BTreeMap<&'static str, [f64; 2]>;

/// The damping law C_t = c z_a^n + b (Eq. 18) as reported.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct DampingFitReport {
    /// `fit` when fitted to the curve, `given` when supplied by the user.
    pub source: &'static str,
    /// c.
    pub c: f64,
    /// n.
    pub n: f64,
    /// b (N·s/m).
    pub b: f64,
    /// Weighted R² of the relative residuals (`None` when given).
    pub r_squared: Option<f64>,
    /// RMS relative residual (`None` when given).
    pub rms_relative_residual: Option<f64>,
    /// max |Ĉ − C|/C over the curve (`None` when given).
    pub max_relative_error: Option<f64>,
    /// Standard errors of c, n, b (empty when given).
    pub std_errors: ParameterErrors,
    /// 95 % intervals of c, n, b (empty when given).
    pub ci95: ParameterIntervals,
}

/// One point of the characteristic curve as reported.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CurvePointReport {
    /// z_a = z0 − h (m).
    pub deflection_m: f64,
    /// F_k (N).
    pub force_n: f64,
    /// C_t of the damping model (N·s/m).
    pub damping_n_s_per_m: f64,
    /// h (m).
    pub film_thickness_m: f64,
    /// 1/γ1.
    pub fluid_load_ratio: f64,
    /// K_a (N/m).
    pub asperity_stiffness_n_per_m: f64,
    /// C_a (N·s/m).
    pub solid_damping_n_s_per_m: f64,
    /// C_l (N·s/m; 0 unless the model is `paper`).
    pub liquid_damping_n_s_per_m: f64,
}

/// The interface characteristics and the dimensionless parameters (MODEL.md §4, §5.1).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CharacterizeReport {
    /// The scenario.
    pub scenario: ScenarioSummary,
    /// The damping model of the curve.
    pub damping_model: &'static str,
    /// z0 (m).
    pub z0_m: f64,
    /// The load that fixed z0 (N), `None` when z0 was given.
    pub reference_load_n: Option<f64>,
    /// Eq. 12.
    pub stiffness_fit: StiffnessFitReport,
    /// Eq. 18; `None` when the damping curve could not be fitted (see `damping_fit_error`).
    pub damping_fit: Option<DampingFitReport>,
    /// Why the damping curve could not be fitted.
    pub damping_fit_error: Option<String>,
    /// δ (m).
    pub static_deflection_m: f64,
    /// α k δ^{α−1} (N/m).
    pub contact_stiffness_n_per_m: f64,
    /// k(δ) = k1 + α k δ^{α−1} (N/m).
    pub total_stiffness_n_per_m: f64,
    /// ω_s (rad/s).
    pub natural_frequency_rad_s: f64,
    /// β_n.
    pub beta_n: f64,
    /// ζ1 (`None` without a damping law).
    pub zeta1: Option<f64>,
    /// ζ2 (`None` without a damping law).
    pub zeta2: Option<f64>,
    /// c1/(2 m ω_s).
    pub zeta_suspension: f64,
    /// F_n.
    pub excitation_ratio: f64,
    /// The dimensionless F = F_e/(m ω_s² δ).
    pub force_amplitude: f64,
    /// The curve.
    pub curve: Vec<CurvePointReport>,
}

impl CharacterizeReport {
    /// The dimensionless oscillator parameters, when the damping law exists.
    pub fn interface_laws(&self) -> Option<InterfaceLaws> {
        self.damping_fit.as_ref().map(|d| InterfaceLaws {
            k: self.stiffness_fit.k,
            alpha: self.stiffness_fit.alpha,
            c: d.c,
            n: d.n,
            b: d.b,
        })
    }
}

/// Computes the characteristic curve, its fits and the dimensionless parameters of `scenario`.
///
/// A damping curve that the law c z^n + b cannot follow (the printed `paper` model, whose C_t
/// falls and then rises) is not an error of the whole run: the report carries the stiffness
/// results, `damping_fit: None` and the reason in `damping_fit_error`.
///
/// # Errors
/// [`SweepError::InvalidScenario`] for an invalid scenario; [`SweepError::Lubrication`] when a
/// solve or the stiffness fit fails.
pub fn characterize(scenario: &Scenario) -> Result<CharacterizeReport, SweepError> {
    let contact = scenario.contact()?;
    let settings = scenario.characteristic_settings()?;
    let system = scenario.system();
    let ch = wheelrail_lubrication::characterize(&contact, &system, &settings)?;
    let fit = &ch.stiffness_fit;
    let f_n = scenario.excitation.excitation_ratio;
    let eq = static_equilibrium(fit.k.value, fit.alpha.value, &system, f_n)?;
    let (damping_fit, damping_fit_error) = match &ch.damping {
        Ok(law) => (Some(damping_report(law)), None),
        Err(e) => (None, Some(e.to_string())),
    };
    let mut report = CharacterizeReport {
        scenario: ScenarioSummary::of(scenario),
        damping_model: ch.damping_model.name(),
        z0_m: ch.z0_m,
        reference_load_n: ch.reference_load_n,
        stiffness_fit: StiffnessFitReport {
            k: fit.k.value,
            alpha: fit.alpha.value,
            r_squared: fit.quality.r_squared,
            rms_log_residual: fit.quality.rms,
            max_relative_error: fit.quality.max_relative_error,
            std_errors: [("k", fit.k.std_error), ("alpha", fit.alpha.std_error)].into(),
            ci95: [
                ("k", [fit.k.ci95_low, fit.k.ci95_high]),
                ("alpha", [fit.alpha.ci95_low, fit.alpha.ci95_high]),
            ]
            .into(),
        },
        damping_fit,
        damping_fit_error,
        static_deflection_m: eq.static_deflection_m,
        contact_stiffness_n_per_m: eq.contact_stiffness_n_per_m,
        total_stiffness_n_per_m: eq.total_stiffness_n_per_m,
        natural_frequency_rad_s: eq.natural_frequency_rad_s,
        beta_n: eq.beta_n,
        zeta1: None,
        zeta2: None,
        zeta_suspension: eq.zeta_suspension,
        excitation_ratio: f_n,
        force_amplitude: eq.force_amplitude,
        curve: ch
            .curve
            .iter()
            .map(|p| CurvePointReport {
                deflection_m: p.deflection_m,
                force_n: p.force_n,
                damping_n_s_per_m: p.damping_n_s_per_m,
                film_thickness_m: p.film_thickness_m,
                fluid_load_ratio: p.fluid_load_ratio,
                asperity_stiffness_n_per_m: p.asperity_stiffness_n_per_m,
                solid_damping_n_s_per_m: p.solid_damping_n_s_per_m,
                liquid_damping_n_s_per_m: p.liquid_damping_n_s_per_m,
            })
            .collect(),
    };
    if let Some(laws) = report.interface_laws() {
        let p = dynamic_parameters(&laws, &system, f_n)?;
        report.zeta1 = Some(p.zeta1);
        report.zeta2 = Some(p.zeta2);
    }
    Ok(report)
}

fn damping_report(law: &DampingLaw) -> DampingFitReport {
    match &law.fit {
        Some(fit) => DampingFitReport {
            source: "fit",
            c: law.c,
            n: law.n,
            b: law.b,
            r_squared: Some(fit.quality.r_squared),
            rms_relative_residual: Some(fit.quality.rms),
            max_relative_error: Some(fit.quality.max_relative_error),
            std_errors: [
                ("c", fit.c.std_error),
                ("n", fit.n.std_error),
                ("b", fit.b.std_error),
            ]
            .into(),
            ci95: [
                ("c", [fit.c.ci95_low, fit.c.ci95_high]),
                ("n", [fit.n.ci95_low, fit.n.ci95_high]),
                ("b", [fit.b.ci95_low, fit.b.ci95_high]),
            ]
            .into(),
        },
        None => DampingFitReport {
            source: "given",
            c: law.c,
            n: law.n,
            b: law.b,
            r_squared: None,
            rms_relative_residual: None,
            max_relative_error: None,
            std_errors: Default::default(),
            ci95: Default::default(),
        },
    }
}
