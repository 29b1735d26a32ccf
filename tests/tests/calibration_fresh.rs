//! `crates/paper/data/calibration.json` (track C) is written by `cargo xtask calibrate`. This
//! test reruns its best start alone (the defaults and that one Halton point) and checks that the
//! same optimum comes out: the values to 1e-9 relative and the cost to 1e-9 relative. It fails
//! when the chain or the calibration would give a different track C.
use wheelrail_paper::Published;
use wheelrail_paper::calibration::{committed, compute_committed};

#[test]
fn the_committed_calibration_is_what_its_best_start_computes() {
    let c = committed().expect("the committed calibration parses");
    let published = Published::load().expect("published values");
    // start i of a calibration is the Halton point seed + i: one start after the defaults,
    // with the offset moved so that it is the committed best
    let (starts, seed) = if c.best_start == 0 {
        (1, c.seed)
    } else {
        (2, c.seed + c.best_start as u64 - 1)
    };
    let (_, fresh) = compute_committed(&published, &c.program, starts, seed).expect("calibrates");
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-9 * a.abs().max(b.abs());
    assert_eq!(fresh.params, c.params);
    for (a, b) in fresh.values.iter().zip(&c.values) {
        assert!(
            close(*a, *b),
            "calibrated {a} against the committed {b}: run `cargo xtask calibrate`"
        );
    }
    assert!(
        close(fresh.cost, c.cost),
        "cost {} against {}",
        fresh.cost,
        c.cost
    );
    assert!(close(fresh.cost_at_base, c.cost_at_base));
    assert!(c.cost <= c.cost_at_base);
}
