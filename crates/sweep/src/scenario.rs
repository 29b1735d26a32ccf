//! Scenarios: the inputs of MODEL.md §1 in the units users think in, with one conversion to SI.
//!
//! A scenario is a plain struct with public fields in sections, each field's unit in its name and
//! each default written once, in the section's `impl Default` (MODEL.md §1). The same struct is
//! read from a TOML scenario file (every key optional, unknown keys rejected) and filled from the
//! command-line flags, whose names are the keys' (`surface.sigma_um` ↔ `--sigma-um`).

use serde::{Deserialize, Serialize};
use wheelrail_contact::{AsperityField, ContactError, RoughSurface, equivalent_modulus};
use wheelrail_lubrication::{
    CharacteristicSettings, DampingModel, LubricatedContact, Medium, MediumPreset, SystemParams,
    Z0Rule,
};

use crate::error::SweepError;

/// km/h → m/s.
pub const KMH_TO_M_PER_S: f64 = 1.0 / 3.6;
/// µm → m.
pub const UM_TO_M: f64 = 1e-6;
/// kN → N.
pub const KN_TO_N: f64 = 1e3;
/// t → kg.
pub const TONNE_TO_KG: f64 = 1e3;

/// Every input of the model (MODEL.md §1).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Scenario {
    /// The rough surface.
    pub surface: SurfaceSpec,
    /// Elastic constants of wheel and rail.
    pub materials: MaterialsSpec,
    /// Contact geometry.
    pub geometry: GeometrySpec,
    /// Speed, liquid and load.
    pub operation: OperationSpec,
    /// Wheel(set), axle load and suspension.
    pub vehicle: VehicleSpec,
    /// The characteristic curve and its fits (MODEL.md §4).
    pub characteristic: CharacteristicSpec,
    /// The harmonic excitation.
    pub excitation: ExcitationSpec,
    /// The nonlinear dynamics (MODEL.md §5).
    pub dynamics: DynamicsSpec,
    /// A Cartesian grid of scenarios around this one (all lists optional).
    pub grid: GridSpec,
}

/// Lists of values to run the scenario over: every combination, in the order roughness, speed,
/// medium, excitation (the last varies fastest). An absent list keeps the scenario's value.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct GridSpec {
    /// Roughnesses σ (µm).
    pub sigma_um: Option<Vec<f64>>,
    /// Speeds (km/h).
    pub speed_kmh: Option<Vec<f64>>,
    /// Media.
    pub medium: Option<Vec<MediumSpec>>,
    /// Excitation ratios F_n.
    pub excitation_ratio: Option<Vec<f64>>,
}

impl GridSpec {
    /// True when no list is given.
    pub fn is_empty(&self) -> bool {
        self.sigma_um.is_none()
            && self.speed_kmh.is_none()
            && self.medium.is_none()
            && self.excitation_ratio.is_none()
    }
}

/// The Greenwood–Williamson surface.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SurfaceSpec {
    /// RMS roughness σ of the surface heights (µm).
    pub sigma_um: f64,
    /// Asperity (summit) density η (m⁻²). Not published: chosen.
    pub asperity_density_per_m2: f64,
    /// Asperity summit radius β (µm). Not published: chosen.
    pub asperity_radius_um: f64,
}

impl Default for SurfaceSpec {
    fn default() -> Self {
        SurfaceSpec {
            sigma_um: 0.4,
            asperity_density_per_m2: 1.0e10,
            asperity_radius_um: 20.0,
        }
    }
}

/// Elastic constants (Table 1).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct MaterialsSpec {
    /// Young's modulus of the wheel E1 (Pa).
    pub wheel_youngs_modulus_pa: f64,
    /// Poisson ratio of the wheel ν1.
    pub wheel_poisson_ratio: f64,
    /// Young's modulus of the rail E2 (Pa).
    pub rail_youngs_modulus_pa: f64,
    /// Poisson ratio of the rail ν2.
    pub rail_poisson_ratio: f64,
}

impl Default for MaterialsSpec {
    fn default() -> Self {
        MaterialsSpec {
            wheel_youngs_modulus_pa: 2.06e11,
            wheel_poisson_ratio: 0.3,
            rail_youngs_modulus_pa: 2.06e11,
            rail_poisson_ratio: 0.3,
        }
    }
}

/// Contact geometry.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct GeometrySpec {
    /// Wheel radius R, the reduced radius of the line contact (the rail is a plane) (m).
    pub wheel_radius_m: f64,
    /// Length L of the equivalent line contact (m). Not published: chosen.
    pub contact_length_m: f64,
    /// Nominal area A_n of the asperity field (m²).
    pub nominal_area_m2: f64,
}

impl Default for GeometrySpec {
    fn default() -> Self {
        GeometrySpec {
            wheel_radius_m: 0.43,
            contact_length_m: 0.015,
            nominal_area_m2: 0.01,
        }
    }
}

/// A liquid: a preset name or custom properties.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(untagged, try_from = "RawMedium")]
pub enum MediumSpec {
    /// `medium = "water" | "leaf-juice" | "oil"`.
    Preset(MediumPreset),
    /// `medium = { name = "...", inlet_viscosity_pa_s = ..., density_kg_m3 = ...,
    /// pressure_viscosity_per_pa = ... }`.
    Custom(CustomMedium),
}

/// Custom liquid properties.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CustomMedium {
    /// A label for outputs.
    pub name: String,
    /// Inlet viscosity μ0 (Pa·s).
    pub inlet_viscosity_pa_s: f64,
    /// Density ρ (kg/m³).
    pub density_kg_m3: f64,
    /// Pressure–viscosity coefficient κ (1/Pa).
    pub pressure_viscosity_per_pa: f64,
}

/// What a file may hold for `medium`, before the preset name is checked.
#[derive(Deserialize)]
#[serde(untagged)]
enum RawMedium {
    Name(String),
    Custom(CustomMedium),
}

impl TryFrom<RawMedium> for MediumSpec {
    type Error = String;

    fn try_from(raw: RawMedium) -> Result<Self, String> {
        match raw {
            RawMedium::Name(n) => n.parse().map(MediumSpec::Preset),
            RawMedium::Custom(c) => Ok(MediumSpec::Custom(c)),
        }
    }
}

impl MediumSpec {
    /// A short label (the preset or custom name).
    pub fn label(&self) -> &str {
        match self {
            MediumSpec::Preset(p) => p.name(),
            MediumSpec::Custom(c) => &c.name,
        }
    }
}

/// Operating point.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct OperationSpec {
    /// Running speed u, the mean surface velocity in pure rolling (km/h).
    pub speed_kmh: f64,
    /// The liquid at the interface.
    pub medium: MediumSpec,
    /// Total normal load for a single load-sharing solve (kN); `None` means the static load
    /// W_s = m g + P0 g.
    pub load_kn: Option<f64>,
}

impl Default for OperationSpec {
    fn default() -> Self {
        OperationSpec {
            speed_kmh: 200.0,
            medium: MediumSpec::Preset(MediumPreset::Water),
            load_kn: None,
        }
    }
}

/// The vibrating system (Table 1 and chosen values).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct VehicleSpec {
    /// Wheel(set) mass m (kg).
    pub wheel_mass_kg: f64,
    /// Axle load P0 as a mass (t).
    pub axle_load_t: f64,
    /// Gravity g (m/s²).
    pub gravity_m_per_s2: f64,
    /// Suspension stiffness k1 (N/m). Not published: chosen.
    pub suspension_stiffness_n_per_m: f64,
    /// Suspension damping c1 (N·s/m). Not published: chosen.
    pub suspension_damping_n_s_per_m: f64,
    /// Loss factor η_c of the solid contact (Eq. 15). Not published: chosen.
    pub contact_loss_factor: f64,
}

impl Default for VehicleSpec {
    fn default() -> Self {
        VehicleSpec {
            wheel_mass_kg: 413.0,
            axle_load_t: 14.0,
            gravity_m_per_s2: 9.81,
            suspension_stiffness_n_per_m: 1.0e6,
            suspension_damping_n_s_per_m: 1.0e4,
            contact_loss_factor: 0.05,
        }
    }
}

/// The damping model's name (MODEL.md §4.2).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum DampingName {
    /// Eqs. 14–17 as printed.
    Paper,
    /// C_t = C_a only.
    SolidOnly,
    /// C_t = c z_a^n + b with the section's c, n, b.
    Given,
}

impl DampingName {
    /// The name as written in files and on the command line.
    pub const fn name(self) -> &'static str {
        match self {
            DampingName::Paper => "paper",
            DampingName::SolidOnly => "solid-only",
            DampingName::Given => "given",
        }
    }
}

impl std::str::FromStr for DampingName {
    type Err = String;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "paper" => Ok(DampingName::Paper),
            "solid-only" => Ok(DampingName::SolidOnly),
            "given" => Ok(DampingName::Given),
            _ => Err(format!(
                "unknown damping model '{s}' (expected paper, solid-only or given)"
            )),
        }
    }
}

/// The characteristic curve (MODEL.md §4.1–§4.3). Defaults come from the lubrication crate's
/// `CharacteristicSettings::default()`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct CharacteristicSpec {
    /// How z0 is fixed: `{ rule = "film-at-wheel-weight" }`, `{ rule = "film-at-load",
    /// load_n = … }` or `{ rule = "given", z0_m = … }`.
    pub z0: Z0Rule,
    /// Lower end of the load window, as a multiple of W_s.
    pub window_low_factor: f64,
    /// Upper end of the load window, as a multiple of W_s.
    pub window_high_factor: f64,
    /// Number of loads (geometric, both ends included).
    pub curve_points: usize,
    /// The damping model.
    pub damping: DampingName,
    /// c of a `given` damping law C_t = c z_a^n + b (z_a in m, C_t in N·s/m).
    pub c: Option<f64>,
    /// n of a `given` damping law.
    pub n: Option<f64>,
    /// b of a `given` damping law (N·s/m).
    pub b: Option<f64>,
    /// Lower bound of the damping index n searched by the fit of C_t = c z^n + b.
    pub damping_n_min: f64,
    /// Upper bound of the damping index n searched by the fit.
    pub damping_n_max: f64,
    /// In `wheelrail run`: when the `paper` damping leaves the contact overdamped (or has no law),
    /// run the dynamics with `solid-only` damping instead, and say so in the results.
    pub solid_only_if_overdamped: bool,
}

impl Default for CharacteristicSpec {
    fn default() -> Self {
        let d = CharacteristicSettings::default();
        CharacteristicSpec {
            z0: d.z0_rule,
            window_low_factor: d.window_low_factor,
            window_high_factor: d.window_high_factor,
            curve_points: d.points,
            damping: match d.damping {
                DampingModel::Paper => DampingName::Paper,
                DampingModel::SolidOnly => DampingName::SolidOnly,
                DampingModel::Given { .. } => DampingName::Given,
            },
            c: None,
            n: None,
            b: None,
            damping_n_min: d.damping_fit.n_min,
            damping_n_max: d.damping_fit.n_max,
            solid_only_if_overdamped: true,
        }
    }
}

/// The harmonic excitation F_e cos(ω t).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ExcitationSpec {
    /// F_n = F_e/(m g), the excitation amplitude as a multiple of the wheel's weight.
    pub excitation_ratio: f64,
}

impl Default for ExcitationSpec {
    fn default() -> Self {
        ExcitationSpec {
            excitation_ratio: 1.0,
        }
    }
}

/// The equation of motion (MODEL.md §5.2).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ModelName {
    /// The paper's Eq. 22 (third-order Taylor expansion of the stiffness).
    Taylor,
    /// The un-truncated power law with contact loss.
    Full,
}

/// The time integrator of the sweeps.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum IntegratorName {
    /// Fixed-step RK4 (the paper's method).
    Rk4,
    /// Adaptive embedded Runge–Kutta (DOP853).
    Adaptive,
}

/// How β_n is set in the chain.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum BetaNRule {
    /// β_n = α k δ^{α−1}/k(δ) from the static equilibrium.
    Computed,
    /// β_n = 1, the paper's simplification (k1 ≪ k).
    Unity,
}

macro_rules! names_from_str {
    ($t:ty, $what:literal, $($name:literal => $v:expr),+) => {
        impl std::str::FromStr for $t {
            type Err = String;
            fn from_str(s: &str) -> Result<Self, Self::Err> {
                match s {
                    $($name => Ok($v),)+
                    _ => Err(format!(concat!("unknown ", $what, " '{}' (expected {})"), s,
                        [$($name),+].join(", "))),
                }
            }
        }
    };
}
names_from_str!(ModelName, "model", "taylor" => ModelName::Taylor, "full" => ModelName::Full);
names_from_str!(IntegratorName, "integrator", "rk4" => IntegratorName::Rk4,
    "adaptive" => IntegratorName::Adaptive);
names_from_str!(BetaNRule, "beta_n rule", "computed" => BetaNRule::Computed,
    "unity" => BetaNRule::Unity);

/// Frequency sweeps and backbones (MODEL.md §5.3–§5.4). Sweep defaults come from the dynamics
/// crate's `SweepSettings::default()`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct DynamicsSpec {
    /// The equation of motion.
    pub model: ModelName,
    /// The time integrator.
    pub integrator: IntegratorName,
    /// Lowest dimensionless forcing frequency Ω = ω/ω_s of the sweeps.
    pub omega_min: f64,
    /// Highest Ω of the sweeps.
    pub omega_max: f64,
    /// Number of sweep points, Ω equally spaced, both ends included.
    pub points: u32,
    /// Refine the jump frequencies by bisection in Ω.
    pub refine_jumps: bool,
    /// β_n in the chain.
    pub beta_n_rule: BetaNRule,
    /// Largest initial displacement Z0 of the backbone (dimensionless, Z = z/δ).
    pub z0_max: f64,
    /// Number of backbone points, Z0 from 0 to `z0_max` inclusive.
    pub backbone_points: u32,
    /// Harmonics H of the harmonic-balance method (plus the mean term).
    pub harmonics: u32,
    /// Upper end (dimensionless F) of the fold curves of the cusp computation.
    pub cusp_force_max: f64,
}

impl Default for DynamicsSpec {
    fn default() -> Self {
        let d = wheelrail_dynamics::SweepSettings::default();
        DynamicsSpec {
            model: ModelName::Taylor,
            integrator: match d.steady.integrator {
                wheelrail_dynamics::Integrator::Rk4 => IntegratorName::Rk4,
                wheelrail_dynamics::Integrator::Adaptive => IntegratorName::Adaptive,
            },
            omega_min: d.omega_min,
            omega_max: d.omega_max,
            points: d.points,
            refine_jumps: d.refine_jumps,
            beta_n_rule: BetaNRule::Computed,
            z0_max: 0.5,
            backbone_points: 51,
            harmonics: wheelrail_dynamics::HbSettings::default().harmonics,
            cusp_force_max: 0.05,
        }
    }
}

impl DynamicsSpec {
    /// The sweep settings.
    ///
    /// # Errors
    /// [`SweepError::InvalidScenario`] naming the `dynamics.*` key.
    pub fn sweep_settings(&self) -> Result<wheelrail_dynamics::SweepSettings, SweepError> {
        let mut s = wheelrail_dynamics::SweepSettings {
            omega_min: self.omega_min,
            omega_max: self.omega_max,
            points: self.points,
            refine_jumps: self.refine_jumps,
            ..Default::default()
        };
        s.steady.integrator = match self.integrator {
            IntegratorName::Rk4 => wheelrail_dynamics::Integrator::Rk4,
            IntegratorName::Adaptive => wheelrail_dynamics::Integrator::Adaptive,
        };
        s.validate()
            .map_err(|e| dynamics_key_error(e, "dynamics"))?;
        Ok(s)
    }

    /// The harmonic-balance settings (the frequency window of the sweeps, `harmonics`).
    ///
    /// # Errors
    /// [`SweepError::InvalidScenario`] naming the `dynamics.*` key.
    pub fn hb_settings(&self) -> Result<wheelrail_dynamics::HbSettings, SweepError> {
        let s = wheelrail_dynamics::HbSettings {
            harmonics: self.harmonics,
            omega_min: self.omega_min,
            omega_max: self.omega_max,
            ..Default::default()
        };
        s.validate()
            .map_err(|e| dynamics_key_error(e, "dynamics"))?;
        Ok(s)
    }

    /// The model kind.
    pub fn model_kind(&self) -> wheelrail_dynamics::ModelKind {
        match self.model {
            ModelName::Taylor => wheelrail_dynamics::ModelKind::Taylor,
            ModelName::Full => wheelrail_dynamics::ModelKind::Full,
        }
    }
}

/// A dynamics input error re-keyed into the scenario's `section.field` (so the command line can
/// name the flag); other errors pass through.
pub(crate) fn dynamics_key_error(
    e: wheelrail_dynamics::DynamicsError,
    section: &str,
) -> SweepError {
    use wheelrail_dynamics::DynamicsError as D;
    let key = |field: &str| -> &'static str {
        // the few keys a dynamics error can name, as static strings
        match (section, field) {
            ("dynamics", "omega_min") => "dynamics.omega_min",
            ("dynamics", "omega_max") => "dynamics.omega_max",
            ("dynamics", "points") => "dynamics.points",
            ("dynamics", "z0_max") => "dynamics.z0_max",
            ("dynamics", "backbone_points") => "dynamics.backbone_points",
            ("dynamics", "harmonics") => "dynamics.harmonics",
            ("dynamics", "force_max") => "dynamics.cusp_force_max",
            _ => "dynamics",
        }
    };
    match e {
        D::InvalidInput {
            field,
            value,
            reason,
        } => invalid(key(field), value, reason),
        D::InvalidCount {
            field,
            value,
            reason,
        } => invalid(key(field), value as f64, reason),
        other => SweepError::Dynamics(other),
    }
}

/// `value` must be finite and > 0.
pub(crate) fn positive(key: &'static str, value: f64) -> Result<f64, SweepError> {
    if !value.is_finite() {
        Err(invalid(key, value, "must be finite"))
    } else if value <= 0.0 {
        Err(invalid(key, value, "must be positive"))
    } else {
        Ok(value)
    }
}

/// `value` must be finite and ≥ 0.
pub(crate) fn non_negative(key: &'static str, value: f64) -> Result<f64, SweepError> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(invalid(key, value, "must be finite and non-negative"))
    }
}

pub(crate) fn invalid(key: &'static str, value: f64, reason: impl Into<String>) -> SweepError {
    SweepError::InvalidScenario {
        key,
        value,
        reason: reason.into(),
    }
}

fn poisson(key: &'static str, value: f64) -> Result<f64, SweepError> {
    if value.is_finite() && (0.0..0.5).contains(&value) {
        Ok(value)
    } else {
        Err(invalid(key, value, "a Poisson ratio must lie in [0, 0.5)"))
    }
}

impl Scenario {
    /// Checks every value of the sections of this module (the ranges of MODEL.md §1).
    ///
    /// # Errors
    /// [`SweepError::InvalidScenario`] naming the first offending key.
    pub fn validate(&self) -> Result<(), SweepError> {
        let s = &self.surface;
        positive("surface.sigma_um", s.sigma_um)?;
        positive("surface.asperity_density_per_m2", s.asperity_density_per_m2)?;
        positive("surface.asperity_radius_um", s.asperity_radius_um)?;
        let m = &self.materials;
        positive(
            "materials.wheel_youngs_modulus_pa",
            m.wheel_youngs_modulus_pa,
        )?;
        poisson("materials.wheel_poisson_ratio", m.wheel_poisson_ratio)?;
        positive("materials.rail_youngs_modulus_pa", m.rail_youngs_modulus_pa)?;
        poisson("materials.rail_poisson_ratio", m.rail_poisson_ratio)?;
        let g = &self.geometry;
        positive("geometry.wheel_radius_m", g.wheel_radius_m)?;
        positive("geometry.contact_length_m", g.contact_length_m)?;
        positive("geometry.nominal_area_m2", g.nominal_area_m2)?;
        let o = &self.operation;
        positive("operation.speed_kmh", o.speed_kmh)?;
        if let Some(load) = o.load_kn {
            positive("operation.load_kn", load)?;
        }
        if let MediumSpec::Custom(c) = &o.medium {
            positive(
                "operation.medium.inlet_viscosity_pa_s",
                c.inlet_viscosity_pa_s,
            )?;
            positive("operation.medium.density_kg_m3", c.density_kg_m3)?;
            non_negative(
                "operation.medium.pressure_viscosity_per_pa",
                c.pressure_viscosity_per_pa,
            )?;
        }
        let v = &self.vehicle;
        positive("vehicle.wheel_mass_kg", v.wheel_mass_kg)?;
        positive("vehicle.axle_load_t", v.axle_load_t)?;
        positive("vehicle.gravity_m_per_s2", v.gravity_m_per_s2)?;
        non_negative(
            "vehicle.suspension_stiffness_n_per_m",
            v.suspension_stiffness_n_per_m,
        )?;
        non_negative(
            "vehicle.suspension_damping_n_s_per_m",
            v.suspension_damping_n_s_per_m,
        )?;
        non_negative("vehicle.contact_loss_factor", v.contact_loss_factor)?;
        non_negative(
            "excitation.excitation_ratio",
            self.excitation.excitation_ratio,
        )?;
        self.characteristic_settings()?;
        self.dynamics.sweep_settings()?;
        positive("dynamics.z0_max", self.dynamics.z0_max)?;
        self.dynamics.hb_settings()?;
        positive("dynamics.cusp_force_max", self.dynamics.cusp_force_max)?;
        if self.dynamics.backbone_points < 2 {
            return Err(invalid(
                "dynamics.backbone_points",
                f64::from(self.dynamics.backbone_points),
                "at least 2 points are needed",
            ));
        }
        self.surface_si().map(|_| ())
    }

    /// The vibrating system in SI.
    pub fn system(&self) -> SystemParams {
        let v = &self.vehicle;
        SystemParams {
            mass_kg: v.wheel_mass_kg,
            gravity_m_per_s2: v.gravity_m_per_s2,
            static_load_n: self.static_load_n(),
            suspension_stiffness_n_per_m: v.suspension_stiffness_n_per_m,
            suspension_damping_n_s_per_m: v.suspension_damping_n_s_per_m,
            loss_factor: v.contact_loss_factor,
        }
    }

    /// The characteristic-curve settings of this scenario.
    ///
    /// # Errors
    /// [`SweepError::InvalidScenario`] for a bad window, point count, z0 rule or damping law.
    pub fn characteristic_settings(&self) -> Result<CharacteristicSettings, SweepError> {
        let c = &self.characteristic;
        positive("characteristic.window_low_factor", c.window_low_factor)?;
        positive("characteristic.window_high_factor", c.window_high_factor)?;
        if c.window_low_factor >= c.window_high_factor {
            return Err(invalid(
                "characteristic.window_low_factor",
                c.window_low_factor,
                format!(
                    "the load window [{}, {}] W_s is empty or inverted",
                    c.window_low_factor, c.window_high_factor
                ),
            ));
        }
        if c.curve_points < 4 {
            return Err(invalid(
                "characteristic.curve_points",
                c.curve_points as f64,
                "at least 4 points are needed to fit c z^n + b with an error estimate",
            ));
        }
        match c.z0 {
            Z0Rule::FilmAtWheelWeight => {}
            Z0Rule::FilmAtLoad { load_n } => {
                positive("characteristic.z0.load_n", load_n)?;
            }
            Z0Rule::Given { z0_m } => {
                positive("characteristic.z0.z0_m", z0_m)?;
            }
        }
        let damping = match c.damping {
            DampingName::Paper => DampingModel::Paper,
            DampingName::SolidOnly => DampingModel::SolidOnly,
            DampingName::Given => {
                let need = |key: &'static str, v: Option<f64>| match v {
                    Some(x) if x.is_finite() => Ok(x),
                    Some(x) => Err(invalid(key, x, "must be finite")),
                    None => Err(SweepError::MissingScenarioValue {
                        key,
                        reason: "the given damping model (C_t = c z^n + b) needs c, n and b",
                    }),
                };
                DampingModel::Given {
                    c: need("characteristic.c", c.c)?,
                    n: need("characteristic.n", c.n)?,
                    b: need("characteristic.b", c.b)?,
                }
            }
        };
        for (key, v) in [
            ("characteristic.c", c.c),
            ("characteristic.n", c.n),
            ("characteristic.b", c.b),
        ] {
            if let Some(x) = v {
                if c.damping != DampingName::Given {
                    return Err(invalid(
                        key,
                        x,
                        "is only used by the given damping model (damping = given)",
                    ));
                }
            }
        }
        if !(c.damping_n_min.is_finite()
            && c.damping_n_max.is_finite()
            && c.damping_n_min < c.damping_n_max)
        {
            return Err(invalid(
                "characteristic.damping_n_min",
                c.damping_n_min,
                format!(
                    "the damping-index range [{}, {}] must be finite and non-empty",
                    c.damping_n_min, c.damping_n_max
                ),
            ));
        }
        let defaults = CharacteristicSettings::default();
        Ok(CharacteristicSettings {
            z0_rule: c.z0,
            window_low_factor: c.window_low_factor,
            window_high_factor: c.window_high_factor,
            points: c.curve_points,
            damping,
            damping_fit: wheelrail_fitting::OffsetPowerLawSettings {
                n_min: c.damping_n_min,
                n_max: c.damping_n_max,
                ..defaults.damping_fit
            },
            ..defaults
        })
    }

    /// The rough surface in SI.
    fn surface_si(&self) -> Result<RoughSurface, SweepError> {
        let s = &self.surface;
        RoughSurface::new(
            s.sigma_um * UM_TO_M,
            s.asperity_density_per_m2,
            s.asperity_radius_um * UM_TO_M,
        )
        .map_err(|e| match e {
            ContactError::ImaginarySummitStd { product, minimum } => invalid(
                "surface.sigma_um",
                s.sigma_um,
                format!(
                    "asperity density x asperity radius x roughness = {product:.6} must exceed \
                     {minimum:.6}, otherwise the summit-height standard deviation is imaginary \
                     (MODEL.md 2.2)"
                ),
            ),
            other => SweepError::Lubrication(other.into()),
        })
    }

    /// The liquid.
    pub fn medium(&self) -> Result<Medium, SweepError> {
        match &self.operation.medium {
            MediumSpec::Preset(p) => Ok(p.medium()),
            MediumSpec::Custom(c) => Ok(Medium::custom(
                c.name.clone(),
                c.inlet_viscosity_pa_s,
                c.density_kg_m3,
                c.pressure_viscosity_per_pa,
            )?),
        }
    }

    /// The equivalent modulus E' (Pa).
    pub fn equivalent_modulus_pa(&self) -> Result<f64, SweepError> {
        let m = &self.materials;
        equivalent_modulus(
            m.wheel_youngs_modulus_pa,
            m.wheel_poisson_ratio,
            m.rail_youngs_modulus_pa,
            m.rail_poisson_ratio,
        )
        .map_err(|e| SweepError::Lubrication(e.into()))
    }

    /// The rough lubricated line contact of this scenario, validated, in SI.
    ///
    /// # Errors
    /// [`SweepError::InvalidScenario`] naming the first offending key.
    pub fn contact(&self) -> Result<LubricatedContact, SweepError> {
        self.validate()?;
        let field = AsperityField::new(
            self.surface_si()?,
            self.equivalent_modulus_pa()?,
            self.geometry.nominal_area_m2,
        )
        .map_err(|e| SweepError::Lubrication(e.into()))?;
        Ok(LubricatedContact::new(
            field,
            self.geometry.wheel_radius_m,
            self.geometry.contact_length_m,
            self.medium()?,
            self.operation.speed_kmh * KMH_TO_M_PER_S,
        )?)
    }

    /// The static load W_s = m g + P0 g (N).
    pub fn static_load_n(&self) -> f64 {
        let v = &self.vehicle;
        (v.wheel_mass_kg + v.axle_load_t * TONNE_TO_KG) * v.gravity_m_per_s2
    }

    /// The wheel's own weight m g (N), the reference load of z0 (MODEL.md §4.1).
    pub fn wheel_weight_n(&self) -> f64 {
        self.vehicle.wheel_mass_kg * self.vehicle.gravity_m_per_s2
    }

    /// The load of a single solve: `operation.load_kn` or the static load (N).
    pub fn load_n(&self) -> f64 {
        self.operation
            .load_kn
            .map_or_else(|| self.static_load_n(), |kn| kn * KN_TO_N)
    }
}

/// A scenario file that could not be used: the file, and what is wrong with it.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum ScenarioFileError {
    /// The file could not be read.
    #[error("{path}: {source}")]
    Read {
        /// The file.
        path: String,
        /// The I/O error.
        source: std::io::Error,
    },
    /// The file is not valid TOML for a scenario (syntax, an unknown key, a wrong type).
    #[error("{path}: {message}")]
    Parse {
        /// The file.
        path: String,
        /// The parser's message, on one line (it names the key and the line).
        message: String,
    },
    /// A value is out of range.
    #[error("{path}: {source}")]
    Invalid {
        /// The file.
        path: String,
        /// The key and the reason.
        source: SweepError,
    },
}

impl Scenario {
    /// Parses and validates a TOML scenario; `origin` names the source in errors.
    ///
    /// # Errors
    /// [`ScenarioFileError::Parse`] for malformed TOML, unknown keys or wrong types;
    /// [`ScenarioFileError::Invalid`] for values out of range.
    pub fn from_toml_str(text: &str, origin: &str) -> Result<Self, ScenarioFileError> {
        let scenario: Scenario = toml::from_str(text).map_err(|e| ScenarioFileError::Parse {
            path: origin.to_owned(),
            message: one_line_toml_error(&e, text),
        })?;
        scenario
            .validate()
            .map_err(|source| ScenarioFileError::Invalid {
                path: origin.to_owned(),
                source,
            })?;
        Ok(scenario)
    }

    /// Reads, parses and validates a TOML scenario file.
    ///
    /// # Errors
    /// As [`Scenario::from_toml_str`], and [`ScenarioFileError::Read`] when the file cannot be read.
    pub fn load(path: &std::path::Path) -> Result<Self, ScenarioFileError> {
        let origin = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|source| ScenarioFileError::Read {
            path: origin.clone(),
            source,
        })?;
        Self::from_toml_str(&text, &origin)
    }

    /// The scenarios of the grid, in a fixed order (roughness, speed, medium, excitation; the last
    /// varies fastest), each without a grid. Without a grid, the scenario itself.
    ///
    /// # Errors
    /// [`SweepError::InvalidScenario`] for an empty list (key `grid.*`).
    pub fn expand(&self) -> Result<Vec<Scenario>, SweepError> {
        let g = &self.grid;
        let list = |key: &'static str, v: &Option<Vec<f64>>, own: f64| match v {
            Some(v) if v.is_empty() => Err(invalid(key, f64::NAN, "an empty list runs nothing")),
            Some(v) => Ok(v.clone()),
            None => Ok(vec![own]),
        };
        let sigmas = list("grid.sigma_um", &g.sigma_um, self.surface.sigma_um)?;
        let speeds = list("grid.speed_kmh", &g.speed_kmh, self.operation.speed_kmh)?;
        let ratios = list(
            "grid.excitation_ratio",
            &g.excitation_ratio,
            self.excitation.excitation_ratio,
        )?;
        let media = match &g.medium {
            Some(m) if m.is_empty() => {
                return Err(invalid(
                    "grid.medium",
                    f64::NAN,
                    "an empty list runs nothing",
                ));
            }
            Some(m) => m.clone(),
            None => vec![self.operation.medium.clone()],
        };
        let mut out = Vec::with_capacity(sigmas.len() * speeds.len() * media.len() * ratios.len());
        for &sigma in &sigmas {
            for &speed in &speeds {
                for medium in &media {
                    for &ratio in &ratios {
                        let mut s = self.clone();
                        s.grid = GridSpec::default();
                        s.surface.sigma_um = sigma;
                        s.operation.speed_kmh = speed;
                        s.operation.medium = medium.clone();
                        s.excitation.excitation_ratio = ratio;
                        out.push(s);
                    }
                }
            }
        }
        Ok(out)
    }

    /// A stable 64-bit FNV-1a hash of the scenario's canonical TOML, as 16 hex digits: the same
    /// inputs give the same hash on every machine and in every version that keeps the format.
    pub fn hash(&self) -> String {
        let mut h: u64 = 0xcbf2_9ce4_8422_2325;
        for b in self.to_toml_string().bytes() {
            h ^= u64::from(b);
            h = h.wrapping_mul(0x0000_0100_0000_01b3);
        }
        format!("{h:016x}")
    }

    /// A short human label: σ, speed, medium and F_n.
    pub fn label(&self) -> String {
        format!(
            "sigma {} um, {} km/h, {}, F_n {}",
            self.surface.sigma_um,
            self.operation.speed_kmh,
            self.operation.medium.label(),
            self.excitation.excitation_ratio
        )
    }

    /// The scenario as TOML (every key, defaults included).
    pub fn to_toml_string(&self) -> String {
        toml::to_string(self).unwrap_or_else(|e| format!("# cannot serialise the scenario: {e}\n"))
    }
}

/// toml's messages span several lines (a source excerpt with a caret); keep the location and the
/// reason on one line.
fn one_line_toml_error(e: &toml::de::Error, text: &str) -> String {
    let reason = e.message().split_whitespace().collect::<Vec<_>>().join(" ");
    match e.span() {
        Some(span) => {
            let line = text[..span.start.min(text.len())].matches('\n').count() + 1;
            format!("line {line}: {reason}")
        }
        None => reason,
    }
}
