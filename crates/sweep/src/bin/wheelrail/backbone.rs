//! `wheelrail backbone`.

use clap::Args;
use wheelrail_sweep::{Scenario, SweepError, backbone};

use crate::output::{Failure, print_json};

/// Natural frequency against initial displacement: Eq. 36 (multiple scales) beside the numerical
/// backbone of the conservative Taylor model.
#[derive(Args, Debug)]
pub struct BackboneArgs {
    /// Stiffness index α (1 is linear).
    #[arg(long, value_name = "A", allow_negative_numbers = true)]
    alpha: f64,
    /// Non-linear stiffness rate β_n [default: 1, the paper's simplification].
    #[arg(long, value_name = "B", allow_negative_numbers = true)]
    beta_n: Option<f64>,
    /// Largest initial displacement Z0 = z0/δ (dimensionless).
    #[arg(long, value_name = "Z0", allow_negative_numbers = true)]
    z0_max: Option<f64>,
    /// Number of points, Z0 from 0 to --z0-max inclusive.
    #[arg(long, value_name = "N")]
    points: Option<u32>,
    /// Print exactly one JSON object on stdout instead of the report.
    #[arg(long)]
    json: bool,
}

pub fn run(a: &BackboneArgs) -> Result<(), Failure> {
    let mut spec = Scenario::default().dynamics;
    if let Some(v) = a.z0_max {
        spec.z0_max = v;
    }
    if let Some(v) = a.points {
        spec.backbone_points = v;
    }
    let r = backbone(a.alpha, a.beta_n.unwrap_or(1.0), &spec).map_err(|e| match e {
        // the flag is --points here; the scenario key is dynamics.backbone_points
        SweepError::InvalidScenario {
            key: "dynamics.backbone_points",
            value,
            reason,
        } => Failure::Input(format!("--points {value}: {reason}")),
        other => Failure::from_sweep(&other),
    })?;
    if a.json {
        return print_json(&r);
    }
    println!(
        "Backbone (Eq. 36 and the numerical free vibration of Eq. 23): alpha = {}, beta_n = {}",
        r.alpha, r.beta_n
    );
    println!(
        "  {:>7}  {:>10}  {:>10}  {:>10}",
        "Z0", "MMS", "numerical", "difference"
    );
    for p in &r.points {
        match p.omega0_numerical {
            Some(w) => println!(
                "  {:7.4}  {:10.6}  {:10.6}  {:+10.2e}",
                p.z0,
                p.omega0_mms,
                w,
                p.omega0_mms - w
            ),
            None => println!("  {:7.4}  {:10.6}  {:>10}", p.z0, p.omega0_mms, p.outcome),
        }
    }
    Ok(())
}
