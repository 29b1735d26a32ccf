//! `wheelrail backbone`.

use clap::Args;
use wheelrail_sweep::backbone;

use crate::flags::{BackboneCmd, Cmd, ScenarioFlags};
use crate::output::{Failure, emit, print_json};
use crate::say;

/// Natural frequency against initial displacement: Eq. 36 (multiple scales) beside the numerical
/// backbone of the conservative Taylor model.
#[derive(Args, Debug)]
pub struct BackboneArgs {
    /// Stiffness index α (dimensionless; 1 is linear).
    #[arg(long, value_name = "A", allow_hyphen_values = true)]
    alpha: f64,
    /// Non-linear stiffness rate β_n (dimensionless) [default: 1, the paper's simplification].
    #[arg(long, value_name = "B", allow_hyphen_values = true)]
    beta_n: Option<f64>,
    #[command(flatten)]
    flags: ScenarioFlags<BackboneCmd>,
    /// Print exactly one JSON object on stdout instead of the report.
    #[arg(long)]
    json: bool,
}

pub fn run(a: &BackboneArgs) -> Result<(), Failure> {
    let fail = |e: wheelrail_sweep::SweepError| Failure::from_sweep(Cmd::Backbone, &e);
    let plan = a.flags.scenario()?.dynamics.plan().map_err(fail)?;
    let beta_n = a.beta_n.unwrap_or(1.0);
    let r = backbone(a.alpha, beta_n, &plan).map_err(|e| match e {
        wheelrail_sweep::SweepError::Dynamics(
            wheelrail_dynamics::DynamicsError::InvalidInput {
                field,
                value,
                reason,
            },
        ) => Failure::Input(format!(
            "--{} {}: {reason}",
            field.replace('_', "-"),
            crate::output::short(value)
        )),
        other => fail(other),
    })?;
    if a.json {
        return print_json(&r);
    }
    let mut out = String::new();
    say!(
        out,
        "Backbone (Eq. 36 and the numerical free vibration of Eq. 23): alpha = {}, beta_n = {}",
        r.alpha,
        r.beta_n
    );
    say!(
        out,
        "  {:>7}  {:>10}  {:>10}  {:>10}",
        "Z0",
        "MMS",
        "numerical",
        "difference"
    );
    for p in &r.points {
        let mms = p.omega0_mms.map_or("-".to_owned(), |w| format!("{w:10.6}"));
        match (p.omega0_mms, p.omega0_numerical) {
            (Some(m), Some(w)) => say!(
                out,
                "  {:7.4}  {mms:>10}  {:10.6}  {:+10.2e}",
                p.z0,
                w,
                m - w
            ),
            (_, Some(w)) => say!(out, "  {:7.4}  {mms:>10}  {:10.6}", p.z0, w),
            (_, None) => say!(out, "  {:7.4}  {mms:>10}  {:>10}", p.z0, p.outcome),
        }
    }
    emit(&out)
}
