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

use super::{check, check_samples, check_span, samples_before, samples_through, VarAccessError};
use crate::error::RunError;
use crate::model::decl::{check_ranges, find, Change, Code, Range};
use crate::model::ParamError;
use std::f64::consts::TAU;

/// Largest |setpoint| and |measurement| (in the measurement's unit) a sample takes: with gains
/// up to 1e12 the integrator, filter and sine-fit sums stay far from overflow.
pub const INPUT_LIMIT: f64 = 1e15;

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

impl Code for ControllerMode {
    fn from_code(code: i32) -> Result<Self, ParamError> {
        match code {
            1 => Ok(ControllerMode::Pid),
            2 => Ok(ControllerMode::SineAmplitude),
            _ => Err(ParamError::new(
                "mode",
                code as f64,
                "1 (PID on setpoint) or 2 (sine amplitude)",
            )),
        }
    }

    fn code(self) -> i32 {
        match self {
            ControllerMode::Pid => 1,
            ControllerMode::SineAmplitude => 2,
        }
    }
}

impl Code for AntiWindup {
    fn from_code(code: i32) -> Result<Self, ParamError> {
        match code {
            0 => Ok(AntiWindup::Off),
            1 => Ok(AntiWindup::BackCalculation),
            2 => Ok(AntiWindup::Clamping),
            _ => Err(ParamError::new(
                "anti_windup",
                code as f64,
                "0 (off), 1 (back-calculation) or 2 (clamping)",
            )),
        }
    }

    fn code(self) -> i32 {
        match self {
            AntiWindup::Off => 0,
            AntiWindup::BackCalculation => 1,
            AntiWindup::Clamping => 2,
        }
    }
}

crate::declare_params! {
    /// Parameters of the controller. Field names are the FMI variable names. Defaults: the
    /// sine-amplitude mode tuned for the default shaker on the default ball screw at 100 Hz
    /// (static gain about 33 N/V there): an integral gain that halves the amplitude error every
    /// period, a small proportional part, no derivative.
    pub struct ControllerParams;
    code mode: ControllerMode = ControllerMode::SineAmplitude, vr 0, "", "", Fixed, Range::closed(1.0, 2.0), "1 = PID on setpoint, 2 = sine amplitude";
    real k_p: f64 = 0.005, vr 1, "V/N", "", Tunable, Range::closed(-1e12, 1e12), "proportional gain";
    real k_i: f64 = 1.5, vr 2, "V/(N.s)", "", Tunable, Range::closed(-1e12, 1e12), "integral gain";
    real k_d: f64 = 0.0, vr 3, "V.s/N", "", Tunable, Range::closed(-1e12, 1e12), "derivative gain";
    real T_f: f64 = 1e-3, vr 4, "s", "", Fixed, Range::closed(0.0, 1e6), "derivative filter time constant";
    real Ts: f64 = 1e-4, vr 5, "s", "", Fixed, Range::closed(1e-9, 1e6), "sample time";
    real u_min: f64 = -10.0, vr 6, "V", "", Fixed, Range::closed(-1e9, 1e9), "lower command limit";
    real u_max: f64 = 10.0, vr 7, "V", "", Fixed, Range::closed(-1e9, 1e9), "upper command limit";
    code anti_windup: AntiWindup = AntiWindup::BackCalculation, vr 8, "", "", Fixed, Range::closed(0.0, 2.0), "0 = off, 1 = back-calculation, 2 = clamping";
    real T_t: f64 = 1e-3, vr 9, "s", "", Fixed, Range::left_open(0.0, 1e6), "back-calculation tracking time constant";
    real f_sine: f64 = 100.0, vr 10, "Hz", "", Fixed, Range::closed(0.0, 1e9), "reference sine frequency (mode 2)";
    real amplitude_target: f64 = 50.0, vr 11, "N", "", Tunable, Range::closed(-1e12, 1e12), "target amplitude of the measurement (mode 2)";
}

impl ControllerParams {
    /// Checks every parameter against its declared range, then the rules that tie several
    /// together; the first invalid one is returned.
    pub fn validate(&self) -> Result<(), ParamError> {
        check_ranges(Self::DECLS, self)?;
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

    /// Sets a tunable parameter (`k_p`, `k_i`, `k_d`, `amplitude_target`) by name between
    /// steps; on error nothing changes.
    pub fn set_tunable(&mut self, name: &str, value: f64) -> Result<(), VarAccessError> {
        let d = find(ControllerParams::DECLS, name)
            .ok_or_else(|| VarAccessError::Unknown(name.to_string()))?;
        if d.change != Change::Tunable {
            return Err(VarAccessError::NotSettable(d.name));
        }
        let mut p = self.params.clone();
        d.set_f64(&mut p, value)?;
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

    /// An input extrapolated to the current time.
    pub fn input_now(&self, input: ControllerInput) -> f64 {
        self.input_at(input as usize, self.snap.time)
    }

    fn input_at(&self, j: usize, t: f64) -> f64 {
        self.snap.inputs[j] + self.snap.input_rates[j] * (t - self.snap.input_times[j])
    }

    /// Executes every sample before `t_end` (see the module docs) and moves to `t_end`.
    pub fn advance(&mut self, t_end: f64) -> Result<(), RunError> {
        self.advance_within(t_end, u64::MAX)
    }

    /// Number of samples a step to `t_end` executes.
    pub fn samples_until(&self, t_end: f64) -> u64 {
        samples_before(self.snap.t0, self.params.Ts, t_end).saturating_sub(self.snap.next_sample)
    }

    /// As [`advance`](Self::advance), but refuses a step of more than `max_samples` samples
    /// before any work, and refuses a step in which a sample would make the controller's
    /// state non-finite (an input so large that the sums overflow): then nothing changes, so
    /// the controller continues normally once the input is sane again.
    pub fn advance_within(&mut self, t_end: f64, max_samples: u64) -> Result<(), RunError> {
        let t0 = self.snap.time;
        check_span(t0, t_end)?;
        let n = self.samples_until(t_end);
        self.run_samples(n, max_samples, (t_end - t0) / self.params.Ts)?;
        self.snap.time = t_end;
        Ok(())
    }

    /// Executes the next `n` samples, or none: refused when `n` exceeds `max_samples`
    /// (`needed` is what the error reports) or when a sample would make the state non-finite.
    fn run_samples(&mut self, n: u64, max_samples: u64, needed: f64) -> Result<(), RunError> {
        check_samples(n, max_samples, needed, "controller samples")?;
        let k_end = self.snap.next_sample + n;
        let before = self.snap;
        while self.snap.next_sample < k_end {
            let k = self.snap.next_sample;
            self.sample(k);
            self.snap.next_sample = k + 1;
            if let Err(e) = self.check_finite(k) {
                self.snap = before;
                return Err(e);
            }
        }
        Ok(())
    }

    /// Model Exchange: moves the clock to `t` (the inputs set from then on are set at `t`)
    /// without executing samples; they run at the time events, [`run_due_samples`].
    ///
    /// [`run_due_samples`]: Self::run_due_samples
    pub fn set_clock(&mut self, t: f64) {
        self.snap.time = t;
    }

    /// Model Exchange time event: executes every sample at or before the current time (an
    /// instant within a relative 1e-9 of it counts as at it) not yet executed, as
    /// [`advance_within`](Self::advance_within) would; returns how many ran. A host that
    /// handles every time event runs exactly one sample per event, at its instant, with the
    /// inputs it set there, the same sample a co-simulation step starting at t_k runs.
    pub fn run_due_samples(&mut self, max_samples: u64) -> Result<u64, RunError> {
        let due = samples_through(self.snap.t0, self.params.Ts, self.snap.time)
            .saturating_sub(self.snap.next_sample);
        self.run_samples(due, max_samples, due as f64)?;
        Ok(due)
    }

    /// The instant of the next sample not yet executed: the next time event.
    pub fn next_sample_time(&self) -> f64 {
        self.sample_time(self.snap.next_sample)
    }

    /// Every evolving quantity must be finite after sample `k`, and the inputs the sample
    /// read within ±[`INPUT_LIMIT`] (else a later sample could overflow the sums).
    fn check_finite(&self, k: u64) -> Result<(), RunError> {
        let t_k = self.sample_time(k);
        for (name, j) in [("measurement", 1), ("setpoint", 0)] {
            let value = self.input_at(j, t_k);
            if value.is_nan() || value.abs() > INPUT_LIMIT {
                return Err(RunError::InputRange {
                    name,
                    value,
                    allowed: "|value| <= 1e15; the sample is refused and the controller keeps \
                        its last state",
                });
            }
        }
        let s = &self.snap;
        let fields = [
            s.u,
            s.integral,
            s.derivative,
            s.e_prev,
            s.amplitude_command,
            s.amplitude_measured,
        ];
        let sums = s.window.basis.iter().chain(&s.window.data);
        if fields.iter().chain(sums).all(|v| v.is_finite()) {
            return Ok(());
        }
        let y = self.input_at(ControllerInput::Measurement as usize, t_k);
        let r = self.input_at(ControllerInput::Setpoint as usize, t_k);
        let (name, value) = if y.abs() >= r.abs() || !y.is_finite() {
            ("measurement", y)
        } else {
            ("setpoint", r)
        };
        Err(RunError::InputRange {
            name,
            value,
            allowed: "small enough that the controller's integrator, filter and sine-fit sums \
                stay finite; the sample is refused and the controller keeps its last state",
        })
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
}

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
