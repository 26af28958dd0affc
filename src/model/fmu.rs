//! The ball screw as an FMU model: its variable table (the names of MODEL.md), its units and
//! documentation, and the [`FmuModel`] implementation around a [`Simulation`].

use crate::fmi::model::{FmuModel, ModelInfo};
use crate::fmi::state::{Reader, StateError, Writer};
use crate::fmi::variables::{self as v, base, si, variable, Access, Kind, Unit, Value, Variable};
use crate::model::{BallLayout, Derived, Model, ParamError, Params, SolverKind, N_STATE};
use crate::simulation::{Outputs, Simulation, Snapshot};
use crate::solver::SolverError;

/// An output or calculated parameter of the ball screw.
#[derive(Clone, Copy, Debug)]
pub enum Out {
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

/// A row of the ball screw's table.
pub type Var = Variable<Params, Out>;

/// The variable with value reference `vr`.
pub fn by_vr(vr: u32) -> Option<&'static Var> {
    v::find(&VARIABLES, vr)
}

/// The variable named `name`.
pub fn by_name(name: &str) -> Option<&'static Var> {
    v::find_by_name(&VARIABLES, name)
}

use crate::fmi::variables::Causality::*;
use crate::fmi::variables::Variability::*;

/// A Real parameter stored in the `Params` field of the same name.
macro_rules! real_param {
    ($vr:expr, $field:ident, $var:expr, $unit:expr, $disp:expr, $desc:expr) => {
        variable(
            stringify!($field),
            $vr,
            Parameter,
            $var,
            $unit,
            $disp,
            $desc,
            Access::Real(|p| p.$field, |p, v| p.$field = v),
        )
    };
}

/// A start value, `Params::start[$i]`.
macro_rules! start_param {
    ($vr:expr, $name:expr, $i:expr, $unit:expr, $disp:expr, $desc:expr) => {
        variable(
            $name,
            $vr,
            Parameter,
            Fixed,
            $unit,
            $disp,
            $desc,
            Access::Real(|p| p.start[$i], |p, v| p.start[$i] = v),
        )
    };
}

/// A calculated parameter read from `Derived`.
macro_rules! derived {
    ($vr:expr, $name:expr, $var:expr, $unit:expr, $disp:expr, $desc:expr, |$d:ident| $get:expr) => {
        variable(
            $name,
            $vr,
            CalculatedParameter,
            $var,
            $unit,
            $disp,
            $desc,
            Access::Output(Kind::Real, Out::Derived(|$d| $get)),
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
pub static VARIABLES: [Var; 79] = TABLE;

const TABLE: [Var; 79] = [
    // Inputs.
    variable("F_x", 0, Input, Continuous, N, NONE, "external force on the shaft along x (radial, gravity direction)", Access::Input(0)),
    variable("F_y", 1, Input, Continuous, N, NONE, "external force on the shaft along y (radial)", Access::Input(1)),
    variable("F_z", 2, Input, Continuous, N, NONE, "external force on the shaft along z (axial)", Access::Input(2)),
    variable("M_x", 3, Input, Continuous, NM, NONE, "external moment on the shaft about x", Access::Input(3)),
    variable("M_y", 4, Input, Continuous, NM, NONE, "external moment on the shaft about y", Access::Input(4)),
    // State outputs.
    variable("x", 5, Output, Continuous, M, UM, "radial displacement of the shaft along x", Access::Output(Kind::Real, Out::State(0))),
    variable("y", 6, Output, Continuous, M, UM, "radial displacement of the shaft along y", Access::Output(Kind::Real, Out::State(1))),
    variable("z", 7, Output, Continuous, M, UM, "axial displacement of the shaft", Access::Output(Kind::Real, Out::State(2))),
    variable("phi_x", 8, Output, Continuous, RAD, DEG, "rotation of the shaft about x", Access::Output(Kind::Real, Out::State(3))),
    variable("phi_y", 9, Output, Continuous, RAD, DEG, "rotation of the shaft about y", Access::Output(Kind::Real, Out::State(4))),
    variable("v_x", 10, Output, Continuous, MPS, NONE, "velocity along x", Access::Output(Kind::Real, Out::State(5))),
    variable("v_y", 11, Output, Continuous, MPS, NONE, "velocity along y", Access::Output(Kind::Real, Out::State(6))),
    variable("v_z", 12, Output, Continuous, MPS, NONE, "velocity along z", Access::Output(Kind::Real, Out::State(7))),
    variable("w_x", 13, Output, Continuous, RADPS, NONE, "angular velocity about x", Access::Output(Kind::Real, Out::State(8))),
    variable("w_y", 14, Output, Continuous, RADPS, NONE, "angular velocity about y", Access::Output(Kind::Real, Out::State(9))),
    // Further outputs.
    variable("F_Nx", 15, Output, Continuous, N, NONE, "restoring force of the nut on the shaft along x", Access::Output(Kind::Real, Out::Load(0))),
    variable("F_Ny", 16, Output, Continuous, N, NONE, "restoring force of the nut on the shaft along y", Access::Output(Kind::Real, Out::Load(1))),
    variable("F_Nz", 17, Output, Continuous, N, NONE, "restoring force of the nut on the shaft along z", Access::Output(Kind::Real, Out::Load(2))),
    variable("M_Nx", 18, Output, Continuous, NM, NONE, "restoring moment of the nut on the shaft about x", Access::Output(Kind::Real, Out::Load(3))),
    variable("M_Ny", 19, Output, Continuous, NM, NONE, "restoring moment of the nut on the shaft about y", Access::Output(Kind::Real, Out::Load(4))),
    variable("n_contact", 20, Output, Discrete, NONE, NONE, "number of balls in contact (delta > 0)", Access::Output(Kind::Integer, Out::NContact)),
    variable("Q_max", 21, Output, Continuous, N, NONE, "largest ball load", Access::Output(Kind::Real, Out::QMax)),
    variable("p_max", 22, Output, Continuous, PA, Some("MPa"), "largest Hertz contact pressure", Access::Output(Kind::Real, Out::PMax)),
    // Parameters.
    real_param!(23, d_m, Fixed, M, MM, "pitch circle diameter"),
    real_param!(24, lead, Fixed, M, MM, "lead P"),
    real_param!(25, D_ball, Fixed, M, MM, "ball diameter"),
    real_param!(26, alpha_0, Fixed, RAD, DEG, "initial contact angle"),
    real_param!(27, L_nut, Fixed, M, MM, "nut length"),
    real_param!(28, N_c, Fixed, NONE, NONE, "number of loaded circles"),
    variable("N_balls", 29, Parameter, Fixed, NONE, NONE, "balls per section (the paper's N), at least 3",
        Access::Integer(|p| p.N_balls, |p, v| { p.N_balls = v; Ok(()) })),
    real_param!(30, m, Fixed, Some("kg"), NONE, "shaft mass"),
    real_param!(31, I_x, Fixed, Some("kg.m2"), NONE, "rocking inertia about x"),
    real_param!(32, I_y, Fixed, Some("kg.m2"), NONE, "rocking inertia about y"),
    real_param!(33, F_preload, Fixed, N, NONE, "preload of each nut section"),
    real_param!(34, f_s, Fixed, NONE, NONE, "screw groove conformity ratio (groove radius / ball diameter)"),
    real_param!(35, f_n, Fixed, NONE, NONE, "nut groove conformity ratio (groove radius / ball diameter)"),
    real_param!(36, E, Fixed, PA, Some("GPa"), "Young's modulus of balls and races"),
    real_param!(37, nu, Fixed, NONE, NONE, "Poisson's ratio of balls and races"),
    real_param!(38, stiffness_factor, Fixed, NONE, NONE, "factor on the Hertz constant K; 1 = pure Hertz theory"),
    variable("ball_layout", 39, Parameter, Fixed, NONE, NONE,
        "ball placement: 1 = the paper's eqs. 1-4 (one turn per section), 2 = helical over N_c turns",
        Access::Integer(|p| p.ball_layout as i32, |p, v| { p.ball_layout = BallLayout::from_code(v)?; Ok(()) })),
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
    variable("start_at_equilibrium", 50, Parameter, Fixed, NONE, NONE,
        "start from the static equilibrium at rest; else from the *_start values",
        Access::Boolean(|p| p.start_at_equilibrium, |p, v| p.start_at_equilibrium = v)),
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
    variable("solver", 61, Parameter, Fixed, NONE, NONE, "integrator: 1 = fixed-step classical RK4, 2 = adaptive Dormand-Prince 5(4)",
        Access::Integer(|p| p.solver as i32, |p, v| { p.solver = SolverKind::from_code(v)?; Ok(()) })),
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

/// Every unit the variables use.
pub const UNITS: &[Unit] = &[
    si::M,
    Unit {
        name: "rad",
        base: base(0, 0, 0, 0, 1),
        display: &[("deg", 57.29577951308232)],
    },
    si::N,
    Unit {
        name: "N.m",
        base: base(1, 2, -2, 0, 0),
        display: &[],
    },
    si::KG,
    Unit {
        name: "kg.m2",
        base: base(1, 2, 0, 0, 0),
        display: &[],
    },
    si::S,
    Unit {
        name: "Pa",
        base: base(1, -1, -2, 0, 0),
        display: &[("MPa", 1e-6), ("GPa", 1e-9)],
    },
    Unit {
        name: "Hz",
        base: base(0, 0, -1, 0, 0),
        display: &[("kHz", 1e-3)],
    },
    // The Hertz constant has m^-0.5: not expressible with integer exponents.
    Unit {
        name: "N/m1.5",
        base: None,
        display: &[],
    },
    si::N_S_PER_M,
    Unit {
        name: "N.m.s/rad",
        base: base(1, 2, -1, 0, -1),
        display: &[],
    },
    si::M_PER_S,
    Unit {
        name: "rad/s",
        base: base(0, 0, -1, 0, 1),
        display: &[("rpm", 9.549296585513721)],
    },
    Unit {
        name: "m/s2",
        base: base(0, 1, -2, 0, 0),
        display: &[],
    },
];

/// The ball screw's documentation sections (equations, co-simulation behaviour, limits,
/// deviations from the paper).
const DOCUMENTATION: &str = r#"<h2>Model</h2>
<p>The screw shaft moves relative to the nut: translations <code>x</code>, <code>y</code> (radial), <code>z</code> (axial)
and small rotations <code>phi_x</code>, <code>phi_y</code>; gravity acts along +x. Each of the two nut sections holds
<code>N_balls</code> balls. For ball k of a section (u = &minus;1, v = +1 for the left section, u = +1, v = &minus;1 for the right):</p>
<pre>r = A cos&alpha;0 + (x + u a phi_y) cos&theta; + (y &minus; u a phi_x) sin&theta;
s = v (A sin&alpha;0 + z_p) + z + (d_m/2)(phi_x sin&theta; &minus; phi_y cos&theta;)
&rho; = &radic;(r&sup2; + s&sup2;),  &delta; = max(&rho; &minus; A, 0),  Q = K &delta;^1.5,  cos&alpha; = r/&rho;,  sin&alpha; = s/&rho;</pre>
<p>The restoring loads are the gradient of the contact potential V = &Sigma; (2/5) K &delta;^2.5:</p>
<pre>F_Nx = &Sigma; Q cos&alpha; cos&theta;    F_Ny = &Sigma; Q cos&alpha; sin&theta;    F_Nz = &Sigma; Q sin&alpha;
M_Nx = &Sigma; Q (&minus;u a cos&alpha; + (d_m/2) sin&alpha;) sin&theta;
M_Ny = &Sigma; Q ( u a cos&alpha; &minus; (d_m/2) sin&alpha;) cos&theta;</pre>
<p>Equations of motion (F_x &hellip; M_y are the inputs, F0 = <code>exc_F0</code>, l = <code>exc_arm</code>, d&thetasym;/dt = <code>exc_omega</code>):</p>
<pre>m x''   + c_r x'   + F_Nx = m g + F_x + F0 sin&thetasym;
m y''   + c_r y'   + F_Ny =       F_y + F0 sin&thetasym;
m z''   + c_a z'   + F_Nz =       F_z + F0 sin&thetasym;
I_x phi_x'' + c_phi_x phi_x' + M_Nx = M_x + l F0 sin&thetasym;
I_y phi_y'' + c_phi_y phi_y' + M_Ny = M_y + l F0 sin&thetasym; + M_hold</pre>
<p><code>K</code> is the exact Hertz point-contact constant of the ball&ndash;screw and ball&ndash;nut contacts in series
(times <code>stiffness_factor</code>), <code>z_p</code> the axial offset giving <code>F_preload</code> per section,
c_r = 4&pi; zeta_r f_r m, c_a = 4&pi; zeta_a f_a m, c_phi = c_r I/m. <code>M_hold</code> holds the shaft at the tilt
<code>deflection_angle</code> from its free equilibrium; the run starts from that equilibrium at rest when
<code>start_at_equilibrium</code> is true. <code>f_nat_1</code>&hellip;<code>f_nat_5</code> are the undamped natural
frequencies linearised there.</p>

<h2>Co-simulation behaviour</h2>
<ul>
<li>Each fmi2DoStep integrates from the current communication point and lands on the next one exactly,
with RK4 (<code>solver</code> = 1, the largest step &le; <code>step_size</code> dividing the communication step) or the adaptive
Dormand&ndash;Prince 5(4) (<code>solver</code> = 2, tolerances <code>rel_tol</code>, <code>abs_tol</code>, step &le; <code>max_step</code>).
While all communication steps are equal, time is t_start + n&middot;h exactly.</li>
<li>Inputs set with fmi2SetRealInputDerivatives are extrapolated linearly inside a step.
Output derivatives (order 1): states from the equations of motion, loads as &part;F_N/&part;q &middot; dq/dt, Q_max and
p_max by a central difference along the velocity.</li>
<li>Tunable during the run: <code>exc_F0</code>, <code>exc_omega</code> (the excitation phase stays continuous),
<code>zeta_r</code>, <code>zeta_a</code>. All other parameters are fixed and refused after initialisation.</li>
<li>A failed integration returns fmi2Discard; fmi2GetRealStatus(fmi2LastSuccessfulTime) gives the time kept.</li>
<li>The FMU state can be saved, restored and serialized (a versioned little-endian format with a CRC-32).</li>
<li>Directional derivatives are not provided: no output depends directly on an input.</li>
</ul>

<h2>Limits</h2>
<ul>
<li>Small rotations: |<code>deflection_angle</code>| &lt; 0.1 rad; the kinematics are linear in phi_x, phi_y.</li>
<li>A warning is logged once per run when <code>p_max</code> first exceeds <code>p_limit</code> (the static-rating criterion);
the Hertz solution itself has no limit but the material does.</li>
<li>Balls lose contact individually (&delta; = 0), so large loads or tilts unload part of a section; there is no
ball&ndash;ball contact, friction, or shaft elasticity.</li>
</ul>

<h2>Where this differs from the paper</h2>
<ol>
<li>The radial term carries A cos&alpha;0 (the paper omits it, which would make every &delta; negative at rest).</li>
<li>The contact angle is signed (s/&rho;) in every sum, so the loads are the gradient of one potential.</li>
<li>Rotational damping has its own, dimensionally correct coefficient c_phi = c_r I/m.</li>
<li>I_x, I_y are not in the paper; the default is a solid steel cylinder of the root diameter and the shaft mass.</li>
<li>K is not in the paper; here it is Hertz theory from the geometry. The linearised axial natural frequency is then
near 1.6 kHz, far above the paper's measured 102 Hz, a test-rig frequency that includes shaft and supports.
<code>stiffness_factor</code> scales K to match a measured frequency: this calibrates the contact stiffness to the
whole rig, it does not make the rig's other compliances part of the model.</li>
</ol>

"#;

/// The ball screw FMU's run: the simulation, with its outputs and derivative computed on first
/// use after each change.
#[derive(Clone, Debug)]
pub struct BallScrewFmu {
    sim: Simulation,
    outputs: Option<Outputs>,
    derivative: Option<[f64; N_STATE]>,
}

impl BallScrewFmu {
    /// The running simulation.
    pub fn simulation(&self) -> &Simulation {
        &self.sim
    }

    fn outputs(&mut self) -> Outputs {
        let sim = &self.sim;
        *self.outputs.get_or_insert_with(|| sim.outputs())
    }

    fn changed(&mut self) {
        self.outputs = None;
        self.derivative = None;
    }
}

impl FmuModel for BallScrewFmu {
    type Params = Params;
    type Output = Out;

    const INFO: ModelInfo = ModelInfo {
        identifier: "BallScrew",
        description: "Nonlinear 5-DOF dynamic model of a preloaded single-nut ball screw \
            (exact Hertz contact of every ball, held deflection angle, harmonic excitation)",
        summary: "Nonlinear 5-DOF dynamic model of a preloaded single-nut ball screw",
        units: UNITS,
        default_experiment: [0.0, 0.1, 1e-4],
        max_output_derivative_order: 1,
        warnings: "warnings, e.g. p_max exceeding p_limit",
        limits: &["p_max > p_limit"],
        documentation: DOCUMENTATION,
    };
    const N_INPUTS: usize = 5;

    fn variables() -> &'static [Var] {
        &VARIABLES
    }

    fn validate(params: &Params) -> Result<(), ParamError> {
        params.validate()
    }

    fn instantiate(params: &Params, t_start: f64) -> Result<Self, String> {
        let model = Model::new(params.clone()).map_err(|e| e.to_string())?;
        Ok(BallScrewFmu {
            sim: Simulation::new(model, t_start),
            outputs: None,
            derivative: None,
        })
    }

    fn time(&self) -> f64 {
        self.sim.time()
    }

    fn set_input(&mut self, i: usize, value: f64) {
        self.sim.set_input(i, value);
        self.derivative = None;
    }

    fn set_input_rate(&mut self, i: usize, rate: f64) {
        self.sim.set_input_rate(i, rate);
        self.derivative = None;
    }

    fn do_step(&mut self, t_end: f64) -> Result<(), SolverError> {
        self.sim.advance(t_end)?;
        self.changed();
        Ok(())
    }

    fn output(&mut self, o: Out) -> Value {
        match o {
            Out::State(i) => Value::Real(self.sim.state()[i]),
            Out::Load(i) => Value::Real(self.outputs().load[i]),
            Out::NContact => Value::Integer(self.outputs().n_contact),
            Out::QMax => Value::Real(self.outputs().q_max),
            Out::PMax => Value::Real(self.outputs().p_max),
            Out::Derived(get) => Value::Real(get(self.sim.model().derived())),
        }
    }

    /// States from the equations of motion, the loads as ∂F_N/∂q·q̇, Q_max and p_max by a
    /// central difference along q̇ over ±10 ns.
    fn output_derivative(&mut self, o: Out) -> Option<f64> {
        let y = *self.sim.state();
        let q = [y[0], y[1], y[2], y[3], y[4]];
        let q_dot = [y[5], y[6], y[7], y[8], y[9]];
        Some(match o {
            Out::State(i) => {
                let sim = &self.sim;
                self.derivative.get_or_insert_with(|| sim.derivative())[i]
            }
            Out::Load(i) => {
                let jac = self.sim.model().jacobian(&q);
                (0..5).map(|j| jac[(i, j)] * q_dot[j]).sum()
            }
            Out::QMax | Out::PMax => {
                const TAU: f64 = 1e-8;
                let model = self.sim.model();
                let at = |sign: f64| {
                    let qs: [f64; 5] = std::array::from_fn(|j| q[j] + sign * TAU * q_dot[j]);
                    let q_max = model.contact_state(&qs).q_max;
                    if matches!(o, Out::QMax) || q_max <= 0.0 {
                        q_max
                    } else {
                        model.max_pressure(q_max)
                    }
                };
                (at(1.0) - at(-1.0)) / (2.0 * TAU)
            }
            Out::NContact | Out::Derived(_) => return None,
        })
    }

    fn set_tunables(&mut self, p: &Params) -> Result<(), ParamError> {
        let model = self.sim.model_mut();
        model.set_excitation(p.exc_F0, p.exc_omega)?;
        model.set_damping_ratios(p.zeta_r, p.zeta_a)?;
        self.derivative = None;
        Ok(())
    }

    fn limit_exceeded(&mut self, params: &Params, _k: usize) -> Option<String> {
        let p_max = self.outputs().p_max;
        let p_limit = params.p_limit;
        (p_max > p_limit)
            .then(|| format!("p_max = {p_max:.4e} Pa exceeds p_limit = {p_limit:.4e} Pa"))
    }

    fn write_run(&self, w: &mut Writer) {
        let s = self.sim.snapshot();
        w.f64(s.time);
        w.f64s(&s.state);
        w.f64(s.phase);
        w.f64s(&s.inputs);
        w.f64s(&s.input_rates);
        w.f64s(&s.input_times);
        w.f64(s.next_step);
        w.f64(s.last_error);
    }

    fn read_run(params: &Params, r: &mut Reader) -> Result<Self, StateError> {
        let snap = Snapshot {
            time: r.finite("time")?,
            state: r.finites::<N_STATE>("state")?,
            phase: r.finite("excitation phase")?,
            inputs: r.finites::<5>("simulation input")?,
            input_rates: r.finites::<5>("simulation input derivative")?,
            input_times: r.finites::<5>("input time")?,
            next_step: r.finite("next step")?,
            last_error: r.finite("last error norm")?,
        };
        let model = Model::new(params.clone()).map_err(|e| StateError::Content(e.to_string()))?;
        Ok(BallScrewFmu {
            sim: Simulation::restore(model, snap),
            outputs: None,
            derivative: None,
        })
    }
}
