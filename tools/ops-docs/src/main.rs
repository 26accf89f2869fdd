//! `ops-docs`: the operation counts of the generated code of every robot in `robots/`
//! (`denavit_codegen::op_counts`, what `denavit ops` prints), written between the
//! markers `<!-- ops:begin -->` and `<!-- ops:end -->` of `docs/ops.md` (one table per
//! robot, every function and column) and of `README.md` (one compact table). The one
//! way to refresh them, run in the workspace:
//!
//!     cargo run -p denavit-ops-docs
//!
//! `--check` writes nothing and fails when a file is stale; the test of this package
//! does the same, so a change of the counts without a refresh fails `cargo test`.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use denavit_codegen::OpCounts;
use denavit_runtime::DhTable;

/// The command that refreshes the files, for messages.
const COMMAND: &str = "cargo run -p denavit-ops-docs";
const BEGIN: &str = "<!-- ops:begin -->";
const END: &str = "<!-- ops:end -->";
/// The functions of the README's compact table.
const README_FUNCTIONS: [&str; 4] = ["fk", "jacobian", "mass_matrix", "inverse_dynamics"];

/// One robot: its file name, its table and the counts of each generated function.
struct Robot {
    file: String,
    table: DhTable,
    counts: Vec<(&'static str, OpCounts)>,
}

/// The robots of `dir`, by file name.
fn robots(dir: &Path) -> Result<Vec<Robot>, String> {
    let entries = std::fs::read_dir(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let mut paths = Vec::new();
    for entry in entries {
        let path = entry.map_err(|e| format!("{}: {e}", dir.display()))?.path();
        if path.extension().is_some_and(|x| x == "toml") {
            paths.push(path);
        }
    }
    paths.sort();
    paths
        .into_iter()
        .map(|path| {
            let table = DhTable::from_path(&path).map_err(|e| e.to_string())?;
            let counts = denavit_codegen::op_counts(&table).map_err(|e| format!("{}: {e}", path.display()))?;
            let file = path.file_name().map(|f| f.to_string_lossy().into_owned()).unwrap_or_default();
            Ok(Robot { file, table, counts })
        })
        .collect()
}

/// docs/ops.md's block: per robot a heading and the columns of `denavit ops`.
fn ops_block(robots: &[Robot]) -> String {
    let mut out = String::new();
    for r in robots {
        let _ = write!(
            out,
            "\n### {}: {}\n\n| function | add | mul | neg | div | sqrt | sin_cos | atan2 |\n|---|---:|---:|---:|---:|---:|---:|---:|\n",
            r.file, r.table.name
        );
        for (name, c) in &r.counts {
            let _ = writeln!(
                out,
                "| `{name}` | {} | {} | {} | {} | {} | {} | {} |",
                c.add, c.mul, c.neg, c.div, c.sqrt, c.sin_cos, c.atan2
            );
        }
    }
    out + "\n"
}

/// README.md's block: mul / add / sin_cos of [`README_FUNCTIONS`] per robot, `–` where
/// the robot has no such function.
fn readme_block(robots: &[Robot]) -> String {
    let mut out = format!("\n| robot | {} |\n|---|", README_FUNCTIONS.join(" | "));
    out += &"---:|".repeat(README_FUNCTIONS.len());
    for r in robots {
        let _ = write!(out, "\n| {} |", r.table.name);
        for f in README_FUNCTIONS {
            let cell = match r.counts.iter().find(|(name, _)| *name == f) {
                Some((_, c)) => format!("{} / {} / {}", c.mul, c.add, c.sin_cos),
                None => "–".to_owned(),
            };
            let _ = write!(out, " {cell} |");
        }
    }
    out + "\n\n"
}

/// `text` with what lies between the markers replaced by `block`.
fn replace_block(text: &str, block: &str) -> Option<String> {
    let start = text.find(BEGIN)? + BEGIN.len();
    let end = start + text[start..].find(END)?;
    Some(format!("{}{block}{}", &text[..start], &text[end..]))
}

/// A file with a block of counts: its text now and as it should be.
struct Doc {
    /// The path relative to the workspace root.
    name: &'static str,
    path: PathBuf,
    text: String,
    fresh: String,
}

/// `docs/ops.md` and `README.md` under `root`, with their fresh blocks.
fn regenerate(root: &Path) -> Result<Vec<Doc>, String> {
    let robots = robots(&root.join("robots"))?;
    let blocks = [("docs/ops.md", ops_block(&robots)), ("README.md", readme_block(&robots))];
    blocks
        .into_iter()
        .map(|(name, block)| {
            let path = root.join(name);
            let text = std::fs::read_to_string(&path).map_err(|e| format!("{name}: {e}"))?;
            let fresh = replace_block(&text, &block).ok_or_else(|| format!("{name}: no `{BEGIN}` … `{END}` block"))?;
            Ok(Doc { name, path, text, fresh })
        })
        .collect()
}

/// The workspace root, two levels above this package's manifest.
fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// Writes the stale files, or with `check` only names them and fails.
fn run(check: bool) -> Result<(), String> {
    let stale: Vec<Doc> = regenerate(&root())?.into_iter().filter(|d| d.text != d.fresh).collect();
    for doc in &stale {
        match check {
            true => eprintln!("{} is stale; run `{COMMAND}`", doc.name),
            false => {
                std::fs::write(&doc.path, &doc.fresh).map_err(|e| format!("{}: {e}", doc.name))?;
                eprintln!("wrote {}", doc.name);
            }
        }
    }
    match check && !stale.is_empty() {
        true => Err("operation counts are stale".to_owned()),
        false => Ok(()),
    }
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.as_slice() {
        [] => run(false),
        [flag] if flag == "--check" => run(true),
        _ => Err("usage: ops-docs [--check]".to_owned()),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("ops-docs: {e}");
            ExitCode::FAILURE
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn docs_ops_md_and_the_readme_hold_the_current_counts() {
        for doc in regenerate(&root()).unwrap() {
            assert!(doc.text == doc.fresh, "{} is stale: run `{COMMAND}` and commit the result", doc.name);
        }
    }

    #[test]
    fn only_the_marked_block_is_replaced() {
        let text = format!("a\n{BEGIN}\nold\n{END}\nb\n");
        assert_eq!(replace_block(&text, "\nnew\n").unwrap(), format!("a\n{BEGIN}\nnew\n{END}\nb\n"));
        assert_eq!(replace_block("no markers", "x"), None);
    }
}
