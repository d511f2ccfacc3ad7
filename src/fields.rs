//! The plant's field table: which part of the model each value reference of
//! `modelDescription.xml` reads or writes. Names, types, causality, variability and bounds are
//! the description's (the generated [`VARIABLES`](crate::VARIABLES)); this table adds only
//! where a value lives, in the glue's one form ([`fmi2_export::Field`]), so nothing of the
//! description is typed twice and the glue gets and sets every variable through it.

use fmi2_export::Field;

use crate::exchange::Slot;

use crate::model::{GaugeElement, HubDrive, Inputs, Preset};
use crate::params::PlantParameters;
use crate::plant::{Plant, PlantOutputs};
use crate::vr;

/// The field of one of the plant's variables.
pub type PlantField = Field<PlantParameters, Inputs, PlantOutputs, Plant>;

use Field::{Boolean, Calculated, Choice, Input, Integer, Output, Real};

/// `entries` and the locals of Model Exchange's states: `der(motor_speed)` (1000) and the modal
/// slots `k` (value references 1000 + k, 1100 + k, 1200 + k for q, q̇, q̈), one accessor of
/// [`Plant::modal_slot`] per slot, as the table takes plain functions.
macro_rules! with_modal_slots {
    ([$($entry:expr),* $(,)?], [$($k:literal),*]) => {
        &[
            $($entry,)*
            (vr::DER_MOTOR_SPEED_, Calculated(|m, ctx| m.hub_rate(ctx))),
            $(
                (1000 + $k, Calculated(|m, ctx| m.modal_slot(ctx, Slot::Displacement, $k))),
                (1100 + $k, Calculated(|m, ctx| m.modal_slot(ctx, Slot::Velocity, $k))),
                (1200 + $k, Calculated(|m, ctx| m.modal_slot(ctx, Slot::Acceleration, $k))),
            )*
        ]
    };
}

/// Every variable of the description, by value reference.
pub const FIELDS: &[(u32, PlantField)] = with_modal_slots!(
    [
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
                rate: Some(|i| &mut i.motor_acceleration_rate),
            },
        ),
        (
            vr::ACTUATOR_VOLTAGE,
            Input {
                value: |i| &mut i.actuator_voltage,
                rate: Some(|i| &mut i.actuator_voltage_rate),
            },
        ),
        (vr::STRAIN, Output(|y| y.link.strain)),
        (vr::TIP_DEFLECTION, Output(|y| y.link.tip_deflection)),
        (vr::MOTOR_ANGLE, Output(|y| y.link.motor_angle)),
        (vr::MOTOR_SPEED, Output(|y| y.link.motor_speed)),
        (vr::ACTUATOR_MOMENT, Output(|y| y.link.actuator_moment)),
        (vr::HUB_TORQUE, Output(|y| y.hub_torque)),
        (vr::MOTOR_TORQUE, Output(|y| y.motor_torque)),
        (vr::HUB_INERTIA, Real(|p| &mut p.hub_inertia)),
        (vr::LINK_INERTIA, Calculated(|m, ctx| m.link_inertia(ctx))),
        (
            vr::DRIVE_TORQUE,
            Input {
                value: |i| &mut i.drive_torque,
                rate: Some(|i| &mut i.drive_torque_rate),
            },
        ),
        (vr::HUB_ACCELERATION, Output(|y| y.hub_acceleration)),
        (vr::HUB_FRICTION, Real(|p| &mut p.hub_friction)),
        (
            vr::HUB_DRIVE,
            Choice {
                get: |p| match p.hub_drive {
                    HubDrive::Prescribed => 1,
                    HubDrive::Torque => 2,
                },
                set: |p, x| {
                    p.hub_drive = match x {
                        1 => HubDrive::Prescribed,
                        2 => HubDrive::Torque,
                        _ => return Err("must be 1 (prescribed motor_acceleration) or 2 (torque)"),
                    };
                    Ok(())
                },
            },
        ),
        (
            vr::NATURAL_FREQUENCY_1,
            Calculated(|m, ctx| m.natural_frequency(ctx, 1)),
        ),
        (
            vr::NATURAL_FREQUENCY_2,
            Calculated(|m, ctx| m.natural_frequency(ctx, 2)),
        ),
        (
            vr::NATURAL_FREQUENCY_3,
            Calculated(|m, ctx| m.natural_frequency(ctx, 3)),
        ),
        (
            vr::NATURAL_FREQUENCY_4,
            Calculated(|m, ctx| m.natural_frequency(ctx, 4)),
        ),
        (
            vr::NATURAL_FREQUENCY_5,
            Calculated(|m, ctx| m.natural_frequency(ctx, 5)),
        ),
        (
            vr::MODEL,
            Choice {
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
            Choice {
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
            Choice {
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
        (vr::ME_MODES, Integer(|p| &mut p.me_modes)),
        (
            vr::ME_STATIC_CORRECTION,
            Boolean(|p| &mut p.me_static_correction),
        ),
    ],
    [
        1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25,
        26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44
    ]
);

#[cfg(test)]
mod tests {
    /// One field per variable of the description, each of its variable's type and causality,
    /// and the plant's defaults equal to the description's start values.
    #[test]
    fn the_table_serves_the_description() {
        fmi2_export::table_check::<crate::Plant>().unwrap();
    }
}
