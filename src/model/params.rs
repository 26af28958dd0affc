//! The model's parameters, with the contract's names, SI units and defaults (MODEL.md).

use thiserror::Error;

/// How the balls of a section are placed around the screw.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BallLayout {
    /// The paper's eqs. 1–4: each section's N balls on one turn, θ_k = 2π(k − 1)/N.
    OneTurn = 1,
    /// Each section's N balls spread evenly over its N_c turns, θ_k = 2π·N_c·(k − 1)/N.
    Helical = 2,
}

/// Which integrator advances the state.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SolverKind {
    /// Fixed-step classical RK4 (the paper's method).
    Rk4 = 1,
    /// Adaptive Dormand–Prince 5(4) with error control.
    Adaptive = 2,
}

/// An invalid parameter: names it, gives its value and the allowed range.
#[derive(Clone, Debug, PartialEq, Error)]
#[error("parameter `{name}` = {value} is invalid: must be {allowed}")]
pub struct ParamError {
    /// The contract name of the parameter.
    pub name: &'static str,
    /// The value that was given.
    pub value: f64,
    /// The allowed range, in words.
    pub allowed: &'static str,
}

/// All parameters of the ball screw model. Field names are the FMI variable names.
#[allow(non_snake_case)]
#[derive(Clone, Debug, PartialEq)]
pub struct Params {
    /// Pitch circle diameter (m), default 0.042.
    pub d_m: f64,
    /// Lead P (m), default 0.016.
    pub lead: f64,
    /// Ball diameter (m), default 0.007144.
    pub D_ball: f64,
    /// Initial contact angle (rad), default π/4.
    pub alpha_0: f64,
    /// Nut length (m), default 0.144.
    pub L_nut: f64,
    /// Number of loaded circles (1), default 2.5.
    pub N_c: f64,
    /// Balls per section (the paper's N), default 23.
    pub N_balls: i32,
    /// Shaft mass (kg), default 5.84.
    pub m: f64,
    /// Rocking inertia about x (kg·m²), default 0.296.
    pub I_x: f64,
    /// Rocking inertia about y (kg·m²), default 0.296.
    pub I_y: f64,
    /// Preload of each section (N), default 1690.
    pub F_preload: f64,
    /// Screw groove conformity ratio (1), default 0.55.
    pub f_s: f64,
    /// Nut groove conformity ratio (1), default 0.55.
    pub f_n: f64,
    /// Young's modulus of balls and races (Pa), default 2.07e11.
    pub E: f64,
    /// Poisson's ratio of balls and races (1), default 0.3.
    pub nu: f64,
    /// Factor on the Hertz constant (1), default 1 (pure Hertz theory).
    pub stiffness_factor: f64,
    /// Ball placement, default [`BallLayout::OneTurn`].
    pub ball_layout: BallLayout,
    /// Contact pressure above which the FMU warns (Pa), default 4.2e9.
    pub p_limit: f64,
    /// Radial damping ratio (1), default 0.0124.
    pub zeta_r: f64,
    /// Frequency the radial damping was measured at (Hz), default 65.9.
    pub f_r: f64,
    /// Axial damping ratio (1), default 0.0213.
    pub zeta_a: f64,
    /// Frequency the axial damping was measured at (Hz), default 102.
    pub f_a: f64,
    /// Gravity along +x (m/s²), default 9.81.
    pub g: f64,
    /// Static tilt of the shaft about y held by `M_hold` (rad), default 0.
    pub deflection_angle: f64,
    /// Amplitude of the built-in harmonic excitation (N), default 0.
    pub exc_F0: f64,
    /// Angular frequency of the excitation (rad/s), default 0.
    pub exc_omega: f64,
    /// Lever arm of the excitation moment (m), default 0.072.
    pub exc_arm: f64,
    /// Start from the static equilibrium at rest, default true.
    pub start_at_equilibrium: bool,
    /// Start values of x, y, z, phi_x, phi_y, v_x, v_y, v_z, w_x, w_y (SI), default 0.
    pub start: [f64; 10],
    /// Integrator, default [`SolverKind::Adaptive`].
    pub solver: SolverKind,
    /// RK4 step (s), default 5e-6.
    pub step_size: f64,
    /// Largest step of the adaptive solver (s), default 1e-3.
    pub max_step: f64,
    /// Relative tolerance of the adaptive solver (1), default 1e-8.
    pub rel_tol: f64,
    /// Absolute tolerance of the adaptive solver (SI, rotations scaled by d_m/2), default 1e-12.
    pub abs_tol: f64,
}

impl Default for Params {
    fn default() -> Self {
        Params {
            d_m: 0.042,
            lead: 0.016,
            D_ball: 0.007144,
            alpha_0: std::f64::consts::FRAC_PI_4,
            L_nut: 0.144,
            N_c: 2.5,
            N_balls: 23,
            m: 5.84,
            I_x: 0.296,
            I_y: 0.296,
            F_preload: 1690.0,
            f_s: 0.55,
            f_n: 0.55,
            E: 2.07e11,
            nu: 0.3,
            stiffness_factor: 1.0,
            ball_layout: BallLayout::OneTurn,
            p_limit: 4.2e9,
            zeta_r: 0.0124,
            f_r: 65.9,
            zeta_a: 0.0213,
            f_a: 102.0,
            g: 9.81,
            deflection_angle: 0.0,
            exc_F0: 0.0,
            exc_omega: 0.0,
            exc_arm: 0.072,
            start_at_equilibrium: true,
            start: [0.0; 10],
            solver: SolverKind::Adaptive,
            step_size: 5e-6,
            max_step: 1e-3,
            rel_tol: 1e-8,
            abs_tol: 1e-12,
        }
    }
}

/// Names of the ten start values, in state order.
pub const START_NAMES: [&str; 10] = [
    "x_start",
    "y_start",
    "z_start",
    "phi_x_start",
    "phi_y_start",
    "v_x_start",
    "v_y_start",
    "v_z_start",
    "w_x_start",
    "w_y_start",
];

impl BallLayout {
    /// The layout for its contract code (1 or 2).
    pub fn from_code(code: i32) -> Result<Self, ParamError> {
        match code {
            1 => Ok(BallLayout::OneTurn),
            2 => Ok(BallLayout::Helical),
            _ => Err(ParamError {
                name: "ball_layout",
                value: code as f64,
                allowed: "1 (one turn) or 2 (helical)",
            }),
        }
    }
}

impl SolverKind {
    /// The solver for its contract code (1 or 2).
    pub fn from_code(code: i32) -> Result<Self, ParamError> {
        match code {
            1 => Ok(SolverKind::Rk4),
            2 => Ok(SolverKind::Adaptive),
            _ => Err(ParamError {
                name: "solver",
                value: code as f64,
                allowed: "1 (RK4) or 2 (adaptive)",
            }),
        }
    }
}

fn check(
    name: &'static str,
    value: f64,
    ok: bool,
    allowed: &'static str,
) -> Result<(), ParamError> {
    if value.is_finite() && ok {
        Ok(())
    } else {
        Err(ParamError {
            name,
            value,
            allowed,
        })
    }
}

fn positive(name: &'static str, value: f64) -> Result<(), ParamError> {
    check(name, value, value > 0.0, "finite and > 0")
}

fn non_negative(name: &'static str, value: f64) -> Result<(), ParamError> {
    check(name, value, value >= 0.0, "finite and >= 0")
}

fn finite(name: &'static str, value: f64) -> Result<(), ParamError> {
    check(name, value, true, "finite")
}

impl Params {
    /// Checks every parameter; the first invalid one is returned.
    pub fn validate(&self) -> Result<(), ParamError> {
        for (name, v) in [
            ("d_m", self.d_m),
            ("lead", self.lead),
            ("D_ball", self.D_ball),
            ("L_nut", self.L_nut),
        ] {
            positive(name, v)?;
        }
        check(
            "alpha_0",
            self.alpha_0,
            self.alpha_0 > 0.0 && self.alpha_0 < std::f64::consts::FRAC_PI_2,
            "in (0, π/2)",
        )?;
        positive("N_c", self.N_c)?;
        if self.N_balls < 3 {
            return Err(ParamError {
                name: "N_balls",
                value: self.N_balls as f64,
                allowed: ">= 3",
            });
        }
        for (name, v) in [
            ("m", self.m),
            ("I_x", self.I_x),
            ("I_y", self.I_y),
            ("E", self.E),
        ] {
            positive(name, v)?;
        }
        non_negative("F_preload", self.F_preload)?;
        check("f_s", self.f_s, self.f_s > 0.5, "finite and > 0.5")?;
        check("f_n", self.f_n, self.f_n > 0.5, "finite and > 0.5")?;
        check("nu", self.nu, self.nu > 0.0 && self.nu < 0.5, "in (0, 0.5)")?;
        positive("stiffness_factor", self.stiffness_factor)?;
        positive("p_limit", self.p_limit)?;
        non_negative("zeta_r", self.zeta_r)?;
        non_negative("zeta_a", self.zeta_a)?;
        non_negative("f_r", self.f_r)?;
        non_negative("f_a", self.f_a)?;
        finite("g", self.g)?;
        check(
            "deflection_angle",
            self.deflection_angle,
            self.deflection_angle.abs() < 0.1,
            "finite with |value| < 0.1 rad (small-rotation model)",
        )?;
        finite("exc_F0", self.exc_F0)?;
        finite("exc_omega", self.exc_omega)?;
        finite("exc_arm", self.exc_arm)?;
        for (name, v) in START_NAMES.iter().zip(self.start) {
            finite(name, v)?;
        }
        positive("step_size", self.step_size)?;
        positive("max_step", self.max_step)?;
        positive("rel_tol", self.rel_tol)?;
        positive("abs_tol", self.abs_tol)?;
        Ok(())
    }
}
