//! Fig. 5: contact force against deflection, ours beside the paper's Table 2 law.

use wheelrail_figures::{CharacteristicCase, PublishedLaw, force_deflection_panel};
use wheelrail_plot::Figure;

use super::table2::series;
use super::{Item, ItemId};
use crate::cases::{Inputs, TableCase};
use crate::error::PaperError;

/// The computed Fig. 5.
pub struct Fig05 {
    cases: Vec<TableCase>,
}

/// Fig. 5 from the shared characterisations.
///
/// # Errors
/// None today; the signature is every item's.
pub fn compute(inputs: &Inputs) -> Result<Box<dyn Item>, PaperError> {
    Ok(Box::new(Fig05 {
        cases: inputs.tables.clone(),
    }))
}

/// The panel cases of one series, labelled by roughness or speed, with the paper's law.
pub fn panel_cases<'a>(
    cases: &'a [TableCase],
    by_speed: bool,
    labels: &'a mut Vec<String>,
    law: impl Fn(&TableCase) -> PublishedLaw,
    damping: impl Fn(&'a TableCase) -> Option<&'a wheelrail_sweep::DampingReport>,
) -> Vec<CharacteristicCase<'a>> {
    let s = series(cases, by_speed);
    *labels = s
        .iter()
        .map(|c| {
            if by_speed {
                c.published.speed.label()
            } else {
                c.published.roughness.label()
            }
        })
        .collect();
    s.into_iter()
        .zip(labels.iter())
        .map(|(c, l)| CharacteristicCase {
            label: l,
            curve: &c.curve,
            damping: damping(c),
            published: Some(law(c)),
        })
        .collect()
}

impl Item for Fig05 {
    fn id(&self) -> ItemId {
        ItemId::Fig5
    }

    fn figures(&self) -> Vec<(String, Figure)> {
        let law = |c: &TableCase| PublishedLaw {
            coefficient: c.published.k,
            exponent: c.published.alpha,
            offset: 0.0,
        };
        let (mut la, mut lb) = (Vec::new(), Vec::new());
        let a = panel_cases(&self.cases, false, &mut la, law, |_| None);
        let b = panel_cases(&self.cases, true, &mut lb, law, |_| None);
        vec![(
            "fig05_force_deflection".to_owned(),
            Figure::grid("Fig. 5 — contact force against deflection: computed (points), our fit (solid), the paper's Table 2 law (dotted)", 1, 2)
                .with_panel(force_deflection_panel("(a) roughness, 200 km/h", &a).with_note("track B points and fit; dotted: the paper's k z^α"))
                .with_panel(force_deflection_panel("(b) speed, σ = 0.4 µm", &b))
                .with_size(2000, 760),
        )]
    }

    fn section(&self) -> String {
        "## Fig. 5 — force against deflection (`fig05_force_deflection.svg`)\n\nComputed points and our fit (track B) with the paper's Table 2 law dotted over the same deflections; the numbers are in Table 2 above.\n".to_owned()
    }
}
