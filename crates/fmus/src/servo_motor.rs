//! The servo motor's FMI face: its variable table (parameter rows from the declarations of
//! [`ServoMotorParams`]), units, documentation and the [`FmuModel`] implementation of
//! [`ServoMotor`].

use crate::companions::servo_motor::{
    ServoMotor, ServoMotorInput, ServoMotorOut, ServoMotorParams, ServoMotorSnapshot, INPUT_LIMIT,
};
use crate::face::{companion_face, set_input_or_tunable};
use crate::fmi::model::{FmuModel, ModelInfo};
use crate::fmi::state::{Reader, StateError, Writer};
use crate::fmi::variables::{self as v, base, si, variable, Access, Kind, Unit, Value};
use crate::fmi::StepError;
use crate::model::ParamError;
use ballscrew_physics::error::RunError;
use std::sync::LazyLock;

companion_face!(
    /// The servo motor as the registry names it: the physics' [`ServoMotor`] with its FMI face (a
    /// wrapper, because the FMI trait and the model live in different crates).
    ServoMotorFmu(ServoMotor),
    ServoMotorVar = Variable<ServoMotorParams, ServoMotorOut>
);

set_input_or_tunable!(ServoMotor);

/// The inputs in table order (`Access::Input(j)` is `INPUTS[j]`).
const INPUTS: [ServoMotorInput; 2] = [ServoMotorInput::ICmd, ServoMotorInput::WM];

use crate::fmi::variables::Causality::{
    CalculatedParameter as Calc, Input as In, Local, Output as Out,
};
use crate::fmi::variables::Variability::{Continuous as Cont, Discrete as Disc, Fixed};

const fn real(o: ServoMotorOut) -> Access<ServoMotorParams, ServoMotorOut> {
    Access::Output(Kind::Real, o)
}

/// The motor's inputs, outputs and calculated parameters (its parameter rows come from the
/// declarations).
#[rustfmt::skip]
const OTHERS: &[ServoMotorVar] = &[
    variable("tau_e", 20, Calc, Fixed, Some("s"), Some("ms"), "electrical time constant L/R", real(ServoMotorOut::TauE)),
    variable("f_c", 21, Calc, Fixed, Some("Hz"), None, "crossover of the current loop K_p/(2 pi L): its bandwidth when K_i/K_p = R/L", real(ServoMotorOut::FC)),
    variable("T_max", 22, Calc, Fixed, Some("N.m"), None, "torque limit k_t i_max", real(ServoMotorOut::TMax)),
    variable("i_cmd", 30, In, Cont, Some("A"), None, "current command (from the velocity loop), limited to +-i_max", Access::Input(0)),
    variable("w_m", 31, In, Cont, Some("rad/s"), Some("rpm"), "rotor speed (from the drive train, BallScrewDrive's w_m)", Access::Input(1)),
    variable("T_m", 40, Out, Cont, Some("N.m"), None, "motor torque k_t i on the rotor (to BallScrewDrive's T_m)", real(ServoMotorOut::TM)),
    variable("i", 41, Out, Cont, Some("A"), None, "current of the torque-producing axis", real(ServoMotorOut::I)),
    variable("u", 42, Out, Disc, Some("V"), None, "voltage applied by the inverter, held between samples", real(ServoMotorOut::U)),
    variable("P_el", 43, Out, Cont, Some("W"), None, "electrical power u i", real(ServoMotorOut::PEl)),
    // Model Exchange: the derivative of the state i.
    variable("der(i)", 44, Local, Cont, Some("A/s"), None, "time derivative of i", real(ServoMotorOut::DerI)),
];

/// Value references of the Model Exchange state i and of its derivative.
static ME_REFS: LazyLock<Vec<(u32, u32)>> =
    LazyLock::new(|| vec![(v::vr_of(&VARIABLES, "i"), v::vr_of(&VARIABLES, "der(i)"))]);

/// Every unit of the motor's variables.
pub const UNITS: &[Unit] = &[
    Unit {
        name: "N.m/A",
        base: base(1, 2, -2, -1, 0),
        display: &[],
    },
    Unit {
        name: "V.s/rad",
        base: base(1, 2, -2, -1, -1),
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
    si::V,
    Unit {
        name: "A",
        base: base(0, 0, 0, 1, 0),
        display: &[],
    },
    Unit {
        name: "V/A",
        base: base(1, 2, -3, -2, 0),
        display: &[],
    },
    Unit {
        name: "V/(A.s)",
        base: base(1, 2, -4, -2, 0),
        display: &[],
    },
    Unit {
        name: "s",
        base: base(0, 0, 1, 0, 0),
        display: &[("ms", 1e3), ("us", 1e6)],
    },
    Unit {
        name: "rad/s",
        base: base(0, 0, -1, 0, 1),
        display: &[("rpm", 9.549296585513721)],
    },
    Unit {
        name: "Hz",
        base: base(0, 0, -1, 0, 0),
        display: &[],
    },
    Unit {
        name: "N.m",
        base: base(1, 2, -2, 0, 0),
        display: &[],
    },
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
];

const DOCUMENTATION: &str = include_str!("doc/servo_motor.html");

/// Work budget of one `fmi2DoStep`: current-loop samples (well under 0.1 µs each, so at most
/// about 0.1 s per call; 62.5 s of simulated time at the default Ts).
pub const SAMPLES_PER_CALL: u64 = 1_000_000;

impl FmuModel for ServoMotorFmu {
    type Params = ServoMotorParams;
    type Output = ServoMotorOut;

    const INFO: ModelInfo = ModelInfo {
        identifier: "ServoMotor",
        description: "Permanent-magnet servo motor (torque-producing axis: RL with back-EMF) with the drive's sampled PI current loop, voltage and current limits",
        summary: "PM servo motor with its current loop: current command and rotor speed in; torque, current and voltage out",
        units: UNITS,
        default_experiment: [0.0, 0.05, 6.25e-5],
        max_output_derivative_order: 1,
        warnings: "warnings: rotor speed above w_max",
        limits: &["|w_m| > w_max"],
        documentation: DOCUMENTATION,
    };
    const N_INPUTS: usize = 2;
    const N_STATES: usize = 1;
    // One continuous state, and the current loop's samples as time events.
    const MODEL_EXCHANGE: bool = true;

    fn variables() -> &'static [ServoMotorVar] {
        &VARIABLES
    }

    fn validate(params: &ServoMotorParams) -> Result<(), ParamError> {
        params.validate()
    }

    fn instantiate(params: &ServoMotorParams, t_start: f64) -> Result<Self, String> {
        ServoMotor::new(params.clone(), t_start)
            .map(ServoMotorFmu)
            .map_err(|e| e.to_string())
    }

    fn time(&self) -> f64 {
        ServoMotor::time(self)
    }

    fn set_input(&mut self, i: usize, value: f64) {
        ServoMotor::set_input(self, INPUTS[i], value)
    }

    /// Inputs are refused beyond |value| = [`INPUT_LIMIT`].
    fn check_input(i: usize, value: f64) -> Result<(), String> {
        crate::face::check_input_range(["i_cmd", "w_m"][i], value, INPUT_LIMIT)
    }

    fn set_input_rate(&mut self, i: usize, rate: f64) {
        ServoMotor::set_input_rate(self, INPUTS[i], rate)
    }

    /// Refuses a step of more than [`SAMPLES_PER_CALL`] samples before any work.
    fn do_step(&mut self, t_end: f64) -> Result<(), StepError> {
        self.advance_within(t_end, SAMPLES_PER_CALL)
            .map_err(crate::step_error)
    }

    fn output(&mut self, o: ServoMotorOut) -> Value {
        Value::Real(self.output_value(o))
    }

    fn output_derivative(&mut self, o: ServoMotorOut) -> Option<f64> {
        ServoMotor::output_derivative(self, o)
    }

    fn set_tunables(&mut self, params: &ServoMotorParams) -> Result<(), ParamError> {
        self.retune(params)
    }

    fn limit_exceeded(&mut self, p: &ServoMotorParams, _k: usize) -> Option<String> {
        let w = self.input_now(ServoMotorInput::WM);
        (w.abs() > p.w_max).then(|| {
            format!(
                "rotor speed w_m = {:.1} rpm exceeds w_max = {:.1} rpm",
                w * 9.549296585513721,
                p.w_max * 9.549296585513721
            )
        })
    }

    fn write_run(&self, w: &mut Writer) {
        let s = self.snapshot();
        w.f64(s.time);
        w.f64(s.t0);
        w.u64(s.next_sample);
        w.f64(s.i);
        w.f64(s.integral);
        w.f64(s.u);
        w.f64(s.u_pending);
        w.f64s(&s.inputs);
        w.f64s(&s.input_rates);
        w.f64s(&s.input_times);
    }

    fn read_run(params: &ServoMotorParams, r: &mut Reader) -> Result<Self, StateError> {
        let snap = ServoMotorSnapshot {
            time: r.finite("time")?,
            t0: r.finite("start time of the sample grid")?,
            next_sample: r.u64()?,
            i: r.finite("current")?,
            integral: r.finite("integral term")?,
            u: r.finite("voltage")?,
            u_pending: r.finite("pending voltage")?,
            inputs: r.finites("input")?,
            input_rates: r.finites("input derivative")?,
            input_times: r.finites("input time")?,
        };
        let content = |m: String| StateError::Content(m);
        let mut m = ServoMotor::new(params.clone(), snap.t0).map_err(|e| content(e.to_string()))?;
        if snap.time < snap.t0 {
            return Err(content(format!(
                "time {} s is before the start of the sample grid {} s",
                snap.time, snap.t0
            )));
        }
        m.restore(ServoMotorSnapshot {
            next_sample: 0,
            ..snap
        });
        let expected = m.samples_until(snap.time);
        // Co-simulation runs the samples before `time`; Model Exchange may also have run the
        // one at `time`.
        if snap.next_sample != expected && snap.next_sample != expected + 1 {
            return Err(content(format!(
                "sample counter {} does not fit time {} s ({expected} samples before it)",
                snap.next_sample, snap.time
            )));
        }
        if let Some(t) = snap.input_times.iter().find(|&&t| t > snap.time) {
            return Err(content(format!(
                "an input was set at t = {t} s, after the run's time {} s",
                snap.time
            )));
        }
        let p = m.params();
        for (name, u) in [("voltage", snap.u), ("pending voltage", snap.u_pending)] {
            if u.abs() > p.u_max {
                return Err(content(format!(
                    "{name} {u} V is beyond the voltage limit u_max = {} V",
                    p.u_max
                )));
            }
        }
        m.restore(snap);
        Ok(ServoMotorFmu(m))
    }

    fn state_refs() -> &'static [(u32, u32)] {
        &ME_REFS
    }

    /// L·di/dt = u − R·i − k_e·w_m (u is held between samples: not a continuous input).
    fn derivative_dependencies(_k: usize) -> (Vec<usize>, Vec<usize>) {
        (vec![0], vec![1])
    }

    fn output_state_dependencies(name: &str) -> Vec<usize> {
        match name {
            "T_m" | "i" | "P_el" => vec![0],
            _ => Vec::new(),
        }
    }

    fn me_states(&self, x: &mut [f64]) {
        x[0] = self.current();
    }

    /// The nominal current: the peak current `i_max`.
    fn me_nominals(&self, x: &mut [f64]) {
        x[0] = self.params().i_max;
    }

    fn me_set_states(&mut self, x: &[f64]) -> Result<(), String> {
        if !x[0].is_finite() {
            return Err(format!("the current i = {} is not finite", x[0]));
        }
        self.set_current(x[0]);
        Ok(())
    }

    fn me_set_time(&mut self, t: f64) {
        self.set_clock(t)
    }

    /// The current-loop samples due now, within the same budget as one `fmi2DoStep`.
    fn me_time_event(&mut self) -> Result<bool, String> {
        let time = ServoMotor::time(self);
        match self.run_due_samples(SAMPLES_PER_CALL) {
            Ok(n) => Ok(n > 0),
            Err(RunError::Solver(crate::solver::SolverError::Budget { needed, budget, .. })) => Err(format!(
                "the time {time} s is {needed:.3e} samples past the last one run, more than {budget} \
                 per event update: stop at each time event (nextEventTime); nothing was run"
            )),
            Err(e) => Err(e.to_string()),
        }
    }

    fn me_next_time_event(&self) -> Option<f64> {
        Some(self.next_sample_time())
    }

    fn me_derivatives(&mut self, dx: &mut [f64]) -> Result<(), String> {
        let d = self.current_rate();
        if !d.is_finite() {
            return Err(format!(
                "di/dt = {d} is not finite at i = {}",
                self.current()
            ));
        }
        dx[0] = d;
        Ok(())
    }

    fn me_jacobian(&mut self) -> Option<(Vec<f64>, Vec<f64>)> {
        let p = self.params();
        Some((vec![-p.R / p.L], vec![0.0, -p.k_e / p.L]))
    }

    fn output_partials(&mut self, o: ServoMotorOut) -> Option<(Vec<f64>, Vec<f64>)> {
        let p = self.params();
        Some(match o {
            ServoMotorOut::TM => (vec![p.k_t], vec![0.0; 2]),
            ServoMotorOut::I => (vec![1.0], vec![0.0; 2]),
            ServoMotorOut::PEl => (vec![self.voltage()], vec![0.0; 2]),
            ServoMotorOut::DerI => (vec![-p.R / p.L], vec![0.0, -p.k_e / p.L]),
            _ => return None,
        })
    }
}
