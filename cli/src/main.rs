//! `denavit`: the generated code of a DH table file (`expand`), its operation counts
//! (`ops`), the runtime's values at a configuration (`eval`), its closed-form IK
//! family (`ik`), and a URDF chain as a table file (`urdf`).

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand};

mod eval;
mod ik;
mod ops;
mod urdf;

/// Closed-form Rust from a Denavit–Hartenberg table.
#[derive(Debug, Parser)]
#[command(name = "denavit", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Print the generated Rust for a table file, formatted.
    Expand {
        /// The table (TOML).
        table: PathBuf,
        /// Only this generated function and the `_lanes` body it runs (`--fn fk`: K(q));
        /// repeat for several.
        #[arg(long = "fn", value_name = "NAME")]
        functions: Vec<String>,
    },
    /// Print the operation counts of each generated function.
    Ops {
        /// The table (TOML).
        table: PathBuf,
        /// One JSON object keyed by function name.
        #[arg(long)]
        json: bool,
    },
    /// Print the runtime's K(q), J, with --qd J q̇, and with inertia D, C, G and τ at a
    /// configuration.
    Eval(eval::EvalArgs),
    /// Print the table's closed-form IK family and the task it solves, or why it has
    /// none (exit status 0 either way).
    Ik {
        /// The table (TOML).
        table: PathBuf,
        /// Hold this joint (by name) of a 7-joint table: the `ik_all_free` solver of
        /// `#[robot(…, ik_free = "A3")]`.
        #[arg(long, value_name = "JOINT")]
        free: Option<String>,
        /// One JSON object: `family` (null when none), `task` or `reason`.
        #[arg(long)]
        json: bool,
    },
    /// Print a URDF chain as a DH table file (TOML), warnings to stderr.
    Urdf(urdf::UrdfArgs),
}

/// Prints the warnings of the table file at `path` (bare angles in one line, lengths
/// that look like millimetres, an impossible inertia) to stderr,
/// `path:line:column: warning: …`; its errors are the command's to report.
fn warn(path: &std::path::Path) {
    if let Ok(loaded) = denavit_runtime::load::read(path) {
        denavit_runtime::load::summary(&loaded.warnings).iter().for_each(|w| eprintln!("{w}"));
    }
}

fn main() -> ExitCode {
    let command = Cli::parse().command;
    match &command {
        Command::Expand { table, .. } | Command::Ops { table, .. } | Command::Ik { table, .. } => warn(table),
        Command::Eval(args) => warn(args.table()),
        Command::Urdf(_) => {}
    }
    let result = match command {
        Command::Expand { table, functions } if functions.is_empty() => denavit_codegen::expand_file(&table).map_err(|e| e.to_string()),
        Command::Expand { table, functions } => denavit_codegen::expand_file_functions(&table, &functions).map_err(|e| e.to_string()),
        Command::Ops { table, json } => ops::run(&table, json),
        Command::Eval(args) => eval::run(&args),
        Command::Ik { table, free, json } => ik::run(&table, free.as_deref(), json),
        Command::Urdf(args) => urdf::run(&args),
    };
    match result {
        Ok(out) => {
            print!("{out}");
            ExitCode::SUCCESS
        }
        Err(message) => {
            // One `error:` line per problem: a table file reports all of its problems.
            for line in message.lines() {
                eprintln!("error: {line}");
            }
            ExitCode::FAILURE
        }
    }
}
