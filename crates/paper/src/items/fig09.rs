//! Fig. 9: frequency response at four running speeds, water, F_n = 1, every track.

use wheelrail_lubrication::MediumPreset;
use wheelrail_plot::Figure;

use super::response::{
    FrcCase, JUMP_HEADER, Job, at, damping_notes, figure, jump_csv, jump_rows, method_text, notes_at, peak_s1,
};
use super::{CsvFile, Item, ItemId, TableContext};
use crate::cases::{CaseKey, Inputs, Roughness, Speed, Track};
use crate::error::PaperError;
use crate::finding::{Finding, Verdict, decreasing, fmt_list, fmt_opt, increasing};

/// The computed Fig. 9.
pub struct Fig09 {
    cases: Vec<FrcCase>,
    method: String,
    radius_m: f64,
    notes: Vec<(Track, Roughness, String)>,
}

/// Fig. 9: every roughness × speed, every track.
///
/// # Errors
/// The first failing response.
pub fn compute(inputs: &Inputs) -> Result<Box<dyn Item>, PaperError> {
    let mut jobs = Vec::new();
    for roughness in Roughness::ALL {
        for track in Track::ALL {
            for speed in Speed::ALL {
                jobs.push(Job {
                    track,
                    key: CaseKey {
                        roughness,
                        speed,
                        medium: MediumPreset::Water,
                    },
                    excitation_ratio: 1.0,
                    legend: speed.label(),
                });
            }
        }
    }
    let cases = super::response::compute(inputs, &jobs)?;
    let notes = damping_notes(inputs, &cases);
    Ok(Box::new(Fig09 {
        cases,
        method: method_text(&inputs.plan),
        radius_m: inputs.base.geometry.wheel_radius_m,
        notes,
    }))
}

impl Item for Fig09 {
    fn id(&self) -> ItemId {
        ItemId::Fig9
    }

    fn figures(&self) -> Vec<(String, Figure)> {
        Track::ALL
            .iter()
            .map(|&track| {
                let f = figure(
                    ItemId::Fig9,
                    "different running speeds",
                    track,
                    &self.cases,
                    self.radius_m,
                    |t, r, _| {
                        let mut n = Vec::new();
                        if t == Track::A && r != Roughness::S04 {
                            n.push(
                                "the paper publishes laws at 200 km/h only for this roughness"
                                    .to_owned(),
                            );
                        }
                        n.extend(notes_at(&self.notes, t, r));
                        n
                    },
                );
                (
                    format!("fig09_frc_speed_track_{}", track.letter().to_lowercase()),
                    f,
                )
            })
            .collect()
    }

    fn findings(&self) -> Vec<Finding> {
        let mut out = Vec::new();
        for track in Track::ALL {
            let t = track.short();
            let at200: Vec<&FrcCase> = Roughness::ALL
                .iter()
                .filter_map(|&r| {
                    at(&self.cases, track, r)
                        .into_iter()
                        .find(|c| c.key.speed == Speed::U200)
                })
                .collect();
            let softening = self
                .cases
                .iter()
                .filter(|c| c.track == track)
                .all(|c| c.frc.peak_down.is_some_and(|p| p.omega < 1.0));
            out.push(Finding::new(
                "Fig. 9",
                "the response is softening (resonance peak below Ω = 1)",
                t,
                Verdict::of(softening),
                "every Fig. 9 case",
            ));
            let peaks: Vec<f64> = at200.iter().map(|c| peak_s1(c)).collect();
            out.push(Finding::new(
                "Fig. 9",
                "the peak amplitude grows with roughness",
                t,
                Verdict::of(increasing(&peaks)),
                format!(
                    "peak S1 at 200 km/h for σ = 0.2…0.5 µm: {}",
                    fmt_list(&peaks, 3)
                ),
            ));
            let by_speed = at(&self.cases, track, Roughness::S04);
            let speed_peaks: Vec<f64> = by_speed.iter().map(|c| peak_s1(c)).collect();
            let speeds: Vec<f64> = by_speed.iter().map(|c| c.key.speed.kmh()).collect();
            out.push(Finding::new(
                "Fig. 9",
                "the peak amplitude grows with speed",
                t,
                Verdict::of(increasing(&speed_peaks)),
                format!(
                    "peak S1 at σ = 0.4 µm for {} km/h: {}",
                    fmt_list(&speeds, 0),
                    fmt_list(&speed_peaks, 3)
                ),
            ));
            let ju: Vec<Option<f64>> = by_speed.iter().map(|c| c.frc.sweep.jump_up_omega).collect();
            let jd: Vec<Option<f64>> = by_speed
                .iter()
                .map(|c| c.frc.sweep.jump_down_omega)
                .collect();
            let all = |v: &[Option<f64>]| v.iter().copied().collect::<Option<Vec<f64>>>();
            let v = match (all(&ju), all(&jd)) {
                (Some(u), Some(d)) => Verdict::of(decreasing(&u) && decreasing(&d)),
                _ => Verdict::NotComparable,
            };
            let show = |v: &[Option<f64>]| {
                v.iter()
                    .map(|x| fmt_opt(*x, 3))
                    .collect::<Vec<_>>()
                    .join(", ")
            };
            out.push(Finding::new(
                "Fig. 9",
                "the jump-up and jump-down frequencies fall as speed rises",
                t,
                v,
                format!(
                    "σ = 0.4 µm, {} km/h: jump up {}, jump down {}",
                    fmt_list(&speeds, 0),
                    show(&ju),
                    show(&jd)
                ),
            ));
        }
        out
    }

    fn tables(&self, ctx: &TableContext) -> Result<Vec<CsvFile>, wheelrail_results::OutputError> {
        Ok(vec![jump_csv("fig09_jumps.csv", &self.cases, ctx)?])
    }

    fn section(&self) -> String {
        format!(
            "## Fig. 9 — frequency response by speed (`fig09_frc_speed_track_a.svg`, `_track_b`, `_track_c`; `fig09_jumps.csv`)\n\n{}\n\n{JUMP_HEADER}{}",
            self.method,
            jump_rows(&self.cases)
        )
    }
}
