//! The two-grid Newton–Krylov direction against the dense LU path: the same discrete solution.

use wheelrail_ehl::{LinearSolver, SteadySettings, SteadySolution, solve_steady};

use crate::common::{problem, rel, settings};

fn with(linear: LinearSolver, nodes: usize) -> SteadySettings {
    SteadySettings {
        linear,
        ..settings(nodes)
    }
}

/// Both paths stop where max |φ| and the load residual are at most the Newton tolerance and
/// the last step moved P by at most 100 × that tolerance: the two discrete solutions may then
/// differ by about that step, so films, peak pressure and approach are compared to
/// 100 × tolerance (relative; H00 absolute, it is of order one). The two-grid solve must have
/// used GMRES on the finest level, without falling back to the dense path.
#[test]
fn two_grid_path_gives_the_dense_solution() {
    for (m, l) in [(16.0, 6.0), (11.0, 15.0), (200.0, 10.0), (2.0, 3.0)] {
        let problem = problem(m, l);
        let dense = solve_steady(&problem, &with(LinearSolver::Dense, 1001)).expect("converges");
        let krylov =
            solve_steady(&problem, &with(LinearSolver::default(), 1001)).expect("converges");
        let tol = 100.0 * krylov.settings.newton.tolerance;
        let fine = |s: &SteadySolution| *s.diagnostics.levels.last().expect("levels");
        assert_eq!(fine(&dense).newton.krylov_iterations, 0);
        assert!(
            fine(&krylov).newton.krylov_iterations > 0,
            "M = {m}, L = {l}"
        );
        assert!(
            krylov.diagnostics.levels.iter().all(|v| !v.krylov_fallback),
            "M = {m}, L = {l}"
        );
        let r = fine(&krylov).newton.krylov_residual;
        assert!(r > 0.0 && r <= 1e-3, "GMRES residual {r}");
        for (name, a, b) in [
            ("central film", krylov.central_film, dense.central_film),
            ("minimum film", krylov.minimum_film, dense.minimum_film),
            ("peak pressure", krylov.peak_pressure, dense.peak_pressure),
        ] {
            assert!(rel(a, b) <= tol, "M = {m}, L = {l}: {name} {a} against {b}");
        }
        assert!((krylov.h00 - dense.h00).abs() <= tol, "M = {m}, L = {l}");
    }
}
