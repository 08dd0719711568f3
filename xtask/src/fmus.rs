//! The FMU packages of the workspace and the files they become.

use crate::icons::Glyph;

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
    /// The opening of `documentation/index.html` (HTML): what the FMU is and how to wire it.
    pub about: &'static str,
    /// What its icon shows.
    pub icon: Glyph,
}

const CONTROLLER_ABOUT: &str = "<p>The adaptive <b>region tracking controller</b> of Ismail, Faudzi and Dunnigan (2014) for the \
ODIN omnidirectional AUV (8 thrusters: 4 horizontal, 4 vertical) with its <b>fault-tolerant thrust allocation</b> (a weighted \
pseudoinverse whose weights remove failed thrusters; allocators 1–3 respect a thrust limit F_max). Parameter <code>law</code>: \
0 = the paper's law (21)–(22), the default; 1 = the robust region law (bounded region error, projected estimates, a steady \
disturbance estimate, commands within F_max, energy saving inside the region).</p>\n\
<h2>How to wire it</h2>\n<p>Inputs each step: the measured pose <code>eta</code> and body velocity <code>nu</code> (from the \
plant: OdinPlant's outputs of the same names), <code>thruster_health</code> (1 healthy, 0 failed), and, with \
<code>reference = 0</code>, the region's reference point <code>eta_d</code> with its first and second time derivatives (or set \
<code>reference = 1</code> for the paper's built-in circular path). Output <code>F_th</code> (N) goes to the plant's \
<code>F_th</code>. The outputs depend directly on the inputs (direct feedthrough); communication step 0.01 s as in the paper. \
<code>region_f</code> ≤ 0 means inside the region.</p>";

const PLANT_ABOUT: &str = "<p>The <b>ODIN AUV</b> (a sphere of 0.31 m radius with 8 thrusters) as a rapier3d-f64 rigid body with Fossen's \
hydrodynamics (added mass, quadratic damping relative to the current, weight and buoyancy) applied as external forces; \
thrusters saturate at F_max with an optional first-order lag.</p>\n\
<h2>How to wire it</h2>\n<p>Inputs: thruster commands <code>F_th</code> (N, from OdinRegionController's <code>F_th</code>), \
<code>thruster_health</code>, the earth-frame <code>current</code> (m/s). Outputs: pose <code>eta</code> and body velocity \
<code>nu</code>, to the controller's inputs of the same names. The outputs are states (no direct feedthrough), so the loop \
plant → controller → plant needs no algebraic loop solver. Start pose and velocity: <code>eta_start</code>, <code>nu_start</code>.</p>";

const NAVIGATION_ABOUT: &str = "<p>The <b>navigation observer</b> between ODIN's noisy, multi-rate sensors and the controller, in the manner of \
dynamic positioning (Fossen 2021, ch. 13): per earth axis an extended Kalman filter on the low-frequency position and velocity \
(with the hull's drag and the thrust), the current, a slow force and the first-order wave motion; per Euler angle a filter with the \
gyro's bias. Parameter <code>observer</code>: 1 = kf (noise filtering), 2 = wave_filter (the default: the controller gets the \
low-frequency motion and does not fight every wave). The defaults are the harbour's sensors and sea (docs/navigation.md).</p>\n\
<h2>How to wire it</h2>\n<p>Inputs: OdinPlant's <code>eta_measured</code>, <code>nu_measured</code> and <code>sensor_count</code> \
(a count that moved marks a new reading of its group), the thrust <code>F_th</code> (N) and <code>thruster_health</code> applied over \
the step. Outputs <code>eta_hat</code>, <code>nu_hat</code> go to the controller's <code>eta</code>, <code>nu</code>. The outputs are \
the estimate after the last step (no direct feedthrough): step the observer after the plant, so that each doStep(t, h) gets the \
readings at t + h and the thrust the plant was given over [t, t + h]. The observer starts on the readings set in initialization \
mode; every communication step must have the length of the first (its discretisation is built for it).</p>";

const CLOSED_LOOP_ABOUT: &str = "<p>The paper's <b>whole experiment as one FMU</b>: the ODIN plant (rapier3d-f64, Fossen's \
hydrodynamics) in a scenario's ocean, the navigation observer and the adaptive region tracking controller with its fault-tolerant \
thrust allocation, on scenario.md's circular path, stepped every 0.01 s in the order of <code>odin-sim</code>'s master. Its outputs \
are <code>odin-sim</code>'s run for the same settings, sample for sample: <code>fmpy simulate OdinClosedLoop.fmu --stop-time 150</code> \
is the paper's case 1 under region control, without a master loop, and <code>fmpy simulate OdinClosedLoop.fmu --start-values \
scenario 1 observer 2 law 1 --stop-time 300</code> is <code>odin-sim --scenario scenarios/harbour.toml --law 1 --observer \
wave_filter</code>'s.</p>\n\
<h2>How to use it</h2>\n<p>No inputs. Parameters: <code>scenario</code> (0 odin-sim's default: calm water, ideal sensors; 1 \
scenarios/harbour.toml: seabed, pier piling, varying current, JONSWAP waves, noisy sensors; 2 scenarios/coarse_plant.toml), \
<code>observer</code> (0 none, 1 kf, 2 wave_filter, as odin-sim's <code>--observer</code>), <code>kappa_r</code> (0.25 region \
control, 0.001 conventional tracking), <code>law</code>, <code>allocator</code>, and the faults: <code>thruster_fails[i]</code> \
true makes thruster i fail completely at <code>fault_time</code> (the paper's case 2: [1] and [5] at 120 s; none, the default, is \
case 1); all apply on top of the scenario, as odin-sim's flags on top of a scenario file. Outputs: the true pose <code>eta</code> \
and body velocity <code>nu</code>, the pose the controller was given <code>eta_hat</code>, the path's <code>eta_d</code> with its \
derivatives, the commands <code>F_th</code>, <code>thruster_health</code>, <code>inside_region</code> and \
<code>total_input</code>, Table 1's total input (N·s) up to the output's time. A communication step is a whole number of 0.01 s \
steps.</p>";

const DAHLQUIST_ABOUT: &str =
    "<p>The Dahlquist test equation ẋ = −k x, a minimal FMU of the fmi-shell crate for checking \
importers and the FMI plumbing (not part of the vehicle).</p>";

pub const FMUS: &[Fmu] = &[
    Fmu {
        package: "controller-fmu",
        model_identifier: "OdinRegionController",
        file_stem: "OdinRegionController",
        top_level_description: true,
        fmi: Fmi::V2,
        about: CONTROLLER_ABOUT,
        icon: Glyph::Controller,
    },
    Fmu {
        package: "plant-fmu",
        model_identifier: "OdinPlant",
        file_stem: "OdinPlant",
        top_level_description: false,
        fmi: Fmi::V2,
        about: PLANT_ABOUT,
        icon: Glyph::Plant,
    },
    Fmu {
        package: "dahlquist-fmu",
        model_identifier: "Dahlquist",
        file_stem: "Dahlquist",
        top_level_description: false,
        fmi: Fmi::V2,
        about: DAHLQUIST_ABOUT,
        icon: Glyph::Dahlquist,
    },
    // The plant's library again, through its FMI 3.0 symbols.
    Fmu {
        package: "plant-fmu",
        model_identifier: "OdinPlant3",
        file_stem: "OdinPlant3",
        top_level_description: false,
        fmi: Fmi::V3,
        about: PLANT_ABOUT,
        icon: Glyph::Plant,
    },
    // The controller's library again, through its FMI 3.0 symbols.
    Fmu {
        package: "controller-fmu",
        model_identifier: "OdinRegionController3",
        file_stem: "OdinRegionController3",
        top_level_description: false,
        fmi: Fmi::V3,
        about: CONTROLLER_ABOUT,
        icon: Glyph::Controller,
    },
    // The observer's library, through its FMI 2.0 and its FMI 3.0 symbols.
    Fmu {
        package: "navigation-fmu",
        model_identifier: "OdinNavigation",
        file_stem: "OdinNavigation",
        top_level_description: false,
        fmi: Fmi::V2,
        about: NAVIGATION_ABOUT,
        icon: Glyph::Navigation,
    },
    Fmu {
        package: "navigation-fmu",
        model_identifier: "OdinNavigation3",
        file_stem: "OdinNavigation3",
        top_level_description: false,
        fmi: Fmi::V3,
        about: NAVIGATION_ABOUT,
        icon: Glyph::Navigation,
    },
    // The closed loop's library, through its FMI 2.0 and its FMI 3.0 symbols.
    Fmu {
        package: "closed-loop-fmu",
        model_identifier: "OdinClosedLoop",
        file_stem: "OdinClosedLoop",
        top_level_description: false,
        fmi: Fmi::V2,
        about: CLOSED_LOOP_ABOUT,
        icon: Glyph::Controller,
    },
    Fmu {
        package: "closed-loop-fmu",
        model_identifier: "OdinClosedLoop3",
        file_stem: "OdinClosedLoop3",
        top_level_description: false,
        fmi: Fmi::V3,
        about: CLOSED_LOOP_ABOUT,
        icon: Glyph::Controller,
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

/// `--packages`: the FMU packages a comma-separated list names, each checked against [`FMUS`].
pub fn packages(list: &str) -> crate::Result<Vec<String>> {
    let mut known: Vec<&str> = Vec::new();
    for f in FMUS {
        if !known.contains(&f.package) {
            known.push(f.package);
        }
    }
    list.split(',')
        .map(str::trim)
        .map(|p| {
            if known.contains(&p) {
                Ok(p.to_string())
            } else {
                Err(format!("--packages: unknown FMU package {p:?} (known: {})", known.join(", ")))
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    #[test]
    fn packages_names_an_unknown_package() {
        assert_eq!(
            super::packages("plant-fmu, dahlquist-fmu").unwrap(),
            ["plant-fmu", "dahlquist-fmu"]
        );
        let e = super::packages("plant-fmu,plant").unwrap_err();
        assert!(e.contains("\"plant\"") && e.contains("controller-fmu"), "{e}");
    }
}
