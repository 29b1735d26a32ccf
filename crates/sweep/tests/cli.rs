//! The `wheelrail` command line: output formats, exit statuses, one-line errors.
use std::process::{Command, Output};

fn wheelrail(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_wheelrail"))
        .args(args)
        .output()
        .expect("the wheelrail binary runs")
}

fn stdout(o: &Output) -> String {
    String::from_utf8(o.stdout.clone()).expect("utf-8 stdout")
}

fn stderr(o: &Output) -> String {
    String::from_utf8(o.stderr.clone()).expect("utf-8 stderr")
}

/// Asserts a usage failure: status 2, nothing on stdout, exactly one line on stderr that names
/// `flag` and contains `reason`, and no panic or backtrace.
fn assert_input_error(args: &[&str], flag: &str, reason: &str) {
    let o = wheelrail(args);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
    assert!(o.stdout.is_empty(), "{args:?} wrote to stdout");
    assert_eq!(
        err.trim_end().lines().count(),
        1,
        "{args:?}: not one line: {err}"
    );
    assert!(err.starts_with("error: "), "{err}");
    assert!(err.contains(flag), "{args:?}: {err} does not name {flag}");
    assert!(
        err.contains(reason),
        "{args:?}: {err} does not say {reason}"
    );
    assert!(
        !err.contains("panicked") && !err.contains("backtrace"),
        "{err}"
    );
}

#[test]
fn loadshare_json_is_one_object_with_the_documented_keys() {
    let o = wheelrail(&["loadshare", "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("one JSON value");
    let obj = v.as_object().expect("a JSON object");
    for key in [
        "gamma1",
        "gamma2",
        "fluid_load_ratio",
        "asperity_load_ratio",
        "film_thickness_m",
        "iterations",
    ] {
        assert!(obj.contains_key(key), "missing {key}");
    }
    let fl = obj["fluid_load_ratio"].as_f64().unwrap();
    let fa = obj["asperity_load_ratio"].as_f64().unwrap();
    assert!((fl + fa - 1.0).abs() < 1e-15);
    // the default load is W_s = (413 + 14000) · 9.81 N (MODEL.md §1)
    assert!((obj["load_n"].as_f64().unwrap() - 141_391.53).abs() < 1e-6);
}

#[test]
fn loadshare_full_film_gives_null_gamma2() {
    let o = wheelrail(&[
        "loadshare",
        "--json",
        "--medium",
        "oil",
        "--sigma-um",
        "0.1",
        "--speed-kmh",
        "300",
        "--load-kn",
        "1",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert!(v["gamma2"].is_null());
    assert_eq!(v["fluid_load_ratio"].as_f64(), Some(1.0));
}

#[test]
fn loadshare_human_output_names_quantities_with_units() {
    let o = wheelrail(&["loadshare", "--sigma-um", "0.3", "--medium", "leaf-juice"]);
    assert!(o.status.success());
    let text = stdout(&o);
    for needle in [
        "liquid load ratio",
        "asperity load ratio",
        "film thickness",
        " um",
        "kN",
    ] {
        assert!(text.contains(needle), "missing {needle:?} in\n{text}");
    }
}

#[test]
fn invalid_input_is_one_line_naming_the_flag() {
    assert_input_error(
        &["loadshare", "--sigma-um", "-1"],
        "--sigma-um",
        "must be positive",
    );
    assert_input_error(
        &["loadshare", "--speed-kmh", "0"],
        "--speed-kmh",
        "must be positive",
    );
    assert_input_error(
        &["loadshare", "--load-kn", "nan"],
        "--load-kn",
        "must be finite",
    );
    assert_input_error(
        &["loadshare", "--load-kn", "inf"],
        "--load-kn",
        "must be finite",
    );
    assert_input_error(
        &["loadshare", "--medium", "juice"],
        "--medium",
        "unknown medium",
    );
    // η β σ = 1e10 · 20e-6 · 0.05e-6 = 0.01 < 0.019279: σ_s imaginary (MODEL.md §2.2)
    assert_input_error(
        &["loadshare", "--sigma-um", "0.05"],
        "--sigma-um",
        "imaginary",
    );
    assert_input_error(
        &["loadshare", "--speed-kmh", "fast"],
        "--speed-kmh",
        "invalid",
    );
    assert_input_error(
        &["loadshare", "--no-such-flag"],
        "--no-such-flag",
        "unexpected",
    );
    assert_input_error(
        &["loadshare", "--asperity-radius-um", "-3"],
        "--asperity-radius-um",
        "must be positive",
    );
}

#[test]
fn help_explains_every_flag_with_unit_and_default() {
    let o = wheelrail(&["loadshare", "--help"]);
    assert!(o.status.success());
    let text = stdout(&o);
    for (flag, unit, default) in [
        ("--sigma-um", "µm", "[default: 0.4]"),
        ("--speed-kmh", "km/h", "[default: 200"),
        ("--medium", "water", "[default: water]"),
        ("--load-kn", "kN", "W_s"),
        ("--contact-length-m", ", m", "[default: 0.015]"),
    ] {
        let line_start = text.find(flag).unwrap_or_else(|| panic!("{flag} missing"));
        let block: String = text[line_start..].lines().take(2).collect();
        assert!(block.contains(unit), "{flag}: no unit {unit} in {block}");
        assert!(
            block.contains(default),
            "{flag}: no default {default} in {block}"
        );
    }
}

#[test]
fn characterize_json_has_the_documented_keys() {
    let o = wheelrail(&["characterize", "--json", "--damping", "solid-only"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("one JSON value");
    for key in [
        "z0_m",
        "stiffness_fit",
        "damping_fit",
        "static_deflection_m",
        "contact_stiffness_n_per_m",
        "natural_frequency_rad_s",
        "zeta1",
        "zeta2",
        "force_amplitude",
        "curve",
    ] {
        assert!(v.get(key).is_some(), "missing {key}");
    }
    for key in ["k", "alpha", "r_squared", "std_errors"] {
        assert!(v["stiffness_fit"].get(key).is_some(), "stiffness_fit.{key}");
    }
    for key in ["c", "n", "b", "r_squared"] {
        assert!(v["damping_fit"].get(key).is_some(), "damping_fit.{key}");
    }
    let curve = v["curve"].as_array().unwrap();
    assert_eq!(curve.len(), 40);
    for key in [
        "deflection_m",
        "force_n",
        "damping_n_s_per_m",
        "film_thickness_m",
        "fluid_load_ratio",
    ] {
        assert!(curve[0].get(key).is_some(), "curve[].{key}");
    }
    assert!(v["zeta1"].is_number() && v["zeta2"].is_number());
}

#[test]
fn characterize_paper_damping_reports_the_unfittable_curve() {
    let o = wheelrail(&["characterize", "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["damping_model"], "paper");
    assert!(v["damping_fit"].is_null());
    assert!(v["damping_fit_error"].as_str().unwrap().contains("bound"));
    assert!(v["zeta1"].is_null() && v["natural_frequency_rad_s"].is_number());
}

#[test]
fn characterize_given_damping_and_its_errors() {
    let o = wheelrail(&[
        "characterize",
        "--json",
        "--damping",
        "given",
        "--c",
        "9.171e4",
        "--n",
        "-0.2204",
        "--b",
        "-2.263e6",
        "--excitation-ratio",
        "2",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["damping_fit"]["source"], "given");
    assert_eq!(v["damping_fit"]["n"].as_f64(), Some(-0.2204));
    assert_eq!(v["excitation_ratio"].as_f64(), Some(2.0));
    assert_input_error(
        &["characterize", "--damping", "given", "--c", "1"],
        "--n",
        "required",
    );
    assert_input_error(&["characterize", "--c", "1"], "--c", "given damping model");
    assert_input_error(
        &["characterize", "--damping", "viscous"],
        "--damping",
        "unknown damping",
    );
    assert_input_error(
        &[
            "characterize",
            "--window-low-factor",
            "3",
            "--window-high-factor",
            "1",
        ],
        "--window-low-factor",
        "inverted",
    );
    assert_input_error(
        &["characterize", "--curve-points", "2"],
        "--curve-points",
        "at least 4",
    );
    assert_input_error(
        &["characterize", "--excitation-ratio", "-1"],
        "--excitation-ratio",
        "non-negative",
    );
}
