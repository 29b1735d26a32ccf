//! Fig. 11: frequency response of the liquid media at 200 km/h, F_n = 1, both tracks.

use wheelrail_lubrication::MediumPreset;
use wheelrail_plot::Figure;

use super::response::{
    FrcCase, JUMP_HEADER, Job, at, damping_note, figure, jump_csv, jump_rows, method_text, peak_s1,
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
    notes: Vec<(Roughness, String)>,
    /// Track B media without dynamics, with the chain's reason.
    without_dynamics: Vec<(Roughness, MediumPreset, String)>,
}

/// Fig. 11: every roughness × medium of the lubrication crate's list, both tracks.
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
                if track == Track::B
                    && let Some(ch) = inputs.chain(key).filter(|c| c.oscillator.is_none())
                {
                    let why = ch
                        .notes
                        .iter()
                        .find(|n| n.starts_with("no dynamics"))
                        .cloned();
                    without_dynamics.push((roughness, medium, why.unwrap_or_default()));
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
    let notes = Roughness::ALL
        .iter()
        .filter_map(|&r| damping_note(inputs, &at(&cases, Track::B, r)).map(|n| (r, n)))
        .collect();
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
                            Track::B => {
                                n.extend(
                                    self.notes
                                        .iter()
                                        .filter(|(k, _)| *k == r)
                                        .map(|(_, s)| s.clone()),
                                );
                                let missing: Vec<&str> = self
                                    .without_dynamics
                                    .iter()
                                    .filter(|(k, _, _)| *k == r)
                                    .map(|(_, m, _)| m.name())
                                    .collect();
                                if !missing.is_empty() {
                                    n.push(format!(
                                        "no damping law, so no dynamics: {}",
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
                        Track::B => self
                            .without_dynamics
                            .iter()
                            .filter(|(r, _, _)| *r == Roughness::S04)
                            .map(|(_, m, why)| format!("{}: {why}", m.name()))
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
            "## Fig. 11 — frequency response by medium (`fig11_frc_medium_track_a.svg`, `_track_b`; `fig11_jumps.csv`)\n\n{}\n\n{JUMP_HEADER}{}",
            self.method,
            jump_rows(&self.cases)
        );
        if !self.without_dynamics.is_empty() {
            m.push_str("\nTrack B cases without dynamics (no row above):\n\n");
            for (r, medium, why) in &self.without_dynamics {
                m.push_str(&format!("- {}, {}: {why}\n", r.label(), medium.name()));
            }
        }
        m
    }
}
