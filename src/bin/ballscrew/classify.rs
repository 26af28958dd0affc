//! `ballscrew classify`: each point of a sweep classified as periodic (with its period), quasi-periodic or chaotic.

use super::{
    metric_of, param, progress_bar, run_err, run_sweep, sweep_spec, write_file, ClassifyArgs,
    CliResult,
};
use ballscrew::analysis::classify::{self};
use rayon::prelude::*;
use std::f64::consts::TAU;

pub fn run(a: ClassifyArgs) -> CliResult {
    if !(a.tol > 0.0) {
        return param(format!("--tol {} must be > 0", a.tol));
    }
    let (spec, range) = sweep_spec(&a.sweep, 0)?;
    let results = run_sweep(&spec, range)?;
    let bar = progress_bar(results.len() as u64);
    let rows: Vec<Result<String, String>> = results
        .par_iter()
        .map(|r| {
            let metric = metric_of(r);
            let period = classify::period(&r.trajectory.poincare, &metric, a.tol, a.max_period);
            let omega = r.model.params().exc_omega;
            let lyap = if period.is_none() && a.lyapunov_periods > 0 {
                Some(
                    classify::model_lyapunov(
                        &r.model,
                        &r.last_state,
                        metric.amplitude,
                        a.lyapunov_periods,
                    )
                    .map_err(|e| format!("Lyapunov at {} = {}: {e}", spec.param, r.value))?,
                )
            } else {
                None
            };
            let motion = classify::classify(period, lyap, a.lyapunov_threshold * omega / TAU);
            let drift = classify::drift(&r.trajectory.tail, &r.trajectory.poincare, &metric);
            bar.inc(1);
            Ok(format!(
                "{},{},{},{},{:e},{:e}\n",
                r.value,
                motion.label(),
                period.map_or(String::new(), |n| n.to_string()),
                lyap.map_or(String::new(), |l| format!("{l:e}")),
                metric.amplitude,
                drift
            ))
        })
        .collect();
    bar.finish_and_clear();
    let mut csv = String::from("param,motion,period,lyapunov_per_s,amplitude_m,drift\n");
    for r in rows {
        csv.push_str(&r.map_err(run_err)?);
    }
    match &a.out {
        Some(path) => write_file(path, &csv)?,
        None => print!("{csv}"),
    }
    Ok(())
}
