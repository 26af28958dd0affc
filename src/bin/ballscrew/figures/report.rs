//! The written results of `ballscrew figures`: the per-point summary `sweeps.csv` and the
//! Markdown comparison with the paper, claim by claim. The rules deciding each verdict are in
//! `ballscrew::analysis::verdict`; this file only gathers their inputs and writes the text.

use super::jobs::{ParamJob, Runs};
use super::{
    find, Config, FiguresArgs, OmegaSweep, Point, Range, Resolution, Study, FP, OWN, PAPER,
};
use ballscrew::analysis::verdict::{self, Bend, Class, Verdict, SETTLING};
use ballscrew::model::{Model, Params};
use std::f64::consts::TAU;
use std::fmt::Write as _;

pub(super) fn sweeps_csv(sweeps: &[OmegaSweep]) -> String {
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
                if s.lyapunov_max.map_or(true, |(m, _)| l > m) {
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
    let flags: Vec<bool> = points.iter().map(flag).collect();
    interval_text(points, &flags, fmt)
}

fn interval_text(points: &[Point], flags: &[bool], fmt: impl Fn(f64) -> String) -> String {
    let out: Vec<String> = verdict::runs(flags)
        .into_iter()
        .map(|(i, j)| {
            if i == j {
                fmt(points[i].value)
            } else {
                format!("{}–{}", fmt(points[i].value), fmt(points[j].value))
            }
        })
        .collect();
    if out.is_empty() {
        "none".into()
    } else {
        out.join(", ")
    }
}

/// The hysteresis band of an up/down pair (points where the RMS magnitudes differ by more than
/// `verdict::HYSTERESIS` of the larger), its number of points, and the largest
/// neighbour-to-neighbour RMS ratio in each direction.
fn jumps(sw: &OmegaSweep, x: &dyn Fn(f64) -> String) -> (String, usize, String) {
    let rms_all = |pts: &[Point]| pts.iter().map(|p| p.rms_all).collect::<Vec<_>>();
    let flags = verdict::hysteresis(&rms_all(&sw.up), &rms_all(&sw.down));
    let n = flags.iter().filter(|f| **f).count();
    let band = interval_text(&sw.up, &flags, x);
    (band, n, largest_steps(sw, x))
}

/// The largest RMS-magnitude step between neighbouring points of each sweep direction.
pub(super) fn largest_steps(sw: &OmegaSweep, x: &dyn Fn(f64) -> String) -> String {
    let mut steps = Vec::new();
    for (dir, pts) in [("up", &sw.up), ("down", &sw.down)] {
        let pairs: Vec<(f64, f64)> = pts.iter().map(|p| (p.value, p.rms_all)).collect();
        let best = verdict::largest_step(&pairs);
        steps.push(format!(
            "{dir}: ×{:.2} between {} and {}",
            best.ratio,
            x(best.from),
            x(best.to)
        ));
    }
    steps.join("; ")
}

/// RMS peak of coordinate `coord` in a sweep: (ω, RMS).
fn peak_of(points: &[Point], coord: usize) -> (f64, f64) {
    verdict::peak(points.iter().map(|p| (p.value, p.rms[coord])))
}

/// What every section of the report reads: the run's settings, studies and results.
#[derive(Clone, Copy)]
struct Ctx<'a> {
    res: &'a Resolution,
    studies: &'a [Study],
    runs: &'a Runs,
    sweeps: &'a [OmegaSweep],
    param_jobs: &'a [ParamJob],
    param_sweeps: &'a [Vec<Point>],
    d0: &'a Model,
    f0: [f64; 5],
    elapsed: f64,
    machine: &'a str,
    a: &'a FiguresArgs,
}

impl<'a> Ctx<'a> {
    /// The ω sweeps of study `si` on `range`, one per configuration.
    fn get(&self, si: usize, range: Range) -> Vec<&'a OmegaSweep> {
        self.studies[si]
            .configs
            .iter()
            .map(|(_, c)| find(self.sweeps, c, range))
            .collect()
    }
}

/// Per sweep: the share of points that are not period-1 (%).
fn nonp1(v: &[&OmegaSweep]) -> Vec<f64> {
    v.iter().map(|s| both(s).non_p1()).collect()
}

/// Per sweep: the share of points where balls lose contact (%).
fn loss(v: &[&OmegaSweep]) -> Vec<f64> {
    v.iter()
        .map(|s| {
            let st = both(s);
            st.pct(st.contact_loss)
        })
        .collect()
}

/// Per sweep: the mean harmonic share.
fn harm(v: &[&OmegaSweep]) -> Vec<f64> {
    v.iter().map(|s| both(s).harmonic_mean).collect()
}

/// Per sweep: the largest Lyapunov exponent (−∞ when none was computed).
fn lmax(v: &[&OmegaSweep]) -> Vec<f64> {
    v.iter()
        .map(|s| both(s).lyapunov_max.map_or(f64::NEG_INFINITY, |l| l.0))
        .collect()
}

/// The values as "a → b → c".
fn list(v: &[f64], f: &dyn Fn(f64) -> String) -> String {
    v.iter().map(|x| f(*x)).collect::<Vec<_>>().join(" → ")
}

fn pct0(x: f64) -> String {
    format!("{x:.0} %")
}

fn f3(x: f64) -> String {
    format!("{x:.3}")
}

fn lam(x: f64) -> String {
    if x.is_finite() {
        format!("{x:.1}")
    } else {
        "—".into()
    }
}

/// The title, how the report was made, and what was run (resolution, transients, the motion rules).
fn what_was_run(cx: &Ctx, r: &mut String) {
    let Ctx {
        res,
        elapsed,
        machine,
        a,
        ..
    } = *cx;
    let _ = writeln!(r, "# Our model against the paper's Section 3\n");
    let _ = writeln!(
        r,
        "Generated by `cargo xtask figures{}` (`ballscrew figures --out {} --report {}{}`); every number below \
         comes from that run. Do not edit by hand: change `src/bin/ballscrew/figures/` (rules: `crates/analysis/src/analysis/verdict.rs`) and rerun.\n",
        a.omega_points.map_or(String::new(), |n| format!(" -- --omega-points {n}")),
        a.out,
        a.report,
        a.omega_points.map_or(String::new(), |n| format!(" --omega-points {n}")),
    );
    let _ = writeln!(r, "## What was run\n");
    // ω points of the full resolution against this run's.
    let ratio = (500 + 341) as f64 / (res.own_points + res.paper_points).max(1) as f64;
    let _ = writeln!(
        r,
        "- Resolution: **{}**. ω sweeps: {} points over our model's range [{}, {}] rad/s and {} points over the \
         paper's range [{}, {}] rad/s, each by continuation **up and down** (each point starts from its \
         neighbour's last state). Parameter sweeps at fixed ω: {} points. Transient: the larger of {} forcing \
         periods and {} s (the slowest linear decay time is 2m/c_r ≈ 0.19 s, so 1 s leaves e^(−5) of a start \
         error); then {} sampled periods, {} samples per period. Adaptive solver, rel_tol = {:e} \
         (the model default is 1e-8). Wall time of this run: **{:.0} s** ({:.1} min){}.",
        if res.custom_omega {
            format!("{}, ω points set by --omega-points", res.name)
        } else {
            res.name.to_string()
        },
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
        elapsed / 60.0,
        machine
    );
    let _ = writeln!(
        r,
        "- Full resolution: `cargo run --release --bin ballscrew -- figures --full` (500 / 341-point sweeps, 2 s \
         transients, 100 sampled periods, rtol 1e-8, period tolerance 1e-4, Lyapunov over ≥ 200 periods): \
         roughly {:.0}–{:.0}× this run's cost ({:.1}× the ω points, about twice the simulated time per point, a tighter \
         tolerance), hours on a 2-core machine; split it with the `bifurcation`/`classify` \
         commands and `--shard` if needed.",
        5.0 * ratio,
        10.0 * ratio,
        ratio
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
}

/// Why our frequency scale is not the paper's, and the quasi-static limit of the preload.
fn frequency_scale(cx: &Ctx, r: &mut String) {
    let Ctx { d0, f0, .. } = *cx;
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
}

/// The natural frequencies of every studied configuration.
fn natural_frequencies(cx: &Ctx, r: &mut String) {
    let Ctx {
        studies, sweeps, ..
    } = *cx;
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
}

/// One table per study and range: the share of each motion type, peaks and hysteresis.
fn study_tables(cx: &Ctx, r: &mut String) {
    let Ctx {
        studies, sweeps, ..
    } = *cx;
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
                let sw = find(sweeps, c, range);
                let st = both(sw);
                let (pw, pv) = peak_of(&sw.up, 2);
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
}

/// Claim: the number of balls raises the resonance frequency.
fn claim_balls(cx: &Ctx, r: &mut String) {
    let get = |si: usize, range: Range| cx.get(si, range);
    let own = get(2, Range::Own);
    let paper = get(2, Range::Paper);
    let fa: Vec<f64> = own.iter().map(|s| s.f_axial).collect();
    let fr: Vec<f64> = own.iter().map(|s| s.f_nat[0]).collect();
    let pk_own: Vec<f64> = own.iter().map(|s| peak_of(&s.up, 2).0).collect();
    let pk_phi: Vec<f64> = paper.iter().map(|s| peak_of(&s.up, 4).0).collect();
    let amp_own: Vec<f64> = own.iter().map(|s| peak_of(&s.up, 2).1 * 1e6).collect();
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
        verdict::balls_raise_resonance(&fa, &fr, &pk_own, &pk_phi).markdown(),
        list(&fr, &|x| format!("{x:.0}")),
        list(&fa, &|x| format!("{x:.0}")),
        list(&pk_own, &|x| format!("{x:.0}")),
        list(&pk_phi, &|x| format!("{x:.0}")),
        list(&amp_own, &|x| format!("{x:.2}")),
        if verdict::rising(&amp_own) { "rising with N, as the paper says" } else { "not rising monotonically with N" },
        OWN.1,
        PAPER.1
    );
}

/// Claim: the preload improves the dynamics.
fn claim_preload(cx: &Ctx, r: &mut String) {
    let Ctx {
        param_jobs,
        param_sweeps,
        ..
    } = *cx;
    let get = |si: usize, range: Range| cx.get(si, range);
    let mut lines = String::new();
    let mut outcomes = Vec::new();
    for range in [Range::Paper, Range::Own] {
        let v = get(3, range);
        let np = nonp1(&v);
        let lm = lmax(&v);
        let cl = loss(&v);
        let hm = harm(&v);
        outcomes.push(verdict::preload_improves(&np, &hm));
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
        Verdict::combine(&outcomes).markdown(),
        lines
    );
}

/// Claims: the excitation amplitude and the deflection angle enhance the nonlinear properties.
fn claim_amplitude_and_tilt(cx: &Ctx, r: &mut String) {
    let Ctx {
        param_jobs,
        param_sweeps,
        ..
    } = *cx;
    let get = |si: usize, range: Range| cx.get(si, range);
    for (si, name, claim) in [
        (0usize, "F0 3000 → 15000 N", "\"Excitation amplitude enhances the nonlinear properties\" (Figs. 3–9, conclusion 3)"),
        (1usize, "tilt 0 → 0.02° → 0.5°", "\"The deflection angle enhances the nonlinear properties\" (Figs. 10–13, conclusion 3)"),
    ] {
        let mut lines = String::new();
        let mut outcomes = Vec::new();
        for range in [Range::Paper, Range::Own] {
            let v = get(si, range);
            let np = nonp1(&v);
            let cl = loss(&v);
            let hm = harm(&v);
            outcomes.push(verdict::enhances_nonlinearity(&np, &hm));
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
            Verdict::combine(&outcomes).markdown(),
            lines
        );
    }
}

/// Claim: jump discontinuities; and which way the resonances bend.
fn claim_jumps(cx: &Ctx, r: &mut String) {
    let Ctx {
        res,
        studies,
        runs,
        sweeps,
        ..
    } = *cx;
    let mut lines = String::new();
    let mut total = 0;
    for s in studies {
        for range in [Range::Paper, Range::Own] {
            for (label, c) in &s.configs {
                let sw = find(sweeps, c, range);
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
            let (wu, au) = peak_of(&sw.up, 2);
            let (wd, ad) = peak_of(&sw.down, 2);
            let _ = writeln!(
                r,
                "| {label} | {} | {wu:.0}, {:.3}, {:.1} | {wd:.0}, {:.3}, {:.1} | {} |",
                range.name(),
                wu / w_a,
                1e6 * au,
                wd / w_a,
                1e6 * ad,
                Bend::of(wu, wd).text()
            );
        }
    }
    let _ = writeln!(r);
    r.push_str(&super::continued::section(res, studies, runs));
}

/// Claim: period-n, quasi-periodic and chaotic motion.
fn claim_chaos(cx: &Ctx, r: &mut String) {
    let Ctx {
        studies, sweeps, ..
    } = *cx;
    let mut lines = String::new();
    let mut any = false;
    for s in studies {
        for range in [Range::Paper, Range::Own] {
            for (label, c) in &s.configs {
                let sw = find(sweeps, c, range);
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

/// Claim: the excitation amplitude affects the whole range, preload and N only a limited one.
fn claim_range_of_influence(cx: &Ctx, r: &mut String) {
    let get = |si: usize, range: Range| cx.get(si, range);
    let per_newton = |s: &OmegaSweep| -> Vec<(Class, f64)> {
        s.up.iter()
            .map(|p| (p.class, p.rms_all / s.config.f0))
            .collect()
    };
    let changed = |a: &OmegaSweep, b: &OmegaSweep| -> f64 {
        verdict::changed_share(&per_newton(a), &per_newton(b))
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
    let _ = writeln!(
        r,
        "### \"Excitation amplitude affects the whole frequency range; preload and N only a limited range\" (conclusion 2)\n\n\
         {} (rule: reproduced when on our range the F0 change alters ≥ 80 % of the ω points and the N and \
         preload changes each < 50 %; partly when only one of N and preload stays below 50 %). Share of ω points (up sweeps) where the two extreme settings differ in \
         motion type or by more than 20 % in RMS magnitude per newton of F0:\n\n| change | range | ω points changed |\n|---|---|---|\n{}",
        verdict::range_of_influence([shares[0], shares[1], shares[2], shares[3]]).markdown(),
        lines
    );
}

/// The paper's single operating points against ours.
fn single_points(cx: &Ctx, r: &mut String) {
    let Ctx { runs, f0, .. } = *cx;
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
    for (pr, says) in runs.points.iter().zip(paper_says) {
        let (label, p) = (&pr.label, &pr.point);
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

/// Inconsistencies in the paper noticed on the way.
fn inconsistencies(cx: &Ctx, r: &mut String) {
    let Ctx { f0, .. } = *cx;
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
}

pub(super) fn report(
    res: &Resolution,
    studies: &[Study],
    runs: &Runs,
    elapsed: f64,
    machine: &str,
    a: &FiguresArgs,
) -> String {
    let d0 = Model::new(Params::default()).expect("the default model builds");
    let cx = Ctx {
        res,
        studies,
        runs,
        sweeps: &runs.sweeps[..],
        param_jobs: &runs.param_jobs[..],
        param_sweeps: &runs.param_sweeps[..],
        d0: &d0,
        f0: d0.derived().f_nat,
        elapsed,
        machine,
        a,
    };
    let mut r = String::new();
    what_was_run(&cx, &mut r);
    frequency_scale(&cx, &mut r);
    natural_frequencies(&cx, &mut r);
    study_tables(&cx, &mut r);
    let _ = writeln!(r, "## The paper's claims, one by one\n");
    claim_balls(&cx, &mut r);
    claim_preload(&cx, &mut r);
    claim_amplitude_and_tilt(&cx, &mut r);
    claim_jumps(&cx, &mut r);
    claim_chaos(&cx, &mut r);
    claim_range_of_influence(&cx, &mut r);
    single_points(&cx, &mut r);
    inconsistencies(&cx, &mut r);
    r
}
