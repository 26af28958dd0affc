//! The pieces the models' FMI faces share, written once: the wrapper that gives a companion
//! model of the physics its FMI face (the FMI trait and the models live in different crates),
//! its variable table built from the parameter declarations, reading and setting by value
//! reference, the inputs by value reference, the range check of an input (every model), the
//! time events of a sampled controller, and the finiteness check of a run's values (the ball
//! screw, the feed drive).

/// The wrapper `$fmu` around the physics' `$model` (with `Deref` to it), the table `VARIABLES`
/// (the face's rows `OTHERS` and one row per declaration of `$params`), the row type `$row`
/// and `value`, any variable of a model by value reference. The face defines `OTHERS` and
/// `INPUTS` (its inputs in table order: `Access::Input(j)` is `INPUTS[j]`).
macro_rules! companion_face {
    ($(#[$doc:meta])* $fmu:ident($model:ident), $row:ident = Variable<$params:ty, $out:ty>) => {
        $(#[$doc])*
        #[derive(Clone, Debug)]
        pub struct $fmu(pub $model);

        impl std::ops::Deref for $fmu {
            type Target = $model;
            fn deref(&self) -> &$model {
                &self.0
            }
        }

        impl std::ops::DerefMut for $fmu {
            fn deref_mut(&mut self) -> &mut $model {
                &mut self.0
            }
        }

        /// A row of the model's table.
        pub type $row = $crate::fmi::variables::Variable<$params, $out>;

        /// Every FMI variable of the model, in value-reference order: the face's rows and one
        /// row per parameter declaration.
        pub static VARIABLES: std::sync::LazyLock<Vec<$row>> = std::sync::LazyLock::new(|| {
            $crate::fmi::variables::table_with_params(<$params>::DECLS, OTHERS)
        });

        /// Any variable of `m` by value reference: parameters, calculated parameters, inputs,
        /// outputs.
        pub fn value(m: &$model, vr: u32) -> Option<f64> {
            use $crate::fmi::variables::Access;
            let var = $crate::fmi::variables::find(&VARIABLES, vr)?;
            if let Some(x) = var.param_value(m.params()) {
                return Some(x.as_f64());
            }
            Some(match var.access {
                Access::Input(j) => m.input_now(INPUTS[j]),
                Access::Output(_, o) => m.output_value(o),
                _ => return None,
            })
        }
    };
}
pub(crate) use companion_face;

/// `set`: an input or a tunable parameter of a `$model` by value reference. NaN and infinite
/// values are refused, leaving everything unchanged.
macro_rules! set_input_or_tunable {
    ($model:ident) => {
        /// Sets an input or a tunable parameter of `m` by value reference. NaN and infinite
        /// values are refused, leaving everything unchanged.
        pub fn set(
            m: &mut $model,
            vr: u32,
            value: f64,
        ) -> Result<(), $crate::companions::VarAccessError> {
            use $crate::fmi::variables::Access;
            let var = $crate::fmi::variables::find(&VARIABLES, vr)
                .ok_or($crate::companions::VarAccessError::Unknown(vr.to_string()))?;
            $crate::companions::check(var.name, value, true, "finite")?;
            match var.access {
                Access::Input(j) => m.set_input(INPUTS[j], value),
                _ => m.set_tunable(var.name, value)?,
            }
            Ok(())
        }
    };
}
pub(crate) use set_input_or_tunable;

/// `input_of`: the input of type `$input` for `fmi2SetRealInputDerivatives` by value
/// reference.
macro_rules! input_of {
    ($input:ty) => {
        /// The input for `fmi2SetRealInputDerivatives` by value reference.
        pub fn input_of(vr: u32) -> Option<$input> {
            match $crate::fmi::variables::find(&VARIABLES, vr)?.access {
                $crate::fmi::variables::Access::Input(j) => Some(INPUTS[j]),
                _ => None,
            }
        }
    };
}
pub(crate) use input_of;

/// Refuses input `name` beyond |value| = `limit` (and a non-finite one).
pub(crate) fn check_input_range(name: &str, value: f64, limit: f64) -> Result<(), String> {
    if value.is_finite() && value.abs() <= limit {
        Ok(())
    } else {
        Err(format!(
            "input `{name}` = {value:e} is outside its range [-{limit:e}, {limit:e}]"
        ))
    }
}

/// Every `(name, value)` finite at time `t` (s), or the first that is not as the run's
/// error.
pub(crate) fn all_finite(
    values: impl IntoIterator<Item = (&'static str, f64)>,
    t: f64,
) -> Result<(), ballscrew_physics::error::RunError> {
    match values.into_iter().find(|(_, value)| !value.is_finite()) {
        Some((name, value)) => {
            Err(ballscrew_physics::error::RunError::NonFiniteValue { name, value, t })
        }
        None => Ok(()),
    }
}

/// The `FmuModel` methods of a controller that samples on a fixed grid (`$model` has
/// `advance_within`, `set_clock`, `run_due_samples` and `next_sample_time`): a step or an
/// event update runs at most `$budget` samples, refused before any work beyond that, and the
/// samples are Model Exchange's time events.
macro_rules! sampled_time_events {
    ($model:ident, $budget:expr) => {
        /// Refuses a step of more than the budget's samples before any work, and a step whose
        /// samples would make the state non-finite (the state is kept).
        fn do_step(&mut self, t_end: f64) -> Result<(), $crate::fmi::StepError> {
            self.advance_within(t_end, $budget)
                .map_err($crate::step_error)
        }

        fn me_set_time(&mut self, t: f64) {
            self.set_clock(t)
        }

        /// The samples due now, within the same budget as one `fmi2DoStep`.
        fn me_time_event(&mut self) -> Result<bool, String> {
            let time = $model::time(self);
            match self.run_due_samples($budget) {
                Ok(n) => Ok(n > 0),
                Err(ballscrew_physics::error::RunError::Solver(
                    $crate::solver::SolverError::Budget { needed, budget, .. },
                )) => Err(format!(
                    "the time {time} s is {needed:.3e} samples past the last one run, more than \
                     {budget} per event update: stop at each time event (nextEventTime); \
                     nothing was run"
                )),
                Err(e) => Err(e.to_string()),
            }
        }

        fn me_next_time_event(&self) -> Option<f64> {
            Some(self.next_sample_time())
        }
    };
}
pub(crate) use sampled_time_events;

/// The message of limit `k` of the ball screw's validity domain exceeded by `v`.
pub(crate) fn limit_message(k: usize, v: &crate::model::domain::Violation) -> String {
    if k == 0 {
        return format!(
            "p_max = {:.4e} Pa exceeds p_limit = {:.4e} Pa (outside the model's validity domain)",
            v.value, v.limit
        );
    }
    format!(
        "outside the model's validity domain: {} = {:.4e} exceeds {:.4e} ({})",
        v.what,
        v.value,
        v.limit,
        crate::model::domain::LIMITS[k]
    )
}

/// The `FmuModel` methods of a run with the ball screw's contact (the ball screw's
/// `Simulation`, the feed drive's `DriveSimulation`: `self.sim` with the same methods and
/// snapshot fields; the face has `changed`, `check_finite` and `violation`): a step within
/// `$budget` ball-contact evaluations that keeps the run unchanged when it fails, and the run
/// in the serialized FMU state.
macro_rules! contact_run {
    ($budget:expr) => {
        /// Refuses a step that would take more than the budget's ball-contact evaluations,
        /// or whose state or outputs are not finite, or (with `on_invalid` = 2) that ends
        /// outside the validity domain; on error the run is unchanged.
        fn do_step(&mut self, t_end: f64) -> Result<(), $crate::fmi::StepError> {
            let before = self.sim.snapshot();
            self.sim.advance_within(t_end, $budget)?;
            self.changed();
            let verdict = self.check_finite().and_then(|()| {
                if self.sim.model().params().on_invalid != $crate::model::OnInvalid::Error {
                    return Ok(());
                }
                match self.violation() {
                    Some(v) => Err(ballscrew_physics::error::RunError::OutsideDomain {
                        what: v.what,
                        value: v.value,
                        limit: v.limit,
                        t: t_end,
                    }),
                    None => Ok(()),
                }
            });
            if verdict.is_err() {
                self.sim.reset_to(before);
                self.changed();
            }
            verdict.map_err($crate::step_error)
        }

        fn write_run(&self, w: &mut $crate::fmi::state::Writer) {
            let s = self.sim.snapshot();
            w.f64(s.time);
            w.f64s(&s.state);
            w.f64(s.phase);
            w.f64s(&s.inputs);
            w.f64s(&s.input_rates);
            w.f64s(&s.input_times);
            w.f64(s.next_step);
            w.f64(s.last_error);
        }
    };
}
pub(crate) use contact_run;
