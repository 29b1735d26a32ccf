//! Timing of the three fits on a 40-point curve shaped like the project's data.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use wheelrail_fitting::{
    OffsetPowerLawSettings, PowerLawSettings, fit_offset_power_law, fit_power_law,
};

fn data() -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let x: Vec<f64> = (0..40)
        .map(|i| (1e-8f64.ln() + (50f64).ln() * i as f64 / 39.0).exp())
        .collect();
    // Deterministic ±3 % wiggle so the fits are not exact.
    let wiggle = |i: usize| 1.0 + 0.03 * (3.0 * i as f64).sin();
    let force = x
        .iter()
        .enumerate()
        .map(|(i, x)| 3e30 * x.powf(4.0) * wiggle(i))
        .collect();
    let damping = x
        .iter()
        .enumerate()
        .map(|(i, x)| (9e4 * x.powf(-0.6) + 1e6) * wiggle(i))
        .collect();
    (x, force, damping)
}

fn bench(c: &mut Criterion) {
    let (x, force, damping) = data();
    let refine = PowerLawSettings {
        refine_linear: true,
        ..Default::default()
    };
    c.bench_function("power_law_log_log_40", |b| {
        b.iter(|| {
            fit_power_law(
                black_box(&x),
                black_box(&force),
                &PowerLawSettings::default(),
            )
        })
    });
    c.bench_function("power_law_refined_40", |b| {
        b.iter(|| fit_power_law(black_box(&x), black_box(&force), &refine))
    });
    c.bench_function("offset_power_law_40", |b| {
        b.iter(|| {
            fit_offset_power_law(
                black_box(&x),
                black_box(&damping),
                &OffsetPowerLawSettings::default(),
            )
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
