//! The controller's FMI face: its variable table (parameter rows from the declarations of
//! [`ControllerParams`]), units, documentation and the [`FmuModel`] implementation of
//! [`Controller`].

use crate::companions::controller::{
    Controller, ControllerInput, ControllerOut, ControllerParams, ControllerSnapshot, SineFitSums,
};
use crate::face::{companion_face, input_of, set_input_or_tunable};
use crate::fmi::model::{FmuModel, ModelInfo};
use crate::fmi::state::{Reader, StateError, Writer};
use crate::fmi::variables::{base, si, variable, Access, Kind, Unit, Value};
use crate::model::ParamError;

companion_face!(
    /// The controller as the registry names it: the physics' [`Controller`] with its FMI face (a
    /// wrapper, because the FMI trait and the model live in different crates).
    ControllerFmu(Controller),
    ControllerVar = Variable<ControllerParams, ControllerOut>
);

set_input_or_tunable!(Controller);

input_of!(ControllerInput);

/// The inputs in table order (`Access::Input(j)` is `INPUTS[j]`).
const INPUTS: [ControllerInput; 2] = [ControllerInput::Setpoint, ControllerInput::Measurement];

use crate::fmi::variables::Causality::{Input as In, Output as Out};
use crate::fmi::variables::Variability::{Continuous as Cont, Discrete as Disc};

/// The controller's inputs and outputs (its parameter rows come from the declarations). Units
/// are those of the force loop the controller ships for: command in V, measurement in N; the
/// law itself is unit-free, so another loop just reads the gains in its own units.
#[rustfmt::skip]
const OTHERS: &[ControllerVar] = &[
    variable("setpoint", 20, In, Cont, Some("N"), None, "setpoint (mode 1), in the measurement's unit: N for the force loop", Access::Input(0)),
    variable("measurement", 21, In, Cont, Some("N"), None, "measured signal: the force sensor (N) in the rig", Access::Input(1)),
    variable("u", 30, Out, Disc, Some("V"), None, "command, held between samples", Access::Output(Kind::Real, ControllerOut::U)),
    variable("amplitude_measured", 31, Out, Disc, Some("N"), None, "measured amplitude over the last reference period (mode 2)",
        Access::Output(Kind::Real, ControllerOut::AmplitudeMeasured)),
    variable("amplitude_command", 32, Out, Disc, Some("V"), None, "amplitude of the reference sine (mode 2)",
        Access::Output(Kind::Real, ControllerOut::AmplitudeCommand)),
];

/// Every unit of the controller's variables.
pub const UNITS: &[Unit] = &[
    si::S,
    si::V,
    si::N,
    Unit {
        name: "V/N",
        base: base(0, 1, -1, -1, 0),
        display: &[],
    },
    Unit {
        name: "V/(N.s)",
        base: base(0, 1, -2, -1, 0),
        display: &[],
    },
    Unit {
        name: "V.s/N",
        base: base(0, 1, 0, -1, 0),
        display: &[],
    },
    Unit {
        name: "Hz",
        base: base(0, 0, -1, 0, 0),
        display: &[],
    },
];

const DOCUMENTATION: &str = include_str!("doc/controller.html");

pub use crate::companions::controller::INPUT_LIMIT;

/// Work budget of one `fmi2DoStep`: controller samples (about 0.1 µs each on the 2-core build
/// machine under load, so at most about 0.1 s per call; 100 s of simulated time at the default
/// Ts of 0.1 ms).
pub const SAMPLES_PER_CALL: u64 = 1_000_000;

impl FmuModel for ControllerFmu {
    type Params = ControllerParams;
    type Output = ControllerOut;

    const INFO: ModelInfo = ModelInfo {
        identifier: "Controller",
        description: "Discrete PID controller with anti-windup and output limits, and a sine-amplitude mode for force-controlled sine tests",
        summary: "Discrete PID controller with anti-windup, output limits and a sine-amplitude mode",
        units: UNITS,
        default_experiment: [0.0, 0.4, 1e-4],
        max_output_derivative_order: 0,
        warnings: "warnings (none are issued by this model)",
        limits: &[],
        documentation: DOCUMENTATION,
    };
    const N_INPUTS: usize = 2;
    // Model Exchange without continuous states: the samples are time events.
    const MODEL_EXCHANGE: bool = true;

    fn variables() -> &'static [ControllerVar] {
        &VARIABLES
    }

    fn validate(params: &ControllerParams) -> Result<(), ParamError> {
        params.validate()
    }

    fn instantiate(params: &ControllerParams, t_start: f64) -> Result<Self, String> {
        Controller::new(params.clone(), t_start)
            .map(ControllerFmu)
            .map_err(|e| e.to_string())
    }

    fn time(&self) -> f64 {
        Controller::time(self)
    }

    fn set_input(&mut self, i: usize, value: f64) {
        Controller::set_input(self, INPUTS[i], value)
    }

    /// Inputs are refused beyond |value| = [`INPUT_LIMIT`].
    fn check_input(i: usize, value: f64) -> Result<(), String> {
        crate::face::check_input_range(["setpoint", "measurement"][i], value, INPUT_LIMIT)
    }

    fn set_input_rate(&mut self, i: usize, rate: f64) {
        Controller::set_input_rate(self, INPUTS[i], rate)
    }

    crate::face::sampled_time_events!(Controller, SAMPLES_PER_CALL);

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
        let s = self.snapshot();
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
        let content = |m: String| StateError::Content(m);
        let mut c = Controller::new(params.clone(), snap.t0).map_err(|e| content(e.to_string()))?;
        if snap.time < snap.t0 {
            return Err(content(format!(
                "time {} s is before the start of the sample grid {} s",
                snap.time, snap.t0
            )));
        }
        // The sample counters must agree with the time: next_sample is the number of samples
        // before `time`, the fit window starts at or before it.
        c.restore(ControllerSnapshot {
            next_sample: 0,
            ..snap
        });
        let expected = c.samples_until(snap.time);
        if snap.next_sample != expected || snap.window_start > snap.next_sample {
            return Err(content(format!(
                "sample counters next = {}, window start = {} do not fit time {} s \
                 ({expected} samples before it)",
                snap.next_sample, snap.window_start, snap.time
            )));
        }
        if let Some(t) = snap.input_times.iter().find(|&&t| t > snap.time) {
            return Err(content(format!(
                "an input was set at t = {t} s, after the run's time {} s",
                snap.time
            )));
        }
        let p = c.params();
        if snap.next_sample > 0 && !(p.u_min..=p.u_max).contains(&snap.u) {
            return Err(content(format!(
                "command u = {} is outside [u_min, u_max] = [{}, {}]",
                snap.u, p.u_min, p.u_max
            )));
        }
        c.restore(snap);
        Ok(ControllerFmu(c))
    }
}
