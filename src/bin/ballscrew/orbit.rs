//! `ballscrew orbit` (one periodic orbit and its Floquet multipliers) and `ballscrew continue`
//! (a branch of orbits by pseudo-arclength continuation, with its bifurcation points).

use super::{param, params_from, plot_result, run_err, write_file, CliResult, ModelArgs};
use ballscrew::analysis::attractor::{self, AttractorOptions};
use ballscrew::analysis::branches;
use ballscrew::analysis::coexist;
use ballscrew::analysis::continuation::{
    self, BallScrewFamily, Bifurcation, Branch, ContOptions, Family,
};
use ballscrew::analysis::orbit::{
    self, BallScrew, ForcedSystem, Orbit, ShootOptions, BALLSCREW_AUG,
};
use ballscrew::analysis::{setter, STATE_NAMES};
use ballscrew::model::{Model, Params, N_STATE};
use clap::Args;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use plotters::prelude::*;
use serde_json::{json, Value};
use std::fmt::Write as _;

/// The transient of the first seed at each value of `--seeds` (the orbit nearest rest, e.g.
/// the non-resonant branch of a hysteresis loop), in forcing periods, unless
/// `--transient-periods` says otherwise.
const SHORT_SEED_PERIODS: u64 = 20;

use ballscrew::analysis::branches::seeded_search_from;

/// The start states of `--sweep-points K` (none for 0): see
/// [`sweep_seed_states`](ballscrew::analysis::branches::sweep_seed_states).
fn sweep_states(
    base: &Params,
    name: &str,
    range: (f64, f64),
    points: usize,
    period: u32,
) -> CliResult<Vec<(f64, ballscrew::model::State)>> {
    if points == 0 {
        return Ok(Vec::new());
    }
    ballscrew::analysis::branches::sweep_seed_states(base, name, range, points, period)
        .or_else(|e| param(format!("--sweep-points: {e}")))
}

/// A failed search as the command's error: bad settings are argument errors (exit 2).
fn search_error(e: continuation::ContError) -> super::CliError {
    match e {
        continuation::ContError::Orbit(o) => super::CliError::Param(o.to_string()),
        e => run_err(e),
    }
}

#[derive(Args, Clone)]
pub struct ShootArgs {
    /// Period of the orbit in forcing periods.
    #[arg(long, default_value_t = 1)]
    period: u32,
    /// Transient before Newton, in seconds of model time, instead of the default: 5 times the
    /// slowest decay time of the model linearised at its equilibrium (about 0.97 s with the
    /// default damping), so the start state has settled onto the motion a simulation shows.
    #[arg(long, value_name = "TIME", conflicts_with = "transient_periods")]
    transient: Option<f64>,
    /// Transient before Newton in forcing periods (overrides the default transient time).
    #[arg(long, value_name = "N")]
    transient_periods: Option<u64>,
    /// Newton tolerance: residual |φ(y) − y| relative to the amplitude (weighted maximum norms);
    /// default 100·rel_tol (the map is only as smooth as the solver tolerance).
    #[arg(long)]
    tol: Option<f64>,
    /// Newton iterations per attempt.
    #[arg(long, default_value_t = 20)]
    max_iter: u32,
    /// Further attempts after a stall, each after a transient twice as long.
    #[arg(long, default_value_t = 3)]
    restarts: u32,
    /// Samples per forcing period for amplitude and RMS.
    #[arg(long, default_value_t = 64)]
    samples_per_period: u32,
    /// Start state x,y,z,phi_x,phi_y,v_x,v_y,v_z,w_x,w_y (SI, at phase 0) instead of the
    /// equilibrium; ten comma-separated numbers.
    #[arg(long, value_name = "STATE")]
    start: Option<String>,
}

#[derive(Args)]
pub struct OrbitArgs {
    #[command(flatten)]
    shoot: ShootArgs,
    #[command(flatten)]
    model: ModelArgs,
    /// Print JSON (otherwise a short text summary).
    #[arg(long)]
    json: bool,
    /// Report the orbit shooting converges to even when it is unstable, without the
    /// brute-force run that looks for the attracting motion.
    #[arg(long)]
    no_check: bool,
    /// Every orbit of the period the seeds reach: from rest (the default transient and 20
    /// periods), from the end states of an up and a down sweep, from the mirror images of each
    /// orbit found, and from random states; each distinct orbit once with its stability,
    /// multipliers and the seeds that led to it.
    #[arg(long)]
    all: bool,
    /// With --all: steps of each sweep, from (1 − span)·ω up and from (1 + span)·ω down to ω,
    /// each step one slowest decay time long (0: no sweeps).
    #[arg(long, default_value_t = 10)]
    sweep_steps: usize,
    /// With --all: the relative width of each sweep.
    #[arg(long, default_value_t = 0.1)]
    sweep_span: f64,
    /// With --all: random start states in the box q_eq ± box·A (rates ± box·A·ω), A the
    /// largest displacement amplitude found from the other seeds, each after one decay time.
    #[arg(long, default_value_t = 8)]
    random: usize,
    /// With --all: half-width of the random box in amplitudes.
    #[arg(long = "box", default_value_t = 2.0)]
    box_size: f64,
    /// With --all: seed of the random generator (splitmix64).
    #[arg(long, default_value_t = 1)]
    rng_seed: u64,
}

#[derive(Args)]
pub struct ContinueArgs {
    /// Continued parameter (any real parameter; see docs/model.md for the names).
    #[arg(long, default_value = "exc_omega")]
    param: String,
    /// Start value (SI).
    #[arg(long)]
    from: f64,
    /// End value (SI): the branch is followed until it passes it.
    #[arg(long)]
    to: f64,
    /// Initial step (scaled arclength: parameter over |to − from|, state over the amplitude).
    #[arg(long, default_value_t = 0.01)]
    step: f64,
    /// Largest step.
    #[arg(long, default_value_t = 0.05)]
    max_step: f64,
    /// Smallest step.
    #[arg(long, default_value_t = 1e-6)]
    min_step: f64,
    /// Most branch points.
    #[arg(long, default_value_t = 5000)]
    max_points: usize,
    /// Bifurcation points located to this relative accuracy in the parameter.
    #[arg(long, default_value_t = 1e-6)]
    locate_tol: f64,
    /// Stop once the branch has been unstable without a break over this scaled arclength
    /// (a straight run over the whole range is at least 1 long); by default the branch is
    /// followed whatever its stability.
    #[arg(long, value_name = "ARCLENGTH")]
    stop_unstable: Option<f64>,
    /// Multi-start: shoot at this many parameter values evenly spaced over [--from, --to] and
    /// continue the stable branches from each stable orbit not already on one, both ways, each
    /// run ending at the range's ends or after --stop-unstable (default 0.3) of unstable
    /// branch. Finds the stable periodic branches where one branch from --from would wind
    /// through a chaotic band.
    #[arg(long, value_name = "N")]
    seeds: Option<usize>,
    /// With --seeds: the transient before shooting at each seed, in seconds (at least
    /// --transient-periods periods, at most 10000); the default is the transient rule of
    /// `orbit`: 5 times the slowest decay time of the linearised model.
    #[arg(long, value_name = "SECONDS")]
    seed_transient: Option<f64>,
    /// With --seeds: also seed from brute-force sweeps up and down over [--from, --to] of this
    /// many points (each a transient of one slowest decay time from its neighbour's end
    /// state): the end state of every point settling onto a period-n motion that is not on a
    /// branch already is shot at directly. Finds the stable branches a sweep follows and no
    /// seed from rest reaches (the resonant branch of a hysteresis loop), for the cost of the
    /// two sweeps; 0 (default) for none.
    #[arg(long, value_name = "K", default_value_t = 0)]
    sweep_points: usize,
    /// Which bifurcations to locate to --locate-tol: `all`, or `stability` (only where the
    /// orbit gains or loses stability; the others are reported at an estimate between their
    /// neighbours with "located": false, much faster through a chaotic band).
    #[arg(long, default_value = "all", value_parser = ["all", "stability"])]
    locate: String,
    /// Do not detect bifurcations.
    #[arg(long)]
    no_detect: bool,
    /// Do not check the middle of steps that end with a multiplier within 0.02 of the unit
    /// circle for a stability window their ends do not show (the check costs about one more
    /// correction per such step; without it a window narrower than a step can be jumped over).
    #[arg(long)]
    no_window_check: bool,
    /// At the first period doubling, switch to the period-2n branch and continue it too.
    #[arg(long)]
    switch: bool,
    /// CSV of the branch points.
    #[arg(long)]
    out: Option<String>,
    /// JSON of the bifurcation points.
    #[arg(long)]
    bifurcations: Option<String>,
    /// Plot (PNG or SVG) of an amplitude against the parameter.
    #[arg(long)]
    plot: Option<String>,
    /// Coordinate plotted.
    #[arg(long, default_value = "z")]
    coord: String,
    /// Plot RMS instead of amplitude.
    #[arg(long)]
    plot_rms: bool,
    /// A brute-force `frf` CSV drawn under the branch (its rms column of --coord; implies
    /// --plot-rms).
    #[arg(long)]
    overlay: Option<String>,
    #[command(flatten)]
    shoot: ShootArgs,
    #[command(flatten)]
    model: ModelArgs,
}

fn parse_state(s: &str) -> CliResult<[f64; N_STATE]> {
    let v: Result<Vec<f64>, _> = s.split(',').map(|t| t.trim().parse::<f64>()).collect();
    match v {
        Ok(v) if v.len() == N_STATE && v.iter().all(|x| x.is_finite()) => {
            Ok(std::array::from_fn(|i| v[i]))
        }
        _ => param(format!(
            "--start must be {N_STATE} finite comma-separated numbers ({})",
            STATE_NAMES.join(",")
        )),
    }
}

/// The transient in forcing periods at the system's ω: `--transient-periods`, else
/// `--transient` seconds, else the default rule ([`attractor::default_transient_time`]).
fn transient_periods(a: &ShootArgs, sys: &BallScrew) -> CliResult<u64> {
    if let Some(n) = a.transient_periods {
        return Ok(n);
    }
    let time = match a.transient {
        Some(t) if t.is_finite() && t >= 0.0 => t,
        Some(t) => return param(format!("--transient {t} must be a time >= 0 (s)")),
        None => attractor::default_transient_time(sys),
    };
    Ok(attractor::periods_for(time, sys.omega()))
}

fn shoot_options(a: &ShootArgs, p: &Params) -> CliResult<ShootOptions> {
    let o = ShootOptions {
        period: a.period,
        tol: a.tol.unwrap_or(orbit::newton_tol(p.rel_tol)),
        max_iter: a.max_iter,
        transient_periods: a.transient_periods.unwrap_or(SHORT_SEED_PERIODS),
        max_restarts: a.restarts,
        samples_per_period: a.samples_per_period,
        ..ShootOptions::default()
    };
    o.check().or_else(param)?;
    Ok(o)
}

fn check_forced(p: &Params) -> CliResult {
    if p.exc_omega.is_nan() || p.exc_omega <= 0.0 {
        return param(format!(
            "exc_omega = {} must be > 0 (set it with --set exc_omega=...)",
            p.exc_omega
        ));
    }
    Ok(())
}

fn complex_json(o: &Orbit<N_STATE>) -> Value {
    Value::Array(
        o.multipliers
            .iter()
            .map(|m| json!({"re": m.re, "im": m.im}))
            .collect(),
    )
}

/// `ballscrew orbit`.
pub fn run_orbit(a: OrbitArgs) -> CliResult {
    let p = params_from(&a.model)?;
    check_forced(&p)?;
    let mut opts = shoot_options(&a.shoot, &p)?;
    let model = Model::new(p).or_else(param)?;
    let sys = BallScrew::new(model);
    opts.transient_periods = transient_periods(&a.shoot, &sys)?;
    opts.check().or_else(param)?;
    let start = match &a.shoot.start {
        Some(s) => parse_state(s)?,
        None => sys.equilibrium(),
    };
    if a.all {
        if a.shoot.start.is_some() {
            return param("--all starts from its own seeds: no --start");
        }
        let r = coexist::all_orbits(
            &sys,
            &coexist::AllOptions {
                shoot: opts,
                sweep_steps: a.sweep_steps,
                sweep_span: a.sweep_span,
                random: a.random,
                box_size: a.box_size,
                rng_seed: a.rng_seed,
            },
        )
        .map_err(|e| match e {
            orbit::OrbitError::Options(m) => super::CliError::Param(m),
            e => run_err(e),
        })?;
        if a.json {
            println!("{}", serde_json::to_string_pretty(&r).unwrap_or_default());
        } else {
            println!(
                "{} distinct period-{} orbits from {} seeds ({} did not converge), {} right-hand sides",
                r.orbits.len(),
                opts.period,
                r.seeds,
                r.not_converged,
                r.rhs_evaluations
            );
            for (k, f) in r.orbits.iter().enumerate() {
                let o = &f.result;
                println!(
                    "{}: {} max |multiplier| {:.6}, amplitude x {:.4e} y {:.4e} z {:.4e} m; from {}",
                    k + 1,
                    if o.stable { "stable  " } else { "unstable" },
                    o.max_abs_multiplier,
                    o.amplitude[0],
                    o.amplitude[1],
                    o.amplitude[2],
                    f.found_from.join("; ")
                );
            }
        }
        return Ok(());
    }
    let rule = attractor::periods_for(attractor::default_transient_time(&sys), sys.omega());
    let r = attractor::find_attractor(
        &sys,
        &start,
        &AttractorOptions {
            shoot: opts,
            check: !a.no_check,
            check_periods: 2 * rule.max(opts.transient_periods),
        },
    )
    .map_err(run_err)?;
    let o = &r.result;
    if let Some(u) = &r.unstable_orbit {
        eprintln!(
            "the period-{} orbit shooting converged to is unstable (max |multiplier| {:.6}); \
             the attracting one was found by {}",
            u.period, u.max_abs_multiplier, r.found_by
        );
    } else if o.converged && !o.stable {
        eprintln!(
            "the period-{} orbit found is unstable (max |multiplier| {:.6}): not the motion a simulation settles to",
            o.period, o.max_abs_multiplier
        );
    }
    if let Some(v) = &r.verdict {
        eprintln!("{v}");
    }
    if a.json {
        println!("{}", serde_json::to_string_pretty(&r).unwrap_or_default());
    } else {
        println!(
            "converged {} after {} Newton iterations, residual {:.3e}, period {}",
            o.converged, o.iterations, o.residual, o.period
        );
        println!(
            "max |multiplier| {:.6} -> {}{}",
            o.max_abs_multiplier,
            if o.stable { "stable" } else { "unstable" },
            if r.attracting { " (attracting)" } else { "" }
        );
        println!("found by {}", r.found_by);
        for (i, name) in STATE_NAMES[..5].iter().enumerate() {
            println!(
                "{name:>6}: amplitude {:.6e}  rms {:.6e}",
                o.amplitude[i], o.rms[i]
            );
        }
        println!("work: {} right-hand sides", r.rhs_evaluations);
    }
    if !o.converged {
        return Err(run_err(format!(
            "no periodic orbit of period {} found: {} Newton iterations, residual {:.3e} > tol {:.1e}{}",
            o.period,
            o.iterations,
            o.residual,
            opts.tol,
            match &r.verdict {
                Some(v) => format!(" ({v})"),
                None if o.max_abs_multiplier > 1.0 => {
                    " (the nearest iterate is unstable: the motion may be quasi-periodic or chaotic)".to_string()
                }
                None => String::new(),
            }
        )));
    }
    Ok(())
}

/// The CSV header of `continue --out` (the contract of the issue).
pub const CONTINUE_HEADER: &str = "param,arclength,stable,max_abs_multiplier,amp_x,amp_y,amp_z,amp_phi_x,amp_phi_y,rms_x,rms_y,rms_z,rms_phi_x,rms_phi_y,x,y,z,phi_x,phi_y,v_x,v_y,v_z,w_x,w_y";

fn branch_csv(branches: &[&Branch<N_STATE>]) -> String {
    let mut s = String::from(CONTINUE_HEADER);
    s.push('\n');
    for b in branches {
        for p in &b.points {
            let o = &p.orbit;
            let _ = write!(
                s,
                "{:e},{:e},{},{:e}",
                p.param, p.arclength, o.stable as u8, o.max_abs_multiplier
            );
            for v in o.amplitude[..5].iter().chain(&o.rms[..5]).chain(&o.state) {
                let _ = write!(s, ",{v:e}");
            }
            s.push('\n');
        }
    }
    s
}

fn bifurcation_json(b: &Bifurcation<N_STATE>) -> Value {
    json!({
        "type": b.kind.name(),
        "param": b.param,
        "period": b.orbit.period,
        "located": b.located,
        "state": b.orbit.state.to_vec(),
        "multipliers": complex_json(&b.orbit),
    })
}

/// `ballscrew continue`.
pub fn run_continue(a: ContinueArgs) -> CliResult {
    let mut base = params_from(&a.model)?;
    match setter::kind(&a.param) {
        Some(setter::Kind::Real) => {}
        Some(_) => return param(format!("--param `{}` is not a real parameter", a.param)),
        None => {
            return param(format!(
                "--param: unknown parameter `{}` (see docs/model.md for the names)",
                a.param
            ))
        }
    }
    if !(a.from.is_finite() && a.to.is_finite()) || a.from == a.to {
        return param("--from and --to must be finite and different");
    }
    if a.sweep_points > 0 && a.seeds.is_none() {
        return param("--sweep-points seeds the multi-start search: it needs --seeds");
    }
    let coord = match STATE_NAMES[..5].iter().position(|n| *n == a.coord) {
        Some(i) => i,
        None => return param("--coord must be one of x, y, z, phi_x, phi_y"),
    };
    setter::set_value(&mut base, &a.param, a.from).or_else(param)?;
    base.validate().or_else(param)?;
    check_forced(&base)?;
    let shoot = shoot_options(&a.shoot, &base)?;
    let opts = ContOptions {
        from: a.from,
        to: a.to,
        h0: a.step,
        h_min: a.min_step,
        h_max: a.max_step,
        max_points: a.max_points,
        shoot,
        locate_tol: a.locate_tol,
        detect: !a.no_detect,
        window_check: !a.no_window_check,
        stop_unstable: a.stop_unstable,
        locate: if a.locate == "stability" {
            continuation::Locate::StabilityChanges
        } else {
            continuation::Locate::All
        },
        ..ContOptions::default()
    };
    opts.check().or_else(param)?;
    let fam = BallScrewFamily::new(base.clone(), &a.param).or_else(param)?;
    if let Err(e) = fam.at(a.to) {
        return param(format!("at --to {}: {e}", a.to));
    }
    let overlay = match &a.overlay {
        Some(path) => Some(read_overlay(path, coord)?),
        None => None,
    };
    let sys0 = fam.at(a.from).or_else(param)?;
    // The start orbit of one branch: the transient rule of `orbit`; the seeds of `--seeds` keep
    // their short transient of --transient-periods (default 20) beside --seed-transient.
    let mut opts = opts;
    if a.seeds.is_none() {
        opts.shoot.transient_periods = transient_periods(&a.shoot, &sys0)?;
    } else if a.shoot.transient.is_some() {
        return param("with --seeds the long transient is --seed-transient, not --transient");
    }
    let start = match &a.shoot.start {
        Some(s) => parse_state(s)?,
        None => sys0.equilibrium(),
    };
    let bar = ProgressBar::with_draw_target(None, ProgressDrawTarget::stderr());
    bar.set_style(
        ProgressStyle::with_template("{spinner} {pos} points, {msg}, {elapsed} elapsed")
            .unwrap_or_else(|_| ProgressStyle::default_spinner()),
    );
    let name = a.param.clone();
    let tick = |p: f64| {
        bar.inc(1);
        bar.set_message(format!("{name} = {p:.6e}"));
    };
    let t0 = std::time::Instant::now();
    let mut branches = match a.seeds {
        Some(n) => {
            if a.shoot.start.is_some() || a.switch {
                return param(
                    "--seeds starts from each seed's equilibrium: no --start or --switch",
                );
            }
            let states = sweep_states(
                &base,
                &a.param,
                (a.from, a.to),
                a.sweep_points,
                opts.shoot.period,
            )?;
            let found = seeded_search_from(&fam, n, a.seed_transient, &states, &opts, &tick)
                .map_err(search_error)?;
            let started = found
                .seeds
                .iter()
                .filter(|s| s.1 == branches::SeedOutcome::Started)
                .count();
            eprintln!(
                "{n} seeds: {started} started branches; {}",
                found
                    .seeds
                    .iter()
                    .map(|(p, o)| format!("{p:.6e} {}", o.name()))
                    .collect::<Vec<_>>()
                    .join(", ")
            );
            found.branches
        }
        None => vec![continuation::continue_branch::<_, N_STATE, BALLSCREW_AUG>(
            &fam, &start, &opts, &tick,
        )
        .map_err(run_err)?],
    };
    if a.switch {
        match ballscrew::analysis::ballscrew::switch_branch(
            &fam,
            &branches[0],
            &opts,
            (a.from, a.to),
            &a.param,
            &tick,
        ) {
            Ok(b) => branches.push(b),
            Err(e) => eprintln!("--switch: {e}"),
        }
    }
    bar.finish_and_clear();
    let work = branches.iter().fold(orbit::Work::default(), |mut w, b| {
        w += b.work;
        w
    });
    for (k, b) in branches.iter().enumerate() {
        eprintln!(
            "branch {} (period {}): {} points, {} bifurcations; stopped: {}{}",
            k + 1,
            b.points.first().map_or(0, |p| p.orbit.period),
            b.points.len(),
            b.bifurcations.len(),
            b.stop,
            b.joined
                .map_or(String::new(), |j| format!(" (branch {})", j + 1))
        );
        for f in &b.bifurcations {
            eprintln!(
                "  {} at {} = {:.9e}{}",
                f.kind.name(),
                a.param,
                f.param,
                if f.located {
                    ""
                } else {
                    " (not located to --locate-tol)"
                }
            );
        }
    }
    eprintln!(
        "{:.2} s, {} right-hand sides ({} with the Jacobian)",
        t0.elapsed().as_secs_f64(),
        work.total_rhs(),
        work.augmented
    );
    let refs: Vec<&Branch<N_STATE>> = branches.iter().collect();
    match &a.out {
        Some(path) => write_file(path, &branch_csv(&refs))?,
        None if a.plot.is_none() && a.bifurcations.is_none() => print!("{}", branch_csv(&refs)),
        None => {}
    }
    if let Some(path) = &a.bifurcations {
        let list: Vec<Value> = branches
            .iter()
            .flat_map(|b| b.bifurcations.iter().map(bifurcation_json))
            .collect();
        write_file(
            path,
            &serde_json::to_string_pretty(&Value::Array(list)).unwrap_or_default(),
        )?;
    }
    if let Some(path) = &a.plot {
        let rms = a.plot_rms || overlay.is_some();
        plot_result(
            plot_branches(
                path,
                &a.param,
                &a.coord,
                coord,
                rms,
                &refs,
                overlay.as_deref(),
            ),
            path,
        )?;
    }
    Ok(())
}

/// (ω, rms) pairs of the column rms_<coord> of a brute-force `frf` CSV, by direction.
type OverlaySeries = (String, Vec<(f64, f64)>);
type Overlay = Vec<OverlaySeries>;

fn read_overlay(path: &str, coord: usize) -> CliResult<Overlay> {
    let text =
        std::fs::read_to_string(path).or_else(|e| param(format!("--overlay {path}: {e}")))?;
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap_or("").split(',').collect();
    let want = format!("rms_{}", STATE_NAMES[coord]);
    let (Some(ci), Some(wi)) = (
        header.iter().position(|h| *h == want),
        header.iter().position(|h| *h == "exc_omega"),
    ) else {
        return param(format!(
            "--overlay {path}: not an `frf` CSV (needs exc_omega and {want} columns)"
        ));
    };
    let di = header.iter().position(|h| *h == "direction");
    let mut out: Overlay = Vec::new();
    for (n, line) in lines.enumerate() {
        let f: Vec<&str> = line.split(',').collect();
        let (Some(w), Some(v)) = (
            f.get(wi).and_then(|s| s.parse::<f64>().ok()),
            f.get(ci).and_then(|s| s.parse::<f64>().ok()),
        ) else {
            return param(format!("--overlay {path}: bad line {}", n + 2));
        };
        let dir = di.and_then(|i| f.get(i)).unwrap_or(&"").to_string();
        match out.iter_mut().find(|(d, _)| *d == dir) {
            Some((_, pts)) => pts.push((w, v)),
            None => out.push((dir, vec![(w, v)])),
        }
    }
    Ok(out)
}

fn plot_branches(
    path: &str,
    pname: &str,
    cname: &str,
    coord: usize,
    rms: bool,
    branches: &[&Branch<N_STATE>],
    overlay: Option<&[OverlaySeries]>,
) -> Result<(), Box<dyn std::error::Error>> {
    super::plot::init_font();
    if path.to_ascii_lowercase().ends_with(".svg") {
        let root = SVGBackend::new(path, (1000, 700)).into_drawing_area();
        draw_branches(&root, pname, cname, coord, rms, branches, overlay)?;
        root.present()?;
    } else {
        let root = BitMapBackend::new(path, (1000, 700)).into_drawing_area();
        draw_branches(&root, pname, cname, coord, rms, branches, overlay)?;
        root.present()?;
    }
    Ok(())
}

fn draw_branches<DB: DrawingBackend>(
    root: &DrawingArea<DB, plotters::coord::Shift>,
    pname: &str,
    cname: &str,
    coord: usize,
    rms: bool,
    branches: &[&Branch<N_STATE>],
    overlay: Option<&[OverlaySeries]>,
) -> Result<(), Box<dyn std::error::Error>>
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE)?;
    // Display units: µm, deg, … for the coordinate; rad/s, deg, N, mm for the parameter.
    let (ys_, yunit) = super::plot::state_unit(cname);
    let (xs_, xlabel) = super::plot::param_axis(pname);
    let value = |o: &Orbit<N_STATE>| {
        ys_ * if rms {
            o.rms[coord]
        } else {
            o.amplitude[coord]
        }
    };
    let mut xs: Vec<f64> = Vec::new();
    let mut ys: Vec<f64> = Vec::new();
    for b in branches {
        for p in &b.points {
            xs.push(xs_ * p.param);
            ys.push(value(&p.orbit));
        }
    }
    if let Some(ov) = overlay {
        for (_, pts) in ov {
            for &(x, y) in pts {
                xs.push(xs_ * x);
                ys.push(ys_ * y);
            }
        }
    }
    let range = |v: &[f64]| {
        let (lo, hi) = v
            .iter()
            .filter(|x| x.is_finite())
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
                (a.min(x), b.max(x))
            });
        if !lo.is_finite() {
            (0.0, 1.0)
        } else {
            let pad = 0.05 * (hi - lo).max(hi.abs() * 1e-6).max(1e-30);
            (lo - pad, hi + pad)
        }
    };
    let (x0, x1) = range(&xs);
    let (y0, y1) = range(&ys);
    let (y0, y1) = (y0.max(0.0), y1);
    let what = if rms { "RMS" } else { "amplitude" };
    let mut chart = ChartBuilder::on(root)
        .caption(
            format!("Periodic orbits: {what} of {cname} against {pname}"),
            ("sans-serif", 18),
        )
        .margin(10)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .build_cartesian_2d(x0..x1, y0..y1)?;
    let (xt, yt) = (
        super::plot::Ticks::new(x0, x1, 10),
        super::plot::Ticks::new(y0, y1, 10),
    );
    chart
        .configure_mesh()
        .x_desc(xlabel)
        .y_desc(format!("{what} {cname} ({yunit})"))
        .label_style(("sans-serif", 12))
        .x_label_formatter(&|v| xt.label(*v))
        .y_label_formatter(&|v| yt.label(*v))
        .draw()?;
    if let Some(ov) = overlay {
        for (k, (dir, pts)) in ov.iter().enumerate() {
            let color = if k == 0 {
                RGBColor(150, 150, 150)
            } else {
                RGBColor(230, 150, 60)
            };
            chart
                .draw_series(
                    pts.iter()
                        .map(|&(x, y)| Circle::new((xs_ * x, ys_ * y), 2, color.filled())),
                )?
                .label(format!("brute force {dir}"))
                .legend(move |(x, y)| Circle::new((x + 10, y), 3, color.filled()));
        }
    }
    // One colour per period (the runs of a multi-start search are parts of the same family);
    // each (period, stability) pair is in the legend once.
    let colors = [BLUE, RED, GREEN, MAGENTA];
    let mut labelled: Vec<(u32, bool)> = Vec::new();
    for b in branches {
        let period = b.points.first().map_or(1, |p| p.orbit.period);
        let color = colors[(period.max(1).ilog2() as usize) % colors.len()];
        // Runs of equal stability, each drawn solid (stable) or dashed (unstable), sharing
        // their end points so the curve is continuous.
        for (stable, start, end) in b.stability_runs() {
            let pts: Vec<(f64, f64)> = b.points[start..=end]
                .iter()
                .map(|p| (xs_ * p.param, value(&p.orbit)))
                .collect();
            let label = format!(
                "period-{period} {}",
                if stable { "stable" } else { "unstable" }
            );
            let first = !labelled.contains(&(period, stable));
            if stable {
                let s = chart.draw_series(LineSeries::new(pts, color.stroke_width(2)))?;
                if first {
                    s.label(label).legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
                    });
                }
            } else {
                let s =
                    chart.draw_series(DashedLineSeries::new(pts, 6, 4, color.stroke_width(1)))?;
                if first {
                    s.label(label).legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 8, y)], color.stroke_width(1))
                    });
                }
            }
            if first {
                labelled.push((period, stable));
            }
        }
    }
    let marks = [
        (continuation::BifurcationKind::Fold, "fold", BLACK),
        (
            continuation::BifurcationKind::BranchPoint,
            "branch point",
            RGBColor(230, 120, 0),
        ),
        (
            continuation::BifurcationKind::PeriodDoubling,
            "period doubling",
            RGBColor(0, 150, 0),
        ),
        (
            continuation::BifurcationKind::NeimarkSacker,
            "Neimark-Sacker",
            RGBColor(200, 0, 200),
        ),
    ];
    for (kind, label, color) in marks {
        let pts: Vec<(f64, f64)> = branches
            .iter()
            .flat_map(|b| b.bifurcations.iter())
            .filter(|f| f.kind == kind)
            .map(|f| (xs_ * f.param, value(&f.orbit)))
            .collect();
        if pts.is_empty() {
            continue;
        }
        chart
            .draw_series(
                pts.into_iter()
                    .map(|p| TriangleMarker::new(p, 7, color.filled())),
            )?
            .label(label)
            .legend(move |(x, y)| TriangleMarker::new((x + 10, y), 5, color.filled()));
    }
    chart
        .configure_series_labels()
        .label_font(("sans-serif", 12))
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .draw()?;
    Ok(())
}

/// `frf --method continuation`: the RMS curve (paper eq. 25) of the period-1 branch continued in
/// ω from `from` to `to`, CSV `direction,exc_omega,rms_x,…,rms_phi_y` with direction `stable` or
/// `unstable` per branch point, in arclength order. With `seeds`, the stable branches over the
/// range by multi-start continuation (`continue --seeds N --locate stability`), run after run,
/// seeded from sweeps of `sweep_points` points too (`continue --sweep-points`).
pub fn frf_continuation(
    model: &ModelArgs,
    from: f64,
    to: f64,
    coord: &str,
    out: &Option<String>,
    plot: &Option<String>,
    (seeds, sweep_points): (Option<usize>, usize),
) -> CliResult {
    let mut base = params_from(model)?;
    if sweep_points > 0 && seeds.is_none() {
        return param("--sweep-points seeds the multi-start search: it needs --seeds");
    }
    if !(from > 0.0 && to > 0.0 && from.is_finite() && to.is_finite()) || from == to {
        return param("--from and --to must be finite, > 0 and different");
    }
    let ci = match STATE_NAMES[..5].iter().position(|n| *n == coord) {
        Some(i) => i,
        None => return param("--coord for frf must be a displacement (x, y, z, phi_x, phi_y)"),
    };
    base.exc_omega = from;
    base.validate().or_else(param)?;
    let fam = BallScrewFamily::new(base.clone(), "exc_omega").or_else(param)?;
    let sys0 = fam.at(from).or_else(param)?;
    let opts = ContOptions {
        from,
        to,
        shoot: ShootOptions {
            tol: ballscrew::analysis::orbit::newton_tol(base.rel_tol),
            transient_periods: match seeds {
                Some(_) => SHORT_SEED_PERIODS,
                None => {
                    attractor::periods_for(attractor::default_transient_time(&sys0), sys0.omega())
                }
            },
            ..ShootOptions::default()
        },
        ..ContOptions::default()
    };
    let bar = ProgressBar::with_draw_target(None, ProgressDrawTarget::stderr());
    let tick = |p: f64| {
        bar.inc(1);
        bar.set_message(format!("exc_omega = {p:.1}"));
    };
    let runs: Vec<Branch<N_STATE>> = match seeds {
        None => vec![continuation::continue_branch::<_, N_STATE, BALLSCREW_AUG>(
            &fam,
            &sys0.equilibrium(),
            &opts,
            &tick,
        )
        .map_err(run_err)?],
        Some(n) => {
            let opts = ContOptions {
                locate: continuation::Locate::StabilityChanges,
                ..opts
            };
            let states = sweep_states(&base, "exc_omega", (from, to), sweep_points, 1)?;
            seeded_search_from(&fam, n, None, &states, &opts, &tick)
                .map_err(search_error)?
                .branches
        }
    };
    bar.finish_and_clear();
    for b in &runs {
        eprintln!("{} points; stopped: {}", b.points.len(), b.stop);
    }
    let mut csv = String::from("direction,exc_omega,rms_x,rms_y,rms_z,rms_phi_x,rms_phi_y\n");
    for p in runs.iter().flat_map(|b| &b.points) {
        let r = &p.orbit.rms;
        let _ = writeln!(
            csv,
            "{},{},{:e},{:e},{:e},{:e},{:e}",
            if p.orbit.stable { "stable" } else { "unstable" },
            p.param,
            r[0],
            r[1],
            r[2],
            r[3],
            r[4]
        );
    }
    match out {
        Some(path) => write_file(path, &csv)?,
        None if plot.is_none() => print!("{csv}"),
        None => {}
    }
    if let Some(path) = plot {
        plot_result(
            plot_branches(
                path,
                "exc_omega",
                coord,
                ci,
                true,
                &runs.iter().collect::<Vec<_>>(),
                None,
            ),
            path,
        )?;
    }
    Ok(())
}
