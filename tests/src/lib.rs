//! Helpers shared by the workspace-level integration and snapshot tests.
#![warn(missing_docs)]

use serde_json::Value;

/// Significant digits kept in snapshots: enough to catch a real change of the numerics, few
/// enough that the last-bit differences of another libm or CPU do not matter.
pub const SNAPSHOT_DIGITS: i32 = 6;

/// Rounds `x` to `digits` significant digits (insta's `rounded_redaction` rounds to decimal
/// places, which would zero a film thickness of 1e-7 m).
pub fn round_significant(x: f64, digits: i32) -> f64 {
    if x == 0.0 || !x.is_finite() {
        return x;
    }
    let scale = 10f64.powi(digits - 1 - x.abs().log10().floor() as i32);
    (x * scale).round() / scale
}

/// `v` with every float rounded to [`SNAPSHOT_DIGITS`] significant digits (integers and
/// everything else unchanged), for compact, platform-robust snapshots.
pub fn rounded(v: &Value) -> Value {
    match v {
        Value::Number(n) if n.is_f64() => n
            .as_f64()
            .map(|x| round_significant(x, SNAPSHOT_DIGITS))
            .and_then(serde_json::Number::from_f64)
            .map_or(Value::Null, Value::Number),
        Value::Array(a) => Value::Array(a.iter().map(rounded).collect()),
        Value::Object(m) => Value::Object(m.iter().map(|(k, v)| (k.clone(), rounded(v))).collect()),
        other => other.clone(),
    }
}

/// [`rounded`] of any serialisable value.
pub fn rounded_json<T: serde::Serialize>(value: &T) -> Value {
    rounded(&serde_json::to_value(value).unwrap_or(Value::Null))
}

/// The workspace root.
pub fn workspace_root() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .map_or_else(
            || std::path::PathBuf::from(".."),
            std::path::Path::to_path_buf,
        )
}

/// Keeps the keys of a JSON object that `keep` names (small snapshots).
pub fn pick(v: &Value, keep: &[&str]) -> Value {
    match v {
        Value::Object(m) => Value::Object(
            m.iter()
                .filter(|(k, _)| keep.contains(&k.as_str()))
                .map(|(k, v)| (k.clone(), v.clone()))
                .collect(),
        ),
        other => other.clone(),
    }
}
