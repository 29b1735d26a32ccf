//! The parameters a calibration may vary, the targets, the modes and the settings.

use serde::Serialize;
use wheelrail_lubrication::{MediumPreset, Z0Rule};
use wheelrail_sweep::Scenario;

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

    pub(crate) fn x_at(self, v: f64) -> f64 {
        if self.bounds().2 { v.log10() } else { v }
    }

    pub(crate) fn value_at(self, x: f64) -> f64 {
        if self.bounds().2 { 10f64.powf(x) } else { x }
    }

    pub(crate) fn x_box(self) -> (f64, f64) {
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

/// One calibration target: a contact and what is published for it (any of α, k, n and the
/// cusp's F_n).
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
    /// The published α and half a unit of its last printed digit, if α is a target.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub alpha: Option<(f64, f64)>,
    /// The published k (N/m^α) and half a unit of its last printed digit in log10 k, if a k is
    /// a target.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub k: Option<(f64, f64)>,
    /// The published damping index n of `C_t = c z^n + b` (Eq. 18) and half a unit of its last
    /// printed digit, if n is a target: fitted to the damping curve of the base scenario's
    /// damping model (`characteristic.damping`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub damping_index: Option<(f64, f64)>,
    /// The published excitation ratio F_n of the cusp of bistability (the smallest forcing with
    /// two coexisting responses, by harmonic balance) and its precision, if it is a target.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cusp_excitation_ratio: Option<(f64, f64)>,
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
    /// Starts: the base scenario's values first, then Sobol points in the box.
    pub starts: usize,
    /// Offset into the Sobol sequence (different seeds give different start sets).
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
    pub(crate) fn label(&self) -> String {
        match self.sigma_um {
            Some(s) => format!("{} (sigma {s} um)", self.param.name()),
            None => self.param.name().to_owned(),
        }
    }
}
