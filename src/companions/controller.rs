//! A discrete controller with a fixed sample time: a PID on a setpoint (mode 1), or a
//! sine-amplitude controller for force-controlled sine tests (mode 2).
//!
//! # Sampling
//! Samples are at t_k = t0 + k·Ts with k a whole number counted from the start time, so time
//! never drifts however the run is cut into communication steps. [`Controller::advance`] to
//! `t_end` executes every sample with t_k < t_end (an instant within a relative 1e-9 of `t_end`
//! counts as equal to it and waits for the next step) and holds the output in between, so a
//! step may contain several samples or none, and the result does not depend on how the run is
//! cut. A sample reads the inputs as set at or before t_k (extrapolated with their rates if
//! given). Hence the output has no direct feedthrough: after a step ending at t it is the
//! command of the last sample before t, the value held on [t_k, t) — a zero-order-hold DAC.
//!
//! # PID law (both modes), at each update with error e and update interval dt
//! ```text
//!   P  = k_p·e
//!   D  = (T_f·D_prev + k_d·(e − e_prev)) / (T_f + dt)     backward-Euler filtered derivative,
//!                                                         no kick at the first update
//!   v  = P + I + D,   out = clamp(v, lo, hi)
//!   I += k_i·dt·e                                         anti_windup = 0 (off)
//!   I += k_i·dt·e + min(dt/T_t, 1)·(out − v)              anti_windup = 1 (back-calculation)
//!   I += k_i·dt·e unless saturated and e pushes further   anti_windup = 2 (clamping)
//! ```
//! Mode 1: e = setpoint − measurement at every sample, dt = Ts, out = u ∈ [u_min, u_max].
//!
//! Mode 2: the output is u_k = A·sin(2π·f_sine·(t_k − t0)). Over each whole period of that
//! reference (the samples with the same ⌊f_sine·(t_k − t0)⌋) the controller fits
//! y ≈ a·sin + b·cos + c to the measurement samples by least squares (the three-parameter sine
//! fit of IEEE Std 1057, exact for any number of samples per period and insensitive to an
//! offset); `amplitude_measured` = sqrt(a² + b²). At the first sample of the next period the
//! PID law above runs once with e = amplitude_target − amplitude_measured, dt = the period's
//! sampled length, and out = A ∈ [0, min(u_max, −u_min)] (so the sine itself never clips).
//! A is therefore constant over every period it is measured in.

use super::{check, find_var, param_get, param_set, samples_before, VarAccessError};
use crate::fmi::model::{FmuModel, ModelInfo};
use crate::fmi::state::{Reader, StateError, Writer};
use crate::fmi::variables::{base, si, variable, Access, Kind, Unit, Value, Variability, Variable};
use crate::model::ParamError;
use crate::solver::SolverError;
use std::f64::consts::TAU;

/// What the controller regulates.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ControllerMode {
    /// Code 1: PID from setpoint and measurement to the command.
    Pid,
    /// Code 2: a reference sine whose amplitude a PID regulates from the measured amplitude.
    SineAmplitude,
}

/// Anti-windup of the integral term.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AntiWindup {
    /// Code 0: none (the integral winds up in saturation).
    Off,
    /// Code 1: back-calculation with tracking time `T_t`.
    BackCalculation,
    /// Code 2: conditional integration (no integration while saturated in the error's
    /// direction).
    Clamping,
}

impl ControllerMode {
    /// The mode for its code (1 or 2).
    pub fn from_code(code: i32) -> Result<Self, ParamError> {
        match code {
            1 => Ok(ControllerMode::Pid),
            2 => Ok(ControllerMode::SineAmplitude),
            _ => Err(ParamError {
                name: "mode",
                value: code as f64,
                allowed: "1 (PID on setpoint) or 2 (sine amplitude)",
            }),
        }
    }

    /// Its code.
    pub fn code(self) -> i32 {
        match self {
            ControllerMode::Pid => 1,
            ControllerMode::SineAmplitude => 2,
        }
    }
}

impl AntiWindup {
    /// The anti-windup for its code (0, 1 or 2).
    pub fn from_code(code: i32) -> Result<Self, ParamError> {
        match code {
            0 => Ok(AntiWindup::Off),
            1 => Ok(AntiWindup::BackCalculation),
            2 => Ok(AntiWindup::Clamping),
            _ => Err(ParamError {
                name: "anti_windup",
                value: code as f64,
                allowed: "0 (off), 1 (back-calculation) or 2 (clamping)",
            }),
        }
    }

    /// Its code.
    pub fn code(self) -> i32 {
        match self {
            AntiWindup::Off => 0,
            AntiWindup::BackCalculation => 1,
            AntiWindup::Clamping => 2,
        }
    }
}

/// Parameters of the controller. Field names are the FMI variable names. Defaults: the
/// sine-amplitude mode tuned for the default shaker on the default ball screw at 100 Hz
/// (static gain about 33 N/V there): an integral gain that halves the amplitude error every
/// period, a small proportional part, no derivative.
#[allow(non_snake_case)]
#[derive(Clone, Debug, PartialEq)]
pub struct ControllerParams {
    /// Mode (Integer), default 2 (sine amplitude).
    pub mode: ControllerMode,
    /// Proportional gain (command unit per measurement unit, e.g. V/N), default 0.005.
    pub k_p: f64,
    /// Integral gain (command unit per measurement unit and second), default 1.5.
    pub k_i: f64,
    /// Derivative gain (command unit · s per measurement unit), default 0.
    pub k_d: f64,
    /// Time constant of the derivative's first-order filter (s), default 1e-3.
    pub T_f: f64,
    /// Sample time Ts (s), default 1e-4.
    pub Ts: f64,
    /// Lower command limit (V), default −10.
    pub u_min: f64,
    /// Upper command limit (V), default 10.
    pub u_max: f64,
    /// Anti-windup (Integer), default 1 (back-calculation).
    pub anti_windup: AntiWindup,
    /// Tracking time constant of the back-calculation (s), default 1e-3.
    pub T_t: f64,
    /// Frequency of the reference sine in mode 2 (Hz), default 100.
    pub f_sine: f64,
    /// Target amplitude of the measurement in mode 2 (measurement unit, e.g. N), default 50;
    /// tunable.
    pub amplitude_target: f64,
}

impl Default for ControllerParams {
    fn default() -> Self {
        ControllerParams {
            mode: ControllerMode::SineAmplitude,
            k_p: 0.005,
            k_i: 1.5,
            k_d: 0.0,
            T_f: 1e-3,
            Ts: 1e-4,
            u_min: -10.0,
            u_max: 10.0,
            anti_windup: AntiWindup::BackCalculation,
            T_t: 1e-3,
            f_sine: 100.0,
            amplitude_target: 50.0,
        }
    }
}

impl ControllerParams {
    /// Checks every parameter; the first invalid one is returned.
    pub fn validate(&self) -> Result<(), ParamError> {
        for (name, v) in [("k_p", self.k_p), ("k_i", self.k_i), ("k_d", self.k_d)] {
            check(name, v, true, "finite")?;
        }
        check("T_f", self.T_f, self.T_f >= 0.0, "finite and >= 0")?;
        check("Ts", self.Ts, self.Ts > 0.0, "finite and > 0")?;
        check("T_t", self.T_t, self.T_t > 0.0, "finite and > 0")?;
        check("u_min", self.u_min, true, "finite")?;
        check(
            "u_max",
            self.u_max,
            self.u_max > self.u_min,
            "finite and > u_min",
        )?;
        if self.mode == ControllerMode::SineAmplitude {
            check(
                "u_min",
                self.u_min,
                self.u_min < 0.0,
                "< 0 in mode 2 (the sine swings both ways)",
            )?;
            check("u_max", self.u_max, self.u_max > 0.0, "> 0 in mode 2")?;
            // At least 4 samples per period: below that the sine fit is ill-posed.
            check(
                "f_sine",
                self.f_sine,
                self.f_sine > 0.0 && self.f_sine * self.Ts <= 0.25,
                "> 0 and <= 1/(4·Ts) in mode 2",
            )?;
            check(
                "amplitude_target",
                self.amplitude_target,
                self.amplitude_target >= 0.0,
                "finite and >= 0",
            )?;
        }
        Ok(())
    }

    /// The parameter with value reference `vr`, if it is one (Integer codes as f64).
    pub fn get(&self, vr: u32) -> Option<f64> {
        param_get(find_var(VARIABLES, vr)?, self)
    }

    /// Sets the parameter with value reference `vr` (before initialisation; Integer
    /// parameters as f64 holding a whole number). Codes are checked now, ranges by
    /// [`validate`](Self::validate).
    pub fn set(&mut self, vr: u32, value: f64) -> Result<(), VarAccessError> {
        param_set(
            find_var(VARIABLES, vr).ok_or(VarAccessError::Unknown(vr))?,
            self,
            value,
        )
    }
}

/// The controller's inputs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ControllerInput {
    /// `setpoint` (measurement unit), used in mode 1.
    Setpoint = 0,
    /// `measurement` (e.g. the force sensor, N).
    Measurement = 1,
}

/// Running sums of one reference period for the least-squares sine fit.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SineFitSums {
    /// Σ sin², Σ sin·cos, Σ sin, Σ cos², Σ cos, n.
    pub basis: [f64; 6],
    /// Σ y·sin, Σ y·cos, Σ y.
    pub data: [f64; 3],
}

impl SineFitSums {
    fn add(&mut self, s: f64, c: f64, y: f64) {
        let b = &mut self.basis;
        b[0] += s * s;
        b[1] += s * c;
        b[2] += s;
        b[3] += c * c;
        b[4] += c;
        b[5] += 1.0;
        self.data[0] += y * s;
        self.data[1] += y * c;
        self.data[2] += y;
    }

    /// Amplitude sqrt(a² + b²) of the fit y ≈ a·sin + b·cos + c, or `None` if the samples do
    /// not determine it (fewer than 3, or a singular basis).
    pub fn amplitude(&self) -> Option<f64> {
        let [ss, sc, s, cc, c, n] = self.basis;
        let m = [[ss, sc, s], [sc, cc, c], [s, c, n]];
        let det = |m: &[[f64; 3]; 3]| {
            m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
                - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
                + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
        };
        let d = det(&m);
        // The basis is well conditioned for ≥ 4 samples per period (det ~ n³/4); a relative
        // determinant this small means the samples cannot separate sin, cos and offset.
        if n < 3.0 || !(d.abs() > 1e-9 * n * n * n) {
            return None;
        }
        // Cramer's rule for a and b.
        let mut ma = m;
        let mut mb = m;
        for r in 0..3 {
            ma[r][0] = self.data[r];
            mb[r][1] = self.data[r];
        }
        let (a, b) = (det(&ma) / d, det(&mb) / d);
        Some(a.hypot(b))
    }
}

/// Everything that evolves during a run: enough to restore a run exactly.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ControllerSnapshot {
    /// Current time (s).
    pub time: f64,
    /// Start time t0, origin of the sample grid and of the reference phase (s).
    pub t0: f64,
    /// Index of the next sample to execute.
    pub next_sample: u64,
    /// Command held since the last sample (V).
    pub u: f64,
    /// Integral term.
    pub integral: f64,
    /// Filtered derivative term.
    pub derivative: f64,
    /// Error at the last update.
    pub e_prev: f64,
    /// Whether any update has run (the first one has no derivative kick).
    pub has_prev: bool,
    /// Regulated sine amplitude (V), mode 2.
    pub amplitude_command: f64,
    /// Last measured amplitude (measurement unit), mode 2.
    pub amplitude_measured: f64,
    /// Reference period the current fit window belongs to, mode 2.
    pub window_period: u64,
    /// First sample of the current window, mode 2.
    pub window_start: u64,
    /// The window's sums, mode 2.
    pub window: SineFitSums,
    /// Inputs setpoint, measurement as last set.
    pub inputs: [f64; 2],
    /// Their time derivatives.
    pub input_rates: [f64; 2],
    /// When each input was last set (s).
    pub input_times: [f64; 2],
}

/// A controller being advanced in time.
#[derive(Clone, Debug, PartialEq)]
pub struct Controller {
    params: ControllerParams,
    snap: ControllerSnapshot,
}

impl Controller {
    /// A controller at `t0` with zero command and inputs; the parameters are validated.
    pub fn new(params: ControllerParams, t0: f64) -> Result<Self, ParamError> {
        params.validate()?;
        check("start time", t0, true, "finite")?;
        Ok(Controller {
            params,
            snap: ControllerSnapshot {
                time: t0,
                t0,
                next_sample: 0,
                u: 0.0,
                integral: 0.0,
                derivative: 0.0,
                e_prev: 0.0,
                has_prev: false,
                amplitude_command: 0.0,
                amplitude_measured: 0.0,
                window_period: 0,
                window_start: 0,
                window: SineFitSums::default(),
                inputs: [0.0; 2],
                input_rates: [0.0; 2],
                input_times: [t0; 2],
            },
        })
    }

    /// The parameters.
    pub fn params(&self) -> &ControllerParams {
        &self.params
    }

    /// Sets a tunable parameter (`k_p`, `k_i`, `k_d`, `amplitude_target`) between steps.
    pub fn set_tunable(&mut self, vr: u32, value: f64) -> Result<(), VarAccessError> {
        let v = find_var(VARIABLES, vr).ok_or(VarAccessError::Unknown(vr))?;
        if v.variability != Variability::Tunable {
            return Err(VarAccessError::NotSettable(v.name));
        }
        let mut p = self.params.clone();
        p.set(vr, value)?;
        p.validate()?;
        self.params = p;
        Ok(())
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
    pub fn set_input(&mut self, input: ControllerInput, value: f64) {
        let j = input as usize;
        self.snap.inputs[j] = value;
        self.snap.input_rates[j] = 0.0;
        self.snap.input_times[j] = self.snap.time;
    }

    /// Sets an input's time derivative from the current time on.
    pub fn set_input_rate(&mut self, input: ControllerInput, rate: f64) {
        let j = input as usize;
        self.snap.inputs[j] = self.input_at(j, self.snap.time);
        self.snap.input_rates[j] = rate;
        self.snap.input_times[j] = self.snap.time;
    }

    fn input_at(&self, j: usize, t: f64) -> f64 {
        self.snap.inputs[j] + self.snap.input_rates[j] * (t - self.snap.input_times[j])
    }

    /// Executes every sample before `t_end` (see the module docs) and moves to `t_end`.
    pub fn advance(&mut self, t_end: f64) -> Result<(), SolverError> {
        let t0 = self.snap.time;
        if !(t0.is_finite() && t_end.is_finite() && t_end >= t0) {
            return Err(SolverError::InvalidSpan { t0, t1: t_end });
        }
        let k_end = samples_before(self.snap.t0, self.params.Ts, t_end);
        while self.snap.next_sample < k_end {
            let k = self.snap.next_sample;
            self.sample(k);
            self.snap.next_sample = k + 1;
        }
        self.snap.time = t_end;
        Ok(())
    }

    fn sample(&mut self, k: u64) {
        let t_k = self.sample_time(k);
        let y = self.input_at(ControllerInput::Measurement as usize, t_k);
        let p = &self.params;
        match p.mode {
            ControllerMode::Pid => {
                let e = self.input_at(ControllerInput::Setpoint as usize, t_k) - y;
                let (ts, lo, hi) = (p.Ts, p.u_min, p.u_max);
                self.snap.u = self.pid(e, ts, lo, hi);
            }
            ControllerMode::SineAmplitude => {
                // Cycles of the reference since t0; k·(f·Ts) is exact enough for k < 2^40.
                let cycles = k as f64 * (p.f_sine * p.Ts);
                // Snap to a whole cycle within round-off so a period of exactly N samples is
                // never cut one sample short.
                let near = cycles.round();
                let cycles = if (cycles - near).abs() <= 1e-9 * near.max(1.0) {
                    near
                } else {
                    cycles
                };
                let period = cycles.floor() as u64;
                if period > self.snap.window_period {
                    let dt = (k - self.snap.window_start) as f64 * p.Ts;
                    if let Some(a) = self.snap.window.amplitude() {
                        self.snap.amplitude_measured = a;
                        let e = self.params.amplitude_target - a;
                        let hi = self.params.u_max.min(-self.params.u_min);
                        self.snap.amplitude_command = self.pid(e, dt, 0.0, hi);
                    }
                    self.snap.window = SineFitSums::default();
                    self.snap.window_period = period;
                    self.snap.window_start = k;
                }
                let phase = TAU * (cycles - cycles.floor());
                let (s, c) = phase.sin_cos();
                self.snap.window.add(s, c, y);
                let p = &self.params;
                self.snap.u = (self.snap.amplitude_command * s).clamp(p.u_min, p.u_max);
            }
        }
    }

    /// One update of the PID law with error `e` over `dt`, output limited to [lo, hi].
    fn pid(&mut self, e: f64, dt: f64, lo: f64, hi: f64) -> f64 {
        let p = &self.params;
        let s = &mut self.snap;
        let de = if s.has_prev { e - s.e_prev } else { 0.0 };
        s.derivative = (p.T_f * s.derivative + p.k_d * de) / (p.T_f + dt);
        let v = p.k_p * e + s.integral + s.derivative;
        let out = v.clamp(lo, hi);
        let di = p.k_i * dt * e;
        s.integral += match p.anti_windup {
            AntiWindup::Off => di,
            AntiWindup::BackCalculation => di + (dt / p.T_t).min(1.0) * (out - v),
            AntiWindup::Clamping => {
                let pushing_out = (v > hi && di > 0.0) || (v < lo && di < 0.0);
                if pushing_out {
                    0.0
                } else {
                    di
                }
            }
        };
        s.e_prev = e;
        s.has_prev = true;
        out
    }

    /// Command to the shaker, held since the last sample (V).
    pub fn u(&self) -> f64 {
        self.snap.u
    }

    /// Amplitude of the measurement over the last whole reference period (mode 2; 0 before).
    pub fn amplitude_measured(&self) -> f64 {
        self.snap.amplitude_measured
    }

    /// Amplitude of the reference sine being output (V, mode 2).
    pub fn amplitude_command(&self) -> f64 {
        self.snap.amplitude_command
    }

    /// The evolving part of the run.
    pub fn snapshot(&self) -> ControllerSnapshot {
        self.snap
    }

    /// Replaces the evolving part of the run by one taken earlier (same parameters).
    pub fn restore(&mut self, snap: ControllerSnapshot) {
        self.snap = snap;
    }

    /// Takes the tunable parameters (gains and target amplitude) of `p` during the run.
    pub fn retune(&mut self, p: &ControllerParams) -> Result<(), ParamError> {
        let mut q = self.params.clone();
        q.k_p = p.k_p;
        q.k_i = p.k_i;
        q.k_d = p.k_d;
        q.amplitude_target = p.amplitude_target;
        q.validate()?;
        self.params = q;
        Ok(())
    }

    /// An output.
    pub fn output_value(&self, o: ControllerOut) -> f64 {
        match o {
            ControllerOut::U => self.u(),
            ControllerOut::AmplitudeMeasured => self.amplitude_measured(),
            ControllerOut::AmplitudeCommand => self.amplitude_command(),
        }
    }

    /// Any variable by value reference: parameters, inputs, outputs.
    pub fn value(&self, vr: u32) -> Option<f64> {
        let var = find_var(VARIABLES, vr)?;
        if let Some(v) = param_get(var, &self.params) {
            return Some(v);
        }
        Some(match var.access {
            Access::Input(j) => self.input_at(j, self.snap.time),
            Access::Output(_, o) => self.output_value(o),
            _ => return None,
        })
    }

    /// Sets an input or a tunable parameter by value reference. NaN and infinite values are
    /// refused, leaving everything unchanged.
    pub fn set(&mut self, vr: u32, value: f64) -> Result<(), VarAccessError> {
        let v = find_var(VARIABLES, vr).ok_or(VarAccessError::Unknown(vr))?;
        check(v.name, value, true, "finite")?;
        match v.access {
            Access::Input(j) => self.set_input(INPUTS[j], value),
            _ => self.set_tunable(vr, value)?,
        }
        Ok(())
    }

    /// The input for `fmi2SetRealInputDerivatives` by value reference.
    pub fn input_of(vr: u32) -> Option<ControllerInput> {
        match find_var(VARIABLES, vr)?.access {
            Access::Input(j) => Some(INPUTS[j]),
            _ => None,
        }
    }
}

/// The inputs in table order (`Access::Input(j)` is `INPUTS[j]`).
const INPUTS: [ControllerInput; 2] = [ControllerInput::Setpoint, ControllerInput::Measurement];

/// An output of the controller.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ControllerOut {
    /// The command.
    U,
    /// The measured amplitude.
    AmplitudeMeasured,
    /// The reference sine's amplitude.
    AmplitudeCommand,
}

/// A row of the controller's table.
pub type ControllerVar = Variable<ControllerParams, ControllerOut>;

use crate::fmi::variables::Causality::{Input as In, Output as Out, Parameter as Par};
use crate::fmi::variables::Variability::{
    Continuous as Cont, Discrete as Disc, Fixed, Tunable as Tun,
};

/// A Real parameter stored in the `ControllerParams` field of the same name.
macro_rules! real {
    ($field:ident, $vr:expr, $var:expr, $unit:expr, $desc:expr) => {
        variable(
            stringify!($field),
            $vr,
            Par,
            $var,
            $unit,
            None,
            $desc,
            Access::Real(
                |p: &ControllerParams| p.$field,
                |p: &mut ControllerParams, v| p.$field = v,
            ),
        )
    };
}

/// The controller's FMI variables: the single source of truth for names, value references,
/// causality, start values (= [`ControllerParams::default`]), units and descriptions.
#[rustfmt::skip]
pub const VARIABLES: &[ControllerVar] = &[
    variable("mode", 0, Par, Fixed, None, None, "1 = PID on setpoint, 2 = sine amplitude",
        Access::Integer(|p: &ControllerParams| p.mode.code(), |p, v| { p.mode = ControllerMode::from_code(v)?; Ok(()) })),
    real!(k_p, 1, Tun, None, "proportional gain (e.g. V/N)"),
    real!(k_i, 2, Tun, None, "integral gain (e.g. V/(N.s))"),
    real!(k_d, 3, Tun, None, "derivative gain (e.g. V.s/N)"),
    real!(T_f, 4, Fixed, Some("s"), "derivative filter time constant"),
    real!(Ts, 5, Fixed, Some("s"), "sample time"),
    real!(u_min, 6, Fixed, Some("V"), "lower command limit"),
    real!(u_max, 7, Fixed, Some("V"), "upper command limit"),
    variable("anti_windup", 8, Par, Fixed, None, None, "0 = off, 1 = back-calculation, 2 = clamping",
        Access::Integer(|p: &ControllerParams| p.anti_windup.code(), |p, v| { p.anti_windup = AntiWindup::from_code(v)?; Ok(()) })),
    real!(T_t, 9, Fixed, Some("s"), "back-calculation tracking time constant"),
    real!(f_sine, 10, Fixed, Some("Hz"), "reference sine frequency (mode 2)"),
    real!(amplitude_target, 11, Tun, None, "target amplitude of the measurement (mode 2, e.g. N)"),
    variable("setpoint", 20, In, Cont, None, None, "setpoint (mode 1, measurement unit)", Access::Input(0)),
    variable("measurement", 21, In, Cont, None, None, "measured signal (e.g. force, N)", Access::Input(1)),
    variable("u", 30, Out, Disc, Some("V"), None, "command, held between samples", Access::Output(Kind::Real, ControllerOut::U)),
    variable("amplitude_measured", 31, Out, Disc, None, None, "measured amplitude over the last reference period (mode 2)",
        Access::Output(Kind::Real, ControllerOut::AmplitudeMeasured)),
    variable("amplitude_command", 32, Out, Disc, Some("V"), None, "amplitude of the reference sine (mode 2)",
        Access::Output(Kind::Real, ControllerOut::AmplitudeCommand)),
];

/// Every unit of the controller's variables.
pub const UNITS: &[Unit] = &[
    si::S,
    si::V,
    Unit {
        name: "Hz",
        base: base(0, 0, -1, 0, 0),
        display: &[],
    },
];

const DOCUMENTATION: &str = r#"<h2>Model</h2>
<p>A discrete controller with a fixed sample time <code>Ts</code>: samples at t_k = t0 + k Ts (k counted from the start
time, so time never drifts), the output held in between (zero-order hold). A sample reads the inputs as set at or
before t_k, so no output depends directly on an input.</p>
<p>PID law at each update with error e over dt (both modes):</p>
<pre>P = k_p e
D = (T_f D_prev + k_d (e &minus; e_prev)) / (T_f + dt)          filtered derivative, no kick at the first update
v = P + I + D,  out = clamp(v, lo, hi)
I += k_i dt e                                        anti_windup = 0
I += k_i dt e + min(dt/T_t, 1) (out &minus; v)              anti_windup = 1 (back-calculation)
I += k_i dt e unless saturated and e pushes further  anti_windup = 2 (clamping)</pre>
<p><code>mode</code> = 1: e = setpoint &minus; measurement at every sample, out = u in [u_min, u_max].</p>
<p><code>mode</code> = 2 (sine amplitude, for force-controlled sine tests): u_k = A sin(2&pi; f_sine (t_k &minus; t0)). Over each whole
period of the reference the controller fits y &asymp; a sin + b cos + c to the measurement samples (the three-parameter
sine fit of IEEE Std 1057); <code>amplitude_measured</code> = &radic;(a&sup2; + b&sup2;). At the first sample of the next period the
PID law runs once with e = amplitude_target &minus; amplitude_measured, dt = the period, and out = A in
[0, min(u_max, &minus;u_min)].</p>

<h2>Co-simulation behaviour</h2>
<ul>
<li>A step may contain several samples or none; the result does not depend on how the run is cut into steps.</li>
<li>Tunable during the run: <code>k_p</code>, <code>k_i</code>, <code>k_d</code>, <code>amplitude_target</code>.</li>
<li>Output derivatives are not provided (the outputs are piecewise constant; maxOutputDerivativeOrder = 0).</li>
<li>The FMU state can be saved, restored and serialized.</li>
</ul>

"#;

impl FmuModel for Controller {
    type Params = ControllerParams;
    type Output = ControllerOut;

    const INFO: ModelInfo = ModelInfo {
        identifier: "Controller",
        description: "Discrete PID controller with anti-windup and output limits, and a sine-amplitude mode for force-controlled sine tests",
        summary: "Discrete PID controller with anti-windup, output limits and a sine-amplitude mode",
        units: UNITS,
        default_experiment: [0.0, 0.1, 1e-4],
        max_output_derivative_order: 0,
        warnings: "warnings (none are issued by this model)",
        limits: &[],
        documentation: DOCUMENTATION,
    };
    const N_INPUTS: usize = 2;

    fn variables() -> &'static [ControllerVar] {
        VARIABLES
    }

    fn validate(params: &ControllerParams) -> Result<(), ParamError> {
        params.validate()
    }

    fn instantiate(params: &ControllerParams, t_start: f64) -> Result<Self, String> {
        Controller::new(params.clone(), t_start).map_err(|e| e.to_string())
    }

    fn time(&self) -> f64 {
        Controller::time(self)
    }

    fn set_input(&mut self, i: usize, value: f64) {
        Controller::set_input(self, INPUTS[i], value)
    }

    fn set_input_rate(&mut self, i: usize, rate: f64) {
        Controller::set_input_rate(self, INPUTS[i], rate)
    }

    fn do_step(&mut self, t_end: f64) -> Result<(), SolverError> {
        self.advance(t_end)
    }

    fn output(&mut self, o: ControllerOut) -> Value {
        Value::Real(self.output_value(o))
    }

    fn output_derivative(&mut self, _o: ControllerOut) -> Option<f64> {
        None
    }

    fn set_tunables(&mut self, params: &ControllerParams) -> Result<(), ParamError> {
        self.retune(params)
    }

    fn limit_exceeded(&mut self, _p: &ControllerParams, _k: usize) -> Option<String> {
        None
    }

    fn write_run(&self, w: &mut Writer) {
        let s = &self.snap;
        w.f64(s.time);
        w.f64(s.t0);
        w.u64(s.next_sample);
        w.f64(s.u);
        w.f64(s.integral);
        w.f64(s.derivative);
        w.f64(s.e_prev);
        w.flag(s.has_prev);
        w.f64(s.amplitude_command);
        w.f64(s.amplitude_measured);
        w.u64(s.window_period);
        w.u64(s.window_start);
        w.f64s(&s.window.basis);
        w.f64s(&s.window.data);
        w.f64s(&s.inputs);
        w.f64s(&s.input_rates);
        w.f64s(&s.input_times);
    }

    fn read_run(params: &ControllerParams, r: &mut Reader) -> Result<Self, StateError> {
        let snap = ControllerSnapshot {
            time: r.finite("time")?,
            t0: r.finite("start time of the sample grid")?,
            next_sample: r.u64()?,
            u: r.finite("command")?,
            integral: r.finite("integral term")?,
            derivative: r.finite("derivative term")?,
            e_prev: r.finite("previous error")?,
            has_prev: r.flag("previous error")?,
            amplitude_command: r.finite("amplitude command")?,
            amplitude_measured: r.finite("measured amplitude")?,
            window_period: r.u64()?,
            window_start: r.u64()?,
            window: SineFitSums {
                basis: r.finites("sine fit sums")?,
                data: r.finites("sine fit sums")?,
            },
            inputs: r.finites("input")?,
            input_rates: r.finites("input derivative")?,
            input_times: r.finites("input time")?,
        };
        let mut c = Controller::new(params.clone(), snap.t0)
            .map_err(|e| StateError::Content(e.to_string()))?;
        c.restore(snap);
        Ok(c)
    }
}
