//! The one table of FMI variables: names, value references, causality, variability, units,
//! descriptions and how each is read or written. The modelDescription, the get/set dispatch, the
//! serialized FMU state and the GUID are all derived from [`VARIABLES`].

use crate::model::{BallLayout, Derived, ParamError, Params, SolverKind};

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
}

/// FMI 2.0 variability.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    /// Constant after initialisation.
    Fixed,
    /// May change at communication points after initialisation.
    Tunable,
    /// Changes only at communication points (non-Real outputs).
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

/// Where a variable's value lives and how it is read or written.
#[derive(Clone, Copy)]
pub enum Access {
    /// A Real field of [`Params`].
    RealParam(fn(&Params) -> f64, fn(&mut Params, f64)),
    /// An Integer field of [`Params`]; the setter checks codes.
    IntParam(
        fn(&Params) -> i32,
        fn(&mut Params, i32) -> Result<(), ParamError>,
    ),
    /// A Boolean field of [`Params`].
    BoolParam(fn(&Params) -> bool, fn(&mut Params, bool)),
    /// Input i: 0 = F_x … 4 = M_y.
    Input(usize),
    /// State component i (x … w_y).
    State(usize),
    /// Restoring load i: F_Nx … M_Ny.
    Load(usize),
    /// Balls in contact.
    NContact,
    /// Largest ball load.
    QMax,
    /// Largest contact pressure.
    PMax,
    /// A derived quantity of the model.
    Derived(fn(&Derived) -> f64),
}

/// One FMI scalar variable.
#[derive(Clone, Copy)]
pub struct Variable {
    /// FMI name (the contract name of MODEL.md).
    pub name: &'static str,
    /// Value reference: equal to the position in [`VARIABLES`].
    pub vr: u32,
    /// FMI causality.
    pub causality: Causality,
    /// FMI variability.
    pub variability: Variability,
    /// FMI initial; `None` for inputs, where the attribute is not allowed.
    pub initial: Option<Initial>,
    /// Unit name from the UnitDefinitions, `None` for dimensionless and non-Real variables.
    pub unit: Option<&'static str>,
    /// Default display unit, if other than the unit.
    pub display_unit: Option<&'static str>,
    /// One-line description.
    pub description: &'static str,
    /// How to read or write the value.
    pub access: Access,
}

impl Variable {
    /// The FMI base type, implied by the accessor.
    pub fn kind(&self) -> Kind {
        match self.access {
            Access::IntParam(..) | Access::NContact => Kind::Integer,
            Access::BoolParam(..) => Kind::Boolean,
            _ => Kind::Real,
        }
    }

    /// The start value written to the modelDescription: parameters from `Params::default()`,
    /// inputs 0; `None` where FMI forbids a start value (calculated variables).
    pub fn start(&self) -> Option<Value> {
        if self.initial == Some(Initial::Calculated) {
            return None;
        }
        let p = Params::default();
        match self.access {
            Access::RealParam(get, _) => Some(Value::Real(get(&p))),
            Access::IntParam(get, _) => Some(Value::Integer(get(&p))),
            Access::BoolParam(get, _) => Some(Value::Boolean(get(&p))),
            Access::Input(_) => Some(Value::Real(0.0)),
            _ => None,
        }
    }
}

/// The variable with value reference `vr`.
pub fn by_vr(vr: u32) -> Option<&'static Variable> {
    VARIABLES.get(vr as usize)
}

/// The variable named `name`.
pub fn by_name(name: &str) -> Option<&'static Variable> {
    VARIABLES.iter().find(|v| v.name == name)
}

use Causality::*;
use Variability::*;

#[allow(clippy::too_many_arguments)] // one argument per table column
const fn var(
    name: &'static str,
    vr: u32,
    causality: Causality,
    variability: Variability,
    unit: Option<&'static str>,
    display_unit: Option<&'static str>,
    description: &'static str,
    access: Access,
) -> Variable {
    let initial = match causality {
        Input => None,
        Parameter => Some(Initial::Exact),
        CalculatedParameter | Output => Some(Initial::Calculated),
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
    }
}

/// A Real parameter stored in the `Params` field of the same name.
macro_rules! real_param {
    ($vr:expr, $field:ident, $var:expr, $unit:expr, $disp:expr, $desc:expr) => {
        var(
            stringify!($field),
            $vr,
            Parameter,
            $var,
            $unit,
            $disp,
            $desc,
            Access::RealParam(|p| p.$field, |p, v| p.$field = v),
        )
    };
}

/// A start value, `Params::start[$i]`.
macro_rules! start_param {
    ($vr:expr, $name:expr, $i:expr, $unit:expr, $disp:expr, $desc:expr) => {
        var(
            $name,
            $vr,
            Parameter,
            Fixed,
            $unit,
            $disp,
            $desc,
            Access::RealParam(|p| p.start[$i], |p, v| p.start[$i] = v),
        )
    };
}

/// A calculated parameter read from `Derived`.
macro_rules! derived {
    ($vr:expr, $name:expr, $var:expr, $unit:expr, $disp:expr, $desc:expr, |$d:ident| $get:expr) => {
        var(
            $name,
            $vr,
            CalculatedParameter,
            $var,
            $unit,
            $disp,
            $desc,
            Access::Derived(|$d| $get),
        )
    };
}

const M: Option<&str> = Some("m");
const RAD: Option<&str> = Some("rad");
const N: Option<&str> = Some("N");
const NM: Option<&str> = Some("N.m");
const MPS: Option<&str> = Some("m/s");
const RADPS: Option<&str> = Some("rad/s");
const HZ: Option<&str> = Some("Hz");
const PA: Option<&str> = Some("Pa");
const S: Option<&str> = Some("s");
const UM: Option<&str> = Some("um");
const MM: Option<&str> = Some("mm");
const DEG: Option<&str> = Some("deg");
const NONE: Option<&str> = None;

/// Every FMI variable of the FMU, in value-reference order.
pub static VARIABLES: [Variable; 79] = TABLE;

const TABLE: [Variable; 79] = [
    // Inputs.
    var("F_x", 0, Input, Continuous, N, NONE, "external force on the shaft along x (radial, gravity direction)", Access::Input(0)),
    var("F_y", 1, Input, Continuous, N, NONE, "external force on the shaft along y (radial)", Access::Input(1)),
    var("F_z", 2, Input, Continuous, N, NONE, "external force on the shaft along z (axial)", Access::Input(2)),
    var("M_x", 3, Input, Continuous, NM, NONE, "external moment on the shaft about x", Access::Input(3)),
    var("M_y", 4, Input, Continuous, NM, NONE, "external moment on the shaft about y", Access::Input(4)),
    // State outputs.
    var("x", 5, Output, Continuous, M, UM, "radial displacement of the shaft along x", Access::State(0)),
    var("y", 6, Output, Continuous, M, UM, "radial displacement of the shaft along y", Access::State(1)),
    var("z", 7, Output, Continuous, M, UM, "axial displacement of the shaft", Access::State(2)),
    var("phi_x", 8, Output, Continuous, RAD, DEG, "rotation of the shaft about x", Access::State(3)),
    var("phi_y", 9, Output, Continuous, RAD, DEG, "rotation of the shaft about y", Access::State(4)),
    var("v_x", 10, Output, Continuous, MPS, NONE, "velocity along x", Access::State(5)),
    var("v_y", 11, Output, Continuous, MPS, NONE, "velocity along y", Access::State(6)),
    var("v_z", 12, Output, Continuous, MPS, NONE, "velocity along z", Access::State(7)),
    var("w_x", 13, Output, Continuous, RADPS, NONE, "angular velocity about x", Access::State(8)),
    var("w_y", 14, Output, Continuous, RADPS, NONE, "angular velocity about y", Access::State(9)),
    // Further outputs.
    var("F_Nx", 15, Output, Continuous, N, NONE, "restoring force of the nut on the shaft along x", Access::Load(0)),
    var("F_Ny", 16, Output, Continuous, N, NONE, "restoring force of the nut on the shaft along y", Access::Load(1)),
    var("F_Nz", 17, Output, Continuous, N, NONE, "restoring force of the nut on the shaft along z", Access::Load(2)),
    var("M_Nx", 18, Output, Continuous, NM, NONE, "restoring moment of the nut on the shaft about x", Access::Load(3)),
    var("M_Ny", 19, Output, Continuous, NM, NONE, "restoring moment of the nut on the shaft about y", Access::Load(4)),
    var("n_contact", 20, Output, Discrete, NONE, NONE, "number of balls in contact (delta > 0)", Access::NContact),
    var("Q_max", 21, Output, Continuous, N, NONE, "largest ball load", Access::QMax),
    var("p_max", 22, Output, Continuous, PA, Some("MPa"), "largest Hertz contact pressure", Access::PMax),
    // Parameters.
    real_param!(23, d_m, Fixed, M, MM, "pitch circle diameter"),
    real_param!(24, lead, Fixed, M, MM, "lead P"),
    real_param!(25, D_ball, Fixed, M, MM, "ball diameter"),
    real_param!(26, alpha_0, Fixed, RAD, DEG, "initial contact angle"),
    real_param!(27, L_nut, Fixed, M, MM, "nut length"),
    real_param!(28, N_c, Fixed, NONE, NONE, "number of loaded circles"),
    var("N_balls", 29, Parameter, Fixed, NONE, NONE, "balls per section (the paper's N), at least 3",
        Access::IntParam(|p| p.N_balls, |p, v| { p.N_balls = v; Ok(()) })),
    real_param!(30, m, Fixed, Some("kg"), NONE, "shaft mass"),
    real_param!(31, I_x, Fixed, Some("kg.m2"), NONE, "rocking inertia about x"),
    real_param!(32, I_y, Fixed, Some("kg.m2"), NONE, "rocking inertia about y"),
    real_param!(33, F_preload, Fixed, N, NONE, "preload of each nut section"),
    real_param!(34, f_s, Fixed, NONE, NONE, "screw groove conformity ratio (groove radius / ball diameter)"),
    real_param!(35, f_n, Fixed, NONE, NONE, "nut groove conformity ratio (groove radius / ball diameter)"),
    real_param!(36, E, Fixed, PA, Some("GPa"), "Young's modulus of balls and races"),
    real_param!(37, nu, Fixed, NONE, NONE, "Poisson's ratio of balls and races"),
    real_param!(38, stiffness_factor, Fixed, NONE, NONE, "factor on the Hertz constant K; 1 = pure Hertz theory"),
    var("ball_layout", 39, Parameter, Fixed, NONE, NONE,
        "ball placement: 1 = the paper's eqs. 1-4 (one turn per section), 2 = helical over N_c turns",
        Access::IntParam(|p| p.ball_layout as i32, |p, v| { p.ball_layout = BallLayout::from_code(v)?; Ok(()) })),
    real_param!(40, p_limit, Fixed, PA, Some("MPa"), "contact pressure above which a warning is logged"),
    real_param!(41, zeta_r, Tunable, NONE, NONE, "radial damping ratio"),
    real_param!(42, f_r, Fixed, HZ, NONE, "frequency the radial damping ratio was measured at"),
    real_param!(43, zeta_a, Tunable, NONE, NONE, "axial damping ratio"),
    real_param!(44, f_a, Fixed, HZ, NONE, "frequency the axial damping ratio was measured at"),
    real_param!(45, g, Fixed, Some("m/s2"), NONE, "gravity along +x"),
    real_param!(46, deflection_angle, Fixed, RAD, DEG, "static tilt of the shaft about y, held by the moment M_hold"),
    real_param!(47, exc_F0, Tunable, N, NONE, "amplitude F0 of the built-in harmonic excitation"),
    real_param!(48, exc_omega, Tunable, RADPS, Some("rpm"), "angular frequency of the excitation (phase stays continuous when changed)"),
    real_param!(49, exc_arm, Fixed, M, MM, "lever arm l of the excitation moment"),
    var("start_at_equilibrium", 50, Parameter, Fixed, NONE, NONE,
        "start from the static equilibrium at rest; else from the *_start values",
        Access::BoolParam(|p| p.start_at_equilibrium, |p, v| p.start_at_equilibrium = v)),
    start_param!(51, "x_start", 0, M, UM, "start value of x (if start_at_equilibrium is false)"),
    start_param!(52, "y_start", 1, M, UM, "start value of y (if start_at_equilibrium is false)"),
    start_param!(53, "z_start", 2, M, UM, "start value of z (if start_at_equilibrium is false)"),
    start_param!(54, "phi_x_start", 3, RAD, DEG, "start value of phi_x (if start_at_equilibrium is false)"),
    start_param!(55, "phi_y_start", 4, RAD, DEG, "start value of phi_y (if start_at_equilibrium is false)"),
    start_param!(56, "v_x_start", 5, MPS, NONE, "start value of v_x (if start_at_equilibrium is false)"),
    start_param!(57, "v_y_start", 6, MPS, NONE, "start value of v_y (if start_at_equilibrium is false)"),
    start_param!(58, "v_z_start", 7, MPS, NONE, "start value of v_z (if start_at_equilibrium is false)"),
    start_param!(59, "w_x_start", 8, RADPS, NONE, "start value of w_x (if start_at_equilibrium is false)"),
    start_param!(60, "w_y_start", 9, RADPS, NONE, "start value of w_y (if start_at_equilibrium is false)"),
    var("solver", 61, Parameter, Fixed, NONE, NONE, "integrator: 1 = fixed-step classical RK4, 2 = adaptive Dormand-Prince 5(4)",
        Access::IntParam(|p| p.solver as i32, |p, v| { p.solver = SolverKind::from_code(v)?; Ok(()) })),
    real_param!(62, step_size, Fixed, S, NONE, "RK4 step (the largest step that divides the communication step is used)"),
    real_param!(63, max_step, Fixed, S, NONE, "largest step of the adaptive solver"),
    real_param!(64, rel_tol, Fixed, NONE, NONE, "relative tolerance of the adaptive solver"),
    real_param!(65, abs_tol, Fixed, M, NONE, "absolute tolerance of the adaptive solver (rotations scaled by d_m/2)"),
    // Calculated parameters.
    derived!(66, "A", Fixed, M, MM, "distance between the raceway curvature centres, (f_s + f_n - 1) D_ball", |d| d.A),
    derived!(67, "K", Fixed, Some("N/m1.5"), NONE, "Hertz load-deflection constant of one ball, Q = K delta^1.5", |d| d.K),
    derived!(68, "z_p", Fixed, M, UM, "axial offset that preloads each section", |d| d.z_p),
    derived!(69, "c_r", Tunable, Some("N.s/m"), NONE, "radial damping coefficient, 4 pi zeta_r f_r m", |d| d.c_r),
    derived!(70, "c_a", Tunable, Some("N.s/m"), NONE, "axial damping coefficient, 4 pi zeta_a f_a m", |d| d.c_a),
    derived!(71, "c_phi_x", Tunable, Some("N.m.s/rad"), NONE, "rocking damping about x, c_r I_x / m", |d| d.c_phi_x),
    derived!(72, "c_phi_y", Tunable, Some("N.m.s/rad"), NONE, "rocking damping about y, c_r I_y / m", |d| d.c_phi_y),
    derived!(73, "M_hold", Fixed, NM, NONE, "constant moment about y that holds the deflection angle", |d| d.M_hold),
    derived!(74, "f_nat_1", Fixed, HZ, NONE, "1st undamped natural frequency at the static equilibrium", |d| d.f_nat[0]),
    derived!(75, "f_nat_2", Fixed, HZ, NONE, "2nd undamped natural frequency at the static equilibrium", |d| d.f_nat[1]),
    derived!(76, "f_nat_3", Fixed, HZ, NONE, "3rd undamped natural frequency at the static equilibrium", |d| d.f_nat[2]),
    derived!(77, "f_nat_4", Fixed, HZ, NONE, "4th undamped natural frequency at the static equilibrium", |d| d.f_nat[3]),
    derived!(78, "f_nat_5", Fixed, HZ, NONE, "5th undamped natural frequency at the static equilibrium", |d| d.f_nat[4]),
];

// Value references are positions in the table, so lookup is an index.
const _: () = {
    let mut i = 0;
    while i < TABLE.len() {
        assert!(
            TABLE[i].vr as usize == i,
            "value references must equal table positions"
        );
        i += 1;
    }
};
