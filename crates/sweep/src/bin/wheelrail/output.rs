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
            let rendered = e.render().to_string();
            let first = rendered
                .lines()
                .find(|l| !l.trim().is_empty())
                .unwrap_or("invalid arguments");
            let msg = first.strip_prefix("error: ").unwrap_or(first);
            eprintln!("error: {}", one_line(msg));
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
