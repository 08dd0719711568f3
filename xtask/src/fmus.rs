//! The FMU packages of the workspace and the files they become.

/// Which FMI interface an FMU ships (the same library can be shipped as both).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Fmi {
    V2,
    V3,
}

pub struct Fmu {
    pub package: &'static str,
    pub model_identifier: &'static str,
    /// `target/fmu/<file_stem>.fmu`
    pub file_stem: &'static str,
    /// Also written to `<repo>/modelDescription.xml` (the checked-in copy).
    pub top_level_description: bool,
    pub fmi: Fmi,
}

pub const FMUS: &[Fmu] = &[
    Fmu {
        package: "controller-fmu",
        model_identifier: "OdinRegionController",
        file_stem: "OdinRegionController",
        top_level_description: true,
        fmi: Fmi::V2,
    },
    Fmu {
        package: "plant-rapier",
        model_identifier: "OdinPlant",
        file_stem: "OdinPlant",
        top_level_description: false,
        fmi: Fmi::V2,
    },
    Fmu {
        package: "dahlquist-fmu",
        model_identifier: "Dahlquist",
        file_stem: "Dahlquist",
        top_level_description: false,
        fmi: Fmi::V2,
    },
    // The controller's library again, through its FMI 3.0 symbols.
    Fmu {
        package: "controller-fmu",
        model_identifier: "OdinRegionController3",
        file_stem: "OdinRegionController3",
        top_level_description: false,
        fmi: Fmi::V3,
    },
];

impl Fmu {
    /// The cdylib cargo writes: `lib<crate_name>.so`.
    pub fn library_file(&self) -> String {
        format!("lib{}.so", self.package.replace('-', "_"))
    }
    pub fn description_bin(&self) -> String {
        format!("{}-model-description", self.package)
    }
    /// Arguments of the description binary: none for FMI 2.0 (its original interface),
    /// `3` for the FMI 3.0 description.
    pub fn description_args(&self) -> &'static [&'static str] {
        match self.fmi {
            Fmi::V2 => &[],
            Fmi::V3 => &["3"],
        }
    }
    /// Where the library goes in the zip (fmpy looks there: docs/fmi.md).
    pub fn binary_dir(&self) -> &'static str {
        match self.fmi {
            Fmi::V2 => "binaries/linux64",
            Fmi::V3 => "binaries/x86_64-linux",
        }
    }
    /// The symbol whose definition tells that the library exports this interface.
    pub fn instantiate_symbol(&self) -> &'static str {
        match self.fmi {
            Fmi::V2 => "fmi2Instantiate",
            Fmi::V3 => "fmi3InstantiateCoSimulation",
        }
    }
}
