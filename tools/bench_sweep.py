#!/usr/bin/env python3
"""Sweep benchmark: the Rust `ballscrew bifurcation` sweep against SciPy solve_ivp (DOP853) on an
independent NumPy implementation of the MODEL.md equations. Not part of the test suite.

    python tools/bench_sweep.py [--points 500] [--scipy-periods 10]

1. Times the full Rust sweep: 500 ω points over [500, 12000] rad/s at exc_F0 = 6000 N,
   300 transient + 100 sampled periods per point, adaptive solver, rel_tol 1e-8.
2. For a few ω of that sweep, times SciPy on `--scipy-periods` forcing periods and the Rust
   binary on the full 400 periods of the same point, and reports the speed ratio per simulated
   forcing period (the same work unit on both sides).
3. Checks the NumPy model against Rust: the first Poincaré points of one point, no transient
   (before any chaos can amplify differences), to a tolerance.
"""
import argparse, json, os, subprocess, sys, tempfile, time
import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import brentq
from scipy.special import ellipk, ellipe

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BIN = os.path.join(ROOT, "target", "release", "ballscrew")

# MODEL.md defaults
d_m, lead, D, alpha0, N_c, N = 0.042, 0.016, 0.007144, np.pi / 4, 2.5, 23
m, I_x, I_y, F_pre, f_s, f_n, E, nu = 5.84, 0.296, 0.296, 1690.0, 0.55, 0.55, 2.07e11, 0.3
zeta_r, f_r, zeta_a, f_a, g, arm = 0.0124, 65.9, 0.0213, 102.0, 9.81, 0.072


def hertz_k(f_j, sign):
    """Exact Hertz K_j (Harris), independent of the Rust code."""
    lam = np.arctan(lead / (np.pi * d_m))
    rho_g = -1.0 / (f_j * D)
    rho_r = sign * 2 * np.cos(alpha0) * np.cos(lam) / (d_m - sign * D * np.cos(alpha0))
    srho = 4.0 / D + rho_g + rho_r
    F = abs(rho_r - rho_g) / srho
    # scipy's ellipk/ellipe take the parameter m = e^2
    def fk(kappa):
        m_ = 1 - 1 / kappa**2
        return ((kappa**2 + 1) * ellipe(m_) - 2 * ellipk(m_)) / ((kappa**2 - 1) * ellipe(m_)) - F
    kappa = brentq(fk, 1.0 + 1e-9, 100.0, xtol=1e-14, rtol=1e-15)
    m_ = 1 - 1 / kappa**2
    dstar = (2 * ellipk(m_) / np.pi) * (np.pi / (2 * kappa**2 * ellipe(m_))) ** (1 / 3)
    return 2**1.5 * E / (3 * (1 - nu**2)) * srho**-0.5 * dstar**-1.5


K = (hertz_k(f_s, +1) ** (-2 / 3) + hertz_k(f_n, -1) ** (-2 / 3)) ** -1.5
A = (f_s + f_n - 1) * D
r0 = A * np.cos(alpha0)


def preload(zp):
    s0 = A * np.sin(alpha0) + zp
    rho = np.hypot(r0, s0)
    return N * K * max(rho - A, 0) ** 1.5 * s0 / rho - F_pre


z_p = brentq(preload, 0.0, A * 0.1, xtol=1e-20)
theta = 2 * np.pi * np.arange(N) / N
th = np.concatenate([theta, theta])
a_l = np.concatenate([(N_c - theta / (2 * np.pi)) * lead, theta / (2 * np.pi) * lead])
u = np.concatenate([-np.ones(N), np.ones(N)])
v = -u
c, s_ = np.cos(th), np.sin(th)
c_r = 4 * np.pi * zeta_r * f_r * m
c_a = 4 * np.pi * zeta_a * f_a * m
damp = np.array([c_r, c_r, c_a, c_r * I_x / m, c_r * I_y / m])
mass = np.array([m, m, m, I_x, I_y])


def restoring(q):
    x, y, z, px, py = q
    r = A * np.cos(alpha0) + (x + u * a_l * py) * c + (y - u * a_l * px) * s_
    s = v * (A * np.sin(alpha0) + z_p) + z + 0.5 * d_m * (px * s_ - py * c)
    rho = np.hypot(r, s)
    delta = np.maximum(rho - A, 0.0)
    Q = K * delta**1.5
    ca, sa = r / rho, s / rho
    return np.array([
        np.sum(Q * ca * c), np.sum(Q * ca * s_), np.sum(Q * sa),
        np.sum(Q * (-u * a_l * ca + 0.5 * d_m * sa) * s_),
        np.sum(Q * (u * a_l * ca - 0.5 * d_m * sa) * c),
    ])


def make_rhs(F0, omega):
    ext0 = np.array([m * g, 0, 0, 0, 0])
    pattern = np.array([1, 1, 1, arm, arm])

    def rhs(t, y):
        q, w = y[:5], y[5:]
        f = ext0 + pattern * F0 * np.sin(omega * t)
        return np.concatenate([w, (f - damp * w - restoring(q)) / mass])
    return rhs


def atol_vec():
    rot = 1e-12 / (0.5 * d_m)
    return np.array([1e-12, 1e-12, 1e-12, rot, rot] * 2)


def rust(args):
    t = time.perf_counter()
    out = subprocess.run([BIN] + args, capture_output=True, text=True)
    if out.returncode != 0:
        sys.exit(f"ballscrew {' '.join(args)} failed: {out.stderr}")
    return time.perf_counter() - t, out


def read_poincare(path):
    data = np.loadtxt(path, delimiter=",", skiprows=1)
    return np.atleast_2d(data)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--points", type=int, default=500)
    ap.add_argument("--scipy-periods", type=int, default=10)
    ap.add_argument("--omegas", default="2000,6000,11000")
    a = ap.parse_args()
    if not os.path.exists(BIN):
        sys.exit("build first: cargo build --release")
    tmp = tempfile.mkdtemp()
    F0 = 6000.0

    full_csv = os.path.join(tmp, "sweep.csv")
    t_full, _ = rust(["bifurcation", "--param", "exc_omega", "--from", "500", "--to", "12000", "--points", str(a.points),
                      "--transient-periods", "300", "--periods", "100", "--set", f"exc_F0={F0}", "--out", full_csv])
    print(f"Rust sweep: {a.points} points x 400 periods, exc_F0 = 6000 N, rtol 1e-8: {t_full:.2f} s "
          f"on {os.cpu_count()} cores (target <= 20 s)")

    eq = json.loads(rust(["modes", "--json"])[1].stdout)["equilibrium"]
    y0 = np.array([eq[k] for k in ("x", "y", "z", "phi_x", "phi_y")] + [0.0] * 5)

    print(f"\nper simulated forcing period (SciPy DOP853 on {a.scipy_periods} periods, Rust on 400):")
    ratios = []
    for omega in [float(w) for w in a.omegas.split(",")]:
        T = 2 * np.pi / omega
        t = time.perf_counter()
        sol = solve_ivp(make_rhs(F0, omega), (0, a.scipy_periods * T), y0, method="DOP853", rtol=1e-8,
                        atol=atol_vec(), max_step=1e-3)
        t_py = (time.perf_counter() - t) / a.scipy_periods
        reps = 5
        t_rs = min(rust(["bifurcation", "--from", str(omega), "--to", str(omega), "--points", "1",
                         "--transient-periods", "300", "--periods", "100", "--set", f"exc_F0={F0}",
                         "--out", os.path.join(tmp, "one.csv")])[0] for _ in range(reps)) / 400
        ratios.append(t_py / t_rs)
        print(f"  omega = {omega:7.0f} rad/s: SciPy {t_py*1e3:8.2f} ms/period ({sol.nfev} rhs evals), "
              f"Rust {t_rs*1e6:8.1f} us/period (incl. process start), ratio {t_py/t_rs:7.0f}x")
    print(f"speed ratio (geometric mean): {np.exp(np.mean(np.log(ratios))):.0f}x (target >= 300x)")

    # Independent check of the equations: first Poincaré points, from equilibrium, no transient.
    omega, n = 3000.0, 20
    T = 2 * np.pi / omega
    one = os.path.join(tmp, "check.csv")
    rust(["bifurcation", "--from", str(omega), "--to", str(omega), "--points", "1", "--transient-periods", "0",
          "--periods", str(n), "--set", f"exc_F0={F0}", "--set", "rel_tol=1e-11", "--set", "abs_tol=1e-16",
          "--out", one])
    rs = read_poincare(one)[:, 2:]
    sol = solve_ivp(make_rhs(F0, omega), (0, n * T), y0, method="DOP853", rtol=1e-11, atol=atol_vec() * 1e-4,
                    t_eval=[k * T for k in range(1, n + 1)], max_step=1e-3)
    py = sol.y.T
    scale = np.array([1, 1, 1, 0.5 * d_m, 0.5 * d_m] * 2)
    amp = np.max(np.abs((rs[:, :5] - y0[:5]) * scale[:5]))
    vel = np.max(np.abs(rs[:, 5:] * scale[5:]))
    err_q = np.max(np.abs((rs[:, :5] - py[:, :5]) * scale[:5])) / amp
    err_v = np.max(np.abs((rs[:, 5:] - py[:, 5:]) * scale[5:])) / vel
    print(f"\nPoincaré check at omega = {omega} rad/s, F0 = {F0} N, {n} periods from equilibrium: "
          f"K = {K:.6e} N/m^1.5, z_p = {z_p:.6e} m (NumPy); "
          f"max deviation {err_q:.2e} (displacements) / {err_v:.2e} (rates) of the amplitude")
    ok = err_q < 1e-4 and err_v < 1e-4
    print("agreement:", "OK (< 1e-4)" if ok else "FAILED")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
