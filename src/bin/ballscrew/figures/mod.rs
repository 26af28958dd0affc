//! `ballscrew figures`: the paper's Section 3 studies (excitation amplitude, deflection angle,
//! number of balls, preload) on our model, on the paper's ω range and where our model's own
//! resonances are, with the plots in `--out` and the claim-by-claim comparison in `--report`.
//! Every number in the report is computed here from the runs; the verdicts follow the fixed
//! rules of `ballscrew::analysis::verdict`, stated next to them, so a run at another resolution
//! rewrites them consistently.
//!
//! This module holds the studies and their types; `jobs` runs them (brute-force sweeps and the
//! continued period-1 branches), `plots` draws them, `report` writes `sweeps.csv` and the
//! Markdown comparison, `continued` writes `branches.csv` and the report's continuation section.

mod continued;
mod jobs;
mod plots;
mod report;

use super::{run_err, write_file, CliResult};
use ballscrew::analysis::verdict::Class;
use ballscrew::model::{Model, Params};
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
    /// Points of every ω sweep (both ranges, up and down), instead of the resolution's
    /// (default 44 / 33); 2 to 2000. The cost grows about linearly with it.
    #[arg(long, value_name = "N")]
    omega_points: Option<usize>,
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
    /// The ω points were set by `--omega-points`.
    custom_omega: bool,
    /// Seeds of the multi-start continuation of the period-1 branches over our model's range
    /// and over the paper's range, and its solver tolerance on our range (on the paper's, the
    /// sweeps' `rel_tol`: there the motion is impacting, each map costs many small steps, and
    /// the branches wind).
    seeds_own: usize,
    seeds_paper: usize,
    cont_rel_tol: f64,
    /// Most points of one continued run on our range and on the paper's.
    cont_max_points: usize,
    cont_max_points_paper: usize,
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
    custom_omega: false,
    seeds_own: 2,
    seeds_paper: 2,
    cont_rel_tol: 1e-5,
    cont_max_points: 6,
    cont_max_points_paper: 6,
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
    custom_omega: false,
    seeds_own: 24,
    seeds_paper: 18,
    cont_rel_tol: 1e-8,
    cont_max_points: 2000,
    cont_max_points_paper: 300,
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
    custom_omega: false,
    seeds_own: 48,
    seeds_paper: 36,
    cont_rel_tol: 1e-8,
    cont_max_points: 5000,
    cont_max_points_paper: 1000,
};

/// Our model's ω range (rad/s): past the axial resonance (≈ 9930 rad/s).
const OWN: (f64, f64) = (500.0, 12000.0);
/// The paper's ω range (rad/s), Figs. 3–21.
const PAPER: (f64, f64) = (100.0, 1800.0);
/// The paper's preload F_p (N).
const FP: f64 = 1690.0;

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
    /// The state at the end of the run (phase 0): a start state for the continuation.
    end_state: ballscrew::model::State,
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
    fn seeds(&self, res: &Resolution) -> usize {
        match self {
            Range::Own => res.seeds_own,
            Range::Paper => res.seeds_paper,
        }
    }
    /// Solver tolerance and most points per run of the continuation on this range.
    fn continuation(&self, res: &Resolution) -> (f64, usize) {
        match self {
            Range::Own => (res.cont_rel_tol, res.cont_max_points),
            Range::Paper => (res.rel_tol.max(res.cont_rel_tol), res.cont_max_points_paper),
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
    let mut res = if a.quick {
        QUICK
    } else if a.full {
        FULL
    } else {
        DEFAULT
    };
    if let Some(n) = a.omega_points {
        if !(2..=2000).contains(&n) {
            return super::param(format!("--omega-points {n} must be between 2 and 2000"));
        }
        res.own_points = n;
        res.paper_points = n;
        res.custom_omega = true;
    }
    let machine = machine();
    let started = Instant::now();
    std::fs::create_dir_all(&a.out).map_err(|e| run_err(format!("creating {}: {e}", a.out)))?;
    let studies = studies();
    let runs = jobs::run_all(&res, &studies, &started)?;
    plots::write_all(&a.out, &studies, &runs)?;
    write_file(
        &format!("{}/sweeps.csv", a.out),
        &report::sweeps_csv(&runs.sweeps),
    )?;
    write_file(
        &format!("{}/branches.csv", a.out),
        &continued::branches_csv(&runs),
    )?;
    write_file(
        &format!("{}/bifurcations.csv", a.out),
        &continued::bifurcations_csv(&runs),
    )?;
    let elapsed = started.elapsed().as_secs_f64();
    let text = report::report(&res, &studies, &runs, elapsed, &machine, &a);
    write_file(&a.report, &text)?;
    progress(&started, &format!("wrote {} and {}", a.out, a.report));
    Ok(())
}

/// Where the run's wall time was measured: threads, CPU model and the load average at the start
/// (Linux `/proc`; left out where unavailable), as ", 2 threads on …, load average 3.1 at start".
fn machine() -> String {
    let mut s = format!(", {} threads", rayon::current_num_threads());
    if let Ok(info) = std::fs::read_to_string("/proc/cpuinfo") {
        if let Some(model) = info
            .lines()
            .find(|l| l.starts_with("model name"))
            .and_then(|l| l.split(':').nth(1))
        {
            let _ = write!(s, " on {}", model.trim());
        }
    }
    if let Ok(load) = std::fs::read_to_string("/proc/loadavg") {
        if let Some(one) = load.split_whitespace().next() {
            let _ = write!(s, ", load average {one} when it started (a shared machine)");
        }
    }
    s
}
