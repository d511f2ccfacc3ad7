//! The plant's one field table: which part of the model each value reference of
//! `modelDescription.xml` reads or writes. Names, types, causality, variability and bounds are
//! the description's (the generated [`VARIABLES`](crate::VARIABLES)); this table adds only
//! where a value lives, so nothing of the description is typed twice.

use crate::model::{GaugeElement, Inputs, Outputs, Parameters, Preset};
use crate::vr;

/// Where a variable's value lives.
pub enum Field {
    /// A Real parameter.
    Real(fn(&mut Parameters) -> &mut f64),
    /// A Real input: its value and the rate fmi2SetRealInputDerivatives sets.
    Input {
        /// The input's value at the FMU's time.
        value: fn(&mut Inputs) -> &mut f64,
        /// Its first derivative over the next step.
        rate: fn(&mut Inputs) -> &mut f64,
    },
    /// A Real output of the built model.
    Output(fn(&Outputs) -> f64),
    /// `natural_frequency[k]`, k = 1..=5, of the built model at its initial hub speed.
    NaturalFrequency(usize),
    /// An Integer parameter: read, and written or refused with the reason.
    Integer {
        /// The parameter's value.
        get: fn(&Parameters) -> i32,
        /// Takes a value within the declared range, or says why the model cannot.
        set: fn(&mut Parameters, i32) -> Result<(), &'static str>,
    },
    /// A Boolean parameter.
    Boolean(fn(&mut Parameters) -> &mut bool),
}

use Field::{Boolean, Input, Integer, NaturalFrequency, Output, Real};

/// Every variable of the description, by value reference.
pub const FIELDS: &[(u32, Field)] = &[
    (vr::LINK_LENGTH, Real(|p| &mut p.link.length)),
    (
        vr::LINK_YOUNGS_MODULUS,
        Real(|p| &mut p.link.youngs_modulus),
    ),
    (vr::LINK_AREA, Real(|p| &mut p.link.area)),
    (vr::LINK_AREA_MOMENT, Real(|p| &mut p.link.area_moment)),
    (vr::LINK_DENSITY, Real(|p| &mut p.link.density)),
    (vr::CLAMP_LENGTH, Real(|p| &mut p.clamp.length)),
    (
        vr::CLAMP_YOUNGS_MODULUS,
        Real(|p| &mut p.clamp.youngs_modulus),
    ),
    (vr::CLAMP_AREA, Real(|p| &mut p.clamp.area)),
    (vr::CLAMP_AREA_MOMENT, Real(|p| &mut p.clamp.area_moment)),
    (vr::CLAMP_DENSITY, Real(|p| &mut p.clamp.density)),
    (vr::ACTUATOR_LENGTH, Real(|p| &mut p.actuator.length)),
    (
        vr::ACTUATOR_YOUNGS_MODULUS,
        Real(|p| &mut p.actuator.youngs_modulus),
    ),
    (vr::ACTUATOR_AREA, Real(|p| &mut p.actuator.area)),
    (
        vr::ACTUATOR_AREA_MOMENT,
        Real(|p| &mut p.actuator.area_moment),
    ),
    (vr::ACTUATOR_DENSITY, Real(|p| &mut p.actuator.density)),
    (vr::STIFFNESS_DAMPING, Real(|p| &mut p.stiffness_damping)),
    (vr::MASS_DAMPING, Real(|p| &mut p.mass_damping)),
    (vr::GAUGE_POSITION, Real(|p| &mut p.gauge_position)),
    (vr::INITIAL_ANGLE, Real(|p| &mut p.initial_angle)),
    (vr::INITIAL_SPEED, Real(|p| &mut p.initial_speed)),
    (vr::PIEZO_CONSTANT, Real(|p| &mut p.piezo_constant)),
    (vr::LINK_THICKNESS, Real(|p| &mut p.link_thickness)),
    (vr::VOLTAGE_MIN, Real(|p| &mut p.voltage_min)),
    (vr::VOLTAGE_MAX, Real(|p| &mut p.voltage_max)),
    (
        vr::MOTOR_ACCELERATION,
        Input {
            value: |i| &mut i.motor_acceleration,
            rate: |i| &mut i.motor_acceleration_rate,
        },
    ),
    (
        vr::ACTUATOR_VOLTAGE,
        Input {
            value: |i| &mut i.actuator_voltage,
            rate: |i| &mut i.actuator_voltage_rate,
        },
    ),
    (vr::STRAIN, Output(|y| y.strain)),
    (vr::TIP_DEFLECTION, Output(|y| y.tip_deflection)),
    (vr::MOTOR_ANGLE, Output(|y| y.motor_angle)),
    (vr::MOTOR_SPEED, Output(|y| y.motor_speed)),
    (vr::ACTUATOR_MOMENT, Output(|y| y.actuator_moment)),
    (vr::NATURAL_FREQUENCY_1, NaturalFrequency(1)),
    (vr::NATURAL_FREQUENCY_2, NaturalFrequency(2)),
    (vr::NATURAL_FREQUENCY_3, NaturalFrequency(3)),
    (vr::NATURAL_FREQUENCY_4, NaturalFrequency(4)),
    (vr::NATURAL_FREQUENCY_5, NaturalFrequency(5)),
    (
        vr::MODEL,
        Integer {
            get: |p| match p.preset {
                Preset::ModelI => 1,
                Preset::ModelII => 2,
            },
            set: |p, x| {
                p.preset = match x {
                    1 => Preset::ModelI,
                    2 => Preset::ModelII,
                    _ => return Err("must be 1 or 2"),
                };
                Ok(())
            },
        },
    ),
    (
        vr::MESH_REFINEMENT,
        Integer {
            get: |p| p.mesh_refinement as i32,
            set: |p, x| {
                p.mesh_refinement = usize::try_from(x)
                    .ok()
                    .filter(|&n| n >= 1)
                    .ok_or("must be >= 1")?;
                Ok(())
            },
        },
    ),
    (
        vr::GEOMETRIC_STIFFENING,
        Boolean(|p| &mut p.geometric_stiffening),
    ),
    (
        vr::GAUGE_ELEMENT,
        Integer {
            get: |p| match p.gauge_element {
                GaugeElement::Outboard => 1,
                GaugeElement::Inboard => 2,
                GaugeElement::Mean => 3,
            },
            set: |p, x| {
                p.gauge_element = match x {
                    1 => GaugeElement::Outboard,
                    2 => GaugeElement::Inboard,
                    3 => GaugeElement::Mean,
                    _ => return Err("must be 1 (outboard), 2 (inboard) or 3 (mean)"),
                };
                Ok(())
            },
        },
    ),
    (
        vr::ACTUATOR_STIFFNESS,
        Boolean(|p| &mut p.actuator_stiffness),
    ),
];

/// The field of value reference `vr`, if the plant has one.
pub fn field(vr: u32) -> Option<&'static Field> {
    FIELDS.iter().find(|(r, _)| *r == vr).map(|(_, f)| f)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Causality, Type, VARIABLES};

    /// Each field's kind agrees with the description's type and causality, and the table has
    /// one field per variable (so the description and the model cannot drift apart silently).
    #[test]
    fn the_table_covers_the_description_once() {
        assert_eq!(FIELDS.len(), VARIABLES.len());
        for v in VARIABLES {
            let f = field(v.vr).unwrap_or_else(|| panic!("{} has no field", v.name));
            let (ty, causality) = match f {
                Real(_) => (Type::Real, Causality::Parameter),
                Input { .. } => (Type::Real, Causality::Input),
                Output(_) => (Type::Real, Causality::Output),
                NaturalFrequency(_) => (Type::Real, Causality::CalculatedParameter),
                Integer { .. } => (Type::Integer, Causality::Parameter),
                Boolean(_) => (Type::Boolean, Causality::Parameter),
            };
            assert_eq!((v.ty, v.causality), (ty, causality), "{}", v.name);
        }
    }
}
