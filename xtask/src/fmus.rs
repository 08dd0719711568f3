//! The FMU packages of the workspace and the files they become.

pub struct Fmu {
    pub package: &'static str,
    pub model_identifier: &'static str,
    /// `target/fmu/<file_stem>.fmu`
    pub file_stem: &'static str,
    /// Also written to `<repo>/modelDescription.xml` (the checked-in copy).
    pub top_level_description: bool,
}

pub const FMUS: &[Fmu] = &[
    Fmu { package: "controller-fmu", model_identifier: "OdinRegionController", file_stem: "OdinRegionController", top_level_description: true },
    Fmu { package: "plant-rapier", model_identifier: "OdinPlant", file_stem: "OdinPlant", top_level_description: false },
    Fmu { package: "dahlquist-fmu", model_identifier: "Dahlquist", file_stem: "Dahlquist", top_level_description: false },
];

impl Fmu {
    /// The cdylib cargo writes: `lib<crate_name>.so`.
    pub fn library_file(&self) -> String {
        format!("lib{}.so", self.package.replace('-', "_"))
    }
    pub fn description_bin(&self) -> String {
        format!("{}-model-description", self.package)
    }
}
