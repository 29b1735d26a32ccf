//! Fig. 11: frequency response of the liquid media at 200 km/h, F_n = 1, every track.

use wheelrail_lubrication::MediumPreset;
use wheelrail_plot::Figure;

use super::response::{
    FrcCase, JUMP_HEADER, Job, at, damping_notes, figure, jump_csv, jump_rows, method_text, notes_at, peak_s1,
};
use super::{CsvFile, Item, ItemId, TableContext};
use crate::cases::{CaseKey, Inputs, Roughness, Speed, Track};
use crate::error::PaperError;
use crate::finding::{Finding, Verdict, decreasing, fmt_list};

/// The computed Fig. 11.
pub struct Fig11 {
    cases: Vec<FrcCase>,
    method: String,
    radius_m: f64,
    notes: Vec<(Track, Roughness, String)>,
    /// Track B and C media without dynamics, with the chain's reason.
    without_dynamics: Vec<(Track, Roughness, MediumPreset, String)>,
}

/// Fig. 11: every roughness × medium of the lubrication crate's list, every track.
///
/// # Errors
/// The first failing response.
pub fn compute(inputs: &Inputs) -> Result<Box<dyn Item>, PaperError> {
    let mut jobs = Vec::new();
    let mut without_dynamics = Vec::new();
    for roughness in Roughness::ALL {
        for track in Track::ALL {
            for medium in MediumPreset::ALL {
                let key = CaseKey {
                    roughness,
                    speed: Speed::U200,
                    medium,
                };
                let why = match inputs.chain_result(track, key) {
                    Some(Ok(ch)) if ch.oscillator.is_none() => Some(
                        ch.notes
                            .iter()
                            .find(|n| n.starts_with("no dynamics"))
                            .cloned()
                            .unwrap_or_default(),
                    ),
                    Some(Err(e)) => Some(format!("no characteristic: {e}")),
                    _ => None,
                };
                if let Some(why) = why {
                    without_dynamics.push((track, roughness, medium, why));
                }
                jobs.push(Job {
                    track,
                    key,
                    excitation_ratio: 1.0,
                    legend: medium.name().to_owned(),
                });
            }
        }
    }
    let cases = super::response::compute(inputs, &jobs)?;
    let notes = damping_notes(inputs, &cases);
    Ok(Box::new(Fig11 {
        cases,
        method: method_text(&inputs.plan),
        radius_m: inputs.base.geometry.wheel_radius_m,
        notes,
        without_dynamics,
    }))
}

impl Item for Fig11 {
    fn id(&self) -> ItemId {
        ItemId::Fig11
    }

    fn figures(&self) -> Vec<(String, Figure)> {
        Track::ALL
            .iter()
            .map(|&track| {
                let f = figure(
                    ItemId::Fig11,
                    "different liquid media",
                    track,
                    &self.cases,
                    self.radius_m,
                    |t, r, _| {
                        let mut n = Vec::new();
                        match t {
                            Track::A => {
                                n.push("the paper publishes damping laws for water only".to_owned())
                            }
                            Track::B | Track::C => {
                                n.extend(notes_at(&self.notes, t, r));
                                let missing: Vec<&str> = self
                                    .without_dynamics
                                    .iter()
                                    .filter(|(tt, k, _, _)| *tt == t && *k == r)
                                    .map(|(_, _, m, _)| m.name())
                                    .collect();
                                if !missing.is_empty() {
                                    n.push(format!(
                                        "no dynamics (the report says why): {}",
                                        missing.join(", ")
                                    ));
                                }
                            }
                        }
                        n
                    },
                );
                (
                    format!("fig11_frc_medium_track_{}", track.letter().to_lowercase()),
                    f,
                )
            })
            .collect()
    }

    fn findings(&self) -> Vec<Finding> {
        let mut out = Vec::new();
        let claim = "the resonance peak is largest for water, then leaf juice, then oil";
        for track in Track::ALL {
            let cs = at(&self.cases, track, Roughness::S04);
            let order = [
                MediumPreset::Water,
                MediumPreset::LeafJuice,
                MediumPreset::Oil,
            ];
            let p: Option<Vec<f64>> = order
                .iter()
                .map(|m| cs.iter().find(|c| c.key.medium == *m).map(|c| peak_s1(c)))
                .collect();
            let f = match p {
                Some(p) => Finding::new(
                    "Fig. 11",
                    claim,
                    track.short(),
                    Verdict::of(decreasing(&p)),
                    format!(
                        "peak S1 at σ = 0.4 µm, 200 km/h for water, leaf juice, oil: {}",
                        fmt_list(&p, 4)
                    ),
                ),
                None => Finding::new(
                    "Fig. 11",
                    claim,
                    track.short(),
                    Verdict::NotComparable,
                    match track {
                        Track::A => "the paper publishes damping laws for water only".to_owned(),
                        Track::B | Track::C => self
                            .without_dynamics
                            .iter()
                            .filter(|(t, r, _, _)| *t == track && *r == Roughness::S04)
                            .map(|(_, _, m, why)| format!("{}: {why}", m.name()))
                            .collect::<Vec<_>>()
                            .join("; "),
                    },
                ),
            };
            out.push(f);
        }
        out
    }

    fn tables(&self, ctx: &TableContext) -> Result<Vec<CsvFile>, wheelrail_results::OutputError> {
        Ok(vec![jump_csv("fig11_jumps.csv", &self.cases, ctx)?])
    }

    fn section(&self) -> String {
        let mut m = format!(
            "## Fig. 11 — frequency response by medium (`fig11_frc_medium_track_a.svg`, `_track_b`, `_track_c`; `fig11_jumps.csv`)\n\n{}\n\n{JUMP_HEADER}{}",
            self.method,
            jump_rows(&self.cases)
        );
        if !self.without_dynamics.is_empty() {
            m.push_str("\nCases without dynamics (no row above):\n\n");
            for (t, r, medium, why) in &self.without_dynamics {
                m.push_str(&format!(
                    "- {}, {}, {}: {why}\n",
                    t.short(),
                    r.label(),
                    medium.name()
                ));
            }
        }
        m
    }
}
