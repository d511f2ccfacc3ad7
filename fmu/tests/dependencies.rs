//! The packager knows no model: its dependency graph (as `cargo tree -p fmu` walks it, its own
//! dev-dependencies included) holds neither the plant nor the physics crate, nor the studies'
//! plotting and FFT crates. The studies run in `flexible-link-studies`, which `cargo fmu demo`
//! runs as a separate binary.

use serde_json::Value;
use std::collections::{BTreeSet, HashMap};
use std::process::Command;

/// Packages the packager must not reach.
const FORBIDDEN: [&str; 5] = [
    "flexible-link-piezo",
    "flexible-link-model",
    "flexible-link-studies",
    "plotters",
    "rustfft",
];

/// `cargo metadata` of the workspace, resolved (for every platform: a superset of this one's).
fn metadata() -> Value {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let out = Command::new(cargo)
        .args(["metadata", "--format-version", "1"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("cargo metadata runs");
    assert!(
        out.status.success(),
        "cargo metadata failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("cargo metadata prints JSON")
}

/// The names of every package `fmu` depends on: its own dependencies of every kind, and their
/// normal and build dependencies onward (a dependency's dev-dependencies are not built for it).
fn packager_closure(meta: &Value) -> BTreeSet<String> {
    let packages: HashMap<&str, &str> = meta["packages"]
        .as_array()
        .expect("packages")
        .iter()
        .map(|p| (p["id"].as_str().unwrap(), p["name"].as_str().unwrap()))
        .collect();
    let nodes: HashMap<&str, &Value> = meta["resolve"]["nodes"]
        .as_array()
        .expect("a resolve graph")
        .iter()
        .map(|n| (n["id"].as_str().unwrap(), n))
        .collect();
    let root = packages
        .iter()
        .find(|(_, &name)| name == "fmu")
        .map(|(&id, _)| id)
        .expect("the fmu package");
    let mut seen = BTreeSet::new();
    let mut stack = vec![(root, true)];
    while let Some((id, is_root)) = stack.pop() {
        if !seen.insert(id) {
            continue;
        }
        for dep in nodes[id]["deps"].as_array().expect("deps") {
            let kinds = dep["dep_kinds"].as_array().expect("dep_kinds");
            let built = kinds.iter().any(|k| k["kind"].as_str() != Some("dev"));
            if is_root || built {
                stack.push((dep["pkg"].as_str().unwrap(), false));
            }
        }
    }
    seen.into_iter()
        .map(|id| packages[id].to_string())
        .collect()
}

#[test]
fn the_packager_links_no_model_and_no_study() {
    let closure = packager_closure(&metadata());
    // The walk reached the packager's real dependencies, so an empty or broken graph cannot
    // pass for a clean one.
    for needed in ["fmi2-description", "fmi2-importer", "zip", "clap"] {
        assert!(closure.contains(needed), "{needed} not in {closure:?}");
    }
    let found: Vec<&str> = FORBIDDEN
        .iter()
        .copied()
        .filter(|name| closure.contains(*name))
        .collect();
    assert!(
        found.is_empty(),
        "fmu depends on {found:?}; the model and the studies belong in flexible-link-studies"
    );
}
