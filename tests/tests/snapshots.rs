//! Regression snapshots (insta) of the reproduction's tables and of a few runs. Floats are
//! rounded to six significant digits before the snapshot (`wheelrail_tests::rounded`; insta's
//! deep-selector dynamic redaction did not reach nested numbers); integer statistics are inline.
//!
//! These are regression tests, not accuracy tests: the accuracy of each piece is tested against
//! named references in its crate. A snapshot that changes says the numbers moved; review the
//! diff (`cargo insta review`, or rerun with `INSTA_UPDATE=always` and read `git diff`).
use serde_json::{Value, json};
use wheelrail_sweep::paper::{self, Published, ReproduceSettings};
use wheelrail_sweep::{DampingName, DynamicsSpec, Scenario, frequency_response};
use wheelrail_tests::{pick, rounded, rounded_json};

fn quick_tables() -> (Published, paper::Tables) {
    let settings = ReproduceSettings { quick: true };
    let published = Published::load().expect("the transcription parses");
    let base = paper::base_scenario(settings);
    let tables = paper::tables(settings, &base, &published).expect("the tables compute");
    (published, tables)
}

#[test]
fn fig04_load_sharing_table() {
    let (_, t) = quick_tables();
    let rows: Vec<Value> = t
        .fig4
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
    let iterations: Vec<u64> = t.fig4.iter().map(|r| r.share.iterations).collect();
    insta::assert_snapshot!(format!("{iterations:?}"), @"[16, 17, 17, 17, 17, 17, 13, 16, 15, 17, 16, 17, 13, 13, 15, 15, 12, 16, 12, 13, 12, 13, 14, 17]");
}

#[test]
fn tables_2_and_3_beside_the_paper() {
    let (published, t) = quick_tables();
    let rows: Vec<Value> = published
        .cases
        .iter()
        .zip(&t.solid_only)
        .zip(&t.paper_damping)
        .map(|((c, ours), paper_model)| {
            let d = ours.damping_fit.as_ref();
            json!({
                "speed_kmh": c.speed_kmh,
                "sigma_um": c.sigma_um,
                "k": ours.stiffness_fit.k,
                "alpha": ours.stiffness_fit.alpha,
                "alpha_paper": c.alpha,
                "stiffness_r_squared": ours.stiffness_fit.r_squared,
                "c_solid_only": d.map(|d| d.c),
                "n_solid_only": d.map(|d| d.n),
                "b_solid_only": d.map(|d| d.b),
                "paper_damping_fitted": paper_model.damping_fit.is_some(),
                "static_deflection_m": ours.static_deflection_m,
                "natural_frequency_rad_s": ours.natural_frequency_rad_s,
            })
        })
        .collect();
    insta::assert_json_snapshot!("tables_2_3", rounded_json(&rows));
}

#[test]
fn regression_characterize_default_solid_only() {
    let mut s = Scenario::default();
    s.characteristic.damping = DampingName::SolidOnly;
    let r = wheelrail_sweep::characterize(&s).expect("the default scenario characterises");
    let v = serde_json::to_value(&r).expect("serialisable");
    let summary = pick(
        &v,
        &[
            "z0_m",
            "static_deflection_m",
            "natural_frequency_rad_s",
            "beta_n",
            "zeta1",
            "zeta2",
            "force_amplitude",
        ],
    );
    insta::assert_json_snapshot!(
        "characterize_default_solid_only",
        rounded(&json!({
            "summary": summary,
            "stiffness": pick(&v["stiffness_fit"], &["k", "alpha", "r_squared"]),
            "damping": pick(&v["damping_fit"], &["c", "n", "b", "r_squared"]),
        }))
    );
}

#[test]
fn regression_frc_of_the_papers_case() {
    // track A: Table 2/3 at σ = 0.4 µm, 200 km/h, F_n = 1, on a 41-point grid
    let published = Published::load().expect("the transcription parses");
    let case = published
        .case(200.0, 0.4)
        .expect("the paper's reference case");
    let osc = paper::published_oscillator(case, &Scenario::default(), 1.0).expect("§5.1");
    let spec = DynamicsSpec {
        points: 41,
        ..DynamicsSpec::default()
    };
    let r = frequency_response(&osc, &spec, "dimensionless").expect("the sweep runs");
    let s1 = |pts: &[wheelrail_dynamics::SweepPoint]| -> Vec<Value> {
        pts.iter()
            .step_by(4)
            .map(|p| json!([p.omega, p.s1]))
            .collect()
    };
    insta::assert_json_snapshot!(
        "frc_paper_case_41",
        rounded(&json!({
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
    let spec = DynamicsSpec {
        backbone_points: 6,
        z0_max: 0.5,
        ..DynamicsSpec::default()
    };
    let b = wheelrail_sweep::backbone_symmetric(4.076, 1.0, &spec).expect("the backbone runs");
    insta::assert_json_snapshot!("backbone_4_076", rounded_json(&b));
}
