//! Ball-by-ball contact kinematics and the restoring forces, moments and their Jacobian.
//!
//! Per-ball constants are precomputed in structure-of-arrays form and padded to a multiple of
//! [`LANES`], so the hot loop runs on fixed-width lanes that the compiler vectorises, with a fixed
//! summation order (results do not depend on the machine or the thread count).

use super::params::BallLayout;
use nalgebra::{Matrix5, Vector5};

/// Width of the summation lanes.
pub const LANES: usize = 4;

/// Generalised coordinates q = (x, y, z, phi_x, phi_y), m and rad.
pub type Coords = [f64; 5];

/// Precomputed geometry of all 2·N balls.
#[derive(Clone, Debug, PartialEq)]
pub struct BallSet {
    /// Number of real balls (2·N_balls); the arrays are padded beyond it.
    pub count: usize,
    cos_t: Vec<f64>,
    sin_t: Vec<f64>,
    /// u·a (m): axial lever of the ball's radial force.
    ua: Vec<f64>,
    /// r at rest: A·cosα0 (m); the padding balls carry 0 here and in `mask`.
    r0: Vec<f64>,
    /// s at rest: v·(A·sinα0 + z_p) (m).
    s0: Vec<f64>,
    /// 1 for a real ball, 0 for padding.
    mask: Vec<f64>,
    half_dm: f64,
    a_dist: f64,
    k_hertz: f64,
}

/// Forces and moments the nut exerts on the shaft, and contact statistics.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ContactState {
    /// F_Nx, F_Ny, F_Nz (N), M_Nx, M_Ny (N·m).
    pub load: Coords,
    /// Balls with δ > 0.
    pub n_contact: i32,
    /// Largest ball load (N).
    pub q_max: f64,
    /// Contact potential Σ (2/5)·K·δ^2.5 (J).
    pub potential: f64,
}

impl BallSet {
    /// Lays out both sections for the contract's kinematics.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        n_balls: usize,
        n_c: f64,
        lead: f64,
        layout: BallLayout,
        d_m: f64,
        a_dist: f64,
        alpha_0: f64,
        z_p: f64,
        k_hertz: f64,
    ) -> Self {
        let count = 2 * n_balls;
        let padded = count.div_ceil(LANES) * LANES;
        let mut set = BallSet {
            count,
            cos_t: vec![0.0; padded],
            sin_t: vec![0.0; padded],
            ua: vec![0.0; padded],
            r0: vec![0.0; padded],
            s0: vec![0.0; padded],
            mask: vec![0.0; padded],
            half_dm: 0.5 * d_m,
            a_dist,
            k_hertz,
        };
        let turns = match layout {
            BallLayout::OneTurn => 1.0,
            BallLayout::Helical => n_c,
        };
        let tau = std::f64::consts::TAU;
        for k in 0..n_balls {
            let theta = tau * turns * k as f64 / n_balls as f64;
            // θ/2π as the contract writes it, for the axial positions a.
            let frac = theta / tau;
            for (i, (u, v, a)) in [(-1.0, 1.0, (n_c - frac) * lead), (1.0, -1.0, frac * lead)]
                .into_iter()
                .enumerate()
            {
                let j = k + i * n_balls;
                set.cos_t[j] = theta.cos();
                set.sin_t[j] = theta.sin();
                set.ua[j] = u * a;
                set.r0[j] = a_dist * alpha_0.cos();
                set.s0[j] = v * (a_dist * alpha_0.sin() + z_p);
                set.mask[j] = 1.0;
            }
        }
        set
    }

    /// Restoring forces and moments only: the right-hand side's hot path, no allocation.
    #[inline]
    pub fn load(&self, q: &Coords) -> Coords {
        let [x, y, z, phi_x, phi_y] = *q;
        let (h, a_dist, k) = (self.half_dm, self.a_dist, self.k_hertz);
        let mut acc = [[0.0_f64; LANES]; 5];
        let chunks = self
            .cos_t
            .chunks_exact(LANES)
            .zip(self.sin_t.chunks_exact(LANES))
            .zip(self.ua.chunks_exact(LANES))
            .zip(self.r0.chunks_exact(LANES))
            .zip(self.s0.chunks_exact(LANES))
            .zip(self.mask.chunks_exact(LANES));
        for (((((c, s), ua), r0), s0), mask) in chunks {
            for l in 0..LANES {
                let w = phi_y * c[l] - phi_x * s[l];
                let r = r0[l] + x * c[l] + y * s[l] + ua[l] * w;
                let sa = s0[l] + z - h * w;
                let rho = (r * r + sa * sa).sqrt();
                let delta = (rho - a_dist).max(0.0);
                // Q/ρ; the padding balls have mask 0 and ρ > 0 unless the shaft sits on the axis.
                let q_over_rho = mask[l] * k * delta * delta.sqrt() / rho.max(f64::MIN_POSITIVE);
                let fr = q_over_rho * r;
                let fs = q_over_rho * sa;
                let lever = ua[l] * fr - h * fs;
                acc[0][l] += fr * c[l];
                acc[1][l] += fr * s[l];
                acc[2][l] += fs;
                acc[3][l] -= lever * s[l];
                acc[4][l] += lever * c[l];
            }
        }
        acc.map(|lanes| (lanes[0] + lanes[1]) + (lanes[2] + lanes[3]))
    }

    /// Per-ball (r, s) on the contact plane and the gradients of r and s with respect to q.
    #[inline]
    fn ball(&self, j: usize, q: &Coords) -> (f64, f64, Coords, Coords) {
        let [x, y, z, phi_x, phi_y] = *q;
        let (c, s, ua, h) = (self.cos_t[j], self.sin_t[j], self.ua[j], self.half_dm);
        let w = phi_y * c - phi_x * s;
        let r = self.r0[j] + x * c + y * s + ua * w;
        let sa = self.s0[j] + z - h * w;
        (
            r,
            sa,
            [c, s, 0.0, -ua * s, ua * c],
            [0.0, 0.0, 1.0, h * s, -h * c],
        )
    }

    /// Forces, moments, contact count, largest ball load and potential energy (outputs path).
    pub fn state(&self, q: &Coords) -> ContactState {
        let mut out = ContactState::default();
        let k = self.k_hertz;
        for j in 0..self.count {
            let (r, sa, _, _) = self.ball(j, q);
            let delta = (r * r + sa * sa).sqrt() - self.a_dist;
            if delta > 0.0 {
                let load = k * delta * delta.sqrt();
                out.n_contact += 1;
                out.q_max = out.q_max.max(load);
                out.potential += 0.4 * load * delta;
            }
        }
        // The loads come from the right-hand side's own path, so outputs and dynamics agree.
        out.load = self.load(q);
        out
    }

    /// Analytic Jacobian ∂F_N/∂q (symmetric: F_N is the gradient of the contact potential).
    pub fn jacobian(&self, q: &Coords) -> Matrix5<f64> {
        let mut jac = Matrix5::zeros();
        let k = self.k_hertz;
        for j in 0..self.count {
            let (r, sa, gr, gs) = self.ball(j, q);
            let rho = (r * r + sa * sa).sqrt();
            let delta = rho - self.a_dist;
            if delta <= 0.0 {
                continue;
            }
            let load = k * delta * delta.sqrt();
            let d_load = 1.5 * k * delta.sqrt();
            let gr = Vector5::from(gr);
            let gs = Vector5::from(gs);
            let n = (gr * r + gs * sa) / rho;
            // ∇²ρ = (g_r g_rᵀ + g_s g_sᵀ − n nᵀ)/ρ for (r, s) linear in q.
            jac += n * n.transpose() * (d_load - load / rho)
                + (gr * gr.transpose() + gs * gs.transpose()) * (load / rho);
        }
        jac
    }
}
