//! `Model.all_orbits`: every periodic orbit a set of start states reaches at one operating
//! point (`ballscrew orbit --all`), with the command's options, defaults and JSON keys.

use crate::args::{self, value_error};
use crate::model::{orbit_dict, shoot_options, ShootDefaults};
use crate::run::run_long;
use ballscrew::analysis::attractor;
use ballscrew::analysis::coexist::{self, AllOptions};
use ballscrew::analysis::orbit::{BallScrew, ForcedSystem, OrbitError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

/// The arguments of `Model.all_orbits` as given from Python (`None`: the command's default).
pub struct AllArgs<'a, 'py> {
    pub period: Option<&'a Bound<'py, PyAny>>,
    pub transient_periods: Option<&'a Bound<'py, PyAny>>,
    pub transient_time: Option<&'a Bound<'py, PyAny>>,
    pub tol: Option<&'a Bound<'py, PyAny>>,
    pub max_iter: Option<&'a Bound<'py, PyAny>>,
    pub samples_per_period: Option<&'a Bound<'py, PyAny>>,
    pub sweep_steps: &'a Bound<'py, PyAny>,
    pub sweep_span: &'a Bound<'py, PyAny>,
    pub random: &'a Bound<'py, PyAny>,
    pub box_size: &'a Bound<'py, PyAny>,
    pub rng_seed: &'a Bound<'py, PyAny>,
}

/// The transient from rest in forcing periods, as the command picks it: `transient_periods`
/// (checked with the other shooting options), else `transient_time` seconds, else the rule (5
/// slowest decay times of the linearised model), in whole periods at ω.
fn transient<'py>(
    py: Python<'py>,
    a: &AllArgs<'_, 'py>,
    sys: &BallScrew,
) -> PyResult<Bound<'py, PyAny>> {
    let time = args::opt(a.transient_time, |v| args::real("transient_time", v))?;
    if let Some(n) = a.transient_periods.filter(|v| !v.is_none()) {
        if time.is_some() {
            return Err(value_error(
                "give transient_periods or transient_time, not both",
            ));
        }
        return Ok(n.clone());
    }
    let time = match time {
        Some(t) if t.is_finite() && t >= 0.0 => t,
        Some(t) => {
            return Err(value_error(format!(
                "transient_time = {t} must be a time >= 0 (s)"
            )))
        }
        None => attractor::default_transient_time(sys),
    };
    Ok(attractor::periods_for(time, sys.omega())
        .into_pyobject(py)?
        .into_any())
}

/// `orbit --all` on `model` (exc_omega > 0 checked by the caller): the dict of its JSON.
pub fn all_orbits<'py>(
    py: Python<'py>,
    model: &ballscrew::model::Model,
    a: AllArgs<'_, 'py>,
) -> PyResult<Bound<'py, PyDict>> {
    let d = ShootDefaults::new(py);
    let sys = BallScrew::new(model.clone());
    let transient_periods = transient(py, &a, &sys)?;
    let shoot = shoot_options(
        model.params(),
        a.period.unwrap_or(&d.period),
        &transient_periods,
        a.tol,
        a.max_iter.unwrap_or(&d.max_iter),
        &d.restarts,
        a.samples_per_period.unwrap_or(&d.samples_per_period),
    )?;
    // Counts in the widest range: the library checks them and says why.
    let count = |name: &str, v: &Bound<'_, PyAny>| -> PyResult<usize> {
        Ok(args::int(name, v, 0, i64::MAX)? as usize)
    };
    let opts = AllOptions {
        shoot,
        sweep_steps: count("sweep_steps", a.sweep_steps)?,
        sweep_span: args::real("sweep_span", a.sweep_span)?,
        random: count("random", a.random)?,
        box_size: args::real("box_size", a.box_size)?,
        rng_seed: args::int("rng_seed", a.rng_seed, 0, i64::MAX)? as u64,
    };
    let r = run_long(py, 0, None, |_| coexist::all_orbits(&sys, &opts))?.map_err(|e| match e {
        OrbitError::Options(m) => value_error(m),
        e => args::run_error(e),
    })?;
    let orbits = PyList::empty(py);
    for f in &r.orbits {
        let o = orbit_dict(py, &f.result)?;
        o.set_item("found_from", f.found_from.clone())?;
        orbits.append(o)?;
    }
    let out = PyDict::new(py);
    out.set_item("orbits", orbits)?;
    out.set_item("seeds", r.seeds)?;
    out.set_item("not_converged", r.not_converged)?;
    out.set_item("rhs_evaluations", r.rhs_evaluations)?;
    Ok(out)
}
