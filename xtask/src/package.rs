//! One `.fmu`: the zip of `modelDescription.xml` (stamped with its generationDateAndTime),
//! `binaries/<platform>/<id>.<so|dll|dylib>` and `documentation/` (index.html generated from the
//! description, licenses/license.txt) and the icon (`model.png` in FMI 2.0; in FMI 3.0
//! `terminalsAndIcons/icon.png` with `terminalsAndIcons.xml`, the terminals). The host build ships the host's library alone (`linux64`
//! for FMI 2.0, `x86_64-linux` for FMI 3.0); `--platforms` ships each platform's (platforms.rs).

use std::io::Write;

use quick_xml::events::Event;

use crate::build::profile_dir;
use crate::fmus::{Fmi, Fmu};
use crate::platforms::{self, Selection};
use crate::{Paths, Result};

/// The libraries the FMUs ship, per platform; empty for the host build.
pub struct Binaries {
    cross: Vec<&'static platforms::Platform>,
}

impl Binaries {
    /// Builds the selected platforms' release libraries of every FMU package.
    /// Release builds only (main refuses `--platforms` with `--debug`).
    pub fn build(paths: &Paths, ready: &[&Fmu], selection: &Selection) -> Result<Self> {
        let Selection::Cross(list) = selection else { return Ok(Self { cross: Vec::new() }) };
        let mut packages: Vec<&str> = Vec::new();
        for f in ready {
            if !packages.contains(&f.package) {
                packages.push(f.package);
            }
        }
        platforms::build(paths, list, &packages)?;
        Ok(Self { cross: list.clone() })
    }

    /// `(path in the zip, bytes)` of each library `fmu` ships.
    fn entries(&self, paths: &Paths, fmu: &Fmu, release: bool) -> Result<Vec<(String, Vec<u8>)>> {
        let read = |path: &std::path::Path| {
            std::fs::read(path).map_err(|e| format!("{}: {e}", path.display()))
        };
        let id = fmu.model_identifier;
        if self.cross.is_empty() {
            let lib = read(&profile_dir(paths, release).join(fmu.library_file()))?;
            return Ok(vec![(format!("{}/{id}.so", fmu.binary_dir()), lib)]);
        }
        let mut out = Vec::new();
        let mut darwin: Vec<Vec<u8>> = Vec::new();
        for p in &self.cross {
            let lib = read(&p.library_path(paths, fmu.package))?;
            match (fmu.fmi, p.fmi2_dir) {
                (Fmi::V3, _) => out.push((format!("binaries/{}/{id}.{}", p.name, p.lib_ext), lib)),
                (Fmi::V2, Some("darwin64")) => darwin.push(lib),
                (Fmi::V2, Some(dir)) => {
                    out.push((format!("binaries/{dir}/{id}.{}", p.lib_ext), lib))
                }
                (Fmi::V2, None) => {}
            }
        }
        match darwin.len() {
            0 => {}
            1 => out.push((format!("binaries/darwin64/{id}.dylib"), darwin.remove(0))),
            _ => {
                let slices: Vec<&[u8]> = darwin.iter().map(Vec::as_slice).collect();
                out.push((
                    format!("binaries/darwin64/{id}.dylib"),
                    platforms::universal_macho(&slices)?,
                ));
            }
        }
        Ok(out)
    }
}

/// The model description printed by the package's `<pkg>-model-description` binary.
fn model_description(paths: &Paths, fmu: &Fmu, release: bool) -> Result<String> {
    let bin = fmu.description_bin();
    // Built by `build_ready` with the library (`--bins`): run it as built, since `cargo run -p`
    // would resolve the package alone and, in the debug build, compile its dependencies again.
    let exe = profile_dir(paths, release).join(&bin);
    let out = std::process::Command::new(&exe)
        .current_dir(&paths.root)
        .args(fmu.description_args())
        .output()
        .map_err(|e| format!("{}: {e}", exe.display()))?;
    if !out.status.success() {
        return Err(format!(
            "cargo run -p {} --bin {bin} failed ({}): {}",
            fmu.package,
            out.status,
            String::from_utf8_lossy(&out.stderr)
        ));
    }
    String::from_utf8(out.stdout).map_err(|_| format!("{bin} printed something that is not UTF-8"))
}

/// The `modelIdentifier` of `<CoSimulation>`, to catch a description that does not match
/// the library it is packed with.
fn model_identifier(xml: &str) -> Result<String> {
    let mut reader = quick_xml::Reader::from_str(xml);
    loop {
        match reader.read_event() {
            Ok(Event::Empty(e) | Event::Start(e)) if e.name().as_ref() == b"CoSimulation" => {
                let attr = e
                    .try_get_attribute("modelIdentifier")
                    .map_err(|e| format!("modelDescription.xml: {e}"))?
                    .ok_or("modelDescription.xml: <CoSimulation> has no modelIdentifier")?;
                return attr
                    .unescape_value()
                    .map(|v| v.into_owned())
                    .map_err(|e| format!("modelDescription.xml: {e}"));
            }
            Ok(Event::Eof) => {
                return Err("modelDescription.xml has no <CoSimulation> element".into())
            }
            Ok(_) => {}
            Err(e) => return Err(format!("modelDescription.xml is not well-formed: {e}")),
        }
    }
}

/// The icon of `fmu` where its FMI version puts it (FMI 2.0 §2.3: `model.png`; FMI 3.0 §2.5:
/// `terminalsAndIcons/icon.png`), and for FMI 3.0 its terminals, from its description `xml`.
fn icon_entries(fmu: &Fmu, xml: &str) -> Result<Vec<(String, Vec<u8>)>> {
    let icon = crate::icons::png(fmu.icon)?;
    if fmu.fmi == Fmi::V2 {
        return Ok(vec![("model.png".into(), icon)]);
    }
    let terminals = crate::terminals::terminals_and_icons(xml)
        .map_err(|e| format!("{}: terminalsAndIcons.xml: {e}", fmu.model_identifier))?;
    let mut out = vec![("terminalsAndIcons/icon.png".into(), icon)];
    out.extend(
        terminals.map(|t| ("terminalsAndIcons/terminalsAndIcons.xml".into(), t.into_bytes())),
    );
    Ok(out)
}

pub fn package(paths: &Paths, fmu: &Fmu, release: bool, binaries: &Binaries) -> Result<()> {
    let xml = model_description(paths, fmu, release)?;
    let id = model_identifier(&xml)?;
    if id != fmu.model_identifier {
        return Err(format!(
            "{}: modelIdentifier is {id}, expected {}",
            fmu.package, fmu.model_identifier
        ));
    }
    let libraries = binaries.entries(paths, fmu, release)?;

    let dir = paths.fmu_dir();
    std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let path = dir.join(format!("{}.fmu", fmu.file_stem));
    let file = std::fs::File::create(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let options = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated);
    // The checked-in copy stays unstamped (it is compared with the table byte for byte); the FMU
    // gets the time of the commit it was built from.
    let stamped = crate::docs::stamp(&xml, &crate::docs::generation_time(&paths.root))?;
    let index = crate::docs::index_html(fmu, &stamped)?;
    let icons = icon_entries(fmu, &xml)?;
    let mut entries: Vec<(String, &[u8])> =
        vec![("modelDescription.xml".into(), stamped.as_bytes())];
    entries.extend(libraries.iter().map(|(name, bytes)| (name.clone(), bytes.as_slice())));
    entries.push(("documentation/index.html".into(), index.as_bytes()));
    entries
        .push(("documentation/licenses/license.txt".into(), crate::docs::LICENSE_TXT.as_bytes()));
    entries.extend(icons.iter().map(|(name, bytes)| (name.clone(), bytes.as_slice())));
    for (name, bytes) in entries {
        zip.start_file(name.as_str(), options).map_err(|e| format!("{}: {e}", path.display()))?;
        zip.write_all(bytes).map_err(|e| format!("{}: {e}", path.display()))?;
    }
    zip.finish().map_err(|e| format!("{}: {e}", path.display()))?;
    let libs: Vec<&str> = libraries.iter().map(|(name, _)| name.as_str()).collect();
    let icon = icons.iter().map(|(name, _)| name.as_str()).collect::<Vec<_>>().join(", ");
    println!(
        "wrote {} (modelDescription.xml, {}, documentation/, {icon})",
        path.display(),
        libs.join(", ")
    );

    if fmu.top_level_description {
        let top = paths.root.join("modelDescription.xml");
        std::fs::write(&top, &xml).map_err(|e| format!("{}: {e}", top.display()))?;
        println!("wrote {}", top.display());
    }
    Ok(())
}
