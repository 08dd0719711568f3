//! One `.fmu`: the zip of `modelDescription.xml` (stamped with its generationDateAndTime),
//! `binaries/<platform>/<id>.so` (`linux64` for FMI 2.0, `x86_64-linux` for FMI 3.0) and
//! `documentation/` (index.html generated from the description, licenses/license.txt).

use std::io::Write;

use quick_xml::events::Event;

use crate::build::profile_dir;
use crate::fmus::Fmu;
use crate::{Paths, Result};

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
        return Err(format!("cargo run -p {} --bin {bin} failed ({}): {}", fmu.package, out.status, String::from_utf8_lossy(&out.stderr)));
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
                return attr.unescape_value().map(|v| v.into_owned()).map_err(|e| format!("modelDescription.xml: {e}"));
            }
            Ok(Event::Eof) => return Err("modelDescription.xml has no <CoSimulation> element".into()),
            Ok(_) => {}
            Err(e) => return Err(format!("modelDescription.xml is not well-formed: {e}")),
        }
    }
}

pub fn package(paths: &Paths, fmu: &Fmu, release: bool) -> Result<()> {
    let xml = model_description(paths, fmu, release)?;
    let id = model_identifier(&xml)?;
    if id != fmu.model_identifier {
        return Err(format!("{}: modelIdentifier is {id}, expected {}", fmu.package, fmu.model_identifier));
    }
    let lib_path = profile_dir(paths, release).join(fmu.library_file());
    let lib = std::fs::read(&lib_path).map_err(|e| format!("{}: {e}", lib_path.display()))?;

    let dir = paths.fmu_dir();
    std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let path = dir.join(format!("{}.fmu", fmu.file_stem));
    let file = std::fs::File::create(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let options = zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    // The checked-in copy stays unstamped (it is compared with the table byte for byte); the FMU
    // gets the time of the commit it was built from.
    let stamped = crate::docs::stamp(&xml, &crate::docs::generation_time(&paths.root))?;
    let index = crate::docs::index_html(fmu, &stamped)?;
    let entries: [(String, &[u8]); 4] = [
        ("modelDescription.xml".into(), stamped.as_bytes()),
        (format!("{}/{id}.so", fmu.binary_dir()), &lib),
        ("documentation/index.html".into(), index.as_bytes()),
        ("documentation/licenses/license.txt".into(), crate::docs::LICENSE_TXT.as_bytes()),
    ];
    for (name, bytes) in entries {
        zip.start_file(name.as_str(), options).map_err(|e| format!("{}: {e}", path.display()))?;
        zip.write_all(bytes).map_err(|e| format!("{}: {e}", path.display()))?;
    }
    zip.finish().map_err(|e| format!("{}: {e}", path.display()))?;
    println!("wrote {} (modelDescription.xml, {}/{id}.so, documentation/)", path.display(), fmu.binary_dir());

    if fmu.top_level_description {
        let top = paths.root.join("modelDescription.xml");
        std::fs::write(&top, &xml).map_err(|e| format!("{}: {e}", top.display()))?;
        println!("wrote {}", top.display());
    }
    Ok(())
}
