//! Analyses of the feed drive (`BallScrewDrive`) for a drive engineer: the modes with the motor
//! held, the table's compliance FRF z_t/F_t (motor held, and in closed loop by simulation), the
//! transfer from motor torque to table position, and the static stiffness against a table
//! force up to and past the loss of preload. Pure: no I/O.

use crate::companions::axis::{AxisParams, Feedback};
use crate::companions::feed_axis::{FeedAxis, FeedAxisError, FeedAxisOptions};
use crate::companions::servo_motor::ServoMotorParams;
use crate::model::drive::{idx, DriveModel, DriveParams, HELD_COORDS, N_DRIVE_COORDS, N_HELD};
use crate::model::ModelError;
use nalgebra::{Complex, DMatrix, DVector};
use std::f64::consts::TAU;

/// The diagonal of the drive's mass matrix over its eight coordinates.
pub fn mass_diagonal(d: &DriveModel) -> [f64; N_DRIVE_COORDS] {
    let p = d.params();
    [p.m, p.m, p.m, p.I_x, p.I_y, p.J_s, p.J_m, p.m_t]
}

/// The mode whose kinetic energy lies most in the table (z_t), with phi_m held: its index in
/// `f_nat`, its frequency (Hz) and the share of its kinetic energy in z_t (0 … 1).
pub fn table_mode(d: &DriveModel) -> (usize, f64, f64) {
    let der = d.derived();
    let m_t = d.params().m_t;
    let zt = HELD_COORDS.iter().position(|&c| c == idx::Z_T).unwrap();
    let (mut best, mut share) = (0, -1.0);
    for (i, shape) in der.mode_shapes.iter().enumerate() {
        // Mass-normalised: Σ m_j φ_j² = 1, so m_t φ_zt² is the table's share.
        let s = m_t * shape[zt] * shape[zt];
        if s > share {
            best = i;
            share = s;
        }
    }
    (best, der.f_nat[best], share)
}

/// Receptance of the drive linearised at its held equilibrium between the generalised force
/// on coordinate `input` and coordinate `output`, at frequency `f` (Hz): (K − ω²M + iωC)⁻¹,
/// over the coordinates `coords` (the others held at their equilibrium).
fn receptance(
    d: &DriveModel,
    coords: &[usize],
    input: usize,
    output: usize,
    f: &[f64],
) -> Vec<Complex<f64>> {
    let q_c = d.contact_coords(&d.derived().q_eq);
    let k = d.stiffness(&q_c);
    let c = d.damping(0.0);
    let m = mass_diagonal(d);
    let n = coords.len();
    let i_in = coords
        .iter()
        .position(|&x| x == input)
        .expect("input coordinate");
    let i_out = coords
        .iter()
        .position(|&x| x == output)
        .expect("output coordinate");
    f.iter()
        .map(|&fr| {
            let w = TAU * fr;
            let a = DMatrix::from_fn(n, n, |i, j| {
                let (ci, cj) = (coords[i], coords[j]);
                let mass = if i == j { m[ci] } else { 0.0 };
                Complex::new(k[(ci, cj)] - w * w * mass, w * c[(ci, cj)])
            });
            let mut e = DVector::from_element(n, Complex::new(0.0, 0.0));
            e[i_in] = Complex::new(1.0, 0.0);
            a.lu()
                .solve(&e)
                .map(|x| x[i_out])
                .unwrap_or(Complex::new(f64::NAN, f64::NAN))
        })
        .collect()
}

/// The table's compliance z_t/F_t (m/N) with phi_m held, at each frequency (Hz).
pub fn held_compliance(d: &DriveModel, f: &[f64]) -> Vec<Complex<f64>> {
    receptance(d, &HELD_COORDS, idx::Z_T, idx::Z_T, f)
}

/// The table's compliance z_t/F_t (m/N) with the motor free (no control: what the drive
/// train alone gives once the controller no longer acts), at each frequency (Hz).
pub fn free_compliance(d: &DriveModel, f: &[f64]) -> Vec<Complex<f64>> {
    let all: Vec<usize> = (0..N_DRIVE_COORDS).collect();
    receptance(d, &all, idx::Z_T, idx::Z_T, f)
}

/// The transfer from motor torque to table position z_t/T_m (m/(N·m)) with the motor free (no
/// control), at each frequency (Hz).
pub fn torque_to_table(d: &DriveModel, f: &[f64]) -> Vec<Complex<f64>> {
    let all: Vec<usize> = (0..N_DRIVE_COORDS).collect();
    receptance(d, &all, idx::PHI_M, idx::Z_T, f)
}

/// The frequency (Hz) of the largest |H| of `h` over `f(lo … hi)`, refined by a parabola
/// through the three points around the grid maximum of |H|.
pub fn peak(f: &[f64], h: &[Complex<f64>]) -> (f64, f64) {
    let mag: Vec<f64> = h.iter().map(|c| c.norm()).collect();
    let (i, _) = mag.iter().enumerate().fold(
        (0, f64::MIN),
        |(bi, bv), (i, &v)| if v > bv { (i, v) } else { (bi, bv) },
    );
    if i == 0 || i + 1 == f.len() {
        return (f[i], mag[i]);
    }
    let (y0, y1, y2) = (mag[i - 1], mag[i], mag[i + 1]);
    let den = y0 - 2.0 * y1 + y2;
    let shift = if den != 0.0 {
        0.5 * (y0 - y2) / den
    } else {
        0.0
    };
    let df = 0.5 * (f[i + 1] - f[i - 1]);
    (f[i] + shift * df, y1)
}

/// One point of the static stiffness curve.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StiffnessPoint {
    /// Table force F_t (N).
    pub f_t: f64,
    /// Table displacement from the unloaded equilibrium, phi_m held (m).
    pub deflection: f64,
    /// Tangent axial stiffness 1/(∂z_t/∂F_t) there (N/m).
    pub k_tangent: f64,
    /// Balls in contact.
    pub n_contact: i32,
    /// Largest ball load (N).
    pub q_max: f64,
}

/// The static stiffness of the table against the frame with phi_m held, at each table force.
pub fn stiffness_curve(d: &DriveModel, forces: &[f64]) -> Result<Vec<StiffnessPoint>, ModelError> {
    let z0 = d.derived().q_eq[idx::Z_T];
    forces
        .iter()
        .map(|&f_t| {
            let y = d.equilibrium_under(f_t, &[0.0; 5])?;
            let q_c = d.contact_coords(&y);
            let contact = d.contact_state(&y);
            Ok(StiffnessPoint {
                f_t,
                deflection: y[idx::Z_T] - z0,
                k_tangent: d.axial_stiffness_at(&q_c),
                n_contact: contact.n_contact,
                q_max: contact.q_max,
            })
        })
        .collect()
}

/// The table's compliance in closed loop at one frequency (Hz), by simulation: a table force
/// F0·sin(2π f t) on the loop at rest on its target, the amplitude of z_t (m/N) over whole
/// periods after `settle` seconds, by a least-squares sine fit (offset removed).
pub fn closed_loop_compliance(
    drive: &DriveParams,
    motor: &ServoMotorParams,
    feedback: Feedback,
    f: f64,
    f0: f64,
    settle: f64,
    periods: u32,
) -> Result<f64, FeedAxisError> {
    let axis = AxisParams {
        feedback,
        distance: 0.0,
        ..AxisParams::default()
    };
    let mut a = FeedAxis::new(
        drive.clone(),
        motor.clone(),
        axis,
        FeedAxisOptions::default(),
    )?;
    let h = FeedAxisOptions::default().h;
    let t_end = settle + periods as f64 / f;
    let steps = (t_end / h).ceil() as u64;
    let (mut ss, mut sc, mut s1, mut cc, mut c1, mut n) = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
    let (mut ys, mut yc, mut y1) = (0.0, 0.0, 0.0);
    let t_fit = t_end - periods as f64 / f;
    for _ in 0..steps {
        let t = a.time();
        a.set_table_force(f0 * (TAU * f * t).sin());
        a.step()?;
        let t = a.time();
        if t > t_fit {
            let (s, c) = (TAU * f * t).sin_cos();
            let y = a.state()[idx::Z_T];
            ss += s * s;
            sc += s * c;
            s1 += s;
            cc += c * c;
            c1 += c;
            n += 1.0;
            ys += y * s;
            yc += y * c;
            y1 += y;
        }
    }
    let m = nalgebra::Matrix3::new(ss, sc, s1, sc, cc, c1, s1, c1, n);
    let rhs = nalgebra::Vector3::new(ys, yc, y1);
    let x = m.lu().solve(&rhs).unwrap_or_default();
    Ok(x[0].hypot(x[1]) / f0)
}

/// Index of the held coordinate z_t among [`HELD_COORDS`] (the mode shapes' order).
pub const Z_T_IN_HELD: usize = N_HELD - 1;
