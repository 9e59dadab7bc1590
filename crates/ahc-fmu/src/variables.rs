//! The FMU's variables: one table, generated from the config schema ([`ahc::params::SCHEMA`]),
//! the time-series columns ([`ahc::scenario::timeseries::columns_of`]) and the plant's state
//! layout ([`ahc::plant::Plant::state_layout`]). `modelDescription.xml`,
//! `documentation/index.html`, docs/interfaces.md and the C API's value references all come
//! from it (docs/interfaces.md §1).

use crate::units;
use ahc::params::{Params, SCHEMA};
use ahc::plant::Plant;
use ahc::scenario::timeseries::{Column, columns_of};
use ahc::schema::{KeyDoc, Rule};
use toml::Value;

/// FMI base type of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Type {
    Real,
    Integer,
    Boolean,
    String,
}

/// FMI 2.0 causality (§2.2.7).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    Input,
    Output,
    Local,
}

/// FMI 2.0 variability (§2.2.7).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    Constant,
    Fixed,
    Continuous,
}

/// The FMU's inputs (docs/interfaces.md §1).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Input {
    ValveCommand,
    PayloadReference,
    Heave,
    HeaveVelocity,
    HeaveAccel,
}

impl Input {
    pub const ALL: [Input; 5] = [
        Input::ValveCommand,
        Input::PayloadReference,
        Input::Heave,
        Input::HeaveVelocity,
        Input::HeaveAccel,
    ];
}

/// The FMU's own parameters: which controller runs, where the heave comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Switch {
    InternalController,
    ExternalHeave,
}

/// What a variable is, for the C API.
#[derive(Debug, Clone, Copy)]
pub enum Role {
    /// A config key (the FMU's start value is the exported config's value).
    Key(&'static KeyDoc),
    Switch(Switch),
    Input(Input),
    /// A time-series column, by its index in [`Table::columns`].
    Output(usize),
    /// The structural sheave count, fixed at export.
    Sheaves,
    /// Continuous state `i` (Model Exchange's; Co-Simulation reports it at the communication
    /// point, as FMI 2.0 lets an importer read every variable).
    State(usize),
    /// Derivative of continuous state `i` (Co-Simulation: under the inputs held).
    Derivative(usize),
}

impl PartialEq for Role {
    fn eq(&self, other: &Role) -> bool {
        match (self, other) {
            (Role::Key(a), Role::Key(b)) => a.key == b.key,
            (Role::Switch(a), Role::Switch(b)) => a == b,
            (Role::Input(a), Role::Input(b)) => a == b,
            (Role::Output(a), Role::Output(b))
            | (Role::State(a), Role::State(b))
            | (Role::Derivative(a), Role::Derivative(b)) => a == b,
            (Role::Sheaves, Role::Sheaves) => true,
            _ => false,
        }
    }
}

/// One scalar variable of `modelDescription.xml`.
#[derive(Debug, Clone)]
pub struct Variable {
    pub name: String,
    pub description: String,
    pub ty: Type,
    pub causality: Causality,
    pub variability: Variability,
    /// FMI unit name (declared in `<UnitDefinitions>`): `"1"` for a dimensionless Real, `None`
    /// for the other types.
    pub unit: Option<&'static str>,
    /// Start value; `None` for calculated variables (outputs, states, derivatives).
    pub start: Option<Value>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub role: Role,
}

/// Config keys that are not parameters of the FMU (prefix match), each with the reason; files
/// (`Rule::Text`: `sea.file`, `vessel.rao`) are not either: the FMU reads none.
pub const NOT_PARAMETERS: &[(&str, &str)] = &[
    (
        "rig.sheaves",
        "structural: the constant `sheaves`, chosen at export (`--sheaves`)",
    ),
    (
        "rig.drive",
        "the catalogue sizing is applied at export; the FMU runs the drive it names",
    ),
    ("sizing.", "the catalogue sizing is applied at export"),
    (
        "lowering.",
        "the LC2 reference: the FMU follows its input `payload_reference_m`",
    ),
    (
        "load_cases.",
        "run lengths and requirements of ahc's load cases, not of the plant",
    ),
    (
        "slip.min_d_over_d",
        "advice of the static design, not used by the plant",
    ),
    (
        "solver.output_interval_s",
        "the importer samples the outputs",
    ),
    (
        "solver.max_steps_per_s",
        "the step budget of ahc's runs: Co-Simulation advances one communication step at a \
         time without one, and Model Exchange runs the importer's solver",
    ),
    ("hil.", "settings of `ahc serve`, the HIL server"),
];

/// What a config key does in the FMU where that differs from `ahc simulate` (prefix match),
/// appended to its description.
pub const PARAMETER_NOTES: &[(&str, &str)] = &[
    (
        "solver.",
        "the integrator of Co-Simulation; Model Exchange ignores it, the importer's solver \
         integrates",
    ),
    (
        "controller.mode",
        "accepted but ignored: Model Exchange always runs the continuous law (its integrator a \
         state), Co-Simulation always the sampled one",
    ),
];

/// Time-series columns that take another name as an FMU output, because an input has theirs.
pub const RENAMED_OUTPUTS: &[(&str, &str)] = &[
    ("heave_m", "rig_heave_m"),
    ("heave_velocity_m_s", "rig_heave_velocity_m_s"),
    ("valve_command", "valve_command_applied"),
];

/// Number of event indicators: the seabed gap `x − x_sb` (docs/model.md §3).
pub const EVENT_INDICATORS: usize = 1;

/// Whether `doc` is a parameter of the FMU.
pub fn is_parameter(doc: &KeyDoc) -> bool {
    !matches!(doc.rule, Rule::Text)
        && !NOT_PARAMETERS
            .iter()
            .any(|(prefix, _)| doc.key.starts_with(prefix))
}

/// The variable table of the plant `params` describes with `rig.sheaves` sheaves.
pub struct Table {
    pub sheaves: u32,
    pub variables: Vec<Variable>,
    /// The outputs' columns, in the order of their [`Role::Output`] indices.
    pub columns: Vec<Column>,
    /// Continuous states: the plant's, then the PI integrator (always present; constant under
    /// the external controller). Model Exchange integrates them; Co-Simulation reports them.
    pub states: usize,
}

impl Table {
    pub fn new(params: &Params) -> ahc::Result<Table> {
        let sheaves = params.rig.sheaves;
        let plant = Plant::hydraulic(params, sheaves)?;
        let config = Value::try_from(params)
            .map_err(|e| ahc::Error::invalid("config", e, "a serializable config"))?;
        let mut variables: Vec<Variable> = SCHEMA
            .iter()
            .filter(|d| is_parameter(d))
            .map(|d| parameter(d, lookup(&config, d.key)))
            .collect();
        variables.extend(switches());
        variables.push(Variable {
            name: "sheaves".into(),
            description:
                "sheave count n (structural: fixed at export, `ahc export-fmu --sheaves N`)".into(),
            ty: Type::Integer,
            causality: Causality::Local,
            variability: Variability::Constant,
            unit: None,
            start: Some(Value::Integer(sheaves.into())),
            min: None,
            max: None,
            role: Role::Sheaves,
        });
        variables.extend(inputs());
        let columns: Vec<Column> = columns_of(sheaves as usize + 1, true, true)
            .into_iter()
            .filter(|c| c.name != "t_s")
            .collect();
        for (i, c) in columns.iter().enumerate() {
            variables.push(Variable {
                name: output_name(&c.name).to_string(),
                description: c.description.clone(),
                ty: Type::Real,
                causality: Causality::Output,
                variability: Variability::Continuous,
                unit: Some(units::of_real(&c.name)),
                start: None,
                min: None,
                max: None,
                role: Role::Output(i),
            });
        }
        let mut layout = plant.state_layout();
        layout.push(ahc::plant::StateInfo {
            name: "integral".into(),
            unit: "rad",
            description: "PI integrator I of the speed loop (internal controller; in \
                          Co-Simulation the sampled controller's, which moves at its samples)"
                .into(),
        });
        let state = |i: usize, s: &ahc::plant::StateInfo, role: fn(usize) -> Role| Variable {
            name: String::new(),
            description: String::new(),
            ty: Type::Real,
            causality: Causality::Local,
            variability: Variability::Continuous,
            unit: Some(if s.unit.is_empty() {
                units::ONE.name
            } else {
                s.unit
            }),
            start: None,
            min: None,
            max: None,
            role: role(i),
        };
        for (i, s) in layout.iter().enumerate() {
            variables.push(Variable {
                name: format!("state.{}", s.name),
                description: format!("state {i}: {}", s.description),
                ..state(i, s, Role::State)
            });
        }
        for (i, s) in layout.iter().enumerate() {
            variables.push(Variable {
                name: format!("der(state.{})", s.name),
                description: format!("time derivative of state {i}"),
                unit: units::rate_of(s.unit).map(|u| u.name),
                ..state(i, s, Role::Derivative)
            });
        }
        Ok(Table {
            sheaves,
            variables,
            columns,
            states: layout.len(),
        })
    }

    /// The variable of value reference `vr` (value references are the table's indices).
    pub fn get(&self, vr: u32) -> Option<&Variable> {
        self.variables.get(vr as usize)
    }

    /// Value reference of the variable named `name`.
    pub fn vr(&self, name: &str) -> Option<u32> {
        self.variables
            .iter()
            .position(|v| v.name == name)
            .map(|i| i as u32)
    }

    /// 1-based index (`<ModelVariables>` order) of the variable with role `role`.
    pub fn index(&self, role: Role) -> Option<usize> {
        self.variables
            .iter()
            .position(|v| v.role == role)
            .map(|i| i + 1)
    }
}

/// The FMU output name of time-series column `column`.
pub fn output_name(column: &str) -> &str {
    RENAMED_OUTPUTS
        .iter()
        .find(|(c, _)| *c == column)
        .map_or(column, |(_, o)| o)
}

fn lookup(table: &Value, dotted: &str) -> Option<Value> {
    dotted
        .split('.')
        .try_fold(table, |v, part| v.get(part))
        .cloned()
}

fn parameter(doc: &'static KeyDoc, start: Option<Value>) -> Variable {
    let (ty, min, max) = match doc.rule {
        Rule::Real { min, max, .. } => (Type::Real, Some(min), Some(max)),
        // fmi2Integer is a 32-bit int: wider ranges (seeds) are cut to it.
        Rule::OddInt { min, max } | Rule::Int { min, max } => {
            let int = |v: i64| v.clamp(i32::MIN.into(), i32::MAX.into()) as f64;
            (Type::Integer, Some(int(min)), Some(int(max)))
        }
        Rule::Bool => (Type::Boolean, None, None),
        Rule::Choice(_) | Rule::Text => (Type::String, None, None),
    };
    let start = match (ty, start) {
        (Type::Real, Some(Value::Integer(i))) => Some(Value::Float(i as f64)),
        (_, s) => s,
    };
    Variable {
        name: doc.key.to_string(),
        description: match PARAMETER_NOTES.iter().find(|(k, _)| doc.key.starts_with(k)) {
            Some((_, note)) => format!(
                "{} (allowed: {}). In the FMU: {note}",
                doc.meaning,
                doc.rule.allowed()
            ),
            None => format!("{} (allowed: {})", doc.meaning, doc.rule.allowed()),
        },
        ty,
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        unit: (ty == Type::Real).then(|| units::of_real(doc.key)),
        start,
        min,
        max,
        role: Role::Key(doc),
    }
}

fn switches() -> [Variable; 2] {
    let switch = |name: &str, description: &str, start, s| Variable {
        name: name.into(),
        description: description.into(),
        ty: Type::Boolean,
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        unit: None,
        start: Some(Value::Boolean(start)),
        min: None,
        max: None,
        role: Role::Switch(s),
    };
    [
        switch(
            "internal_controller",
            "true: the FMU's cascade P-PI (docs/model.md §7) holds `payload_reference_m`; false: \
             the input `valve_command` drives the valve",
            true,
            Switch::InternalController,
        ),
        switch(
            "external_heave",
            "true: the rig heave comes from the inputs `heave_m`, `heave_velocity_m_s`, \
             `heave_accel_m_s2`; false: from the config's [heave]/[sea]/[vessel]",
            false,
            Switch::ExternalHeave,
        ),
    ]
}

fn inputs() -> Vec<Variable> {
    let input = |name: &str, description: &str, bounds: Option<(f64, f64)>, i| Variable {
        name: name.into(),
        description: description.into(),
        ty: Type::Real,
        causality: Causality::Input,
        variability: Variability::Continuous,
        unit: Some(units::of_real(name)),
        start: Some(Value::Float(0.0)),
        min: bounds.map(|b| b.0),
        max: bounds.map(|b| b.1),
        role: Role::Input(i),
    };
    vec![
        input(
            "valve_command",
            "valve command u, -1 … 1 (used when internal_controller = false; clamped)",
            Some((-1.0, 1.0)),
            Input::ValveCommand,
        ),
        input(
            "payload_reference_m",
            "payload position the internal controller holds, relative to the start",
            None,
            Input::PayloadReference,
        ),
        input(
            "heave_m",
            "rig heave z, positive up (used when external_heave = true)",
            None,
            Input::Heave,
        ),
        input(
            "heave_velocity_m_s",
            "rig heave velocity (used when external_heave = true)",
            None,
            Input::HeaveVelocity,
        ),
        input(
            "heave_accel_m_s2",
            "rig heave acceleration (used when external_heave = true)",
            None,
            Input::HeaveAccel,
        ),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use ahc::design::catalog::Catalog;

    fn table() -> Table {
        let (mut p, _) = ahc::pipeline::drive(&Params::default(), &Catalog::embedded(), 7).unwrap();
        p.rig.sheaves = 7;
        Table::new(&p).unwrap()
    }

    #[test]
    fn every_real_has_a_declared_unit() {
        for v in table().variables.iter().filter(|v| v.ty == Type::Real) {
            let unit = v.unit.unwrap_or_else(|| panic!("{} has no unit", v.name));
            assert!(units::by_name(unit).is_some(), "{}: {unit}", v.name);
        }
    }

    #[test]
    fn keys_the_fmu_does_not_use_are_no_parameters_and_the_ignored_ones_say_so() {
        let t = table();
        for key in [
            "hil.watchdog_ms",
            "hil.idle_timeout_s",
            "solver.max_steps_per_s",
        ] {
            assert_eq!(t.vr(key), None, "{key}");
        }
        let description = |key: &str| &t.variables[t.vr(key).unwrap() as usize].description;
        assert!(description("controller.mode").contains("ignored"));
        assert!(description("solver.rel_tol").contains("Co-Simulation"));
    }
}
