//! The ball screw model of `docs/model.md`: parameters, derived quantities, contact forces,
//! equations of motion, statics and linear modes. Pure: no I/O, no `unsafe`, no C types.

pub mod contact;
pub use ballscrew_decl as decl;
pub mod domain;
pub mod drive;
pub mod hertz;
pub mod params;
mod statics;

pub use contact::{BallSet, ContactState, Coords};
pub use hertz::{BallContact, ContactSide, HertzContact};
/// Names of the ten state components x … w_y, in state order: the FMU's state outputs, the
/// command's CSV columns, and with `_start` the start-value parameters.
pub const STATE_NAMES: [&str; N_STATE] = [
    "x", "y", "z", "phi_x", "phi_y", "v_x", "v_y", "v_z", "w_x", "w_y",
];

pub use params::{BallLayout, OnInvalid, ParamError, Params, SolverKind, START_NAMES};

use nalgebra::{Matrix5, SymmetricEigen};
use std::f64::consts::PI;
use thiserror::Error;

/// Number of state components: x, y, z, phi_x, phi_y and their rates.
pub const N_STATE: usize = 10;

/// The state vector (x, y, z, phi_x, phi_y, v_x, v_y, v_z, w_x, w_y), SI.
pub type State = [f64; N_STATE];

/// Why a model could not be built from its parameters.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum ModelError {
    /// A parameter is out of its range.
    #[error(transparent)]
    Param(#[from] ParamError),
    /// The groove geometry has no elliptical Hertz contact.
    #[error("the {0:?} contact has no Hertz solution for this geometry (check f_s, f_n, D_ball, d_m, alpha_0)")]
    Contact(ContactSide),
    /// The preload offset z_p could not be found.
    #[error("no preload offset z_p gives F_preload = {0} N")]
    Preload(f64),
    /// Newton's method found no static equilibrium.
    #[error("no static equilibrium found ({reason}); largest residual {residual:.3e} N")]
    NoEquilibrium {
        /// What went wrong.
        reason: &'static str,
        /// Largest force or moment residual reached (N or N·m).
        residual: f64,
    },
    /// The linearised system at the equilibrium has a non-positive stiffness eigenvalue.
    #[error("the static equilibrium is not stable: stiffness eigenvalue {0:.3e} <= 0")]
    Unstable(f64),
}

/// Quantities derived from the parameters (the FMI calculated parameters).
#[allow(non_snake_case)]
#[derive(Clone, Debug, PartialEq)]
pub struct Derived {
    /// Distance between the raceway curvature centres (m).
    pub A: f64,
    /// Hertz constant of one ball, including `stiffness_factor` (N/m^1.5).
    pub K: f64,
    /// Axial preload offset of each section (m).
    pub z_p: f64,
    /// Radial damping coefficient (N·s/m).
    pub c_r: f64,
    /// Axial damping coefficient (N·s/m).
    pub c_a: f64,
    /// Rocking damping about x (N·m·s/rad).
    pub c_phi_x: f64,
    /// Rocking damping about y (N·m·s/rad).
    pub c_phi_y: f64,
    /// Constant moment that holds the deflection angle (N·m).
    pub M_hold: f64,
    /// Free static equilibrium (no tilt held), q = (x, y, z, phi_x, phi_y).
    pub q_free: Coords,
    /// Static equilibrium with the deflection angle held: where the simulation starts.
    pub q_eq: Coords,
    /// Undamped natural frequencies at `q_eq`, ascending (Hz).
    pub f_nat: [f64; 5],
    /// Mass-normalised mode shapes, `mode_shapes[i]` belongs to `f_nat[i]`.
    pub mode_shapes: [Coords; 5],
    /// Hertz solution of the two contacts of a ball.
    pub contact: BallContact,
}

/// A validated model: parameters, derived quantities and the precomputed ball set.
#[derive(Clone, Debug, PartialEq)]
pub struct Model {
    params: Params,
    derived: Derived,
    balls: BallSet,
    inv_mass: [f64; 5],
}

/// Loads applied to the shaft besides the contacts: inputs and the excitation, at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Applied {
    /// F_x, F_y, F_z (N), M_x, M_y (N·m): the FMU inputs.
    pub inputs: Coords,
    /// The excitation phase ϑ (rad).
    pub phase: f64,
}

fn damping(p: &Params) -> (f64, f64, f64, f64) {
    let c_r = 4.0 * PI * p.zeta_r * p.f_r * p.m;
    let c_a = 4.0 * PI * p.zeta_a * p.f_a * p.m;
    (c_r, c_a, c_r * p.I_x / p.m, c_r * p.I_y / p.m)
}

/// Solves N·K·δ0^1.5·(s0/ρ0) = F_preload for z_p ≥ 0 by bisection to the last floating-point value.
fn preload_offset(p: &Params, a_dist: f64, k: f64) -> Result<f64, ModelError> {
    let r0 = a_dist * p.alpha_0.cos();
    let axial = |z_p: f64| {
        let s0 = a_dist * p.alpha_0.sin() + z_p;
        let rho = r0.hypot(s0);
        let delta = (rho - a_dist).max(0.0);
        p.N_balls as f64 * k * delta * delta.sqrt() * s0 / rho
    };
    if p.F_preload == 0.0 {
        return Ok(0.0);
    }
    let (mut lo, mut hi) = (0.0_f64, a_dist * 1e-3);
    while axial(hi) < p.F_preload {
        lo = hi;
        hi *= 2.0;
        if hi > a_dist {
            return Err(ModelError::Preload(p.F_preload));
        }
    }
    loop {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if axial(mid) < p.F_preload {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    // Of the two neighbours, the one whose preload is closer.
    Ok(
        if (axial(lo) - p.F_preload).abs() < (axial(hi) - p.F_preload).abs() {
            lo
        } else {
            hi
        },
    )
}

impl Model {
    /// Validates the parameters and computes every derived quantity, the equilibrium and the modes.
    ///
    /// ```
    /// use ballscrew_physics::model::{Model, Params};
    ///
    /// let model = Model::new(Params { F_preload: 2400.0, ..Params::default() })?;
    /// // The rocking modes come first; the axial mode of the contact is the highest.
    /// let f = model.derived().f_nat;
    /// assert!(f.windows(2).all(|w| w[0] <= w[1]) && f[4] > 1000.0);
    /// // A value outside its range is an error naming the parameter.
    /// let bad = Model::new(Params { N_balls: 0, ..Params::default() });
    /// assert!(bad.unwrap_err().to_string().contains("N_balls"));
    /// # Ok::<(), ballscrew_physics::model::ModelError>(())
    /// ```
    pub fn new(params: Params) -> Result<Self, ModelError> {
        params.validate()?;
        let p = &params;
        let a_dist = (p.f_s + p.f_n - 1.0) * p.D_ball;
        let contact =
            BallContact::solve(p.d_m, p.lead, p.D_ball, p.alpha_0, p.f_s, p.f_n, p.E, p.nu)
                .map_err(ModelError::Contact)?;
        let k = contact.series_stiffness * p.stiffness_factor;
        let z_p = preload_offset(p, a_dist, k)?;
        let balls = BallSet::new(
            p.N_balls as usize,
            p.N_c,
            p.lead,
            p.ball_layout,
            p.d_m,
            a_dist,
            p.alpha_0,
            z_p,
            k,
        );
        let (c_r, c_a, c_phi_x, c_phi_y) = damping(p);
        let derived = Derived {
            A: a_dist,
            K: k,
            z_p,
            c_r,
            c_a,
            c_phi_x,
            c_phi_y,
            M_hold: 0.0,
            q_free: [0.0; 5],
            q_eq: [0.0; 5],
            f_nat: [0.0; 5],
            mode_shapes: [[0.0; 5]; 5],
            contact,
        };
        let inv_mass = [1.0 / p.m, 1.0 / p.m, 1.0 / p.m, 1.0 / p.I_x, 1.0 / p.I_y];
        let mut model = Model {
            params,
            derived,
            balls,
            inv_mass,
        };
        let weight = [model.params.m * model.params.g, 0.0, 0.0, 0.0, 0.0];
        let scale = model.params.F_preload.max(weight[0].abs()).max(1.0);
        let q_free = statics::solve(&model.balls, &weight, [0.0; 5], None, scale)?.0;
        let (q_eq, m_hold) = if model.params.deflection_angle == 0.0 {
            (q_free, 0.0)
        } else {
            statics::solve(
                &model.balls,
                &weight,
                q_free,
                Some(q_free[4] + model.params.deflection_angle),
                scale,
            )?
        };
        model.derived.q_free = q_free;
        model.derived.q_eq = q_eq;
        model.derived.M_hold = m_hold;
        let (f_nat, shapes) = model.modes_at(&q_eq)?;
        model.derived.f_nat = f_nat;
        model.derived.mode_shapes = shapes;
        Ok(model)
    }

    /// The parameters this model was built from (with any tunable changes applied).
    pub fn params(&self) -> &Params {
        &self.params
    }

    /// The derived quantities.
    pub fn derived(&self) -> &Derived {
        &self.derived
    }

    /// The precomputed ball set.
    pub fn balls(&self) -> &BallSet {
        &self.balls
    }

    /// Changes the excitation amplitude (N) and frequency (rad/s): tunable during a simulation.
    pub fn set_excitation(&mut self, exc_f0: f64, exc_omega: f64) -> Result<(), ParamError> {
        let mut p = self.params.clone();
        p.exc_F0 = exc_f0;
        p.exc_omega = exc_omega;
        p.validate()?;
        self.params = p;
        Ok(())
    }

    /// Changes the damping ratios: tunable during a simulation. The coefficients follow.
    pub fn set_damping_ratios(&mut self, zeta_r: f64, zeta_a: f64) -> Result<(), ParamError> {
        let mut p = self.params.clone();
        p.zeta_r = zeta_r;
        p.zeta_a = zeta_a;
        p.validate()?;
        (
            self.derived.c_r,
            self.derived.c_a,
            self.derived.c_phi_x,
            self.derived.c_phi_y,
        ) = damping(&p);
        self.params = p;
        Ok(())
    }

    /// The state the simulation starts from: the held equilibrium at rest, or the start values.
    pub fn initial_state(&self) -> State {
        if self.params.start_at_equilibrium {
            let mut y = [0.0; N_STATE];
            y[..5].copy_from_slice(&self.derived.q_eq);
            y
        } else {
            self.params.start()
        }
    }

    /// Restoring forces and moments F_N(q) (N, N·m).
    #[inline]
    pub fn restoring(&self, q: &Coords) -> Coords {
        self.balls.load(q)
    }

    /// Loads, contact count, largest ball load and potential at q.
    pub fn contact_state(&self, q: &Coords) -> ContactState {
        self.balls.state(q)
    }

    /// Largest contact pressure (Pa) for a largest ball load `q_max` (N).
    pub fn max_pressure(&self, q_max: f64) -> f64 {
        self.derived.contact.max_pressure(q_max)
    }

    /// ∂F_N/∂q, analytic and symmetric.
    pub fn jacobian(&self, q: &Coords) -> Matrix5<f64> {
        self.balls.jacobian(q)
    }

    /// The excitation force F0·sin ϑ (N).
    #[inline]
    pub fn excitation(&self, phase: f64) -> f64 {
        if self.params.exc_F0 == 0.0 {
            0.0
        } else {
            self.params.exc_F0 * phase.sin()
        }
    }

    /// The equations of motion: writes dy/dt into `dy`; allocates nothing.
    #[inline]
    pub fn rhs(&self, y: &State, applied: &Applied, dy: &mut State) {
        let q = [y[0], y[1], y[2], y[3], y[4]];
        let f_n = self.balls.load(&q);
        let d = &self.derived;
        let exc = self.excitation(applied.phase);
        let u = &applied.inputs;
        let p = &self.params;
        let damping = [d.c_r, d.c_r, d.c_a, d.c_phi_x, d.c_phi_y];
        let external = [
            p.m * p.g + u[0] + exc,
            u[1] + exc,
            u[2] + exc,
            u[3] + p.exc_arm * exc,
            u[4] + p.exc_arm * exc + d.M_hold,
        ];
        for i in 0..5 {
            dy[i] = y[i + 5];
            dy[i + 5] = (external[i] - damping[i] * y[i + 5] - f_n[i]) * self.inv_mass[i];
        }
    }

    /// Total mechanical energy ½(m·v² + I·w²) + V − m·g·x − M_hold·phi_y (J), conserved without
    /// damping, inputs and excitation.
    pub fn energy(&self, y: &State) -> f64 {
        let p = &self.params;
        let kinetic = 0.5
            * (p.m * (y[5] * y[5] + y[6] * y[6] + y[7] * y[7])
                + p.I_x * y[8] * y[8]
                + p.I_y * y[9] * y[9]);
        let q = [y[0], y[1], y[2], y[3], y[4]];
        kinetic + self.balls.state(&q).potential - p.m * p.g * y[0] - self.derived.M_hold * y[4]
    }

    /// Natural frequencies (Hz, ascending) and mass-normalised mode shapes linearised at q.
    pub fn modes_at(&self, q: &Coords) -> Result<([f64; 5], [Coords; 5]), ModelError> {
        let jac = self.jacobian(q);
        let sym = (jac + jac.transpose()) * 0.5;
        let s = Matrix5::from_diagonal(&nalgebra::Vector5::from(self.inv_mass.map(f64::sqrt)));
        let eig = SymmetricEigen::new(s * sym * s);
        let mut order: Vec<usize> = (0..5).collect();
        order.sort_by(|&a, &b| eig.eigenvalues[a].total_cmp(&eig.eigenvalues[b]));
        let mut f_nat = [0.0; 5];
        let mut shapes = [[0.0; 5]; 5];
        for (slot, &i) in order.iter().enumerate() {
            let lambda = eig.eigenvalues[i];
            if !(lambda > 0.0) {
                return Err(ModelError::Unstable(lambda));
            }
            f_nat[slot] = lambda.sqrt() / (2.0 * PI);
            let v = s * eig.eigenvectors.column(i);
            // Sign convention: the largest component positive, so shapes are reproducible.
            let big = v
                .iter()
                .copied()
                .fold(0.0_f64, |m, c| if c.abs() > m.abs() { c } else { m });
            for (k, c) in v.iter().enumerate() {
                shapes[slot][k] = c * big.signum();
            }
        }
        Ok((f_nat, shapes))
    }
}
