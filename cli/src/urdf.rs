//! `denavit urdf`: a URDF chain as a DH table file on stdout, its warnings on stderr,
//! and with `--check` the URDF evaluated directly against the table.

use std::path::PathBuf;

use clap::{Args, ValueEnum};
use denavit_runtime::load::{summary, to_toml};
use denavit_runtime::urdf::{read_checked, UrdfChain};
use denavit_runtime::Convention;

/// The chain to read and how.
#[derive(Debug, Args)]
pub(crate) struct UrdfArgs {
    /// The URDF file (run xacro first for a .xacro).
    urdf: PathBuf,
    /// The chain's last link: K(q) is its pose.
    #[arg(long, value_name = "LINK")]
    tip: String,
    /// The chain's first link, the table's world frame (default: the URDF's root link).
    #[arg(long, value_name = "LINK")]
    root: Option<String>,
    /// The rows' DH convention.
    #[arg(long, value_enum, default_value_t = ConventionArg::Standard)]
    convention: ConventionArg,
    /// Also evaluate the URDF directly (its origin transforms and joint motions
    /// multiplied out) against the table's K(q) at 1000 random q, and print the worst
    /// difference to stderr; exit with failure above 1e-9.
    #[arg(long)]
    check: bool,
}

#[derive(Clone, Copy, Debug, ValueEnum)]
enum ConventionArg {
    Standard,
    Modified,
}

/// The samples of `--check`.
const CHECKS: usize = 1000;

/// The table file's text, or every error.
pub(crate) fn run(args: &UrdfArgs) -> Result<String, String> {
    let convention = match args.convention {
        ConventionArg::Standard => Convention::Standard,
        ConventionArg::Modified => Convention::Modified,
    };
    let chain = UrdfChain { root: args.root.as_deref(), tip: &args.tip, convention };
    let samples = if args.check { CHECKS } else { 0 };
    let (loaded, report) = read_checked(&args.urdf, &chain, samples).map_err(|e| e.to_string())?;
    summary(&loaded.warnings).iter().for_each(|w| eprintln!("{w}"));
    let header = format!(
        "{}, as a DH table (`denavit urdf`).\nq is the URDF's joint positions (same zero, same sign); K(q) is the tip link's pose in the root link's frame.",
        loaded.table.source
    );
    let text = to_toml(&loaded.table, &header, &report.rows);
    let worst = report.worst;
    if args.check {
        eprintln!("check: K(q) of the table against the URDF multiplied out at {CHECKS} random q: worst difference {worst:.1e} (rotation entries; translations relative to the arm's size)");
        if !(worst <= 1e-9) {
            return Err(format!("{}: the table does not reproduce the URDF (worst difference {worst:.1e} > 1e-9)", args.urdf.display()));
        }
    }
    Ok(text)
}
