//! Location of a branch point (pitchfork, transcritical) between two points of a branch.
//!
//! At a simple branch point two branches cross: [G_y G_p] (G = φ − y) has rank N − 1 there, so
//! the bordered corrector matrix [G_y G_p; cᵀ] is singular for every constraint row c (its rank
//! is at most N of N + 1), and at distance δ from the point its smallest singular value is of
//! order δ. A regula falsi that drives its trial points into
//! the point itself, as for a fold, ends with corrections that are as ill-conditioned as its
//! bracket is narrow: each trial's state is off by (residual)/δ along the other branch, the
//! test function by as much, and the trial starts, predicted along the tangent of the step's
//! first point (error O(h²)), lie outside the shrinking basin of the followed branch (of width
//! about δ times the angle between the branches) or converge onto the other one.
//!
//! Here the parameter is the coordinate instead, and the trials stay away from the point. It
//! is not a fold (dp/ds keeps its sign over the step), so p parametrises the branch, and
//! f = det(Φ − I) is a smooth function of p along it with a simple zero. Each trial is
//! corrected at fixed p (the constraint row e_p, well posed wherever G_y is regular), from the
//! cubic Hermite interpolant of the step's two ends (error O(h⁴), so the start lies in the
//! followed branch's basin), and kept at least `MIN_GAP` of the step from the current estimate
//! of the zero, where its state error, residual/|μ − 1|, stays small. The zero is that of the
//! polynomial through all trials and the two ends, the trials placed on both sides of the
//! estimate in turn (`OFFSETS`); the estimate moves by about the previous one's error as a node
//! is added, and the point counts as located when it moves by less than `locate_tol` in p with
//! at least four nodes. Tested on an exact transcritical point (tests/orbit.rs): the regula
//! falsi on the arclength ends it bracketed only, 1.6e-4 away; this locates it to 1e-6 from
//! either orbit through it.

use super::{bp_test, correct, point_from, Bifurcation, BifurcationKind, Node, Scale};
use super::{ContOptions, Family};
use crate::analysis::orbit::{Orbit, Work};
use nalgebra::DVector;

/// Where the trials go, in fractions of the step from the estimate at the time: on both sides
/// alternately, no nearer than `MIN_GAP` (those outside the step are skipped).
const OFFSETS: [f64; 10] = [-0.2, 0.2, -0.1, 0.1, -0.05, 0.05, -0.3, 0.3, -0.4, 0.4];
/// Trials stay at least this far (fraction of the step) from the estimate, and half this far
/// from each other.
const MIN_GAP: f64 = 0.05;

/// The zero of the polynomial interpolating the nodes' test function (Newton's form), by
/// bisection between the first two neighbouring nodes of opposite sign.
fn zero<const N: usize>(nodes: &[Trial<N>]) -> Option<f64> {
    let mut xs: Vec<(f64, f64)> = nodes.iter().map(|n| (n.x, n.f)).collect();
    xs.sort_by(|u, v| u.0.total_cmp(&v.0));
    // Newton's divided differences.
    let n = xs.len();
    let mut c: Vec<f64> = xs.iter().map(|v| v.1).collect();
    for j in 1..n {
        for i in (j..n).rev() {
            c[i] = (c[i] - c[i - 1]) / (xs[i].0 - xs[i - j].0);
        }
    }
    let poly = |x: f64| (0..n).rev().fold(0.0, |acc, i| acc * (x - xs[i].0) + c[i]);
    let (mut lo, mut hi) = xs
        .windows(2)
        .find(|w| w[0].1.signum() != w[1].1.signum())
        .map(|w| (w[0].0, w[1].0))?;
    let mut f_lo = poly(lo);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        let f = poly(mid);
        if f.signum() == f_lo.signum() {
            lo = mid;
            f_lo = f;
        } else {
            hi = mid;
        }
    }
    let x = 0.5 * (lo + hi);
    x.is_finite().then_some(x)
}

/// One trial: the test function, the orbit, its position (fraction of the step).
struct Trial<const N: usize> {
    f: f64,
    orbit: Orbit<N>,
    x: f64,
}

/// Locates the zero of det(Φ − I) between `a` and `b` (its sign differs at the two, dp/ds has
/// the same sign at both). `located` is set when the estimate has converged to `locate_tol`
/// relative in the parameter; the orbit is the trial (or end) nearest to the point, which lay
/// at least `MIN_GAP` of the step from the estimate of its time.
pub(super) fn locate<F: Family<N>, const N: usize, const M: usize>(
    fam: &F,
    a: &Node<N>,
    b: &Node<N>,
    sc: &Scale<N>,
    opts: &ContOptions,
    work: &mut Work,
) -> Bifurcation<N> {
    let chord = (&b.z - &a.z).norm();
    // Cubic Hermite interpolant of the step, x ∈ [0, 1] (dz/dx = chord·t at the ends).
    let hermite = |x: f64| -> DVector<f64> {
        let (x2, x3) = (x * x, x * x * x);
        &a.z * (2.0 * x3 - 3.0 * x2 + 1.0)
            + &a.t * ((x3 - 2.0 * x2 + x) * chord)
            + &b.z * (3.0 * x2 - 2.0 * x3)
            + &b.t * ((x3 - x2) * chord)
    };
    let mut e_p = DVector::zeros(N + 1);
    e_p[N] = 1.0;
    let end = |n: &Node<N>, x: f64| Trial {
        f: bp_test(&n.orbit.multipliers),
        orbit: n.orbit.clone(),
        x,
    };
    // The orbit of the followed branch at the parameter of the interpolant's point x, or None
    // if the correction fails or lands farther from the prediction than a quarter of its
    // distance `gap` (in x) from the estimate: then it may have reached the other branch.
    let trial = |x: f64, gap: f64, work: &mut Work| -> Option<Trial<N>> {
        if x <= 0.0 {
            return Some(end(a, 0.0));
        }
        if x >= 1.0 {
            return Some(end(b, 1.0));
        }
        let z_pred = hermite(x);
        let base = if x < 0.5 { &a.e } else { &b.e };
        let (e, it) = correct::<F, N, M>(fam, Some(base), &z_pred, &e_p, sc, opts, work).ok()?;
        if (sc.hat(&e.y, e.p) - &z_pred).norm() > 0.25 * gap * chord {
            return None;
        }
        let sys = fam.at(e.p).ok()?;
        let orbit = point_from(&sys, &e, opts, it);
        Some(Trial {
            f: bp_test(&orbit.multipliers),
            orbit,
            x,
        })
    };
    let p_at = |x: f64| hermite(x)[N] * sc.lp;
    let tol_p = opts.locate_tol * a.e.p.abs().max(b.e.p.abs()).max(1e-300);
    let mut nodes = vec![end(a, 0.0), end(b, 1.0)];
    let mut est = zero(&nodes).unwrap_or(0.5);
    let mut located = false;
    for off in OFFSETS {
        let x = est + off;
        if x <= 0.0 || x >= 1.0 || nodes.iter().any(|n| (n.x - x).abs() < 0.5 * MIN_GAP) {
            continue;
        }
        let Some(t) = trial(x, off.abs(), work) else {
            break;
        };
        nodes.push(t);
        let Some(next) = zero(&nodes) else { break };
        let moved = (p_at(next) - p_at(est)).abs();
        est = next;
        if nodes.len() >= 4 && moved <= tol_p {
            located = true;
            break;
        }
    }
    let nearest = nodes
        .into_iter()
        .min_by(|u, v| (u.x - est).abs().total_cmp(&(v.x - est).abs()))
        .expect("two ends");
    Bifurcation {
        kind: BifurcationKind::BranchPoint,
        param: p_at(est),
        orbit: nearest.orbit,
        located,
        after_point: 0,
        eigenvector: None,
    }
}
