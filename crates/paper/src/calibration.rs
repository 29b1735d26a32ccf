//! The paper's published stiffness laws as calibration targets ([`wheelrail_sweep::calibrate`]),
//! each with half a unit of its last printed digit as the precision a calibrated value must
//! reach.

use wheelrail_lubrication::MediumPreset;
use wheelrail_sweep::calibrate::Target;

use crate::cases::{Roughness, Speed};
use crate::published::Published;

/// Which published values a calibration aims at.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TargetSet {
    /// Table 2: α and log10 k of the seven cases (water).
    Table2,
    /// §4.1: α of water, leaf juice and oil at 0.4 µm, 200 km/h.
    Media,
}

impl TargetSet {
    /// Every set, by its command-line name.
    pub const ALL: [(TargetSet, &'static str); 2] =
        [(TargetSet::Table2, "table2"), (TargetSet::Media, "media")];
}

impl std::str::FromStr for TargetSet {
    type Err = String;

    fn from_str(s: &str) -> Result<Self, String> {
        TargetSet::ALL
            .iter()
            .find(|(_, n)| *n == s)
            .map(|(t, _)| *t)
            .ok_or_else(|| {
                let names: Vec<&str> = TargetSet::ALL.iter().map(|(_, n)| *n).collect();
                format!(
                    "unknown target set '{s}' (expected {}; Table 3 and the cusp are not yet targets)",
                    names.join(", ")
                )
            })
    }
}

/// Half a unit of the last digit of `v` as transcribed (the shortest decimal that reads back
/// as `v`): 3.655 → 5e-4, 4.22 → 5e-3.
pub fn printed_half_unit(v: f64) -> f64 {
    let s = format!("{v}");
    let decimals = s.split_once('.').map_or(0, |(_, d)| d.len());
    0.5 * 10f64.powi(-(decimals as i32))
}

/// Half a unit of the last printed significant digit of `k`, in log10 k: 6.366e29 → 3.4e-5.
pub fn printed_half_unit_log10(k: f64) -> f64 {
    let s = format!("{k:e}");
    let mantissa = s.split_once('e').map_or(s.as_str(), |(m, _)| m);
    let m: f64 = mantissa.parse().unwrap_or(1.0);
    (1.0 + printed_half_unit(m) / m.abs()).log10()
}

/// The targets of `sets`, in the order given (no duplicates).
pub fn targets(published: &Published, sets: &[TargetSet]) -> Vec<Target> {
    let mut out: Vec<Target> = Vec::new();
    for set in sets {
        match set {
            TargetSet::Table2 => {
                for c in &published.cases {
                    out.push(Target {
                        label: format!("Table 2, {}", case_label(c.roughness, c.speed)),
                        sigma_um: c.roughness.um(),
                        speed_kmh: c.speed.kmh(),
                        medium: MediumPreset::Water,
                        alpha: (c.alpha, printed_half_unit(c.alpha)),
                        k: Some((c.k, printed_half_unit_log10(c.k))),
                    });
                }
            }
            TargetSet::Media => {
                for &(medium, alpha) in &published.media_alpha {
                    out.push(Target {
                        label: format!(
                            "section 4.1, {}, {}",
                            medium.name(),
                            case_label(Roughness::S04, Speed::U200)
                        ),
                        sigma_um: Roughness::S04.um(),
                        speed_kmh: Speed::U200.kmh(),
                        medium,
                        alpha: (alpha, printed_half_unit(alpha)),
                        k: None,
                    });
                }
            }
        }
    }
    out.dedup_by(|a, b| a.label == b.label);
    out
}

fn case_label(r: Roughness, s: Speed) -> String {
    format!("{} um, {} km/h", r.um(), s.kmh())
}
