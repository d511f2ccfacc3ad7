//! The studies' command line: `demo` (the paper's studies through the packed FMUs) and
//! `linearize` (the plant's linear model). `cargo fmu demo` and `cargo fmu linearize` build the
//! FMUs and run this binary; it can be run directly too
//! (`cargo run --release -p flexible-link-studies -- demo --fmu target/fmu/FlexibleLinkPiezo.fmu`).

use clap::{Parser, Subcommand};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// Run the paper's studies through the packed FMUs, or write the plant's linear model.
#[derive(Parser, Debug)]
#[command(name = "flexible-link-studies", version)]
struct Cli {
    #[command(subcommand)]
    command: Commands,
}

#[derive(Subcommand, Debug)]
enum Commands {
    /// Run the studies on a packed plant (the controller's and the motion FMU's archives beside
    /// it) and write CSV files, PNG plots, report.md and results.json.
    ///
    /// The plots' font: DEMO_FONT names a TrueType file (default: Debian's fonts-dejavu-core
    /// DejaVuSans.ttf).
    Demo {
        /// The plant's packed archive, FlexibleLinkPiezo.fmu.
        #[arg(long, value_name = "PATH")]
        fmu: PathBuf,
        /// Write the results to DIR (its contents are replaced; default <target>/demo).
        #[arg(long, value_name = "DIR")]
        out: Option<PathBuf>,
    },
    /// Write the plant's exact linear model (`linearize --help` for its options).
    #[command(disable_help_flag = true)]
    Linearize {
        /// The options of `linearize`.
        #[arg(trailing_var_arg = true, allow_hyphen_values = true)]
        args: Vec<String>,
    },
}

/// Cargo's target directory: `CARGO_TARGET_DIR` (which `cargo fmu` sets for this binary), else
/// the workspace's `target/`.
fn target_dir() -> PathBuf {
    match std::env::var_os("CARGO_TARGET_DIR") {
        Some(d) if !d.is_empty() => PathBuf::from(d),
        _ => Path::new(env!("CARGO_MANIFEST_DIR")).join("../../target"),
    }
}

fn main() -> ExitCode {
    let result = match Cli::parse().command {
        Commands::Demo { fmu, out } => {
            flexible_link_studies::demo(&fmu, &out.unwrap_or_else(|| target_dir().join("demo")))
        }
        Commands::Linearize { args } => {
            // Parsed as `cargo fmu linearize`, the name users run it by: `--help` prints on
            // stdout and exits 0, a bad option prints clap's usage message and exits 2.
            if let Err(e) = flexible_link_studies::linearize::command()
                .bin_name("cargo fmu linearize")
                .no_binary_name(true)
                .try_get_matches_from(&args)
            {
                e.exit();
            }
            flexible_link_studies::linearize::run(&args, &target_dir())
        }
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("flexible-link-studies: error: {e}");
            ExitCode::FAILURE
        }
    }
}
