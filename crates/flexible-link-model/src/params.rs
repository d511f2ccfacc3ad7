//! The model's parameters, their defaults (Table I of the paper, docs/MODEL.md, section
//! Parameters (Table I)) and their validation.
//!
//! Parameter names in errors are the FMU's variable names, so a master's log points at the
//! variable the user set.

use serde::{Deserialize, Serialize};
use thiserror::Error;

/// One uniform part of the beam: its length and its section's properties.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Section {
    /// Length along the beam [m].
    pub length: f64,
    /// Young's modulus E [Pa].
    pub youngs_modulus: f64,
    /// Cross-section area S [m²].
    pub area: f64,
    /// Area moment of the section about its bending axis Iz [m⁴].
    pub area_moment: f64,
    /// Density ρ [kg/m³].
    pub density: f64,
}

impl Section {
    /// Bending stiffness EI [N·m²].
    pub fn bending_stiffness(&self) -> f64 {
        self.youngs_modulus * self.area_moment
    }

    /// Mass per unit length ρS [kg/m].
    pub fn mass_per_length(&self) -> f64 {
        self.density * self.area
    }

    /// (length, E, S, Iz, ρ): the order of the FMU names in [`SectionNames`].
    pub fn values(&self) -> [f64; 5] {
        [
            self.length,
            self.youngs_modulus,
            self.area,
            self.area_moment,
            self.density,
        ]
    }
}

/// FMU names of a section's (length, E, S, Iz, ρ).
pub type SectionNames = [&'static str; 5];

/// FMU names of the link's section.
pub const LINK_NAMES: SectionNames = [
    "link_length",
    "link_youngs_modulus",
    "link_area",
    "link_area_moment",
    "link_density",
];
/// FMU names of the clamp part's section.
pub const CLAMP_NAMES: SectionNames = [
    "clamp_length",
    "clamp_youngs_modulus",
    "clamp_area",
    "clamp_area_moment",
    "clamp_density",
];
/// FMU names of the actuator's section.
pub const ACTUATOR_NAMES: SectionNames = [
    "actuator_length",
    "actuator_youngs_modulus",
    "actuator_area",
    "actuator_area_moment",
    "actuator_density",
];

/// The two meshes of the paper.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Preset {
    /// Clamp part (1 element) and bare link (5 elements); no actuator.
    ModelI,
    /// Clamp part, actuator element, link element up to the gauge node, 19 link elements.
    ModelII,
}

/// Which element's curvature a gauge placed exactly on a node reads. The FE curvature is
/// piecewise linear, so it jumps at a node; off the nodes the three readings agree
/// (docs/MODEL.md, section Strain gauge).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum GaugeElement {
    /// The element outboard of the node (the default).
    #[default]
    Outboard,
    /// The element inboard of the node: at the actuator's outer node, a sensor collocated
    /// with the actuator.
    Inboard,
    /// The mean of the two.
    Mean,
}

/// What drives the hub (docs/MODEL.md, section Torque-driven hub).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum HubDrive {
    /// θ̈ is the input; the hub torque is an output.
    #[default]
    Prescribed,
    /// A drive torque is the input; θ, θ̇ and θ̈ follow from the coupled equations.
    Torque,
}

/// Everything that defines one run of the model.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Parameters {
    /// Which of the paper's meshes (docs/MODEL.md, section Meshes).
    pub preset: Preset,
    /// Every element of the preset is split into this many equal elements.
    pub mesh_refinement: usize,
    /// The link (the flexible aluminium beam).
    pub link: Section,
    /// The clamp part between the motor shaft and the link.
    pub clamp: Section,
    /// The actuator's own section; in Model II it adds to the link's over the actuator span.
    pub actuator: Section,
    /// Stiffness-proportional damping α [s]: C = αK + βM.
    pub stiffness_damping: f64,
    /// Mass-proportional damping β [1/s].
    pub mass_damping: f64,
    /// Piezo constant d1 [N·m/V]: the moment pair is m = d1·E.
    pub piezo_constant: f64,
    /// Link thickness h [m]: the gauge reads ε = −(h/2)·v″.
    pub link_thickness: f64,
    /// Gauge position x_s from the motor axis [m].
    pub gauge_position: f64,
    /// Which element a gauge on a node reads.
    pub gauge_element: GaugeElement,
    /// Whether Model II's actuator element adds the patch's own EI to the link's (it always
    /// adds the patch's mass); false leaves only the link's stiffness, as a simple model might.
    pub actuator_stiffness: bool,
    /// Driver limits [V]: the applied voltage is clamped to [voltage_min, voltage_max].
    pub voltage_min: f64,
    /// Upper driver limit [V].
    pub voltage_max: f64,
    /// Initial motor angle θ(0) [rad].
    pub initial_angle: f64,
    /// Initial motor speed θ̇(0) [rad/s].
    pub initial_speed: f64,
    /// Adds the centrifugal (geometric) stiffening θ̇²K_G, which the paper's model leaves out.
    pub geometric_stiffening: bool,
    /// The motor's rotor and hub about the motor axis [kg·m²]: the motor's torque is the hub
    /// torque plus this times θ̈ (docs/MODEL.md, section Hub torque).
    pub hub_inertia: f64,
    /// Whether θ̈ or a drive torque is the input.
    pub hub_drive: HubDrive,
    /// Viscous friction of the hub's bearing in torque mode [N·m·s/rad].
    pub hub_friction: f64,
}

/// Table I of the paper: the link.
pub const TABLE_I_LINK: Section = Section {
    length: 0.350,
    youngs_modulus: 70.3e9,
    area: 1.95e-5,
    area_moment: 2.75e-12,
    density: 2680.0,
};

/// Table I of the paper: the rigid clamp part on the motor shaft (E = 1000 × link).
pub const TABLE_I_CLAMP: Section = Section {
    length: 0.041,
    youngs_modulus: 7.00e13,
    area: 8.09e-4,
    area_moment: 3.06e-8,
    density: 950.0,
};

/// Table I of the paper: the multilayer piezo actuator.
pub const TABLE_I_ACTUATOR: Section = Section {
    length: 0.020,
    youngs_modulus: 44.0e9,
    area: 1.58e-5,
    area_moment: 1.61e-11,
    density: 3330.0,
};

/// The finest mesh the model builds (modelDescription.xml declares the same maximum): r = 20 is
/// 440 elements of Model II, 880 DOFs, whose dense eigen analysis takes about a second; much
/// beyond that a master would wait minutes in initialisation.
pub const MAX_MESH_REFINEMENT: usize = 20;

/// Where the experiment's gauge sits, and where Model II puts a node for it [m].
pub const PRESET_GAUGE_POSITION: f64 = 0.111;

/// The thickness of a rectangular section with Table I's link S and Iz: h = √(12 I / S) [m].
pub fn rectangular_thickness(section: &Section) -> f64 {
    (12.0 * section.area_moment / section.area).sqrt()
}

impl Default for Parameters {
    fn default() -> Self {
        Parameters {
            preset: Preset::ModelII,
            mesh_refinement: 1,
            link: TABLE_I_LINK,
            clamp: TABLE_I_CLAMP,
            actuator: TABLE_I_ACTUATOR,
            stiffness_damping: 2.5e-4,
            mass_damping: 0.0,
            piezo_constant: 1.0e-3,
            link_thickness: rectangular_thickness(&TABLE_I_LINK),
            gauge_position: PRESET_GAUGE_POSITION,
            gauge_element: GaugeElement::Outboard,
            actuator_stiffness: true,
            voltage_min: -150.0,
            voltage_max: 150.0,
            initial_angle: 0.0,
            initial_speed: 0.0,
            geometric_stiffening: false,
            hub_inertia: 0.0,
            hub_drive: HubDrive::Prescribed,
            hub_friction: 0.0,
        }
    }
}

/// A parameter the model cannot run with, named as the FMU names it.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum ParameterError {
    /// A value the model cannot run with.
    #[error("{name} = {value}: {reason}")]
    Invalid {
        /// The parameter's FMU name.
        name: &'static str,
        /// The value refused.
        value: f64,
        /// Why, as the rest of a sentence.
        reason: &'static str,
    },
    /// Parameters each valid on its own but not together: the message names every one of
    /// them with its value.
    #[error("{0}")]
    Inconsistent(String),
    /// A structural parameter changed after the model was built.
    #[error("{name} cannot be changed after initialisation (structural parameter)")]
    NotTunable {
        /// The parameter's FMU name.
        name: &'static str,
    },
}

fn invalid(name: &'static str, value: f64, reason: &'static str) -> ParameterError {
    ParameterError::Invalid {
        name,
        value,
        reason,
    }
}

fn positive(name: &'static str, value: f64) -> Result<(), ParameterError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(invalid(name, value, "must be finite and > 0"))
    }
}

fn non_negative(name: &'static str, value: f64) -> Result<(), ParameterError> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(invalid(name, value, "must be finite and >= 0"))
    }
}

fn finite(name: &'static str, value: f64) -> Result<(), ParameterError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(invalid(name, value, "must be finite"))
    }
}

/// Checks every property of a section, naming the offending one as the FMU does.
pub fn check_section(section: &Section, names: &SectionNames) -> Result<(), ParameterError> {
    for (name, value) in names.iter().zip(section.values()) {
        positive(name, value)?;
    }
    Ok(())
}

impl Parameters {
    /// Parameters of Model I with Table I values (no actuator).
    pub fn model_i() -> Self {
        Parameters {
            preset: Preset::ModelI,
            ..Parameters::default()
        }
    }

    /// Parameters of Model II with Table I values (the default).
    pub fn model_ii() -> Self {
        Parameters::default()
    }

    /// Distance from the motor axis to the link's free end [m].
    pub fn total_length(&self) -> f64 {
        self.clamp.length + self.link.length
    }

    /// Checks everything at once, so the model never starts from parameters it cannot honour.
    /// Checks that depend on the mesh (gauge and actuator placement) are in the mesh builder.
    pub fn validate(&self) -> Result<(), ParameterError> {
        check_section(&self.link, &LINK_NAMES)?;
        check_section(&self.clamp, &CLAMP_NAMES)?;
        check_section(&self.actuator, &ACTUATOR_NAMES)?;
        if self.mesh_refinement == 0 {
            return Err(invalid("mesh_refinement", 0.0, "must be >= 1"));
        }
        if self.mesh_refinement > MAX_MESH_REFINEMENT {
            return Err(invalid(
                "mesh_refinement",
                self.mesh_refinement as f64,
                "must be <= 20: the dense eigen analysis of 44·r DOFs would take minutes",
            ));
        }
        non_negative("stiffness_damping", self.stiffness_damping)?;
        non_negative("mass_damping", self.mass_damping)?;
        self.validate_tunable()?;
        finite("initial_angle", self.initial_angle)?;
        finite("initial_speed", self.initial_speed)?;
        non_negative("hub_inertia", self.hub_inertia)?;
        non_negative("hub_friction", self.hub_friction)?;
        let x = self.gauge_position;
        if !(x.is_finite() && x >= self.clamp.length && x <= self.total_length()) {
            return Err(ParameterError::Inconsistent(format!(
                "gauge_position = {x} must lie on the link, between clamp_length = {} and \
                 clamp_length + link_length = {}",
                self.clamp.length,
                self.total_length()
            )));
        }
        Ok(())
    }

    /// The checks of the parameters a master may change between steps.
    pub fn validate_tunable(&self) -> Result<(), ParameterError> {
        finite("piezo_constant", self.piezo_constant)?;
        positive("link_thickness", self.link_thickness)?;
        finite("voltage_min", self.voltage_min)?;
        finite("voltage_max", self.voltage_max)?;
        if self.voltage_min > self.voltage_max {
            return Err(ParameterError::Inconsistent(format!(
                "voltage_min = {} must not exceed voltage_max = {}",
                self.voltage_min, self.voltage_max
            )));
        }
        // The moment d1·E at either driver limit must be a number.
        if !(self.piezo_constant * self.voltage_min).is_finite()
            || !(self.piezo_constant * self.voltage_max).is_finite()
        {
            return Err(ParameterError::Inconsistent(format!(
                "piezo_constant = {} times voltage_min = {} or voltage_max = {} overflows",
                self.piezo_constant, self.voltage_min, self.voltage_max
            )));
        }
        Ok(())
    }
}

impl Parameters {
    /// The FMU name of the first parameter that differs between `self` and `b`.
    pub fn first_difference(&self, b: &Parameters) -> Option<&'static str> {
        let a = self;
        let sections = [
            (&LINK_NAMES, &a.link, &b.link),
            (&CLAMP_NAMES, &a.clamp, &b.clamp),
            (&ACTUATOR_NAMES, &a.actuator, &b.actuator),
        ];
        for (names, x, y) in sections {
            for (name, (u, v)) in names.iter().zip(x.values().into_iter().zip(y.values())) {
                if u.to_bits() != v.to_bits() {
                    return Some(name);
                }
            }
        }
        let scalars = [
            (
                "stiffness_damping",
                a.stiffness_damping,
                b.stiffness_damping,
            ),
            ("mass_damping", a.mass_damping, b.mass_damping),
            ("gauge_position", a.gauge_position, b.gauge_position),
            ("initial_angle", a.initial_angle, b.initial_angle),
            ("initial_speed", a.initial_speed, b.initial_speed),
            ("hub_inertia", a.hub_inertia, b.hub_inertia),
            ("hub_friction", a.hub_friction, b.hub_friction),
        ];
        for (name, u, v) in scalars {
            if u.to_bits() != v.to_bits() {
                return Some(name);
            }
        }
        if a.preset != b.preset {
            return Some("model");
        }
        if a.mesh_refinement != b.mesh_refinement {
            return Some("mesh_refinement");
        }
        if a.geometric_stiffening != b.geometric_stiffening {
            return Some("geometric_stiffening");
        }
        if a.gauge_element != b.gauge_element {
            return Some("gauge_element");
        }
        if a.actuator_stiffness != b.actuator_stiffness {
            return Some("actuator_stiffness");
        }
        if a.hub_drive != b.hub_drive {
            return Some("hub_drive");
        }
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_i_thickness_is_1_30_mm() {
        let h = rectangular_thickness(&TABLE_I_LINK);
        assert!((h - 1.30e-3).abs() < 0.005e-3, "h = {h}");
    }

    #[test]
    fn defaults_are_valid() {
        Parameters::model_i().validate().unwrap();
        Parameters::model_ii().validate().unwrap();
    }

    #[test]
    fn errors_name_the_parameter_and_value() {
        let mut p = Parameters::default();
        p.link.area_moment = -1.0;
        let e = p.validate().unwrap_err();
        assert_eq!(
            e.to_string(),
            "link_area_moment = -1: must be finite and > 0"
        );

        let mut p = Parameters::default();
        p.clamp.density = f64::NAN;
        assert!(p
            .validate()
            .unwrap_err()
            .to_string()
            .starts_with("clamp_density = NaN"));

        let p = Parameters {
            stiffness_damping: -1e-4,
            ..Parameters::default()
        };
        assert!(p
            .validate()
            .unwrap_err()
            .to_string()
            .starts_with("stiffness_damping"));

        let p = Parameters {
            mesh_refinement: 0,
            ..Parameters::default()
        };
        assert!(p
            .validate()
            .unwrap_err()
            .to_string()
            .starts_with("mesh_refinement"));

        let p = Parameters {
            gauge_position: 0.5,
            ..Parameters::default()
        };
        assert!(p
            .validate()
            .unwrap_err()
            .to_string()
            .starts_with("gauge_position = 0.5"));

        let p = Parameters {
            voltage_min: 10.0,
            voltage_max: 0.0,
            ..Parameters::default()
        };
        assert!(p
            .validate()
            .unwrap_err()
            .to_string()
            .starts_with("voltage_min = 10"));
    }
}
