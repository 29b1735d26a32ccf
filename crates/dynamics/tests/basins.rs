//! Basins of attraction (issue 14).

use std::time::Instant;

use wheelrail_dynamics::*;

use crate::common::SIGMA04;

#[test]
#[ignore]
fn explore() {
    let model = TaylorModel::new(SIGMA04.params());
    for omega in [0.85, 0.93, 1.0] {
        let t = Instant::now();
        let r = basins(&model, SIGMA04.force, omega, Sampling::Sobol { samples: 512, seed: 1 }, None, &BasinSettings::default());
        match r {
            Ok(r) => {
                println!("omega {omega}: {:.3}s", t.elapsed().as_secs_f64());
                for (a, f) in r.attractors.iter().zip(&r.fractions) {
                    println!("  {:?} s1 {} stable {} rho {} r {} hb {:?} it {} frac {:?}", a.poincare, a.s1, a.stable, a.contraction, a.capture_radius, a.hb_poincare, a.refine_iterations, f);
                }
                println!("  box {:?} loss {:?} unres {:?} diag {:?}", r.sample_box, r.contact_loss, r.unresolved, r.diagnostics);
                println!("  kick {:?}", r.smallest_kick);
            }
            Err(e) => println!("omega {omega}: {e}"),
        }
    }
}
