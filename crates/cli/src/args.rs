//! The scenario flags shared by the subcommands, and the help text's defaults.
//!
//! Each flag is named after a scenario key (`--sigma-um` ↔ `surface.sigma_um`); its default is
//! read from `Scenario::default()` when the help is built, so defaults are written once, in the
//! library.

use clap::Args;
use wheelrail_lubrication::MediumPreset;
use wheelrail_sweep::{DampingName, IntegratorName, MediumSpec, ModelName, Scenario};

/// Flags that override the MODEL.md §1 scenario.
#[derive(Args, Debug, Clone, Default)]
pub struct ScenarioArgs {
    /// RMS roughness σ of the surface heights, µm.
    #[arg(long, value_name = "UM", allow_negative_numbers = true)]
    pub sigma_um: Option<f64>,
    /// Running speed u (mean surface velocity in pure rolling), km/h.
    #[arg(long, value_name = "KMH", allow_negative_numbers = true)]
    pub speed_kmh: Option<f64>,
    /// Liquid at the interface: water, leaf-juice or oil (MODEL.md §1 properties).
    #[arg(long, value_name = "MEDIUM", value_parser = parse_medium)]
    pub medium: Option<MediumPreset>,
    /// Total normal load of a single solve, kN. [default: the static load W_s = m g + P0 g]
    #[arg(long, value_name = "KN", allow_negative_numbers = true)]
    pub load_kn: Option<f64>,
    /// Asperity (summit) density η, per m² (not published: chosen).
    #[arg(long, value_name = "PER_M2", allow_negative_numbers = true)]
    pub asperity_density_per_m2: Option<f64>,
    /// Asperity summit radius β, µm (not published: chosen).
    #[arg(long, value_name = "UM", allow_negative_numbers = true)]
    pub asperity_radius_um: Option<f64>,
    /// Length L of the equivalent line contact, m (not published: chosen).
    #[arg(long, value_name = "M", allow_negative_numbers = true)]
    pub contact_length_m: Option<f64>,
    /// Wheel radius R (reduced radius; the rail is a plane), m.
    #[arg(long, value_name = "M", allow_negative_numbers = true)]
    pub wheel_radius_m: Option<f64>,
    /// Nominal area A_n of the asperity field, m².
    #[arg(long, value_name = "M2", allow_negative_numbers = true)]
    pub nominal_area_m2: Option<f64>,
    /// Wheel(set) mass m, kg.
    #[arg(long, value_name = "KG", allow_negative_numbers = true)]
    pub wheel_mass_kg: Option<f64>,
    /// Axle load P0 as a mass, t.
    #[arg(long, value_name = "T", allow_negative_numbers = true)]
    pub axle_load_t: Option<f64>,
    /// Suspension stiffness k1, N/m (not published: chosen).
    #[arg(long, value_name = "N_PER_M", allow_negative_numbers = true)]
    pub suspension_stiffness_n_per_m: Option<f64>,
    /// Suspension damping c1, N·s/m (not published: chosen).
    #[arg(long, value_name = "N_S_PER_M", allow_negative_numbers = true)]
    pub suspension_damping_n_s_per_m: Option<f64>,
    /// Loss factor η_c of the solid contact, Eq. 15 (not published: chosen).
    #[arg(long, value_name = "ETA", allow_negative_numbers = true)]
    pub contact_loss_factor: Option<f64>,
}

/// Flags of the characteristic curve (MODEL.md §4) and the excitation.
#[derive(Args, Debug, Clone, Default)]
pub struct CharacteristicArgs {
    /// Damping model: paper (Eqs. 14–17 as printed), solid-only (C_t = C_a) or given (C_t = c z^n + b
    /// with --c, --n, --b).
    #[arg(long, value_name = "MODEL", value_parser = parse_damping)]
    pub damping: Option<DampingName>,
    /// c of the given damping law C_t = c z_a^n + b (z_a in m, C_t in N·s/m).
    #[arg(long, value_name = "C", allow_negative_numbers = true)]
    pub c: Option<f64>,
    /// n of the given damping law (dimensionless exponent).
    #[arg(long, value_name = "N", allow_negative_numbers = true)]
    pub n: Option<f64>,
    /// b of the given damping law, N·s/m.
    #[arg(long, value_name = "B", allow_negative_numbers = true)]
    pub b: Option<f64>,
    /// Lower end of the characteristic's load window, as a multiple of W_s.
    #[arg(long, value_name = "FACTOR", allow_negative_numbers = true)]
    pub window_low_factor: Option<f64>,
    /// Upper end of the load window, as a multiple of W_s.
    #[arg(long, value_name = "FACTOR", allow_negative_numbers = true)]
    pub window_high_factor: Option<f64>,
    /// Number of loads on the characteristic curve (geometric sequence).
    #[arg(long, value_name = "N")]
    pub curve_points: Option<usize>,
    /// Lower bound of the damping index n searched by the fit of C_t = c z^n + b.
    #[arg(long, value_name = "N", allow_negative_numbers = true)]
    pub damping_n_min: Option<f64>,
    /// Upper bound of the damping index n searched by the fit.
    #[arg(long, value_name = "N", allow_negative_numbers = true)]
    pub damping_n_max: Option<f64>,
    /// Excitation ratio F_n = F_e/(m g), dimensionless.
    #[arg(long, value_name = "FN", allow_negative_numbers = true)]
    pub excitation_ratio: Option<f64>,
}

fn parse_damping(s: &str) -> Result<DampingName, String> {
    s.parse()
}

impl CharacteristicArgs {
    /// The first flag of this group that was given, if any.
    pub fn first_given(&self) -> Option<&'static str> {
        [
            ("--damping", self.damping.is_some()),
            ("--c", self.c.is_some()),
            ("--n", self.n.is_some()),
            ("--b", self.b.is_some()),
            ("--window-low-factor", self.window_low_factor.is_some()),
            ("--window-high-factor", self.window_high_factor.is_some()),
            ("--curve-points", self.curve_points.is_some()),
            ("--damping-n-min", self.damping_n_min.is_some()),
            ("--damping-n-max", self.damping_n_max.is_some()),
            ("--excitation-ratio", self.excitation_ratio.is_some()),
        ]
        .into_iter()
        .find_map(|(f, given)| given.then_some(f))
    }

    /// Applies the flags that were given to `s`.
    pub fn apply(&self, s: &mut Scenario) {
        let c = &mut s.characteristic;
        if let Some(d) = self.damping {
            c.damping = d;
        }
        if self.c.is_some() {
            c.c = self.c;
        }
        if self.n.is_some() {
            c.n = self.n;
        }
        if self.b.is_some() {
            c.b = self.b;
        }
        if let Some(v) = self.window_low_factor {
            c.window_low_factor = v;
        }
        if let Some(v) = self.window_high_factor {
            c.window_high_factor = v;
        }
        if let Some(v) = self.curve_points {
            c.curve_points = v;
        }
        if let Some(v) = self.damping_n_min {
            c.damping_n_min = v;
        }
        if let Some(v) = self.damping_n_max {
            c.damping_n_max = v;
        }
        if let Some(v) = self.excitation_ratio {
            s.excitation.excitation_ratio = v;
        }
    }
}

fn parse_medium(s: &str) -> Result<MediumPreset, String> {
    s.parse()
}

impl ScenarioArgs {
    /// The first flag of this group that was given, if any.
    pub fn first_given(&self) -> Option<&'static str> {
        [
            ("--sigma-um", self.sigma_um.is_some()),
            ("--speed-kmh", self.speed_kmh.is_some()),
            ("--medium", self.medium.is_some()),
            ("--load-kn", self.load_kn.is_some()),
            (
                "--asperity-density-per-m2",
                self.asperity_density_per_m2.is_some(),
            ),
            ("--asperity-radius-um", self.asperity_radius_um.is_some()),
            ("--contact-length-m", self.contact_length_m.is_some()),
            ("--wheel-radius-m", self.wheel_radius_m.is_some()),
            ("--nominal-area-m2", self.nominal_area_m2.is_some()),
            ("--wheel-mass-kg", self.wheel_mass_kg.is_some()),
            ("--axle-load-t", self.axle_load_t.is_some()),
            (
                "--suspension-stiffness-n-per-m",
                self.suspension_stiffness_n_per_m.is_some(),
            ),
            (
                "--suspension-damping-n-s-per-m",
                self.suspension_damping_n_s_per_m.is_some(),
            ),
            ("--contact-loss-factor", self.contact_loss_factor.is_some()),
        ]
        .into_iter()
        .find_map(|(f, given)| given.then_some(f))
    }

    /// The default scenario with these flags applied.
    pub fn scenario(&self) -> Scenario {
        let mut s = Scenario::default();
        self.apply(&mut s);
        s
    }

    /// Applies the flags that were given to `s`.
    pub fn apply(&self, s: &mut Scenario) {
        let set = |slot: &mut f64, v: Option<f64>| {
            if let Some(v) = v {
                *slot = v;
            }
        };
        set(&mut s.surface.sigma_um, self.sigma_um);
        set(
            &mut s.surface.asperity_density_per_m2,
            self.asperity_density_per_m2,
        );
        set(&mut s.surface.asperity_radius_um, self.asperity_radius_um);
        set(&mut s.operation.speed_kmh, self.speed_kmh);
        set(&mut s.geometry.contact_length_m, self.contact_length_m);
        set(&mut s.geometry.wheel_radius_m, self.wheel_radius_m);
        set(&mut s.geometry.nominal_area_m2, self.nominal_area_m2);
        set(&mut s.vehicle.wheel_mass_kg, self.wheel_mass_kg);
        set(&mut s.vehicle.axle_load_t, self.axle_load_t);
        set(
            &mut s.vehicle.suspension_stiffness_n_per_m,
            self.suspension_stiffness_n_per_m,
        );
        set(
            &mut s.vehicle.suspension_damping_n_s_per_m,
            self.suspension_damping_n_s_per_m,
        );
        set(&mut s.vehicle.contact_loss_factor, self.contact_loss_factor);
        if let Some(m) = self.medium {
            s.operation.medium = MediumSpec::Preset(m);
        }
        if self.load_kn.is_some() {
            s.operation.load_kn = self.load_kn;
        }
    }
}

/// The flag that sets scenario key `key` (`surface.sigma_um` → `--sigma-um`).
pub fn flag_of(key: &str) -> String {
    let name = key.rsplit('.').next().unwrap_or(key);
    format!("--{}", name.replace('_', "-"))
}

/// Appends `[default: …]`, read from `Scenario::default()`, to the help of every flag named after
/// a scenario key, in every subcommand.
pub fn with_scenario_defaults(cmd: clap::Command) -> clap::Command {
    let defaults = serde_json::to_value(Scenario::default()).unwrap_or_default();
    let lookup = |id: &str| -> Option<String> {
        defaults.as_object()?.values().find_map(|section| {
            let v = section.as_object()?.get(id)?;
            match v {
                serde_json::Value::Number(n) => Some(n.to_string()),
                serde_json::Value::String(s) => Some(s.clone()),
                _ => None,
            }
        })
    };
    // flags whose scenario key has another name in that subcommand
    let alias = |sub: &str, id: &str| -> String {
        match (sub, id) {
            ("backbone", "points") => "backbone_points".to_owned(),
            _ => id.to_owned(),
        }
    };
    let subs: Vec<String> = cmd
        .get_subcommands()
        .map(|s| s.get_name().to_owned())
        .collect();
    let mut cmd = cmd;
    for sub in subs {
        cmd = cmd.mut_subcommand(sub.clone(), |mut sc| {
            let ids: Vec<String> = sc.get_arguments().map(|a| a.get_id().to_string()).collect();
            for id in ids {
                if let Some(d) = lookup(&alias(&sub, &id)) {
                    sc = sc.mut_arg(&id, |a| {
                        let help = a.get_help().map(|h| h.to_string()).unwrap_or_default();
                        a.help(format!("{help} [default: {d}]"))
                    });
                }
            }
            sc
        });
    }
    cmd
}

/// Flags of the frequency sweeps (scenario section `dynamics`).
#[derive(Args, Debug, Clone, Default)]
pub struct SweepArgs {
    /// Lowest dimensionless forcing frequency Ω = ω/ω_s of the sweeps.
    #[arg(long, value_name = "OMEGA", allow_negative_numbers = true)]
    pub omega_min: Option<f64>,
    /// Highest Ω of the sweeps.
    #[arg(long, value_name = "OMEGA", allow_negative_numbers = true)]
    pub omega_max: Option<f64>,
    /// Number of sweep points (Ω equally spaced, both ends included).
    #[arg(long, value_name = "N")]
    pub points: Option<u32>,
    /// Time integrator: rk4 (fixed step, the paper's method) or adaptive (DOP853).
    #[arg(long, value_name = "METHOD", value_parser = parse_integrator)]
    pub integrator: Option<IntegratorName>,
    /// Equation of motion: taylor (the paper's Eq. 22) or full (un-truncated power law with
    /// contact loss).
    #[arg(long, value_name = "MODEL", value_parser = parse_model)]
    pub model: Option<ModelName>,
    /// Refine the jump frequencies by bisection in Ω (to 1e-4).
    #[arg(long)]
    pub refine_jumps: bool,
    /// Harmonics H of the harmonic-balance method (plus the mean term).
    #[arg(long, value_name = "H")]
    pub harmonics: Option<u32>,
}

fn parse_integrator(s: &str) -> Result<IntegratorName, String> {
    s.parse()
}

fn parse_model(s: &str) -> Result<ModelName, String> {
    s.parse()
}

impl SweepArgs {
    /// Applies the flags that were given to `s`.
    pub fn apply(&self, s: &mut Scenario) {
        let d = &mut s.dynamics;
        if let Some(v) = self.omega_min {
            d.omega_min = v;
        }
        if let Some(v) = self.omega_max {
            d.omega_max = v;
        }
        if let Some(v) = self.points {
            d.points = v;
        }
        if let Some(v) = self.integrator {
            d.integrator = v;
        }
        if let Some(v) = self.model {
            d.model = v;
        }
        if self.refine_jumps {
            d.refine_jumps = true;
        }
        if let Some(h) = self.harmonics {
            d.harmonics = h;
        }
    }
}

/// The flags of the chain mode of `frc` and `cusp`: the scenario, its characteristic curve and the
/// dynamics settings.
#[derive(Args, Debug, Clone, Default)]
pub struct ChainArgs {
    #[command(flatten)]
    pub sweep: SweepArgs,
    #[command(flatten)]
    pub scenario: ScenarioArgs,
    #[command(flatten)]
    pub characteristic: CharacteristicArgs,
}

impl ChainArgs {
    /// The default scenario with every flag of the three groups applied.
    pub fn scenario(&self) -> Scenario {
        let mut s = self.scenario.scenario();
        self.characteristic.apply(&mut s);
        self.sweep.apply(&mut s);
        s
    }

    /// The first scenario or characteristic flag given (the sweep flags apply in both modes).
    pub fn first_given(&self) -> Option<&'static str> {
        self.scenario
            .first_given()
            .or(self.characteristic.first_given())
    }
}
