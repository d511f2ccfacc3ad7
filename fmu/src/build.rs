//! `cargo fmu build` as a library function: builds every FMU package of the workspace (each
//! member that declares `[package.metadata.fmu]`, found by `fmu_discovery`) in release and
//! packs each one's `<modelIdentifier>.fmu` (its `modelDescription.xml` verbatim, the cdylib as
//! `binaries/linux64/<modelIdentifier>.so`, `documentation/index.html`), reproducibly, and its
//! FMI 3.0 archive `fmi3/<modelIdentifier>.fmu` beside it: the FMI 3.0 description generated
//! from the same `modelDescription.xml` (`fmi2_description::fmi3`), the same library (which
//! exports the fmi3 functions too) as `binaries/x86_64-linux/<modelIdentifier>.so`, the
//! documentation.

use crate::{docs, pack};
use fmi2_description::ModelDescription;
use fmu_discovery::FmuPackage;
use std::path::{Path, PathBuf};
use std::process::Command;

/// Every FMU package of the workspace (its `[package.metadata.fmu]`), the plant first.
pub fn fmu_packages(root: &Path) -> Result<Vec<FmuPackage>, String> {
    let fmus = fmu_discovery::discover(&root.join("Cargo.toml"))?;
    if fmus.is_empty() {
        return Err("no workspace package declares [package.metadata.fmu]".into());
    }
    Ok(fmus)
}

/// What `cargo fmu build` is asked to do.
#[derive(Clone, Debug, Default)]
pub struct Options {
    /// Pack the libraries already in `target/release` without running `cargo build`.
    pub no_cargo: bool,
    /// Where the plant's FMU goes (the others beside it); default `target/fmu/`.
    pub out: Option<PathBuf>,
}

/// One packed FMU.
#[derive(Clone, Debug)]
pub struct Packed {
    /// The archive's path.
    pub path: PathBuf,
    /// Its description, as packed.
    pub description: ModelDescription,
    /// The FMI 3.0 archive of the same FMU.
    pub fmi3_path: PathBuf,
    /// Its FMI 3.0 description, as packed.
    pub fmi3_description: ModelDescription,
}

/// The workspace root: the parent of this crate's manifest directory.
pub fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("fmu/ has a parent")
        .to_path_buf()
}

/// The target directory, honouring `CARGO_TARGET_DIR` as cargo does.
pub fn target_dir(root: &Path) -> PathBuf {
    match std::env::var_os("CARGO_TARGET_DIR") {
        Some(d) if !d.is_empty() => {
            let d = PathBuf::from(d);
            if d.is_absolute() {
                d
            } else {
                std::env::current_dir().map(|c| c.join(&d)).unwrap_or(d)
            }
        }
        _ => root.join("target"),
    }
}

/// The bytes and the parsed content of `dir/modelDescription.xml`.
pub fn read_description(dir: &Path) -> Result<(Vec<u8>, ModelDescription), String> {
    let path = dir.join("modelDescription.xml");
    let bytes = std::fs::read(&path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    let text =
        std::str::from_utf8(&bytes).map_err(|e| format!("{} is not UTF-8: {e}", path.display()))?;
    let md = ModelDescription::parse(text).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok((bytes, md))
}

/// What a master needs of the description for the FMU to load at all; returns the
/// Co-Simulation model identifier.
pub fn check_description(md: &ModelDescription) -> Result<&str, String> {
    if md.fmi_version != "2.0" {
        return Err(format!(
            "modelDescription.xml: fmiVersion is {:?}, expected \"2.0\"",
            md.fmi_version
        ));
    }
    let id = match md.cs_model_identifier.as_deref() {
        Some(id) if !id.trim().is_empty() => id,
        Some(_) => return Err("modelDescription.xml: empty CoSimulation modelIdentifier".into()),
        None => return Err("modelDescription.xml: no <CoSimulation> element".into()),
    };
    if md.guid.trim().is_empty() {
        return Err("modelDescription.xml: no guid".into());
    }
    Ok(id)
}

/// FMI functions every Co-Simulation FMU must export; a library without them cannot be loaded.
const REQUIRED_SYMBOLS: [&str; 6] = [
    "fmi2GetVersion",
    "fmi2Instantiate",
    "fmi2SetupExperiment",
    "fmi2DoStep",
    "fmi2GetReal",
    "fmi2FreeInstance",
];

/// FMI 3.0 functions every Co-Simulation FMU must export.
const REQUIRED_SYMBOLS_FMI3: [&str; 6] = [
    "fmi3GetVersion",
    "fmi3InstantiateCoSimulation",
    "fmi3EnterInitializationMode",
    "fmi3DoStep",
    "fmi3GetFloat64",
    "fmi3FreeInstance",
];

/// The required FMI symbols whose names do not occur in the library (a cheap check that needs no
/// ELF parser: an exported symbol's name is in the dynamic string table).
fn missing_symbols(lib: &[u8]) -> Vec<&'static str> {
    REQUIRED_SYMBOLS
        .iter()
        .chain(&REQUIRED_SYMBOLS_FMI3)
        .copied()
        .filter(|s| {
            let mut needle = s.as_bytes().to_vec();
            needle.push(0);
            !lib.windows(needle.len()).any(|w| w == needle.as_slice())
        })
        .collect()
}

/// The archive's entries, from the description's bytes and the library's.
fn fmu_entries(
    md_bytes: &[u8],
    md: &ModelDescription,
    id: &str,
    lib: Vec<u8>,
    overview: Option<&str>,
) -> Vec<pack::Entry> {
    fmu_entries_for("linux64", md_bytes, md, id, lib, overview)
}

/// The FMI 3.0 archive's entries: its platform directory is FMI 3.0's platform tuple, and its
/// documentation speaks of FMI 3.0 (the page's fmpy snippet is the same call for both).
fn fmu3_entries(
    md_bytes: &[u8],
    md: &ModelDescription,
    id: &str,
    lib: Vec<u8>,
    overview: Option<&str>,
) -> Vec<pack::Entry> {
    let mut entries = fmu_entries_for("x86_64-linux", md_bytes, md, id, lib, overview);
    let page = String::from_utf8_lossy(&entries[2].data)
        .replace("FMI 2.0", "FMI 3.0")
        .replace("fmpy.fmi2.FMU2Slave", "fmpy.fmi3.FMU3Slave");
    entries[2].data = page.into_bytes();
    entries
}

/// The entries with the library under `binaries/<platform>/`.
fn fmu_entries_for(
    platform: &str,
    md_bytes: &[u8],
    md: &ModelDescription,
    id: &str,
    lib: Vec<u8>,
    overview: Option<&str>,
) -> Vec<pack::Entry> {
    vec![
        pack::Entry {
            name: "modelDescription.xml".into(),
            data: md_bytes.to_vec(),
            mode: 0o644,
        },
        pack::Entry {
            name: format!("binaries/{platform}/{id}.so"),
            data: lib,
            mode: 0o755,
        },
        pack::Entry {
            name: "documentation/index.html".into(),
            data: docs::index_html(md, overview).into_bytes(),
            mode: 0o644,
        },
    ]
}

fn run_cargo(root: &Path, fmus: &[FmuPackage]) -> Result<(), String> {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let mut args = vec!["build", "--release"];
    for f in fmus {
        args.extend(["-p", f.package.as_str()]);
    }
    args.push("--lib");
    eprintln!("cargo fmu: cargo {}", args.join(" "));
    let status = Command::new(&cargo)
        .args(&args)
        .current_dir(root)
        .status()
        .map_err(|e| format!("cannot run {}: {e}", cargo.to_string_lossy()))?;
    if !status.success() {
        return Err(format!("cargo build failed ({status})"));
    }
    Ok(())
}

/// Packs one FMU crate's library into `out_dir/<modelIdentifier>.fmu` (or `out` if given).
fn pack_one(
    target: &Path,
    fmu: &FmuPackage,
    out_dir: &Path,
    out: Option<&Path>,
) -> Result<Packed, String> {
    let lib_path = target.join("release").join(&fmu.library_file);
    let lib = std::fs::read(&lib_path).map_err(|e| {
        format!(
            "cannot read {}: {e} (run without --no-cargo to build it)",
            lib_path.display()
        )
    })?;
    let (md_bytes, md) = read_description(&fmu.dir)?;
    let id = check_description(&md)
        .map_err(|e| format!("{}: {e}", fmu.package))?
        .to_string();
    if id != fmu.model_identifier() {
        return Err(format!(
            "{}: modelDescription.xml's modelIdentifier {id:?} is not the manifest's \
             [package.metadata.fmu] model-identifier {:?}",
            fmu.package,
            fmu.model_identifier()
        ));
    }
    let missing = missing_symbols(&lib);
    if !missing.is_empty() {
        eprintln!(
            "cargo fmu: warning: {} does not export {} — a master cannot load this FMU",
            lib_path.display(),
            missing.join(", ")
        );
    }
    let overview = match &fmu.metadata.overview {
        None => None,
        Some(file) => {
            let path = fmu.dir.join(file);
            Some(std::fs::read_to_string(&path).map_err(|e| {
                format!(
                    "{}: [package.metadata.fmu] overview {}: {e}",
                    fmu.package,
                    path.display()
                )
            })?)
        }
    };
    let xml = std::str::from_utf8(&md_bytes).map_err(|e| format!("{}: {e}", fmu.package))?;
    let md3_text = fmi2_description::fmi3_model_description(xml)
        .map_err(|e| format!("{}: the FMI 3.0 description: {e}", fmu.package))?;
    let md3 = ModelDescription::parse(&md3_text).map_err(|e| format!("{}: {e}", fmu.package))?;
    let entries3 = fmu3_entries(
        md3_text.as_bytes(),
        &md3,
        &id,
        lib.clone(),
        overview.as_deref(),
    );
    let bytes = pack::pack(&fmu_entries(&md_bytes, &md, &id, lib, overview.as_deref()))
        .map_err(|e| format!("cannot write the archive: {e}"))?;
    let out = out.map_or_else(|| out_dir.join(format!("{id}.fmu")), Path::to_path_buf);
    let path = write_archive(&out, &bytes)?;
    println!(
        "FMU written: {} ({} bytes, {} variables, GUID {})",
        path.display(),
        bytes.len(),
        md.variables.len(),
        md.guid
    );
    // The FMI 3.0 archive under the same file name, in fmi3/ beside the FMI 2.0 one.
    let bytes3 = pack::pack(&entries3).map_err(|e| format!("cannot write the archive: {e}"))?;
    let dir = path.parent().unwrap_or(out_dir);
    let fmi3_path = write_archive(
        &dir.join("fmi3").join(path.file_name().unwrap_or_default()),
        &bytes3,
    )?;
    println!(
        "FMU written: {} (FMI 3.0, {} bytes, {} variables, instantiationToken {})",
        fmi3_path.display(),
        bytes3.len(),
        md3.variables.len(),
        md3.guid
    );
    Ok(Packed {
        path,
        description: md,
        fmi3_path,
        fmi3_description: md3,
    })
}

/// Writes `bytes` to `out` (its directory made), through a file beside it renamed into place
/// so that a reader never sees half an archive; the written path, canonical.
fn write_archive(out: &Path, bytes: &[u8]) -> Result<PathBuf, String> {
    if let Some(dir) = out.parent() {
        if !dir.as_os_str().is_empty() {
            std::fs::create_dir_all(dir)
                .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
        }
    }
    let tmp = out.with_extension("fmu.part");
    std::fs::write(&tmp, bytes).map_err(|e| format!("cannot write {}: {e}", tmp.display()))?;
    std::fs::rename(&tmp, out).map_err(|e| format!("cannot write {}: {e}", out.display()))?;
    Ok(std::fs::canonicalize(out).unwrap_or_else(|_| out.to_path_buf()))
}

/// Builds (unless `no_cargo`) and packs every FMU package; the plant comes first.
pub fn build_fmus(options: &Options) -> Result<Vec<Packed>, String> {
    let root = workspace_root();
    let target = target_dir(&root);
    let fmus = fmu_packages(&root)?;
    if !options.no_cargo {
        run_cargo(&root, &fmus)?;
    }
    let out_dir = match options.out.as_deref().map(Path::parent) {
        Some(Some(dir)) => dir.to_path_buf(),
        _ => target.join("fmu"),
    };
    fmus.iter()
        .map(|fmu| {
            let out = if fmu.is_root {
                options.out.as_deref()
            } else {
                None
            };
            pack_one(&target, fmu, &out_dir, out)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_missing_symbols_by_name() {
        let mut lib = b"\x7fELF junk".to_vec();
        for s in REQUIRED_SYMBOLS.iter().chain(&REQUIRED_SYMBOLS_FMI3) {
            lib.extend_from_slice(s.as_bytes());
            lib.push(0);
        }
        assert!(missing_symbols(&lib).is_empty());
        // A prefix of a longer name is not the symbol itself.
        let partial = b"fmi2DoStepX\0fmi2GetVersion\0".to_vec();
        let m = missing_symbols(&partial);
        assert!(
            m.contains(&"fmi2DoStep") && !m.contains(&"fmi2GetVersion"),
            "{m:?}"
        );
    }

    #[test]
    fn checks_version_identifier_and_guid() {
        let ok = r#"<fmiModelDescription fmiVersion="2.0" guid="{x}">
            <CoSimulation modelIdentifier="FlexibleLinkPiezo"/></fmiModelDescription>"#;
        let md = ModelDescription::parse(ok).unwrap();
        assert_eq!(check_description(&md), Ok("FlexibleLinkPiezo"));
        for bad in [
            ok.replace("2.0", "3.0"),
            ok.replace("FlexibleLinkPiezo", " "),
            ok.replace("{x}", ""),
            ok.replace("CoSimulation", "ModelExchange"),
        ] {
            assert!(
                check_description(&ModelDescription::parse(&bad).unwrap()).is_err(),
                "{bad}"
            );
        }
    }

    #[test]
    fn every_fmu_crate_has_a_description_and_a_distinct_identifier() {
        let root = workspace_root();
        let mut ids = Vec::new();
        let fmus = fmu_packages(&root).unwrap();
        for f in &fmus {
            let (_, md) = read_description(&f.dir).unwrap();
            ids.push(check_description(&md).unwrap().to_string());
            assert_eq!(ids.last().map(String::as_str), Some(f.model_identifier()));
        }
        let n = ids.len();
        ids.sort();
        ids.dedup();
        assert_eq!(ids.len(), n, "two FMUs share a model identifier");
        assert!(fmus[0].is_root, "the plant (the root package) comes first");
    }

    #[test]
    fn the_fmi3_archive_has_the_platform_tuple_and_the_generated_description() {
        let root = workspace_root();
        let xml = std::fs::read_to_string(root.join("modelDescription.xml")).unwrap();
        let md3_text = fmi2_description::fmi3_model_description(&xml).unwrap();
        let md3 = ModelDescription::parse(&md3_text).unwrap();
        let id = "FlexibleLinkPiezo";
        let entries = fmu3_entries(md3_text.as_bytes(), &md3, id, vec![1, 2], None);
        let names: Vec<&str> = entries.iter().map(|e| e.name.as_str()).collect();
        assert_eq!(
            names,
            [
                "modelDescription.xml",
                "binaries/x86_64-linux/FlexibleLinkPiezo.so",
                "documentation/index.html"
            ]
        );
        assert_eq!(entries[0].data, md3_text.as_bytes());
        let page = String::from_utf8(entries[2].data.clone()).unwrap();
        // The plant declares both interfaces, and the page names the version it is packed as.
        assert!(
            page.contains("FMI 3.0 Co-Simulation and Model Exchange FMU")
                && !page.contains("FMI 2.0"),
            "{page}"
        );
    }

    #[test]
    fn fmu_layout_and_reproducibility_from_the_same_inputs() {
        let xml =
            br#"<fmiModelDescription fmiVersion="2.0" modelName="FlexibleLinkPiezo" guid="{x}">
            <CoSimulation modelIdentifier="FlexibleLinkPiezo"/></fmiModelDescription>"#;
        let md = ModelDescription::parse(std::str::from_utf8(xml).unwrap()).unwrap();
        let lib = vec![1u8, 2, 3, 4];
        let id = "FlexibleLinkPiezo";
        let a = pack::pack(&fmu_entries(xml, &md, id, lib.clone(), None)).unwrap();
        let b = pack::pack(&fmu_entries(xml, &md, id, lib, None)).unwrap();
        assert_eq!(a, b);
        let mut z = zip::ZipArchive::new(std::io::Cursor::new(a)).unwrap();
        let mut names: Vec<String> = (0..z.len())
            .map(|i| z.by_index(i).unwrap().name().unwrap().to_string())
            .collect();
        names.retain(|n| !n.ends_with('/'));
        names.sort();
        assert_eq!(
            names,
            vec![
                "binaries/linux64/FlexibleLinkPiezo.so",
                "documentation/index.html",
                "modelDescription.xml"
            ]
        );
        let mut copied = Vec::new();
        std::io::Read::read_to_end(&mut z.by_name("modelDescription.xml").unwrap(), &mut copied)
            .unwrap();
        assert_eq!(copied, xml.to_vec(), "the description is copied verbatim");
    }
}
