//! The `<TypeDefinitions>` of a generated FMI 3.0 description: one `<Float64Type>` per
//! distinct unit that its Float64 variables use, and the `declaredType` each of those
//! variables names instead of writing the unit itself.
//!
//! Why: FMI 3.0 lets a Float64 variable carry `unit` directly or through a type definition.
//! The type definition is the idiom of FMI 3.0 exporters (the Modelica Reference-FMUs declare
//! `<Float64Type name="…" unit="…"/>` and `declaredType` on the variables), and it is the only
//! form some importers read: rust-fmi's `fmi-schema` 0.8.0 has no `unit` on a Float64 variable
//! and refuses one, while its Float64 type definition has it. The unit information is the same
//! either way: [`super::check_fmi3`] compares each variable's unit, resolved through its
//! declared type, with the FMI 2.0 unit.
//!
//! Naming: the type of unit `u` is named `u` itself (`<Float64Type name="rad/s" unit="rad/s"/>`,
//! `declaredType="rad/s"`). Type and unit names are separate namespaces in FMI 3.0, the FMI 2.0
//! descriptions give no `quantity` to name a type after, and a name equal to the unit is one a
//! reader can check by eye. No `quantity` is written, for the same reason: the FMI 2.0
//! description does not say one.

use crate::description::{ModelDescription, Variable};

/// The declared type of a Float64 variable of unit `unit`.
pub(crate) fn type_name(unit: &str) -> &str {
    unit
}

/// The units that need a `<Float64Type>`, in the order of the `<UnitDefinitions>` (then any
/// other in document order): the units of the Float64 variables, and `time`'s (`s`) when it
/// gets one.
pub(crate) fn float64_units<'a>(
    md: &'a ModelDescription,
    time_unit: Option<&'a str>,
) -> Vec<&'a str> {
    let used: Vec<&str> = md
        .variables
        .iter()
        .filter(|v: &&Variable| v.type_name == "Real")
        .filter_map(|v| v.unit.as_deref())
        .chain(time_unit)
        .collect();
    let mut out: Vec<&str> = Vec::new();
    let defined = md.unit_definitions.iter().map(|u| u.name.as_str());
    for u in defined.chain(used.iter().copied()) {
        if used.contains(&u) && !out.contains(&u) {
            out.push(u);
        }
    }
    out
}

/// Writes the `<TypeDefinitions>` element for `units` (nothing when there are none).
pub(crate) fn write_type_definitions(s: &mut String, units: &[&str]) {
    if units.is_empty() {
        return;
    }
    s.push_str("  <TypeDefinitions>\n");
    for u in units {
        s.push_str("    <Float64Type");
        super::attr(s, "name", type_name(u));
        super::attr(s, "unit", u);
        s.push_str("/>\n");
    }
    s.push_str("  </TypeDefinitions>\n");
}
