//! The variable table type shared by every model: one [`Variable`] per FMI scalar variable,
//! with its name, value reference, causality, variability, unit, description and how it is
//! read or written. Each model declares one static table of these (its single source of
//! truth); the modelDescription, the get/set dispatch, the serialized state's parameter block
//! and the GUID are all derived from it by model-independent code.

use ballscrew_decl::ParamError;
use ballscrew_decl::{Change, ParamAccess, ParamDecl, Range};

/// FMI base type of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// `fmi2Real` (f64).
    Real,
    /// `fmi2Integer` (i32).
    Integer,
    /// `fmi2Boolean`.
    Boolean,
}

/// FMI 2.0 causality.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    /// Set by the user before initialisation (tunable ones also during the run).
    Parameter,
    /// Computed from parameters during initialisation.
    CalculatedParameter,
    /// Set by the master at communication points.
    Input,
    /// Computed by the FMU.
    Output,
    /// Computed by the FMU, not an output: the state derivatives and further Model Exchange
    /// states.
    Local,
}

/// FMI 2.0 variability.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    /// Constant after initialisation.
    Fixed,
    /// May change at communication points after initialisation.
    Tunable,
    /// Changes only at communication points or sample instants.
    Discrete,
    /// Changes continuously in time.
    Continuous,
}

/// FMI 2.0 `initial` attribute.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Initial {
    /// The start value is the value.
    Exact,
    /// Computed during initialisation.
    Calculated,
}

/// A value of any of the three types.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Value {
    /// Real.
    Real(f64),
    /// Integer.
    Integer(i32),
    /// Boolean.
    Boolean(bool),
}

impl Value {
    /// The value as f64 (integers as whole numbers, booleans as 0/1).
    pub fn as_f64(self) -> f64 {
        match self {
            Value::Real(x) => x,
            Value::Integer(n) => n as f64,
            Value::Boolean(b) => b as i32 as f64,
        }
    }
}

/// Where a variable's value lives and how it is read or written, for a model with parameter
/// type `P` and output selector `O`.
pub enum Access<P: 'static, O: 'static> {
    /// A Real parameter: a field of `P`.
    Real(fn(&P) -> f64, fn(&mut P, f64)),
    /// An Integer parameter of `P`; the setter checks codes.
    Integer(fn(&P) -> i32, fn(&mut P, i32) -> Result<(), ParamError>),
    /// A Boolean parameter of `P`.
    Boolean(fn(&P) -> bool, fn(&mut P, bool)),
    /// Real input number i (0-based, dense: 0 … number of inputs − 1).
    Input(usize),
    /// An output or calculated parameter of the given type, read from the running model by
    /// [`FmuModel::output`](super::model::FmuModel::output).
    Output(Kind, O),
}

impl<P, O: Copy> Clone for Access<P, O> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<P, O: Copy> Copy for Access<P, O> {}

/// One FMI scalar variable of a model with parameter type `P` and output selector `O`.
pub struct Variable<P: 'static, O: 'static> {
    /// FMI name (part of the external interface: never renamed).
    pub name: &'static str,
    /// Value reference, unique in the model's table.
    pub vr: u32,
    /// FMI causality.
    pub causality: Causality,
    /// FMI variability.
    pub variability: Variability,
    /// FMI initial; `None` for inputs, where the attribute is not allowed.
    pub initial: Option<Initial>,
    /// Unit name from the model's UnitDefinitions, `None` for dimensionless and non-Real
    /// variables.
    pub unit: Option<&'static str>,
    /// Default display unit, if other than the unit.
    pub display_unit: Option<&'static str>,
    /// One-line description.
    pub description: &'static str,
    /// How to read or write the value.
    pub access: Access<P, O>,
    /// The physical range of a parameter (the modelDescription's `min` and `max`).
    pub range: Option<Range>,
}

impl<P, O: Copy> Clone for Variable<P, O> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<P, O: Copy> Copy for Variable<P, O> {}

impl<P: Default, O: Copy> Variable<P, O> {
    /// The FMI base type, implied by the accessor.
    pub fn kind(&self) -> Kind {
        match self.access {
            Access::Real(..) | Access::Input(_) => Kind::Real,
            Access::Integer(..) => Kind::Integer,
            Access::Boolean(..) => Kind::Boolean,
            Access::Output(kind, _) => kind,
        }
    }

    /// The start value written to the modelDescription: parameters from `P::default()`,
    /// inputs 0; `None` where FMI forbids a start value (calculated variables).
    pub fn start(&self) -> Option<Value> {
        if self.initial == Some(Initial::Calculated) {
            return None;
        }
        let p = P::default();
        match self.access {
            Access::Real(get, _) => Some(Value::Real(get(&p))),
            Access::Integer(get, _) => Some(Value::Integer(get(&p))),
            Access::Boolean(get, _) => Some(Value::Boolean(get(&p))),
            Access::Input(_) => Some(Value::Real(0.0)),
            Access::Output(..) => None,
        }
    }

    /// The parameter's value in `p`, if the variable is a parameter.
    pub fn param_value(&self, p: &P) -> Option<Value> {
        match self.access {
            Access::Real(get, _) => Some(Value::Real(get(p))),
            Access::Integer(get, _) => Some(Value::Integer(get(p))),
            Access::Boolean(get, _) => Some(Value::Boolean(get(p))),
            _ => None,
        }
    }
}

/// A table row with the `initial` attribute FMI implies for its causality: none for inputs,
/// exact for parameters, calculated for calculated parameters and outputs.
#[allow(clippy::too_many_arguments)] // one argument per table column
pub const fn variable<P, O>(
    name: &'static str,
    vr: u32,
    causality: Causality,
    variability: Variability,
    unit: Option<&'static str>,
    display_unit: Option<&'static str>,
    description: &'static str,
    access: Access<P, O>,
) -> Variable<P, O> {
    let initial = match causality {
        Causality::Input => None,
        Causality::Parameter => Some(Initial::Exact),
        Causality::CalculatedParameter | Causality::Output | Causality::Local => {
            Some(Initial::Calculated)
        }
    };
    Variable {
        name,
        vr,
        causality,
        variability,
        initial,
        unit,
        display_unit,
        description,
        access,
        range: None,
    }
}

/// The table row of a declared parameter: causality parameter, initial exact, the
/// declaration's name, value reference, units, description, variability and range.
pub const fn param_row<P, O>(d: &ParamDecl<P>) -> Variable<P, O> {
    let access = match d.access {
        ParamAccess::Real(get, set) => Access::Real(get, set),
        ParamAccess::Integer(get, set) => Access::Integer(get, set),
        ParamAccess::Boolean(get, set) => Access::Boolean(get, set),
    };
    let variability = match d.change {
        Change::Fixed => Variability::Fixed,
        Change::Tunable => Variability::Tunable,
    };
    let range = match d.access {
        ParamAccess::Boolean(..) => None,
        _ => Some(d.range),
    };
    Variable {
        name: d.name,
        vr: d.vr,
        causality: Causality::Parameter,
        variability,
        initial: Some(Initial::Exact),
        unit: d.unit,
        display_unit: d.display_unit,
        description: d.description,
        access,
        range,
    }
}

/// A model's table: its parameter declarations as rows, merged with its other rows (inputs,
/// outputs, calculated parameters) in value-reference order.
pub fn table_with_params<P, O: Copy>(
    decls: &[ParamDecl<P>],
    others: &[Variable<P, O>],
) -> Vec<Variable<P, O>> {
    let mut rows: Vec<Variable<P, O>> = others.to_vec();
    rows.extend(decls.iter().map(param_row));
    rows.sort_by_key(|v| v.vr);
    for pair in rows.windows(2) {
        assert!(
            pair[0].vr != pair[1].vr,
            "value reference {} used twice",
            pair[0].vr
        );
    }
    rows
}

/// The value reference of the variable named `name` in `table`.
///
/// # Panics
/// If there is none: a table naming a variable it lacks is a programming error caught by
/// the tests.
pub fn vr_of<P, O>(table: &[Variable<P, O>], name: &str) -> u32 {
    table
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("no variable named `{name}`"))
        .vr
}

/// The row of `table` with value reference `vr` (an index when references are positions).
pub fn find<P, O>(table: &'static [Variable<P, O>], vr: u32) -> Option<&'static Variable<P, O>> {
    match table.get(vr as usize) {
        Some(v) if v.vr == vr => Some(v),
        _ => table.iter().find(|v| v.vr == vr),
    }
}

/// The row of `table` named `name`.
pub fn find_by_name<P, O>(
    table: &'static [Variable<P, O>],
    name: &str,
) -> Option<&'static Variable<P, O>> {
    table.iter().find(|v| v.name == name)
}

/// A unit: name, SI base-unit exponents (kg, m, s, A, K, mol, cd, rad) and display units with
/// their factors (display = factor · value).
#[derive(Clone, Copy, Debug)]
pub struct Unit {
    /// Unit name, as used by the variables.
    pub name: &'static str,
    /// Exponents of kg, m, s, A, K, mol, cd, rad; `None` where an exponent is not an integer
    /// (FMI 2.0 base-unit exponents are integers).
    pub base: Option<[i32; 8]>,
    /// Display units: name and factor.
    pub display: &'static [(&'static str, f64)],
}

/// Base-unit exponents of kg, m, s, A, rad (K, mol, cd are never needed here).
pub const fn base(kg: i32, m: i32, s: i32, a: i32, rad: i32) -> Option<[i32; 8]> {
    Some([kg, m, s, a, 0, 0, 0, rad])
}

/// The unit table of a model that uses every unit of `first` and adds `more`, in that order
/// (`N` = both lengths; checked when the constant is evaluated).
pub const fn join_units<const N: usize>(first: &[Unit], more: &[Unit]) -> [Unit; N] {
    assert!(
        first.len() + more.len() == N,
        "N must be the sum of the lengths"
    );
    let mut table = [si::M; N];
    let mut i = 0;
    while i < N {
        table[i] = if i < first.len() {
            first[i]
        } else {
            more[i - first.len()]
        };
        i += 1;
    }
    table
}

/// Units that several models define the same way, to list in their unit tables.
pub mod si {
    use super::{base, Unit};

    /// Metre, displayed in mm or µm.
    pub const M: Unit = Unit {
        name: "m",
        base: base(0, 1, 0, 0, 0),
        display: &[("mm", 1e3), ("um", 1e6)],
    };
    /// Second, displayed in ms.
    pub const S: Unit = Unit {
        name: "s",
        base: base(0, 0, 1, 0, 0),
        display: &[("ms", 1e3)],
    };
    /// Kilogram.
    pub const KG: Unit = Unit {
        name: "kg",
        base: base(1, 0, 0, 0, 0),
        display: &[],
    };
    /// Newton.
    pub const N: Unit = Unit {
        name: "N",
        base: base(1, 1, -2, 0, 0),
        display: &[],
    };
    /// Metre per second.
    pub const M_PER_S: Unit = Unit {
        name: "m/s",
        base: base(0, 1, -1, 0, 0),
        display: &[],
    };
    /// Newton second per metre (viscous damping).
    pub const N_S_PER_M: Unit = Unit {
        name: "N.s/m",
        base: base(1, 0, -1, 0, 0),
        display: &[],
    };
    /// Volt.
    pub const V: Unit = Unit {
        name: "V",
        base: base(1, 2, -3, -1, 0),
        display: &[],
    };
}
