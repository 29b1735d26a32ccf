//! Cost of the load-sharing solve (MODEL.md §6: ≤ 20 µs per load point; a 40-point
//! characteristic curve ≤ 2 ms), at the MODEL.md §1 defaults (σ = 0.4 µm, 200 km/h, water).
use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use wheelrail_contact::{AsperityField, RoughSurface, equivalent_modulus};
use wheelrail_lubrication::{LoadShareSettings, LubricatedContact, MediumPreset};

fn contact() -> LubricatedContact {
    let e = equivalent_modulus(2.06e11, 0.3, 2.06e11, 0.3).expect("valid moduli");
    let s = RoughSurface::new(0.4e-6, 1.0e10, 20e-6).expect("valid surface");
    let field = AsperityField::new(s, e, 0.01).expect("valid field");
    LubricatedContact::new(
        field,
        0.43,
        0.015,
        MediumPreset::Water.medium(),
        200.0 / 3.6,
    )
    .expect("valid contact")
}

fn bench(c: &mut Criterion) {
    let contact = contact();
    let settings = LoadShareSettings::default();
    let static_load = 413.0 * 9.81 + 14_000.0 * 9.81;
    // warm the tail-integral tables outside the timed loops
    black_box(contact.load_share(static_load, &settings).expect("solves"));
    c.bench_function("load_share/one solve at W_s", |b| {
        b.iter(|| contact.load_share(black_box(static_load), &settings))
    });
    // the 40-point geometric load window of MODEL.md §4.1, 0.1 W_s .. 3 W_s
    let loads: Vec<f64> = (0..40)
        .map(|i| 0.1 * static_load * 30f64.powf(i as f64 / 39.0))
        .collect();
    c.bench_function("load_share/40-point curve", |b| {
        b.iter(|| {
            loads
                .iter()
                .map(|&f| {
                    contact
                        .load_share(black_box(f), &settings)
                        .map(|s| s.film_thickness_m)
                })
                .collect::<Result<Vec<_>, _>>()
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
