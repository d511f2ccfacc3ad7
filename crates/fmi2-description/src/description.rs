//! What a `modelDescription.xml` says, as the one reader ([`crate::reader`]) gives it: the
//! model's identity and interface flags, the default experiment, the unit definitions, the
//! variables and the model structure, for FMI 2.0 and FMI 3.0 alike.

use std::fmt;

/// One `<ScalarVariable>` and its type element, attributes as written (FMI defaults filled in).
#[derive(Clone, Debug, PartialEq)]
pub struct Variable {
    /// The variable's name, e.g. `natural_frequency[1]`.
    pub name: String,
    /// Its value reference.
    pub value_reference: u32,
    /// Its description (empty when the attribute is absent).
    pub description: String,
    /// FMI 2.0 default when absent: `local`.
    pub causality: String,
    /// FMI 2.0 default when absent: `continuous`.
    pub variability: String,
    /// The `initial` attribute, if written.
    pub initial: Option<String>,
    /// `Real`, `Integer`, `Boolean`, `String` or `Enumeration`.
    pub type_name: String,
    /// The unit of the variable, or of its declared type when the variable names none.
    pub unit: Option<String>,
    /// The type element's `start`, as written.
    pub start: Option<String>,
    /// The type element's `min`, as written.
    pub min: Option<String>,
    /// The type element's `max`, as written.
    pub max: Option<String>,
    /// The `derivative` attribute, as written: the index of the state (FMI 2.0) or its value
    /// reference (FMI 3.0) whose derivative this variable is.
    pub derivative: Option<String>,
    /// The `start` of each `<Dimension>` of an FMI 3.0 array variable (empty for a scalar).
    pub dimensions: Vec<String>,
}

/// One `<Unit>` of the UnitDefinitions.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct UnitDefinition {
    /// Its name.
    pub name: String,
    /// The attributes of its `<BaseUnit>` (exponents, `factor`, `offset`), if it has one.
    pub base_unit: Option<Vec<(String, String)>>,
}

/// One entry of the `<ModelStructure>`.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Unknown {
    /// What it lists: `Outputs`, `Derivatives` or `InitialUnknowns` (FMI 2.0, the parent of the
    /// `<Unknown>`), or `Output`, `ContinuousStateDerivative`, `ClockedState`,
    /// `InitialUnknown` or `EventIndicator` (FMI 3.0, the element itself).
    pub kind: String,
    /// The variable: its `index` (FMI 2.0) or its `valueReference` (FMI 3.0), as written.
    pub reference: String,
    /// `dependencies`, as written (None when absent, which differs from empty).
    pub dependencies: Option<String>,
    /// `dependenciesKind`, as written.
    pub dependencies_kind: Option<String>,
}

/// The `<DefaultExperiment>` attributes.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct DefaultExperiment {
    /// `startTime`, as written.
    pub start_time: Option<String>,
    /// `stopTime`, as written.
    pub stop_time: Option<String>,
    /// `tolerance`, as written.
    pub tolerance: Option<String>,
    /// `stepSize`, as written.
    pub step_size: Option<String>,
}

/// What the project reads of a model description.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ModelDescription {
    /// `fmiVersion` (must be `2.0` for the project's FMUs).
    pub fmi_version: String,
    /// `modelName`.
    pub model_name: String,
    /// `guid`, as written.
    pub guid: String,
    /// `description` (empty when absent).
    pub description: String,
    /// `version`, if written.
    pub version: Option<String>,
    /// `generationTool`, if written.
    pub generation_tool: Option<String>,
    /// `modelIdentifier` of the `<CoSimulation>` element; `None` if there is none.
    pub cs_model_identifier: Option<String>,
    /// Every attribute of `<CoSimulation>` but the identifier, in document order.
    pub cs_flags: Vec<(String, String)>,
    /// Every attribute of `<ModelExchange>` but the identifier, in document order.
    pub me_flags: Vec<(String, String)>,
    /// `variableNamingConvention`, if written.
    pub variable_naming_convention: Option<String>,
    /// Whether the description also declares `<ModelExchange>`.
    pub has_model_exchange: bool,
    /// `modelIdentifier` of the `<ModelExchange>` element, if there is one.
    pub me_model_identifier: Option<String>,
    /// `numberOfEventIndicators` of the root element, as written.
    pub number_of_event_indicators: Option<String>,
    /// The `index` of each `<ModelStructure><Derivatives><Unknown>` (FMI 2.0) or the
    /// `valueReference` of each `<ContinuousStateDerivative>` (FMI 3.0), as written, in
    /// document order: one per continuous state.
    pub derivatives: Vec<String>,
    /// Every entry of the `<ModelStructure>`, in document order.
    pub structure: Vec<Unknown>,
    /// The `<DefaultExperiment>`, if any.
    pub default_experiment: Option<DefaultExperiment>,
    /// `<Unit name=…>` of the UnitDefinitions, in document order.
    pub units: Vec<String>,
    /// The same units with their base units.
    pub unit_definitions: Vec<UnitDefinition>,
    /// `(name, description)` of each `<Category>` of the LogCategories, in document order.
    pub log_categories: Vec<(String, String)>,
    /// Every `<ScalarVariable>`, in document order (index = position + 1).
    pub variables: Vec<Variable>,
}

/// Why a model description could not be read.
#[derive(Debug, Clone, PartialEq)]
pub struct DescriptionError(
    /// What is wrong, for the message.
    pub String,
);

impl fmt::Display for DescriptionError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "modelDescription.xml: {}", self.0)
    }
}

impl std::error::Error for DescriptionError {}

impl ModelDescription {
    /// The variable of that name.
    pub fn variable_named(&self, name: &str) -> Option<&Variable> {
        self.variables.iter().find(|v| v.name == name)
    }

    /// Variables in the order a reader wants them: inputs, outputs, parameters, calculated
    /// parameters, then the rest; document order within each group.
    pub fn variables_for_display(&self) -> Vec<&Variable> {
        let rank = |c: &str| match c {
            "input" => 0,
            "output" => 1,
            "parameter" => 2,
            "calculatedParameter" => 3,
            "independent" => 4,
            _ => 5,
        };
        let mut v: Vec<&Variable> = self.variables.iter().collect();
        v.sort_by_key(|x| rank(&x.causality)); // stable: keeps document order within a group
        v
    }
}
