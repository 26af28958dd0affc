//! Physics checks of the feed drive (MODEL.md, "The feed drive"): reduction to the ball screw,
//! energy and power balance, the ideal-gear limit, the statics and their axial stiffness, the
//! loss of preload, the analytic Jacobian. Every assertion is on a number with a tolerance
//! that means something.

use ballscrew::model::drive::{
    idx, DriveInputs, DriveModel, DriveParams, DriveState, N_DRIVE_COORDS, N_DRIVE_STATE,
};
use ballscrew::model::{Model, Params, SolverKind};
use ballscrew::simulation::{drive_absolute_tolerances, DriveSimulation, Simulation};
use ballscrew::solver::{Dopri5, Dopri5Options, OdeSystem, Rk4};

fn drive(p: DriveParams) -> DriveModel {
    DriveModel::new(p).expect("valid parameters")
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// The drive with the screw, the motor and the table pinned (their rates forced to zero).
struct Pinned<'a> {
    model: &'a DriveModel,
    inputs: DriveInputs,
    omega: f64,
}

impl OdeSystem<N_DRIVE_STATE> for Pinned<'_> {
    fn rhs(&self, t: f64, y: &DriveState, dy: &mut DriveState) {
        // The excitation phase exactly as the ball screw's simulation advances it.
        let phase = 0.0 + self.omega * (t - 0.0);
        self.model.rhs(y, &self.inputs, phase, dy);
        for i in [idx::PHI_S, idx::PHI_M, idx::Z_T] {
            dy[i] = 0.0;
            dy[i + N_DRIVE_COORDS] = 0.0;
        }
    }
}

#[test]
fn with_table_and_rotation_pinned_and_no_bearing_the_shaft_moves_as_the_ball_screw_bit_for_bit() {
    for solver in [SolverKind::Rk4, SolverKind::Adaptive] {
        let mut rig = Params {
            solver,
            exc_F0: 400.0,
            exc_omega: 6000.0,
            deflection_angle: 2e-4,
            ..Params::default()
        };
        rig.step_size = 2e-6;
        let screw = Model::new(rig.clone()).unwrap();
        let mut p = DriveParams {
            solver,
            exc_F0: rig.exc_F0,
            exc_omega: rig.exc_omega,
            deflection_angle: rig.deflection_angle,
            step_size: rig.step_size,
            k_b: 0.0,
            c_b: 0.0,
            start_at_equilibrium: false,
            ..DriveParams::default()
        };
        let q = screw.derived().q_eq;
        [
            p.x_start,
            p.y_start,
            p.z_start,
            p.phi_x_start,
            p.phi_y_start,
        ] = q;
        let m = drive(p);
        // Same M_hold: the drive's statics are the ball screw's.
        assert_eq!(m.screw().derived().M_hold, screw.derived().M_hold);
        let loads = [30.0, -20.0, 150.0, 1.5, -2.0];
        let mut sim = Simulation::new(screw.clone(), 0.0);
        for (i, f) in loads.iter().enumerate() {
            sim.set_input(i, *f);
        }
        let t_end = 5e-3;
        sim.advance(t_end).unwrap();
        let mut inputs = [0.0; 7];
        inputs[..5].copy_from_slice(&loads);
        let pinned = Pinned {
            model: &m,
            inputs,
            omega: rig.exc_omega,
        };
        let mut y = m.initial_state();
        match solver {
            SolverKind::Rk4 => {
                Rk4 {
                    max_step: rig.step_size,
                }
                .integrate(&pinned, 0.0, t_end, &mut y)
                .unwrap();
            }
            SolverKind::Adaptive => {
                let options = Dopri5Options {
                    rel_tol: rig.rel_tol,
                    abs_tol: drive_absolute_tolerances(&m),
                    max_step: rig.max_step,
                    ..Dopri5Options::default()
                };
                let mut dopri = Dopri5 {
                    options,
                    next_step: 0.0,
                    last_error: 1e-4,
                };
                dopri.integrate(&pinned, 0.0, t_end, &mut y).unwrap();
            }
        }
        let shaft = [0, 1, 2, 3, 4, 8, 9, 10, 11, 12];
        for (k, &i) in shaft.iter().enumerate() {
            assert_eq!(
                y[i].to_bits(),
                sim.state()[k].to_bits(),
                "{solver:?}: component {i}: drive {:e}, ball screw {:e}",
                y[i],
                sim.state()[k]
            );
        }
        // It moved: the excitation and the loads drove the shaft far from its start.
        assert!((sim.state()[2] - q[2]).abs() > 1e-7, "{:e}", sim.state()[2]);
    }
}

fn undamped(p: DriveParams) -> DriveParams {
    DriveParams {
        zeta_r: 0.0,
        zeta_a: 0.0,
        c_b: 0.0,
        c_c: 0.0,
        c_s: 0.0,
        c_t: 0.0,
        F_c: 0.0,
        ..p
    }
}

/// A start away from equilibrium: the contact compressed and tilted, everything moving.
fn moving_start(p: &mut DriveParams) {
    let m0 = drive(p.clone());
    let q = m0.derived().q_eq;
    p.start_at_equilibrium = false;
    p.x_start = q[0] + 2e-7;
    p.y_start = q[1] - 1e-7;
    p.z_start = 1e-7;
    p.phi_x_start = q[3] + 2e-6;
    p.phi_y_start = q[4] - 1e-6;
    p.phi_s_start = 0.3;
    p.phi_m_start = 0.3 + 1e-4;
    p.z_t_start = q[7] + m0.derived().p * 0.3 + 5e-7;
    p.v_x_start = 1e-4;
    p.w_s_start = 10.0;
    p.w_m_start = 10.2;
    p.v_t_start = m0.derived().p * 10.0;
}

#[test]
fn energy_is_conserved_without_damping_inputs_and_excitation() {
    let mut p = undamped(DriveParams {
        rel_tol: 1e-13,
        abs_tol: 1e-19,
        max_step: 1e-5,
        ..DriveParams::default()
    });
    moving_start(&mut p);
    let m = drive(p);
    let mut sim = DriveSimulation::new(m.clone(), 0.0);
    let e0 = m.energy(sim.state());
    let y0 = *sim.state();
    let kinetic0 = m.energy(&y0) - {
        let mut rest = y0;
        rest[N_DRIVE_COORDS..].fill(0.0);
        m.energy(&rest)
    };
    let mut worst = 0.0_f64;
    let t_end = 0.05;
    for k in 1..=50 {
        sim.advance(t_end * k as f64 / 50.0).unwrap();
        worst = worst.max((m.energy(sim.state()) - e0).abs());
    }
    // The table travelled: the screw turned about half a revolution.
    assert!(sim.state()[idx::PHI_S] - 0.3 > 0.4, "{:?}", sim.state());
    assert!(
        worst / e0.abs() < 1e-9,
        "relative drift {:e}",
        worst / e0.abs()
    );
    assert!(
        worst / kinetic0 < 1e-8,
        "drift {worst:e} J against kinetic energy {kinetic0:e} J"
    );
}

/// The drive with its energy balance as two more states: input power − dissipation, and the
/// dissipation alone.
struct Balance<'a> {
    model: &'a DriveModel,
    inputs: DriveInputs,
    omega: f64,
}

impl OdeSystem<18> for Balance<'_> {
    fn rhs(&self, t: f64, y: &[f64; 18], dy: &mut [f64; 18]) {
        let mut s = [0.0; N_DRIVE_STATE];
        s.copy_from_slice(&y[..N_DRIVE_STATE]);
        let mut ds = [0.0; N_DRIVE_STATE];
        let phase = self.omega * t;
        self.model.rhs(&s, &self.inputs, phase, &mut ds);
        dy[..N_DRIVE_STATE].copy_from_slice(&ds);
        let dissipation = self.model.dissipation(&s);
        dy[16] = self.model.input_power(&s, &self.inputs, phase) - dissipation;
        dy[17] = dissipation;
    }
}

#[test]
fn the_power_balance_closes_with_damping_friction_inputs_and_excitation() {
    let mut p = DriveParams {
        F_c: 80.0,
        exc_F0: 200.0,
        exc_omega: 3000.0,
        ..DriveParams::default()
    };
    moving_start(&mut p);
    let m = drive(p);
    let inputs = [40.0, -25.0, 120.0, 2.0, -1.5, 0.8, -300.0];
    let sys = Balance {
        model: &m,
        inputs,
        omega: m.params().exc_omega,
    };
    let mut y = [0.0; 18];
    y[..N_DRIVE_STATE].copy_from_slice(&m.initial_state());
    let e0 = m.energy(&m.initial_state());
    let mut abs_tol = [1e-15; 18];
    abs_tol[..N_DRIVE_STATE].copy_from_slice(&drive_absolute_tolerances(&m).map(|a| a * 1e-6));
    let mut dopri = Dopri5::new(Dopri5Options {
        rel_tol: 1e-12,
        abs_tol,
        max_step: 1e-5,
        ..Dopri5Options::default()
    });
    dopri.integrate(&sys, 0.0, 0.04, &mut y).unwrap();
    let mut s = [0.0; N_DRIVE_STATE];
    s.copy_from_slice(&y[..N_DRIVE_STATE]);
    let change = m.energy(&s) - e0;
    let supplied = y[16];
    // The dampers and the friction took a large part: not an undamped check in disguise.
    let dissipated = y[17];
    eprintln!("energy change {change:e} J, dissipated {dissipated:e} J");
    assert!(
        dissipated > 0.1 * change.abs(),
        "{dissipated:e} J dissipated"
    );
    assert!(change.abs() > 1e-3, "energy change {change:e} J");
    assert!(
        (change - supplied).abs() <= 1e-8 * change.abs(),
        "energy change {change:e} J, supplied minus dissipated {supplied:e} J"
    );
}

#[test]
fn in_statics_the_motor_holds_a_table_force_with_minus_p_times_f_t() {
    let f_t = 600.0;
    let m = drive(DriveParams::default());
    let pl = m.derived().p;
    let eq = m.equilibrium_under(f_t, &[0.0; 5]).unwrap();
    let t_m = -pl * f_t;
    let inputs = [0.0, 0.0, 0.0, 0.0, 0.0, t_m, f_t];
    let mut dy = [0.0; N_DRIVE_STATE];
    m.rhs(&eq, &inputs, 0.0, &mut dy);
    // Every acceleration vanishes: the equilibrium with T_m = -p F_t is a static one.
    let scale = [
        m.params().m,
        m.params().m,
        m.params().m,
        m.params().I_x,
        m.params().I_y,
        m.params().J_s,
        m.params().J_m,
        m.params().m_t,
    ];
    for i in 0..N_DRIVE_COORDS {
        let residual = (dy[N_DRIVE_COORDS + i] * scale[i]).abs();
        assert!(
            residual < 1e-9 * f_t,
            "coordinate {i}: residual {residual:e}"
        );
    }
    // The coupling transmits the motor's torque; the opposite sign would accelerate the table.
    assert!(rel(m.loads(&eq).t_c, t_m) < 1e-12, "{}", m.loads(&eq).t_c);
    let mut wrong = inputs;
    wrong[5] = -t_m;
    m.rhs(&eq, &wrong, 0.0, &mut dy);
    assert!(dy[N_DRIVE_COORDS + idx::PHI_M] * m.params().J_m > 1.9 * pl * f_t);
    // A damped run from the unloaded equilibrium under these loads settles on its
    // deformation (the motor is free here, so the whole drive may also drift as a rigid body:
    // compare the contact's u, the bearing's z and the coupling's twist). The guideways'
    // default damping leaves the 243 Hz table mode at a damping ratio of 0.2 %; 40 times more
    // settles it in a few tenths of a second.
    let m = drive(DriveParams {
        c_t: 2e4,
        ..DriveParams::default()
    });
    let mut sim = DriveSimulation::new(m.clone(), 0.0);
    sim.set_input(5, t_m);
    sim.set_input(6, f_t);
    sim.advance(0.3).unwrap();
    let deformation = |y: &DriveState| {
        [
            m.contact_coords(y)[2],
            y[idx::Z],
            y[idx::PHI_S] - y[idx::PHI_M],
        ]
    };
    let (start, end, target) = (
        deformation(&m.initial_state()),
        deformation(sim.state()),
        deformation(&eq),
    );
    for k in 0..3 {
        let change = target[k] - start[k];
        assert!(change.abs() > 1e-9, "{k}: {change:e}");
        assert!(
            (end[k] - target[k]).abs() < 1e-3 * change.abs(),
            "deformation {k}: {:e}, equilibrium {:e}",
            end[k],
            target[k]
        );
    }
}

#[test]
fn stiffening_contact_bearing_and_coupling_approaches_the_ideal_gear() {
    // Under a table force, z_t - p phi_s measures what the ideal gear would not have.
    let f_t = 1000.0;
    let mut last = f64::INFINITY;
    for factor in [1.0, 10.0, 100.0, 1000.0] {
        let p = DriveParams {
            stiffness_factor: factor,
            F_preload: 1690.0 * factor,
            k_b: 5e8 * factor,
            k_c: 1.5e4 * factor,
            ..DriveParams::default()
        };
        let m = drive(p);
        let pl = m.derived().p;
        let (y0, y1) = (
            m.initial_state(),
            m.equilibrium_under(f_t, &[0.0; 5]).unwrap(),
        );
        let slip = (y1[idx::Z_T] - y0[idx::Z_T]) - pl * (y1[idx::PHI_S] - y0[idx::PHI_S]);
        // The slip is the compliance of contact and bearing, and shrinks as they stiffen.
        let compliance = f_t / m.derived().k_contact + f_t / m.params().k_b;
        assert!(
            rel(slip, compliance) < 2e-2,
            "factor {factor}: {slip:e} vs {compliance:e}"
        );
        assert!(
            slip < 0.2 * last,
            "factor {factor}: slip {slip:e}, before {last:e}"
        );
        last = slip;
    }
    assert!(last < 1e-8, "{last:e}");
    // Dynamically: a motor torque from rest accelerates the table as the rigid gear does,
    // a_t = p T_m / (J_m + J_s + m_t p²), the closer the stiffer.
    let mut errors = Vec::new();
    for factor in [1.0, 100.0] {
        let p = DriveParams {
            stiffness_factor: factor,
            F_preload: 1690.0 * factor,
            k_b: 5e8 * factor,
            k_c: 1.5e4 * factor,
            c_t: 0.0,
            c_s: 0.0,
            ..DriveParams::default()
        };
        let m = drive(p);
        let pl = m.derived().p;
        let mp = m.params();
        let t_m = 2.0;
        let a = pl * t_m / (mp.J_m + mp.J_s + mp.m_t * pl * pl);
        let mut sim = DriveSimulation::new(m.clone(), 0.0);
        sim.set_input(5, t_m);
        let t = 0.05;
        sim.advance(t).unwrap();
        let travel = sim.state()[idx::Z_T] - m.initial_state()[idx::Z_T];
        errors.push(rel(travel, 0.5 * a * t * t));
    }
    assert!(errors[0] < 1e-2, "{errors:?}");
    assert!(errors[1] < 0.05 * errors[0], "{errors:?}");
}

#[test]
fn k_axial_is_the_series_of_condensed_contact_bearing_and_coupling() {
    for p in [
        DriveParams::default(),
        DriveParams {
            deflection_angle: 3e-4,
            F_preload: 900.0,
            k_b: 2e8,
            k_c: 4e4,
            ball_layout: ballscrew::model::BallLayout::Helical,
            ..DriveParams::default()
        },
    ] {
        let m = drive(p);
        let d = m.derived();
        let mp = m.params();
        let series = 1.0 / (1.0 / d.k_contact + 1.0 / mp.k_b + d.p * d.p / mp.k_c);
        assert!(
            rel(d.k_axial, series) < 1e-12,
            "{:e} vs {series:e}",
            d.k_axial
        );
        // The plain dF_Nz/du ignores that an axial load also tilts and shifts the shaft (the
        // balls' axial positions a differ around the helix, gravity loads them unevenly):
        // freeing those coordinates makes the contact softer.
        let plain = 1.0 / (1.0 / d.k_contact_plain + 1.0 / mp.k_b + d.p * d.p / mp.k_c);
        assert!(d.k_contact < d.k_contact_plain);
        assert!(rel(plain, d.k_axial) > 1e-5, "{:e}", rel(plain, d.k_axial));
        // And k_axial is what the nonlinear statics give for a small table force.
        let f = 1.0;
        let (y0, y1) = (
            m.initial_state(),
            m.equilibrium_under(f, &[0.0; 5]).unwrap(),
        );
        let secant = f / (y1[idx::Z_T] - y0[idx::Z_T]);
        assert!(
            rel(secant, d.k_axial) < 1e-4,
            "{secant:e} vs {:e}",
            d.k_axial
        );
    }
}

/// The smallest table force (N) at which fewer than `n` balls of the nut carry load, by
/// bisection on the nonlinear statics.
fn unloading_force(m: &DriveModel, n: i32) -> f64 {
    let n_at = |f: f64| {
        m.contact_state(&m.equilibrium_under(f, &[0.0; 5]).unwrap())
            .n_contact
    };
    first_below(n_at, n, 20.0 * m.params().F_preload)
}

/// The smallest s in (0, hi] with n_at(s) < n, by bisection (n_at falls with s).
fn first_below(n_at: impl Fn(f64) -> i32, n: i32, hi: f64) -> f64 {
    let (mut lo, mut hi) = (0.0, hi);
    assert!(n_at(lo) >= n);
    assert!(n_at(hi) < n);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if n_at(mid) < n {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    hi
}

#[test]
fn loss_of_preload_against_the_hertz_prediction_of_two_to_the_one_and_a_half() {
    // Hertz with a fixed contact angle: the sections' axial approaches are δ0 ± Δ, so the
    // unloading one is free at Δ = δ0, where the other carries (2δ0)^1.5/δ0^1.5 = 2^1.5 times
    // the preload.
    let hertz = 2f64.powf(1.5) * 1690.0;
    let weightless = drive(DriveParams {
        g: 0.0,
        ..DriveParams::default()
    });
    // With the exact geometry of a centred, untilted nut, section L is free at u = -z_p and
    // section R then carries more than 2^1.5 F_preload: its contact angle steepens and δ grows
    // faster than linearly with the axial approach (ρ = √(r0² + s²)).
    let d = weightless.screw().derived();
    let p = weightless.params();
    let (r0, s0) = (d.A * p.alpha_0.cos(), d.A * p.alpha_0.sin() + 2.0 * d.z_p);
    let rho = r0.hypot(s0);
    let geometric = p.N_balls as f64 * d.K * (rho - d.A).powf(1.5) * s0 / rho;
    assert!(
        geometric > hertz && rel(geometric, hertz) < 0.03,
        "{geometric}"
    );
    let n = p.N_balls;
    let first = unloading_force(&weightless, 2 * n);
    let tilt = |m: &DriveModel, f: f64| {
        let y = m.equilibrium_under(f, &[0.0; 5]).unwrap();
        y[idx::PHI_X].hypot(y[idx::PHI_Y])
    };
    let (tilt0, tilt1) = (tilt(&weightless, 0.0), tilt(&weightless, first));
    eprintln!(
        "loss of preload: Hertz 2^1.5 F_p = {hertz:.1} N, exact geometry {geometric:.1} N; \
         without gravity the first ball unloads at {first:.1} N ({:.3} of Hertz), the shaft's \
         tilt growing from {tilt0:.3e} to {tilt1:.3e} rad",
        first / hertz
    );
    // Measured: the first ball goes at 0.79 of the Hertz value. The balls of a section sit at
    // different axial positions a along the helix (a = (N_c − θ/2π)·lead), so an axial load
    // also tilts the shaft; the tilt adds to the unloading section's axial relief on one side
    // and the first ball there loses contact well before the section as a whole would.
    assert!(first > 0.7 * hertz && first < 0.9 * hertz, "{first}");
    assert!(tilt1 > 1.5 * tilt0, "{tilt0:e} -> {tilt1:e}");
    // Past it the section unloads ball by ball; the tilt keeps some of its balls loaded.
    let far = weightless
        .equilibrium_under(4.0 * hertz, &[0.0; 5])
        .unwrap();
    let n_far = weightless.contact_state(&far).n_contact;
    assert!(n_far > n && n_far < 2 * n - 5, "{n_far}");
    // Gravity (57 N on the shaft, against thousands axially) hardly moves it.
    let heavy = drive(DriveParams::default());
    let first_heavy = unloading_force(&heavy, 2 * n);
    eprintln!("with gravity the first ball unloads at {first_heavy:.1} N");
    assert!(rel(first_heavy, first) < 0.02, "{first_heavy} vs {first}");
}

/// The contact's axial force |F_Nz| (N) at which the first of the nut's balls leaves contact
/// when the table is pushed along the helix with the shaft's tilt (phi_x, phi_y) held, and
/// (`pin_xy`) its radial position (x, y) too; else x, y follow the radial balance F_Nx = F_Ny
/// = 0 (no gravity). Held at the preloaded rest's values, or (`untilted`) at zero. Also the
/// balls in contact just past that force.
fn unloading_with_the_tilt_held(m: &DriveModel, pin_xy: bool, untilted: bool) -> (f64, i32) {
    let screw = m.screw();
    let mut q0 = m.contact_coords(&m.initial_state());
    if untilted {
        q0 = [0.0, 0.0, q0[2], 0.0, 0.0];
    }
    let n = 2 * m.params().N_balls;
    // The direction a positive table force moves u in (the free statics).
    let y1 = m.equilibrium_under(100.0, &[0.0; 5]).unwrap();
    let dir = (m.contact_coords(&y1)[2] - q0[2]).signum();
    let coords = |s: f64| {
        let mut q = q0;
        q[2] = q0[2] + dir * s;
        if !pin_xy {
            // Newton on (x, y) for F_Nx = F_Ny = 0, derivatives by central differences.
            for _ in 0..50 {
                let r = screw.contact_state(&q).load;
                if r[0].hypot(r[1]) < 1e-9 * m.params().F_preload {
                    break;
                }
                let mut j = [[0.0; 2]; 2];
                for col in [0usize, 1] {
                    let e = 1e-10;
                    let (mut a, mut b) = (q, q);
                    a[col] += e;
                    b[col] -= e;
                    let (la, lb) = (screw.contact_state(&a).load, screw.contact_state(&b).load);
                    j[0][col] = (la[0] - lb[0]) / (2.0 * e);
                    j[1][col] = (la[1] - lb[1]) / (2.0 * e);
                }
                let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
                q[0] -= (j[1][1] * r[0] - j[0][1] * r[1]) / det;
                q[1] -= (-j[1][0] * r[0] + j[0][0] * r[1]) / det;
            }
        }
        q
    };
    let n_at = |s: f64| screw.contact_state(&coords(s)).n_contact;
    assert_eq!(n_at(0.0), n);
    let hi = first_below(n_at, n, 1e-4);
    let force = screw.contact_state(&coords(hi)).load[2].abs();
    (force, n_at(hi * (1.0 + 1e-6)))
}

#[test]
fn loss_of_preload_comes_early_because_of_the_shafts_tilt() {
    // The test above finds the first ball unloading at 0.79 of Hertz's 2^1.5 F_preload and puts
    // it down to the shaft's tilt. Holding the tilt tests that, in steps: shaft free; tilt held
    // at the preloaded rest's, x and y free; tilt, x and y held at the rest's; all four held
    // at zero. Only the last has every ball of a section equally loaded; it must give the
    // untilted geometry's force, the whole section unloading at once.
    let weightless = drive(DriveParams {
        g: 0.0,
        ..DriveParams::default()
    });
    let d = weightless.screw().derived();
    let p = weightless.params();
    let n = p.N_balls;
    let (r0, s0) = (d.A * p.alpha_0.cos(), d.A * p.alpha_0.sin() + 2.0 * d.z_p);
    let rho = r0.hypot(s0);
    let geometric = p.N_balls as f64 * d.K * (rho - d.A).powf(1.5) * s0 / rho;
    let rest = weightless.contact_coords(&weightless.initial_state());
    let free = unloading_force(&weightless, 2 * n);
    let (xy_free, n_xy_free) = unloading_with_the_tilt_held(&weightless, false, false);
    let (at_rest, n_at_rest) = unloading_with_the_tilt_held(&weightless, true, false);
    let (untilted, n_untilted) = unloading_with_the_tilt_held(&weightless, true, true);
    eprintln!(
        "first ball unloads at: shaft free {free:.1} N; tilt held at the rest's \
         ({:.3e}, {:.3e}) rad, x and y free {xy_free:.1} N; tilt, x and y held there \
         {at_rest:.1} N; all held at zero {untilted:.1} N ({n_untilted} balls just past it); \
         untilted geometry {geometric:.1} N, Hertz {:.1} N",
        rest[3],
        rest[4],
        2f64.powf(1.5) * p.F_preload
    );
    // Measured: 3764.4, 4232.3, 4455.0 and 4850.8 N (geometry 4850.8 N). The preload alone
    // already tilts the shaft by 1.8e-5 rad about x: each section's balls span one turn of
    // the helix at different axial positions, so their preload moments do not cancel, and the
    // balls are unequally loaded before any table force. Held at zero, the model is the
    // untilted geometry exactly and a section unloads all at once.
    assert!(rest[3].hypot(rest[4]) > 1e-5, "{rest:?}");
    assert!(rel(untilted, geometric) < 1e-9, "{untilted} vs {geometric}");
    assert_eq!(n_untilted, n, "the section unloads all at once");
    // Each freedom given back lowers the force at which the first ball goes, one ball first.
    assert!(free < xy_free && xy_free < at_rest && at_rest < 0.95 * untilted);
    assert!(
        free < 0.8 * untilted && at_rest > 0.9 * untilted,
        "{free} {at_rest}"
    );
    assert_eq!((n_xy_free, n_at_rest), (2 * n - 1, 2 * n - 1));
}

#[test]
fn the_analytic_jacobian_equals_central_differences() {
    let mut p = DriveParams {
        F_c: 50.0,
        exc_F0: 100.0,
        ..DriveParams::default()
    };
    moving_start(&mut p);
    let m = drive(p);
    let y = m.initial_state();
    let inputs = [1.0, 2.0, 3.0, 0.1, 0.2, 0.3, 40.0];
    let phase = 0.7;
    let (a, b, g) = m.jacobian(&y, phase);
    let f = |y: &DriveState, u: &DriveInputs, phase: f64| {
        let mut dy = [0.0; N_DRIVE_STATE];
        m.rhs(y, u, phase, &mut dy);
        dy
    };
    let scale = drive_absolute_tolerances(&m).map(|t| t * 1e3);
    for j in 0..N_DRIVE_STATE {
        let h = scale[j].max(1e-9 * y[j].abs());
        let (mut yp, mut ym) = (y, y);
        yp[j] += h;
        ym[j] -= h;
        let (fp, fm) = (f(&yp, &inputs, phase), f(&ym, &inputs, phase));
        for i in 0..N_DRIVE_STATE {
            let fd = (fp[i] - fm[i]) / (2.0 * h);
            let col_scale =
                (0..N_DRIVE_STATE).fold(0.0_f64, |s, k| s.max(a[(i, k)].abs() * scale[k]));
            assert!(
                (fd - a[(i, j)]).abs() * scale[j] <= 1e-5 * col_scale.max(1e-300),
                "d{i}/d{j}: analytic {:e}, differences {fd:e}",
                a[(i, j)]
            );
        }
    }
    for j in 0..7 {
        let (mut up, mut um) = (inputs, inputs);
        up[j] += 1.0;
        um[j] -= 1.0;
        let (fp, fm) = (f(&y, &up, phase), f(&y, &um, phase));
        for i in 0..N_DRIVE_STATE {
            let fd = (fp[i] - fm[i]) / 2.0;
            assert!(
                (fd - b[(i, j)]).abs() <= 1e-9 * b[(i, j)].abs().max(1e-6),
                "d{i}/du{j}"
            );
        }
    }
    let (fp, fm) = (f(&y, &inputs, phase + 1e-6), f(&y, &inputs, phase - 1e-6));
    for i in 0..N_DRIVE_STATE {
        let fd = (fp[i] - fm[i]) / 2e-6;
        assert!(
            (fd - g[i]).abs() <= 1e-6 * g[i].abs().max(1e-3),
            "d{i}/dphase"
        );
    }
}

#[test]
fn modes_hold_the_motor_and_the_table_mode_is_the_axial_one() {
    let m = drive(DriveParams::default());
    let d = m.derived();
    assert!(d.f_nat.windows(2).all(|w| w[0] <= w[1]), "{:?}", d.f_nat);
    // The mode whose kinetic energy is mostly the table's: near sqrt(k_axial / m_t) / 2π
    // (the shaft and screw inertias are small against m_t = 100 kg).
    let mass = [5.84, 5.84, 5.84, 0.296, 0.296, 8.87e-4, 100.0];
    let table = (0..7)
        .find(|&k| {
            let s = &d.mode_shapes[k];
            mass[6] * s[6] * s[6] > 0.9
        })
        .expect("a table mode");
    let estimate = (d.k_axial / m.params().m_t).sqrt() / std::f64::consts::TAU;
    assert!(
        rel(d.f_nat[table], estimate) < 0.02,
        "{} vs {estimate}",
        d.f_nat[table]
    );
    // The modes are mass-normalised: φᵀ M φ = 1.
    for s in &d.mode_shapes {
        let norm: f64 = (0..7).map(|k| mass[k] * s[k] * s[k]).sum();
        assert!((norm - 1.0).abs() < 1e-9, "{norm}");
    }
    // Without a bearing shaft and table float together: one zero frequency, k_axial = 0.
    let floating = drive(DriveParams {
        k_b: 0.0,
        ..DriveParams::default()
    });
    assert_eq!(floating.derived().f_nat[0], 0.0);
    assert_eq!(floating.derived().k_axial, 0.0);
    assert!(floating.derived().f_nat[1] > 100.0);
}

#[test]
fn the_error_norm_scales_the_screw_and_motor_rotations_by_p() {
    let m = drive(DriveParams::default());
    let tol = drive_absolute_tolerances(&m);
    let p = m.params();
    let pl = m.derived().p;
    for i in [idx::PHI_S, idx::PHI_M] {
        assert_eq!(tol[i], p.abs_tol / pl);
        assert_eq!(tol[i + N_DRIVE_COORDS], p.abs_tol / pl);
    }
    assert_eq!(tol[idx::PHI_X], p.abs_tol / (0.5 * p.d_m));
    assert_eq!(tol[idx::Z_T], p.abs_tol);
}

#[test]
fn invalid_drive_parameters_are_refused_with_their_name() {
    for (name, value) in [
        ("m_t", 0.0),
        ("J_s", -1.0),
        ("J_m", 0.0),
        ("v_c", 0.0),
        ("k_c", -1.0),
        ("c_t", f64::NAN),
    ] {
        let mut p = DriveParams::default();
        let err = p.set(name, value).unwrap_err();
        assert!(err.to_string().contains(name), "{err}");
    }
    // A start that pushes the nut further than A into the groove.
    let p = DriveParams {
        start_at_equilibrium: false,
        z_t_start: 1e-3,
        ..DriveParams::default()
    };
    let err = DriveModel::new(p).unwrap_err().to_string();
    assert!(err.contains("z_t_start"), "{err}");
}
