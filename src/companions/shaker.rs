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

use super::{
    check, find_var, Causality, CompanionVar, Initial, VarAccessError, VarType, Variability,
};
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
        let v = find_var(VARIABLES, vr)?;
        Some(match v.name {
            "Bl" => self.Bl,
            "R" => self.R,
            "L" => self.L,
            "m_a" => self.m_a,
            "f_susp" => self.f_susp,
            "zeta_susp" => self.zeta_susp,
            "k_stinger" => self.k_stinger,
            "c_stinger" => self.c_stinger,
            "z_ref" => self.z_ref,
            "i_max" => self.i_max,
            "x_max" => self.x_max,
            "step_size" => self.step_size,
            "i_start" => self.i_start,
            "x_a_start" => self.x_a_start,
            "v_a_start" => self.v_a_start,
            _ => return None,
        })
    }

    /// Sets the parameter with value reference `vr` (before initialisation). The value is
    /// checked as a whole by [`validate`](Self::validate) later, apart from finiteness now.
    pub fn set(&mut self, vr: u32, value: f64) -> Result<(), VarAccessError> {
        let v = find_var(VARIABLES, vr).ok_or(VarAccessError::Unknown(vr))?;
        check(v.name, value, true, "finite")?;
        let field = match v.name {
            "Bl" => &mut self.Bl,
            "R" => &mut self.R,
            "L" => &mut self.L,
            "m_a" => &mut self.m_a,
            "f_susp" => &mut self.f_susp,
            "zeta_susp" => &mut self.zeta_susp,
            "k_stinger" => &mut self.k_stinger,
            "c_stinger" => &mut self.c_stinger,
            "z_ref" => &mut self.z_ref,
            "i_max" => &mut self.i_max,
            "x_max" => &mut self.x_max,
            "step_size" => &mut self.step_size,
            "i_start" => &mut self.i_start,
            "x_a_start" => &mut self.x_a_start,
            "v_a_start" => &mut self.v_a_start,
            name => return Err(VarAccessError::NotSettable(name)),
        };
        *field = value;
        Ok(())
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
        if let Some(v) = self.params.get(vr) {
            return Some(v);
        }
        let d = &self.derived;
        Some(match find_var(VARIABLES, vr)?.name {
            "k_susp" => d.k_susp,
            "c_susp" => d.c_susp,
            "tau_e" => d.tau_e,
            "f_loaded" => d.f_loaded,
            "u" => self.input_now(ShakerInput::U),
            "z_load" => self.input_now(ShakerInput::ZLoad),
            "v_load" => self.input_now(ShakerInput::VLoad),
            "i" => self.current(),
            "x_a" => self.x_a(),
            "v_a" => self.v_a(),
            "F" => self.force(),
            "P_el" => self.power_in(),
            _ => return None,
        })
    }

    /// Sets an input by value reference (the shaker has no tunable parameters). NaN and
    /// infinite values are refused, leaving the input unchanged.
    pub fn set(&mut self, vr: u32, value: f64) -> Result<(), VarAccessError> {
        let v = find_var(VARIABLES, vr).ok_or(VarAccessError::Unknown(vr))?;
        let input = match v.name {
            "u" => ShakerInput::U,
            "z_load" => ShakerInput::ZLoad,
            "v_load" => ShakerInput::VLoad,
            name => return Err(VarAccessError::NotSettable(name)),
        };
        check(v.name, value, true, "finite")?;
        self.set_input(input, value);
        Ok(())
    }

    /// The input index for `fmi2SetRealInputDerivatives` by value reference.
    pub fn input_of(vr: u32) -> Option<ShakerInput> {
        match find_var(VARIABLES, vr)?.name {
            "u" => Some(ShakerInput::U),
            "z_load" => Some(ShakerInput::ZLoad),
            "v_load" => Some(ShakerInput::VLoad),
            _ => None,
        }
    }
}

const fn param(
    name: &'static str,
    vr: u32,
    start: f64,
    unit: &'static str,
    description: &'static str,
) -> CompanionVar {
    CompanionVar {
        name,
        vr,
        ty: VarType::Real,
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        initial: Some(Initial::Exact),
        start: Some(start),
        unit,
        description,
    }
}

const fn calculated(
    name: &'static str,
    vr: u32,
    unit: &'static str,
    description: &'static str,
) -> CompanionVar {
    CompanionVar {
        name,
        vr,
        ty: VarType::Real,
        causality: Causality::CalculatedParameter,
        variability: Variability::Fixed,
        initial: Some(Initial::Calculated),
        start: None,
        unit,
        description,
    }
}

const fn input(
    name: &'static str,
    vr: u32,
    unit: &'static str,
    description: &'static str,
) -> CompanionVar {
    CompanionVar {
        name,
        vr,
        ty: VarType::Real,
        causality: Causality::Input,
        variability: Variability::Continuous,
        initial: None,
        start: Some(0.0),
        unit,
        description,
    }
}

const fn output(
    name: &'static str,
    vr: u32,
    unit: &'static str,
    description: &'static str,
) -> CompanionVar {
    CompanionVar {
        name,
        vr,
        ty: VarType::Real,
        causality: Causality::Output,
        variability: Variability::Continuous,
        initial: Some(Initial::Calculated),
        start: None,
        unit,
        description,
    }
}

/// The shaker's FMI variables: the single source of truth for names, value references,
/// causality, start values (= [`ShakerParams::default`]), units and descriptions.
pub const VARIABLES: &[CompanionVar] = &[
    param(
        "Bl",
        0,
        13.0,
        "N/A",
        "force constant (also the back-EMF constant, V·s/m)",
    ),
    param("R", 1, 0.6, "Ohm", "coil resistance"),
    param("L", 2, 3e-4, "H", "coil inductance"),
    param(
        "m_a",
        3,
        1.2,
        "kg",
        "moving mass: armature, table and force sensor",
    ),
    param(
        "f_susp",
        4,
        20.0,
        "Hz",
        "suspension resonance of the free armature",
    ),
    param(
        "zeta_susp",
        5,
        0.1,
        "1",
        "mechanical damping ratio of the suspension",
    ),
    param(
        "k_stinger",
        6,
        1e6,
        "N/m",
        "axial stiffness of stinger and force sensor",
    ),
    param(
        "c_stinger",
        7,
        10.0,
        "N.s/m",
        "damping of stinger and force sensor",
    ),
    param(
        "z_ref",
        8,
        0.0,
        "m",
        "screw position at which the stinger is unstretched",
    ),
    param("i_max", 9, 30.0, "A", "rated coil current (warning limit)"),
    param(
        "x_max",
        10,
        7.5e-3,
        "m",
        "armature stroke limit (warning limit)",
    ),
    param(
        "step_size",
        11,
        1e-5,
        "s",
        "RK4 step inside a communication step",
    ),
    param("i_start", 12, 0.0, "A", "initial coil current"),
    param("x_a_start", 13, 0.0, "m", "initial armature displacement"),
    param("v_a_start", 14, 0.0, "m/s", "initial armature velocity"),
    calculated("k_susp", 20, "N/m", "suspension stiffness m_a·(2π·f_susp)²"),
    calculated(
        "c_susp",
        21,
        "N.s/m",
        "suspension damping 2·zeta_susp·sqrt(k_susp·m_a)",
    ),
    calculated("tau_e", 22, "s", "electrical time constant L/R"),
    calculated(
        "f_loaded",
        23,
        "Hz",
        "armature resonance on suspension and stinger, screw held",
    ),
    input("u", 30, "V", "coil voltage (amplifier output)"),
    input(
        "z_load",
        31,
        "m",
        "axial position of the screw (ball screw output z)",
    ),
    input(
        "v_load",
        32,
        "m/s",
        "axial velocity of the screw (ball screw output v_z)",
    ),
    output("i", 40, "A", "coil current"),
    output("x_a", 41, "m", "armature displacement"),
    output("v_a", 42, "m/s", "armature velocity"),
    output(
        "F",
        43,
        "N",
        "force on the screw along +z (force sensor reading)",
    ),
    output("P_el", 44, "W", "electrical power into the coil u·i"),
];
