//! Prints the load sharing over the paper's Fig. 4 grid (a quick look; `cargo xtask reproduce`
//! writes the real table).
use wheelrail_contact::{AsperityField, RoughSurface, equivalent_modulus};
use wheelrail_lubrication::{LoadShareSettings, LubricatedContact, MediumPreset};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let e = equivalent_modulus(2.06e11, 0.3, 2.06e11, 0.3)?;
    let load = 413.0 * 9.81 + 14_000.0 * 9.81;
    println!("sigma_um speed_kmh fluid_ratio asperity_ratio film_m t iterations residual");
    for sigma_um in [0.2, 0.3, 0.4, 0.5] {
        let field = AsperityField::new(RoughSurface::new(sigma_um * 1e-6, 1e10, 20e-6)?, e, 0.01)?;
        for speed_kmh in [50.0, 100.0, 150.0, 200.0, 250.0, 300.0] {
            let c = LubricatedContact::new(
                field,
                0.43,
                0.015,
                MediumPreset::Water.medium(),
                speed_kmh / 3.6,
            )?;
            let s = c.load_share(load, &LoadShareSettings::default())?;
            println!(
                "{sigma_um} {speed_kmh} {:.6} {:.6} {:.6e} {:.4} {} {:.2e}",
                s.fluid_load_ratio,
                s.asperity_load_ratio,
                s.film_thickness_m,
                s.separation,
                s.iterations,
                s.residual
            );
        }
    }
    Ok(())
}
