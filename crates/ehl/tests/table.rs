//! The committed table: size, reproducibility, exactness at the nodes, smoothness, errors.

use wheelrail_ehl::{EhlError, Table, TableSettings, table::table_point};

use crate::common::rel;

#[test]
fn builtin_table_is_small_and_consistent() {
    let text = include_str!("../data/approach_table.json");
    assert!(text.len() < 1_000_000);
    let t = Table::builtin().expect("committed table parses");
    assert_eq!(t.crate_version, env!("CARGO_PKG_VERSION"));
    assert_eq!(t.settings, TableSettings::default());
    assert_eq!(
        t.approach_storage.len(),
        t.grid.m.len() * t.grid.l.len() * t.grid.omega.len()
    );
}

/// Regenerating entries reproduces the committed numbers. The solver is deterministic; the
/// tolerance 1e-6 (relative to K′) allows for a different floating-point summation order of
/// another BLAS path or CPU, far below the table's interpolation error.
#[test]
fn regenerated_entries_match_the_committed_file() {
    let t = Table::builtin().expect("parses");
    let (nl, no) = (t.grid.l.len(), t.grid.omega.len());
    for (i, j) in [(6, 3), (9, 1)] {
        let (m, l) = (t.grid.m[i], t.grid.l[j]);
        let (s, c, k0, _) = table_point(m, l, &t.grid.omega, &t.settings.steady).expect("solves");
        let base = (i * nl + j) * no;
        for k in 0..no {
            let ks = t.approach_storage[base + k];
            assert!(rel(s[k], ks) < 1e-6, "M {m} L {l}: {} vs {ks}", s[k]);
            assert!((c[k] - t.approach_loss[base + k]).abs() < 1e-6 * ks);
        }
        assert!(rel(k0, t.static_stiffness[i * nl + j]) < 1e-6);
    }
}

#[test]
fn evaluation_is_exact_at_nodes_and_smooth_between() {
    let t = Table::builtin().expect("parses");
    let (nl, no) = (t.grid.l.len(), t.grid.omega.len());
    let (i, j, k) = (7, 4, 5);
    let v = t
        .evaluate(t.grid.m[i], t.grid.l[j], t.grid.omega[k])
        .expect("inside");
    let idx = (i * nl + j) * no + k;
    assert!(rel(v.storage, t.approach_storage[idx]) < 1e-12);
    assert!((v.loss - t.approach_loss[idx]).abs() < 1e-10 * v.storage);
    // a 40-point characteristic (M ∝ load over a factor 30, as MODEL.md §4.1): the second
    // differences of ln K′ in ln M must scale like h² (C¹ and piecewise C², no kinks);
    // a kink would make them scale like h
    let curve = |n: usize| -> Vec<f64> {
        (0..n)
            .map(|q| {
                let m = 8.0 * 30f64.powf(q as f64 / (n - 1) as f64);
                t.evaluate(m, 6.0, 0.3).expect("inside").storage.ln()
            })
            .collect()
    };
    let max_second = |v: &[f64]| {
        v.windows(3)
            .map(|w| (w[0] - 2.0 * w[1] + w[2]).abs())
            .fold(0.0, f64::max)
    };
    let (coarse, fine) = (max_second(&curve(40)), max_second(&curve(157)));
    // h shrinks 4×: h² gives 16×, a kink 4×
    assert!(
        fine < coarse / 8.0,
        "second differences {coarse:e} → {fine:e}"
    );
}

#[test]
fn outside_the_grid_is_an_error_and_small_m_follows_the_squeeze_limit() {
    let t = Table::builtin().expect("parses");
    let (m0, m_max) = (t.grid.m[0], *t.grid.m.last().expect("non-empty"));
    assert!(matches!(
        t.evaluate(m_max * 1.01, 5.0, 1.0),
        Err(EhlError::OutsideTable {
            coordinate: "M",
            ..
        })
    ));
    assert!(matches!(
        t.evaluate(10.0, 25.0, 1.0),
        Err(EhlError::OutsideTable {
            coordinate: "L",
            ..
        })
    ));
    assert!(matches!(
        t.evaluate(10.0, 5.0, 1e-3),
        Err(EhlError::OutsideTable {
            coordinate: "Omega",
            ..
        })
    ));
    // continuous at M0, K ∝ M² with Ω M0/M below it, and the damping c ∝ K″/Ω falls with M
    let at = t.evaluate(m0, 2.0, 0.5).expect("inside");
    let just = t.evaluate(m0 * (1.0 - 1e-9), 2.0, 0.5).expect("rule");
    assert!(just.below_grid && rel(just.storage, at.storage) < 1e-6);
    let half = t.evaluate(0.5 * m0, 2.0, 0.25).expect("rule");
    assert!(rel(half.storage, 0.25 * at.storage) < 1e-12);
    let c = |m: f64| t.evaluate(m, 2.0, 1.0).expect("ok").loss;
    assert!(c(0.01 * m0) < c(0.1 * m0) && c(0.1 * m0) < c(m0));
}
