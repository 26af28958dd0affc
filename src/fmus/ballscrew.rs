//! The ball screw's FMI face: its variable table (the names of MODEL.md; parameter rows come
//! from the declarations in [`crate::model::params`]), its units and documentation, and the
//! [`FmuModel`] implementation around a [`Simulation`].

use crate::fmi::model::{FmuModel, ModelInfo};
use crate::fmi::state::{Reader, StateError, Writer};
use crate::fmi::variables::{self as v, base, si, variable, Access, Kind, Unit, Value, Variable};
use crate::model::{Derived, Model, ParamError, Params, N_STATE};
use crate::simulation::{Outputs, Simulation, Snapshot};
use crate::solver::SolverError;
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
const OTHERS: [Var; 36] = [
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
