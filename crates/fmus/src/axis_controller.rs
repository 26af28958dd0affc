//! The axis controller's FMI face: its variable table (parameter rows from the declarations of
//! [`AxisParams`]), units, documentation and the [`FmuModel`] implementation of
//! [`FeedAxisController`].

use crate::companions::axis::{
    AxisInput, AxisOut, AxisParams, AxisSnapshot, FeedAxisController, INPUT_LIMIT,
};
use crate::face::{companion_face, set_input_or_tunable};
use crate::fmi::model::{FmuModel, ModelInfo};
use crate::fmi::state::{Reader, StateError, Writer};
use crate::fmi::variables::{base, si, variable, Access, Kind, Unit, Value};
use crate::model::ParamError;

companion_face!(
    /// The axis controller as the registry names it: the physics' [`FeedAxisController`] with its FMI face (a
    /// wrapper, because the FMI trait and the model live in different crates).
    FeedAxisControllerFmu(FeedAxisController),
    AxisVar = Variable<AxisParams, AxisOut>
);

set_input_or_tunable!(FeedAxisController);

/// The inputs in table order (`Access::Input(j)` is `INPUTS[j]`).
const INPUTS: [AxisInput; 3] = [AxisInput::ZT, AxisInput::PhiM, AxisInput::WM];

use crate::fmi::variables::Causality::{CalculatedParameter as Calc, Input as In, Output as Out};
use crate::fmi::variables::Variability::{Continuous as Cont, Discrete as Disc, Fixed};

const fn real(o: AxisOut) -> Access<AxisParams, AxisOut> {
    Access::Output(Kind::Real, o)
}

/// The controller's inputs, outputs and calculated parameters.
#[rustfmt::skip]
const OTHERS: &[AxisVar] = &[
    variable("t_acc", 20, Calc, Fixed, Some("s"), Some("ms"), "duration of the acceleration (and of the deceleration) of the move", real(AxisOut::TAcc)),
    variable("t_move_end", 21, Calc, Fixed, Some("s"), None, "end time of the move's profile", real(AxisOut::TMoveEnd)),
    variable("v_peak", 22, Calc, Fixed, Some("m/s"), None, "peak speed of the move (v_max, or less for a triangular profile)", real(AxisOut::VPeak)),
    variable("z_t", 30, In, Cont, Some("m"), Some("mm"), "table position from the linear scale (BallScrewDrive's z_t)", Access::Input(0)),
    variable("phi_m", 31, In, Cont, Some("rad"), None, "motor angle from the encoder (BallScrewDrive's phi_m)", Access::Input(1)),
    variable("w_m", 32, In, Cont, Some("rad/s"), Some("rpm"), "motor speed (BallScrewDrive's w_m)", Access::Input(2)),
    variable("i_cmd", 40, Out, Disc, Some("A"), None, "current command to the motor's current loop, held between samples", real(AxisOut::ICmd)),
    variable("z_ref", 41, Out, Disc, Some("m"), Some("mm"), "reference position of the profile at the last sample", real(AxisOut::ZRef)),
    variable("v_ref", 42, Out, Disc, Some("m/s"), None, "reference velocity of the profile at the last sample", real(AxisOut::VRef)),
    variable("z_fb", 43, Out, Disc, Some("m"), Some("mm"), "position feedback at the last sample: z_t (full-closed) or p phi_m (semi-closed)", real(AxisOut::ZFb)),
    variable("e_pos", 44, Out, Disc, Some("m"), Some("um"), "following error z_ref - z_fb at the last sample", real(AxisOut::EPos)),
    variable("w_ref", 45, Out, Disc, Some("rad/s"), Some("rpm"), "motor speed reference of the position loop at the last sample", real(AxisOut::WRef)),
];

/// Every unit of the controller's variables.
pub const UNITS: &[Unit] = &[
    si::M,
    si::M_PER_S,
    Unit {
        name: "m/s2",
        base: base(0, 1, -2, 0, 0),
        display: &[],
    },
    Unit {
        name: "s",
        base: base(0, 0, 1, 0, 0),
        display: &[("ms", 1e3), ("us", 1e6)],
    },
    Unit {
        name: "1/s",
        base: base(0, 0, -1, 0, 0),
        display: &[],
    },
    Unit {
        name: "A.s/rad",
        base: base(0, 0, 1, 1, -1),
        display: &[],
    },
    Unit {
        name: "A/rad",
        base: base(0, 0, 0, 1, -1),
        display: &[],
    },
    Unit {
        name: "A",
        base: base(0, 0, 0, 1, 0),
        display: &[],
    },
    Unit {
        name: "rad",
        base: base(0, 0, 0, 0, 1),
        display: &[("deg", 57.29577951308232)],
    },
    Unit {
        name: "rad/s",
        base: base(0, 0, -1, 0, 1),
        display: &[("rpm", 9.549296585513721)],
    },
];

const DOCUMENTATION: &str = include_str!("doc/axis_controller.html");

/// Work budget of one `fmi2DoStep`: controller samples (about 0.1 µs each, so at most about
/// 0.1 s per call; 125 s of simulated time at the default Ts).
pub const SAMPLES_PER_CALL: u64 = 1_000_000;

impl FmuModel for FeedAxisControllerFmu {
    type Params = AxisParams;
    type Output = AxisOut;

    const INFO: ModelInfo = ModelInfo {
        identifier: "FeedAxisController",
        description: "Position control of a feed axis: trapezoidal point-to-point move, position loop (P with velocity feed-forward) and velocity loop (PI with anti-windup), sampled, full- or semi-closed loop",
        summary: "Axis controller: move profile, position loop and velocity loop; table position, motor angle and speed in, current command out",
        units: UNITS,
        default_experiment: [0.0, 0.5, 6.25e-5],
        max_output_derivative_order: 0,
        warnings: "warnings (none are issued by this model)",
        limits: &[],
        documentation: DOCUMENTATION,
    };
    const N_INPUTS: usize = 3;
    // Model Exchange without continuous states: the samples are time events.
    const MODEL_EXCHANGE: bool = true;

    fn variables() -> &'static [AxisVar] {
        &VARIABLES
    }

    fn validate(params: &AxisParams) -> Result<(), ParamError> {
        params.validate()
    }

    fn instantiate(params: &AxisParams, t_start: f64) -> Result<Self, String> {
        FeedAxisController::new(params.clone(), t_start)
            .map(FeedAxisControllerFmu)
            .map_err(|e| e.to_string())
    }

    fn time(&self) -> f64 {
        FeedAxisController::time(self)
    }

    fn set_input(&mut self, i: usize, value: f64) {
        FeedAxisController::set_input(self, INPUTS[i], value)
    }

    /// Inputs are refused beyond |value| = [`INPUT_LIMIT`].
    fn check_input(i: usize, value: f64) -> Result<(), String> {
        crate::face::check_input_range(["z_t", "phi_m", "w_m"][i], value, INPUT_LIMIT)
    }

    fn set_input_rate(&mut self, i: usize, rate: f64) {
        FeedAxisController::set_input_rate(self, INPUTS[i], rate)
    }

    crate::face::sampled_time_events!(FeedAxisController, SAMPLES_PER_CALL);

    fn output(&mut self, o: AxisOut) -> Value {
        Value::Real(self.output_value(o))
    }

    fn output_derivative(&mut self, _o: AxisOut) -> Option<f64> {
        None
    }

    fn set_tunables(&mut self, params: &AxisParams) -> Result<(), ParamError> {
        self.retune(params)
    }

    fn limit_exceeded(&mut self, _p: &AxisParams, _k: usize) -> Option<String> {
        None
    }

    fn write_run(&self, w: &mut Writer) {
        let s = self.snapshot();
        w.f64(s.time);
        w.f64(s.t0);
        w.u64(s.next_sample);
        w.f64(s.i_cmd);
        w.f64(s.integral);
        w.f64s(&s.reference);
        w.f64s(&s.feedback);
        w.f64(s.w_ref);
        w.f64s(&s.inputs);
        w.f64s(&s.input_rates);
        w.f64s(&s.input_times);
    }

    fn read_run(params: &AxisParams, r: &mut Reader) -> Result<Self, StateError> {
        let snap = AxisSnapshot {
            time: r.finite("time")?,
            t0: r.finite("start time of the sample grid")?,
            next_sample: r.u64()?,
            i_cmd: r.finite("current command")?,
            integral: r.finite("integral term")?,
            reference: r.finites("reference")?,
            feedback: r.finites("feedback")?,
            w_ref: r.finite("speed reference")?,
            inputs: r.finites("input")?,
            input_rates: r.finites("input derivative")?,
            input_times: r.finites("input time")?,
        };
        let content = |m: String| StateError::Content(m);
        let mut c =
            FeedAxisController::new(params.clone(), snap.t0).map_err(|e| content(e.to_string()))?;
        if snap.time < snap.t0 {
            return Err(content(format!(
                "time {} s is before the start of the sample grid {} s",
                snap.time, snap.t0
            )));
        }
        c.restore(AxisSnapshot {
            next_sample: 0,
            ..snap
        });
        let expected = c.samples_until(snap.time);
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
        let i_max = c.params().i_max;
        if snap.i_cmd.abs() > i_max {
            return Err(content(format!(
                "current command {} A is beyond i_max = {i_max} A",
                snap.i_cmd
            )));
        }
        c.restore(snap);
        Ok(FeedAxisControllerFmu(c))
    }
}
