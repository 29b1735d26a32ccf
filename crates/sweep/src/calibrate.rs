//! Calibration of a scenario's unpublished inputs against target values of the stiffness law
//! F_k = k z_a^α: weighted least squares from many deterministic starts, and what the optimum
//! says about identifiability.
//!
//! The targets are data (the paper crate builds them from the published tables); this module
//! knows nothing of the paper. Each parameter has bounds and, where it spans decades, a log
//! scale; the solver works on u, the position in the box, with x = lo + (hi − lo) clamp(u, 0, 1)
//! (x the parameter or its log10): every evaluated point lies in the box, and a bound that binds
//! is a flat direction where the solver stops.

use rayon::prelude::*;
use serde::Serialize;
use wheelrail_fitting::{Identifiability, NlsSettings, fit_model, identifiability};
use wheelrail_lubrication::{MediumPreset, Z0Rule};

use crate::error::SweepError;
use crate::problem::Problem;
use crate::report::curve;
use crate::scenario::{MediumSpec, Scenario};

/// An unpublished input that a calibration may vary.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Param {
    /// Asperity density η (m⁻²), `surface.asperity_density_per_m2`.
    Eta,
    /// Summit radius β (µm), `surface.asperity_radius_um`.
    Beta,
    /// Length of the equivalent line contact L (m), `geometry.contact_length_m`.
    Length,
    /// Solid loss factor η_c (–), `vehicle.contact_loss_factor` (acts on the damping only).
    LossFactor,
    /// The load (N) at which z0 is the film thickness, `characteristic.z0 = { rule = "film-at-load" }`.
    Z0Load,
    /// The characteristic's lower load bound (× W_s), `characteristic.window_low_factor`.
    WindowLow,
    /// Its upper load bound (× W_s), `characteristic.window_high_factor`.
    WindowHigh,
}

impl Param {
    /// Every parameter, in the order of the command line's list.
    pub const ALL: [Param; 7] = [
        Param::Eta,
        Param::Beta,
        Param::Length,
        Param::LossFactor,
        Param::Z0Load,
        Param::WindowLow,
        Param::WindowHigh,
    ];

    /// The command-line name.
    pub fn name(self) -> &'static str {
        match self {
            Param::Eta => "eta",
            Param::Beta => "beta",
            Param::Length => "length",
            Param::LossFactor => "loss-factor",
            Param::Z0Load => "z0-load",
            Param::WindowLow => "window-low",
            Param::WindowHigh => "window-high",
        }
    }

    /// The scenario key it sets.
    pub fn key(self) -> &'static str {
        match self {
            Param::Eta => "surface.asperity_density_per_m2",
            Param::Beta => "surface.asperity_radius_um",
            Param::Length => "geometry.contact_length_m",
            Param::LossFactor => "vehicle.contact_loss_factor",
            Param::Z0Load => "characteristic.z0.load_n",
            Param::WindowLow => "characteristic.window_low_factor",
            Param::WindowHigh => "characteristic.window_high_factor",
        }
    }

    /// The search box (in the key's units) and whether the search is in log10.
    pub fn bounds(self) -> (f64, f64, bool) {
        match self {
            Param::Eta => (1e9, 1e12, true),
            Param::Beta => (5.0, 300.0, true),
            Param::Length => (1e-3, 0.1, true),
            Param::LossFactor => (1e-3, 0.5, true),
            Param::Z0Load => (1e3, 1e4, true),
            Param::WindowLow => (0.02, 0.5, false),
            Param::WindowHigh => (1.5, 10.0, false),
        }
    }

    /// The value in `s` (the wheel's weight m g for the default z0 rule).
    pub fn get(self, s: &Scenario) -> f64 {
        match self {
            Param::Eta => s.surface.asperity_density_per_m2,
            Param::Beta => s.surface.asperity_radius_um,
            Param::Length => s.geometry.contact_length_m,
            Param::LossFactor => s.vehicle.contact_loss_factor,
            Param::Z0Load => match s.characteristic.z0 {
                Z0Rule::FilmAtLoad { load_n } => load_n,
                _ => s.vehicle.wheel_mass_kg * s.vehicle.gravity_m_per_s2,
            },
            Param::WindowLow => s.characteristic.window_low_factor,
            Param::WindowHigh => s.characteristic.window_high_factor,
        }
    }

    /// Sets the value in `s`.
    pub fn set(self, s: &mut Scenario, v: f64) {
        match self {
            Param::Eta => s.surface.asperity_density_per_m2 = v,
            Param::Beta => s.surface.asperity_radius_um = v,
            Param::Length => s.geometry.contact_length_m = v,
            Param::LossFactor => s.vehicle.contact_loss_factor = v,
            Param::Z0Load => s.characteristic.z0 = Z0Rule::FilmAtLoad { load_n: v },
            Param::WindowLow => s.characteristic.window_low_factor = v,
            Param::WindowHigh => s.characteristic.window_high_factor = v,
        }
    }

    fn x_at(self, v: f64) -> f64 {
        if self.bounds().2 { v.log10() } else { v }
    }

    fn value_at(self, x: f64) -> f64 {
        if self.bounds().2 { 10f64.powf(x) } else { x }
    }

    fn x_box(self) -> (f64, f64) {
        let (lo, hi, _) = self.bounds();
        (self.x_at(lo), self.x_at(hi))
    }
}

impl std::str::FromStr for Param {
    type Err = String;

    fn from_str(s: &str) -> Result<Self, String> {
        Param::ALL
            .into_iter()
            .find(|p| p.name() == s)
            .ok_or_else(|| {
                let names: Vec<&str> = Param::ALL.iter().map(|p| p.name()).collect();
                format!("unknown parameter '{s}' (expected {})", names.join(", "))
            })
    }
}

/// One calibration target: a contact and the stiffness law published for it.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Target {
    /// A label (`"Table 2, 0.4 um, 200 km/h"`).
    pub label: String,
    /// Roughness σ (µm).
    pub sigma_um: f64,
    /// Speed (km/h).
    pub speed_kmh: f64,
    /// Medium.
    pub medium: MediumPreset,
    /// The published α and half a unit of its last printed digit.
    pub alpha: (f64, f64),
    /// The published k (N/m^α) and half a unit of its last printed digit in log10 k, if a k is
    /// a target.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub k: Option<(f64, f64)>,
}

/// How the parameters are shared among the targets.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Mode {
    /// One surface for every target: the physical reading.
    Shared,
    /// η and β free for each roughness σ (other parameters shared).
    PerRoughness,
}

/// Settings of a calibration.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct CalibrationSettings {
    /// Starts: the base scenario's values first, then a Halton set in the box.
    pub starts: usize,
    /// Offset of the Halton set (different seeds give different start sets).
    pub seed: u64,
    /// The α error that costs as much as one decade of k (weights of the least squares).
    pub alpha_scale: f64,
    /// The log10 k error that costs as much as `alpha_scale` of α.
    pub log10_k_scale: f64,
    /// Points of each one-at-a-time profile across the box.
    pub profile_points: usize,
    /// Relative singular value below which a parameter combination counts as unconstrained.
    pub rcond: f64,
    /// Forward-difference step in x (log10 or linear units).
    pub step: f64,
    /// Iteration cap of each start.
    pub max_iterations: u64,
}

impl Default for CalibrationSettings {
    fn default() -> Self {
        CalibrationSettings {
            starts: 16,
            seed: 0,
            alpha_scale: 0.1,
            log10_k_scale: 1.0,
            profile_points: 11,
            rcond: 1e-6,
            step: 1e-6,
            max_iterations: 60,
        }
    }
}

/// A free parameter of the calibration: a parameter, and the roughness it belongs to in the
/// per-roughness mode.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Free {
    /// Which input.
    pub param: Param,
    /// The roughness σ (µm) of its group, `None` when shared.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub sigma_um: Option<f64>,
}

impl Free {
    fn label(&self) -> String {
        match self.sigma_um {
            Some(s) => format!("{} (sigma {s} um)", self.param.name()),
            None => self.param.name().to_owned(),
        }
    }
}

/// The calibrated value of a free parameter.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FreeValue {
    /// The parameter.
    #[serde(flatten)]
    pub free: Free,
    /// The scenario key.
    pub key: &'static str,
    /// The value (the key's units).
    pub value: f64,
    /// The base scenario's value.
    pub base: f64,
    /// The box.
    pub bounds: (f64, f64),
    /// The value lies within 0.1 % of the box (in x) of a bound: the bound binds.
    pub at_bound: bool,
    /// Linearised 95 % interval in x (log10 for log parameters), if it exists.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub ci95_half_width_x: Option<f64>,
}

/// What one start did.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct StartReport {
    /// Its index (0: the base scenario's values).
    pub index: usize,
    /// Its initial values (the keys' units).
    pub initial: Vec<f64>,
    /// Its final cost, if it converged.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cost: Option<f64>,
    /// The error that stopped it, if it failed.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub error: Option<String>,
    /// Its iterations.
    pub iterations: u64,
}

/// A target at the calibrated parameters.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TargetResult {
    /// The target.
    #[serde(flatten)]
    pub target: Target,
    /// α at the calibrated parameters.
    pub alpha_calibrated: f64,
    /// k at the calibrated parameters (N/m^α).
    pub k_calibrated: f64,
    /// α at the base scenario's values.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub alpha_base: Option<f64>,
    /// k at the base scenario's values.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub k_base: Option<f64>,
}

/// A verdict on one target value.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Verdict {
    /// Which value (`"alpha, Table 2, 0.2 um, 200 km/h"`, `"alpha rises with roughness"`).
    pub target: String,
    /// The paper's value.
    pub paper: f64,
    /// The calibrated value.
    pub calibrated: f64,
    /// calibrated − paper (for log k: in decades).
    pub residual: f64,
    /// |residual| within half a unit of the paper's last printed digit.
    pub reached: bool,
    /// Why not, in one sentence with its number (empty when reached); for the roughness trend,
    /// the evidence either way.
    pub reason: String,
}

/// A one-at-a-time profile: the cost across the box of one parameter, the others at the optimum.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Profile {
    /// The parameter.
    pub free: Free,
    /// Its values where the chain solved (the key's units).
    pub values: Vec<f64>,
    /// The cost there.
    pub costs: Vec<f64>,
    /// The values of the profile where the chain fails (e.g. ηβσ below McCool's limit).
    pub infeasible: Vec<f64>,
}

/// Two target values whose gradients at the optimum point in opposite directions.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Conflict {
    /// One target value.
    pub a: String,
    /// The other.
    pub b: String,
    /// The cosine of their gradients (−1: directly opposed).
    pub cosine: f64,
}

/// How α varies with roughness at every point the calibration sampled.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RoughnessTrend {
    /// The roughnesses (µm) of the targets at one speed and medium, ascending.
    pub sigma_um: Vec<f64>,
    /// Points of the box where the chain solved (the starts' initial points and the optimum).
    pub sampled: usize,
    /// The largest α(σ_max) − α(σ_min) over them.
    pub max_rise: f64,
    /// The parameter values (the keys' units) where it is reached.
    pub max_rise_at: Vec<f64>,
    /// α at each σ there.
    pub max_rise_alpha: Vec<f64>,
    /// How many of them have α increasing at every step of σ.
    pub rising_everywhere: usize,
}

/// The result of [`calibrate`].
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Calibration {
    /// The mode.
    pub mode: Mode,
    /// The settings.
    pub settings: CalibrationSettings,
    /// The calibrated parameters.
    pub params: Vec<FreeValue>,
    /// The cost Σ r² at the optimum (α residuals over `alpha_scale`, log10 k over
    /// `log10_k_scale`).
    pub cost: f64,
    /// The cost at the base scenario's values.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cost_at_base: Option<f64>,
    /// Every start.
    pub starts: Vec<StartReport>,
    /// The targets at the optimum.
    pub targets: Vec<TargetResult>,
    /// The Jacobian at the optimum in x (log10 or linear units): singular values, directions,
    /// unconstrained combinations.
    pub identifiability: Identifiability,
    /// The names of the free parameters, in the order of the directions' entries.
    pub direction_names: Vec<String>,
    /// One-at-a-time profiles.
    pub profiles: Vec<Profile>,
    /// The most opposed pairs of target values (cosine < −0.5), most opposed first.
    pub conflicts: Vec<Conflict>,
    /// α against roughness over the sampled points, where the targets vary σ at one speed.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub roughness_trend: Option<RoughnessTrend>,
    /// A verdict per target value.
    pub verdicts: Vec<Verdict>,
}

/// The free parameters of `params` under `mode` for `targets`.
fn free_parameters(params: &[Param], mode: Mode, targets: &[Target]) -> Vec<Free> {
    let mut sigmas: Vec<f64> = targets.iter().map(|t| t.sigma_um).collect();
    sigmas.sort_by(f64::total_cmp);
    sigmas.dedup();
    let mut out = Vec::new();
    for &p in params {
        let per = mode == Mode::PerRoughness && matches!(p, Param::Eta | Param::Beta);
        if per {
            out.extend(sigmas.iter().map(|&s| Free {
                param: p,
                sigma_um: Some(s),
            }));
        } else {
            out.push(Free {
                param: p,
                sigma_um: None,
            });
        }
    }
    out
}

/// α and k of every target at the parameter values `x` (x-space).
struct Evaluator<'a> {
    base: &'a Scenario,
    targets: &'a [Target],
    free: &'a [Free],
    settings: &'a CalibrationSettings,
}

impl Evaluator<'_> {
    fn scenario(&self, t: &Target, x: &[f64]) -> Scenario {
        let mut s = self.base.clone();
        s.surface.sigma_um = t.sigma_um;
        s.operation.speed_kmh = t.speed_kmh;
        s.operation.medium = MediumSpec::Preset(t.medium);
        for (f, &xv) in self.free.iter().zip(x) {
            if f.sigma_um.is_none_or(|sg| same(sg, t.sigma_um)) {
                f.param.set(&mut s, f.param.value_at(xv));
            }
        }
        s
    }

    /// (α, k) per target, or the first failure as one line.
    fn laws(&self, x: &[f64]) -> Result<Vec<(f64, f64)>, String> {
        self.targets
            .iter()
            .map(|t| {
                let s = self.scenario(t, x);
                let problem = Problem::new(&s).map_err(|e| format!("{}: {e}", t.label))?;
                let c = curve(&problem).map_err(|e| format!("{}: {e}", t.label))?;
                let fit = &c.characteristic.stiffness_fit;
                Ok((fit.alpha.value, fit.k.value))
            })
            .collect()
    }

    fn residuals_of(&self, laws: &[(f64, f64)]) -> Vec<f64> {
        let mut r = Vec::new();
        for (t, &(a, k)) in self.targets.iter().zip(laws) {
            r.push((a - t.alpha.0) / self.settings.alpha_scale);
            if let Some((kp, _)) = t.k {
                r.push((k.log10() - kp.log10()) / self.settings.log10_k_scale);
            }
        }
        r
    }

    fn residual_count(&self) -> usize {
        self.targets
            .iter()
            .map(|t| 1 + usize::from(t.k.is_some()))
            .sum()
    }

    fn residual_names(&self) -> Vec<String> {
        let mut n = Vec::new();
        for t in self.targets {
            n.push(format!("alpha, {}", t.label));
            if t.k.is_some() {
                n.push(format!("log10 k, {}", t.label));
            }
        }
        n
    }

    fn cost(&self, x: &[f64]) -> Result<f64, String> {
        let laws = self.laws(x)?;
        Ok(self.residuals_of(&laws).iter().map(|r| r * r).sum())
    }
}

fn x_of_u(free: &[Free], u: &[f64]) -> Vec<f64> {
    free.iter()
        .zip(u)
        .map(|(f, &u)| {
            let (lo, hi) = f.param.x_box();
            lo + (hi - lo) * u.clamp(0.0, 1.0)
        })
        .collect()
}

fn u_of_x(free: &[Free], x: &[f64]) -> Vec<f64> {
    free.iter()
        .zip(x)
        .map(|(f, &x)| {
            let (lo, hi) = f.param.x_box();
            (x - lo) / (hi - lo)
        })
        .collect()
}

/// The radical inverse of `i` in base `b` (the Halton sequence's coordinate).
fn radical_inverse(mut i: u64, b: u64) -> f64 {
    let (mut f, mut r) = (1.0, 0.0);
    while i > 0 {
        f /= b as f64;
        r += f * (i % b) as f64;
        i /= b;
    }
    r
}

/// The same value as given (targets are grouped by the σ and speed they were given with).
fn same(a: f64, b: f64) -> bool {
    a.to_bits() == b.to_bits()
}

/// The residual of every target where the chain fails: far above any cost a solved point has.
const BARRIER: f64 = 1e4;

const PRIMES: [u64; 16] = [2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47, 53];

/// Calibrates `params` of `base` against `targets`.
///
/// Start 0 is the base scenario's values (clamped into the box), so the calibrated cost is never
/// above the cost there; the others are the Halton points `seed + 1 …` in the box. Starts run in
/// parallel; the result is the same whatever the thread count (ties go to the lower index).
///
/// # Errors
/// [`SweepError::InvalidScenario`] for an empty target or parameter list, no start, or more
/// free parameters than the Halton set has bases. A start that fails is reported in
/// [`Calibration::starts`] with its one-line reason; when every start fails, or the optimum
/// cannot be re-evaluated, [`SweepError::Calibration`] with the reason.
pub fn calibrate(
    base: &Scenario,
    targets: &[Target],
    params: &[Param],
    mode: Mode,
    settings: &CalibrationSettings,
) -> Result<Calibration, SweepError> {
    let invalid = |key: &'static str, value: f64, reason: &str| SweepError::InvalidScenario {
        key,
        value,
        reason: reason.to_owned(),
    };
    if targets.is_empty() {
        return Err(invalid(
            "calibrate.targets",
            0.0,
            "no target to calibrate against",
        ));
    }
    if params.is_empty() {
        return Err(invalid("calibrate.params", 0.0, "no parameter to vary"));
    }
    if settings.starts == 0 {
        return Err(invalid("calibrate.starts", 0.0, "at least one start"));
    }
    let free = free_parameters(params, mode, targets);
    if free.len() > PRIMES.len() {
        return Err(invalid(
            "calibrate.params",
            free.len() as f64,
            "at most 16 free parameters",
        ));
    }
    let ev = Evaluator {
        base,
        targets,
        free: &free,
        settings,
    };
    let m = ev.residual_count();
    let x_base: Vec<f64> = free
        .iter()
        .map(|f| {
            let (lo, hi) = f.param.x_box();
            f.param.x_at(f.param.get(base)).clamp(lo, hi)
        })
        .collect();
    let mut initial: Vec<Vec<f64>> = vec![x_base.clone()];
    for i in 1..settings.starts {
        let h = settings.seed.wrapping_add(i as u64);
        initial.push(
            free.iter()
                .enumerate()
                .map(|(d, f)| {
                    let (lo, hi) = f.param.x_box();
                    lo + (hi - lo) * radical_inverse(h, PRIMES[d])
                })
                .collect(),
        );
    }
    let nls = NlsSettings {
        max_iterations: settings.max_iterations,
        step_tolerance: 1e-10,
        gradient_tolerance: 1e-10,
        cost_tolerance: 1e-12,
        ..NlsSettings::default()
    };
    // a point where the chain fails (e.g. ηβσ below McCool's limit, MODEL.md §2.2) is a
    // barrier, so the solver's trial steps back away from it; a start there fails instead
    let residual_u = |u: &[f64]| -> Result<Vec<f64>, String> {
        Ok(ev
            .laws(&x_of_u(&free, u))
            .map_or_else(|_| vec![BARRIER; m], |laws| ev.residuals_of(&laws)))
    };
    let runs: Vec<(StartReport, Option<Vec<f64>>)> = initial
        .par_iter()
        .enumerate()
        .map(|(index, x0)| {
            let shown = free
                .iter()
                .zip(x0)
                .map(|(f, &x)| f.param.value_at(x))
                .collect();
            let fitted = ev
                .laws(x0)
                .map_err(|e| format!("the start is not feasible: {e}"))
                .and_then(|_| {
                    fit_model(&residual_u, m, &u_of_x(&free, x0), settings.step, &nls)
                        .map_err(|e| e.to_string())
                });
            match fitted {
                Ok(fit) => (
                    StartReport {
                        index,
                        initial: shown,
                        cost: Some(fit.cost),
                        error: None,
                        iterations: fit.diagnostics.iterations,
                    },
                    Some(x_of_u(&free, &fit.params)),
                ),
                Err(e) => (
                    StartReport {
                        index,
                        initial: shown,
                        cost: None,
                        error: Some(e),
                        iterations: 0,
                    },
                    None,
                ),
            }
        })
        .collect();
    let best = runs
        .iter()
        .filter_map(|(s, x)| Some((s.cost.as_ref()?, x.as_ref()?)))
        .min_by(|a, b| a.0.total_cmp(b.0));
    let Some((&cost, x_best)) = best else {
        let reason = runs[0].0.error.clone().unwrap_or_default();
        return Err(SweepError::Calibration { reason });
    };
    let x_best = x_best.clone();
    let laws = ev
        .laws(&x_best)
        .map_err(|reason| SweepError::Calibration { reason })?;
    let base_laws = ev.laws(&x_base).ok();
    let cost_at_base = base_laws
        .as_ref()
        .map(|l| ev.residuals_of(l).iter().map(|r| r * r).sum());

    // the Jacobian in x, where the parameters mean something (decades, load factors)
    let residual_x = |x: &[f64]| -> Result<Vec<f64>, String> { Ok(ev.residuals_of(&ev.laws(x)?)) };
    let jac = x_jacobian(&residual_x, &x_best, settings.step)
        .map_err(|reason| SweepError::Calibration { reason })?;
    let ident =
        identifiability(&jac, cost, settings.rcond).map_err(|e| SweepError::Calibration {
            reason: e.to_string(),
        })?;

    let params_out: Vec<FreeValue> = free
        .iter()
        .enumerate()
        .map(|(j, f)| {
            let (lo, hi, _) = f.param.bounds();
            let (xlo, xhi) = f.param.x_box();
            let t = (x_best[j] - xlo) / (xhi - xlo);
            FreeValue {
                free: *f,
                key: f.param.key(),
                value: f.param.value_at(x_best[j]),
                base: f.param.get(base),
                bounds: (lo, hi),
                at_bound: !(1e-3..=1.0 - 1e-3).contains(&t),
                ci95_half_width_x: ident.ci95_half_width.as_ref().map(|h| h[j]),
            }
        })
        .collect();

    let profiles: Vec<Profile> = free
        .par_iter()
        .enumerate()
        .map(|(j, f)| {
            let (xlo, xhi) = f.param.x_box();
            let n = settings.profile_points.max(2);
            let xs: Vec<f64> = (0..n)
                .map(|i| xlo + (xhi - xlo) * i as f64 / (n - 1) as f64)
                .collect();
            let (mut values, mut costs, mut infeasible) = (Vec::new(), Vec::new(), Vec::new());
            for &xv in &xs {
                let mut x = x_best.clone();
                x[j] = xv;
                match ev.cost(&x) {
                    Ok(c) => {
                        values.push(f.param.value_at(xv));
                        costs.push(c);
                    }
                    Err(_) => infeasible.push(f.param.value_at(xv)),
                }
            }
            Profile {
                free: *f,
                values,
                costs,
                infeasible,
            }
        })
        .collect();

    let names = ev.residual_names();
    let conflicts = conflicts(&jac, &names);
    let trend = roughness_trend(&ev, &initial, &x_best, &laws);
    let targets_out: Vec<TargetResult> = targets
        .iter()
        .zip(&laws)
        .enumerate()
        .map(|(i, (t, &(a, k)))| TargetResult {
            target: t.clone(),
            alpha_calibrated: a,
            k_calibrated: k,
            alpha_base: base_laws.as_ref().map(|l| l[i].0),
            k_base: base_laws.as_ref().map(|l| l[i].1),
        })
        .collect();
    let verdicts = verdicts(&targets_out, &params_out, &conflicts, trend.as_ref());
    Ok(Calibration {
        mode,
        settings: *settings,
        params: params_out,
        cost,
        cost_at_base,
        starts: runs.into_iter().map(|(s, _)| s).collect(),
        targets: targets_out,
        identifiability: ident,
        direction_names: free.iter().map(Free::label).collect(),
        profiles,
        conflicts,
        roughness_trend: trend,
        verdicts,
    })
}

fn x_jacobian(
    f: &impl Fn(&[f64]) -> Result<Vec<f64>, String>,
    x: &[f64],
    step: f64,
) -> Result<Vec<Vec<f64>>, String> {
    let r0 = f(x)?;
    let mut cols = Vec::with_capacity(x.len());
    for j in 0..x.len() {
        // forward, or backward where the forward step leaves the region where the chain
        // solves (an optimum on the edge of the fit-quality gate, say)
        let h = step * x[j].abs().max(1.0);
        let mut col = None;
        for signed in [h, -h] {
            let mut q = x.to_vec();
            q[j] += signed;
            if let Ok(r) = f(&q) {
                col = Some(
                    r.iter()
                        .zip(&r0)
                        .map(|(a, b)| (a - b) / signed)
                        .collect::<Vec<_>>(),
                );
                break;
            }
        }
        cols.push(col.ok_or_else(|| {
            format!("the Jacobian at the optimum: the chain fails on both sides of parameter {j}")
        })?);
    }
    Ok((0..r0.len())
        .map(|i| cols.iter().map(|c| c[i]).collect())
        .collect())
}

/// Pairs of residuals whose gradients (rows of J) have a cosine below −0.5.
fn conflicts(jac: &[Vec<f64>], names: &[String]) -> Vec<Conflict> {
    let norm = |r: &[f64]| r.iter().map(|v| v * v).sum::<f64>().sqrt();
    let mut out = Vec::new();
    for a in 0..jac.len() {
        for b in a + 1..jac.len() {
            let (na, nb) = (norm(&jac[a]), norm(&jac[b]));
            if na == 0.0 || nb == 0.0 {
                continue;
            }
            let c = jac[a].iter().zip(&jac[b]).map(|(x, y)| x * y).sum::<f64>() / (na * nb);
            if c < -0.5 {
                out.push(Conflict {
                    a: names[a].clone(),
                    b: names[b].clone(),
                    cosine: c,
                });
            }
        }
    }
    out.sort_by(|x, y| x.cosine.total_cmp(&y.cosine));
    out
}

/// α against σ at the speed and medium with the most roughnesses, over every start point and the
/// optimum.
fn roughness_trend(
    ev: &Evaluator<'_>,
    initial: &[Vec<f64>],
    x_best: &[f64],
    best_laws: &[(f64, f64)],
) -> Option<RoughnessTrend> {
    let t0 = ev.targets.iter().max_by_key(|t| {
        ev.targets
            .iter()
            .filter(|u| same(u.speed_kmh, t.speed_kmh) && u.medium == t.medium)
            .count()
    })?;
    let mut idx: Vec<usize> = (0..ev.targets.len())
        .filter(|&i| {
            same(ev.targets[i].speed_kmh, t0.speed_kmh) && ev.targets[i].medium == t0.medium
        })
        .collect();
    if idx.len() < 2 {
        return None;
    }
    idx.sort_by(|&a, &b| ev.targets[a].sigma_um.total_cmp(&ev.targets[b].sigma_um));
    let alphas = |l: &[(f64, f64)]| -> Vec<f64> { idx.iter().map(|&i| l[i].0).collect() };
    let mut series: Vec<(Vec<f64>, &[f64])> = initial
        .par_iter()
        .filter_map(|x| ev.laws(x).ok().map(|l| (alphas(&l), x.as_slice())))
        .collect();
    series.push((alphas(best_laws), x_best));
    let rise = |a: &[f64]| a[a.len() - 1] - a[0];
    let (max_a, max_x) = series
        .iter()
        .max_by(|p, q| rise(&p.0).total_cmp(&rise(&q.0)))?;
    let max_rise = rise(max_a);
    let max_rise_at = ev
        .free
        .iter()
        .zip(*max_x)
        .map(|(f, &x)| f.param.value_at(x))
        .collect();
    let rising = series
        .iter()
        .filter(|(a, _)| a.windows(2).all(|w| w[1] > w[0]))
        .count();
    Some(RoughnessTrend {
        sigma_um: idx.iter().map(|&i| ev.targets[i].sigma_um).collect(),
        sampled: series.len(),
        max_rise,
        max_rise_at,
        max_rise_alpha: max_a.clone(),
        rising_everywhere: rising,
    })
}

fn verdicts(
    targets: &[TargetResult],
    params: &[FreeValue],
    conflicts: &[Conflict],
    trend: Option<&RoughnessTrend>,
) -> Vec<Verdict> {
    let bound_text = || {
        let bound: Vec<String> = params
            .iter()
            .filter(|p| p.at_bound)
            .map(|p| format!("{} at {:.3e}", p.free.label(), p.value))
            .collect();
        (!bound.is_empty()).then(|| format!("a bound binds ({})", bound.join(", ")))
    };
    let why = |name: &str, residual: f64, unit: &str| {
        if let Some(c) = conflicts.iter().find(|c| c.a == name || c.b == name) {
            let other = if c.a == name { &c.b } else { &c.a };
            format!(
                "it pulls against {other} (gradient cosine {:.2}); residual {residual:+.3e}{unit}",
                c.cosine
            )
        } else if let Some(b) = bound_text() {
            format!("{b}; residual {residual:+.3e}{unit}")
        } else {
            format!("the best of the starts leaves a residual of {residual:+.3e}{unit}")
        }
    };
    let mut out = Vec::new();
    for t in targets {
        let name = format!("alpha, {}", t.target.label);
        let r = t.alpha_calibrated - t.target.alpha.0;
        let reached = r.abs() <= t.target.alpha.1;
        out.push(Verdict {
            reason: if reached {
                String::new()
            } else {
                why(&name, r, "")
            },
            target: name,
            paper: t.target.alpha.0,
            calibrated: t.alpha_calibrated,
            residual: r,
            reached,
        });
        if let Some((kp, prec)) = t.target.k {
            let name = format!("log10 k, {}", t.target.label);
            let r = t.k_calibrated.log10() - kp.log10();
            let reached = r.abs() <= prec;
            out.push(Verdict {
                reason: if reached {
                    String::new()
                } else {
                    why(&name, r, " decades")
                },
                target: name,
                paper: kp,
                calibrated: t.k_calibrated,
                residual: r,
                reached,
            });
        }
    }
    if let Some(tr) = trend {
        let paper_rise: Option<f64> = {
            let at = |s: f64| {
                targets
                    .iter()
                    .find(|t| same(t.target.sigma_um, s))
                    .map(|t| t.target.alpha.0)
            };
            match (at(tr.sigma_um[0]), at(tr.sigma_um[tr.sigma_um.len() - 1])) {
                (Some(a), Some(b)) => Some(b - a),
                _ => None,
            }
        };
        if let Some(pr) = paper_rise.filter(|p| *p > 0.0) {
            let reached = tr.rising_everywhere > 0;
            let at: Vec<String> = tr.max_rise_at.iter().map(|v| format!("{v:.4e}")).collect();
            let alphas: Vec<String> = tr
                .max_rise_alpha
                .iter()
                .map(|a| format!("{a:.3}"))
                .collect();
            out.push(Verdict {
                target: format!(
                    "alpha rises with roughness ({} to {} um)",
                    tr.sigma_um[0],
                    tr.sigma_um[tr.sigma_um.len() - 1]
                ),
                paper: pr,
                calibrated: tr.max_rise,
                residual: tr.max_rise - pr,
                reached,
                reason: format!(
                    "alpha rises at every step of sigma at {} of the {} points sampled in the box; \
                     the largest alpha(sigma_max) - alpha(sigma_min), {:+.3}, is at ({}), where \
                     alpha = {}",
                    tr.rising_everywhere,
                    tr.sampled,
                    tr.max_rise,
                    at.join(", "),
                    alphas.join(", ")
                ),
            });
        }
    }
    out
}
