//! The feed drive's FMI face (`BallScrewDrive.fmu`): its variable table (the names of MODEL.md,
//! "The feed drive"; parameter rows come from the declarations in [`crate::model::drive`]), its
//! units and documentation, and the [`FmuModel`] implementation around a [`DriveSimulation`].

use crate::fmi::model::{FmuModel, ModelInfo};
use crate::fmi::state::{Reader, StateError};
use crate::fmi::variables::{
    self as v, base, join_units, variable, Access, Kind, Unit, Value, Variable,
};
use crate::model::domain::{self, Violation};
use crate::model::drive::{
    idx, DriveModel, DriveParams, DriveState, DRIVE_INPUT_NAMES, DRIVE_STATE_NAMES, N_DRIVE_COORDS,
    N_DRIVE_INPUTS, N_DRIVE_STATE,
};
use crate::model::{Derived, OnInvalid, ParamError, SolverKind, State, N_STATE};
use crate::simulation::{DriveOutputs, DriveSimulation, DriveSnapshot};
use ballscrew_physics::error::RunError;
use std::sync::LazyLock;

/// An output or calculated parameter of the feed drive.
#[derive(Clone, Copy, Debug)]
pub enum Out {
    /// State component i (x … v_t).
    State(usize),
    /// Restoring load i of the contact: F_Nx … M_Ny.
    Load(usize),
    /// Balls in contact.
    NContact,
    /// Largest ball load.
    QMax,
    /// Largest contact pressure.
    PMax,
    /// Coupling torque on the screw.
    CouplingTorque,
    /// Axial contact force on the table.
    AxialForce,
    /// Relative axial displacement u of the contact.
    Relative,
    /// Acceleration (rate of state component i, i ≥ 8): a_t, alpha_m.
    Acceleration(usize),
    /// A derived quantity of the ball screw.
    Screw(fn(&Derived) -> f64),
    /// A derived quantity of the drive.
    Drive(fn(&DriveModel) -> f64),
    /// The excitation phase ϑ (the 17th Model Exchange state).
    Phase,
    /// The time derivative of Model Exchange state k (0 … 16: x … v_t, ϑ).
    Deriv(usize),
}

/// Number of Model Exchange states: the 16 of the equations of motion and the phase ϑ.
pub const N_ME: usize = N_DRIVE_STATE + 1;

/// Value references of the Model Exchange states and of their derivatives, looked up by name.
static ME_REFS: LazyLock<Vec<(u32, u32)>> = LazyLock::new(|| {
    DRIVE_STATE_NAMES
        .iter()
        .chain(["exc_phase"].iter())
        .map(|n| {
            (
                v::vr_of(&VARIABLES, n),
                v::vr_of(&VARIABLES, &format!("der({n})")),
            )
        })
        .collect()
});

/// A row of the feed drive's table.
pub type Var = Variable<DriveParams, Out>;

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

/// A calculated parameter read from the ball screw's derived quantities.
macro_rules! screw {
    ($vr:expr, $name:expr, $var:expr, $unit:expr, $disp:expr, $desc:expr, |$d:ident| $get:expr) => {
        variable(
            $name,
            $vr,
            CalculatedParameter,
            $var,
            $unit,
            $disp,
            $desc,
            Access::Output(Kind::Real, Out::Screw(|$d| $get)),
        )
    };
}

/// A calculated parameter of the drive.
macro_rules! drive {
    ($vr:expr, $name:expr, $unit:expr, $desc:expr, |$d:ident| $get:expr) => {
        variable(
            $name,
            $vr,
            CalculatedParameter,
            Fixed,
            $unit,
            NONE,
            $desc,
            Access::Output(Kind::Real, Out::Drive(|$d| $get)),
        )
    };
}

/// A state output.
macro_rules! state {
    ($i:expr, $unit:expr, $disp:expr, $desc:expr) => {
        variable(
            DRIVE_STATE_NAMES[$i],
            7 + $i,
            Output,
            Continuous,
            $unit,
            $disp,
            $desc,
            Access::Output(Kind::Real, Out::State($i)),
        )
    };
}

/// A derivative of a Model Exchange state.
macro_rules! der {
    ($k:expr, $name:expr, $unit:expr, $desc:expr) => {
        variable(
            $name,
            301 + $k,
            Local,
            Continuous,
            $unit,
            NONE,
            $desc,
            Access::Output(Kind::Real, Out::Deriv($k)),
        )
    };
}

const M: Option<&str> = Some("m");
const RAD: Option<&str> = Some("rad");
const N: Option<&str> = Some("N");
const NM: Option<&str> = Some("N.m");
const MPS: Option<&str> = Some("m/s");
const RADPS: Option<&str> = Some("rad/s");
const MPS2: Option<&str> = Some("m/s2");
const RADPS2: Option<&str> = Some("rad/s2");
const HZ: Option<&str> = Some("Hz");
const PA: Option<&str> = Some("Pa");
const UM: Option<&str> = Some("um");
const MM: Option<&str> = Some("mm");
const DEG: Option<&str> = Some("deg");
const RPM: Option<&str> = Some("rpm");
const NONE: Option<&str> = None;

/// Every FMI variable of the FMU, in value-reference order: the rows below and one row per
/// parameter declaration of [`DriveParams`].
pub static VARIABLES: LazyLock<Vec<Var>> =
    LazyLock::new(|| v::table_with_params(DriveParams::DECLS, &OTHERS));

/// The rows that are not parameters: inputs, outputs and calculated parameters.
#[rustfmt::skip]
const OTHERS: [Var; 71] = [
    // Inputs.
    variable("F_x", 0, Input, Continuous, N, NONE, "external force on the shaft along x (radial, gravity direction)", Access::Input(0)),
    variable("F_y", 1, Input, Continuous, N, NONE, "external force on the shaft along y (radial)", Access::Input(1)),
    variable("F_z", 2, Input, Continuous, N, NONE, "external axial force on the shaft", Access::Input(2)),
    variable("M_x", 3, Input, Continuous, NM, NONE, "external moment on the shaft about x", Access::Input(3)),
    variable("M_y", 4, Input, Continuous, NM, NONE, "external moment on the shaft about y", Access::Input(4)),
    variable("T_m", 5, Input, Continuous, NM, NONE, "motor torque on the rotor", Access::Input(5)),
    variable("F_t", 6, Input, Continuous, N, NONE, "external axial force on the table (e.g. a cutting force)", Access::Input(6)),
    // State outputs.
    state!(0, M, UM, "radial displacement of the shaft along x"),
    state!(1, M, UM, "radial displacement of the shaft along y"),
    state!(2, M, UM, "axial position of the shaft relative to the frame (bearing deflection)"),
    state!(3, RAD, DEG, "rotation of the shaft about x"),
    state!(4, RAD, DEG, "rotation of the shaft about y"),
    state!(5, RAD, DEG, "rotation of the screw about its axis (+z, right-handed)"),
    state!(6, RAD, DEG, "rotation of the motor rotor"),
    state!(7, M, MM, "axial position of the nut and table relative to the frame"),
    state!(8, MPS, NONE, "velocity of the shaft along x"),
    state!(9, MPS, NONE, "velocity of the shaft along y"),
    state!(10, MPS, NONE, "axial velocity of the shaft"),
    state!(11, RADPS, NONE, "angular velocity of the shaft about x"),
    state!(12, RADPS, NONE, "angular velocity of the shaft about y"),
    state!(13, RADPS, RPM, "angular velocity of the screw"),
    state!(14, RADPS, RPM, "angular velocity of the motor rotor"),
    state!(15, MPS, NONE, "velocity of the table"),
    // Calculated parameters of the ball screw.
    screw!(66, "A", Fixed, M, MM, "distance between the raceway curvature centres, (f_s + f_n - 1) D_ball", |d| d.A),
    screw!(67, "K", Fixed, Some("N/m1.5"), NONE, "Hertz load-deflection constant of one ball, Q = K delta^1.5", |d| d.K),
    screw!(68, "z_p", Fixed, M, UM, "axial offset that preloads each section", |d| d.z_p),
    screw!(69, "c_r", Tunable, Some("N.s/m"), NONE, "radial damping coefficient, 4 pi zeta_r f_r m", |d| d.c_r),
    screw!(70, "c_a", Tunable, Some("N.s/m"), NONE, "axial damping coefficient of the contact (on du/dt), 4 pi zeta_a f_a m", |d| d.c_a),
    screw!(71, "c_phi_x", Tunable, Some("N.m.s/rad"), NONE, "rocking damping about x, c_r I_x / m", |d| d.c_phi_x),
    screw!(72, "c_phi_y", Tunable, Some("N.m.s/rad"), NONE, "rocking damping about y, c_r I_y / m", |d| d.c_phi_y),
    screw!(73, "M_hold", Fixed, NM, NONE, "constant moment about y that holds the deflection angle", |d| d.M_hold),
    drive!(74, "f_nat_1", HZ, "1st undamped natural frequency at the static equilibrium, phi_m held", |m| m.derived().f_nat[0]),
    drive!(75, "f_nat_2", HZ, "2nd undamped natural frequency at the static equilibrium, phi_m held", |m| m.derived().f_nat[1]),
    drive!(76, "f_nat_3", HZ, "3rd undamped natural frequency at the static equilibrium, phi_m held", |m| m.derived().f_nat[2]),
    drive!(77, "f_nat_4", HZ, "4th undamped natural frequency at the static equilibrium, phi_m held", |m| m.derived().f_nat[3]),
    drive!(78, "f_nat_5", HZ, "5th undamped natural frequency at the static equilibrium, phi_m held", |m| m.derived().f_nat[4]),
    // Further outputs.
    variable("F_Nx", 92, Output, Continuous, N, NONE, "restoring force of the nut on the shaft along x", Access::Output(Kind::Real, Out::Load(0))),
    variable("F_Ny", 93, Output, Continuous, N, NONE, "restoring force of the nut on the shaft along y", Access::Output(Kind::Real, Out::Load(1))),
    variable("F_Nz", 94, Output, Continuous, N, NONE, "elastic axial contact force (dV/du): on the table +F_Nz, on the shaft -F_Nz", Access::Output(Kind::Real, Out::Load(2))),
    variable("M_Nx", 95, Output, Continuous, NM, NONE, "restoring moment of the nut on the shaft about x", Access::Output(Kind::Real, Out::Load(3))),
    variable("M_Ny", 96, Output, Continuous, NM, NONE, "restoring moment of the nut on the shaft about y", Access::Output(Kind::Real, Out::Load(4))),
    variable("n_contact", 97, Output, Discrete, NONE, NONE, "number of balls in contact (delta > 0)", Access::Output(Kind::Integer, Out::NContact)),
    variable("Q_max", 98, Output, Continuous, N, NONE, "largest ball load", Access::Output(Kind::Real, Out::QMax)),
    variable("p_max", 99, Output, Continuous, PA, Some("MPa"), "largest Hertz contact pressure", Access::Output(Kind::Real, Out::PMax)),
    variable("T_c", 102, Output, Continuous, NM, NONE, "coupling torque on the screw, k_c (phi_m - phi_s) + c_c (w_m - w_s); in statics T_c = T_m = -p F_t", Access::Output(Kind::Real, Out::CouplingTorque)),
    variable("F_a", 103, Output, Continuous, N, NONE, "axial contact force on the table, F_Nz + c_a du/dt (on the shaft -F_a)", Access::Output(Kind::Real, Out::AxialForce)),
    variable("a_t", 104, Output, Continuous, MPS2, NONE, "acceleration of the table, dv_t/dt (depends directly on F_t)", Access::Output(Kind::Real, Out::Acceleration(15))),
    variable("alpha_m", 105, Output, Continuous, RADPS2, NONE, "angular acceleration of the motor rotor, dw_m/dt (depends directly on T_m)", Access::Output(Kind::Real, Out::Acceleration(14))),
    drive!(106, "f_nat_6", HZ, "6th undamped natural frequency at the static equilibrium, phi_m held", |m| m.derived().f_nat[5]),
    drive!(107, "f_nat_7", HZ, "7th undamped natural frequency at the static equilibrium, phi_m held", |m| m.derived().f_nat[6]),
    drive!(108, "k_axial", Some("N/m"), "static axial stiffness of the table against the frame, phi_m held, 1/(dz_t/dF_t)", |m| m.derived().k_axial),
    variable("u", 109, Output, Continuous, M, UM, "axial displacement of the shaft relative to the nut along the helix, z - z_t + p phi_s", Access::Output(Kind::Real, Out::Relative)),
    drive!(110, "p", Some("m/rad"), "lead per radian, lead / (2 pi)", |m| m.derived().p),
    // Model Exchange: the excitation phase as a state, and the derivatives of the states.
    variable("exc_phase", 300, Local, Continuous, RAD, NONE, "phase of the built-in excitation F0 sin(exc_phase), d(exc_phase)/dt = exc_omega", Access::Output(Kind::Real, Out::Phase)),
    der!(0, "der(x)", MPS, "time derivative of x"),
    der!(1, "der(y)", MPS, "time derivative of y"),
    der!(2, "der(z)", MPS, "time derivative of z"),
    der!(3, "der(phi_x)", RADPS, "time derivative of phi_x"),
    der!(4, "der(phi_y)", RADPS, "time derivative of phi_y"),
    der!(5, "der(phi_s)", RADPS, "time derivative of phi_s"),
    der!(6, "der(phi_m)", RADPS, "time derivative of phi_m"),
    der!(7, "der(z_t)", MPS, "time derivative of z_t"),
    der!(8, "der(v_x)", MPS2, "time derivative of v_x"),
    der!(9, "der(v_y)", MPS2, "time derivative of v_y"),
    der!(10, "der(v_z)", MPS2, "time derivative of v_z"),
    der!(11, "der(w_x)", RADPS2, "time derivative of w_x"),
    der!(12, "der(w_y)", RADPS2, "time derivative of w_y"),
    der!(13, "der(w_s)", RADPS2, "time derivative of w_s"),
    der!(14, "der(w_m)", RADPS2, "time derivative of w_m"),
    der!(15, "der(v_t)", MPS2, "time derivative of v_t"),
    der!(16, "der(exc_phase)", RADPS, "time derivative of exc_phase (= exc_omega)"),
];

/// Every unit the variables use: the ball screw's and the drive's stiffnesses and gear ratio.
pub const UNITS: &[Unit] = &DRIVE_UNITS;

/// The ball screw's units, then the stiffnesses and the lead the drive adds.
const DRIVE_UNITS: [Unit; super::ballscrew::UNITS.len() + 3] = join_units(
    super::ballscrew::UNITS,
    &[
        Unit {
            name: "N/m",
            base: base(1, 0, -2, 0, 0),
            display: &[],
        },
        Unit {
            name: "N.m/rad",
            base: base(1, 2, -2, 0, -1),
            display: &[],
        },
        Unit {
            name: "m/rad",
            base: base(0, 1, 0, 0, -1),
            display: &[],
        },
    ],
);

/// The feed drive's documentation sections.
const DOCUMENTATION: &str = include_str!("doc/drive.html");

/// The feed drive FMU's run: the simulation, with its outputs and derivative computed on first
/// use after each change.
#[derive(Clone, Debug)]
pub struct DriveFmu {
    sim: DriveSimulation,
    outputs: Option<DriveOutputs>,
    derivative: Option<DriveState>,
}

/// Work budget of one `fmi2DoStep`, as the ball screw's: ball-contact evaluations.
pub const BALL_EVALUATIONS_PER_STEP: u64 = super::ballscrew::BALL_EVALUATIONS_PER_STEP;

/// The contact's coordinates and the state components they are made of (x, y, z, phi_x,
/// phi_y, phi_s, z_t).
const CONTACT_STATES: [usize; 7] = [0, 1, 2, 3, 4, 5, 7];

/// RK4 is explicit: `step_size`·2π·f_max (the fastest mode with the motor free) must stay
/// inside its stability interval; refuses larger steps with a message.
fn check_rk4_step(model: &DriveModel) -> Result<(), ParamError> {
    let p = model.params();
    if p.solver != SolverKind::Rk4 {
        return Ok(());
    }
    let f_max = model.derived().f_max;
    let h_max = 2.5 / (std::f64::consts::TAU * f_max);
    if p.step_size > h_max {
        return Err(ParamError::new(
            "step_size",
            p.step_size,
            format!(
                "<= 2.5 / (2π·f_max) = {h_max:.4e} s with the RK4 solver (its stability limit \
                 at the drive's fastest mode, {f_max:.1} Hz)"
            ),
        ));
    }
    Ok(())
}

impl DriveFmu {
    /// The running simulation.
    pub fn simulation(&self) -> &DriveSimulation {
        &self.sim
    }

    fn outputs(&mut self) -> DriveOutputs {
        let sim = &self.sim;
        *self.outputs.get_or_insert_with(|| sim.outputs())
    }

    fn me_derivative(&mut self, k: usize) -> f64 {
        if k == N_DRIVE_STATE {
            return self.sim.model().params().exc_omega;
        }
        let sim = &self.sim;
        self.derivative.get_or_insert_with(|| sim.derivative())[k]
    }

    fn changed(&mut self) {
        self.outputs = None;
        self.derivative = None;
    }

    /// The ball screw's view of the state, for its validity domain: the contact coordinates
    /// (u in place of z) and their rates.
    fn contact_view(&self) -> State {
        let model = self.sim.model();
        let y = self.sim.state();
        let q = model.contact_coords(y);
        let mut view = [0.0; N_STATE];
        view[..5].copy_from_slice(&q);
        view[5..].copy_from_slice(&[y[8], y[9], model.relative_rate(y), y[11], y[12]]);
        view
    }

    /// The first limit of the validity domain the run is past now.
    pub fn violation(&mut self) -> Option<Violation> {
        let o = self.outputs().contact;
        let view = self.contact_view();
        domain::check(self.sim.model().screw(), &view, o.q_max, o.p_max)
    }

    /// Every state component and output must be finite.
    fn check_finite(&self) -> Result<(), RunError> {
        const LOADS: [&str; 5] = ["F_Nx", "F_Ny", "F_Nz", "M_Nx", "M_Ny"];
        let t = self.sim.time();
        let o = self.sim.outputs();
        let extra = [
            ("Q_max", o.contact.q_max),
            ("p_max", o.contact.p_max),
            ("F_a", o.loads.f_a),
            ("T_c", o.loads.t_c),
        ];
        let dy = self.sim.derivative();
        let values = DRIVE_STATE_NAMES
            .iter()
            .copied()
            .zip(self.sim.state().iter().copied())
            .chain(LOADS.iter().copied().zip(o.contact.load.iter().copied()))
            .chain(extra)
            .chain([("a_t", dy[15]), ("alpha_m", dy[14])]);
        crate::face::all_finite(values, t)
    }

    /// The Jacobian rows of ẏ over the 17 Model Exchange states and the 7 inputs.
    fn jacobian_rows(&self) -> (Vec<f64>, Vec<f64>) {
        let (a, b, g) = self
            .sim
            .model()
            .jacobian(self.sim.state(), self.sim.phase());
        let n = N_ME;
        let mut da = vec![0.0; n * n];
        let mut db = vec![0.0; n * N_DRIVE_INPUTS];
        for i in 0..N_DRIVE_STATE {
            for j in 0..N_DRIVE_STATE {
                da[i * n + j] = a[(i, j)];
            }
            da[i * n + N_DRIVE_STATE] = g[i];
            for j in 0..N_DRIVE_INPUTS {
                db[i * N_DRIVE_INPUTS + j] = b[(i, j)];
            }
        }
        (da, db)
    }
}

impl FmuModel for DriveFmu {
    type Params = DriveParams;
    type Output = Out;

    const INFO: ModelInfo = ModelInfo {
        identifier: "BallScrewDrive",
        description: "Feed drive with a preloaded ball screw: motor, torsional coupling, fixed \
            bearing, the nut's exact Hertz contact of every ball on the helix, table on guideways",
        summary: "Feed drive: motor, coupling, fixed bearing, ball screw with Hertz contact, table",
        units: UNITS,
        default_experiment: [0.0, 0.1, 1e-4],
        max_output_derivative_order: 1,
        warnings: "warnings: the run left the model's validity domain (p_max > p_limit, \
            |phi| > 0.05 rad, delta_max > 0.1 A, contact-point speed > 1 % of the wave speed)",
        limits: &domain::LIMITS,
        documentation: DOCUMENTATION,
    };
    const N_INPUTS: usize = N_DRIVE_INPUTS;

    fn variables() -> &'static [Var] {
        &VARIABLES
    }

    fn validate(params: &DriveParams) -> Result<(), ParamError> {
        params.validate()
    }

    fn instantiate(params: &DriveParams, t_start: f64) -> Result<Self, String> {
        let model = DriveModel::new(params.clone()).map_err(|e| e.to_string())?;
        check_rk4_step(&model).map_err(|e| e.to_string())?;
        let fmu = DriveFmu {
            sim: DriveSimulation::new(model, t_start),
            outputs: None,
            derivative: None,
        };
        fmu.check_finite().map_err(|e| e.to_string())?;
        Ok(fmu)
    }

    fn time(&self) -> f64 {
        self.sim.time()
    }

    fn set_input(&mut self, i: usize, value: f64) {
        self.sim.set_input(i, value);
        self.derivative = None;
        self.outputs = None;
    }

    /// Forces |F| <= 1e9 N, moments and the motor torque |M| <= 1e8 N·m.
    fn check_input(i: usize, value: f64) -> Result<(), String> {
        let name = DRIVE_INPUT_NAMES[i];
        let limit = if matches!(i, 0..3 | 6) { 1e9 } else { 1e8 };
        crate::face::check_input_range(name, value, limit)
    }

    fn set_input_rate(&mut self, i: usize, rate: f64) {
        self.sim.set_input_rate(i, rate);
        self.derivative = None;
        self.outputs = None;
    }

    crate::face::contact_run!(BALL_EVALUATIONS_PER_STEP);

    fn output(&mut self, o: Out) -> Value {
        match o {
            Out::State(i) => Value::Real(self.sim.state()[i]),
            Out::Load(i) => Value::Real(self.outputs().contact.load[i]),
            Out::NContact => Value::Integer(self.outputs().contact.n_contact),
            Out::QMax => Value::Real(self.outputs().contact.q_max),
            Out::PMax => Value::Real(self.outputs().contact.p_max),
            Out::CouplingTorque => Value::Real(self.outputs().loads.t_c),
            Out::AxialForce => Value::Real(self.outputs().loads.f_a),
            Out::Relative => Value::Real(self.sim.model().contact_coords(self.sim.state())[2]),
            Out::Acceleration(k) => Value::Real(self.me_derivative(k)),
            Out::Screw(get) => Value::Real(get(self.sim.model().screw().derived())),
            Out::Drive(get) => Value::Real(get(self.sim.model())),
            Out::Phase => Value::Real(self.sim.phase()),
            Out::Deriv(k) => Value::Real(self.me_derivative(k)),
        }
    }

    /// States from the equations of motion, the contact loads as ∂F_N/∂q_c·q̇_c, u as u̇.
    fn output_derivative(&mut self, o: Out) -> Option<f64> {
        let model = self.sim.model();
        let y = *self.sim.state();
        Some(match o {
            Out::State(i) => {
                let sim = &self.sim;
                self.derivative.get_or_insert_with(|| sim.derivative())[i]
            }
            Out::Load(i) => {
                let q = model.contact_coords(&y);
                let q_dot = model.contact_coords(&y[N_DRIVE_COORDS..]);
                let jac = model.screw().jacobian(&q);
                (0..5).map(|j| jac[(i, j)] * q_dot[j]).sum()
            }
            Out::Relative => model.relative_rate(&y),
            Out::Phase => model.params().exc_omega,
            _ => return None,
        })
    }

    fn set_tunables(&mut self, p: &DriveParams) -> Result<(), ParamError> {
        let model = self.sim.model_mut();
        model.set_excitation(p.exc_F0, p.exc_omega)?;
        model.set_damping_ratios(p.zeta_r, p.zeta_a)?;
        self.changed();
        Ok(())
    }

    /// Limit `k` of the validity domain ([`domain::LIMITS`]) on the contact, unless
    /// `on_invalid` = 0.
    fn limit_exceeded(&mut self, params: &DriveParams, k: usize) -> Option<String> {
        if params.on_invalid == OnInvalid::Ignore {
            return None;
        }
        let o = self.outputs().contact;
        let view = self.contact_view();
        let v = domain::check_limit(self.sim.model().screw(), &view, o.q_max, o.p_max, k)?;
        Some(crate::face::limit_message(k, &v))
    }

    /// The accelerations depend directly on the force or torque on their inertia.
    fn output_dependencies(name: &str) -> &'static [&'static str] {
        match name {
            "a_t" => &["F_t"],
            "alpha_m" => &["T_m"],
            _ => &[],
        }
    }

    const N_STATES: usize = N_ME;

    fn state_refs() -> &'static [(u32, u32)] {
        &ME_REFS
    }

    /// ẋ_i = v_i. The shaft's x, y, phi_x, phi_y rates depend on the contact's coordinates
    /// (x, y, z, phi_x, phi_y, phi_s, z_t), their own velocity, their input and the phase;
    /// v_z, w_s and v_t also on the rates of u (v_z, w_s, v_t); w_s and w_m on the coupling
    /// (phi_s, phi_m, w_s, w_m); ϑ̇ = exc_omega on nothing.
    fn derivative_dependencies(k: usize) -> (Vec<usize>, Vec<usize>) {
        let n = N_DRIVE_COORDS;
        let axial_rates = [n + idx::Z, n + idx::PHI_S, n + idx::Z_T];
        let coupling = [idx::PHI_S, idx::PHI_M, n + idx::PHI_S, n + idx::PHI_M];
        let mut states = Vec::new();
        let mut inputs = Vec::new();
        if k < n {
            states.push(k + n);
        } else if k < N_DRIVE_STATE {
            let i = k - n;
            if i != idx::PHI_M {
                states.extend(CONTACT_STATES);
            }
            match i {
                idx::X | idx::Y | idx::PHI_X | idx::PHI_Y => {
                    states.extend([k, N_DRIVE_STATE]);
                    inputs.push(i);
                }
                idx::Z => {
                    states.extend(axial_rates);
                    states.push(N_DRIVE_STATE);
                    inputs.push(2);
                }
                idx::PHI_S => {
                    states.extend(axial_rates);
                    states.extend(coupling);
                }
                idx::PHI_M => {
                    states.extend(coupling);
                    inputs.push(5);
                }
                _ => {
                    states.extend(axial_rates);
                    inputs.push(6);
                }
            }
            states.sort_unstable();
            states.dedup();
        }
        (states, inputs)
    }

    fn output_state_dependencies(name: &str) -> Vec<usize> {
        match by_name(name).map(|v| v.access) {
            Some(Access::Output(_, Out::State(i))) => vec![i],
            Some(Access::Output(_, Out::Load(_) | Out::NContact | Out::QMax | Out::PMax)) => {
                CONTACT_STATES.to_vec()
            }
            Some(Access::Output(_, Out::Relative)) => vec![idx::Z, idx::PHI_S, idx::Z_T],
            Some(Access::Output(_, Out::AxialForce)) => {
                let n = N_DRIVE_COORDS;
                let mut s = CONTACT_STATES.to_vec();
                s.extend([n + idx::Z, n + idx::PHI_S, n + idx::Z_T]);
                s
            }
            Some(Access::Output(_, Out::CouplingTorque)) => {
                let n = N_DRIVE_COORDS;
                vec![idx::PHI_S, idx::PHI_M, n + idx::PHI_S, n + idx::PHI_M]
            }
            Some(Access::Output(_, Out::Acceleration(k))) => Self::derivative_dependencies(k).0,
            _ => Vec::new(),
        }
    }

    fn me_states(&self, x: &mut [f64]) {
        x[..N_DRIVE_STATE].copy_from_slice(self.sim.state());
        x[N_DRIVE_STATE] = self.sim.phase();
    }

    /// Nominal magnitudes: every position that moves the contact (x, y, z, z_t) the preload
    /// deflection δ0 of one ball (A·1e-2 without preload), the shaft's rotations δ0/(d_m/2),
    /// the screw's and the motor's δ0/p (a turn that moves the nut by δ0), velocities the
    /// position nominal × 2π·f_max, the phase 1 rad.
    fn me_nominals(&self, x: &mut [f64]) {
        let model = self.sim.model();
        let (p, d) = (model.params(), model.screw().derived());
        let delta0 = if p.F_preload > 0.0 {
            (p.F_preload / (p.N_balls as f64 * d.K * p.alpha_0.sin())).powf(2.0 / 3.0)
        } else {
            d.A * 1e-2
        };
        let rot = delta0 / (0.5 * p.d_m);
        let turn = delta0 / model.derived().p;
        let omega = std::f64::consts::TAU * model.derived().f_max;
        let q = [delta0, delta0, delta0, rot, rot, turn, turn, delta0];
        for i in 0..N_DRIVE_COORDS {
            x[i] = q[i];
            x[i + N_DRIVE_COORDS] = q[i] * omega;
        }
        x[N_DRIVE_STATE] = 1.0;
    }

    /// Refuses states that push the contact beyond its geometry: |x|, |y|, |u| larger than A
    /// or a rocking rotation moving a ball by more than A (the host's step is too large).
    fn me_set_states(&mut self, x: &[f64]) -> Result<(), String> {
        let model = self.sim.model();
        let (a, half_dm) = (model.screw().derived().A, 0.5 * model.params().d_m);
        let q = model.contact_coords(&x[..N_DRIVE_COORDS]);
        let names = ["x", "y", "u = z - z_t + p phi_s", "phi_x", "phi_y"];
        for i in 0..5 {
            let reach = if i < 3 {
                q[i].abs()
            } else {
                q[i].abs() * half_dm
            };
            if !(reach <= a) {
                return Err(format!(
                    "states give `{}` = {:e}, moving the contact by {reach:e} m, beyond the contact law's range A = {a:e} m: the host's step is too large (reduce the step or tighten the tolerance)",
                    names[i], q[i]
                ));
            }
        }
        let mut y = [0.0; N_DRIVE_STATE];
        y.copy_from_slice(&x[..N_DRIVE_STATE]);
        self.sim.set_state(y);
        self.sim.set_phase(x[N_DRIVE_STATE]);
        self.changed();
        Ok(())
    }

    fn me_set_time(&mut self, t: f64) {
        self.sim.set_time(t);
        self.derivative = None;
    }

    fn me_derivatives(&mut self, dx: &mut [f64]) -> Result<(), String> {
        for (k, d) in dx.iter_mut().enumerate() {
            *d = self.me_derivative(k);
        }
        Ok(())
    }

    /// ∂ẋ/∂x and ∂ẋ/∂u from the analytic contact Jacobian through u = z − z_t + p·phi_s.
    fn me_jacobian(&mut self) -> Option<(Vec<f64>, Vec<f64>)> {
        Some(self.jacobian_rows())
    }

    fn output_partials(&mut self, o: Out) -> Option<(Vec<f64>, Vec<f64>)> {
        let unit = |k: usize| {
            let mut e = vec![0.0; N_ME];
            e[k] = 1.0;
            (e, vec![0.0; N_DRIVE_INPUTS])
        };
        let model = self.sim.model();
        let y = *self.sim.state();
        let pl = model.derived().p;
        // ∂/∂y of a function of the contact coordinates, from its gradient over q_c.
        let through_contact = |g: [f64; 5]| {
            let mut dx = vec![0.0; N_ME];
            dx[idx::X] = g[0];
            dx[idx::Y] = g[1];
            dx[idx::Z] = g[2];
            dx[idx::PHI_S] = pl * g[2];
            dx[idx::Z_T] = -g[2];
            dx[idx::PHI_X] = g[3];
            dx[idx::PHI_Y] = g[4];
            dx
        };
        match o {
            Out::State(i) => Some(unit(i)),
            Out::Phase => Some(unit(N_DRIVE_STATE)),
            Out::Load(i) => {
                let jac = model.screw().jacobian(&model.contact_coords(&y));
                let g = std::array::from_fn(|j| jac[(i, j)]);
                Some((through_contact(g), vec![0.0; N_DRIVE_INPUTS]))
            }
            Out::Relative => Some((
                through_contact([0.0, 0.0, 1.0, 0.0, 0.0]),
                vec![0.0; N_DRIVE_INPUTS],
            )),
            Out::AxialForce => {
                let jac = model.screw().jacobian(&model.contact_coords(&y));
                let mut dx = through_contact(std::array::from_fn(|j| jac[(2, j)]));
                let c_a = model.screw().derived().c_a;
                let n = N_DRIVE_COORDS;
                dx[n + idx::Z] = c_a;
                dx[n + idx::PHI_S] = c_a * pl;
                dx[n + idx::Z_T] = -c_a;
                Some((dx, vec![0.0; N_DRIVE_INPUTS]))
            }
            Out::CouplingTorque => {
                let p = model.params();
                let n = N_DRIVE_COORDS;
                let mut dx = vec![0.0; N_ME];
                dx[idx::PHI_M] = p.k_c;
                dx[idx::PHI_S] = -p.k_c;
                dx[n + idx::PHI_M] = p.c_c;
                dx[n + idx::PHI_S] = -p.c_c;
                Some((dx, vec![0.0; N_DRIVE_INPUTS]))
            }
            Out::Acceleration(k) | Out::Deriv(k) => {
                let (a, b) = self.jacobian_rows();
                Some((
                    a[k * N_ME..(k + 1) * N_ME].to_vec(),
                    b[k * N_DRIVE_INPUTS..(k + 1) * N_DRIVE_INPUTS].to_vec(),
                ))
            }
            Out::NContact | Out::QMax | Out::PMax | Out::Screw(_) | Out::Drive(_) => None,
        }
    }

    fn array_output(&mut self, name: &str) -> Option<Vec<f64>> {
        let model = self.sim.model();
        let q = model.contact_coords(self.sim.state());
        let balls = model.balls().per_ball(&q);
        match name {
            "delta" => Some(balls.map(|(delta, _)| delta).collect()),
            "Q" => Some(balls.map(|(_, load)| load).collect()),
            _ => None,
        }
    }

    fn tolerance_parameter() -> Option<&'static str> {
        Some("rel_tol")
    }

    fn read_run(params: &DriveParams, r: &mut Reader) -> Result<Self, StateError> {
        let snap = DriveSnapshot {
            time: r.finite("time")?,
            state: r.finites::<N_DRIVE_STATE>("state")?,
            phase: r.finite("excitation phase")?,
            inputs: r.finites::<N_DRIVE_INPUTS>("simulation input")?,
            input_rates: r.finites::<N_DRIVE_INPUTS>("simulation input derivative")?,
            input_times: r.finites::<N_DRIVE_INPUTS>("input time")?,
            next_step: r.finite("next step")?,
            last_error: r.finite("last error norm")?,
        };
        let content = |e: String| StateError::Content(e);
        if !(snap.next_step >= 0.0 && snap.last_error > 0.0) {
            return Err(content(format!(
                "adaptive solver memory next step = {} s, last error = {} (must be >= 0 and > 0)",
                snap.next_step, snap.last_error
            )));
        }
        if !(0.0..std::f64::consts::TAU).contains(&snap.phase) {
            return Err(content(format!(
                "excitation phase = {} rad is not in [0, 2π)",
                snap.phase
            )));
        }
        if let Some(t) = snap.input_times.iter().find(|&&t| t > snap.time) {
            return Err(content(format!(
                "an input was set at t = {t} s, after the run's time {} s",
                snap.time
            )));
        }
        for (i, value) in snap.inputs.iter().enumerate() {
            Self::check_input(i, *value).map_err(content)?;
        }
        let model = DriveModel::new(params.clone()).map_err(|e| content(e.to_string()))?;
        let fmu = DriveFmu {
            sim: DriveSimulation::restore(model, snap),
            outputs: None,
            derivative: None,
        };
        fmu.check_finite().map_err(|e| content(e.to_string()))?;
        Ok(fmu)
    }
}
