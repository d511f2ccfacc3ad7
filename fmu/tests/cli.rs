//! The `cargo fmu` command line, run as a user runs it.

use std::path::PathBuf;
use std::process::{Command, Output};

fn fmu(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_fmu"))
        .args(args)
        .output()
        .expect("the fmu binary runs")
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

#[test]
fn help_lists_the_commands_and_each_command_its_options() {
    for flag in ["--help", "-h", "help"] {
        let out = fmu(&[flag]);
        assert!(out.status.success(), "{flag}: {}", text(&out.stderr));
        let help = text(&out.stdout);
        for word in ["build", "demo", "variables", "CARGO_TARGET_DIR"] {
            assert!(help.contains(word), "{flag}: help does not mention {word}");
        }
    }
    for (command, options) in [
        ("build", &["--no-cargo", "--out"][..]),
        ("demo", &["--fmu", "--out", "DEMO_FONT"][..]),
        ("variables", &["--write-readme"][..]),
    ] {
        let out = fmu(&[command, "--help"]);
        assert!(out.status.success(), "{command}: {}", text(&out.stderr));
        let help = text(&out.stdout);
        for option in options {
            assert!(
                help.contains(option),
                "{command} --help does not mention {option}"
            );
        }
    }
}

#[test]
fn unknown_commands_and_options_fail_with_a_message() {
    let out = fmu(&["frobnicate"]);
    assert!(!out.status.success());
    assert!(
        text(&out.stderr).contains("'frobnicate'"),
        "{}",
        text(&out.stderr)
    );
    let out = fmu(&["build", "--bogus"]);
    assert!(!out.status.success());
    assert!(text(&out.stderr).contains("--bogus"));
    let out = fmu(&["build", "--out"]);
    assert!(!out.status.success());
    let err = text(&out.stderr);
    assert!(
        err.contains("--out") && err.contains("value is required"),
        "{err}"
    );
}

#[test]
fn variables_prints_a_row_per_variable() {
    let out = fmu(&["variables"]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let table = text(&out.stdout);
    let md = std::fs::read_to_string(
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../modelDescription.xml"),
    )
    .unwrap();
    let n = md.matches("<ScalarVariable").count();
    assert!(n > 0);
    assert_eq!(
        table.lines().count(),
        n + 2,
        "header, rule and one row each"
    );
    assert!(table.contains("| `motor_acceleration` | input |"));
}

/// The whole pipeline (cargo build, description, documentation, archive) twice: the same bytes.
#[test]
fn building_twice_gives_the_same_fmu() {
    let dir = std::env::temp_dir().join(format!("fmu-cli-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (a, b) = (dir.join("a.fmu"), dir.join("b.fmu"));
    for p in [&a, &b] {
        let out = fmu(&["build", "--out", p.to_str().unwrap()]);
        assert!(out.status.success(), "{}", text(&out.stderr));
        assert!(
            text(&out.stdout).contains("FMU written: "),
            "{}",
            text(&out.stdout)
        );
    }
    let (x, y) = (std::fs::read(&a).unwrap(), std::fs::read(&b).unwrap());
    assert!(x.len() > 1000);
    assert!(x == y, "two builds of the same sources differ");
    let _ = std::fs::remove_dir_all(dir);
}

/// The subcommands as the top-level help lists them (clap writes its `Commands:` section from
/// the command definition, so a new subcommand appears here without this test naming it).
fn subcommands() -> Vec<String> {
    let out = fmu(&["--help"]);
    assert!(out.status.success(), "--help: {}", text(&out.stderr));
    let help = text(&out.stdout);
    let section = help
        .split("Commands:\n")
        .nth(1)
        .unwrap_or_else(|| panic!("--help has no Commands: section:\n{help}"));
    section
        .lines()
        .take_while(|l| !l.trim().is_empty())
        .filter_map(|l| l.split_whitespace().next().map(str::to_string))
        .filter(|name| name != "help")
        .collect()
}

#[test]
fn every_subcommand_prints_its_help_on_stdout_and_exits_0() {
    let commands = subcommands();
    // The ones that parse their own options (linearize, ssp) are among them.
    for known in ["build", "linearize", "ssp"] {
        assert!(
            commands.iter().any(|c| c == known),
            "{known} not in {commands:?}"
        );
    }
    for command in &commands {
        for flag in ["--help", "-h"] {
            let out = fmu(&[command, flag]);
            let (stdout, stderr) = (text(&out.stdout), text(&out.stderr));
            assert_eq!(
                out.status.code(),
                Some(0),
                "`cargo fmu {command} {flag}` exited {:?}; stderr: {stderr}",
                out.status
            );
            assert!(
                stdout.contains("Usage:") && stdout.contains(command.as_str()),
                "`cargo fmu {command} {flag}` printed no help on stdout: {stdout:?}"
            );
            assert!(
                !stderr.contains("error"),
                "`cargo fmu {command} {flag}` wrote an error: {stderr}"
            );
        }
    }
}

#[test]
fn a_bad_option_of_a_self_parsing_subcommand_is_a_usage_error() {
    for command in ["linearize", "ssp"] {
        let out = fmu(&[command, "--bogus"]);
        assert_eq!(out.status.code(), Some(2), "{command} --bogus");
        let err = text(&out.stderr);
        assert!(err.contains("--bogus"), "{command}: {err}");
    }
}
