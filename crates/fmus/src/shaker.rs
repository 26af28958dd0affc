//! The shaker's FMI face: its variable table (parameter rows from the declarations of
//! [`ShakerParams`]), units, documentation and the [`FmuModel`] implementation of [`Shaker`].

use crate::companions::shaker::{Shaker, ShakerInput, ShakerOut, ShakerParams, ShakerSnapshot};
use crate::companions::VarAccessError;
use crate::face::{companion_face, input_of};
use crate::fmi::model::{FmuModel, ModelInfo};
use crate::fmi::state::{Reader, StateError, Writer};
use crate::fmi::variables::{self as v, base, si, variable, Access, Kind, Unit, Value};
use crate::fmi::StepError;
use crate::model::ParamError;
use ballscrew_physics::error::RunError;
use std::sync::LazyLock;

companion_face!(
    /// The shaker as the registry names it: the physics' [`Shaker`] with its FMI face (a
    /// wrapper, because the FMI trait and the model live in different crates).
    ShakerFmu(Shaker),
    ShakerVar = Variable<ShakerParams, ShakerOut>
);

/// Sets an input of `s` by value reference (the shaker has no tunable parameters). NaN and
/// infinite values are refused, leaving the input unchanged.
pub fn set(s: &mut Shaker, vr: u32, value: f64) -> Result<(), VarAccessError> {
    let var = v::find(&VARIABLES, vr).ok_or(VarAccessError::Unknown(vr.to_string()))?;
    let Access::Input(j) = var.access else {
        return Err(VarAccessError::NotSettable(var.name));
    };
    crate::companions::check(var.name, value, true, "finite")?;
    s.set_input(INPUTS[j], value);
    Ok(())
}

input_of!(ShakerInput);

/// The inputs in table order (`Access::Input(j)` is `INPUTS[j]`).
const INPUTS: [ShakerInput; 3] = [ShakerInput::U, ShakerInput::ZLoad, ShakerInput::VLoad];

use crate::fmi::variables::Causality::{CalculatedParameter, Input, Output};
use crate::fmi::variables::Variability::{Continuous, Fixed};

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
const OTHERS: &[ShakerVar] = &[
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
    // Model Exchange: the derivatives of the states i, x_a, v_a.
    local("der(i)", 45, "A/s", "time derivative of i", 0),
    local("der(x_a)", 46, "m/s", "time derivative of x_a", 1),
    local("der(v_a)", 47, "m/s2", "time derivative of v_a", 2),
];

const fn local(
    name: &'static str,
    vr: u32,
    unit: &'static str,
    description: &'static str,
    k: usize,
) -> ShakerVar {
    variable(
        name,
        vr,
        crate::fmi::variables::Causality::Local,
        Continuous,
        Some(unit),
        None,
        description,
        Access::Output(Kind::Real, ShakerOut::Der(k)),
    )
}

/// Value references of the Model Exchange states i, x_a, v_a and of their derivatives,
/// looked up by name.
static ME_REFS: LazyLock<Vec<(u32, u32)>> = LazyLock::new(|| {
    ["i", "x_a", "v_a"]
        .iter()
        .map(|n| {
            (
                v::vr_of(&VARIABLES, n),
                v::vr_of(&VARIABLES, &format!("der({n})")),
            )
        })
        .collect()
});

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
    Unit {
        name: "A/s",
        base: base(0, 0, -1, 1, 0),
        display: &[],
    },
    Unit {
        name: "m/s2",
        base: base(0, 1, -2, 0, 0),
        display: &[],
    },
];

const DOCUMENTATION: &str = include_str!("doc/shaker.html");

/// The inputs' physical ranges (symmetric, |value| <= limit): coil voltage 1e5 V, screw
/// position 10 m (as `z_ref`), screw velocity 1e3 m/s. Inside them every output is finite.
pub const INPUT_RANGES: [(&str, f64); 3] = [("u", 1e5), ("z_load", 10.0), ("v_load", 1e3)];

/// Work budget of one `fmi2DoStep`: RK4 steps (about 0.14 µs each on the 2-core build
/// machine under load, so at most about 0.14 s per call; 10 s of simulated time at the default
/// step of 10 µs).
pub const RK4_STEPS_PER_CALL: u64 = 1_000_000;

impl FmuModel for ShakerFmu {
    type Params = ShakerParams;
    type Output = ShakerOut;

    const INFO: ModelInfo = ModelInfo {
        identifier: "Shaker",
        description: "Electrodynamic shaker (RL coil with back-EMF, armature on a suspension, stinger to the load)",
        summary: "Electrodynamic shaker: voltage in; coil current, armature motion and the force on the load out",
        units: UNITS,
        default_experiment: [0.0, 0.4, 1e-4],
        max_output_derivative_order: 1,
        warnings: "warnings: coil current above i_max, armature stroke above x_max",
        limits: &["|i| > i_max", "|x_a| > x_max"],
        documentation: DOCUMENTATION,
    };
    const N_INPUTS: usize = 3;

    fn variables() -> &'static [ShakerVar] {
        &VARIABLES
    }

    fn validate(params: &ShakerParams) -> Result<(), ParamError> {
        params.validate()
    }

    fn instantiate(params: &ShakerParams, t_start: f64) -> Result<Self, String> {
        Shaker::new(params.clone(), t_start)
            .map(ShakerFmu)
            .map_err(|e| e.to_string())
    }

    fn time(&self) -> f64 {
        Shaker::time(self)
    }

    fn set_input(&mut self, i: usize, value: f64) {
        Shaker::set_input(self, INPUTS[i], value)
    }

    /// The physical ranges of the inputs, [`INPUT_RANGES`].
    fn check_input(i: usize, value: f64) -> Result<(), String> {
        let (name, limit) = INPUT_RANGES[i];
        if value.is_finite() && value.abs() <= limit {
            Ok(())
        } else {
            Err(format!(
                "input `{name}` = {value:e} is outside its range [-{limit:e}, {limit:e}]"
            ))
        }
    }

    fn set_input_rate(&mut self, i: usize, rate: f64) {
        Shaker::set_input_rate(self, INPUTS[i], rate)
    }

    /// Refuses a step of more than [`RK4_STEPS_PER_CALL`] RK4 steps before any work.
    fn do_step(&mut self, t_end: f64) -> Result<(), StepError> {
        // Inputs outside their ranges are refused here too (the instance layer may not check).
        for (j, &(name, limit)) in INPUT_RANGES.iter().enumerate() {
            let value = self.input_now(INPUTS[j]);
            if value.is_nan() || value.abs() > limit {
                return Err(crate::step_error(RunError::InputRange {
                    name,
                    value,
                    allowed: "see the input ranges of the documentation: |u| <= 1e5 V, \
                        |z_load| <= 10 m, |v_load| <= 1e3 m/s",
                }));
            }
        }
        crate::solver::Rk4 {
            max_step: self.params().step_size,
        }
        .check_budget(self.time(), t_end, RK4_STEPS_PER_CALL)?;
        self.advance(t_end).map_err(crate::step_error)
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

    fn output_dependencies(name: &str) -> &'static [&'static str] {
        match name {
            "F" => &["z_load", "v_load"],
            "P_el" => &["u"],
            _ => &[],
        }
    }

    fn write_run(&self, w: &mut Writer) {
        let s = self.snapshot();
        w.f64(s.time);
        w.f64s(&s.state);
        w.f64s(&s.inputs);
        w.f64s(&s.input_rates);
        w.f64s(&s.input_times);
    }

    const N_STATES: usize = 3;

    fn state_refs() -> &'static [(u32, u32)] {
        &ME_REFS
    }

    /// L·di/dt = u − R·i − Bl·v_a; dx_a/dt = v_a; m_a·dv_a/dt = Bl·i − k_susp·x_a −
    /// c_susp·v_a − F(x_a, v_a, z_load, v_load).
    fn derivative_dependencies(k: usize) -> (Vec<usize>, Vec<usize>) {
        match k {
            0 => (vec![0, 2], vec![0]),
            1 => (vec![2], Vec::new()),
            _ => (vec![0, 1, 2], vec![1, 2]),
        }
    }

    fn output_state_dependencies(name: &str) -> Vec<usize> {
        match name {
            "i" | "P_el" => vec![0],
            "x_a" => vec![1],
            "v_a" => vec![2],
            "F" => vec![1, 2],
            _ => Vec::new(),
        }
    }

    fn me_states(&self, x: &mut [f64]) {
        x.copy_from_slice(self.state());
    }

    /// Nominal magnitudes: i_n = 1 V / R (the current of a 1 V drive), x_n = Bl·i_n /
    /// (k_susp + k_stinger) (the static armature stroke for it, screw held), v_n =
    /// x_n·2π·f_loaded (that stroke at the loaded resonance).
    fn me_nominals(&self, x: &mut [f64]) {
        let (p, d) = (self.params(), self.derived());
        let i_n = 1.0 / p.R;
        let x_n = p.Bl * i_n / (d.k_susp + p.k_stinger);
        // A nominal is a positive scale for the host's error control: where the formula
        // underflows or overflows (Bl near its open lower bound), 1 in the state's unit.
        let scale = |v: f64| if v.is_normal() && v > 0.0 { v } else { 1.0 };
        x.copy_from_slice(&[
            scale(i_n),
            scale(x_n),
            scale(x_n * std::f64::consts::TAU * d.f_loaded),
        ]);
    }

    fn me_set_states(&mut self, x: &[f64]) -> Result<(), String> {
        self.0
            .set_time_and_state(Shaker::time(&self.0), [x[0], x[1], x[2]]);
        Ok(())
    }

    fn me_set_time(&mut self, t: f64) {
        let state = *self.state();
        self.set_time_and_state(t, state);
    }

    fn me_derivatives(&mut self, dx: &mut [f64]) -> Result<(), String> {
        dx.copy_from_slice(&self.state_derivative());
        Ok(())
    }

    fn me_jacobian(&mut self) -> Option<(Vec<f64>, Vec<f64>)> {
        let (p, d) = (self.params(), self.derived());
        let (k, c) = (d.k_susp + p.k_stinger, d.c_susp + p.c_stinger);
        let a = vec![
            -p.R / p.L,
            0.0,
            -p.Bl / p.L,
            0.0,
            0.0,
            1.0,
            p.Bl / p.m_a,
            -k / p.m_a,
            -c / p.m_a,
        ];
        let b = vec![
            1.0 / p.L,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            p.k_stinger / p.m_a,
            p.c_stinger / p.m_a,
        ];
        Some((a, b))
    }

    fn output_partials(&mut self, o: ShakerOut) -> Option<(Vec<f64>, Vec<f64>)> {
        let p = self.params();
        let (ks, cs) = (p.k_stinger, p.c_stinger);
        Some(match o {
            ShakerOut::I => (vec![1.0, 0.0, 0.0], vec![0.0; 3]),
            ShakerOut::XA => (vec![0.0, 1.0, 0.0], vec![0.0; 3]),
            ShakerOut::VA => (vec![0.0, 0.0, 1.0], vec![0.0; 3]),
            ShakerOut::F => (vec![0.0, ks, cs], vec![0.0, -ks, -cs]),
            ShakerOut::PEl => (
                vec![self.input_now(ShakerInput::U), 0.0, 0.0],
                vec![self.current(), 0.0, 0.0],
            ),
            ShakerOut::Der(k) => {
                let (a, b) = self.me_jacobian()?;
                (a[3 * k..3 * k + 3].to_vec(), b[3 * k..3 * k + 3].to_vec())
            }
            _ => return None,
        })
    }

    fn read_run(params: &ShakerParams, r: &mut Reader) -> Result<Self, StateError> {
        let snap = ShakerSnapshot {
            time: r.finite("time")?,
            state: r.finites("state")?,
            inputs: r.finites("input")?,
            input_rates: r.finites("input derivative")?,
            input_times: r.finites("input time")?,
        };
        if let Some(t) = snap.input_times.iter().find(|&&t| t > snap.time) {
            return Err(StateError::Content(format!(
                "an input was set at t = {t} s, after the run's time {} s",
                snap.time
            )));
        }
        let mut shaker = Shaker::new(params.clone(), snap.time)
            .map_err(|e| StateError::Content(e.to_string()))?;
        shaker.restore(snap);
        for (name, o) in [("F", ShakerOut::F), ("P_el", ShakerOut::PEl)] {
            let v = shaker.output_value(o);
            if !v.is_finite() {
                return Err(StateError::Content(format!(
                    "output {name} = {v} is not finite"
                )));
            }
        }
        Ok(ShakerFmu(shaker))
    }
}
