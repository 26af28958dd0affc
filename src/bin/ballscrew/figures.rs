//! `ballscrew figures`: the paper's Section 3 studies (excitation amplitude, deflection angle,
//! number of balls, preload) on our model, on the paper's ω range and where our model's own
//! resonances are, with the plots in `--out` and the claim-by-claim comparison in `--report`.
//! Every number in the report is computed here from the runs; the verdicts follow fixed rules
//! stated next to them, so a run at another resolution rewrites them consistently.

use super::plot::{self, Panel, Series};
use super::{response_plot, run_err, write_file, CliResult};
use ballscrew::analysis::classify::{self, Metric};
use ballscrew::analysis::poincare::{self, RunSpec};
use ballscrew::analysis::rms::rms;
use ballscrew::analysis::spectrum::{amplitude_spectrum, Window};
use ballscrew::analysis::sweep::{linspace, Mode, PointResult, SweepSpec};
use ballscrew::model::{Model, Params};
use ballscrew::simulation::Simulation;
use rayon::prelude::*;
use std::f64::consts::TAU;
use std::fmt::Write as _;
use std::time::Instant;

/// Options of `ballscrew figures`.
#[derive(clap::Args)]
pub struct FiguresArgs {
    /// Directory for the PNGs and the per-point summary `sweeps.csv`.
    #[arg(long, default_value = "docs/figures")]
    out: String,
    /// The comparison report (Markdown).
    #[arg(long, default_value = "docs/paper-comparison.md")]
    report: String,
    /// Full resolution (500/341-point sweeps, 2 s transients, 100 sampled periods, rtol 1e-8):
    /// hours on a 2-core machine.
    #[arg(long, conflicts_with = "quick")]
    full: bool,
    /// Tiny resolution for tests (seconds; the numbers mean nothing).
    #[arg(long)]
    quick: bool,
}

/// How finely the studies are run.
#[derive(Clone, Copy)]
struct Resolution {
    name: &'static str,
    /// Points of the ω sweeps over our model's range and over the paper's range.
    own_points: usize,
    paper_points: usize,
    /// Points of the deflection-angle and preload sweeps at fixed ω.
    param_points: usize,
    transient_time: f64,
    transient_periods: u64,
    periods: u64,
    samples_per_period: u32,
    /// Lyapunov estimate: this long (s), at least `lyapunov_min_periods` forcing periods.
    lyapunov_time: f64,
    lyapunov_min_periods: u64,
    rel_tol: f64,
    /// Poincaré-point tolerance of the period test, relative to the response amplitude.
    tol: f64,
}

const QUICK: Resolution = Resolution {
    name: "quick (test only)",
    own_points: 3,
    paper_points: 3,
    param_points: 2,
    transient_time: 0.005,
    transient_periods: 2,
    periods: 6,
    samples_per_period: 8,
    lyapunov_time: 0.002,
    lyapunov_min_periods: 6,
    rel_tol: 1e-5,
    tol: 1e-3,
};

const DEFAULT: Resolution = Resolution {
    name: "reduced (default)",
    own_points: 44,
    paper_points: 33,
    param_points: 15,
    transient_time: 1.0,
    transient_periods: 20,
    periods: 30,
    samples_per_period: 16,
    lyapunov_time: 0.25,
    lyapunov_min_periods: 20,
    rel_tol: 1e-6,
    tol: 1e-3,
};

const FULL: Resolution = Resolution {
    name: "full (--full)",
    own_points: 500,
    paper_points: 341,
    param_points: 101,
    transient_time: 2.0,
    transient_periods: 300,
    periods: 100,
    samples_per_period: 32,
    lyapunov_time: 1.0,
    lyapunov_min_periods: 200,
    rel_tol: 1e-8,
    tol: 1e-4,
};

/// Our model's ω range (rad/s): past the axial resonance (≈ 9930 rad/s).
const OWN: (f64, f64) = (500.0, 12000.0);
/// The paper's ω range (rad/s), Figs. 3–21.
const PAPER: (f64, f64) = (100.0, 1800.0);
/// The paper's preload F_p (N).
const FP: f64 = 1690.0;
/// Below this Lyapunov exponent (1/s) a non-repeating point is a periodic orbit still settling:
/// half the slowest linear decay rate c_r/2m ≈ 5.1 1/s.
const SETTLING: f64 = -2.5;

/// One operating configuration of a study (the parameters the paper varies).
#[derive(Clone, Copy, PartialEq)]
struct Config {
    f0: f64,
    tilt_deg: f64,
    n_balls: i32,
    preload: f64,
}

impl Config {
    const fn new(f0: f64) -> Self {
        Config {
            f0,
            tilt_deg: 0.0,
            n_balls: 23,
            preload: FP,
        }
    }
    fn params(&self, res: &Resolution) -> Params {
        Params {
            exc_F0: self.f0,
            deflection_angle: self.tilt_deg.to_radians(),
            N_balls: self.n_balls,
            F_preload: self.preload,
            rel_tol: res.rel_tol,
            ..Params::default()
        }
    }
    fn label(&self) -> String {
        let mut s = format!("F0 = {} N", self.f0);
        if self.tilt_deg != 0.0 {
            let _ = write!(s, ", tilt {}°", self.tilt_deg);
        }
        if self.n_balls != 23 {
            let _ = write!(s, ", N = {}", self.n_balls);
        }
        if self.preload != FP {
            let _ = write!(s, ", preload {:.1} F_p", self.preload / FP);
        }
        s
    }
}

struct Study {
    key: &'static str,
    title: &'static str,
    /// What varies, for the tables.
    what: &'static str,
    configs: Vec<(String, Config)>,
}

fn studies() -> Vec<Study> {
    let tilt = |d: f64| Config {
        tilt_deg: d,
        ..Config::new(6000.0)
    };
    let balls = |n: i32| Config {
        n_balls: n,
        ..Config::new(6000.0)
    };
    let preload = |k: f64| Config {
        preload: k * FP,
        ..Config::new(15000.0)
    };
    vec![
        Study {
            key: "amplitude",
            title: "Excitation amplitude (paper Figs. 3–9), tilt 0, N = 23, preload F_p",
            what: "F0",
            configs: [3000.0, 6000.0, 9000.0, 12000.0, 15000.0]
                .iter()
                .map(|&f| (format!("{f} N"), Config::new(f)))
                .collect(),
        },
        Study {
            key: "tilt",
            title: "Deflection angle (paper Figs. 10–13), F0 = 6000 N, N = 23, preload F_p",
            what: "tilt",
            configs: [0.0, 0.02, 0.5]
                .iter()
                .map(|&d| (format!("{d}°"), tilt(d)))
                .collect(),
        },
        Study {
            key: "balls",
            title: "Number of balls (paper Figs. 14–17), F0 = 6000 N, tilt 0, preload F_p",
            what: "N",
            configs: [10, 23, 36]
                .iter()
                .map(|&n| (format!("N = {n}"), balls(n)))
                .collect(),
        },
        Study {
            key: "preload",
            title: "Preload (paper Figs. 18–21), F0 = 15000 N, tilt 0, N = 23",
            what: "preload",
            configs: [1.0, 1.2, 1.4, 1.6, 1.8]
                .iter()
                .map(|&k| (format!("{k:.1} F_p"), preload(k)))
                .collect(),
        },
    ]
}

/// The motion type of one point.
#[derive(Clone, Copy, PartialEq, Debug)]
enum Class {
    P1,
    Pn(usize),
    /// Not repeating within the tolerance, λ < SETTLING: a periodic orbit still converging.
    Settling,
    Quasi,
    Chaotic,
}

impl Class {
    fn label(&self) -> String {
        match self {
            Class::P1 => "period-1".into(),
            Class::Pn(n) => format!("period-{n}"),
            Class::Settling => "period-1 (settling)".into(),
            Class::Quasi => "quasi-periodic".into(),
            Class::Chaotic => "chaotic".into(),
        }
    }
    /// Colour index and legend group.
    fn group(&self) -> (usize, &'static str) {
        match self {
            Class::P1 | Class::Settling => (0, "period-1 / settling"),
            Class::Pn(_) => (2, "period-n"),
            Class::Quasi => (4, "quasi-periodic"),
            Class::Chaotic => (1, "chaotic"),
        }
    }
    fn periodic(&self) -> bool {
        matches!(self, Class::P1 | Class::Settling)
    }
}

/// What the report and plots need of one sweep point.
#[derive(Clone)]
struct Point {
    value: f64,
    /// Poincaré samples of z (m).
    pc_z: Vec<f64>,
    class: Class,
    lyapunov: Option<f64>,
    /// RMS (eq. 25) of x, y, z, phi_x, phi_y (m, rad).
    rms: [f64; 5],
    /// RMS displacement magnitude √Σ rms_i², rotations times d_m/2 (m).
    rms_all: f64,
    /// Fewest balls in contact at the sampled instants, of 2N.
    min_contact: i32,
    n_total: i32,
    /// Share of the response energy (all coordinates, rotations times d_m/2) off the forcing
    /// frequency: 0 for a harmonic response.
    harmonic: f64,
    /// z amplitude spectrum against frequency / forcing frequency, up to 3.
    spectrum_z: Vec<(f64, f64)>,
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
    let threshold = 0.01 * omega / TAU;
    let class = match (period, lyapunov) {
        (Some(1), _) => Class::P1,
        (Some(n), _) => Class::Pn(n),
        (None, Some(l)) if l > threshold => Class::Chaotic,
        (None, Some(l)) if l < SETTLING => Class::Settling,
        _ => Class::Quasi,
    };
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

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Range {
    Own,
    Paper,
}

impl Range {
    fn bounds(&self) -> (f64, f64) {
        match self {
            Range::Own => OWN,
            Range::Paper => PAPER,
        }
    }
    fn name(&self) -> &'static str {
        match self {
            Range::Own => "own",
            Range::Paper => "paper",
        }
    }
    fn points(&self, res: &Resolution) -> usize {
        match self {
            Range::Own => res.own_points,
            Range::Paper => res.paper_points,
        }
    }
}

/// Up and down continuation of one configuration over one ω range.
struct OmegaSweep {
    config: Config,
    range: Range,
    up: Vec<Point>,
    down: Vec<Point>,
    /// The axial natural frequency (Hz) of this configuration: the mode with most of its
    /// kinetic energy in z.
    f_axial: f64,
    f_nat: [f64; 5],
}

fn find<'a>(sweeps: &'a [OmegaSweep], c: &Config, range: Range) -> &'a OmegaSweep {
    sweeps
        .iter()
        .find(|s| s.config == *c && s.range == range)
        .expect("every configuration was swept on both ranges")
}

fn axial_frequency(model: &Model) -> f64 {
    let d = model.derived();
    let m = model.params().m;
    let (mut best, mut f) = (-1.0, d.f_nat[4]);
    for i in 0..5 {
        let e = m * d.mode_shapes[i][2].powi(2);
        if e > best {
            best = e;
            f = d.f_nat[i];
        }
    }
    f
}

fn progress(started: &Instant, what: &str) {
    eprintln!("[{:7.1} s] {what}", started.elapsed().as_secs_f64());
}

/// Runs `ballscrew figures`.
pub fn run(a: FiguresArgs) -> CliResult {
    let res = if a.quick {
        QUICK
    } else if a.full {
        FULL
    } else {
        DEFAULT
    };
    let started = Instant::now();
    std::fs::create_dir_all(&a.out).map_err(|e| run_err(format!("creating {}: {e}", a.out)))?;
    let studies = studies();

    // Distinct configurations (the studies share F0 = 6000 N and 15000 N at F_p, tilt 0, N = 23).
    let mut configs: Vec<Config> = Vec::new();
    for s in &studies {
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
                configs[ci].params(&res),
                "exc_omega",
                linspace(lo, hi, range.points(&res)),
                mode,
                &res,
            );
            let k = done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
            progress(
                &started,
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
        let model = Model::new(configs[ci].params(&res)).map_err(run_err)?;
        sweeps.push(OmegaSweep {
            config: configs[ci],
            range,
            up,
            down,
            f_axial: axial_frequency(&model),
            f_nat: model.derived().f_nat,
        });
    }

    // Parameter sweeps at the paper's fixed ω (Figs. 11 and 20), up in the parameter.
    let param_jobs: Vec<(&str, f64, Config, Vec<f64>)> = vec![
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
            let mut p = c.params(&res);
            p.exc_omega = *omega;
            let r = sweep(p, name, values.clone(), Mode::Up, &res);
            progress(&started, &format!("{name} sweep at ω = {omega} rad/s"));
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
    let point_results: Vec<(String, Point)> = point_jobs
        .par_iter()
        .map(|(name, omega, c)| -> Result<(String, Point), String> {
            let mut p = c.params(&res);
            p.exc_omega = *omega;
            let model = Model::new(p).map_err(|e| e.to_string())?;
            let mut sim = Simulation::new(model.clone(), 0.0);
            let spec = RunSpec {
                periods: 2 * res.periods,
                samples_per_period: 4 * res.samples_per_period,
                ..run_spec(&res)
            };
            let traj = poincare::run(&mut sim, &spec).map_err(|e| e.to_string())?;
            let path = format!("{}/{name}.png", a.out);
            response_plot(
                &path,
                (960, 680),
                &model,
                &traj,
                2,
                "z",
                spec.samples_per_period,
            )
            .map_err(|_| format!("plotting {path}"))?;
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
                ..res
            };
            let pt = summarize(&pr, &point_res)?;
            progress(&started, &format!("point {name}"));
            Ok((format!("{} at ω = {omega} rad/s", c.label()), pt))
        })
        .collect::<Result<_, _>>()
        .map_err(run_err)?;

    // Plots.
    for s in &studies {
        for range in [Range::Paper, Range::Own] {
            let rows: Vec<&OmegaSweep> = s
                .configs
                .iter()
                .map(|(_, c)| find(&sweeps, c, range))
                .collect();
            overview_plot(
                &format!("{}/{}_{}.png", a.out, s.key, range.name()),
                s,
                &rows,
            )?;
        }
    }
    let balls_rows = |range: Range| -> Vec<(&str, &OmegaSweep)> {
        studies[2]
            .configs
            .iter()
            .map(|(l, c)| (l.as_str(), find(&sweeps, c, range)))
            .collect()
    };
    rms_plot(
        &format!("{}/fig15_rms_balls.png", a.out),
        &balls_rows(Range::Paper),
        &balls_rows(Range::Own),
    )?;
    param_plot(
        &format!("{}/fig11_tilt_sweeps.png", a.out),
        &param_jobs[..2],
        &param_sweeps[..2],
        "deflection angle (°)",
        180.0 / std::f64::consts::PI,
    )?;
    param_plot(
        &format!("{}/fig20_preload_sweeps.png", a.out),
        &param_jobs[2..],
        &param_sweeps[2..],
        "preload / F_p",
        1.0 / FP,
    )?;
    write_file(&format!("{}/sweeps.csv", a.out), &sweeps_csv(&sweeps))?;

    let elapsed = started.elapsed().as_secs_f64();
    let report = report(
        &res,
        &studies,
        &sweeps,
        &param_jobs,
        &param_sweeps,
        &point_results,
        elapsed,
        &a,
    );
    write_file(&a.report, &report)?;
    progress(&started, &format!("wrote {} and {}", a.out, a.report));
    Ok(())
}

fn class_series(points: &[Point], x: impl Fn(f64) -> f64, scale: f64) -> Vec<Series> {
    let mut groups: Vec<(usize, &'static str, Vec<(f64, f64)>)> = Vec::new();
    for p in points {
        let (c, label) = p.class.group();
        let i = match groups.iter().position(|g| g.0 == c) {
            Some(i) => i,
            None => {
                groups.push((c, label, Vec::new()));
                groups.len() - 1
            }
        };
        groups[i]
            .2
            .extend(p.pc_z.iter().map(|z| (x(p.value), z * scale)));
    }
    groups.sort_by_key(|g| g.0);
    groups
        .into_iter()
        .map(|(color, label, points)| Series {
            label: label.into(),
            points,
            dots: true,
            color,
        })
        .collect()
}

fn waterfall(points: &[Point], x_of: impl Fn(f64) -> f64) -> Vec<Series> {
    let amax = points
        .iter()
        .flat_map(|p| p.spectrum_z.iter().map(|q| q.1))
        .fold(0.0, f64::max)
        .max(1e-300);
    let spacing = if points.len() > 1 {
        (x_of(points[1].value) - x_of(points[0].value)).abs()
    } else {
        1.0
    };
    points
        .iter()
        .map(|p| Series {
            label: String::new(),
            points: p
                .spectrum_z
                .iter()
                .map(|(f, a)| (*f, x_of(p.value) + 4.0 * spacing * a / amax))
                .collect(),
            dots: false,
            color: 0,
        })
        .collect()
}

/// Rows: the study's configurations; columns: bifurcation diagram of z (up, down, points
/// coloured by motion type), RMS curves up and down, z spectrum waterfall (up).
fn overview_plot(path: &str, s: &Study, rows: &[&OmegaSweep]) -> CliResult {
    let mut panels: Vec<Panel> = Vec::new();
    for (sw, (label, _)) in rows.iter().zip(&s.configs) {
        let w_a = TAU * sw.f_axial;
        let (x, xl): (Box<dyn Fn(f64) -> f64>, String) = match sw.range {
            Range::Own => (
                Box::new(move |w| w / w_a),
                format!("ω / ω_axial (ω_axial = {:.0} rad/s)", w_a),
            ),
            Range::Paper => (Box::new(|w| w), "ω (rad/s)".into()),
        };
        for (dir, pts) in [("up", &sw.up), ("down", &sw.down)] {
            panels.push((
                format!("{label}: Poincaré z, sweep {dir}"),
                xl.clone(),
                "z (µm)".into(),
                class_series(pts, &x, 1e6),
            ));
        }
        let rot = 0.5 * Params::default().d_m;
        let mut rms_series = Vec::new();
        for (dir, pts, c) in [("up", &sw.up, 0), ("down", &sw.down, 1)] {
            rms_series.push(Series {
                label: format!("z {dir}"),
                points: pts.iter().map(|p| (x(p.value), 1e6 * p.rms[2])).collect(),
                dots: false,
                color: c,
            });
            rms_series.push(Series {
                label: format!("φ_y·d_m/2 {dir}"),
                points: pts
                    .iter()
                    .map(|p| (x(p.value), 1e6 * rot * p.rms[4]))
                    .collect(),
                dots: false,
                color: c + 2,
            });
        }
        panels.push((
            format!("{label}: RMS (eq. 25)"),
            xl.clone(),
            "RMS (µm)".into(),
            rms_series,
        ));
        panels.push((
            format!("{label}: z spectrum (up), height = amplitude"),
            "frequency / forcing frequency".into(),
            xl,
            waterfall(&sw.up, &x),
        ));
    }
    plot::grid(path, 4, (440, 310), &panels).map_err(|e| run_err(format!("plotting {path}: {e}")))
}

fn rms_plot(path: &str, paper: &[(&str, &OmegaSweep)], own: &[(&str, &OmegaSweep)]) -> CliResult {
    let series = |rows: &[(&str, &OmegaSweep)], normalise: bool, coord: usize| -> Vec<Series> {
        let mut out = Vec::new();
        for (i, (label, sw)) in rows.iter().enumerate() {
            let w_a = TAU * sw.f_axial;
            for (dir, pts) in [("up", &sw.up), ("down", &sw.down)] {
                out.push(Series {
                    label: format!("{label} {dir}"),
                    points: pts
                        .iter()
                        .map(|p| {
                            let x = if normalise { p.value / w_a } else { p.value };
                            (x, 1e6 * p.rms[coord] * if coord >= 3 { 0.021 } else { 1.0 })
                        })
                        .collect(),
                    dots: dir == "down",
                    color: i,
                });
            }
        }
        out
    };
    let panels: Vec<Panel> = vec![
        (
            "RMS z, paper's range (lines up, dots down)".into(),
            "ω (rad/s)".into(),
            "RMS z (µm)".into(),
            series(paper, false, 2),
        ),
        (
            "RMS φ_y·d_m/2, paper's range".into(),
            "ω (rad/s)".into(),
            "RMS (µm)".into(),
            series(paper, false, 4),
        ),
        (
            "RMS z, our model's range".into(),
            "ω (rad/s)".into(),
            "RMS z (µm)".into(),
            series(own, false, 2),
        ),
        (
            "RMS z against ω / ω_axial of each N".into(),
            "ω / ω_axial".into(),
            "RMS z (µm)".into(),
            series(own, true, 2),
        ),
    ];
    plot::grid(path, 2, (600, 420), &panels).map_err(|e| run_err(format!("plotting {path}: {e}")))
}

fn param_plot(
    path: &str,
    jobs: &[(&str, f64, Config, Vec<f64>)],
    results: &[Vec<Point>],
    xl: &str,
    scale: f64,
) -> CliResult {
    let mut panels: Vec<Panel> = Vec::new();
    for ((_, omega, c, _), pts) in jobs.iter().zip(results) {
        let x = |v: f64| v * scale;
        panels.push((
            format!("{} at ω = {omega} rad/s: Poincaré z", c.label()),
            xl.into(),
            "z (µm)".into(),
            class_series(pts, x, 1e6),
        ));
        panels.push((
            format!("ω = {omega} rad/s: z spectrum"),
            "frequency / forcing frequency".into(),
            xl.into(),
            waterfall(pts, x),
        ));
    }
    plot::grid(path, 2, (600, 420), &panels).map_err(|e| run_err(format!("plotting {path}: {e}")))
}

fn sweeps_csv(sweeps: &[OmegaSweep]) -> String {
    let mut s = String::from(
        "config,range,direction,exc_omega,omega_over_axial,motion,lyapunov_per_s,rms_x,rms_y,rms_z,rms_phi_x,rms_phi_y,min_contact,balls,harmonic_share\n",
    );
    for sw in sweeps {
        for (dir, pts) in [("up", &sw.up), ("down", &sw.down)] {
            for p in pts {
                let _ = write!(
                    s,
                    "\"{}\",{},{dir},{},{:.5},{},{},",
                    sw.config.label(),
                    sw.range.name(),
                    p.value,
                    p.value / (TAU * sw.f_axial),
                    p.class.label(),
                    p.lyapunov.map_or(String::new(), |l| format!("{l:.4e}"))
                );
                for r in p.rms {
                    let _ = write!(s, "{r:.5e},");
                }
                let _ = writeln!(s, "{},{},{:.4e}", p.min_contact, p.n_total, p.harmonic);
            }
        }
    }
    s
}

/// Statistics of a set of sweep points.
struct Stats {
    n: usize,
    p1: usize,
    pn: usize,
    settling: usize,
    quasi: usize,
    chaotic: usize,
    contact_loss: usize,
    harmonic_mean: f64,
    harmonic_max: f64,
    lyapunov_max: Option<(f64, f64)>,
}

impl Stats {
    fn of<'a>(points: impl Iterator<Item = &'a Point>) -> Stats {
        let mut s = Stats {
            n: 0,
            p1: 0,
            pn: 0,
            settling: 0,
            quasi: 0,
            chaotic: 0,
            contact_loss: 0,
            harmonic_mean: 0.0,
            harmonic_max: 0.0,
            lyapunov_max: None,
        };
        for p in points {
            s.n += 1;
            match p.class {
                Class::P1 => s.p1 += 1,
                Class::Pn(_) => s.pn += 1,
                Class::Settling => s.settling += 1,
                Class::Quasi => s.quasi += 1,
                Class::Chaotic => s.chaotic += 1,
            }
            if p.min_contact < p.n_total {
                s.contact_loss += 1;
            }
            s.harmonic_mean += p.harmonic;
            s.harmonic_max = s.harmonic_max.max(p.harmonic);
            if let Some(l) = p.lyapunov {
                if s.lyapunov_max.is_none_or(|(m, _)| l > m) {
                    s.lyapunov_max = Some((l, p.value));
                }
            }
        }
        if s.n > 0 {
            s.harmonic_mean /= s.n as f64;
        }
        s
    }
    fn pct(&self, k: usize) -> f64 {
        100.0 * k as f64 / self.n.max(1) as f64
    }
    /// Share of points that are not period-1 (settling period-1 counted as period-1).
    fn non_p1(&self) -> f64 {
        self.pct(self.pn + self.quasi + self.chaotic)
    }
}

fn both(sw: &OmegaSweep) -> Stats {
    Stats::of(sw.up.iter().chain(&sw.down))
}

/// Runs of consecutive flagged points as "a–b" intervals of their values.
fn intervals(
    points: &[Point],
    flag: impl Fn(&Point) -> bool,
    fmt: impl Fn(f64) -> String,
) -> String {
    let mut out: Vec<String> = Vec::new();
    let mut i = 0;
    while i < points.len() {
        if flag(&points[i]) {
            let j0 = i;
            while i + 1 < points.len() && flag(&points[i + 1]) {
                i += 1;
            }
            out.push(if i == j0 {
                fmt(points[j0].value)
            } else {
                format!("{}–{}", fmt(points[j0].value), fmt(points[i].value))
            });
        }
        i += 1;
    }
    if out.is_empty() {
        "none".into()
    } else {
        out.join(", ")
    }
}

/// Monotone trend of a sequence: +1 rising, −1 falling, 0 otherwise; and whether last > first.
fn trend(v: &[f64]) -> (i32, bool) {
    let rising = v.windows(2).all(|w| w[1] >= w[0]);
    let falling = v.windows(2).all(|w| w[1] <= w[0]);
    let t = if rising && !falling {
        1
    } else if falling && !rising {
        -1
    } else {
        0
    };
    (t, v.last() > v.first())
}

fn verdict(reproduced: bool, partly: bool) -> &'static str {
    if reproduced {
        "**Reproduced**"
    } else if partly {
        "**Partly reproduced**"
    } else {
        "**Not reproduced**"
    }
}

/// The hysteresis band of an up/down pair: points where the RMS magnitudes differ by more than
/// 10 % of the larger, and the largest neighbour-to-neighbour RMS ratio in each direction.
fn jumps(sw: &OmegaSweep, x: &dyn Fn(f64) -> String) -> (String, usize, String) {
    let differ: Vec<Point> = sw
        .up
        .iter()
        .zip(&sw.down)
        .map(|(u, d)| {
            let mut p = u.clone();
            p.harmonic =
                ((u.rms_all - d.rms_all).abs() / u.rms_all.max(d.rms_all).max(1e-300)).min(1.0);
            p
        })
        .collect();
    let n = differ.iter().filter(|p| p.harmonic > 0.1).count();
    let band = intervals(&differ, |p| p.harmonic > 0.1, x);
    let mut steps = Vec::new();
    for (dir, pts) in [("up", &sw.up), ("down", &sw.down)] {
        let best = pts
            .windows(2)
            .map(|w| {
                let r = (w[1].rms_all / w[0].rms_all.max(1e-300))
                    .max(w[0].rms_all / w[1].rms_all.max(1e-300));
                (r, w[0].value, w[1].value)
            })
            .fold((1.0, 0.0, 0.0), |a, b| if b.0 > a.0 { b } else { a });
        steps.push(format!(
            "{dir}: ×{:.2} between {} and {}",
            best.0,
            x(best.1),
            x(best.2)
        ));
    }
    (band, n, steps.join("; "))
}

/// RMS peak of coordinate `coord` in the up sweep: (ω, RMS).
fn peak(points: &[Point], coord: usize) -> (f64, f64) {
    points
        .iter()
        .map(|p| (p.value, p.rms[coord]))
        .fold((0.0, 0.0), |a, b| if b.1 > a.1 { b } else { a })
}

#[allow(clippy::too_many_arguments)]
fn report(
    res: &Resolution,
    studies: &[Study],
    sweeps: &[OmegaSweep],
    param_jobs: &[(&str, f64, Config, Vec<f64>)],
    param_sweeps: &[Vec<Point>],
    point_results: &[(String, Point)],
    elapsed: f64,
    a: &FiguresArgs,
) -> String {
    let mut r = String::new();
    let d0 = Model::new(Params::default()).expect("the default model builds");
    let f0 = d0.derived().f_nat;
    let _ = writeln!(r, "# Our model against the paper's Section 3\n");
    let _ = writeln!(
        r,
        "Generated by `cargo xtask figures` (`ballscrew figures --out {} --report {}`); every number below \
         comes from that run. Do not edit by hand: change `src/bin/ballscrew/figures.rs` and rerun.\n",
        a.out, a.report
    );
    let _ = writeln!(r, "## What was run\n");
    let _ = writeln!(
        r,
        "- Resolution: **{}**. ω sweeps: {} points over our model's range [{}, {}] rad/s and {} points over the \
         paper's range [{}, {}] rad/s, each by continuation **up and down** (each point starts from its \
         neighbour's last state). Parameter sweeps at fixed ω: {} points. Transient: the larger of {} forcing \
         periods and {} s (the slowest linear decay time is 2m/c_r ≈ 0.19 s, so 1 s leaves e^(−5) of a start \
         error); then {} sampled periods, {} samples per period. Adaptive solver, rel_tol = {:e} \
         (the model default is 1e-8). Wall time of this run: **{:.0} s** ({:.1} min).",
        res.name,
        res.own_points,
        OWN.0,
        OWN.1,
        res.paper_points,
        PAPER.0,
        PAPER.1,
        res.param_points,
        res.transient_periods,
        res.transient_time,
        res.periods,
        res.samples_per_period,
        res.rel_tol,
        elapsed,
        elapsed / 60.0
    );
    let _ = writeln!(
        r,
        "- Full resolution: `cargo run --release --bin ballscrew -- figures --full` (500 / 341-point sweeps, 2 s \
         transients, 100 sampled periods, rtol 1e-8, period tolerance 1e-4, Lyapunov over ≥ 200 periods): \
         roughly 50–100× this run's cost (11× the points, about twice the simulated time per point, a tighter \
         tolerance), hours on a 2-core machine; split it with the `bifurcation`/`classify` \
         commands and `--shard` if needed."
    );
    let _ = writeln!(
        r,
        "- Motion type at each point: **period-n** when the Poincaré points repeat every n ≤ 16 periods to \
         {:e} of the response amplitude; otherwise the largest Lyapunov exponent λ (Benettin, over max({} \
         periods, {} s)) decides: **chaotic** when λ > 0.01 nepers per forcing period, **period-1 (settling)** \
         when λ < {} 1/s (a periodic orbit still converging at about the linear decay rate, counted with \
         period-1), else **quasi-periodic**. \"Balls lose contact\": fewer than 2N balls loaded at some \
         sampled instant. \"Harmonic share\": the part of the response energy (all five coordinates, \
         rotations times d_m/2) not at the forcing frequency.",
        res.tol, res.lyapunov_min_periods, res.lyapunov_time, SETTLING
    );
    let _ = writeln!(
        r,
        "- Coarse grids can miss narrow windows of chaos or period-n motion, and a jump is only located \
         to within one grid step. The per-point data are in `sweeps.csv` next to the figures.\n"
    );
    let _ = writeln!(
        r,
        "## The frequency scale: why our figures are not the paper's\n"
    );
    let _ = writeln!(
        r,
        "With Hertz stiffness from the geometry (stiffness_factor = 1) the default model's natural frequencies \
         are {:.0}, {:.0} Hz (rocking, {:.0} rad/s), {:.0}, {:.0} Hz (radial, {:.0} rad/s) and {:.0} Hz (axial, \
         {:.0} rad/s). The paper's rig resonances are 65.9 Hz (y) and 102 Hz (z), i.e. ≈ 414 and 641 rad/s, and \
         its Section 3 narrative places the resonance near [610, 760] rad/s. Its ω range [100, 1800] rad/s \
         (16–286 Hz) therefore lies around and above its resonance, but for our model it covers only the \
         rocking modes: our radial and axial resonances are 4–6× above the paper's whole range. Each study is \
         therefore run twice: on the paper's range (figures `*_paper.png`, against ω) and on [{}, {}] rad/s \
         (figures `*_own.png`, against ω/ω_axial of each configuration). We did not tune stiffness_factor to \
         move our resonances onto the paper's (the paper's 102 Hz includes the shaft and supports, which this \
         5-DOF model does not have).\n\n\
         A second scale matters as much: two Hertz sections preloaded against each other carry a quasi-static \
         axial force of about 2^1.5·F_preload ≈ {:.0} N before one section unloads completely. Every F0 of \
         the paper's studies except 3000 N exceeds it, so wherever the response is quasi-static (below our \
         axial resonance, which includes the paper's whole ω range) balls lose contact in every forcing period, \
         far from any resonance too, and the motion is an impacting one; the \"balls lose contact\" columns \
         below show where this happens. The excitation moment l·F0 acts too: at F0 = 3000 N it is {:.0} N·m, \
         and with the rocking stiffness I_y·(2π·f_1)² it tilts the shaft quasi-statically by ≈ {:.3}°, more \
         than the 0.02° held tilt that already unloads balls (see the natural frequencies below). So at every \
         F0 studied balls lose contact somewhere in each period below the resonances.\n",
        f0[0],
        f0[1],
        TAU * f0[0],
        f0[2],
        f0[3],
        TAU * f0[2],
        f0[4],
        TAU * f0[4],
        OWN.0,
        OWN.1,
        2f64.powf(1.5) * FP,
        d0.params().exc_arm * 3000.0,
        (d0.params().exc_arm * 3000.0 / (d0.params().I_y * (TAU * f0[0]).powi(2))).to_degrees()
    );

    // Natural frequencies of every configuration.
    let _ = writeln!(
        r,
        "### Natural frequencies of the studied configurations (Hz)\n"
    );
    let _ = writeln!(
        r,
        "| configuration | f1 | f2 | f3 | f4 | f5 | axial |\n|---|---|---|---|---|---|---|"
    );
    let mut seen: Vec<Config> = Vec::new();
    for s in studies {
        for (_, c) in &s.configs {
            if seen.contains(c) {
                continue;
            }
            seen.push(*c);
            let sw = find(sweeps, c, Range::Own);
            let f = sw.f_nat;
            let _ = writeln!(
                r,
                "| {} | {:.1} | {:.1} | {:.1} | {:.1} | {:.1} | {:.1} |",
                c.label(),
                f[0],
                f[1],
                f[2],
                f[3],
                f[4],
                sw.f_axial
            );
        }
    }
    let _ = writeln!(r);

    // Study tables.
    for s in studies {
        let _ = writeln!(r, "## {}\n", s.title);
        for range in [Range::Paper, Range::Own] {
            let _ = writeln!(
                r,
                "{} range, `{}_{}.png` (rows: {}; columns: Poincaré z up, down, RMS, z spectrum):\n",
                match range {
                    Range::Paper => "Paper's",
                    Range::Own => "Our model's",
                },
                s.key,
                range.name(),
                s.what
            );
            let _ = writeln!(
                r,
                "| {} | period-1 % | period-n % | quasi-periodic % | chaotic % | not period-1 % | balls lose contact % | harmonic share mean / max | largest λ (1/s) at ω | RMS z peak: ω (rad/s), µm | hysteresis (up ≠ down by > 10 %) |\n|---|---|---|---|---|---|---|---|---|---|---|",
                s.what
            );
            for (label, c) in &s.configs {
                let sw = find(&sweeps, c, range);
                let st = both(sw);
                let (pw, pv) = peak(&sw.up, 2);
                let (band, _, _) = jumps(sw, &|w| format!("{w:.0}"));
                let _ = writeln!(
                    r,
                    "| {label} | {:.0} | {:.0} | {:.0} | {:.0} | {:.0} | {:.0} | {:.3} / {:.3} | {} | {:.0}, {:.2} | {} |",
                    st.pct(st.p1 + st.settling),
                    st.pct(st.pn),
                    st.pct(st.quasi),
                    st.pct(st.chaotic),
                    st.non_p1(),
                    st.pct(st.contact_loss),
                    st.harmonic_mean,
                    st.harmonic_max,
                    st.lyapunov_max
                        .map_or("—".into(), |(l, w)| format!("{l:.1} at {w:.0}")),
                    pw,
                    1e6 * pv,
                    band
                );
            }
            let _ = writeln!(r);
        }
    }

    // Claim by claim.
    let _ = writeln!(r, "## The paper's claims, one by one\n");
    let get = |si: usize, range: Range| -> Vec<&OmegaSweep> {
        studies[si]
            .configs
            .iter()
            .map(|(_, c)| find(&sweeps, c, range))
            .collect()
    };
    let nonp1 = |v: &[&OmegaSweep]| -> Vec<f64> { v.iter().map(|s| both(s).non_p1()).collect() };
    let loss = |v: &[&OmegaSweep]| -> Vec<f64> {
        v.iter()
            .map(|s| {
                let st = both(s);
                st.pct(st.contact_loss)
            })
            .collect()
    };
    let harm =
        |v: &[&OmegaSweep]| -> Vec<f64> { v.iter().map(|s| both(s).harmonic_mean).collect() };
    let lmax = |v: &[&OmegaSweep]| -> Vec<f64> {
        v.iter()
            .map(|s| both(s).lyapunov_max.map_or(f64::NEG_INFINITY, |l| l.0))
            .collect()
    };
    let list = |v: &[f64], f: &dyn Fn(f64) -> String| -> String {
        v.iter().map(|x| f(*x)).collect::<Vec<_>>().join(" → ")
    };
    let pct0 = |x: f64| format!("{x:.0} %");
    let f3 = |x: f64| format!("{x:.3}");
    let lam = |x: f64| {
        if x.is_finite() {
            format!("{x:.1}")
        } else {
            "—".into()
        }
    };

    // 1. N.
    {
        let own = get(2, Range::Own);
        let paper = get(2, Range::Paper);
        let fa: Vec<f64> = own.iter().map(|s| s.f_axial).collect();
        let fr: Vec<f64> = own.iter().map(|s| s.f_nat[0]).collect();
        let pk_own: Vec<f64> = own.iter().map(|s| peak(&s.up, 2).0).collect();
        let pk_phi: Vec<f64> = paper.iter().map(|s| peak(&s.up, 4).0).collect();
        let amp_own: Vec<f64> = own.iter().map(|s| peak(&s.up, 2).1 * 1e6).collect();
        let (tf, _) = trend(&fa);
        let (tr_, _) = trend(&fr);
        let (tp, _) = trend(&pk_own);
        let (tq, _) = trend(&pk_phi);
        let (ta, _) = trend(&amp_own);
        let _ = writeln!(
            r,
            "### \"The number of balls can change the resonance frequency; it increases with N\" (Figs. 14–15, conclusion 3)\n\n\
             {} Linearised: the rocking frequency goes {} Hz and the axial {} Hz for N = 10, 23, 36 (stiffness \
             grows with N at the same preload per section). In the nonlinear sweeps at F0 = 6000 N the RMS-z \
             peak (up sweep) lies at ω = {} rad/s on our range and the RMS-φ_y peak at ω = {} rad/s on the \
             paper's range. The paper also says the peak value rises with N (Fig. 15): our RMS-z peak values \
             are {} µm ({}). (Fig. 15, `fig15_rms_balls.png`.) The rule: reproduced when the linear frequencies \
             and both peak locations rise with N. A peak at the end of a range ({} or {} rad/s) only says the \
             resonance branch, bent to higher ω, continues beyond it.\n",
            verdict(tf == 1 && tr_ == 1 && tp == 1 && tq == 1, tf == 1),
            list(&fr, &|x| format!("{x:.0}")),
            list(&fa, &|x| format!("{x:.0}")),
            list(&pk_own, &|x| format!("{x:.0}")),
            list(&pk_phi, &|x| format!("{x:.0}")),
            list(&amp_own, &|x| format!("{x:.2}")),
            if ta == 1 { "rising with N, as the paper says" } else { "not rising monotonically with N" },
            OWN.1,
            PAPER.1
        );
    }
    // 2. Preload.
    {
        let mut lines = String::new();
        let mut ok = 0;
        let mut part = 0;
        for range in [Range::Paper, Range::Own] {
            let v = get(3, range);
            let np = nonp1(&v);
            let lm = lmax(&v);
            let cl = loss(&v);
            let hm = harm(&v);
            let (t, down) = trend(&np);
            let better_end =
                np.last() < np.first() || (np.last() == np.first() && hm.last() < hm.first());
            if t == -1 && better_end {
                ok += 1;
            } else if better_end {
                part += 1;
            }
            let _ = down;
            let _ = writeln!(
                lines,
                "- {} range, preload 1.0 → 1.8 F_p: not period-1 {}; largest λ {} 1/s; balls lose contact at {}; harmonic share {}.",
                range.name(),
                list(&np, &pct0),
                list(&lm, &lam),
                list(&cl, &pct0),
                list(&hm, &f3)
            );
        }
        let p = &param_sweeps[2..];
        for ((_, omega, _, _), pts) in param_jobs[2..].iter().zip(p) {
            let _ = writeln!(
                lines,
                "- Preload swept 1.0 → 1.8 F_p at ω = {omega} rad/s (Fig. 20, `fig20_preload_sweeps.png`): chaotic at {}; quasi-periodic at {}; period-1 at {}.",
                intervals(pts, |q| q.class == Class::Chaotic, |v| format!("{:.2}", v / FP)),
                intervals(pts, |q| q.class == Class::Quasi, |v| format!("{:.2}", v / FP)),
                intervals(pts, |q| q.class.periodic(), |v| format!("{:.2}", v / FP)),
            );
        }
        let _ = writeln!(
            r,
            "### \"The preload can improve the dynamics\"; only period-1 and quasi-periodic motion at ≥ 1.6 F_p (Figs. 18–20, conclusion 3)\n\n\
             {} (rule: reproduced on a range when the share of points that are not period-1 falls monotonically \
             from 1.0 to 1.8 F_p and is lower at the end; partly when only lower at the end). At F0 = 15000 N:\n\n{}",
            verdict(ok == 2, ok + part > 0),
            lines
        );
    }
    // 3. F0 and tilt.
    for (si, name, claim) in [
        (0usize, "F0 3000 → 15000 N", "\"Excitation amplitude enhances the nonlinear properties\" (Figs. 3–9, conclusion 3)"),
        (1usize, "tilt 0 → 0.02° → 0.5°", "\"The deflection angle enhances the nonlinear properties\" (Figs. 10–13, conclusion 3)"),
    ] {
        let mut lines = String::new();
        let mut ok = 0;
        let mut part = 0;
        for range in [Range::Paper, Range::Own] {
            let v = get(si, range);
            let np = nonp1(&v);
            let cl = loss(&v);
            let hm = harm(&v);
            let (t1, e1) = trend(&np);
            let (t2, e2) = trend(&hm);
            let above = |v: &[f64]| v.iter().skip(1).any(|x| *x > v[0]);
            if (t1 == 1 || t2 == 1) && e1 && e2 {
                ok += 1;
            } else if above(&np) || above(&hm) {
                part += 1;
            }
            let _ = writeln!(
                lines,
                "- {} range, {name}: not period-1 {}; balls lose contact at {}; harmonic share {}; largest λ {} 1/s.",
                range.name(),
                list(&np, &pct0),
                list(&cl, &pct0),
                list(&hm, &f3),
                list(&lmax(&v), &lam)
            );
        }
        if si == 1 {
            for ((_, omega, _, _), pts) in param_jobs[..2].iter().zip(&param_sweeps[..2]) {
                let _ = writeln!(
                    lines,
                    "- Tilt swept 0 → 0.5° at ω = {omega} rad/s (Fig. 11, `fig11_tilt_sweeps.png`): period-1 at {}; quasi-periodic at {}; chaotic at {}; period-n at {} (degrees).",
                    intervals(pts, |q| q.class.periodic(), |v| format!("{:.3}", v.to_degrees())),
                    intervals(pts, |q| q.class == Class::Quasi, |v| format!("{:.3}", v.to_degrees())),
                    intervals(pts, |q| q.class == Class::Chaotic, |v| format!("{:.3}", v.to_degrees())),
                    intervals(pts, |q| matches!(q.class, Class::Pn(_)), |v| format!("{:.3}", v.to_degrees())),
                );
            }
            // How far a held tilt loads the contacts at rest, against the static rating.
            for deg in [0.02_f64, 0.1, 0.5] {
                let p = Params { deflection_angle: deg.to_radians(), ..Params::default() };
                if let Ok(m) = Model::new(p) {
                    let c = m.contact_state(&m.derived().q_eq);
                    let p_max = m.max_pressure(c.q_max);
                    let _ = writeln!(
                        lines,
                        "- At rest with {deg}° held: M_hold = {:.0} N·m, {} of 46 balls loaded, Q_max = {:.0} N, \
                         p_max = {:.2} GPa ({} p_limit = {:.1} GPa{}).",
                        m.derived().M_hold,
                        c.n_contact,
                        c.q_max,
                        p_max / 1e9,
                        if p_max > m.params().p_limit { "above" } else { "below" },
                        m.params().p_limit / 1e9,
                        if p_max > m.params().p_limit {
                            ": the contacts would yield, so this tilt lies outside the elastic Hertz model's validity"
                        } else {
                            ""
                        }
                    );
                }
            }
        }
        let _ = writeln!(
            r,
            "### {claim}\n\n{} (rule: reproduced on a range when the share of non-period-1 points or the harmonic \
             share rises monotonically and both are higher at the end; partly when some larger setting has a \
             higher non-period-1 or harmonic share than the smallest).\n\n{}",
            verdict(ok == 2, ok + part > 0),
            lines
        );
    }
    // 4. Jumps.
    {
        let mut lines = String::new();
        let mut total = 0;
        for s in studies {
            for range in [Range::Paper, Range::Own] {
                for (label, c) in &s.configs {
                    let sw = find(&sweeps, c, range);
                    let (band, n, steps) = jumps(sw, &|w| format!("{w:.0}"));
                    total += n;
                    if n > 0 {
                        let _ = writeln!(
                            lines,
                            "| {} | {label} | {} | {band} | {steps} |",
                            s.key,
                            range.name()
                        );
                    }
                }
            }
        }
        let _ = writeln!(
            r,
            "### \"Jump discontinuity\" (conclusion 1; Figs. 3, 14, 16 below the resonance)\n\n\
             {} A jump shows as up and down continuation reaching different responses at the same ω \
             (hysteresis). Configurations with points where the RMS magnitudes of the two sweeps differ by more \
             than 10 %, with the largest RMS step between neighbouring points in each direction (ω in rad/s):\n\n\
             | study | configuration | range | hysteresis at ω | largest neighbour step |\n|---|---|---|---|---|\n{}",
            if total > 0 {
                "**Reproduced** (jumps exist), but at our model's frequencies, not the paper's."
            } else {
                "**Not reproduced**: up and down continuation agree everywhere at this resolution."
            },
            if lines.is_empty() { "| — | — | — | none | — |\n".to_string() } else { lines }
        );
        let _ = writeln!(
            r,
            "Which way the resonances bend (RMS-z maximum of the up and of the down sweep, amplitude study; an up \
             maximum above the down maximum means the peak leans to higher ω, hardening; a maximum at the end \
             of a range means the branch continues beyond it):\n\n\
             | F0 | range | up maximum: ω (rad/s), ω/ω_axial, µm | down maximum: ω, ω/ω_axial, µm | bends |\n|---|---|---|---|---|"
        );
        for (label, c) in &studies[0].configs {
            for range in [Range::Paper, Range::Own] {
                let sw = find(sweeps, c, range);
                let w_a = TAU * sw.f_axial;
                let (wu, au) = peak(&sw.up, 2);
                let (wd, ad) = peak(&sw.down, 2);
                let _ = writeln!(
                    r,
                    "| {label} | {} | {wu:.0}, {:.3}, {:.1} | {wd:.0}, {:.3}, {:.1} | {} |",
                    range.name(),
                    wu / w_a,
                    1e6 * au,
                    wd / w_a,
                    1e6 * ad,
                    if wu > wd {
                        "to higher ω (hardening)"
                    } else if wu < wd {
                        "to lower ω (softening)"
                    } else {
                        "—"
                    }
                );
            }
        }
        let _ = writeln!(r);
    }
    // 5. Chaos.
    {
        let mut lines = String::new();
        let mut any = false;
        for s in studies {
            for range in [Range::Paper, Range::Own] {
                for (label, c) in &s.configs {
                    let sw = find(&sweeps, c, range);
                    let st = both(sw);
                    if st.chaotic + st.quasi + st.pn > 0 {
                        any |= st.chaotic > 0;
                        let f = |w: f64| format!("{w:.0}");
                        let _ = writeln!(
                            lines,
                            "| {} | {label} | {} | {} | {} | {} |",
                            s.key,
                            range.name(),
                            intervals(&sw.up, |q| q.class == Class::Chaotic, f),
                            intervals(&sw.up, |q| q.class == Class::Quasi, f),
                            intervals(&sw.up, |q| matches!(q.class, Class::Pn(_)), f),
                        );
                    }
                }
            }
        }
        let _ = writeln!(
            r,
            "### \"Period-n, quasi-periodic and chaotic motion\" (conclusion 1; chaos near the resonance, Fig. 3)\n\n\
             {} Where the up sweeps are not period-1 (ω in rad/s; configurations with only period-1 points are \
             left out):\n\n| study | configuration | range | chaotic (λ > 0) | quasi-periodic | period-n |\n|---|---|---|---|---|---|\n{}",
            if any {
                "**Reproduced** in kind: positive Lyapunov exponents occur, at the ω listed (our resonances, not the paper's)."
            } else {
                "**Not reproduced**: no point has a positive largest Lyapunov exponent at this resolution."
            },
            if lines.is_empty() { "| — | — | — | none | none | none |\n".to_string() } else { lines }
        );
    }
    // 6. Conclusion 2: range of influence.
    {
        let changed = |a: &OmegaSweep, b: &OmegaSweep| -> f64 {
            let n = a.up.len().min(b.up.len());
            let k =
                a.up.iter()
                    .zip(&b.up)
                    .filter(|(p, q)| {
                        let (ra, rb) = (p.rms_all / a.config.f0, q.rms_all / b.config.f0);
                        p.class.group().0 != q.class.group().0 || (ra - rb).abs() > 0.2 * ra.max(rb)
                    })
                    .count();
            100.0 * k as f64 / n.max(1) as f64
        };
        let mut lines = String::new();
        let mut shares = Vec::new();
        for (si, what) in [
            (0usize, "F0 3000 vs 15000 N"),
            (1, "tilt 0 vs 0.5°"),
            (2, "N 10 vs 36"),
            (3, "preload 1.0 vs 1.8 F_p"),
        ] {
            for range in [Range::Paper, Range::Own] {
                let v = get(si, range);
                let c = changed(v[0], v[v.len() - 1]);
                if range == Range::Own {
                    shares.push(c);
                }
                let _ = writeln!(lines, "| {what} | {} | {c:.0} % |", range.name());
            }
        }
        // shares (our range): F0, tilt, N, preload.
        let limited = [shares[2], shares[3]].iter().filter(|x| **x < 50.0).count();
        let wide = shares[0] >= 80.0;
        let _ = writeln!(
            r,
            "### \"Excitation amplitude affects the whole frequency range; preload and N only a limited range\" (conclusion 2)\n\n\
             {} (rule: reproduced when on our range the F0 change alters ≥ 80 % of the ω points and the N and \
             preload changes each < 50 %; partly when only one of N and preload stays below 50 %). Share of ω points (up sweeps) where the two extreme settings differ in \
             motion type or by more than 20 % in RMS magnitude per newton of F0:\n\n| change | range | ω points changed |\n|---|---|---|\n{}",
            verdict(wide && limited == 2, wide && limited == 1),
            lines
        );
    }
    // Single points.
    {
        let _ = writeln!(
            r,
            "### The paper's single operating points (Figs. 7, 8, 9, 12, 13, 21; `figNN_*.png`, four panels of z)\n\n\
             | point | paper | ours | λ (1/s) | balls in contact (min of 2N) | harmonic share |\n|---|---|---|---|---|---|"
        );
        let paper_says = [
            "period-1",
            "quasi-periodic (\"finite points\")",
            "(not stated)",
            "quasi-periodic",
            "(not stated)",
            "chaotic",
            "period-1",
            "quasi-periodic",
            "period-1",
            "quasi-periodic",
            "quasi-periodic",
        ];
        for ((label, p), says) in point_results.iter().zip(paper_says) {
            let _ = writeln!(
                r,
                "| {label} | {says} | {} | {} | {} of {} | {:.3} |",
                p.class.label(),
                p.lyapunov.map_or("—".into(), |l| format!("{l:.1}")),
                p.min_contact,
                p.n_total,
                p.harmonic
            );
        }
        let _ = writeln!(
            r,
            "\nThese ω lie near our rocking resonance ({:.0} rad/s) and far below our radial and axial ones, \
             while for the paper they are above its axial rig resonance; agreement or disagreement of the motion \
             type here says little about the model's physics.\n",
            TAU * f0[0]
        );
    }
    let _ = writeln!(
        r,
        "## Inconsistencies in the paper noticed on the way\n\n\
         - Section 3.4 says the preload sweeps of Fig. 20 are at \"ω = 1585 rad/s and ω = 1585 rad/s\"; the caption \
         gives 1585 and 1680 rad/s (used here), and calls preload a \"deflection angle preload\" control parameter.\n\
         - Section 4: the half-power points of the z-axis FRF, 96.85 and 101.2 Hz, do not bracket its peak at \
         102 Hz, so they cannot be the two half-power frequencies of that peak; the damping ratio \
         (101.2 − 96.85)/(2·102) = 0.0213 is nonetheless the one the paper (and MODEL.md) uses.\n\
         - Section 3.1 calls a Poincaré section with \"finite points\" quasi-periodic (Fig. 7c2); finitely many \
         points mean period-n motion, a quasi-periodic section is a closed curve.\n\
         - Section 3.2: \"with the increase in excitation amplitude, the motion enters quasiperiodic motion in \
         [1047, 1090] rad/s\" in a study where the amplitude is fixed at 6000 N and ω varies.\n\
         - Section 3.3 says the resonance frequency is reduced as N decreases and, a sentence later, increases with \
         N: the same statement; but Fig. 16's caption orders (a) N = 36, (b) N = 10 while the text describes \
         (b) as the decrease \"from N = 36 to N = 10\".\n\
         - The paper's 102 Hz axial frequency is a rig frequency; with Table 1's geometry and Hertz theory the \
         contact stiffness alone gives {:.0} Hz for the shaft mass of 5.84 kg (see README, stiffness_factor).\n",
        f0[4]
    );
    r
}
