//! `wheelrail frc`.

use clap::{Args, ValueEnum};
use wheelrail_sweep::{
    FrcReport, HbReport, OscillatorSpec, Scenario, frequency_response, harmonic_balance,
    oscillator_of,
};

use crate::args::ChainArgs;
use crate::output::{Failure, print_json};

/// How the frequency response is computed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Method {
    /// Up and down time-integration sweeps (the paper's method).
    Sweep,
    /// Harmonic balance with arclength continuation: the whole curve, unstable branch included,
    /// Floquet stability and exactly located folds.
    Hb,
}

/// The dimensionless parameters of the oscillator (all or none of the first four, with --force for
/// `frc`).
#[derive(Args, Debug, Clone, Default)]
pub struct DimensionlessArgs {
    /// Stiffness index α (dimensionless mode).
    #[arg(long, value_name = "A", allow_negative_numbers = true)]
    pub alpha: Option<f64>,
    /// Damping index n (dimensionless mode).
    #[arg(long, value_name = "N", allow_negative_numbers = true)]
    pub damping_index: Option<f64>,
    /// ζ1 = (c1 + b)/(2 m ω_s) (dimensionless mode).
    #[arg(long, value_name = "Z1", allow_negative_numbers = true)]
    pub zeta1: Option<f64>,
    /// ζ2 = c δ^n/(2 m ω_s) (dimensionless mode).
    #[arg(long, value_name = "Z2", allow_negative_numbers = true)]
    pub zeta2: Option<f64>,
    /// Non-linear stiffness rate β_n (dimensionless mode) [default: 1, the paper's
    /// simplification]. The chain computes it from the static equilibrium.
    #[arg(long, value_name = "B", allow_negative_numbers = true)]
    pub beta_n: Option<f64>,
    /// Suspension-only damping ratio ζ_s, the damping left after contact loss in the full model
    /// (dimensionless mode) [default: 0]. The chain computes c1/(2 m ω_s).
    #[arg(long, value_name = "ZS", allow_negative_numbers = true)]
    pub zeta_suspension: Option<f64>,
}

/// Frequency-response curves: up and down sweeps with the jump frequencies, or the harmonic-balance
/// branch with its stability and folds.
///
/// Two modes. Dimensionless: give all of --alpha, --damping-index, --zeta1, --zeta2 and --force
/// (and optionally --beta-n, --zeta-suspension). Chain: give none of them; the scenario flags
/// (all optional, MODEL.md §1 defaults) go through load sharing, the characteristic curve, its
/// fits and the static equilibrium to the dimensionless parameters, with β_n computed. The
/// chain needs a damping law: the printed `paper` damping cannot be fitted, so use --damping
/// solid-only or --damping given there.
#[derive(Args, Debug)]
pub struct FrcArgs {
    #[command(flatten)]
    oscillator: DimensionlessArgs,
    /// Dimensionless forcing F = F_e/(m ω_s² δ) (dimensionless mode).
    #[arg(long, value_name = "F", allow_negative_numbers = true)]
    force: Option<f64>,
    /// Method: sweep (time integration, the paper's) or hb (harmonic balance with continuation).
    #[arg(long, value_enum, default_value_t = Method::Sweep)]
    method: Method,
    #[command(flatten)]
    chain: ChainArgs,
    /// Print exactly one JSON object on stdout instead of the report.
    #[arg(long)]
    json: bool,
}

/// The dimensionless oscillator, when any dimensionless flag is given. `force` is `None` for the
/// cusp, which varies F itself.
pub fn dimensionless(
    a: &DimensionlessArgs,
    force: Option<Option<f64>>,
    chain: &ChainArgs,
) -> Result<Option<OscillatorSpec>, Failure> {
    let mut given = vec![
        ("--alpha", a.alpha),
        ("--damping-index", a.damping_index),
        ("--zeta1", a.zeta1),
        ("--zeta2", a.zeta2),
    ];
    if let Some(f) = force {
        given.push(("--force", f));
    }
    let names = given.iter().map(|(f, _)| *f).collect::<Vec<_>>().join(", ");
    if given.iter().all(|(_, v)| v.is_none()) {
        if let Some(flag) = [
            ("--beta-n", a.beta_n),
            ("--zeta-suspension", a.zeta_suspension),
        ]
        .iter()
        .find_map(|(f, v)| v.map(|_| *f))
        {
            return Err(Failure::Input(format!(
                "{flag} belongs to the dimensionless mode: give {names} with it"
            )));
        }
        return Ok(None);
    }
    let mut values = Vec::with_capacity(given.len());
    for (flag, v) in &given {
        values.push(v.ok_or_else(|| {
            Failure::Input(format!(
                "{flag} is required in the dimensionless mode (give all of {names}, or none of \
                 them to run the whole chain from the scenario flags)"
            ))
        })?);
    }
    if let Some(flag) = chain.first_given() {
        return Err(Failure::Input(format!(
            "{flag} cannot be combined with the dimensionless flags ({names}): give either the \
             dimensionless parameters or the scenario"
        )));
    }
    Ok(Some(OscillatorSpec {
        alpha: values[0],
        damping_index: values[1],
        zeta1: values[2],
        zeta2: values[3],
        beta_n: a.beta_n.unwrap_or(1.0),
        zeta_suspension: a.zeta_suspension.unwrap_or(0.0),
        force: values.get(4).copied().unwrap_or(0.0),
    }))
}

/// The oscillator of the command line: dimensionless, or through the chain from the scenario.
/// Returns it with its source and the dimensionless F per unit F_n when known.
pub fn oscillator(
    dimensionless_osc: Option<OscillatorSpec>,
    scenario: &Scenario,
) -> Result<(OscillatorSpec, &'static str, Option<f64>), Failure> {
    match dimensionless_osc {
        Some(osc) => Ok((osc, "dimensionless", None)),
        None => {
            let (_, osc) = oscillator_of(scenario)?;
            let f_n = scenario.excitation.excitation_ratio;
            Ok((osc, "chain", (f_n > 0.0).then(|| osc.force / f_n)))
        }
    }
}

pub fn run(a: &FrcArgs) -> Result<(), Failure> {
    let scenario = a.chain.scenario();
    let d = dimensionless(&a.oscillator, Some(a.force), &a.chain)?;
    let (osc, source, _) = oscillator(d, &scenario)?;
    match a.method {
        Method::Sweep => {
            let report = frequency_response(&osc, &scenario.dynamics, source)?;
            if a.json {
                return print_json(&report);
            }
            print_report(&report);
        }
        Method::Hb => {
            let report = harmonic_balance(&osc, &scenario.dynamics, source)?;
            if a.json {
                return print_json(&report);
            }
            print_hb(&report);
        }
    }
    Ok(())
}

fn print_hb(r: &HbReport) {
    let o = &r.oscillator;
    println!(
        "Harmonic balance (H = {}, {:?} model; {}): alpha = {:.4}, n = {:.4}, zeta1 = {:.5}, zeta2 = {:.5}, beta_n = {:.8}, F = {:.5}",
        r.harmonics,
        r.model,
        r.source,
        o.alpha,
        o.damping_index,
        o.zeta1,
        o.zeta2,
        o.beta_n,
        o.force
    );
    println!(
        "  {} branch points in {} segment(s); {} folds",
        r.branch.len(),
        r.segment_ends.len(),
        r.folds.len()
    );
    for f in &r.folds {
        println!(
            "  fold at Omega = {:.8}, S1 = {:.5} ({:?})",
            f.omega, f.s1, f.kind
        );
    }
    let j = |v: Option<f64>| v.map_or("none".to_owned(), |x| format!("Omega = {x:.8}"));
    println!("  jump up:   {}", j(r.jump_up_omega));
    println!("  jump down: {}", j(r.jump_down_omega));
    if let Some(p) = r.branch.iter().max_by(|a, b| a.s1.total_cmp(&b.s1)) {
        println!(
            "  largest S1 on the branch: {:.5} at Omega = {:.5} ({})",
            p.s1,
            p.omega,
            if p.stable { "stable" } else { "unstable" }
        );
    }
    for e in &r.segment_ends {
        if let wheelrail_dynamics::BranchEnd::ContactLoss { omega, z_min } = e {
            println!("  a segment ends at contact loss: Omega = {omega:.5}, Z_min = {z_min:.4}");
        }
    }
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
