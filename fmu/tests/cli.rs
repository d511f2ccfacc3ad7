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
