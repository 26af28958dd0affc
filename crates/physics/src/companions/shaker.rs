//! An electrodynamic shaker (modal exciter) driving the screw through a stinger, as on the
//! paper's rig (Section 4: a Sinocera JZK-50 exciter with a piezoelectric force sensor on the
//! screw's axis).
//!
//! # Equations
//! The coil is an RL circuit with back-EMF; the armature (coil, table, sensor) is one mass on the
//! suspension spring and damper; the stinger plus force sensor is a spring-damper between the
//! armature and the screw, whose axial position `z_load` and velocity `v_load` are inputs:
//!
//! ```text
//!   L·di/dt     = u − R·i − Bl·v_a
//!   m_a·dv_a/dt = Bl·i − k_susp·x_a − c_susp·v_a − F
//!   dx_a/dt     = v_a
//!   F           = k_stinger·(x_a − (z_load − z_ref)) + c_stinger·(v_a − v_load)
//! ```
//!
//! `F` is the force the stinger pushes the screw with along +z (the force sensor's reading), so
//! the coupling is two-way: shaker `F` → ball screw `F_z`; ball screw `z`, `v_z` → `z_load`,
//! `v_load`. The power amplifier is an ideal voltage source: `u` is the coil voltage.
//!
//! Energy: with P_el = u·i, d/dt(½L·i² + ½m_a·v_a² + ½k_susp·x_a²) = P_el − R·i² − c_susp·v_a² −
//! F·v_a, and F·v_a = d/dt(½k_stinger·δ²) + c_stinger·(v_a − v_load)² + F·v_load when the
//! inputs are consistent (dz_load/dt = v_load).
//!
//! # Defaults
//! Sinocera does not publish a datasheet we could find for the JZK-50; by the naming of the
//! Chinese exciter series of the same kind (JZQ-5 = 50 N … JZQ-50 = 500 N; JMJ-50 = 500 N) it is
//! a 500 N class exciter. The defaults are catalogue values of that class: force constant
//! ≥ 13 N/A, coil resistance 0.6 Ω, 30 A rated current, ±7.5 mm stroke (Jiangsu Baoying JZQ-50),
//! moving mass 1.2 kg (JMJ-50), suspension ("zero-order") resonance near 20 Hz (JZQ-20B: 22 Hz).
//! Not published, so chosen: inductance 0.3 mH (τ_e = L/R = 0.5 ms, a typical low-impedance
//! moving coil), suspension damping ratio 0.1 (the mechanical part only; with a voltage source
//! the back-EMF adds Bl²/R = 282 N·s/m, far more), stinger 1e6 N/m and 10 N·s/m (a thin steel
//! stinger, ≈ 2 mm × 100 mm, in series with a much stiffer piezo force sensor). The stinger
//! is what makes the coupling weak enough for an explicit co-simulation at 1e-4 s: its
//! stiffness is 1/500 of the screw's axial contact stiffness.

use super::check;
use crate::error::RunError;
use crate::model::decl::{check_ranges, Range};
use crate::model::ParamError;
use crate::solver::{OdeSystem, Rk4};
use std::f64::consts::TAU;

/// Number of states: coil current i, armature displacement x_a and velocity v_a.
pub const N_SHAKER: usize = 3;

crate::declare_params! {
    /// Parameters of the shaker. Field names are the FMI variable names.
    pub struct ShakerParams;
    real Bl: f64 = 13.0, vr 0, "N/A", "", Fixed, Range::left_open(0.0, 1e4), "force constant (also the back-EMF constant, V·s/m)";
    real R: f64 = 0.6, vr 1, "Ohm", "", Fixed, Range::closed(1e-3, 1e4), "coil resistance";
    real L: f64 = 3e-4, vr 2, "H", "", Fixed, Range::closed(1e-7, 10.0), "coil inductance";
    real m_a: f64 = 1.2, vr 3, "kg", "", Fixed, Range::closed(1e-3, 1e4), "moving mass: armature, table and force sensor";
    real f_susp: f64 = 20.0, vr 4, "Hz", "", Fixed, Range::left_open(0.0, 1e5), "suspension resonance of the free armature";
    real zeta_susp: f64 = 0.1, vr 5, "", "", Fixed, Range::closed(0.0, 100.0), "mechanical damping ratio of the suspension";
    real k_stinger: f64 = 1e6, vr 6, "N/m", "", Fixed, Range::closed(0.0, 1e12), "axial stiffness of stinger and force sensor";
    real c_stinger: f64 = 10.0, vr 7, "N.s/m", "", Fixed, Range::closed(0.0, 1e9), "damping of stinger and force sensor";
    real z_ref: f64 = 0.0, vr 8, "m", "", Fixed, Range::closed(-10.0, 10.0), "screw position at which the stinger is unstretched";
    real i_max: f64 = 30.0, vr 9, "A", "", Fixed, Range::left_open(0.0, 1e5), "rated coil current (warning limit)";
    real x_max: f64 = 7.5e-3, vr 10, "m", "", Fixed, Range::left_open(0.0, 10.0), "armature stroke limit (warning limit)";
    real step_size: f64 = 1e-5, vr 11, "s", "", Fixed, Range::closed(1e-9, 1.0), "RK4 step inside a communication step";
    real i_start: f64 = 0.0, vr 12, "A", "", Fixed, Range::closed(-1e5, 1e5), "initial coil current";
    real x_a_start: f64 = 0.0, vr 13, "m", "", Fixed, Range::closed(-10.0, 10.0), "initial armature displacement";
    real v_a_start: f64 = 0.0, vr 14, "m/s", "", Fixed, Range::closed(-1e3, 1e3), "initial armature velocity";
}

/// Quantities computed from the parameters (FMI calculated parameters).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShakerDerived {
    /// Suspension stiffness m_a·(2π·f_susp)² (N/m).
    pub k_susp: f64,
    /// Suspension damping 2·zeta_susp·sqrt(k_susp·m_a) (N·s/m).
    pub c_susp: f64,
    /// Electrical time constant L/R (s).
    pub tau_e: f64,
    /// Undamped resonance of the armature on suspension and stinger with the screw held,
    /// sqrt((k_susp + k_stinger)/m_a)/2π (Hz).
    pub f_loaded: f64,
}

impl ShakerParams {
    /// Checks every parameter against its declared range, then the step against the
    /// fastest rate; the first invalid one is returned.
    pub fn validate(&self) -> Result<(), ParamError> {
        check_ranges(Self::DECLS, self)?;
        // RK4 is explicit: keep |λ|·h well inside its stability region (|λh| < 2.78) for the
        // fastest rate of the held-screw system, so a bad parameter set fails here and not as
        // a blow-up in the middle of a co-simulation.
        let d = self.derived();
        let fastest = (1.0 / d.tau_e)
            .max(TAU * d.f_loaded)
            .max((d.c_susp + self.c_stinger + self.Bl * self.Bl / self.R) / self.m_a);
        check(
            "step_size",
            self.step_size,
            self.step_size * fastest <= 1.0,
            "<= 1 / (fastest rate of the shaker: R/L, 2π·f_loaded, total damping / m_a)",
        )?;
        Ok(())
    }

    /// The calculated parameters.
    pub fn derived(&self) -> ShakerDerived {
        let k_susp = self.m_a * (TAU * self.f_susp).powi(2);
        ShakerDerived {
            k_susp,
            c_susp: 2.0 * self.zeta_susp * (k_susp * self.m_a).sqrt(),
            tau_e: self.L / self.R,
            f_loaded: ((k_susp + self.k_stinger) / self.m_a).sqrt() / TAU,
        }
    }
}

/// The shaker's inputs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ShakerInput {
    /// Coil voltage `u` (V).
    U = 0,
    /// Axial position of the screw `z_load` (m).
    ZLoad = 1,
    /// Axial velocity of the screw `v_load` (m/s).
    VLoad = 2,
}

/// Everything that evolves during a run: enough to restore a run exactly.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShakerSnapshot {
    /// Current time (s).
    pub time: f64,
    /// State [i (A), x_a (m), v_a (m/s)].
    pub state: [f64; N_SHAKER],
    /// Inputs u, z_load, v_load as last set.
    pub inputs: [f64; 3],
    /// Their time derivatives: input j is `inputs[j] + input_rates[j]·(t − input_times[j])`.
    pub input_rates: [f64; 3],
    /// When each input was last set (s).
    pub input_times: [f64; 3],
}

/// A limit of the real exciter that the run has gone past (the model itself stays linear).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ShakerLimit {
    /// |i| above `i_max`: the value (A).
    Current(f64),
    /// |x_a| above `x_max`: the value (m).
    Stroke(f64),
}

/// A shaker being integrated in time.
#[derive(Clone, Debug, PartialEq)]
pub struct Shaker {
    params: ShakerParams,
    derived: ShakerDerived,
    snap: ShakerSnapshot,
}

/// The shaker with its inputs extrapolated to first order over one span.
struct Driven<'a> {
    p: &'a ShakerParams,
    d: &'a ShakerDerived,
    s: &'a ShakerSnapshot,
}

impl Driven<'_> {
    #[inline]
    fn input(&self, j: usize, t: f64) -> f64 {
        self.s.inputs[j] + self.s.input_rates[j] * (t - self.s.input_times[j])
    }
}

#[inline]
fn stinger_force(p: &ShakerParams, x_a: f64, v_a: f64, z: f64, v: f64) -> f64 {
    p.k_stinger * (x_a - (z - p.z_ref)) + p.c_stinger * (v_a - v)
}

impl OdeSystem<N_SHAKER> for Driven<'_> {
    #[inline]
    fn rhs(&self, t: f64, y: &[f64; N_SHAKER], dy: &mut [f64; N_SHAKER]) {
        let (p, d) = (self.p, self.d);
        let [i, x_a, v_a] = *y;
        let u = self.input(0, t);
        let f = stinger_force(p, x_a, v_a, self.input(1, t), self.input(2, t));
        dy[0] = (u - p.R * i - p.Bl * v_a) / p.L;
        dy[1] = v_a;
        dy[2] = (p.Bl * i - d.k_susp * x_a - d.c_susp * v_a - f) / p.m_a;
    }
}

impl Shaker {
    /// A shaker at `t0` in its start state with zero inputs; the parameters are validated.
    pub fn new(params: ShakerParams, t0: f64) -> Result<Self, ParamError> {
        params.validate()?;
        check("start time", t0, true, "finite")?;
        let derived = params.derived();
        let snap = ShakerSnapshot {
            time: t0,
            state: [params.i_start, params.x_a_start, params.v_a_start],
            inputs: [0.0; 3],
            input_rates: [0.0; 3],
            input_times: [t0; 3],
        };
        Ok(Shaker {
            params,
            derived,
            snap,
        })
    }

    /// The parameters.
    pub fn params(&self) -> &ShakerParams {
        &self.params
    }

    /// The calculated parameters.
    pub fn derived(&self) -> &ShakerDerived {
        &self.derived
    }

    /// Current time (s).
    pub fn time(&self) -> f64 {
        self.snap.time
    }

    /// State [i (A), x_a (m), v_a (m/s)].
    pub fn state(&self) -> &[f64; N_SHAKER] {
        &self.snap.state
    }

    /// Sets an input at the current time; its derivative is reset to 0 (zero-order hold).
    pub fn set_input(&mut self, input: ShakerInput, value: f64) {
        let j = input as usize;
        self.snap.inputs[j] = value;
        self.snap.input_rates[j] = 0.0;
        self.snap.input_times[j] = self.snap.time;
    }

    /// Sets an input's time derivative from the current time on (first-order hold, as
    /// `fmi2SetRealInputDerivatives`).
    pub fn set_input_rate(&mut self, input: ShakerInput, rate: f64) {
        let j = input as usize;
        self.snap.inputs[j] = self.input_now(input);
        self.snap.input_rates[j] = rate;
        self.snap.input_times[j] = self.snap.time;
    }

    /// An input extrapolated to the current time.
    pub fn input_now(&self, input: ShakerInput) -> f64 {
        let j = input as usize;
        self.snap.inputs[j] + self.snap.input_rates[j] * (self.snap.time - self.snap.input_times[j])
    }

    /// Integrates to exactly `t_end` with RK4, inputs held (or extrapolated with their rates).
    /// On error nothing changes.
    pub fn advance(&mut self, t_end: f64) -> Result<(), RunError> {
        let t0 = self.snap.time;
        let mut y = self.snap.state;
        let system = Driven {
            p: &self.params,
            d: &self.derived,
            s: &self.snap,
        };
        Rk4 {
            max_step: self.params.step_size,
        }
        .integrate(&system, t0, t_end, &mut y)?;
        let before = self.snap;
        self.snap.state = y;
        self.snap.time = t_end;
        // The state is finite (the solver checks it); the outputs computed from it and the
        // inputs must be too, else the step is refused.
        let outputs = [
            ("F", self.force()),
            ("P_el", self.power_in()),
            ("u", self.input_now(ShakerInput::U)),
            ("z_load", self.input_now(ShakerInput::ZLoad)),
            ("v_load", self.input_now(ShakerInput::VLoad)),
        ];
        if let Some(&(name, value)) = outputs.iter().find(|(_, v)| !v.is_finite()) {
            self.snap = before;
            return Err(RunError::NonFiniteValue {
                name,
                value,
                t: t_end,
            });
        }
        Ok(())
    }

    /// Coil current i (A).
    pub fn current(&self) -> f64 {
        self.snap.state[0]
    }

    /// Armature displacement x_a (m).
    pub fn x_a(&self) -> f64 {
        self.snap.state[1]
    }

    /// Armature velocity v_a (m/s).
    pub fn v_a(&self) -> f64 {
        self.snap.state[2]
    }

    /// Force on the screw along +z, the force sensor's reading (N).
    pub fn force(&self) -> f64 {
        stinger_force(
            &self.params,
            self.x_a(),
            self.v_a(),
            self.input_now(ShakerInput::ZLoad),
            self.input_now(ShakerInput::VLoad),
        )
    }

    /// Electrical power into the coil u·i (W).
    pub fn power_in(&self) -> f64 {
        self.input_now(ShakerInput::U) * self.current()
    }

    /// Energy stored in inductance, armature, suspension and stinger (J).
    pub fn stored_energy(&self) -> f64 {
        let p = &self.params;
        let [i, x_a, v_a] = self.snap.state;
        let stretch = x_a - (self.input_now(ShakerInput::ZLoad) - p.z_ref);
        0.5 * (p.L * i * i
            + p.m_a * v_a * v_a
            + self.derived.k_susp * x_a * x_a
            + p.k_stinger * stretch * stretch)
    }

    /// The first rated limit exceeded at the current time, if any.
    pub fn limit_exceeded(&self) -> Option<ShakerLimit> {
        if self.current().abs() > self.params.i_max {
            Some(ShakerLimit::Current(self.current()))
        } else if self.x_a().abs() > self.params.x_max {
            Some(ShakerLimit::Stroke(self.x_a()))
        } else {
            None
        }
    }

    /// The evolving part of the run.
    pub fn snapshot(&self) -> ShakerSnapshot {
        self.snap
    }

    /// Replaces the evolving part of the run by one taken earlier (same parameters).
    pub fn restore(&mut self, snap: ShakerSnapshot) {
        self.snap = snap;
    }

    /// An output or calculated parameter.
    pub fn output_value(&self, o: ShakerOut) -> f64 {
        let d = &self.derived;
        match o {
            ShakerOut::KSusp => d.k_susp,
            ShakerOut::CSusp => d.c_susp,
            ShakerOut::TauE => d.tau_e,
            ShakerOut::FLoaded => d.f_loaded,
            ShakerOut::I => self.current(),
            ShakerOut::XA => self.x_a(),
            ShakerOut::VA => self.v_a(),
            ShakerOut::F => self.force(),
            ShakerOut::PEl => self.power_in(),
            ShakerOut::Der(k) => self.state_derivative()[k],
        }
    }

    /// d/dt of the state [i, x_a, v_a] now, inputs extrapolated with their rates.
    pub fn state_derivative(&self) -> [f64; N_SHAKER] {
        let system = Driven {
            p: &self.params,
            d: &self.derived,
            s: &self.snap,
        };
        let mut dy = [0.0; N_SHAKER];
        system.rhs(self.snap.time, &self.snap.state, &mut dy);
        dy
    }

    /// Sets the time and the state (Model Exchange: the host integrates them).
    pub fn set_time_and_state(&mut self, time: f64, state: [f64; N_SHAKER]) {
        self.snap.time = time;
        self.snap.state = state;
    }

    /// Time derivative of an output now (inputs extrapolated with their rates); `None` for
    /// the calculated parameters.
    pub fn output_derivative(&self, o: ShakerOut) -> Option<f64> {
        let system = Driven {
            p: &self.params,
            d: &self.derived,
            s: &self.snap,
        };
        let mut dy = [0.0; N_SHAKER];
        system.rhs(self.snap.time, &self.snap.state, &mut dy);
        let rate = |input: ShakerInput| self.snap.input_rates[input as usize];
        let p = &self.params;
        Some(match o {
            ShakerOut::I => dy[0],
            ShakerOut::XA => dy[1],
            ShakerOut::VA => dy[2],
            ShakerOut::F => {
                p.k_stinger * (dy[1] - rate(ShakerInput::ZLoad))
                    + p.c_stinger * (dy[2] - rate(ShakerInput::VLoad))
            }
            ShakerOut::PEl => {
                rate(ShakerInput::U) * self.current() + self.input_now(ShakerInput::U) * dy[0]
            }
            _ => return None,
        })
    }
}

/// An output or calculated parameter of the shaker.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ShakerOut {
    /// Suspension stiffness (N/m).
    KSusp,
    /// Suspension damping (N·s/m).
    CSusp,
    /// Electrical time constant (s).
    TauE,
    /// Loaded armature resonance (Hz).
    FLoaded,
    /// Coil current (A).
    I,
    /// Armature displacement (m).
    XA,
    /// Armature velocity (m/s).
    VA,
    /// Stinger force on the screw (N).
    F,
    /// Electrical power (W).
    PEl,
    /// The time derivative of state k (0 i, 1 x_a, 2 v_a), for Model Exchange.
    Der(usize),
}
