//! `wheelrail frc`.

use clap::Args;
use wheelrail_sweep::{FrcReport, OscillatorSpec, frequency_response, frequency_response_of};

use crate::args::{CharacteristicArgs, ScenarioArgs, SweepArgs};
use crate::output::{Failure, print_json};

/// Frequency-response curves: up and down sweeps with the jump frequencies.
///
/// Two modes. Dimensionless: give all of --alpha, --damping-index, --zeta1, --zeta2 and --force
/// (and optionally --beta-n, --zeta-suspension). Chain: give none of them; the scenario flags
/// (all optional, MODEL.md §1 defaults) go through load sharing, the characteristic curve, its
/// fits and the static equilibrium to the dimensionless parameters, with β_n computed. The
/// chain needs a damping law: the printed `paper` damping cannot be fitted, so use --damping
/// solid-only or --damping given there.
#[derive(Args, Debug)]
pub struct FrcArgs {
    /// Stiffness index α (dimensionless mode).
    #[arg(long, value_name = "A", allow_negative_numbers = true)]
    alpha: Option<f64>,
    /// Damping index n (dimensionless mode).
    #[arg(long, value_name = "N", allow_negative_numbers = true)]
    damping_index: Option<f64>,
    /// ζ1 = (c1 + b)/(2 m ω_s) (dimensionless mode).
    #[arg(long, value_name = "Z1", allow_negative_numbers = true)]
    zeta1: Option<f64>,
    /// ζ2 = c δ^n/(2 m ω_s) (dimensionless mode).
    #[arg(long, value_name = "Z2", allow_negative_numbers = true)]
    zeta2: Option<f64>,
    /// Dimensionless forcing F = F_e/(m ω_s² δ) (dimensionless mode).
    #[arg(long, value_name = "F", allow_negative_numbers = true)]
    force: Option<f64>,
    /// Non-linear stiffness rate β_n (dimensionless mode) [default: 1, the paper's
    /// simplification]. The chain computes it from the static equilibrium.
    #[arg(long, value_name = "B", allow_negative_numbers = true)]
    beta_n: Option<f64>,
    /// Suspension-only damping ratio ζ_s, the damping left after contact loss in the full model
    /// (dimensionless mode) [default: 0]. The chain computes c1/(2 m ω_s).
    #[arg(long, value_name = "ZS", allow_negative_numbers = true)]
    zeta_suspension: Option<f64>,
    #[command(flatten)]
    sweep: SweepArgs,
    #[command(flatten)]
    scenario: ScenarioArgs,
    #[command(flatten)]
    characteristic: CharacteristicArgs,
    /// Print exactly one JSON object on stdout instead of the report.
    #[arg(long)]
    json: bool,
}

/// The dimensionless oscillator, when any dimensionless flag is given.
fn dimensionless(a: &FrcArgs) -> Result<Option<OscillatorSpec>, Failure> {
    let given = [
        ("--alpha", a.alpha),
        ("--damping-index", a.damping_index),
        ("--zeta1", a.zeta1),
        ("--zeta2", a.zeta2),
        ("--force", a.force),
    ];
    if given.iter().all(|(_, v)| v.is_none()) {
        if let Some(flag) = [
            ("--beta-n", a.beta_n),
            ("--zeta-suspension", a.zeta_suspension),
        ]
        .iter()
        .find_map(|(f, v)| v.map(|_| *f))
        {
            return Err(Failure::Input(format!(
                "{flag} belongs to the dimensionless mode: give --alpha, --damping-index, \
                 --zeta1, --zeta2 and --force with it"
            )));
        }
        return Ok(None);
    }
    let mut values = [0.0; 5];
    for (slot, (flag, v)) in values.iter_mut().zip(given) {
        *slot = v.ok_or_else(|| {
            Failure::Input(format!(
                "{flag} is required in the dimensionless mode (give all of --alpha, \
                 --damping-index, --zeta1, --zeta2, --force, or none of them to run the whole \
                 chain from the scenario flags)"
            ))
        })?;
    }
    if let Some(flag) = a.scenario.first_given().or(a.characteristic.first_given()) {
        return Err(Failure::Input(format!(
            "{flag} cannot be combined with the dimensionless flags (--alpha, --damping-index, \
             --zeta1, --zeta2, --force): give either the dimensionless parameters or the scenario"
        )));
    }
    let [alpha, damping_index, zeta1, zeta2, force] = values;
    Ok(Some(OscillatorSpec {
        alpha,
        damping_index,
        zeta1,
        zeta2,
        beta_n: a.beta_n.unwrap_or(1.0),
        zeta_suspension: a.zeta_suspension.unwrap_or(0.0),
        force,
    }))
}

pub fn run(a: &FrcArgs) -> Result<(), Failure> {
    let mut scenario = a.scenario.scenario();
    a.characteristic.apply(&mut scenario);
    a.sweep.apply(&mut scenario);
    let report = match dimensionless(a)? {
        Some(osc) => frequency_response(&osc, &scenario.dynamics, "dimensionless")?,
        None => frequency_response_of(&scenario)?.1,
    };
    if a.json {
        return print_json(&report);
    }
    print_report(&report);
    Ok(())
}

fn print_report(r: &FrcReport) {
    let o = &r.oscillator;
    println!(
        "Frequency response ({} model, {}; {}): alpha = {:.4}, n = {:.4}, zeta1 = {:.5}, zeta2 = {:.5}, beta_n = {:.8}, F = {:.5}",
        match r.model {
            wheelrail_sweep::ModelName::Taylor => "Taylor",
            wheelrail_sweep::ModelName::Full => "full",
        },
        match r.integrator {
            wheelrail_sweep::IntegratorName::Rk4 => "RK4",
            wheelrail_sweep::IntegratorName::Adaptive => "adaptive DOP853",
        },
        r.source,
        o.alpha,
        o.damping_index,
        o.zeta1,
        o.zeta2,
        o.beta_n,
        o.force
    );
    let fmt = |v: Option<f64>| v.map_or("      -".to_owned(), |x| format!("{x:7.4}"));
    println!(
        "  {:>7}  {:>7} {:>7}  {:>7} {:>7}",
        "Omega", "S1 up", "S0 up", "S1 down", "S0 down"
    );
    let n = r.sweep.up.len();
    let stride = (n / 25).max(1);
    for (i, u) in r.sweep.up.iter().enumerate() {
        let d = r
            .sweep
            .down
            .iter()
            .find(|d| (d.omega - u.omega).abs() < 1e-12);
        if i % stride == 0 || i + 1 == n {
            println!(
                "  {:7.4}  {} {}  {} {}{}",
                u.omega,
                fmt(u.s1),
                fmt(u.s0),
                fmt(d.and_then(|d| d.s1)),
                fmt(d.and_then(|d| d.s0)),
                if u.contact_loss || d.is_some_and(|d| d.contact_loss) {
                    "  contact loss"
                } else {
                    ""
                }
            );
        }
    }
    let j = |v: Option<f64>| v.map_or("none".to_owned(), |x| format!("Omega = {x:.5}"));
    println!("  jump up:   {}", j(r.sweep.jump_up_omega));
    println!("  jump down: {}", j(r.sweep.jump_down_omega));
    if let Some(p) = r.peak_up {
        println!(
            "  peak S1, up sweep:   {:.4} at Omega = {:.4}",
            p.s1, p.omega
        );
    }
    if let Some(p) = r.peak_down {
        println!(
            "  peak S1, down sweep: {:.4} at Omega = {:.4}",
            p.s1, p.omega
        );
    }
    if r.contact_loss_points > 0 {
        println!(
            "  {} points lost contact (1 + Z <= 0)",
            r.contact_loss_points
        );
    }
}
