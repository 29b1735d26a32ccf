//! The shared checks inside a user's own constructor: each failure names the field, the value and
//! the reason, and wraps into the user's error type.
//!
//! `cargo run --release -p wheelrail-validate --example own_checks`
//!
//! Exits with an error when a good input is refused or a bad one accepted.

use std::process::ExitCode;

use wheelrail_validate::{InvalidValue, at_most, poisson_ratio, positive};

/// A user's material, valid by construction.
#[derive(Debug)]
struct Material {
    youngs_modulus_pa: f64,
    poisson_ratio: f64,
}

impl Material {
    fn new(youngs_modulus_pa: f64, nu: f64) -> Result<Self, InvalidValue> {
        Ok(Material {
            youngs_modulus_pa: positive("youngs_modulus_pa", youngs_modulus_pa)?,
            poisson_ratio: poisson_ratio("poisson_ratio", nu)?,
        })
    }
}

fn main() -> ExitCode {
    let mut ok = true;
    match Material::new(2.06e11, 0.3) {
        Ok(m) => println!(
            "accepted: {m:?} (E = {} Pa, ν = {})",
            m.youngs_modulus_pa, m.poisson_ratio
        ),
        Err(e) => {
            eprintln!("FAILED: steel refused: {e}");
            ok = false;
        }
    }
    for (e, nu) in [
        (-1.0, 0.3),
        (f64::NAN, 0.3),
        (2.06e11, 0.5),
        (2.06e11, -0.1),
    ] {
        match Material::new(e, nu) {
            Err(err) => println!("refused: {err}"),
            Ok(m) => {
                eprintln!("FAILED: accepted {m:?}");
                ok = false;
            }
        }
    }
    match at_most("points", 20_000, 10_000, "at most 10000 points") {
        Err(err) => println!("refused: {err}"),
        Ok(_) => ok = false,
    }
    if ok {
        println!("\nall checks passed");
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    }
}
