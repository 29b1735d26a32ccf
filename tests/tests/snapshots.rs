//! Regression snapshots (insta) of the reproduction's tables and of a few runs. Floats are
//! rounded to six significant digits before the snapshot (`wheelrail_tests::rounded`; insta's
//! deep-selector dynamic redaction did not reach nested numbers); integer statistics are inline.
//!
//! These are regression tests, not accuracy tests: the accuracy of each piece is tested against
//! named references in its crate. A snapshot that changes says the numbers moved; review the
//! diff (`cargo insta review`, or rerun with `INSTA_UPDATE=always` and read `git diff`).
use serde_json::{Value, json};
use wheelrail_lubrication::DampingModel;
use wheelrail_paper::{Inputs, Published, ReproduceSettings, Roughness, Speed};
use wheelrail_sweep::{Problem, Scenario, frequency_response, load_share_grid};
use wheelrail_tests::rounded_json;

fn quick_inputs() -> Inputs {
    Inputs::compute(ReproduceSettings { quick: true }).expect("the shared inputs compute")
}

#[test]
fn fig04_load_sharing_table() {
    let base = wheelrail_paper::base_scenario(ReproduceSettings { quick: true });
    let speeds = [50.0, 100.0, 150.0, 200.0, 250.0, 300.0];
    let sigmas = Roughness::ALL.map(Roughness::um);
    let fig4 = load_share_grid(&base, &sigmas, &speeds).expect("the grid solves");
    let rows: Vec<Value> = fig4
        .iter()
        .map(|r| {
            json!({
                "sigma_um": r.scenario.sigma_um,
                "speed_kmh": r.scenario.speed_kmh,
                "fluid_load_ratio": r.share.fluid_load_ratio,
                "film_thickness_m": r.share.film_thickness_m,
            })
        })
        .collect();
    insta::assert_json_snapshot!("fig04_load_sharing", rounded_json(&rows));
    let iterations: Vec<u64> = fig4.iter().map(|r| r.share.iterations).collect();
    insta::assert_snapshot!(format!("{iterations:?}"), @"[16, 17, 17, 17, 17, 17, 13, 16, 15, 17, 16, 17, 13, 13, 15, 15, 12, 16, 12, 13, 12, 13, 14, 17]");
}

#[test]
fn tables_2_and_3_beside_the_paper() {
    let inputs = quick_inputs();
    let rows: Vec<Value> = inputs
        .tables
        .iter()
        .map(|t| {
            let c = &t.published;
            let fit = &t.curve.characteristic.stiffness_fit;
            let d = t.solid_only.curve.law.as_ref().ok();
            let eq = &t.curve.equilibrium;
            json!({
                "speed_kmh": c.speed.kmh(),
                "sigma_um": c.roughness.um(),
                "k": fit.k.value,
                "alpha": fit.alpha.value,
                "alpha_paper": c.alpha,
                "stiffness_r_squared": fit.quality.r_squared,
                "c_solid_only": d.map(|d| d.c),
                "n_solid_only": d.map(|d| d.n),
                "b_solid_only": d.map(|d| d.b),
                "paper_damping_fitted": t.paper_damping.as_ref().is_ok_and(|p| p.curve.law.is_ok()),
                "static_deflection_m": eq.static_deflection_m,
                "natural_frequency_rad_s": eq.natural_frequency_rad_s,
            })
        })
        .collect();
    insta::assert_json_snapshot!("tables_2_3", rounded_json(&rows));
}

#[test]
fn regression_characterize_default_solid_only() {
    let mut s = Scenario::default();
    s.characteristic.damping = DampingModel::SolidOnly;
    let p = Problem::new(&s).expect("the default scenario is valid");
    let r = wheelrail_sweep::characterize(&p).expect("the default scenario characterises");
    let eq = &r.curve.equilibrium;
    let fit = &r.curve.characteristic.stiffness_fit;
    let law = r.damping.curve.law.as_ref().expect("a solid-only law");
    let q = &law.fit.as_ref().expect("fitted").quality;
    insta::assert_json_snapshot!(
        "characterize_default_solid_only",
        rounded_json(&json!({
            "summary": {
                "z0_m": r.curve.characteristic.z0_m,
                "static_deflection_m": eq.static_deflection_m,
                "natural_frequency_rad_s": eq.natural_frequency_rad_s,
                "beta_n": eq.beta_n,
                "zeta1": r.damping.zeta1,
                "zeta2": r.damping.zeta2,
                "force_amplitude": eq.force_amplitude,
            },
            "stiffness": {
                "k": fit.k.value,
                "alpha": fit.alpha.value,
                "r_squared": fit.quality.r_squared,
            },
            "damping": {"c": law.c, "n": law.n, "b": law.b, "r_squared": q.r_squared},
        }))
    );
}

#[test]
fn regression_frc_of_the_papers_case() {
    // track A: Table 2/3 at σ = 0.4 µm, 200 km/h, F_n = 1, on a 41-point grid
    let published = Published::load().expect("the transcription parses");
    let case = published
        .case(Speed::U200, Roughness::S04)
        .expect("the paper's reference case");
    let osc = wheelrail_paper::published_oscillator(case, &Scenario::default(), 1.0).expect("§5.1");
    let mut s = Scenario::default();
    s.dynamics.points = 41;
    let plan = s.dynamics.plan().expect("valid dynamics");
    let r = frequency_response(&osc, &plan, "dimensionless").expect("the sweep runs");
    let s1 = |pts: &[wheelrail_dynamics::SweepPoint]| -> Vec<Value> {
        pts.iter()
            .step_by(4)
            .map(|p| json!([p.omega, p.s1]))
            .collect()
    };
    insta::assert_json_snapshot!(
        "frc_paper_case_41",
        rounded_json(&json!({
            "oscillator": r.oscillator,
            "jump_up_omega": r.sweep.jump_up_omega,
            "jump_down_omega": r.sweep.jump_down_omega,
            "peak_up": r.peak_up,
            "peak_down": r.peak_down,
            "up_s1": s1(&r.sweep.up),
            "down_s1": s1(&r.sweep.down),
        }))
    );
    let settled = r
        .sweep
        .up
        .iter()
        .chain(&r.sweep.down)
        .filter(|p| p.settled)
        .count();
    insta::assert_snapshot!(settled.to_string(), @"82");
}

#[test]
fn regression_backbone() {
    let mut s = Scenario::default();
    s.dynamics.backbone_points = 6;
    s.dynamics.z0_max = 0.5;
    let plan = s.dynamics.plan().expect("valid dynamics");
    let b = wheelrail_sweep::backbone_symmetric(4.076, 1.0, &plan).expect("the backbone runs");
    insta::assert_json_snapshot!("backbone_4_076", rounded_json(&b));
}
