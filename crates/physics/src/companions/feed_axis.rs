//! The whole feed axis in one loop, as the library runs it: the axis controller (profile,
//! position and velocity loop), the servo motor with its current loop, and the feed drive
//! (`BallScrewDrive` physics), coupled as the SSP system `systems/feed_drive.ssd` couples their
//! FMUs.
//!
//! Coupling: fixed communication step h, Jacobi with zero-order hold (libcosim's fixed-step
//! algorithm and the fmpy master of `tools/system_master.py`): at each t_n = t0 + n·h every
//! part steps from t_n with the inputs set at t_n, then every output is passed on:
//!
//! ```text
//!   controller.i_cmd → motor.i_cmd        motor.T_m → drive.T_m
//!   drive.z_t, phi_m, w_m → controller    drive.w_m → motor.w_m
//! ```
//!
//! The drive is integrated with fixed-step RK4 inside each communication step, its inputs held.

use super::axis::{AxisInput, AxisParams, FeedAxisController};
use super::servo_motor::{ServoMotor, ServoMotorInput, ServoMotorParams};
use crate::error::RunError;
use crate::model::drive::{idx, DriveInputs, DriveModel, DriveParams, DriveState, N_DRIVE_COORDS};
use crate::model::ModelError;
use crate::solver::{OdeSystem, Rk4, SolverError};

/// How the loop is run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FeedAxisOptions {
    /// Communication step (s), default 62.5 µs (the current loop's sample time).
    pub h: f64,
    /// Largest RK4 step of the drive (s), default 5 µs.
    pub rk4_step: f64,
}

impl Default for FeedAxisOptions {
    fn default() -> Self {
        FeedAxisOptions {
            h: 6.25e-5,
            rk4_step: 5e-6,
        }
    }
}

/// One instant of the loop.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FeedAxisSample {
    /// Time (s).
    pub t: f64,
    /// Table position z_t (m).
    pub z_t: f64,
    /// Table velocity (m/s).
    pub v_t: f64,
    /// Motor angle (rad).
    pub phi_m: f64,
    /// Motor speed (rad/s).
    pub w_m: f64,
    /// Reference position of the last controller sample (m).
    pub z_ref: f64,
    /// Following error of the last controller sample (m).
    pub e_pos: f64,
    /// Current command (A).
    pub i_cmd: f64,
    /// Motor current (A).
    pub i: f64,
    /// Motor torque (N·m).
    pub t_m: f64,
    /// Balls in contact.
    pub n_contact: i32,
    /// Axial contact force on the table (N).
    pub f_a: f64,
}

/// Why the loop stopped.
#[derive(Debug, thiserror::Error)]
pub enum FeedAxisError {
    /// A part's parameters or its statics.
    #[error(transparent)]
    Model(#[from] ModelError),
    /// A parameter of the motor or the controller.
    #[error(transparent)]
    Param(#[from] crate::model::ParamError),
    /// The drive's integration.
    #[error(transparent)]
    Solver(#[from] SolverError),
    /// A step of the controller or the motor.
    #[error(transparent)]
    Step(#[from] RunError),
}

struct Held<'a> {
    drive: &'a DriveModel,
    inputs: DriveInputs,
}

impl OdeSystem<16> for Held<'_> {
    #[inline]
    fn rhs(&self, _t: f64, y: &DriveState, dy: &mut DriveState) {
        self.drive.rhs(y, &self.inputs, 0.0, dy);
    }
}

/// The feed axis: controller, motor and drive in one co-simulation loop.
#[derive(Clone, Debug)]
pub struct FeedAxis {
    drive: DriveModel,
    y: DriveState,
    motor: ServoMotor,
    controller: FeedAxisController,
    options: FeedAxisOptions,
    t0: f64,
    n: u64,
    f_t: f64,
}

impl FeedAxis {
    /// The loop at t = 0 with the drive in its start state (the held equilibrium by default)
    /// and the table force `f_t` (N) acting from the start.
    pub fn new(
        drive: DriveParams,
        motor: ServoMotorParams,
        axis: AxisParams,
        options: FeedAxisOptions,
    ) -> Result<Self, FeedAxisError> {
        let drive = DriveModel::new(drive)?;
        let y = drive.initial_state();
        let mut axis = FeedAxis {
            drive,
            y,
            motor: ServoMotor::new(motor, 0.0)?,
            controller: FeedAxisController::new(axis, 0.0)?,
            options,
            t0: 0.0,
            n: 0,
            f_t: 0.0,
        };
        axis.transfer();
        Ok(axis)
    }

    /// Starts from the drive's static equilibrium under the table force `f_t` (N), held by
    /// the motor (its current starts at the holding current −p·F_t/k_t).
    pub fn start_loaded(&mut self, f_t: f64) -> Result<(), FeedAxisError> {
        self.y = self.drive.equilibrium_under(f_t, &[0.0; 5])?;
        self.f_t = f_t;
        let hold = -self.drive.derived().p * f_t / self.motor.params().k_t;
        let mut p = self.motor.params().clone();
        p.i_start = hold;
        self.motor = ServoMotor::new(p, self.t0)?;
        self.transfer();
        Ok(())
    }

    /// Sets the constant table force (N) from now on.
    pub fn set_table_force(&mut self, f_t: f64) {
        self.f_t = f_t;
    }

    /// The drive model.
    pub fn drive(&self) -> &DriveModel {
        &self.drive
    }

    /// The drive's state.
    pub fn state(&self) -> &DriveState {
        &self.y
    }

    /// The motor.
    pub fn motor(&self) -> &ServoMotor {
        &self.motor
    }

    /// The controller.
    pub fn controller(&self) -> &FeedAxisController {
        &self.controller
    }

    /// Current time (s).
    pub fn time(&self) -> f64 {
        self.t0 + self.n as f64 * self.options.h
    }

    fn transfer(&mut self) {
        let y = &self.y;
        let c = &mut self.controller;
        c.set_input(AxisInput::ZT, y[idx::Z_T]);
        c.set_input(AxisInput::PhiM, y[idx::PHI_M]);
        c.set_input(AxisInput::WM, y[N_DRIVE_COORDS + idx::PHI_M]);
        self.motor
            .set_input(ServoMotorInput::ICmd, self.controller.i_cmd());
        self.motor
            .set_input(ServoMotorInput::WM, y[N_DRIVE_COORDS + idx::PHI_M]);
    }

    /// One communication step: every part from t_n to t_n + h with the inputs of t_n, then
    /// the outputs passed on.
    pub fn step(&mut self) -> Result<(), FeedAxisError> {
        let t = self.time();
        let t_next = self.t0 + (self.n + 1) as f64 * self.options.h;
        let inputs = [0.0, 0.0, 0.0, 0.0, 0.0, self.motor.torque(), self.f_t];
        let mut y = self.y;
        Rk4 {
            max_step: self.options.rk4_step,
        }
        .integrate(
            &Held {
                drive: &self.drive,
                inputs,
            },
            t,
            t_next,
            &mut y,
        )?;
        self.controller.advance(t_next)?;
        self.motor.advance(t_next)?;
        self.y = y;
        self.n += 1;
        self.transfer();
        Ok(())
    }

    /// The loop now.
    pub fn sample(&self) -> FeedAxisSample {
        let y = &self.y;
        let c = self.controller.snapshot();
        let contact = self.drive.contact_state(y);
        FeedAxisSample {
            t: self.time(),
            z_t: y[idx::Z_T],
            v_t: y[N_DRIVE_COORDS + idx::Z_T],
            phi_m: y[idx::PHI_M],
            w_m: y[N_DRIVE_COORDS + idx::PHI_M],
            z_ref: c.reference[0],
            e_pos: c.feedback[1],
            i_cmd: self.controller.i_cmd(),
            i: self.motor.current(),
            t_m: self.motor.torque(),
            n_contact: contact.n_contact,
            f_a: self.drive.loads(y).f_a,
        }
    }

    /// Runs until `t_end`, recording every `every`-th communication point (and the last).
    pub fn run(&mut self, t_end: f64, every: u64) -> Result<Vec<FeedAxisSample>, FeedAxisError> {
        let every = every.max(1);
        let mut out = vec![self.sample()];
        let steps = ((t_end - self.time()) / self.options.h).round().max(0.0) as u64;
        for k in 1..=steps {
            self.step()?;
            if k % every == 0 || k == steps {
                out.push(self.sample());
            }
        }
        Ok(out)
    }
}
