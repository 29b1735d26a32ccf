//! Exit paths and output helpers shared by the subcommands.

use std::io::Write;
use std::process::ExitCode;

use wheelrail_sweep::SweepError;

/// A failure of a subcommand: either invalid input (exit 2) or a failed computation (exit 1).
#[derive(Debug)]
pub enum Failure {
    /// A flag or file value is invalid.
    Input(String),
    /// The computation failed.
    Compute(String),
}

impl Failure {
    /// Classifies a library error, naming the flag for scenario keys.
    pub fn from_sweep(e: &SweepError) -> Self {
        match e {
            SweepError::InvalidScenario { key, value, reason } => {
                Failure::Input(format!("{} {value}: {reason}", crate::args::flag_of(key)))
            }
            SweepError::MissingScenarioValue { key, reason } => Failure::Input(format!(
                "{} is required: {reason}",
                crate::args::flag_of(key)
            )),
            SweepError::Dynamics(wheelrail_dynamics::DynamicsError::InvalidInput {
                field,
                value,
                reason,
            }) => Failure::Input(format!("{} {value}: {reason}", crate::args::flag_of(field))),
            SweepError::Dynamics(wheelrail_dynamics::DynamicsError::InvalidCount {
                field,
                value,
                reason,
            }) => Failure::Input(format!("{} {value}: {reason}", crate::args::flag_of(field))),
            SweepError::Dynamics(wheelrail_dynamics::DynamicsError::HarmonicBalance {
                reason: wheelrail_dynamics::HbFailure::NoFold,
                force,
                ..
            }) => Failure::Compute(format!(
                "no fold on the harmonic-balance branch at F = {force:e}: the response is \
                 single-valued up to there, so there is no cusp below it; raise --force-max"
            )),
            other => Failure::Compute(one_line(&other.to_string())),
        }
    }
}

impl From<SweepError> for Failure {
    fn from(e: SweepError) -> Self {
        Failure::from_sweep(&e)
    }
}

fn one_line(s: &str) -> String {
    s.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// Prints the one-line message and returns the exit status.
pub fn failure(f: &Failure) -> ExitCode {
    let (msg, code) = match f {
        Failure::Input(m) => (m, 2),
        Failure::Compute(m) => (m, 1),
    };
    eprintln!("error: {}", one_line(msg));
    ExitCode::from(code)
}

/// clap's own errors: help and version print normally; usage errors become one line.
pub fn clap_error(e: clap::Error) -> ExitCode {
    use clap::error::ErrorKind;
    match e.kind() {
        ErrorKind::DisplayHelp
        | ErrorKind::DisplayVersion
        | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => {
            let _ = e.print();
            if e.kind() == ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand {
                ExitCode::from(2)
            } else {
                ExitCode::SUCCESS
            }
        }
        _ => {
            // clap's message runs over several lines (the conflicting flag on the next line, a
            // tip, the usage); keep the message proper and put it on one line
            let rendered = e.render().to_string();
            let message: Vec<&str> = rendered
                .lines()
                .map(str::trim)
                .take_while(|l| !l.starts_with("Usage:") && !l.starts_with("For more information"))
                .filter(|l| !l.is_empty() && !l.starts_with("tip:"))
                .collect();
            let joined = one_line(&message.join(" "));
            let msg = joined.strip_prefix("error: ").unwrap_or(&joined);
            eprintln!("error: {msg}");
            ExitCode::from(2)
        }
    }
}

/// Writes `value` as one JSON object on stdout.
pub fn print_json<T: serde::Serialize>(value: &T) -> Result<(), Failure> {
    let text = serde_json::to_string_pretty(value)
        .map_err(|e| Failure::Compute(format!("cannot serialise the result: {e}")))?;
    let mut out = std::io::stdout().lock();
    writeln!(out, "{text}").map_err(|e| Failure::Compute(format!("cannot write stdout: {e}")))
}
