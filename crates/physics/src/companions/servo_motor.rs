//! A permanent-magnet servo motor in its torque-producing axis, with the drive's own sampled
//! current loop, for the feed drive (`BallScrewDrive`, which owns the rotor inertia `J_m`).
//!
//! # Equations
//! The torque-producing (q) axis of a field-oriented PM synchronous motor is an RL circuit with
//! back-EMF; the torque is proportional to its current:
//!
//! ```text
//!   L·di/dt = u − R·i − k_e·w_m          T_m = k_t·i
//! ```
//!
//! `u`, `i` are in the power-invariant frame (u·i is the electrical power of all three phases),
//! so with `k_e` = `k_t` (SI units) the electrical power splits exactly into copper loss, the
//! change of the magnetic energy and the mechanical power: u·i = R·i² + d/dt(½L·i²) + T_m·w_m.
//! The d axis is held at zero current by the drive and is not modelled.
//!
//! # The drive's current loop (sampled, sample time `Ts`)
//! At t_k = t0 + k·Ts the drive reads the current command `i_cmd` and the measured current i:
//!
//! ```text
//!   i_c = clamp(i_cmd, −i_max, i_max)                  current limit
//!   e   = i_c − i,   v = K_p·e + I + k_emf·k_e·w_m,   u_k = clamp(v, −u_max, u_max)
//!   I  += K_i·Ts·e   unless v is saturated and e pushes it further (anti-windup by clamping)
//! ```
//!
//! The drive adds the back-EMF it expects from the measured speed (EMF feed-forward, factor
//! `k_emf`): without it the integrator would have to take up the back-EMF, which with the PI
//! zero on the RL pole it does only at the slow rate R/L.
//!
//! The voltage u_k is applied from t_k (`delay` = 0) or, as a real drive computes during one
//! PWM period and applies the result at the next, from t_{k+1} (`delay` = 1), and held until
//! the next one (zero-order hold). Between samples the RL circuit is integrated exactly (the
//! exponential solution for a voltage held and a rotor speed `w_m` that is held or changes
//! linearly with its input derivative), so the result does not depend on how the run is cut
//! into communication steps.
//!
//! # Defaults: a 1.5 kW, 3000 rpm servo motor on a 400 V drive
//! Catalogue values of the class (the 1.5 kW, 3000 rpm frame of the usual industrial series,
//! 4.8 N·m rated, about 3× peak): rated torque 4.8 N·m at 6 A, so `k_t` = 0.8 N·m/A; peak
//! current `i_max` = 18 A (14.4 N·m); winding resistance 0.7 Ω and inductance 4 mH
//! (electrical time constant 5.7 ms, typical of 1–2 kW motors, 3–8 ms); maximum speed 6000 rpm.
//! A 400 V three-phase supply gives a DC link of 400·√2 ≈ 565 V; space-vector modulation
//! reaches a phase amplitude of U_dc/√3, which is U_dc/√2 ≈ 400 V in the power-invariant
//! frame: `u_max` = 400 V. The current loop samples at 16 kHz (`Ts` = 62.5 µs, the PWM rate of
//! drives of this size) with one sample of computation delay; its PI is tuned as drives
//! auto-tune it, the zero on the RL pole (K_i/K_p = R/L) and the crossover at
//! ω_c = K_p/L = 2π·1 kHz: K_p = L·ω_c = 25.1 V/A, K_i = R·ω_c = 4398 V/(A·s). The delay of
//! 1.5 samples (computation plus hold) costs 34° at 1 kHz, a phase margin of 56°.

use super::{check, check_samples, check_span, samples_before, samples_through, VarAccessError};
use crate::error::RunError;
use crate::model::decl::{check_ranges, find, Change, Code, Range};
use crate::model::ParamError;
use crate::solver::SolverError;
use std::f64::consts::TAU;

/// Largest |i_cmd| (A) and |w_m| (rad/s) a sample or the circuit takes.
pub const INPUT_LIMIT: f64 = 1e6;

/// When a computed voltage is applied.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Delay {
    /// Code 0: at the sample that computed it.
    None,
    /// Code 1: one sample later (the drive computes during one PWM period).
    OneSample,
}

impl Code for Delay {
    fn from_code(code: i32) -> Result<Self, ParamError> {
        match code {
            0 => Ok(Delay::None),
            1 => Ok(Delay::OneSample),
            _ => Err(ParamError::new(
                "delay",
                code as f64,
                "0 (applied at its sample) or 1 (one sample later)",
            )),
        }
    }

    fn code(self) -> i32 {
        match self {
            Delay::None => 0,
            Delay::OneSample => 1,
        }
    }
}

crate::declare_params! {
    /// Parameters of the servo motor and its current loop. Field names are the FMI variable
    /// names. Defaults: a 1.5 kW, 3000 rpm PM servo motor on a 400 V drive (see the module
    /// documentation for where each value comes from).
    pub struct ServoMotorParams;
    real k_t: f64 = 0.8, vr 0, "N.m/A", "", Fixed, Range::left_open(0.0, 1e3), "torque constant (torque per ampere of torque-producing current)";
    real k_e: f64 = 0.8, vr 1, "V.s/rad", "", Fixed, Range::closed(0.0, 1e3), "back-EMF constant (= k_t in SI units for a lossless energy conversion)";
    real R: f64 = 0.7, vr 2, "Ohm", "", Fixed, Range::closed(1e-4, 1e4), "winding resistance";
    real L: f64 = 4e-3, vr 3, "H", "mH", Fixed, Range::closed(1e-7, 10.0), "inductance of the torque-producing axis";
    real u_max: f64 = 400.0, vr 4, "V", "", Fixed, Range::left_open(0.0, 1e5), "voltage limit of the inverter (DC link 565 V of a 400 V supply, /sqrt(2) with space-vector modulation)";
    real i_max: f64 = 18.0, vr 5, "A", "", Fixed, Range::left_open(0.0, 1e5), "current limit of the drive (peak current of the motor)";
    real K_p: f64 = 25.13, vr 6, "V/A", "", Tunable, Range::closed(0.0, 1e6), "proportional gain of the current loop (L times its crossover)";
    real K_i: f64 = 4398.0, vr 7, "V/(A.s)", "", Tunable, Range::closed(0.0, 1e9), "integral gain of the current loop (R times its crossover)";
    real Ts: f64 = 6.25e-5, vr 8, "s", "us", Fixed, Range::closed(1e-7, 1.0), "sample time of the current loop (16 kHz)";
    code delay: Delay = Delay::OneSample, vr 9, "", "", Fixed, Range::closed(0.0, 1.0), "0 = voltage applied at its sample, 1 = one sample later (computation delay)";
    real k_emf: f64 = 1.0, vr 10, "", "", Fixed, Range::closed(0.0, 2.0), "back-EMF feed-forward factor of the current loop (1 = the drive adds k_e·w_m)";
    real w_max: f64 = 628.3185307179587, vr 11, "rad/s", "rpm", Fixed, Range::left_open(0.0, 1e5), "maximum rotor speed (warning limit; 6000 rpm)";
    real i_start: f64 = 0.0, vr 12, "A", "", Fixed, Range::closed(-1e5, 1e5), "initial current";
}

impl ServoMotorParams {
    /// Checks every parameter against its declared range; the first invalid one is returned.
    pub fn validate(&self) -> Result<(), ParamError> {
        check_ranges(Self::DECLS, self)
    }

    /// The calculated parameters.
    pub fn derived(&self) -> ServoMotorDerived {
        ServoMotorDerived {
            tau_e: self.L / self.R,
            f_c: self.K_p / (TAU * self.L),
            T_max: self.k_t * self.i_max,
        }
    }
}

/// Quantities computed from the parameters (FMI calculated parameters).
#[allow(non_snake_case)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ServoMotorDerived {
    /// Electrical time constant L/R (s).
    pub tau_e: f64,
    /// Crossover of the current loop's open loop, K_p/(2π·L) (Hz): its bandwidth when the PI
    /// zero cancels the RL pole.
    pub f_c: f64,
    /// Torque limit k_t·i_max (N·m).
    pub T_max: f64,
}

/// The motor's inputs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ServoMotorInput {
    /// Current command `i_cmd` (A), from the velocity loop.
    ICmd = 0,
    /// Rotor speed `w_m` (rad/s), from the drive train.
    WM = 1,
}

/// Everything that evolves during a run: enough to restore a run exactly.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ServoMotorSnapshot {
    /// Current time (s).
    pub time: f64,
    /// Origin of the sample grid (s).
    pub t0: f64,
    /// Index of the next sample to execute.
    pub next_sample: u64,
    /// Current i (A).
    pub i: f64,
    /// Integral term of the current loop (V).
    pub integral: f64,
    /// Voltage applied now (V).
    pub u: f64,
    /// Voltage computed at the last sample, applied at the next (`delay` = 1) (V).
    pub u_pending: f64,
    /// Inputs i_cmd, w_m as last set.
    pub inputs: [f64; 2],
    /// Their time derivatives.
    pub input_rates: [f64; 2],
    /// When each input was last set (s).
    pub input_times: [f64; 2],
}

/// A servo motor with its current loop, being advanced in time.
#[derive(Clone, Debug, PartialEq)]
pub struct ServoMotor {
    params: ServoMotorParams,
    derived: ServoMotorDerived,
    snap: ServoMotorSnapshot,
}

impl ServoMotor {
    /// A motor at `t0` with current `i_start`, zero voltage and inputs; parameters validated.
    pub fn new(params: ServoMotorParams, t0: f64) -> Result<Self, ParamError> {
        params.validate()?;
        check("start time", t0, true, "finite")?;
        let derived = params.derived();
        let i = params.i_start;
        Ok(ServoMotor {
            params,
            derived,
            snap: ServoMotorSnapshot {
                time: t0,
                t0,
                next_sample: 0,
                i,
                integral: 0.0,
                u: 0.0,
                u_pending: 0.0,
                inputs: [0.0; 2],
                input_rates: [0.0; 2],
                input_times: [t0; 2],
            },
        })
    }

    /// The parameters.
    pub fn params(&self) -> &ServoMotorParams {
        &self.params
    }

    /// The calculated parameters.
    pub fn derived(&self) -> &ServoMotorDerived {
        &self.derived
    }

    /// Current time (s).
    pub fn time(&self) -> f64 {
        self.snap.time
    }

    /// Time of sample k (s).
    pub fn sample_time(&self, k: u64) -> f64 {
        self.snap.t0 + k as f64 * self.params.Ts
    }

    /// Sets an input at the current time; its derivative is reset to 0.
    pub fn set_input(&mut self, input: ServoMotorInput, value: f64) {
        let j = input as usize;
        self.snap.inputs[j] = value;
        self.snap.input_rates[j] = 0.0;
        self.snap.input_times[j] = self.snap.time;
    }

    /// Sets an input's time derivative from the current time on.
    pub fn set_input_rate(&mut self, input: ServoMotorInput, rate: f64) {
        let j = input as usize;
        self.snap.inputs[j] = self.input_at(j, self.snap.time);
        self.snap.input_rates[j] = rate;
        self.snap.input_times[j] = self.snap.time;
    }

    /// An input extrapolated to the current time.
    pub fn input_now(&self, input: ServoMotorInput) -> f64 {
        self.input_at(input as usize, self.snap.time)
    }

    fn input_at(&self, j: usize, t: f64) -> f64 {
        self.snap.inputs[j] + self.snap.input_rates[j] * (t - self.snap.input_times[j])
    }

    /// Sets a tunable parameter (`K_p`, `K_i`) by name between steps; on error nothing changes.
    pub fn set_tunable(&mut self, name: &str, value: f64) -> Result<(), VarAccessError> {
        let d = find(ServoMotorParams::DECLS, name)
            .ok_or_else(|| VarAccessError::Unknown(name.to_string()))?;
        if d.change != Change::Tunable {
            return Err(VarAccessError::NotSettable(d.name));
        }
        let mut p = self.params.clone();
        d.set_f64(&mut p, value)?;
        self.retune(&p)?;
        Ok(())
    }

    /// Takes the tunable parameters (the current-loop gains) of `p` during the run.
    pub fn retune(&mut self, p: &ServoMotorParams) -> Result<(), ParamError> {
        let mut q = self.params.clone();
        q.K_p = p.K_p;
        q.K_i = p.K_i;
        q.validate()?;
        self.derived = q.derived();
        self.params = q;
        Ok(())
    }

    /// Number of samples a step to `t_end` executes.
    pub fn samples_until(&self, t_end: f64) -> u64 {
        samples_before(self.snap.t0, self.params.Ts, t_end).saturating_sub(self.snap.next_sample)
    }

    /// Executes every sample before `t_end` (an instant within a relative 1e-9 of `t_end`
    /// waits for the next step), integrating the circuit exactly in between, and moves to
    /// `t_end`. Refuses a step of more than `max_samples` samples before any work, and a step
    /// whose inputs are out of range or whose state would become non-finite; then nothing
    /// changes.
    pub fn advance_within(&mut self, t_end: f64, max_samples: u64) -> Result<(), RunError> {
        let t0 = self.snap.time;
        check_span(t0, t_end)?;
        let n = self.samples_until(t_end);
        check_samples(
            n,
            max_samples,
            (t_end - t0) / self.params.Ts,
            "current-loop samples",
        )?;
        let before = self.snap;
        let result = self.run(n, t_end);
        if result.is_err() {
            self.snap = before;
        }
        result
    }

    /// As [`advance_within`](Self::advance_within) without a budget.
    pub fn advance(&mut self, t_end: f64) -> Result<(), RunError> {
        self.advance_within(t_end, u64::MAX)
    }

    fn run(&mut self, n: u64, t_end: f64) -> Result<(), RunError> {
        let k_end = self.snap.next_sample + n;
        while self.snap.next_sample < k_end {
            let k = self.snap.next_sample;
            let t_k = self.sample_time(k).max(self.snap.time);
            self.propagate(t_k)?;
            self.sample(k)?;
            self.snap.next_sample = k + 1;
        }
        self.propagate(t_end.max(self.snap.time))
    }

    /// Integrates the circuit from the current time to `t` with the voltage held: the exact
    /// solution for a rotor speed that is linear in time.
    fn propagate(&mut self, t: f64) -> Result<(), RunError> {
        let s = self.snap.time;
        let h = t - s;
        if h > 0.0 {
            let p = &self.params;
            let w0 = self.input_at(1, s);
            let rate = self.snap.input_rates[1];
            self.check_inputs(s)?;
            self.check_inputs(t)?;
            let tau = p.L / p.R;
            // di/dσ = −i/τ + (c0 + c1·σ)/L: particular solution α + β·σ.
            let c0 = self.snap.u - p.k_e * w0;
            let c1 = -p.k_e * rate;
            let beta = c1 / p.R;
            let alpha = c0 / p.R - tau * beta;
            let decay = (-h / tau).exp();
            let i = alpha + beta * h + (self.snap.i - alpha) * decay;
            if !i.is_finite() {
                return Err(RunError::NonFiniteValue {
                    name: "i",
                    value: i,
                    t,
                });
            }
            self.snap.i = i;
        }
        self.snap.time = t;
        Ok(())
    }

    fn check_inputs(&self, t: f64) -> Result<(), RunError> {
        for (name, j) in [("i_cmd", 0), ("w_m", 1)] {
            let value = self.input_at(j, t);
            if value.is_nan() || value.abs() > INPUT_LIMIT {
                return Err(RunError::InputRange {
                    name,
                    value,
                    allowed: "|i_cmd| <= 1e6 A, |w_m| <= 1e6 rad/s; the step is refused and \
                        the motor keeps its last state",
                });
            }
        }
        Ok(())
    }

    /// One sample of the current loop at t_k.
    fn sample(&mut self, k: u64) -> Result<(), RunError> {
        let t_k = self.sample_time(k);
        self.check_inputs(t_k)?;
        let p = &self.params;
        let i_c = self.input_at(0, t_k).clamp(-p.i_max, p.i_max);
        let emf = p.k_emf * p.k_e * self.input_at(1, t_k);
        let s = &mut self.snap;
        let e = i_c - s.i;
        let v = p.K_p * e + s.integral + emf;
        let u = v.clamp(-p.u_max, p.u_max);
        let pushing_out = (v > p.u_max && e > 0.0) || (v < -p.u_max && e < 0.0);
        if !pushing_out {
            s.integral += p.K_i * p.Ts * e;
        }
        match p.delay {
            Delay::None => s.u = u,
            Delay::OneSample => {
                s.u = s.u_pending;
                s.u_pending = u;
            }
        }
        if !s.integral.is_finite() {
            return Err(RunError::NonFiniteValue {
                name: "integral term of the current loop",
                value: s.integral,
                t: t_k,
            });
        }
        Ok(())
    }

    /// Model Exchange: moves the clock to `t` without executing samples.
    pub fn set_clock(&mut self, t: f64) {
        self.snap.time = t;
    }

    /// Model Exchange: the current from the host's integrator.
    pub fn set_current(&mut self, i: f64) {
        self.snap.i = i;
    }

    /// Model Exchange time event: executes every sample at or before the current time not yet
    /// executed (at most `max_samples`, else refused with nothing changed); returns how many.
    pub fn run_due_samples(&mut self, max_samples: u64) -> Result<u64, RunError> {
        let due = samples_through(self.snap.t0, self.params.Ts, self.snap.time)
            .saturating_sub(self.snap.next_sample);
        if due > max_samples {
            return Err(RunError::Solver(SolverError::Budget {
                unit: "current-loop samples",
                needed: due as f64,
                budget: max_samples,
            }));
        }
        let before = self.snap;
        for _ in 0..due {
            let k = self.snap.next_sample;
            if let Err(e) = self.sample(k) {
                self.snap = before;
                return Err(e);
            }
            self.snap.next_sample = k + 1;
        }
        Ok(due)
    }

    /// The instant of the next sample not yet executed.
    pub fn next_sample_time(&self) -> f64 {
        self.sample_time(self.snap.next_sample)
    }

    /// di/dt now (A/s), the rotor speed extrapolated with its rate.
    pub fn current_rate(&self) -> f64 {
        let p = &self.params;
        (self.snap.u - p.R * self.snap.i - p.k_e * self.input_now(ServoMotorInput::WM)) / p.L
    }

    /// Current i (A).
    pub fn current(&self) -> f64 {
        self.snap.i
    }

    /// Motor torque k_t·i (N·m).
    pub fn torque(&self) -> f64 {
        self.params.k_t * self.snap.i
    }

    /// Voltage applied now (V).
    pub fn voltage(&self) -> f64 {
        self.snap.u
    }

    /// The evolving part of the run.
    pub fn snapshot(&self) -> ServoMotorSnapshot {
        self.snap
    }

    /// Replaces the evolving part of the run by one taken earlier (same parameters).
    pub fn restore(&mut self, snap: ServoMotorSnapshot) {
        self.snap = snap;
    }

    /// An output or calculated parameter.
    pub fn output_value(&self, o: ServoMotorOut) -> f64 {
        let d = &self.derived;
        match o {
            ServoMotorOut::TauE => d.tau_e,
            ServoMotorOut::FC => d.f_c,
            ServoMotorOut::TMax => d.T_max,
            ServoMotorOut::TM => self.torque(),
            ServoMotorOut::I => self.current(),
            ServoMotorOut::U => self.voltage(),
            ServoMotorOut::PEl => self.voltage() * self.current(),
            ServoMotorOut::DerI => self.current_rate(),
        }
    }

    /// Time derivative of a continuous output now; `None` for the others.
    pub fn output_derivative(&self, o: ServoMotorOut) -> Option<f64> {
        Some(match o {
            ServoMotorOut::TM => self.params.k_t * self.current_rate(),
            ServoMotorOut::I => self.current_rate(),
            ServoMotorOut::PEl => self.voltage() * self.current_rate(),
            _ => return None,
        })
    }
}

/// An output or calculated parameter of the servo motor.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ServoMotorOut {
    /// Electrical time constant (s).
    TauE,
    /// Current-loop crossover (Hz).
    FC,
    /// Torque limit (N·m).
    TMax,
    /// Motor torque (N·m).
    TM,
    /// Current (A).
    I,
    /// Applied voltage (V).
    U,
    /// Electrical power u·i (W).
    PEl,
    /// di/dt (A/s), the derivative of the Model Exchange state.
    DerI,
}
