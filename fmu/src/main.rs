//! `cargo fmu`: builds and packs the workspace's FMUs, writes the plant's cross-check files and
//! the SSP systems, and hands the packed FMUs to the studies.
//!
//! `cargo fmu` is an alias (`.cargo/config.toml`) for `cargo run --quiet --release -p fmu --`.
//! This file is the command line only; [`build`] packs, [`crosscheck`] writes the reference run
//! through the one importer (`fmi2-importer`), [`ssp`] writes the systems. The packager knows no
//! model: `demo` and `linearize` run the `flexible-link-studies` binary ([`studies`]).

mod build;
mod crosscheck;
mod docs;
mod fmi3_run;
mod pack;
mod ssp;
mod studies;

use clap::{Parser, Subcommand};
use std::path::PathBuf;
use std::process::ExitCode;

/// Build and pack the FlexibleLinkPiezo FMUs (FMI 2.0 and FMI 3.0).
#[derive(Parser, Debug)]
#[command(name = "cargo fmu", version, after_help = ENVIRONMENT)]
struct Cli {
    #[command(subcommand)]
    command: Commands,
}

const ENVIRONMENT: &str =
    "ENVIRONMENT:\n    CARGO_TARGET_DIR  honoured as cargo does (default: <workspace>/target).";

#[derive(Subcommand, Debug)]
enum Commands {
    /// Build the FMU libraries in release and pack each FMU into target/fmu/.
    ///
    /// Runs `cargo build --release --lib` for every FMU crate and writes
    /// target/fmu/<modelIdentifier>.fmu: modelDescription.xml (verbatim),
    /// binaries/linux64/<modelIdentifier>.so and documentation/index.html. The archive is
    /// reproducible: the same inputs give the same bytes. Each FMU's FMI 3.0 archive goes to
    /// target/fmu/fmi3/<modelIdentifier>.fmu (the FMI 3.0 description generated from the same
    /// modelDescription.xml, the same library under binaries/x86_64-linux/). Beside the
    /// plant's FMU, crosscheck/fmus/2.0/cs/linux64/cargo-fmu/<version>/FlexibleLinkPiezo/ and
    /// crosscheck/fmus/3.0/cs/linux64/… get the FMI cross-check files: the .fmu, _in.csv,
    /// _ref.csv (from the packed FMU), _ref.opt; the two references must agree bit for bit.
    Build {
        /// Pack the libraries already in target/release without running cargo build.
        #[arg(long)]
        no_cargo: bool,
        /// Write the plant's FMU to PATH instead of target/fmu/FlexibleLinkPiezo.fmu (the other
        /// FMUs go beside it).
        #[arg(long, value_name = "PATH")]
        out: Option<PathBuf>,
    },
    /// Build the FMUs and run the paper's studies through them.
    ///
    /// Builds target/fmu/*.fmu (as `cargo fmu build`), then runs the `flexible-link-studies`
    /// binary on them, which opens them as an FMI master does and runs: 1 modes, 2 free
    /// vibration and FFT, 3 the 90° move, 4 P control, 5 gain study, 6 Campbell diagram,
    /// 7 controllers, 8 the paper's P-control cut, 9 the servo-driven hub
    /// (FlexibleLinkServo). Writes CSV files, PNG plots, report.md and results.json.
    ///
    /// The plots' font: DEMO_FONT names a TrueType file (default: Debian's fonts-dejavu-core
    /// DejaVuSans.ttf).
    Demo {
        /// Use this plant .fmu instead of building one (the controller's and the motion FMU's
        /// are looked for beside it).
        #[arg(long, value_name = "PATH")]
        fmu: Option<PathBuf>,
        /// Write the results to DIR instead of target/demo (its contents are replaced).
        #[arg(long, value_name = "DIR")]
        out: Option<PathBuf>,
    },
    /// Write the plant's exact linear model (A, B, C, D; discrete Phi, Gamma) as JSON and CSV
    /// with a README.md into target/linear/ (`cargo fmu linearize --help` for its options; the
    /// `flexible-link-studies` binary runs it).
    #[command(disable_help_flag = true)]
    Linearize {
        /// The options of `cargo fmu linearize` (see its --help).
        #[arg(trailing_var_arg = true, allow_hyphen_values = true)]
        args: Vec<String>,
    },
    /// Write one system of systems/ (default FlexibleLinkSystem, the closed loop) as an SSP 1.0
    /// archive over the packed FMUs; `cargo fmu build` writes every system.
    Ssp(ssp::SspArgs),
    /// Print the variables table (Markdown) generated from modelDescription.xml.
    Variables {
        /// Replace the generated table in README.md instead of printing it.
        #[arg(long)]
        write_readme: bool,
    },
}

/// `cargo fmu build`: every FMU, the plant's cross-check files, then the SSP system of the
/// packed FMUs.
fn build_command(options: &build::Options) -> Result<(), String> {
    let packed = build::build_fmus(options)?;
    let plant = packed.first().ok_or("no FMU was packed")?;
    let fmu_dir = plant.path.parent().ok_or("the FMU has no directory")?;
    let (_, rows2) = crosscheck::write_version(
        &plant.path,
        &plant.description,
        crosscheck::Version::Fmi2,
        fmu_dir,
    )?;
    // The FMI 3.0 layout beside the FMI 2.0 one, its reference run through the fmi3 functions.
    let (dir3, rows3) = crosscheck::write_version(
        &plant.fmi3_path,
        &plant.fmi3_description,
        crosscheck::Version::Fmi3,
        fmu_dir,
    )?;
    let same = rows2.len() == rows3.len()
        && rows2.iter().zip(&rows3).all(|(a, b)| {
            a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
        });
    if !same {
        return Err(format!(
            "the FMI 3.0 reference in {} differs from the FMI 2.0 one: the two archives share \
             one binary and must agree bit for bit",
            dir3.display()
        ));
    }
    println!(
        "FMI 3.0 reference equals the FMI 2.0 one bit for bit ({} rows x {} columns)",
        rows3.len(),
        rows3.first().map_or(0, Vec::len)
    );
    // The SSP names its FMUs by their model identifiers, so it is written only when they are
    // packed under those names (not for `--out`).
    if options.out.is_none() {
        ssp::write_all(&build::workspace_root(), fmu_dir)?;
    }
    Ok(())
}

/// `cargo fmu variables`: print the plant's table or put it into README.md.
fn variables_command(write_readme: bool) -> Result<(), String> {
    let root = build::workspace_root();
    let (_, md) = build::read_description(&root)?;
    let table = docs::markdown_table(&md);
    if !write_readme {
        print!("{table}");
        return Ok(());
    }
    let path = root.join("README.md");
    let readme = std::fs::read_to_string(&path)
        .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    let new = docs::readme_with_table(&readme, &table)?;
    std::fs::write(&path, new).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    println!("updated the variables table in {}", path.display());
    Ok(())
}

fn main() -> ExitCode {
    let result = match Cli::parse().command {
        Commands::Build { no_cargo, out } => {
            build_command(&build::Options { no_cargo, out }).map(|()| ExitCode::SUCCESS)
        }
        Commands::Demo { fmu, out } => studies::demo(fmu, out),
        // The studies binary parses `linearize`'s options: its `--help` exits 0, a bad option
        // exits 2 with clap's usage message, and this process exits as it did.
        Commands::Linearize { args } => studies::linearize(&args),
        Commands::Ssp(args) => {
            let root = build::workspace_root();
            ssp::run(&args, &root, &build::target_dir(&root)).map(|()| ExitCode::SUCCESS)
        }
        Commands::Variables { write_readme } => {
            variables_command(write_readme).map(|()| ExitCode::SUCCESS)
        }
    };
    match result {
        Ok(code) => code,
        Err(e) => {
            eprintln!("cargo fmu: error: {e}");
            ExitCode::FAILURE
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::CommandFactory;

    #[test]
    fn the_command_line_is_consistent() {
        Cli::command().debug_assert();
    }

    #[test]
    fn options_parse_into_their_commands() {
        let cli = Cli::try_parse_from(["fmu", "build", "--no-cargo", "--out", "x.fmu"]).unwrap();
        match cli.command {
            Commands::Build { no_cargo, out } => {
                assert!(no_cargo);
                assert_eq!(out, Some(PathBuf::from("x.fmu")));
            }
            other => panic!("{other:?}"),
        }
        assert!(Cli::try_parse_from(["fmu", "variables", "--bogus"]).is_err());
        assert!(Cli::try_parse_from(["fmu", "demo", "--fmu"]).is_err());
    }
}
