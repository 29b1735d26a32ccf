//! Fig. 10: frequency response at four excitation ratios, 200 km/h, water, every track.

use wheelrail_lubrication::MediumPreset;
use wheelrail_plot::Figure;

use super::response::{
    FrcCase, JUMP_HEADER, Job, at, damping_notes, figure, jump_csv, jump_rows, method_text, notes_at, peak_s1,
};
use super::{CsvFile, Item, ItemId, TableContext};
use crate::cases::{CaseKey, Inputs, Roughness, Speed, Track};
use crate::error::PaperError;
use crate::finding::{Finding, Verdict};

/// The excitation ratio from which the paper says σ = 0.5 µm is bistable (Fig. 10, §4.3).
pub const PAPER_BISTABLE_FN: f64 = 1.06;
/// The paper's large limit cycle: S1 above this (Fig. 10).
pub const PAPER_LARGE_S1: f64 = 0.6;
/// Our excitation ratios (the paper's values are not legible; its threshold is one of them).
pub const EXCITATIONS: [f64; 4] = [0.8, 1.0, PAPER_BISTABLE_FN, 1.2];

/// The computed Fig. 10.
pub struct Fig10 {
    cases: Vec<FrcCase>,
    method: String,
    radius_m: f64,
    notes: Vec<(Track, Roughness, String)>,
}

/// Fig. 10: every roughness × excitation ratio, both tracks (two ratios in the quick run).
///
/// # Errors
/// The first failing response.
pub fn compute(inputs: &Inputs) -> Result<Box<dyn Item>, PaperError> {
    let excitations: &[f64] = if inputs.settings.quick {
        &[1.0, PAPER_BISTABLE_FN]
    } else {
        &EXCITATIONS
    };
    let mut jobs = Vec::new();
    for roughness in Roughness::ALL {
        for track in Track::ALL {
            for &f in excitations {
                jobs.push(Job {
                    track,
                    key: CaseKey {
                        roughness,
                        speed: Speed::U200,
                        medium: MediumPreset::Water,
                    },
                    excitation_ratio: f,
                    legend: format!("F_n = {f}"),
                });
            }
        }
    }
    let cases = super::response::compute(inputs, &jobs)?;
    let notes = damping_notes(inputs, &cases);
    Ok(Box::new(Fig10 {
        cases,
        method: method_text(&inputs.plan),
        radius_m: inputs.base.geometry.wheel_radius_m,
        notes,
    }))
}

impl Item for Fig10 {
    fn id(&self) -> ItemId {
        ItemId::Fig10
    }

    fn figures(&self) -> Vec<(String, Figure)> {
        Track::ALL
            .iter()
            .map(|&track| {
                let f = figure(
                    ItemId::Fig10,
                    "different excitation ratios F_n",
                    track,
                    &self.cases,
                    self.radius_m,
                    |t, r, _| notes_at(&self.notes, t, r),
                );
                (
                    format!(
                        "fig10_frc_excitation_track_{}",
                        track.letter().to_lowercase()
                    ),
                    f,
                )
            })
            .collect()
    }

    fn findings(&self) -> Vec<Finding> {
        let mut out = Vec::new();
        for track in Track::ALL {
            let cs = at(&self.cases, track, Roughness::S05);
            if cs.is_empty() {
                continue;
            }
            let big: Vec<(f64, f64)> = cs
                .iter()
                .map(|c| (c.excitation_ratio, peak_s1(c)))
                .collect();
            // the transition: no large cycle below the paper's F_n, a large one from there on
            let transition = big.iter().all(|&(f, p)| {
                if f >= PAPER_BISTABLE_FN {
                    p > PAPER_LARGE_S1
                } else {
                    p <= PAPER_LARGE_S1
                }
            });
            out.push(Finding::new(
                "Fig. 10",
                format!(
                    "σ = 0.5 µm turns bistable at F_n = {PAPER_BISTABLE_FN}: a large limit cycle S1 > {PAPER_LARGE_S1} from there on, none below"
                ),
                track.short(),
                Verdict::of(transition),
                format!(
                    "largest S1 by F_n: {}",
                    big.iter()
                        .map(|(f, p)| format!("{f}: {p:.3}"))
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
            ));
        }
        out
    }

    fn tables(&self, ctx: &TableContext) -> Result<Vec<CsvFile>, wheelrail_results::OutputError> {
        Ok(vec![jump_csv("fig10_jumps.csv", &self.cases, ctx)?])
    }

    fn section(&self) -> String {
        format!(
            "## Fig. 10 — frequency response by excitation (`fig10_frc_excitation_track_a.svg`, `_track_b`, `_track_c`; `fig10_jumps.csv`)\n\n{} The excitation ratios are ours: the paper's are not legible, and its threshold F_n = {PAPER_BISTABLE_FN} is one of them.\n\n{JUMP_HEADER}{}",
            self.method,
            jump_rows(&self.cases)
        )
    }
}
