//! Shared helpers and the tolerances of the tests, each with its reason.

use wheelrail_ehl::{GridSettings, ModelOptions, Problem, SteadySettings};

/// Settings with `nodes` nodes and the default domain rule.
pub fn settings(nodes: usize) -> SteadySettings {
    SteadySettings {
        grid: GridSettings {
            nodes,
            ..GridSettings::default()
        },
        ..SteadySettings::default()
    }
}

/// The default (Barus, incompressible, elastic) problem.
pub fn problem(m: f64, l: f64) -> Problem {
    Problem::new(m, l, ModelOptions::default()).expect("valid (M, L)")
}

/// Relative difference |a − b|/|b|.
pub fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// Composite Simpson rule of `f` on [a, b] with `n` (even) panels.
pub fn simpson(f: impl Fn(f64) -> f64, a: f64, b: f64, n: usize) -> f64 {
    let h = (b - a) / n as f64;
    let mut s = f(a) + f(b);
    for i in 1..n {
        let w = if i % 2 == 1 { 4.0 } else { 2.0 };
        s += w * f(a + i as f64 * h);
    }
    s * h / 3.0
}
