"""An independent NumPy/SciPy implementation of the ball screw model of ../../shared/MODEL.md.

Written from the contract text alone (not from the Rust sources), so that the FMU can be
checked against a second implementation: the Hertz constant with SciPy's elliptic integrals
and Brent's method, the preload offset, the contact kinematics of all 2·N balls, the
restoring forces and moments, and the equations of motion for `scipy.integrate.solve_ivp`.

Everything is SI. The state order is x, y, z, phi_x, phi_y, v_x, v_y, v_z, w_x, w_y.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
from scipy import optimize, special

STATE_NAMES = ["x", "y", "z", "phi_x", "phi_y", "v_x", "v_y", "v_z", "w_x", "w_y"]
INPUT_NAMES = ["F_x", "F_y", "F_z", "M_x", "M_y"]
LOAD_NAMES = ["F_Nx", "F_Ny", "F_Nz", "M_Nx", "M_Ny"]


@dataclasses.dataclass
class Params:
    """The contract's parameters with their defaults (MODEL.md, table "Parameters")."""

    d_m: float = 0.042
    lead: float = 0.016
    D_ball: float = 0.007144
    alpha_0: float = math.pi / 4
    L_nut: float = 0.144
    N_c: float = 2.5
    N_balls: int = 23
    m: float = 5.84
    I_x: float = 0.296
    I_y: float = 0.296
    F_preload: float = 1690.0
    f_s: float = 0.55
    f_n: float = 0.55
    E: float = 2.07e11
    nu: float = 0.3
    stiffness_factor: float = 1.0
    ball_layout: int = 1
    zeta_r: float = 0.0124
    f_r: float = 65.9
    zeta_a: float = 0.0213
    f_a: float = 102.0
    g: float = 9.81
    exc_F0: float = 0.0
    exc_omega: float = 0.0
    exc_arm: float = 0.072


# ---------------------------------------------------------------------------
# Hertz point contact (Harris), exact


def _elliptic(kappa: float) -> tuple[float, float]:
    """𝐊(e), 𝐄(e) at e² = 1 − 1/κ². SciPy takes the parameter m = e²; ellipkm1 takes
    1 − m = 1/κ² directly and keeps full precision for the slender ellipses here (κ ≈ 7–10)."""
    m1 = 1.0 / (kappa * kappa)
    return float(special.ellipkm1(m1)), float(special.ellipe(1.0 - m1))


def _curvature_difference(kappa: float) -> float:
    k, e = _elliptic(kappa)
    k2 = kappa * kappa
    return ((k2 + 1.0) * e - 2.0 * k) / ((k2 - 1.0) * e)


@dataclasses.dataclass
class HertzContact:
    curvature_sum: float
    curvature_difference: float
    kappa: float
    K: float  # load–deflection constant of this contact alone (N/m^1.5)
    a_star: float
    b_star: float

    def max_pressure(self, q, E: float, nu: float):
        """Largest contact pressure (Pa) for ball load(s) q (N)."""
        q = np.asarray(q, dtype=float)
        c = np.cbrt(3.0 * q * (1.0 - nu * nu) / (self.curvature_sum * E))
        a = self.a_star * c
        b = self.b_star * c
        with np.errstate(invalid="ignore", divide="ignore"):
            p = np.where(q > 0, 3.0 * q / (2.0 * math.pi * a * b), 0.0)
        return p


def hertz_contact(D: float, f_groove: float, rho_roll: float, E: float, nu: float) -> HertzContact:
    rho_groove = -1.0 / (f_groove * D)
    curvature_sum = 4.0 / D + rho_groove + rho_roll
    curvature_difference = abs(rho_roll - rho_groove) / curvature_sum
    assert 0.0 < curvature_difference < 1.0
    # F(κ) rises monotonically from 0 at κ = 1 to 1 as κ → ∞.
    kappa = optimize.brentq(
        lambda k: _curvature_difference(k) - curvature_difference,
        1.0 + 1e-9,
        1e4,
        xtol=1e-15,
        rtol=4 * np.finfo(float).eps,
        maxiter=500,
    )
    k_ell, e_ell = _elliptic(kappa)
    k2 = kappa * kappa
    delta_star = (2.0 * k_ell / math.pi) * (math.pi / (2.0 * k2 * e_ell)) ** (1.0 / 3.0)
    K = 2.0**1.5 * E / (3.0 * (1.0 - nu * nu)) * curvature_sum**-0.5 * delta_star**-1.5
    a_star = (2.0 * k2 * e_ell / math.pi) ** (1.0 / 3.0)
    b_star = (2.0 * e_ell / (math.pi * kappa)) ** (1.0 / 3.0)
    return HertzContact(curvature_sum, curvature_difference, kappa, K, a_star, b_star)


def contacts(p: Params) -> tuple[HertzContact, HertzContact]:
    """(ball–screw, ball–nut) contacts of the contract's geometry."""
    lam = math.atan(p.lead / (math.pi * p.d_m))
    ca = math.cos(p.alpha_0)
    rho_screw = 2.0 * ca * math.cos(lam) / (p.d_m - p.D_ball * ca)
    rho_nut = -2.0 * ca * math.cos(lam) / (p.d_m + p.D_ball * ca)
    return (
        hertz_contact(p.D_ball, p.f_s, rho_screw, p.E, p.nu),
        hertz_contact(p.D_ball, p.f_n, rho_nut, p.E, p.nu),
    )


def hertz_K(p: Params) -> float:
    """K (N/m^1.5): screw and nut contacts in series, times stiffness_factor."""
    screw, nut = contacts(p)
    return (screw.K ** (-2.0 / 3.0) + nut.K ** (-2.0 / 3.0)) ** -1.5 * p.stiffness_factor


def A_of(p: Params) -> float:
    return (p.f_s + p.f_n - 1.0) * p.D_ball


def preload_offset(p: Params, K: float) -> float:
    """z_p (m): N·K·δ0^1.5·(s0/ρ0) = F_preload."""
    A = A_of(p)
    r0 = A * math.cos(p.alpha_0)

    def residual(z_p):
        s0 = A * math.sin(p.alpha_0) + z_p
        rho0 = math.hypot(r0, s0)
        delta0 = max(rho0 - A, 0.0)
        return p.N_balls * K * delta0**1.5 * (s0 / rho0) - p.F_preload

    # δ0 = 0 at z_p = 0; the load grows monotonically with z_p.
    return optimize.brentq(residual, 0.0, A, xtol=1e-22, rtol=4 * np.finfo(float).eps, maxiter=500)


# ---------------------------------------------------------------------------
# Ball kinematics and restoring loads


class Model:
    """Contact kinematics, loads and equations of motion of MODEL.md.

    K and z_p may be given (e.g. the FMU's calculated parameters) or are computed here."""

    def __init__(self, p: Params, K: float | None = None, z_p: float | None = None, M_hold: float = 0.0):
        self.p = p
        self.A = A_of(p)
        self.K = hertz_K(p) if K is None else K
        self.z_p = preload_offset(p, self.K) if z_p is None else z_p
        self.M_hold = M_hold
        self.excitation = None
        n = p.N_balls
        k = np.arange(n)
        turns = 1.0 if p.ball_layout == 1 else p.N_c
        theta = 2.0 * math.pi * turns * k / n
        frac = theta / (2.0 * math.pi)
        # Section L then section R.
        self.theta = np.concatenate([theta, theta])
        self.a = np.concatenate([(p.N_c - frac) * p.lead, frac * p.lead])
        self.u = np.concatenate([-np.ones(n), np.ones(n)])
        self.v = np.concatenate([np.ones(n), -np.ones(n)])
        self.cos_t = np.cos(self.theta)
        self.sin_t = np.sin(self.theta)
        self.c_r = 4.0 * math.pi * p.zeta_r * p.f_r * p.m
        self.c_a = 4.0 * math.pi * p.zeta_a * p.f_a * p.m
        self.c_phi_x = self.c_r * p.I_x / p.m
        self.c_phi_y = self.c_r * p.I_y / p.m
        # r = r_rest + x·cosθ + y·sinθ − u·a·sinθ·phi_x + u·a·cosθ·phi_y
        # s = s_rest + z + (d_m/2)·sinθ·phi_x − (d_m/2)·cosθ·phi_y
        ua = self.u * self.a
        h = 0.5 * p.d_m
        zero = np.zeros(2 * n)
        g_r = np.stack([self.cos_t, self.sin_t, zero, -ua * self.sin_t, ua * self.cos_t], axis=1)
        g_s = np.stack([zero, zero, np.ones(2 * n), h * self.sin_t, -h * self.cos_t], axis=1)
        self._G = np.vstack([g_r, g_s])
        self._n2 = 2 * n
        self._rs_rest = np.concatenate(
            [np.full(2 * n, self.A * math.cos(p.alpha_0)), self.v * (self.A * math.sin(p.alpha_0) + self.z_p)]
        )
        self.mass = np.array([p.m, p.m, p.m, p.I_x, p.I_y])
        self.damping = np.array([self.c_r, self.c_r, self.c_a, self.c_phi_x, self.c_phi_y])

    def balls(self, q):
        """Per ball: r, s, ρ, δ, Q."""
        x, y, z, phi_x, phi_y = q
        p = self.p
        ua = self.u * self.a
        r = self.A * math.cos(p.alpha_0) + (x + ua * phi_y) * self.cos_t + (y - ua * phi_x) * self.sin_t
        s = (
            self.v * (self.A * math.sin(p.alpha_0) + self.z_p)
            + z
            + 0.5 * p.d_m * (phi_x * self.sin_t - phi_y * self.cos_t)
        )
        rho = np.hypot(r, s)
        delta = np.maximum(rho - self.A, 0.0)
        Q = self.K * delta**1.5
        return r, s, rho, delta, Q

    def load(self, q) -> np.ndarray:
        """F_Nx, F_Ny, F_Nz (N), M_Nx, M_Ny (N·m), exerted by the nut on the shaft."""
        r, s, rho, _, Q = self.balls(q)
        cos_a = r / rho
        sin_a = s / rho
        h = 0.5 * self.p.d_m
        ua = self.u * self.a
        return np.array(
            [
                np.sum(Q * cos_a * self.cos_t),
                np.sum(Q * cos_a * self.sin_t),
                np.sum(Q * sin_a),
                np.sum(Q * (-ua * cos_a + h * sin_a) * self.sin_t),
                np.sum(Q * (ua * cos_a - h * sin_a) * self.cos_t),
            ]
        )

    def contact_outputs(self, q) -> tuple[int, float, float]:
        """n_contact, Q_max (N), p_max (Pa)."""
        _, _, _, delta, Q = self.balls(q)
        screw, nut = contacts(self.p)
        p_max = max(
            float(np.max(screw.max_pressure(Q, self.p.E, self.p.nu))),
            float(np.max(nut.max_pressure(Q, self.p.E, self.p.nu))),
        )
        return int(np.count_nonzero(delta > 0)), float(np.max(Q)), p_max

    def jacobian(self, q, h_rel: float = 1e-6) -> np.ndarray:
        """∂F_N/∂q by central differences (steps scaled to the preload deflection)."""
        q = np.asarray(q, dtype=float)
        steps = np.array([1e-8, 1e-8, 1e-8, 1e-8 / self.p.d_m, 1e-8 / self.p.d_m]) * (h_rel / 1e-6)
        jac = np.empty((5, 5))
        for j in range(5):
            dq = np.zeros(5)
            dq[j] = steps[j]
            jac[:, j] = (self.load(q + dq) - self.load(q - dq)) / (2 * steps[j])
        return jac

    def applied(self, t: float, inputs=(0.0, 0.0, 0.0, 0.0, 0.0)) -> np.ndarray:
        """Right-hand side loads: gravity, inputs, excitation, holding moment.

        `inputs` is a 5-sequence or a function of t returning one; the excitation is
        exc_F0·sin(exc_omega·t) unless `self.excitation` (a function of t) replaces it."""
        p = self.p
        if callable(inputs):
            inputs = inputs(t)
        f = self.excitation(t) if self.excitation is not None else p.exc_F0 * math.sin(p.exc_omega * t)
        return np.array(
            [
                p.m * p.g + inputs[0] + f,
                inputs[1] + f,
                inputs[2] + f,
                inputs[3] + p.exc_arm * f,
                inputs[4] + p.exc_arm * f + self.M_hold,
            ]
        )

    def rhs(self, t, y, inputs=(0.0, 0.0, 0.0, 0.0, 0.0)):
        """dy/dt. solve_ivp calls this ~10⁵ times per test, so the loads are computed in the
        equivalent gradient form: r and s are affine in q, (r; s) = rs_rest + G·q, and
        F_N = Gᵀ·(Q/ρ·(r; s)) (the contract's sums, since cosα = r/ρ, sinα = s/ρ).
        `load` keeps the contract's literal form; a test checks that both agree."""
        rs = self._rs_rest + self._G @ y[:5]
        n = self._n2
        r = rs[:n]
        s = rs[n:]
        rho = np.sqrt(r * r + s * s)
        delta = np.maximum(rho - self.A, 0.0)
        q_over_rho = self.K * delta * np.sqrt(delta) / rho
        load = self._G.T @ (np.concatenate([q_over_rho, q_over_rho]) * rs)
        out = np.empty(10)
        out[:5] = y[5:]
        out[5:] = (self.applied(t, inputs) - self.damping * y[5:] - load) / self.mass
        return out

    def static_equilibrium(self, q0, inputs=(0.0, 0.0, 0.0, 0.0, 0.0)) -> np.ndarray:
        """q with F_N(q) = applied loads at rest (no excitation), by Newton from q0."""
        target = np.array([
            self.p.m * self.p.g + inputs[0],
            inputs[1],
            inputs[2],
            inputs[3],
            inputs[4] + self.M_hold,
        ])
        q = np.array(q0, dtype=float)
        for _ in range(50):
            res = self.load(q) - target
            dq = np.linalg.solve(self.jacobian(q), res)
            q = q - dq
            if np.all(np.abs(dq[:3]) < 1e-17) and np.all(np.abs(dq[3:]) < 1e-15):
                break
        return q


def integrate(model: Model, y0, t_eval, inputs=(0.0, 0.0, 0.0, 0.0, 0.0), t0=None, rtol=1e-11, atol=1e-15):
    """solve_ivp (DOP853) from y0 at t0 (default t_eval[0]); the states at t_eval, shape (len, 10)."""
    from scipy.integrate import solve_ivp

    t_eval = np.asarray(t_eval, dtype=float)
    t0 = t_eval[0] if t0 is None else t0
    sol = solve_ivp(
        lambda t, y: model.rhs(t, y, inputs),
        (t0, t_eval[-1]),
        np.asarray(y0, dtype=float),
        method="DOP853",
        t_eval=t_eval,
        rtol=rtol,
        atol=atol,
    )
    assert sol.success, sol.message
    return sol.y.T
