//! Position control of a feed axis as machine tools do it: a point-to-point move with a
//! trapezoidal velocity profile, a position loop (P, with velocity feed-forward) and a velocity
//! loop (PI with anti-windup), sampled together, as a drive with integrated position control
//! runs them in one clock.
//!
//! # Profile
//! From `z_0` to `z_0 + distance`, starting at `t_move`: constant acceleration `a_max` up to
//! `v_max`, cruise, constant deceleration; when the distance is too short to reach `v_max`
//! (|distance| < v_max²/a_max) the profile is a triangle with peak speed sqrt(|distance|·a_max).
//!
//! # Cascade, at each sample t_k = t0 + k·Ts
//! ```text
//!   z_ref, v_ref = profile(t_k)
//!   z_fb  = z_t              feedback = 1 (full-closed loop: the table's linear scale)
//!         = p·phi_m          feedback = 2 (semi-closed loop: the motor encoder through p)
//!   e     = z_ref − z_fb                                   following error
//!   w_ref = (k_ff·v_ref + Kv·e)/p                          position loop, rad/s at the motor
//!   v     = K_pv·(w_ref − w_m) + I,   i_cmd = clamp(v, −i_max, i_max)
//!   I    += K_iv·Ts·(w_ref − w_m)  unless saturated and the error pushes further (clamping)
//! ```
//! p = lead/2π. The current command is held until the next sample (zero-order hold); a sample
//! reads the inputs as set at or before t_k, so no output depends directly on an input.
//!
//! # Default gains, for the default feed drive (m_t = 100 kg, J_m = 1.2e-3 kg·m², J_s =
//! 8.87e-4 kg·m², lead 16 mm, k_c = 1.5e4 N·m/rad) and the default servo motor (k_t = 0.8 N·m/A)
//! The inertia at the motor is J = J_m + J_s + m_t·p² = 2.735e-3 kg·m² (the table adds
//! 6.48e-4). The velocity loop is tuned to a crossover of 50 Hz (ω_v = 314 rad/s):
//! K_pv = J·ω_v/k_t = 1.07 A·s/rad, integral time 4/ω_v = 12.7 ms (K_iv = 84 A/rad). That is a
//! fifth of the first resonance of the drive train with the motor free (about 300 Hz: the table
//! on the axial stiffness of contact, bearing and coupling), where a commissioning engineer
//! keeps a velocity loop of a ball-screw axis without a notch filter. The position loop gain
//! Kv = 50 1/s (3 m/min per mm of following error, the usual value of a mid-size machine-tool
//! axis) is a sixth of ω_v, below the quarter that keeps the cascade free of overshoot. Full
//! velocity feed-forward (k_ff = 1) removes the following error at constant speed. The
//! current limit is the motor's peak current, 18 A. Sampled at 8 kHz (`Ts` = 125 µs, the
//! speed-loop clock of drives of this size).

use super::{check, check_samples, check_span, samples_before, samples_through, VarAccessError};
use crate::error::RunError;
use crate::model::decl::{check_ranges, find, Change, Code, Range};
use crate::model::ParamError;
use std::f64::consts::TAU;

/// Largest |input| a sample takes (m, rad, rad/s).
pub const INPUT_LIMIT: f64 = 1e9;

/// Where the position loop's feedback comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Feedback {
    /// Code 1: the table's position `z_t` (linear scale): full-closed loop.
    FullClosed,
    /// Code 2: the motor angle through the lead, p·`phi_m` (rotary encoder): semi-closed loop.
    SemiClosed,
}

impl Code for Feedback {
    fn from_code(code: i32) -> Result<Self, ParamError> {
        match code {
            1 => Ok(Feedback::FullClosed),
            2 => Ok(Feedback::SemiClosed),
            _ => Err(ParamError::new(
                "feedback",
                code as f64,
                "1 (full-closed: table scale z_t) or 2 (semi-closed: motor encoder p·phi_m)",
            )),
        }
    }

    fn code(self) -> i32 {
        match self {
            Feedback::FullClosed => 1,
            Feedback::SemiClosed => 2,
        }
    }
}

crate::declare_params! {
    /// Parameters of the axis controller. Field names are the FMI variable names. Defaults: a
    /// 100 mm move of the default feed drive at 30 m/min and 5 m/s², gains as commissioned for
    /// that axis (see the module documentation).
    pub struct AxisParams;
    code feedback: Feedback = Feedback::FullClosed, vr 0, "", "", Fixed, Range::closed(1.0, 2.0), "1 = full-closed loop (table scale z_t), 2 = semi-closed loop (motor encoder p·phi_m)";
    real lead: f64 = 0.016, vr 1, "m", "mm", Fixed, Range::left_open(0.0, 10.0), "lead of the ball screw (as the drive's)";
    real z_0: f64 = 0.0, vr 2, "m", "mm", Fixed, Range::closed(-100.0, 100.0), "start position of the move";
    real distance: f64 = 0.1, vr 3, "m", "mm", Fixed, Range::closed(-100.0, 100.0), "length of the move (signed)";
    real v_max: f64 = 0.5, vr 4, "m/s", "", Fixed, Range::left_open(0.0, 100.0), "feed rate of the move (30 m/min)";
    real a_max: f64 = 5.0, vr 5, "m/s2", "", Fixed, Range::left_open(0.0, 1e4), "acceleration and deceleration of the move";
    real t_move: f64 = 0.0, vr 6, "s", "", Fixed, Range::closed(0.0, 1e6), "start time of the move";
    real Kv: f64 = 50.0, vr 7, "1/s", "", Tunable, Range::closed(0.0, 1e5), "position loop gain (velocity per following error)";
    real k_ff: f64 = 1.0, vr 8, "", "", Tunable, Range::closed(0.0, 2.0), "velocity feed-forward factor";
    real K_pv: f64 = 1.074, vr 9, "A.s/rad", "", Tunable, Range::closed(0.0, 1e6), "proportional gain of the velocity loop (current per motor speed error)";
    real K_iv: f64 = 84.4, vr 10, "A/rad", "", Tunable, Range::closed(0.0, 1e9), "integral gain of the velocity loop";
    real i_max: f64 = 18.0, vr 11, "A", "", Fixed, Range::left_open(0.0, 1e5), "limit of the current command";
    real Ts: f64 = 1.25e-4, vr 12, "s", "us", Fixed, Range::closed(1e-7, 1.0), "sample time of position and velocity loop";
}

impl AxisParams {
    /// Checks every parameter against its declared range; the first invalid one is returned.
    pub fn validate(&self) -> Result<(), ParamError> {
        check_ranges(Self::DECLS, self)
    }

    /// The move's timing.
    pub fn profile(&self) -> Profile {
        let d = self.distance.abs();
        let (v, a) = (self.v_max, self.a_max);
        let (t_acc, t_const, v_peak) = if d >= v * v / a {
            (v / a, (d - v * v / a) / v, v)
        } else {
            let t = (d / a).sqrt();
            (t, 0.0, a * t)
        };
        Profile {
            start: self.t_move,
            z_0: self.z_0,
            sign: if self.distance < 0.0 { -1.0 } else { 1.0 },
            distance: d,
            a,
            t_acc,
            t_const,
            v_peak,
        }
    }
}

/// The trapezoidal (or triangular) velocity profile of one move.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Profile {
    /// Start time (s).
    pub start: f64,
    /// Start position (m).
    pub z_0: f64,
    /// Direction, ±1.
    pub sign: f64,
    /// |distance| (m).
    pub distance: f64,
    /// Acceleration (m/s²).
    pub a: f64,
    /// Duration of the acceleration (and of the deceleration) (s).
    pub t_acc: f64,
    /// Duration at constant speed (s).
    pub t_const: f64,
    /// Peak speed (m/s).
    pub v_peak: f64,
}

impl Profile {
    /// Duration of the whole move (s).
    pub fn duration(&self) -> f64 {
        2.0 * self.t_acc + self.t_const
    }

    /// Reference position (m), velocity (m/s) and acceleration (m/s²) at time t.
    pub fn at(&self, t: f64) -> (f64, f64, f64) {
        let tau = t - self.start;
        let (ta, tc, a, vp) = (self.t_acc, self.t_const, self.a, self.v_peak);
        let total = self.duration();
        let (s, v, acc) = if tau <= 0.0 {
            (0.0, 0.0, 0.0)
        } else if tau < ta {
            (0.5 * a * tau * tau, a * tau, a)
        } else if tau < ta + tc {
            (0.5 * a * ta * ta + vp * (tau - ta), vp, 0.0)
        } else if tau < total {
            let r = total - tau;
            (self.distance - 0.5 * a * r * r, a * r, -a)
        } else {
            (self.distance, 0.0, 0.0)
        };
        (self.z_0 + self.sign * s, self.sign * v, self.sign * acc)
    }
}

/// The controller's inputs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AxisInput {
    /// Table position `z_t` (m), the linear scale.
    ZT = 0,
    /// Motor angle `phi_m` (rad), the encoder.
    PhiM = 1,
    /// Motor speed `w_m` (rad/s).
    WM = 2,
}

/// Everything that evolves during a run: enough to restore a run exactly.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AxisSnapshot {
    /// Current time (s).
    pub time: f64,
    /// Origin of the sample grid (s).
    pub t0: f64,
    /// Index of the next sample to execute.
    pub next_sample: u64,
    /// Current command held since the last sample (A).
    pub i_cmd: f64,
    /// Integral term of the velocity loop (A).
    pub integral: f64,
    /// Reference position, velocity of the last sample (m, m/s).
    pub reference: [f64; 2],
    /// Position feedback and following error of the last sample (m).
    pub feedback: [f64; 2],
    /// Motor speed reference of the last sample (rad/s).
    pub w_ref: f64,
    /// Inputs z_t, phi_m, w_m as last set.
    pub inputs: [f64; 3],
    /// Their time derivatives.
    pub input_rates: [f64; 3],
    /// When each input was last set (s).
    pub input_times: [f64; 3],
}

/// An axis controller being advanced in time.
#[derive(Clone, Debug, PartialEq)]
pub struct FeedAxisController {
    params: AxisParams,
    profile: Profile,
    snap: AxisSnapshot,
}

impl FeedAxisController {
    /// A controller at `t0` with zero command and inputs; the parameters are validated.
    pub fn new(params: AxisParams, t0: f64) -> Result<Self, ParamError> {
        params.validate()?;
        check("start time", t0, true, "finite")?;
        let profile = params.profile();
        Ok(FeedAxisController {
            params,
            profile,
            snap: AxisSnapshot {
                time: t0,
                t0,
                next_sample: 0,
                i_cmd: 0.0,
                integral: 0.0,
                reference: [profile.at(t0).0, 0.0],
                feedback: [0.0; 2],
                w_ref: 0.0,
                inputs: [0.0; 3],
                input_rates: [0.0; 3],
                input_times: [t0; 3],
            },
        })
    }

    /// The parameters.
    pub fn params(&self) -> &AxisParams {
        &self.params
    }

    /// The move's profile.
    pub fn profile(&self) -> &Profile {
        &self.profile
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
    pub fn set_input(&mut self, input: AxisInput, value: f64) {
        let j = input as usize;
        self.snap.inputs[j] = value;
        self.snap.input_rates[j] = 0.0;
        self.snap.input_times[j] = self.snap.time;
    }

    /// Sets an input's time derivative from the current time on.
    pub fn set_input_rate(&mut self, input: AxisInput, rate: f64) {
        let j = input as usize;
        self.snap.inputs[j] = self.input_at(j, self.snap.time);
        self.snap.input_rates[j] = rate;
        self.snap.input_times[j] = self.snap.time;
    }

    /// An input extrapolated to the current time.
    pub fn input_now(&self, input: AxisInput) -> f64 {
        self.input_at(input as usize, self.snap.time)
    }

    fn input_at(&self, j: usize, t: f64) -> f64 {
        self.snap.inputs[j] + self.snap.input_rates[j] * (t - self.snap.input_times[j])
    }

    /// Sets a tunable parameter (`Kv`, `k_ff`, `K_pv`, `K_iv`) by name between steps; on error
    /// nothing changes.
    pub fn set_tunable(&mut self, name: &str, value: f64) -> Result<(), VarAccessError> {
        let d = find(AxisParams::DECLS, name)
            .ok_or_else(|| VarAccessError::Unknown(name.to_string()))?;
        if d.change != Change::Tunable {
            return Err(VarAccessError::NotSettable(d.name));
        }
        let mut p = self.params.clone();
        d.set_f64(&mut p, value)?;
        self.retune(&p)?;
        Ok(())
    }

    /// Takes the tunable parameters (the gains) of `p` during the run.
    pub fn retune(&mut self, p: &AxisParams) -> Result<(), ParamError> {
        let mut q = self.params.clone();
        q.Kv = p.Kv;
        q.k_ff = p.k_ff;
        q.K_pv = p.K_pv;
        q.K_iv = p.K_iv;
        q.validate()?;
        self.params = q;
        Ok(())
    }

    /// Number of samples a step to `t_end` executes.
    pub fn samples_until(&self, t_end: f64) -> u64 {
        samples_before(self.snap.t0, self.params.Ts, t_end).saturating_sub(self.snap.next_sample)
    }

    /// Executes every sample before `t_end` and moves to `t_end`; refuses more than
    /// `max_samples` samples, or a sample with an input out of range or a non-finite result,
    /// and then changes nothing.
    pub fn advance_within(&mut self, t_end: f64, max_samples: u64) -> Result<(), RunError> {
        let t0 = self.snap.time;
        check_span(t0, t_end)?;
        let n = self.samples_until(t_end);
        self.run_samples(n, max_samples, (t_end - t0) / self.params.Ts)?;
        self.snap.time = t_end;
        Ok(())
    }

    /// As [`advance_within`](Self::advance_within) without a budget.
    pub fn advance(&mut self, t_end: f64) -> Result<(), RunError> {
        self.advance_within(t_end, u64::MAX)
    }

    fn run_samples(&mut self, n: u64, max_samples: u64, needed: f64) -> Result<(), RunError> {
        check_samples(n, max_samples, needed, "axis controller samples")?;
        let before = self.snap;
        for _ in 0..n {
            let k = self.snap.next_sample;
            if let Err(e) = self.sample(k) {
                self.snap = before;
                return Err(e);
            }
            self.snap.next_sample = k + 1;
        }
        Ok(())
    }

    /// Model Exchange: moves the clock to `t` without executing samples.
    pub fn set_clock(&mut self, t: f64) {
        self.snap.time = t;
    }

    /// Model Exchange time event: executes every sample at or before the current time not yet
    /// executed; returns how many.
    pub fn run_due_samples(&mut self, max_samples: u64) -> Result<u64, RunError> {
        let due = samples_through(self.snap.t0, self.params.Ts, self.snap.time)
            .saturating_sub(self.snap.next_sample);
        self.run_samples(due, max_samples, due as f64)?;
        Ok(due)
    }

    /// The instant of the next sample not yet executed.
    pub fn next_sample_time(&self) -> f64 {
        self.sample_time(self.snap.next_sample)
    }

    fn sample(&mut self, k: u64) -> Result<(), RunError> {
        let t_k = self.sample_time(k);
        let mut x = [0.0; 3];
        for (j, name) in ["z_t", "phi_m", "w_m"].into_iter().enumerate() {
            x[j] = self.input_at(j, t_k);
            if x[j].is_nan() || x[j].abs() > INPUT_LIMIT {
                return Err(RunError::InputRange {
                    name,
                    value: x[j],
                    allowed: "|value| <= 1e9; the sample is refused and the controller keeps \
                        its last state",
                });
            }
        }
        let p = &self.params;
        let lead_per_rad = p.lead / TAU;
        let (z_ref, v_ref, _) = self.profile.at(t_k);
        let z_fb = match p.feedback {
            Feedback::FullClosed => x[0],
            Feedback::SemiClosed => lead_per_rad * x[1],
        };
        let e = z_ref - z_fb;
        let w_ref = (p.k_ff * v_ref + p.Kv * e) / lead_per_rad;
        let ew = w_ref - x[2];
        let v = p.K_pv * ew + self.snap.integral;
        let i_cmd = v.clamp(-p.i_max, p.i_max);
        let di = p.K_iv * p.Ts * ew;
        let pushing_out = (v > p.i_max && di > 0.0) || (v < -p.i_max && di < 0.0);
        let integral = if pushing_out {
            self.snap.integral
        } else {
            self.snap.integral + di
        };
        if !(integral.is_finite() && w_ref.is_finite() && i_cmd.is_finite()) {
            return Err(RunError::NonFiniteValue {
                name: "velocity loop",
                value: integral,
                t: t_k,
            });
        }
        let s = &mut self.snap;
        s.i_cmd = i_cmd;
        s.integral = integral;
        s.reference = [z_ref, v_ref];
        s.feedback = [z_fb, e];
        s.w_ref = w_ref;
        Ok(())
    }

    /// Current command held since the last sample (A).
    pub fn i_cmd(&self) -> f64 {
        self.snap.i_cmd
    }

    /// Following error of the last sample, z_ref − z_fb (m).
    pub fn following_error(&self) -> f64 {
        self.snap.feedback[1]
    }

    /// The evolving part of the run.
    pub fn snapshot(&self) -> AxisSnapshot {
        self.snap
    }

    /// Replaces the evolving part of the run by one taken earlier (same parameters).
    pub fn restore(&mut self, snap: AxisSnapshot) {
        self.snap = snap;
    }

    /// An output or calculated parameter.
    pub fn output_value(&self, o: AxisOut) -> f64 {
        let (s, pr) = (&self.snap, &self.profile);
        match o {
            AxisOut::TAcc => pr.t_acc,
            AxisOut::TMoveEnd => pr.start + pr.duration(),
            AxisOut::VPeak => pr.v_peak,
            AxisOut::ICmd => s.i_cmd,
            AxisOut::ZRef => s.reference[0],
            AxisOut::VRef => s.reference[1],
            AxisOut::ZFb => s.feedback[0],
            AxisOut::EPos => s.feedback[1],
            AxisOut::WRef => s.w_ref,
        }
    }
}

/// An output or calculated parameter of the axis controller.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AxisOut {
    /// Duration of the acceleration (s).
    TAcc,
    /// End time of the move (s).
    TMoveEnd,
    /// Peak speed of the move (m/s).
    VPeak,
    /// Current command (A).
    ICmd,
    /// Reference position (m).
    ZRef,
    /// Reference velocity (m/s).
    VRef,
    /// Position feedback (m).
    ZFb,
    /// Following error (m).
    EPos,
    /// Motor speed reference (rad/s).
    WRef,
}
