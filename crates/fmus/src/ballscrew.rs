//! The ball screw's FMI face: its variable table (the names of MODEL.md; parameter rows come
//! from the declarations in [`crate::model::params`]), its units and documentation, and the
//! [`FmuModel`] implementation around a [`Simulation`].

use crate::fmi::model::{FmuModel, ModelInfo};
use crate::fmi::state::{Reader, StateError};
use crate::fmi::variables::{self as v, base, si, variable, Access, Kind, Unit, Value, Variable};
use crate::model::domain::{self, Violation};
use crate::model::{
    Derived, Model, OnInvalid, ParamError, Params, SolverKind, N_STATE, STATE_NAMES,
};
use crate::simulation::{Outputs, Simulation, Snapshot};
use ballscrew_physics::error::RunError;
use std::sync::LazyLock;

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
    /// The excitation phase ϑ (the 11th Model Exchange state).
    Phase,
    /// The time derivative of Model Exchange state k (0 … 10: x … w_y, ϑ).
    Deriv(usize),
}

/// Number of Model Exchange states: the ten of the equations of motion and the phase ϑ.
pub const N_ME: usize = N_STATE + 1;

/// The Model Exchange states x … w_y and exc_phase, by name; each has `der(name)`.
const ME_STATES: [&str; N_ME] = [
    "x",
    "y",
    "z",
    "phi_x",
    "phi_y",
    "v_x",
    "v_y",
    "v_z",
    "w_x",
    "w_y",
    "exc_phase",
];

/// Value references of the Model Exchange states and of their derivatives, looked up by name.
static ME_REFS: LazyLock<Vec<(u32, u32)>> = LazyLock::new(|| {
    ME_STATES
        .iter()
        .map(|n| {
            (
                v::vr_of(&VARIABLES, n),
                v::vr_of(&VARIABLES, &format!("der({n})")),
            )
        })
        .collect()
});

/// Value references of the Model Exchange states, in state order.
pub fn state_refs() -> [u32; N_ME] {
    std::array::from_fn(|k| ME_REFS[k].0)
}

/// Value references of the derivatives of the Model Exchange states, in state order.
pub fn derivative_refs() -> [u32; N_ME] {
    std::array::from_fn(|k| ME_REFS[k].1)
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
const UM: Option<&str> = Some("um");
const MM: Option<&str> = Some("mm");
const DEG: Option<&str> = Some("deg");
const NONE: Option<&str> = None;

/// Every FMI variable of the FMU, in value-reference order: the rows below and one row per
/// parameter declaration of [`Params`].
pub static VARIABLES: LazyLock<Vec<Var>> =
    LazyLock::new(|| v::table_with_params(Params::DECLS, &OTHERS));

/// The rows that are not parameters: inputs, outputs and calculated parameters.
#[rustfmt::skip]
const OTHERS: [Var; 48] = [
    // Inputs.
    variable("F_x", 0, Input, Continuous, N, NONE, "external force on the shaft along x (radial, gravity direction)", Access::Input(0)),
    variable("F_y", 1, Input, Continuous, N, NONE, "external force on the shaft along y (radial)", Access::Input(1)),
    variable("F_z", 2, Input, Continuous, N, NONE, "external force on the shaft along z (axial)", Access::Input(2)),
    variable("M_x", 3, Input, Continuous, NM, NONE, "external moment on the shaft about x", Access::Input(3)),
    variable("M_y", 4, Input, Continuous, NM, NONE, "external moment on the shaft about y", Access::Input(4)),
    // State outputs.
    variable(STATE_NAMES[0], 5, Output, Continuous, M, UM, "radial displacement of the shaft along x", Access::Output(Kind::Real, Out::State(0))),
    variable(STATE_NAMES[1], 6, Output, Continuous, M, UM, "radial displacement of the shaft along y", Access::Output(Kind::Real, Out::State(1))),
    variable(STATE_NAMES[2], 7, Output, Continuous, M, UM, "axial displacement of the shaft", Access::Output(Kind::Real, Out::State(2))),
    variable(STATE_NAMES[3], 8, Output, Continuous, RAD, DEG, "rotation of the shaft about x", Access::Output(Kind::Real, Out::State(3))),
    variable(STATE_NAMES[4], 9, Output, Continuous, RAD, DEG, "rotation of the shaft about y", Access::Output(Kind::Real, Out::State(4))),
    variable(STATE_NAMES[5], 10, Output, Continuous, MPS, NONE, "velocity along x", Access::Output(Kind::Real, Out::State(5))),
    variable(STATE_NAMES[6], 11, Output, Continuous, MPS, NONE, "velocity along y", Access::Output(Kind::Real, Out::State(6))),
    variable(STATE_NAMES[7], 12, Output, Continuous, MPS, NONE, "velocity along z", Access::Output(Kind::Real, Out::State(7))),
    variable(STATE_NAMES[8], 13, Output, Continuous, RADPS, NONE, "angular velocity about x", Access::Output(Kind::Real, Out::State(8))),
    variable(STATE_NAMES[9], 14, Output, Continuous, RADPS, NONE, "angular velocity about y", Access::Output(Kind::Real, Out::State(9))),
    // Further outputs.
    variable("F_Nx", 15, Output, Continuous, N, NONE, "restoring force of the nut on the shaft along x", Access::Output(Kind::Real, Out::Load(0))),
    variable("F_Ny", 16, Output, Continuous, N, NONE, "restoring force of the nut on the shaft along y", Access::Output(Kind::Real, Out::Load(1))),
    variable("F_Nz", 17, Output, Continuous, N, NONE, "restoring force of the nut on the shaft along z", Access::Output(Kind::Real, Out::Load(2))),
    variable("M_Nx", 18, Output, Continuous, NM, NONE, "restoring moment of the nut on the shaft about x", Access::Output(Kind::Real, Out::Load(3))),
    variable("M_Ny", 19, Output, Continuous, NM, NONE, "restoring moment of the nut on the shaft about y", Access::Output(Kind::Real, Out::Load(4))),
    variable("n_contact", 20, Output, Discrete, NONE, NONE, "number of balls in contact (delta > 0)", Access::Output(Kind::Integer, Out::NContact)),
    variable("Q_max", 21, Output, Continuous, N, NONE, "largest ball load", Access::Output(Kind::Real, Out::QMax)),
    variable("p_max", 22, Output, Continuous, PA, Some("MPa"), "largest Hertz contact pressure", Access::Output(Kind::Real, Out::PMax)),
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
    // Model Exchange: the excitation phase as a state, and the derivatives of the states.
    variable("exc_phase", 79, Local, Continuous, RAD, NONE, "phase of the built-in excitation F0 sin(exc_phase), d(exc_phase)/dt = exc_omega", Access::Output(Kind::Real, Out::Phase)),
    variable("der(x)", 80, Local, Continuous, MPS, NONE, "time derivative of x", Access::Output(Kind::Real, Out::Deriv(0))),
    variable("der(y)", 81, Local, Continuous, MPS, NONE, "time derivative of y", Access::Output(Kind::Real, Out::Deriv(1))),
    variable("der(z)", 82, Local, Continuous, MPS, NONE, "time derivative of z", Access::Output(Kind::Real, Out::Deriv(2))),
    variable("der(phi_x)", 83, Local, Continuous, RADPS, NONE, "time derivative of phi_x", Access::Output(Kind::Real, Out::Deriv(3))),
    variable("der(phi_y)", 84, Local, Continuous, RADPS, NONE, "time derivative of phi_y", Access::Output(Kind::Real, Out::Deriv(4))),
    variable("der(v_x)", 85, Local, Continuous, MPS2, NONE, "time derivative of v_x", Access::Output(Kind::Real, Out::Deriv(5))),
    variable("der(v_y)", 86, Local, Continuous, MPS2, NONE, "time derivative of v_y", Access::Output(Kind::Real, Out::Deriv(6))),
    variable("der(v_z)", 87, Local, Continuous, MPS2, NONE, "time derivative of v_z", Access::Output(Kind::Real, Out::Deriv(7))),
    variable("der(w_x)", 88, Local, Continuous, RADPS2, NONE, "time derivative of w_x", Access::Output(Kind::Real, Out::Deriv(8))),
    variable("der(w_y)", 89, Local, Continuous, RADPS2, NONE, "time derivative of w_y", Access::Output(Kind::Real, Out::Deriv(9))),
    variable("der(exc_phase)", 90, Local, Continuous, RADPS, NONE, "time derivative of exc_phase (= exc_omega)", Access::Output(Kind::Real, Out::Deriv(10))),
];

const MPS2: Option<&str> = Some("m/s2");
const RADPS2: Option<&str> = Some("rad/s2");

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
    Unit {
        name: "rad/s2",
        base: base(0, 0, -2, 0, 1),
        display: &[],
    },
];

/// The ball screw's documentation sections (equations, co-simulation behaviour, limits,
/// deviations from the paper).
const DOCUMENTATION: &str = include_str!("doc/ballscrew.html");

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

    /// The derivative of Model Exchange state k (0 … 9 the equations of motion, 10 the
    /// phase's rate exc_omega).
    fn me_derivative(&mut self, k: usize) -> f64 {
        if k == N_STATE {
            return self.sim.model().params().exc_omega;
        }
        let sim = &self.sim;
        self.derivative.get_or_insert_with(|| sim.derivative())[k]
    }

    fn changed(&mut self) {
        self.outputs = None;
        self.derivative = None;
    }
}

/// Work budget of one `fmi2DoStep`: ball-contact evaluations (right-hand-side evaluations ×
/// 2·N_balls). The cap triggers after about 0.1 s on the 2-core build machine under load; with
/// the default parameters it allows 36,231 adaptive steps or 54,347 RK4 steps per call.
pub const BALL_EVALUATIONS_PER_STEP: u64 = 10_000_000;

/// RK4 is explicit: with the RK4 solver, `step_size`·2π·f_nat_5 must stay inside its stability
/// interval on the imaginary axis (2√2 ≈ 2.83); refuses larger steps with a message.
fn check_rk4_step(model: &Model) -> Result<(), ParamError> {
    let p = model.params();
    if p.solver != SolverKind::Rk4 {
        return Ok(());
    }
    let omega = std::f64::consts::TAU * model.derived().f_nat[4];
    let h_max = 2.5 / omega;
    if p.step_size > h_max {
        return Err(ParamError::new(
            "step_size",
            p.step_size,
            format!(
                "<= 2.5 / (2π·f_nat_5) = {h_max:.4e} s with the RK4 solver (its stability limit \
                 at the fastest mode, f_nat_5 = {:.1} Hz)",
                model.derived().f_nat[4]
            ),
        ));
    }
    Ok(())
}

impl BallScrewFmu {
    /// The first limit of the validity domain the run is past now.
    pub fn violation(&mut self) -> Option<Violation> {
        let o = self.outputs();
        domain::check(self.sim.model(), self.sim.state(), o.q_max, o.p_max)
    }

    /// Every state component and output must be finite.
    fn check_finite(&self) -> Result<(), RunError> {
        const STATE: [&str; N_STATE] = [
            "x", "y", "z", "phi_x", "phi_y", "v_x", "v_y", "v_z", "w_x", "w_y",
        ];
        const LOADS: [&str; 5] = ["F_Nx", "F_Ny", "F_Nz", "M_Nx", "M_Ny"];
        let t = self.sim.time();
        let o = self.sim.outputs();
        let extra = [("Q_max", o.q_max), ("p_max", o.p_max)];
        let values = STATE
            .iter()
            .copied()
            .zip(self.sim.state().iter().copied())
            .chain(LOADS.iter().copied().zip(o.load.iter().copied()))
            .chain(extra);
        crate::face::all_finite(values, t)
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
        warnings: "warnings: the run left the model's validity domain (p_max > p_limit, \
            |phi| > 0.05 rad, delta_max > 0.1 A, contact-point speed > 1 % of the wave speed)",
        limits: &domain::LIMITS,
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
        check_rk4_step(&model).map_err(|e| e.to_string())?;
        let fmu = BallScrewFmu {
            sim: Simulation::new(model, t_start),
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
    }

    /// Forces |F| <= 1e9 N, moments |M| <= 1e8 N·m: far beyond any ball screw's load (a
    /// larger one only leaves the validity domain faster) and finite in every output.
    fn check_input(i: usize, value: f64) -> Result<(), String> {
        let name = ["F_x", "F_y", "F_z", "M_x", "M_y"][i];
        let limit = if i < 3 { 1e9 } else { 1e8 };
        crate::face::check_input_range(name, value, limit)
    }

    fn set_input_rate(&mut self, i: usize, rate: f64) {
        self.sim.set_input_rate(i, rate);
        self.derivative = None;
    }

    crate::face::contact_run!(BALL_EVALUATIONS_PER_STEP);

    fn output(&mut self, o: Out) -> Value {
        match o {
            Out::State(i) => Value::Real(self.sim.state()[i]),
            Out::Load(i) => Value::Real(self.outputs().load[i]),
            Out::NContact => Value::Integer(self.outputs().n_contact),
            Out::QMax => Value::Real(self.outputs().q_max),
            Out::PMax => Value::Real(self.outputs().p_max),
            Out::Derived(get) => Value::Real(get(self.sim.model().derived())),
            Out::Phase => Value::Real(self.sim.phase()),
            Out::Deriv(k) => Value::Real(self.me_derivative(k)),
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
            Out::Phase => self.sim.model().params().exc_omega,
            Out::NContact | Out::Derived(_) | Out::Deriv(_) => return None,
        })
    }

    fn set_tunables(&mut self, p: &Params) -> Result<(), ParamError> {
        let model = self.sim.model_mut();
        model.set_excitation(p.exc_F0, p.exc_omega)?;
        model.set_damping_ratios(p.zeta_r, p.zeta_a)?;
        self.derivative = None;
        Ok(())
    }

    /// `on_invalid` = 2: leaving the validity domain refuses the call (fmi2Discard).
    fn limits_are_errors(params: &Params) -> bool {
        params.on_invalid == OnInvalid::Error
    }

    /// Limit `k` of the validity domain ([`domain::LIMITS`]), unless `on_invalid` = 0.
    fn limit_exceeded(&mut self, params: &Params, k: usize) -> Option<String> {
        if params.on_invalid == OnInvalid::Ignore {
            return None;
        }
        let o = self.outputs();
        let v = domain::check_limit(self.sim.model(), self.sim.state(), o.q_max, o.p_max, k)?;
        Some(crate::face::limit_message(k, &v))
    }

    const N_STATES: usize = N_ME;

    fn state_refs() -> &'static [(u32, u32)] {
        &ME_REFS
    }

    /// ẋ_i = v_i; v̇_i = (external_i(u_i, ϑ) − c_i·v_i − F_N,i(q))/m_i depends on every
    /// position (the contact couples all five: the rotations reach the translations through
    /// the balls' lever arms, see the test of the Jacobian's sparsity), on its own velocity
    /// (diagonal damping), its own input and the phase; ϑ̇ = exc_omega on nothing.
    fn derivative_dependencies(k: usize) -> (Vec<usize>, Vec<usize>) {
        match k {
            0..5 => (vec![k + 5], Vec::new()),
            5..10 => {
                let mut states: Vec<usize> = (0..5).collect();
                states.extend([k, 10]);
                (states, vec![k - 5])
            }
            _ => (Vec::new(), Vec::new()),
        }
    }

    fn output_state_dependencies(name: &str) -> Vec<usize> {
        match by_name(name).map(|v| v.access) {
            Some(Access::Output(_, Out::State(i))) => vec![i],
            Some(Access::Output(_, Out::Load(_) | Out::NContact | Out::QMax | Out::PMax)) => {
                (0..5).collect()
            }
            _ => Vec::new(),
        }
    }

    fn me_states(&self, x: &mut [f64]) {
        x[..N_STATE].copy_from_slice(self.sim.state());
        x[N_STATE] = self.sim.phase();
    }

    /// Nominal magnitudes, so that a host's tolerance `rtol·nominal` is meaningful for every
    /// state: positions the preload deflection δ0 = (F_preload/(N_balls·K·sin α0))^(2/3) of
    /// one ball (the scale of every elastic motion; A·1e-2 without preload), rotations
    /// δ0/(d_m/2) (a tilt that moves a ball by δ0), velocities nominal position × 2π·f_nat_5
    /// (the fastest mode at that amplitude), the phase 1 rad.
    fn me_nominals(&self, x: &mut [f64]) {
        let model = self.sim.model();
        let (p, d) = (model.params(), model.derived());
        let delta0 = if p.F_preload > 0.0 {
            (p.F_preload / (p.N_balls as f64 * d.K * p.alpha_0.sin())).powf(2.0 / 3.0)
        } else {
            d.A * 1e-2
        };
        let rot = delta0 / (0.5 * p.d_m);
        let omega = std::f64::consts::TAU * d.f_nat[4];
        let q = [delta0, delta0, delta0, rot, rot];
        for i in 0..5 {
            x[i] = q[i];
            x[i + 5] = q[i] * omega;
        }
        x[10] = 1.0;
    }

    /// Refuses positions beyond the contact law's geometry: a translation larger than A (the
    /// distance between the raceway curvature centres) or a rotation moving a ball by more
    /// than A would overlap ball and raceways by more than the ball's own clearance, far
    /// outside the elastic Hertz law; a host's step that large is too large.
    fn me_set_states(&mut self, x: &[f64]) -> Result<(), String> {
        let model = self.sim.model();
        let (a, half_dm) = (model.derived().A, 0.5 * model.params().d_m);
        for i in 0..5 {
            let reach = if i < 3 {
                x[i].abs()
            } else {
                x[i].abs() * half_dm
            };
            if reach > a {
                let name = OTHERS[5 + i].name;
                let unit = if i < 3 { "m" } else { "rad" };
                return Err(format!(
                    "state `{name}` = {:e} {unit} moves the shaft by {reach:e} m, beyond the contact law's range A = {a:e} m: the host's step is too large (reduce the step or tighten the tolerance)",
                    x[i]
                ));
            }
        }
        let mut y = [0.0; N_STATE];
        y.copy_from_slice(&x[..N_STATE]);
        self.sim.set_state(y);
        self.sim.set_phase(x[N_STATE]);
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

    /// ∂ẋ/∂x and ∂ẋ/∂u from the analytic contact Jacobian ∂F_N/∂q.
    fn me_jacobian(&mut self) -> Option<(Vec<f64>, Vec<f64>)> {
        let model = self.sim.model();
        let (p, d) = (model.params(), model.derived());
        let y = self.sim.state();
        let jac = model.jacobian(&[y[0], y[1], y[2], y[3], y[4]]);
        let mass = [p.m, p.m, p.m, p.I_x, p.I_y];
        let damping = [d.c_r, d.c_r, d.c_a, d.c_phi_x, d.c_phi_y];
        let arm = [1.0, 1.0, 1.0, p.exc_arm, p.exc_arm];
        let exc_rate = p.exc_F0 * self.sim.phase().cos();
        let n = N_ME;
        let mut a = vec![0.0; n * n];
        let mut b = vec![0.0; n * 5];
        for i in 0..5 {
            a[i * n + 5 + i] = 1.0;
            let row = (5 + i) * n;
            for j in 0..5 {
                a[row + j] = -jac[(i, j)] / mass[i];
            }
            a[row + 5 + i] = -damping[i] / mass[i];
            a[row + 10] = arm[i] * exc_rate / mass[i];
            b[(5 + i) * 5 + i] = 1.0 / mass[i];
        }
        Some((a, b))
    }

    fn output_partials(&mut self, o: Out) -> Option<(Vec<f64>, Vec<f64>)> {
        let unit = |k: usize| {
            let mut e = vec![0.0; N_ME];
            e[k] = 1.0;
            (e, vec![0.0; 5])
        };
        match o {
            Out::State(i) => Some(unit(i)),
            Out::Phase => Some(unit(10)),
            Out::Load(i) => {
                let y = self.sim.state();
                let jac = self.sim.model().jacobian(&[y[0], y[1], y[2], y[3], y[4]]);
                let mut dx = vec![0.0; N_ME];
                for j in 0..5 {
                    dx[j] = jac[(i, j)];
                }
                Some((dx, vec![0.0; 5]))
            }
            Out::Deriv(k) => {
                let (a, b) = self.me_jacobian()?;
                Some((
                    a[k * N_ME..(k + 1) * N_ME].to_vec(),
                    b[k * 5..(k + 1) * 5].to_vec(),
                ))
            }
            // Maxima over the balls and a count: not differentiable.
            Out::NContact | Out::QMax | Out::PMax | Out::Derived(_) => None,
        }
    }

    fn array_output(&mut self, name: &str) -> Option<Vec<f64>> {
        let y = self.sim.state();
        let q = [y[0], y[1], y[2], y[3], y[4]];
        let balls = self.sim.model().balls().per_ball(&q);
        match name {
            "delta" => Some(balls.map(|(delta, _)| delta).collect()),
            "Q" => Some(balls.map(|(_, load)| load).collect()),
            _ => None,
        }
    }

    fn tolerance_parameter() -> Option<&'static str> {
        Some("rel_tol")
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
        let model = Model::new(params.clone()).map_err(|e| content(e.to_string()))?;
        let fmu = BallScrewFmu {
            sim: Simulation::restore(model, snap),
            outputs: None,
            derivative: None,
        };
        fmu.check_finite().map_err(|e| content(e.to_string()))?;
        Ok(fmu)
    }
}
