//! A running simulation: the model, its state and time, the inputs, the excitation phase and the
//! integrator. The FMU and the analysis tools both advance the model through this one type, so
//! their trajectories are the same computation.
//!
//! [`Run`] is generic over the model through [`Dynamics`]: [`Simulation`] runs the ball screw
//! ([`Model`], 10 states, 5 inputs), [`DriveSimulation`] the feed drive ([`DriveModel`], 16
//! states, 7 inputs), with the same inputs, excitation phase, solvers and work budget.

use crate::model::drive::{DriveLoads, DriveModel, N_DRIVE_INPUTS, N_DRIVE_STATE};
use crate::model::{Applied, Coords, Model, SolverKind, State, N_STATE};
use crate::solver::{Dopri5, Dopri5Options, OdeSystem, Rk4, SolverError, Stats};

/// How a model is integrated: its solver and tolerances, the rate of its excitation phase and
/// the work of one right-hand side.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Integration<const N: usize> {
    /// RK4 or adaptive.
    pub solver: SolverKind,
    /// RK4 step (s).
    pub step_size: f64,
    /// Largest adaptive step (s).
    pub max_step: f64,
    /// Relative tolerance of the adaptive solver.
    pub rel_tol: f64,
    /// Absolute tolerance of each component.
    pub abs_tol: [f64; N],
    /// Rate of the excitation phase (rad/s).
    pub exc_omega: f64,
    /// Ball-contact evaluations per right-hand side (for the work budget).
    pub balls: u64,
}

/// What a run needs of a model with N states and NI inputs.
pub trait Dynamics<const N: usize, const NI: usize> {
    /// The state a run starts from.
    fn initial_state(&self) -> [f64; N];
    /// dy/dt at inputs `inputs` and excitation phase `phase`; allocates nothing.
    fn rhs_at(&self, y: &[f64; N], inputs: &[f64; NI], phase: f64, dy: &mut [f64; N]);
    /// Solver settings.
    fn integration(&self) -> Integration<N>;
}

impl Dynamics<N_STATE, 5> for Model {
    fn initial_state(&self) -> State {
        Model::initial_state(self)
    }

    #[inline]
    fn rhs_at(&self, y: &State, inputs: &Coords, phase: f64, dy: &mut State) {
        let applied = Applied {
            inputs: *inputs,
            phase,
        };
        self.rhs(y, &applied, dy);
    }

    fn integration(&self) -> Integration<N_STATE> {
        let p = self.params();
        Integration {
            solver: p.solver,
            step_size: p.step_size,
            max_step: p.max_step,
            rel_tol: p.rel_tol,
            abs_tol: absolute_tolerances(self),
            exc_omega: p.exc_omega,
            balls: 2 * p.N_balls.max(1) as u64,
        }
    }
}

impl Dynamics<N_DRIVE_STATE, N_DRIVE_INPUTS> for DriveModel {
    fn initial_state(&self) -> [f64; N_DRIVE_STATE] {
        DriveModel::initial_state(self)
    }

    #[inline]
    fn rhs_at(
        &self,
        y: &[f64; N_DRIVE_STATE],
        inputs: &[f64; N_DRIVE_INPUTS],
        phase: f64,
        dy: &mut [f64; N_DRIVE_STATE],
    ) {
        self.rhs(y, inputs, phase, dy);
    }

    fn integration(&self) -> Integration<N_DRIVE_STATE> {
        let p = self.params();
        Integration {
            solver: p.solver,
            step_size: p.step_size,
            max_step: p.max_step,
            rel_tol: p.rel_tol,
            abs_tol: drive_absolute_tolerances(self),
            exc_omega: p.exc_omega,
            balls: 2 * p.N_balls.max(1) as u64,
        }
    }
}

/// The model with its applied loads frozen over one span: inputs extrapolated to first order
/// and the excitation phase advancing at `exc_omega` from its value at `t_ref`.
struct Driven<'a, M, const NI: usize> {
    model: &'a M,
    exc_omega: f64,
    t_ref: f64,
    phase_ref: f64,
    inputs: [f64; NI],
    input_rates: [f64; NI],
    input_times: [f64; NI],
}

impl<M: Dynamics<N, NI>, const N: usize, const NI: usize> OdeSystem<N> for Driven<'_, M, NI> {
    #[inline]
    fn rhs(&self, t: f64, y: &[f64; N], dy: &mut [f64; N]) {
        let inputs = std::array::from_fn(|i| {
            self.inputs[i] + self.input_rates[i] * (t - self.input_times[i])
        });
        let phase = self.phase_ref + self.exc_omega * (t - self.t_ref);
        self.model.rhs_at(y, &inputs, phase, dy);
    }
}

/// Outputs at one instant besides the state.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Outputs {
    /// F_Nx, F_Ny, F_Nz (N), M_Nx, M_Ny (N·m).
    pub load: Coords,
    /// Balls in contact.
    pub n_contact: i32,
    /// Largest ball load (N).
    pub q_max: f64,
    /// Largest contact pressure (Pa).
    pub p_max: f64,
}

/// Everything that evolves during a run, apart from the model: enough to restore a run exactly.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RunSnapshot<const N: usize, const NI: usize> {
    /// Current time (s).
    pub time: f64,
    /// Current state, SI.
    pub state: [f64; N],
    /// Excitation phase ϑ at `time` (rad, in [0, 2π)).
    pub phase: f64,
    /// Inputs as last set.
    pub inputs: [f64; NI],
    /// Their time derivatives: input i is `inputs[i] + input_rates[i]·(t − input_times[i])`.
    pub input_rates: [f64; NI],
    /// When each input was last set (s).
    pub input_times: [f64; NI],
    /// The adaptive solver's proposed next step (s).
    pub next_step: f64,
    /// The adaptive solver's last error norm.
    pub last_error: f64,
}

/// The ball screw's snapshot: 10 states, inputs F_x … M_y.
pub type Snapshot = RunSnapshot<N_STATE, 5>;

/// A model being integrated in time.
#[derive(Clone, Debug, PartialEq)]
pub struct Run<M, const N: usize, const NI: usize> {
    model: M,
    snap: RunSnapshot<N, NI>,
    stats: Stats,
}

/// The ball screw being integrated in time.
pub type Simulation = Run<Model, N_STATE, 5>;

/// The feed drive being integrated in time (inputs F_x … M_y, T_m, F_t).
pub type DriveSimulation = Run<DriveModel, N_DRIVE_STATE, N_DRIVE_INPUTS>;

/// The feed drive's snapshot.
pub type DriveSnapshot = RunSnapshot<N_DRIVE_STATE, N_DRIVE_INPUTS>;

/// Per-component absolute tolerances: rotations and their rates scaled by d_m/2, so one
/// tolerance in metres fits all components.
pub fn absolute_tolerances(model: &Model) -> [f64; N_STATE] {
    let p = model.params();
    let rot = p.abs_tol / (0.5 * p.d_m);
    [
        p.abs_tol, p.abs_tol, p.abs_tol, rot, rot, p.abs_tol, p.abs_tol, p.abs_tol, rot, rot,
    ]
}

/// The feed drive's absolute tolerances: the shaft's as the ball screw's, the screw and motor
/// rotations and their rates scaled by p = lead/(2π) (a rotation that moves the nut by
/// `abs_tol`), the table's position and speed by `abs_tol` itself.
pub fn drive_absolute_tolerances(model: &DriveModel) -> [f64; N_DRIVE_STATE] {
    let p = model.params();
    let a = p.abs_tol;
    let rot = a / (0.5 * p.d_m);
    let turn = a / model.derived().p;
    let q = [a, a, a, rot, rot, turn, turn, a];
    std::array::from_fn(|i| q[i % 8])
}

impl<M: Dynamics<N, NI>, const N: usize, const NI: usize> Run<M, N, NI> {
    /// Starts at `t0` from the model's initial state, zero inputs and excitation phase 0.
    pub fn new(model: M, t0: f64) -> Self {
        let snap = RunSnapshot {
            time: t0,
            state: model.initial_state(),
            phase: 0.0,
            inputs: [0.0; NI],
            input_rates: [0.0; NI],
            input_times: [t0; NI],
            next_step: 0.0,
            last_error: 1e-4,
        };
        Run {
            model,
            snap,
            stats: Stats::default(),
        }
    }

    /// Rebuilds a run from a model and a snapshot taken of a run of the same model.
    pub fn restore(model: M, snap: RunSnapshot<N, NI>) -> Self {
        Run {
            model,
            snap,
            stats: Stats::default(),
        }
    }

    /// The model.
    pub fn model(&self) -> &M {
        &self.model
    }

    /// The model, for tunable changes (excitation, damping ratios).
    pub fn model_mut(&mut self) -> &mut M {
        &mut self.model
    }

    /// Current time (s).
    pub fn time(&self) -> f64 {
        self.snap.time
    }

    /// Current state.
    pub fn state(&self) -> &[f64; N] {
        &self.snap.state
    }

    /// Replaces the state (e.g. continuation from a neighbouring sweep point).
    pub fn set_state(&mut self, state: [f64; N]) {
        self.snap.state = state;
    }

    /// Sets the time without changing the state (the excitation phase is kept).
    pub fn set_time(&mut self, time: f64) {
        self.snap.time = time;
    }

    /// Excitation phase ϑ (rad).
    pub fn phase(&self) -> f64 {
        self.snap.phase
    }

    /// Sets the excitation phase ϑ (rad): Model Exchange integrates it as a state.
    pub fn set_phase(&mut self, phase: f64) {
        self.snap.phase = phase;
    }

    /// The evolving part of the run.
    pub fn snapshot(&self) -> RunSnapshot<N, NI> {
        self.snap
    }

    /// Integrator work so far.
    pub fn stats(&self) -> Stats {
        self.stats
    }

    /// Sets input i at the current time; its derivative is reset to 0.
    pub fn set_input(&mut self, i: usize, value: f64) {
        self.snap.inputs[i] = value;
        self.snap.input_rates[i] = 0.0;
        self.snap.input_times[i] = self.snap.time;
    }

    /// Sets the first time derivative of input i, from the current time on.
    pub fn set_input_rate(&mut self, i: usize, rate: f64) {
        self.snap.inputs[i] = self.input_now(i);
        self.snap.input_rates[i] = rate;
        self.snap.input_times[i] = self.snap.time;
    }

    /// Input i extrapolated to the current time.
    pub fn input_now(&self, i: usize) -> f64 {
        self.snap.inputs[i] + self.snap.input_rates[i] * (self.snap.time - self.snap.input_times[i])
    }

    /// Inputs as last set.
    pub fn inputs(&self) -> &[f64; NI] {
        &self.snap.inputs
    }

    /// Input time derivatives.
    pub fn input_rates(&self) -> &[f64; NI] {
        &self.snap.input_rates
    }

    /// Integrates to exactly `t_end` with the model's solver. On error nothing changes.
    ///
    /// ```
    /// use ballscrew_physics::model::{Model, Params};
    /// use ballscrew_physics::simulation::Simulation;
    ///
    /// let model = Model::new(Params { exc_F0: 3000.0, exc_omega: 1000.0, ..Params::default() })?;
    /// let mut sim = Simulation::new(model, 0.0);
    /// sim.set_input(2, 100.0); // F_z = 100 N on the shaft, besides the excitation
    /// for k in 1..=20 {
    ///     sim.advance(k as f64 * 1e-3)?;
    /// }
    /// assert_eq!(sim.time(), 0.02);
    /// assert!(sim.state().iter().all(|v| v.is_finite()) && sim.outputs().n_contact > 0);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn advance(&mut self, t_end: f64) -> Result<(), SolverError> {
        self.advance_within(t_end, u64::MAX)
    }

    /// As [`advance`](Self::advance), but refuses (with [`SolverError::Budget`] or
    /// [`SolverError::TooManySteps`], nothing changed) a span that would take more than
    /// `max_ball_evaluations` ball-contact evaluations (right-hand-side evaluations × 2·N_balls):
    /// the RK4 span and the adaptive span / max_step are refused before any work, the adaptive
    /// solver's steps are capped accordingly.
    pub fn advance_within(
        &mut self,
        t_end: f64,
        max_ball_evaluations: u64,
    ) -> Result<(), SolverError> {
        let t0 = self.snap.time;
        let setup = self.model.integration();
        let balls = setup.balls;
        let system = Driven {
            model: &self.model,
            exc_omega: setup.exc_omega,
            t_ref: t0,
            phase_ref: self.snap.phase,
            inputs: self.snap.inputs,
            input_rates: self.snap.input_rates,
            input_times: self.snap.input_times,
        };
        let mut y = self.snap.state;
        let stats = match setup.solver {
            SolverKind::Rk4 => {
                let rk4 = Rk4 {
                    max_step: setup.step_size,
                };
                if max_ball_evaluations < u64::MAX {
                    rk4.check_budget(t0, t_end, max_ball_evaluations / (4 * balls))?;
                }
                rk4.integrate(&system, t0, t_end, &mut y)?
            }
            SolverKind::Adaptive => {
                let default = Dopri5Options::<N>::default();
                let options = Dopri5Options {
                    rel_tol: setup.rel_tol,
                    abs_tol: setup.abs_tol,
                    max_step: setup.max_step,
                    max_steps: default
                        .max_steps
                        .min(max_ball_evaluations / (6 * balls))
                        .max(1),
                };
                let mut solver = Dopri5 {
                    options,
                    next_step: self.snap.next_step,
                    last_error: self.snap.last_error,
                };
                let stats = solver.integrate(&system, t0, t_end, &mut y)?;
                self.snap.next_step = solver.next_step;
                self.snap.last_error = solver.last_error;
                stats
            }
        };
        let span = t_end - t0;
        self.snap.phase =
            (self.snap.phase + setup.exc_omega * span).rem_euclid(std::f64::consts::TAU);
        self.snap.state = y;
        self.snap.time = t_end;
        self.stats += stats;
        Ok(())
    }

    /// Puts the run back to a snapshot taken of it earlier (same model), e.g. to undo a step.
    pub fn reset_to(&mut self, snap: RunSnapshot<N, NI>) {
        self.snap = snap;
    }

    /// dy/dt at the current time, with the current inputs and phase.
    pub fn derivative(&self) -> [f64; N] {
        let mut dy = [0.0; N];
        let inputs = std::array::from_fn(|i| self.input_now(i));
        self.model
            .rhs_at(&self.snap.state, &inputs, self.snap.phase, &mut dy);
        dy
    }
}

impl Simulation {
    /// Contact loads, contact count, largest ball load and pressure at the current state.
    pub fn outputs(&self) -> Outputs {
        let y = &self.snap.state;
        let c = self.model.contact_state(&[y[0], y[1], y[2], y[3], y[4]]);
        let p_max = if c.q_max > 0.0 {
            self.model.max_pressure(c.q_max)
        } else {
            0.0
        };
        Outputs {
            load: c.load,
            n_contact: c.n_contact,
            q_max: c.q_max,
            p_max,
        }
    }
}

/// The feed drive's outputs at one instant besides the state.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct DriveOutputs {
    /// The contact: F_Nx … M_Ny, n_contact, Q_max, p_max (as the ball screw's).
    pub contact: Outputs,
    /// The axial contact force F_a and the coupling torque T_c.
    pub loads: DriveLoads,
}

impl DriveSimulation {
    /// Contact loads and statistics, the axial contact force and the coupling torque now.
    pub fn outputs(&self) -> DriveOutputs {
        let y = &self.snap.state;
        let c = self.model.contact_state(y);
        let p_max = if c.q_max > 0.0 {
            self.model.screw().max_pressure(c.q_max)
        } else {
            0.0
        };
        DriveOutputs {
            contact: Outputs {
                load: c.load,
                n_contact: c.n_contact,
                q_max: c.q_max,
                p_max,
            },
            loads: self.model.loads_with(y, c.load[2]),
        }
    }
}
