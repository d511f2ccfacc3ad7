//! Which workspace members are FMUs, read from their manifests rather than from a list.
//!
//! An FMU package says what it is in its `Cargo.toml`:
//!
//! ```toml
//! [package.metadata.fmu]
//! model-identifier = "FlexibleLinkController"
//! overview = "docs/overview.html"   # optional: an HTML fragment for documentation/index.html
//! ```
//!
//! and keeps its `modelDescription.xml` beside that manifest and a `cdylib` target. The
//! packager, the conformance tests and anything else that must visit every FMU call
//! [`discover`]; nothing else in the workspace names the FMUs. The model identifier is written
//! once more in the description (`<CoSimulation modelIdentifier=…>`), and the description
//! crate's build-time check refuses a description that disagrees with the manifest.

use std::path::{Path, PathBuf};

use cargo_metadata::{MetadataCommand, Package};
use serde::Deserialize;

/// What `[package.metadata.fmu]` holds.
#[derive(Clone, Debug, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "kebab-case", deny_unknown_fields)]
pub struct FmuMetadata {
    /// The model identifier: the archive's and the shared library's base name.
    pub model_identifier: String,
    /// An HTML fragment (a file relative to the package's folder) that the packer puts on the
    /// FMU's `documentation/index.html` after the description's text.
    #[serde(default)]
    pub overview: Option<PathBuf>,
}

/// One FMU package of the workspace.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FmuPackage {
    /// The cargo package name (`cargo build -p <package>`).
    pub package: String,
    /// The package's folder, which holds its `modelDescription.xml`.
    pub dir: PathBuf,
    /// The file name of the cdylib cargo writes (`lib<name>.so` on Linux).
    pub library_file: String,
    /// The metadata the manifest declares.
    pub metadata: FmuMetadata,
    /// Whether this is the workspace's root package (the plant).
    pub is_root: bool,
}

impl FmuPackage {
    /// The model identifier (`FlexibleLinkPiezo`).
    pub fn model_identifier(&self) -> &str {
        &self.metadata.model_identifier
    }

    /// The package's `modelDescription.xml`.
    pub fn description_path(&self) -> PathBuf {
        self.dir.join("modelDescription.xml")
    }
}

/// Reads `[package.metadata.fmu]` of one manifest's package, if it has one.
///
/// # Errors
/// When the table is there but malformed, naming the package and the fault.
pub fn fmu_metadata(
    metadata: &serde_json::Value,
    package: &str,
) -> Result<Option<FmuMetadata>, String> {
    match metadata.get("fmu") {
        None => Ok(None),
        Some(table) => serde_json::from_value(table.clone())
            .map(Some)
            .map_err(|e| format!("package {package}: [package.metadata.fmu]: {e}")),
    }
}

fn library_file(p: &Package) -> Result<String, String> {
    let lib = p
        .targets
        .iter()
        .find(|t| t.crate_types.iter().any(|k| k.to_string() == "cdylib"))
        .ok_or_else(|| {
            format!(
                "package {} declares [package.metadata.fmu] but has no cdylib target \
                 (add crate-type = [\"cdylib\", \"rlib\"] under [lib])",
                p.name
            )
        })?;
    Ok(format!("lib{}.so", lib.name.replace('-', "_")))
}

/// Every FMU package of the workspace whose manifest is `manifest` (the workspace root's
/// `Cargo.toml`): the root package first if it is one, then the others by package name, so the
/// order is the same on every machine.
///
/// # Errors
/// When `cargo metadata` cannot be run, or a package's FMU metadata is malformed, says so.
pub fn discover(manifest: &Path) -> Result<Vec<FmuPackage>, String> {
    let meta = MetadataCommand::new()
        .manifest_path(manifest)
        .no_deps()
        .exec()
        .map_err(|e| format!("cargo metadata on {}: {e}", manifest.display()))?;
    let root_id = meta.root_package().map(|p| p.id.clone());
    let mut found = Vec::new();
    for p in meta.workspace_packages() {
        let Some(metadata) = fmu_metadata(&p.metadata, &p.name)? else {
            continue;
        };
        let dir = p
            .manifest_path
            .parent()
            .map(|d| d.as_std_path().to_path_buf())
            .ok_or_else(|| format!("package {}: manifest has no folder", p.name))?;
        found.push(FmuPackage {
            package: p.name.to_string(),
            dir,
            library_file: library_file(p)?,
            metadata,
            is_root: Some(&p.id) == root_id.as_ref(),
        });
    }
    found.sort_by(|a, b| (!a.is_root, &a.package).cmp(&(!b.is_root, &b.package)));
    let mut ids: Vec<&str> = found.iter().map(|f| f.model_identifier()).collect();
    ids.sort_unstable();
    if let Some(w) = ids.windows(2).find(|w| w[0] == w[1]) {
        return Err(format!(
            "two FMU packages declare model-identifier {:?}",
            w[0]
        ));
    }
    Ok(found)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_workspace_declares_its_three_fmus() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../Cargo.toml");
        let fmus = discover(&root).expect("discovery");
        let ids: Vec<&str> = fmus.iter().map(|f| f.model_identifier()).collect();
        // The root package (the plant) first, then by package name.
        assert_eq!(ids[0], "FlexibleLinkPiezo");
        assert!(fmus[0].is_root);
        assert!(ids.contains(&"FlexibleLinkController") && ids.contains(&"MotionProfile"));
        for f in &fmus {
            assert!(
                f.description_path().is_file(),
                "{}",
                f.description_path().display()
            );
            assert!(f.library_file.starts_with("lib") && f.library_file.ends_with(".so"));
        }
    }

    #[test]
    fn malformed_metadata_is_refused_with_the_package_name() {
        let bad = serde_json::json!({ "fmu": { "model-identifer": "X" } });
        let e = fmu_metadata(&bad, "p").unwrap_err();
        assert!(
            e.contains("package p") && e.contains("model-identifer"),
            "{e}"
        );
        assert_eq!(fmu_metadata(&serde_json::json!({}), "p"), Ok(None));
    }
}
