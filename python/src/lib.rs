//! `ballscrew._ballscrew`, the Rust half of the Python package `ballscrew`: the model, its
//! simulation and the analyses of the `ballscrew` library, numpy in and out. Thin on purpose:
//! each function converts its arguments, calls the library entry point the command calls, and
//! converts the result; the Python half (`ballscrew/__init__.py`) turns inputs given as
//! constants, arrays or callables into the arrays this module takes.
//!
//! Every long call runs with the GIL released (other Python threads go on), on the library's
//! rayon pool, and polls Ctrl-C and an optional progress callback from the calling thread.

#![deny(unsafe_code)]

mod args;
mod coexist;
mod drive;
mod model;
mod run;
mod studies;

use pyo3::prelude::*;

/// The command's text of each value: shortest round-trip digits, `1.5e-7` style with
/// `exponent` (the command's `{:e}` columns), else plain decimals (`9000`, `0.25`), as the
/// command writes swept values. For writing files identical to the command's.
#[pyfunction]
#[pyo3(signature = (values, exponent=true))]
fn float_text(values: Vec<f64>, exponent: bool) -> Vec<String> {
    if exponent {
        values.iter().map(|v| format!("{v:e}")).collect()
    } else {
        values.iter().map(|v| format!("{v}")).collect()
    }
}

/// The extension module.
#[pymodule]
fn _ballscrew(m: &Bound<'_, PyModule>) -> PyResult<()> {
    run::quiet_cancellation();
    m.add_class::<model::Model>()?;
    m.add_function(wrap_pyfunction!(model::parameters, m)?)?;
    m.add_class::<drive::DriveModel>()?;
    m.add_function(wrap_pyfunction!(drive::drive_parameters, m)?)?;
    m.add_function(wrap_pyfunction!(float_text, m)?)?;
    m.add_function(wrap_pyfunction!(studies::bifurcation, m)?)?;
    m.add_function(wrap_pyfunction!(studies::spectrum3d, m)?)?;
    m.add_function(wrap_pyfunction!(studies::frf, m)?)?;
    m.add_function(wrap_pyfunction!(studies::classify, m)?)?;
    m.add_function(wrap_pyfunction!(studies::lyapunov, m)?)?;
    m.add_function(wrap_pyfunction!(studies::map, m)?)?;
    m.add_function(wrap_pyfunction!(studies::continue_branch, m)?)?;
    m.add("STATE_NAMES", ballscrew::model::STATE_NAMES.to_vec())?;
    m.add("INPUT_NAMES", model::INPUT_NAMES.to_vec())?;
    m.add("OUTPUT_NAMES", model::OUTPUT_NAMES.to_vec())?;
    m.add(
        "DRIVE_STATE_NAMES",
        ballscrew::model::drive::DRIVE_STATE_NAMES.to_vec(),
    )?;
    m.add(
        "DRIVE_INPUT_NAMES",
        ballscrew::model::drive::DRIVE_INPUT_NAMES.to_vec(),
    )?;
    m.add("DRIVE_OUTPUT_NAMES", drive::DRIVE_OUTPUT_NAMES.to_vec())?;
    m.add("MAX_SAMPLES", args::MAX_SAMPLES)?;
    m.add("GIT_COMMIT", ballscrew::GIT_COMMIT)?;
    Ok(())
}
