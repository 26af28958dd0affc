//! What `ballscrew figures` runs: the ω sweeps of every configuration up and down on both ranges,
//! the parameter sweeps at the paper's fixed ω, and the paper's single operating points, each
//! summarised into the numbers the report and the plots use.

use super::run_err;
use super::CliResult;
use super::{axial_frequency, progress, Config, OmegaSweep, Point, Range, Resolution, Study, FP};
use ballscrew::analysis::branches::{seeded_search_from, Branches};
use ballscrew::analysis::classify::{self, Metric};
use ballscrew::analysis::continuation::{BallScrewFamily, ContOptions, Locate};
use ballscrew::analysis::orbit::ShootOptions;
use ballscrew::analysis::poincare::{self, RunSpec, Trajectory};
use ballscrew::analysis::rms::rms;
use ballscrew::analysis::spectrum::{amplitude_spectrum, Window};
use ballscrew::analysis::sweep::{linspace, Mode, PointResult, SweepSpec};
use ballscrew::analysis::verdict::Class;
use ballscrew::model::{Model, Params, N_STATE};
use ballscrew::simulation::Simulation;
use rayon::prelude::*;
use std::f64::consts::TAU;
use std::time::Instant;

/// A parameter sweep at fixed ω: parameter name, ω (rad/s), configuration, values.
pub(super) type ParamJob = (&'static str, f64, Config, Vec<f64>);

/// One of the paper's single operating points, run with dense samples.
pub(super) struct PointRun {
    /// File stem of its figure.
    pub name: &'static str,
    /// Configuration and ω, for the report.
    pub label: String,
    pub point: Point,
    pub model: Model,
    pub trajectory: Trajectory,
    pub samples_per_period: u32,
}

/// The period-1 branches of one configuration over one ω range by multi-start continuation.
pub(super) struct Continued {
    pub config: Config,
    pub range: Range,
    pub found: Branches<N_STATE>,
}

/// Everything the studies ran.
pub(super) struct Runs {
    pub sweeps: Vec<OmegaSweep>,
    pub continued: Vec<Continued>,
    /// Wall time of all the continuation searches (s), run two at a time.
    pub continuation_wall: f64,
    pub param_jobs: Vec<ParamJob>,
    pub param_sweeps: Vec<Vec<Point>>,
    pub points: Vec<PointRun>,
}

fn summarize(r: &PointResult, res: &Resolution) -> Result<Point, String> {
    let m = &r.model;
    let d = m.derived();
    let omega = m.params().exc_omega;
    let rot = 0.5 * m.params().d_m;
    let tr = &r.trajectory;
    let metric = Metric::new(&tr.poincare, &d.q_eq, omega, rot);
    let period = classify::period(&tr.poincare, &metric, res.tol, 16);
    let lyapunov = match period {
        Some(_) => None,
        None => {
            let n = res
                .lyapunov_min_periods
                .max((res.lyapunov_time * omega / TAU).ceil() as u64);
            Some(
                classify::model_lyapunov(m, &r.last_state, metric.amplitude, n)
                    .map_err(|e| format!("Lyapunov at ω = {omega}: {e}"))?,
            )
        }
    };
    let class = Class::of(period, lyapunov, omega);
    let rms: [f64; 5] =
        std::array::from_fn(|i| rms(&tr.dense.iter().map(|y| y[i]).collect::<Vec<_>>()));
    let w = |i: usize| if i < 3 { 1.0 } else { rot };
    let rms_all = (0..5).map(|i| (w(i) * rms[i]).powi(2)).sum::<f64>().sqrt();
    let min_contact = tr
        .dense
        .iter()
        .map(|y| m.contact_state(&[y[0], y[1], y[2], y[3], y[4]]).n_contact)
        .min()
        .unwrap_or(0);
    let dt = TAU / omega / res.samples_per_period as f64;
    let fund = res.periods as usize; // the forcing frequency's bin: a whole number of periods
    let (mut e_fund, mut e_all) = (0.0, 0.0);
    let mut spectrum_z = Vec::new();
    for i in 0..5 {
        let x: Vec<f64> = tr.dense.iter().map(|y| y[i]).collect();
        let s = amplitude_spectrum(&x, dt, Window::Rectangular);
        for (k, a) in s.amplitude.iter().enumerate().skip(1) {
            let e = (w(i) * a).powi(2);
            e_all += e;
            if k == fund {
                e_fund += e;
            }
            if i == 2 && k <= 3 * fund {
                spectrum_z.push((k as f64 / fund as f64, *a));
            }
        }
    }
    Ok(Point {
        value: r.value,
        pc_z: tr.poincare.iter().map(|y| y[2]).collect(),
        class,
        lyapunov,
        rms,
        rms_all,
        min_contact,
        n_total: 2 * m.params().N_balls,
        harmonic: if e_all > 0.0 {
            1.0 - e_fund / e_all
        } else {
            0.0
        },
        spectrum_z,
        end_state: r.last_state,
    })
}

fn run_spec(res: &Resolution) -> RunSpec {
    RunSpec {
        transient_periods: res.transient_periods,
        transient_time: res.transient_time,
        periods: res.periods,
        samples_per_period: res.samples_per_period,
        tail: 10,
    }
}

/// One continuation sweep of `param` over `values`, summarised point by point.
fn sweep(
    base: Params,
    param: &str,
    values: Vec<f64>,
    mode: Mode,
    res: &Resolution,
) -> Result<Vec<Point>, String> {
    let n = values.len();
    let spec = SweepSpec {
        base,
        param: param.into(),
        values,
        mode,
        run: run_spec(res),
    };
    let results = spec.run(0..n, &|| {}).map_err(|e| e.to_string())?;
    results.iter().map(|r| summarize(r, res)).collect()
}

/// The stable period-1 branches of configuration `c` over `range` (`ballscrew continue --seeds`
/// with `--locate stability`, at the continuation's own solver tolerance), with the end states
/// of the brute-force sweeps' period-1 points (`sweep`, up and down) as further start states:
/// every stable orbit a sweep settled on is then on a computed branch.
fn continued(
    c: &Config,
    range: Range,
    res: &Resolution,
    sweep: &OmegaSweep,
) -> Result<Continued, String> {
    let (lo, hi) = range.bounds();
    let (rel_tol, max_points) = range.continuation(res);
    let base = Params {
        rel_tol,
        exc_omega: lo,
        ..c.params(res)
    };
    let fam = BallScrewFamily::new(base, "exc_omega")?;
    let opts = ContOptions {
        from: lo,
        to: hi,
        max_points,
        locate: Locate::StabilityChanges,
        shoot: ShootOptions {
            tol: 100.0 * rel_tol,
            ..ShootOptions::default()
        },
        ..ContOptions::default()
    };
    let states: Vec<(f64, ballscrew::model::State)> = sweep
        .up
        .iter()
        .chain(&sweep.down)
        .filter(|p| p.class.periodic())
        .map(|p| (p.value, p.end_state))
        .collect();
    let found =
        seeded_search_from(&fam, range.seeds(res), None, &states, &opts, &|_| {}).map_err(|e| {
            format!(
                "continuation of {} on the {} range: {e}",
                c.label(),
                range.name()
            )
        })?;
    Ok(Continued {
        config: *c,
        range,
        found,
    })
}

/// Runs every study at resolution `res`, in parallel.
pub(super) fn run_all(res: &Resolution, studies: &[Study], started: &Instant) -> CliResult<Runs> {
    // Distinct configurations (the studies share F0 = 6000 N and 15000 N at F_p, tilt 0, N = 23).
    let mut configs: Vec<Config> = Vec::new();
    for s in studies {
        for (_, c) in &s.configs {
            if !configs.contains(c) {
                configs.push(*c);
            }
        }
    }
    let mut jobs = Vec::new();
    for range in [Range::Paper, Range::Own] {
        for (ci, _) in configs.iter().enumerate() {
            for mode in [Mode::Up, Mode::Down] {
                jobs.push((ci, range, mode));
            }
        }
    }
    let n_jobs = jobs.len();
    let done = std::sync::atomic::AtomicUsize::new(0);
    let outcomes: Vec<Result<Vec<Point>, String>> = jobs
        .par_iter()
        .map(|&(ci, range, mode)| {
            let (lo, hi) = range.bounds();
            let r = sweep(
                configs[ci].params(res),
                "exc_omega",
                linspace(lo, hi, range.points(res)),
                mode,
                res,
            );
            let k = done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
            progress(
                started,
                &format!(
                    "ω sweep {k}/{n_jobs}: {} {:?}, {} range",
                    configs[ci].label(),
                    mode,
                    range.name()
                ),
            );
            r
        })
        .collect();
    let mut sweeps: Vec<OmegaSweep> = Vec::new();
    let mut it = outcomes.into_iter();
    for &(ci, range, mode) in jobs.iter().step_by(2) {
        debug_assert_eq!(mode, Mode::Up);
        let up = it.next().expect("one result per job").map_err(run_err)?;
        let down = it.next().expect("one result per job").map_err(run_err)?;
        let model = Model::new(configs[ci].params(res)).map_err(run_err)?;
        sweeps.push(OmegaSweep {
            config: configs[ci],
            range,
            up,
            down,
            f_axial: axial_frequency(&model),
            f_nat: model.derived().f_nat,
        });
    }

    // The period-1 branches by continuation, beside the brute-force sweeps.
    let cont_jobs: Vec<(usize, Range)> = [Range::Paper, Range::Own]
        .into_iter()
        .flat_map(|r| (0..configs.len()).map(move |ci| (ci, r)))
        .collect();
    let t_cont = Instant::now();
    let continued: Vec<Continued> = cont_jobs
        .par_iter()
        .map(|&(ci, range)| {
            let sweep = sweeps
                .iter()
                .find(|s| s.config == configs[ci] && s.range == range)
                .expect("every configuration is swept on both ranges");
            let r = continued(&configs[ci], range, res, sweep);
            progress(
                started,
                &format!(
                    "continuation: {}, {} range",
                    configs[ci].label(),
                    range.name()
                ),
            );
            r
        })
        .collect::<Result<_, _>>()
        .map_err(run_err)?;
    let continuation_wall = t_cont.elapsed().as_secs_f64();

    // Parameter sweeps at the paper's fixed ω (Figs. 11 and 20), up in the parameter.
    let param_jobs: Vec<ParamJob> = vec![
        (
            "deflection_angle",
            1008.0,
            Config::new(6000.0),
            linspace(0.0, 0.5f64.to_radians(), res.param_points),
        ),
        (
            "deflection_angle",
            1050.0,
            Config::new(6000.0),
            linspace(0.0, 0.5f64.to_radians(), res.param_points),
        ),
        (
            "F_preload",
            1585.0,
            Config::new(15000.0),
            linspace(FP, 1.8 * FP, res.param_points),
        ),
        (
            "F_preload",
            1680.0,
            Config::new(15000.0),
            linspace(FP, 1.8 * FP, res.param_points),
        ),
    ];
    let param_sweeps: Vec<Vec<Point>> = param_jobs
        .par_iter()
        .map(|(name, omega, c, values)| {
            let mut p = c.params(res);
            p.exc_omega = *omega;
            let r = sweep(p, name, values.clone(), Mode::Up, res);
            progress(started, &format!("{name} sweep at ω = {omega} rad/s"));
            r
        })
        .collect::<Result<_, _>>()
        .map_err(run_err)?;

    // The paper's single-point figures.
    let tilt = |d: f64| Config {
        tilt_deg: d,
        ..Config::new(6000.0)
    };
    let point_jobs: Vec<(&str, f64, Config)> = vec![
        ("fig07_w1000_F3000", 1000.0, Config::new(3000.0)),
        ("fig07_w1000_F15000", 1000.0, Config::new(15000.0)),
        ("fig08_w1460_F9000", 1460.0, Config::new(9000.0)),
        ("fig08_w1460_F15000", 1460.0, Config::new(15000.0)),
        ("fig09_w1590_F12000", 1590.0, Config::new(12000.0)),
        ("fig09_w1590_F15000", 1590.0, Config::new(15000.0)),
        ("fig12_w1050_tilt0", 1050.0, tilt(0.0)),
        ("fig12_w1050_tilt0.02", 1050.0, tilt(0.02)),
        ("fig13_w1008_tilt0", 1008.0, tilt(0.0)),
        ("fig13_w1008_tilt0.5", 1008.0, tilt(0.5)),
        ("fig21_w1680_F15000_Fp", 1680.0, Config::new(15000.0)),
    ];
    let points: Vec<PointRun> = point_jobs
        .par_iter()
        .map(|(name, omega, c)| -> Result<PointRun, String> {
            let mut p = c.params(res);
            p.exc_omega = *omega;
            let model = Model::new(p).map_err(|e| e.to_string())?;
            let mut sim = Simulation::new(model.clone(), 0.0);
            let spec = RunSpec {
                periods: 2 * res.periods,
                // Dense enough for a smooth phase diagram.
                samples_per_period: (4 * res.samples_per_period).max(crate::PHASE_SAMPLES),
                ..run_spec(res)
            };
            let traj = poincare::run(&mut sim, &spec).map_err(|e| e.to_string())?;
            let pr = PointResult {
                index: 0,
                value: *omega,
                model,
                trajectory: traj,
                last_state: *sim.state(),
            };
            let point_res = Resolution {
                periods: spec.periods,
                samples_per_period: spec.samples_per_period,
                ..*res
            };
            let point = summarize(&pr, &point_res)?;
            progress(started, &format!("point {name}"));
            Ok(PointRun {
                name,
                label: format!("{} at ω = {omega} rad/s", c.label()),
                point,
                model: pr.model,
                trajectory: pr.trajectory,
                samples_per_period: spec.samples_per_period,
            })
        })
        .collect::<Result<_, _>>()
        .map_err(run_err)?;
    Ok(Runs {
        sweeps,
        continued,
        continuation_wall,
        param_jobs,
        param_sweeps,
        points,
    })
}
