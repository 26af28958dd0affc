"""Checks of the test suite's own independent model (reference_model.py), so that a mistake
there cannot masquerade as agreement or disagreement with the FMU. No FMU needed."""

import math

import numpy as np

import reference_model as ref


def hamrock_brewe_K(p: ref.Params) -> float:
    """The Hamrock–Brewe closed-form approximation of the same Hertz contacts in series."""
    lam = math.atan(p.lead / (math.pi * p.d_m))
    ca = math.cos(p.alpha_0)
    e_prime = p.E / (1 - p.nu**2)

    def one(f, rho_roll):
        inv_rx = 2 / p.D_ball + rho_roll
        inv_ry = 2 / p.D_ball - 1 / (f * p.D_ball)
        ratio = inv_rx / inv_ry  # Ry/Rx
        kappa = 1.0339 * ratio**0.636
        e_ell = 1.0003 + 0.5968 / ratio
        k_ell = 1.5277 + 0.6023 * math.log(ratio)
        r_eff = 1 / (inv_rx + inv_ry)
        q = 100.0
        delta = k_ell * ((9 / (2 * e_ell * r_eff)) * (q / (math.pi * kappa * e_prime)) ** 2) ** (1 / 3)
        return q / delta**1.5

    ks = one(p.f_s, 2 * ca * math.cos(lam) / (p.d_m - p.D_ball * ca))
    kn = one(p.f_n, -2 * ca * math.cos(lam) / (p.d_m + p.D_ball * ca))
    return (ks ** (-2 / 3) + kn ** (-2 / 3)) ** -1.5


def test_hertz_constant_check_values():
    p = ref.Params()
    K = ref.hertz_K(p)
    assert abs(K - 6.518e9) / 6.518e9 < 1e-4
    # MODEL.md: the Hamrock–Brewe closed forms give 6.485e9, 0.5 % low.
    hb = hamrock_brewe_K(p)
    assert abs(hb - 6.485e9) / 6.485e9 < 1e-3
    assert 0.003 < (K - hb) / K < 0.007
    assert abs(ref.preload_offset(p, K) - 8.868e-6) < 1e-9
    assert abs(ref.A_of(p) - 7.144e-4) < 1e-15
    # The preload condition holds at z_p.
    z_p = ref.preload_offset(p, K)
    s0 = ref.A_of(p) * math.sin(p.alpha_0) + z_p
    rho0 = math.hypot(ref.A_of(p) * math.cos(p.alpha_0), s0)
    assert abs(p.N_balls * K * (rho0 - ref.A_of(p)) ** 1.5 * s0 / rho0 - p.F_preload) < 1e-9


def test_gradient_form_rhs_equals_the_literal_contract_sums():
    p = ref.Params(exc_F0=200.0, exc_omega=900.0, ball_layout=2)
    model = ref.Model(p)
    rng = np.random.default_rng(1)
    for _ in range(20):
        y = np.concatenate([rng.normal(0, 4e-6, 3), rng.normal(0, 1e-4, 2), rng.normal(0, 1e-2, 5)])
        literal = np.concatenate([y[5:], (model.applied(0.01) - model.damping * y[5:] - model.load(y[:5])) / model.mass])
        np.testing.assert_allclose(model.rhs(0.01, y), literal, rtol=1e-12, atol=1e-9)


def test_loads_are_the_gradient_of_the_contact_potential():
    model = ref.Model(ref.Params())

    def potential(q):
        _, _, _, delta, _ = model.balls(q)
        return np.sum(0.4 * model.K * delta**2.5)

    q = np.array([3e-6, -2e-6, 4e-6, 5e-5, -8e-5])
    steps = [1e-9, 1e-9, 1e-9, 1e-8, 1e-8]
    grad = []
    for j, h in enumerate(steps):
        dq = np.zeros(5)
        dq[j] = h
        grad.append((potential(q + dq) - potential(q - dq)) / (2 * h))
    np.testing.assert_allclose(model.load(q), grad, rtol=1e-6)


def test_undamped_free_motion_conserves_energy():
    p = ref.Params(zeta_r=0.0, zeta_a=0.0)
    model = ref.Model(p)
    q_eq = model.static_equilibrium(np.zeros(5))
    y0 = np.concatenate([q_eq + np.array([2e-6, -1e-6, 3e-6, 2e-5, -3e-5]), np.zeros(5)])

    def energy(y):
        _, _, _, delta, _ = model.balls(y[:5])
        return 0.5 * np.sum(model.mass * y[5:] ** 2) + np.sum(0.4 * model.K * delta**2.5) - p.m * p.g * y[0]

    t = np.linspace(0, 0.005, 6)
    ys = ref.integrate(model, y0, t)
    e = np.array([energy(y) for y in ys])
    kinetic_peak = max(0.5 * np.sum(model.mass * y[5:] ** 2) for y in ys)
    assert kinetic_peak > 1e-4
    assert np.max(np.abs(e - e[0])) < 1e-8 * kinetic_peak
