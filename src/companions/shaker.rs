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

use super::{check, find_var, param_get, param_set, VarAccessError};
use crate::fmi::model::{FmuModel, ModelInfo};
use crate::fmi::state::{Reader, StateError, Writer};
use crate::fmi::variables::{base, si, variable, Access, Kind, Unit, Value, Variable};
use crate::model::ParamError;
use crate::solver::{OdeSystem, Rk4, SolverError};
use std::f64::consts::TAU;

/// Number of states: coil current i, armature displacement x_a and velocity v_a.
pub const N_SHAKER: usize = 3;

/// Parameters of the shaker. Field names are the FMI variable names.
#[allow(non_snake_case)]
#[derive(Clone, Debug, PartialEq)]
pub struct ShakerParams {
    /// Force constant Bl (N/A, equally V·s/m for the back-EMF), default 13.
    pub Bl: f64,
    /// Coil resistance (Ω), default 0.6.
    pub R: f64,
    /// Coil inductance (H), default 3e-4.
    pub L: f64,
    /// Moving mass of the armature with table and force sensor (kg), default 1.2.
    pub m_a: f64,
    /// Suspension resonance of the free armature, sqrt(k_susp/m_a)/2π (Hz), default 20.
    pub f_susp: f64,
    /// Mechanical damping ratio of the suspension (1), default 0.1.
    pub zeta_susp: f64,
    /// Axial stiffness of stinger and force sensor in series (N/m), default 1e6.
    pub k_stinger: f64,
    /// Damping of stinger and force sensor (N·s/m), default 10.
    pub c_stinger: f64,
    /// Screw position at which the stinger is unstretched (m), default 0.
    pub z_ref: f64,
    /// Rated coil current, a warning limit (A), default 30.
    pub i_max: f64,
    /// Armature stroke limit, a warning limit (m), default 7.5e-3.
    pub x_max: f64,
    /// RK4 step (s), default 1e-5; the largest step ≤ this dividing the communication step.
    pub step_size: f64,
    /// Initial coil current (A), default 0.
    pub i_start: f64,
    /// Initial armature displacement (m), default 0.
    pub x_a_start: f64,
    /// Initial armature velocity (m/s), default 0.
    pub v_a_start: f64,
}

impl Default for ShakerParams {
    fn default() -> Self {
        ShakerParams {
            Bl: 13.0,
            R: 0.6,
            L: 3e-4,
            m_a: 1.2,
            f_susp: 20.0,
            zeta_susp: 0.1,
            k_stinger: 1e6,
            c_stinger: 10.0,
            z_ref: 0.0,
            i_max: 30.0,
            x_max: 7.5e-3,
            step_size: 1e-5,
            i_start: 0.0,
            x_a_start: 0.0,
            v_a_start: 0.0,
        }
    }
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
    /// Checks every parameter; the first invalid one is returned.
    pub fn validate(&self) -> Result<(), ParamError> {
        for (name, v) in [
            ("Bl", self.Bl),
            ("R", self.R),
            ("L", self.L),
            ("m_a", self.m_a),
            ("f_susp", self.f_susp),
            ("i_max", self.i_max),
            ("x_max", self.x_max),
            ("step_size", self.step_size),
        ] {
            check(name, v, v > 0.0, "finite and > 0")?;
        }
        for (name, v) in [
            ("zeta_susp", self.zeta_susp),
            ("k_stinger", self.k_stinger),
            ("c_stinger", self.c_stinger),
        ] {
            check(name, v, v >= 0.0, "finite and >= 0")?;
        }
        for (name, v) in [
            ("z_ref", self.z_ref),
            ("i_start", self.i_start),
            ("x_a_start", self.x_a_start),
            ("v_a_start", self.v_a_start),
        ] {
            check(name, v, true, "finite")?;
        }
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

    /// The parameter with value reference `vr`, if it is one.
    pub fn get(&self, vr: u32) -> Option<f64> {
        param_get(find_var(VARIABLES, vr)?, self)
    }

    /// Sets the parameter with value reference `vr` (before initialisation). The value is
    /// checked as a whole by [`validate`](Self::validate) later, apart from finiteness now.
    pub fn set(&mut self, vr: u32, value: f64) -> Result<(), VarAccessError> {
        param_set(
            find_var(VARIABLES, vr).ok_or(VarAccessError::Unknown(vr))?,
            self,
            value,
        )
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
    pub fn advance(&mut self, t_end: f64) -> Result<(), SolverError> {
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
        self.snap.state = y;
        self.snap.time = t_end;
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

    /// Any variable by value reference: parameters, calculated parameters, inputs, outputs.
    pub fn value(&self, vr: u32) -> Option<f64> {
        let var = find_var(VARIABLES, vr)?;
        if let Some(v) = param_get(var, &self.params) {
            return Some(v);
        }
        Some(match var.access {
            Access::Input(j) => self.input_now(INPUTS[j]),
            Access::Output(_, o) => self.output_value(o),
            _ => return None,
        })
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
        }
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

    /// Sets an input by value reference (the shaker has no tunable parameters). NaN and
    /// infinite values are refused, leaving the input unchanged.
    pub fn set(&mut self, vr: u32, value: f64) -> Result<(), VarAccessError> {
        let v = find_var(VARIABLES, vr).ok_or(VarAccessError::Unknown(vr))?;
        let Access::Input(j) = v.access else {
            return Err(VarAccessError::NotSettable(v.name));
        };
        check(v.name, value, true, "finite")?;
        self.set_input(INPUTS[j], value);
        Ok(())
    }

    /// The input for `fmi2SetRealInputDerivatives` by value reference.
    pub fn input_of(vr: u32) -> Option<ShakerInput> {
        match find_var(VARIABLES, vr)?.access {
            Access::Input(j) => Some(INPUTS[j]),
            _ => None,
        }
    }
}

/// The inputs in table order (`Access::Input(j)` is `INPUTS[j]`).
const INPUTS: [ShakerInput; 3] = [ShakerInput::U, ShakerInput::ZLoad, ShakerInput::VLoad];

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
}

/// A row of the shaker's table.
pub type ShakerVar = Variable<ShakerParams, ShakerOut>;

use crate::fmi::variables::Causality::{CalculatedParameter, Input, Output, Parameter};
use crate::fmi::variables::Variability::{Continuous, Fixed};

/// A fixed Real parameter stored in the `ShakerParams` field of the same name.
macro_rules! param {
    ($field:ident, $vr:expr, $unit:expr, $desc:expr) => {
        variable(
            stringify!($field),
            $vr,
            Parameter,
            Fixed,
            $unit,
            None,
            $desc,
            Access::Real(
                |p: &ShakerParams| p.$field,
                |p: &mut ShakerParams, v| p.$field = v,
            ),
        )
    };
}

const fn calculated(
    name: &'static str,
    vr: u32,
    unit: &'static str,
    description: &'static str,
    o: ShakerOut,
) -> ShakerVar {
    variable(
        name,
        vr,
        CalculatedParameter,
        Fixed,
        Some(unit),
        None,
        description,
        Access::Output(Kind::Real, o),
    )
}

const fn input(
    name: &'static str,
    vr: u32,
    unit: &'static str,
    description: &'static str,
    j: usize,
) -> ShakerVar {
    variable(
        name,
        vr,
        Input,
        Continuous,
        Some(unit),
        None,
        description,
        Access::Input(j),
    )
}

const fn output(
    name: &'static str,
    vr: u32,
    unit: &'static str,
    description: &'static str,
    o: ShakerOut,
) -> ShakerVar {
    variable(
        name,
        vr,
        Output,
        Continuous,
        Some(unit),
        None,
        description,
        Access::Output(Kind::Real, o),
    )
}

/// The shaker's FMI variables: the single source of truth for names, value references,
/// causality, start values (= [`ShakerParams::default`]), units and descriptions.
#[rustfmt::skip]
pub const VARIABLES: &[ShakerVar] = &[
    param!(Bl, 0, Some("N/A"), "force constant (also the back-EMF constant, V·s/m)"),
    param!(R, 1, Some("Ohm"), "coil resistance"),
    param!(L, 2, Some("H"), "coil inductance"),
    param!(m_a, 3, Some("kg"), "moving mass: armature, table and force sensor"),
    param!(f_susp, 4, Some("Hz"), "suspension resonance of the free armature"),
    param!(zeta_susp, 5, None, "mechanical damping ratio of the suspension"),
    param!(k_stinger, 6, Some("N/m"), "axial stiffness of stinger and force sensor"),
    param!(c_stinger, 7, Some("N.s/m"), "damping of stinger and force sensor"),
    param!(z_ref, 8, Some("m"), "screw position at which the stinger is unstretched"),
    param!(i_max, 9, Some("A"), "rated coil current (warning limit)"),
    param!(x_max, 10, Some("m"), "armature stroke limit (warning limit)"),
    param!(step_size, 11, Some("s"), "RK4 step inside a communication step"),
    param!(i_start, 12, Some("A"), "initial coil current"),
    param!(x_a_start, 13, Some("m"), "initial armature displacement"),
    param!(v_a_start, 14, Some("m/s"), "initial armature velocity"),
    calculated("k_susp", 20, "N/m", "suspension stiffness m_a·(2π·f_susp)²", ShakerOut::KSusp),
    calculated("c_susp", 21, "N.s/m", "suspension damping 2·zeta_susp·sqrt(k_susp·m_a)", ShakerOut::CSusp),
    calculated("tau_e", 22, "s", "electrical time constant L/R", ShakerOut::TauE),
    calculated("f_loaded", 23, "Hz", "armature resonance on suspension and stinger, screw held", ShakerOut::FLoaded),
    input("u", 30, "V", "coil voltage (amplifier output)", 0),
    input("z_load", 31, "m", "axial position of the screw (ball screw output z)", 1),
    input("v_load", 32, "m/s", "axial velocity of the screw (ball screw output v_z)", 2),
    output("i", 40, "A", "coil current", ShakerOut::I),
    output("x_a", 41, "m", "armature displacement", ShakerOut::XA),
    output("v_a", 42, "m/s", "armature velocity", ShakerOut::VA),
    output("F", 43, "N", "force on the screw along +z (force sensor reading)", ShakerOut::F),
    output("P_el", 44, "W", "electrical power into the coil u·i", ShakerOut::PEl),
];

/// Every unit of the shaker's variables.
pub const UNITS: &[Unit] = &[
    Unit {
        name: "N/A",
        base: base(1, 1, -2, -1, 0),
        display: &[],
    },
    Unit {
        name: "Ohm",
        base: base(1, 2, -3, -2, 0),
        display: &[],
    },
    Unit {
        name: "H",
        base: base(1, 2, -2, -2, 0),
        display: &[("mH", 1e3)],
    },
    si::KG,
    Unit {
        name: "Hz",
        base: base(0, 0, -1, 0, 0),
        display: &[],
    },
    Unit {
        name: "N/m",
        base: base(1, 0, -2, 0, 0),
        display: &[],
    },
    si::N_S_PER_M,
    si::M,
    Unit {
        name: "A",
        base: base(0, 0, 0, 1, 0),
        display: &[],
    },
    si::S,
    si::M_PER_S,
    si::V,
    si::N,
    Unit {
        name: "W",
        base: base(1, 2, -3, 0, 0),
        display: &[],
    },
];

const DOCUMENTATION: &str = r#"<h2>Model</h2>
<p>An electrodynamic exciter (modal shaker) of the 500 N class, as on the paper's rig (Section 4), pushing the
ball screw along its axis through a stinger and a force sensor. The power amplifier is an ideal voltage source:
<code>u</code> is the coil voltage.</p>
<pre>L di/dt       = u &minus; R i &minus; Bl v_a                    (coil: RL circuit with back-EMF)
m_a dv_a/dt   = Bl i &minus; k_susp x_a &minus; c_susp v_a &minus; F      (armature on its suspension)
dx_a/dt       = v_a
F             = k_stinger (x_a &minus; (z_load &minus; z_ref)) + c_stinger (v_a &minus; v_load)</pre>
<p>k_susp = m_a (2&pi; f_susp)&sup2;, c_susp = 2 zeta_susp &radic;(k_susp m_a). <code>F</code> is the force on the screw
along +z (the force sensor's reading). Coupling: <code>F</code> &rarr; ball screw <code>F_z</code>; ball screw
<code>z</code>, <code>v_z</code> &rarr; <code>z_load</code>, <code>v_load</code>.</p>

<h2>Co-simulation behaviour</h2>
<ul>
<li>Each fmi2DoStep integrates with RK4 (the largest step &le; <code>step_size</code> that divides the communication step);
inputs set with fmi2SetRealInputDerivatives are extrapolated linearly.</li>
<li><code>F</code> depends directly on the inputs <code>z_load</code>, <code>v_load</code>, and <code>P_el</code> on <code>u</code>
(declared in the ModelStructure): read them after setting the inputs.</li>
<li>Output derivatives (order 1) from the equations.</li>
<li>The FMU state can be saved, restored and serialized.</li>
</ul>

<h2>Limits</h2>
<ul>
<li>The model is linear; a warning is logged once per run when |i| first exceeds <code>i_max</code> (rated current),
and once when |x_a| first exceeds <code>x_max</code> (stroke).</li>
</ul>

"#;

impl FmuModel for Shaker {
    type Params = ShakerParams;
    type Output = ShakerOut;

    const INFO: ModelInfo = ModelInfo {
        identifier: "Shaker",
        description: "Electrodynamic shaker (RL coil with back-EMF, armature on a suspension, stinger to the load)",
        summary: "Electrodynamic shaker: voltage in; coil current, armature motion and the force on the load out",
        units: UNITS,
        default_experiment: [0.0, 0.1, 1e-4],
        max_output_derivative_order: 1,
        warnings: "warnings: coil current above i_max, armature stroke above x_max",
        limits: &["|i| > i_max", "|x_a| > x_max"],
        documentation: DOCUMENTATION,
    };
    const N_INPUTS: usize = 3;

    fn variables() -> &'static [ShakerVar] {
        VARIABLES
    }

    fn validate(params: &ShakerParams) -> Result<(), ParamError> {
        params.validate()
    }

    fn instantiate(params: &ShakerParams, t_start: f64) -> Result<Self, String> {
        Shaker::new(params.clone(), t_start).map_err(|e| e.to_string())
    }

    fn time(&self) -> f64 {
        Shaker::time(self)
    }

    fn set_input(&mut self, i: usize, value: f64) {
        Shaker::set_input(self, INPUTS[i], value)
    }

    fn set_input_rate(&mut self, i: usize, rate: f64) {
        Shaker::set_input_rate(self, INPUTS[i], rate)
    }

    fn do_step(&mut self, t_end: f64) -> Result<(), SolverError> {
        self.advance(t_end)
    }

    fn output(&mut self, o: ShakerOut) -> Value {
        Value::Real(self.output_value(o))
    }

    fn output_derivative(&mut self, o: ShakerOut) -> Option<f64> {
        Shaker::output_derivative(self, o)
    }

    fn set_tunables(&mut self, _params: &ShakerParams) -> Result<(), ParamError> {
        Ok(()) // no tunable parameters
    }

    fn limit_exceeded(&mut self, p: &ShakerParams, k: usize) -> Option<String> {
        match k {
            0 => (self.current().abs() > p.i_max).then(|| {
                format!(
                    "coil current i = {:.4} A exceeds i_max = {} A",
                    self.current(),
                    p.i_max
                )
            }),
            _ => (self.x_a().abs() > p.x_max).then(|| {
                format!(
                    "armature stroke x_a = {:.4e} m exceeds x_max = {:.4e} m",
                    self.x_a(),
                    p.x_max
                )
            }),
        }
    }

    fn output_dependencies(vr: u32) -> &'static [u32] {
        match vr {
            43 => &[31, 32], // F: z_load, v_load
            44 => &[30],     // P_el: u
            _ => &[],
        }
    }

    fn write_run(&self, w: &mut Writer) {
        let s = &self.snap;
        w.f64(s.time);
        w.f64s(&s.state);
        w.f64s(&s.inputs);
        w.f64s(&s.input_rates);
        w.f64s(&s.input_times);
    }

    fn read_run(params: &ShakerParams, r: &mut Reader) -> Result<Self, StateError> {
        let snap = ShakerSnapshot {
            time: r.finite("time")?,
            state: r.finites("state")?,
            inputs: r.finites("input")?,
            input_rates: r.finites("input derivative")?,
            input_times: r.finites("input time")?,
        };
        let mut shaker = Shaker::new(params.clone(), snap.time)
            .map_err(|e| StateError::Content(e.to_string()))?;
        shaker.restore(snap);
        Ok(shaker)
    }
}
