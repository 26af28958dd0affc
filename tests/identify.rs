//! Identification and calibration: synthetic FRFs with known modal parameters, the paper's
//! half-power numbers, the impact-test loop on the model, calibration, and the CLI's error paths.
//! The impact tests simulate ~20 s of model time in total: run with `--release`.

use ballscrew::identify::calibrate::{calibrate, CalibrationError, Limits, TargetMode};
use ballscrew::identify::compare::{linear_frf, Quantity};
use ballscrew::identify::impact::{simulate, window_correction, Axis, ImpactConfig, SplitMix64};
use ballscrew::identify::{
    frf_csv, halfpower, identify, Frf, FrfValues, IdentifyOptions, ModeEstimate,
};
use ballscrew::model::{Model, Params};
use nalgebra::Complex;
use std::f64::consts::PI;
use std::process::Command;

/// A modal FRF: Σ r_j·s(ω)/(ω_j² − ω² + 2iζ_j ω_j ω), with s = 1 (receptance) or −ω² (accelerance).
fn modal_frf(freq: &[f64], modes: &[(f64, f64, f64)], accelerance: bool) -> Vec<Complex<f64>> {
    freq.iter()
        .map(|&f| {
            let w = 2.0 * PI * f;
            let h: Complex<f64> = modes
                .iter()
                .map(|&(fj, zj, rj)| {
                    let wj = 2.0 * PI * fj;
                    Complex::new(rj, 0.0) / Complex::new(wj * wj - w * w, 2.0 * zj * wj * w)
                })
                .sum();
            if accelerance {
                h * (-w * w)
            } else {
                h
            }
        })
        .collect()
}

fn grid(f0: f64, f1: f64, df: f64) -> Vec<f64> {
    // An offset so that no sample sits exactly on a resonance.
    (0..)
        .map(|i| f0 + 0.137 * df + i as f64 * df)
        .take_while(|&f| f <= f1)
        .collect()
}

fn with_noise(h: &[Complex<f64>], level: f64, seed: u64) -> Vec<Complex<f64>> {
    let peak = h.iter().map(|c| c.norm()).fold(0.0, f64::max);
    let mut rng = SplitMix64(seed);
    h.iter()
        .map(|&c| c + Complex::new(rng.normal(), rng.normal()) * (level * peak / 2f64.sqrt()))
        .collect()
}

fn nearest(modes: &[ModeEstimate], f: f64) -> &ModeEstimate {
    modes
        .iter()
        .min_by(|a, b| {
            (a.natural_frequency_hz - f)
                .abs()
                .total_cmp(&(b.natural_frequency_hz - f).abs())
        })
        .expect("no mode identified")
}

fn rel(a: f64, b: f64) -> f64 {
    (a / b - 1.0).abs()
}

/// Checks each identified mode against (f_n, ζ): half-power within (tol_f + 1.5ζ², tol_z_hp), fit
/// within (tol_f, tol_z_fit). The half-power f_n is the peak frequency, which differs from f_n by
/// ~ζ² (receptance peaks at f_n√(1 − 2ζ²), accelerance at f_n/√(1 − 2ζ²)).
fn check(
    frf: &Frf,
    truth: &[(f64, f64, f64)],
    tol_f: f64,
    tol_z_hp: f64,
    tol_z_fit: f64,
) -> Vec<ModeEstimate> {
    let modes = identify(frf, &IdentifyOptions::default()).modes;
    assert_eq!(modes.len(), truth.len(), "{modes:#?}");
    for (m, &(f, z, _)) in modes.iter().zip(truth) {
        let fit = m.fit.expect("fit");
        eprintln!(
            "truth {f} Hz ζ {z}: half-power err f {:.2e} ζ {:.2e}; fit err f {:.2e} ζ {:.2e}",
            rel(m.natural_frequency_hz, f),
            rel(m.damping_ratio.unwrap(), z),
            rel(fit.natural_frequency_hz, f),
            rel(fit.damping_ratio, z)
        );
        assert!(
            rel(m.natural_frequency_hz, f) < tol_f + 1.5 * z * z,
            "f_n {} vs {f}",
            m.natural_frequency_hz
        );
        assert!(
            rel(m.damping_ratio.unwrap(), z) < tol_z_hp,
            "half-power ζ {:?} vs {z}",
            m.damping_ratio
        );
        assert!(
            rel(fit.natural_frequency_hz, f) < tol_f,
            "fit f_n {} vs {f}",
            fit.natural_frequency_hz
        );
        assert!(
            rel(fit.damping_ratio, z) < tol_z_fit,
            "fit ζ {} vs {z}",
            fit.damping_ratio
        );
    }
    modes
}

fn complex(freq: Vec<f64>, h: Vec<Complex<f64>>) -> Frf {
    Frf {
        frequency_hz: freq,
        values: FrfValues::Complex(h),
    }
}

fn magnitude(freq: Vec<f64>, h: &[Complex<f64>]) -> Frf {
    Frf {
        frequency_hz: freq,
        values: FrfValues::Magnitude(h.iter().map(|c| c.norm()).collect()),
    }
}

#[test]
fn sdof_fine_resolution_noise_free() {
    // ζ = 0.01 at 100 Hz: bandwidth 2 Hz, 40 samples across it.
    let truth = [(100.0, 0.01, 1.0)];
    let f = grid(50.0, 150.0, 0.05);
    let acc = modal_frf(&f, &truth, true);
    // Accelerance: half-power biased by ~ζ² in f_n and ~ζ in ζ; the fit is not.
    let m = check(&complex(f.clone(), acc.clone()), &truth, 1e-4, 0.02, 1e-4);
    assert!(m[0].warnings.is_empty(), "{:?}", m[0].warnings);
    let rec = modal_frf(&f, &truth, false);
    check(&complex(f.clone(), rec.clone()), &truth, 1e-4, 1e-3, 1e-4);
    check(&magnitude(f, &rec), &truth, 1e-4, 1e-3, 1e-4);
}

#[test]
fn sdof_coarse_resolution_warns_and_still_recovers() {
    // df = 0.8 Hz: two samples inside the 2 Hz half-power band.
    let truth = [(100.0, 0.01, 1.0)];
    let f = grid(50.0, 150.0, 0.8);
    let acc = modal_frf(&f, &truth, true);
    let m = check(&complex(f.clone(), acc), &truth, 1e-3, 0.05, 1e-3);
    assert!(
        m[0].warnings.iter().any(|w| w.contains("under-resolved")),
        "{:?}",
        m[0].warnings
    );
    // Receptance magnitude: the interpolation is exact for an SDOF receptance.
    let rec = modal_frf(&f, &truth, false);
    check(&magnitude(f, &rec), &truth, 1e-6, 1e-3, 1e-3);
}

#[test]
fn sdof_with_noise() {
    let truth = [(100.0, 0.01, 1.0)];
    for (df, seed) in [(0.05, 7), (0.25, 11)] {
        let f = grid(50.0, 150.0, df);
        let noisy = with_noise(&modal_frf(&f, &truth, true), 0.01, seed);
        check(&complex(f.clone(), noisy.clone()), &truth, 1e-3, 0.1, 0.03);
        check(&magnitude(f, &noisy), &truth, 1e-3, 0.1, 0.05);
    }
}

#[test]
fn two_dof_modes_are_both_recovered() {
    // A cross-point FRF of two well-separated modes with residues of opposite sign.
    let truth = [(80.0, 0.02, 1.0), (130.0, 0.01, -0.6)];
    for df in [0.05, 0.4] {
        let f = grid(20.0, 250.0, df);
        let rec = modal_frf(&f, &truth, false);
        let tol_z = if df > 0.1 { 0.05 } else { 0.02 };
        check(&complex(f.clone(), rec.clone()), &truth, 2e-3, tol_z, 0.01);
        let noisy = with_noise(&modal_frf(&f, &truth, true), 0.005, 3);
        check(&complex(f, noisy), &truth, 2e-3, 0.1, 0.05);
    }
}

#[test]
fn overlapping_modes_are_flagged() {
    // 4 Hz apart with 2 Hz bandwidths: two peaks, each within three bandwidths of the other.
    let truth = [(100.0, 0.01, 1.0), (104.0, 0.01, 0.5)];
    let f = grid(50.0, 150.0, 0.05);
    let modes = identify(
        &complex(f.clone(), modal_frf(&f, &truth, false)),
        &IdentifyOptions::default(),
    )
    .modes;
    assert_eq!(modes.len(), 2);
    assert!(
        modes
            .iter()
            .all(|m| m.warnings.iter().any(|w| w.contains("overlap"))),
        "{modes:#?}"
    );
}

#[test]
fn paper_axial_numbers_fire_the_bracket_warning() {
    let (zeta, w) = halfpower::from_points(96.85, 102.0, 101.2);
    assert!((zeta - 0.0213).abs() < 5e-5, "{zeta}");
    assert!(w.unwrap().contains("do not bracket"));
    assert!(halfpower::from_points(65.3, 65.9, 66.935).1.is_none());
}

fn default_params() -> Params {
    Params::default()
}

/// The impact loop: simulate, identify, compare the mode that dominates the axis with the model.
fn impact_loop(
    axis: Axis,
    cfg: ImpactConfig,
    tol_f: f64,
    tol_z: f64,
) -> (ballscrew::identify::impact::ImpactRecord, Vec<ModeEstimate>) {
    let rec = simulate(&default_params(), &ImpactConfig { axis, ..cfg }).unwrap();
    let ident = identify(&rec.frf, &IdentifyOptions::default()).modes;
    let dominant = rec.expected.iter().find(|m| m.visibility == 1.0).unwrap();
    let m = nearest(&ident, dominant.natural_frequency_hz);
    let (f, z) = match cfg.exp_window_tau {
        Some(tau) => window_correction(m.natural_frequency_hz, m.damping_ratio.unwrap(), tau),
        None => (m.natural_frequency_hz, m.damping_ratio.unwrap()),
    };
    eprintln!(
        "{axis:?}: model {:.5} Hz ζ {:.5e}; identified {f:.5} Hz ζ {z:.5e}; fit {:?}",
        dominant.natural_frequency_hz, dominant.damping_ratio, m.fit
    );
    assert!(
        rel(f, dominant.natural_frequency_hz) < tol_f,
        "{axis:?} f_n {f} vs {}",
        dominant.natural_frequency_hz
    );
    assert!(
        rel(z, dominant.damping_ratio) < tol_z,
        "{axis:?} ζ {z} vs {}",
        dominant.damping_ratio
    );
    let fit = m.fit.unwrap();
    if cfg.exp_window_tau.is_none() {
        assert!(rel(fit.natural_frequency_hz, dominant.natural_frequency_hz) < tol_f);
        assert!(rel(fit.damping_ratio, dominant.damping_ratio) < tol_z);
    }
    (rec, ident)
}

#[test]
fn impact_recovers_axial_mode_and_matches_the_linear_frf() {
    let (rec, _) = impact_loop(Axis::Z, ImpactConfig::default(), 5e-4, 0.02);
    let d = Model::new(default_params()).unwrap();
    // The axial ζ is c_a/(2 m ω_a), far below the paper's 2.13 %.
    let expected = d.derived().c_a / (2.0 * d.params().m * 2.0 * PI * d.derived().f_nat[4]);
    let e = rec.expected.iter().find(|m| m.visibility == 1.0).unwrap();
    assert!(
        rel(e.damping_ratio, expected) < 1e-3,
        "{} vs {expected}",
        e.damping_ratio
    );
    assert!(expected < 2e-3);
    // At the peak bin the simulated FRF is the linear one (small impact, aliasing smooth).
    let mag = rec.frf.magnitude();
    let k = (0..mag.len())
        .max_by(|&a, &b| mag[a].total_cmp(&mag[b]))
        .unwrap();
    let lin = linear_frf(
        &d,
        Axis::Z,
        Axis::Z,
        Quantity::Accelerance,
        &rec.frf.frequency_hz[k - 3..=k + 3],
    );
    let sim = rec.frf.complex().unwrap();
    for (i, h) in lin.iter().enumerate() {
        assert!(
            (sim[k - 3 + i] - h).norm() / h.norm() < 0.02,
            "bin {}: {} vs {}",
            k - 3 + i,
            sim[k - 3 + i],
            h
        );
    }
}

#[test]
fn impact_recovers_both_radial_modes_on_x_and_y() {
    // The radial pair (2.1 Hz apart, 1.6 Hz bandwidth) separates by direction: x shows the
    // 1100.5 Hz mode, y the 1098.4 Hz one, each with the other below 0.3 %.
    let (rx, _) = impact_loop(Axis::X, ImpactConfig::default(), 5e-4, 0.02);
    let (ry, _) = impact_loop(Axis::Y, ImpactConfig::default(), 5e-4, 0.02);
    let fx = rx
        .expected
        .iter()
        .find(|m| m.visibility == 1.0)
        .unwrap()
        .natural_frequency_hz;
    let fy = ry
        .expected
        .iter()
        .find(|m| m.visibility == 1.0)
        .unwrap()
        .natural_frequency_hz;
    assert!(fx > 1100.0 && fy < 1099.0, "{fx} {fy}");
    // Their ζ is c_r/(2 m ω): 7.4e-4 with the paper's c and our stiffness.
    let z = rx
        .expected
        .iter()
        .find(|m| m.visibility == 1.0)
        .unwrap()
        .damping_ratio;
    assert!((z - 7.43e-4).abs() < 5e-6, "{z}");
}

#[test]
fn impact_with_exponential_window_is_corrected() {
    // A record of 1.6 s (8 radial decay times) with τ = 0.4 s: the window adds 1/(ωτ) ≈ 3.6e-4 to ζ.
    let cfg = ImpactConfig {
        samples: Some(1 << 14),
        exp_window_tau: Some(0.4),
        ..ImpactConfig::default()
    };
    impact_loop(Axis::X, cfg, 5e-4, 0.05);
}

#[test]
fn impact_with_noise_and_averages() {
    let cfg = ImpactConfig {
        noise: 0.01,
        averages: 8,
        seed: 5,
        ..ImpactConfig::default()
    };
    impact_loop(Axis::Z, cfg, 5e-4, 0.1);
}

#[test]
fn impact_on_rocking_warns_about_the_merged_pair() {
    let cfg = ImpactConfig {
        axis: Axis::PhiX,
        ..ImpactConfig::default()
    };
    let rec = simulate(&default_params(), &cfg).unwrap();
    assert!(
        rec.warnings
            .iter()
            .any(|w| w.contains("merge into one peak")),
        "{:?}",
        rec.warnings
    );
    let modes = identify(&rec.frf, &IdentifyOptions::default()).modes;
    let m = nearest(&modes, 201.04);
    // The dominant rocking mode still comes out within 0.1 % and 10 %, but the tool said why not better.
    assert!(rel(m.natural_frequency_hz, rec.expected[0].natural_frequency_hz) < 1e-3);
    assert!(rel(m.damping_ratio.unwrap(), rec.expected[0].damping_ratio) < 0.1);
}

#[test]
fn calibration_lands_on_attainable_targets() {
    let p = Params::default();
    for (mode, target) in [
        (TargetMode::Axial, 1400.0),
        (TargetMode::Axial, 2500.0),
        (TargetMode::RadialX, 900.0),
        (TargetMode::RadialY, 1200.0),
    ] {
        let cal = calibrate(&p, mode, target, &Limits::default()).unwrap();
        assert!(
            cal.relative_error.abs() < 1e-12,
            "{mode:?} {target}: {}",
            cal.relative_error
        );
        // Rebuild independently and check the frequency.
        let mut q = p.clone();
        q.stiffness_factor = cal.stiffness_factor;
        let m = Model::new(q).unwrap();
        let f = m.derived().f_nat[ballscrew::identify::calibrate::mode_index(&m, mode)];
        assert!(rel(f, target) < 1e-12, "{f} vs {target}");
        assert!(
            cal.deflection_ratio < 0.1
                && cal.contact_angle_deg > 30.0
                && cal.contact_angle_deg < 60.0
        );
    }
    // The K^(1/3) rule is close but not exact: the exact factor differs from (1400/f0)³.
    let f0 = Model::new(p.clone()).unwrap().derived().f_nat[4];
    let s = calibrate(&p, TargetMode::Axial, 1400.0, &Limits::default())
        .unwrap()
        .stiffness_factor;
    assert!(rel(s, (1400.0 / f0).powi(3)) > 1e-4);
}

#[test]
fn calibration_refuses_the_papers_102_hz_with_the_reason() {
    let p = Params::default();
    for target in [102.0, 300.0] {
        match calibrate(&p, TargetMode::Axial, target, &Limits::default()) {
            Err(CalibrationError::Refused { reason, .. }) => {
                assert!(
                    reason.contains("lowest axial frequency within the limits"),
                    "{reason}"
                );
                if target == 300.0 {
                    assert!(reason.contains("δ0"), "{reason}");
                }
            }
            other => panic!("{target} Hz: expected a refusal, got {other:?}"),
        }
    }
    assert!(matches!(
        calibrate(&p, TargetMode::Axial, -1.0, &Limits::default()),
        Err(CalibrationError::Target(_))
    ));
}

// ---- CLI ----

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_ballscrew"))
}

fn tmp(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("ballscrew-identify-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

#[test]
fn cli_malformed_csv_is_one_line_naming_the_row_with_status_2() {
    let cases = [
        (
            "missing_column",
            "frequency_hz,real,imag\n1,2,3\n2,3\n3,4,5\n",
            "line 3",
        ),
        (
            "non_numeric",
            "frequency_hz,magnitude\n1,2\n2,3\n3,abc\n",
            "line 4",
        ),
        (
            "unsorted",
            "frequency_hz,magnitude\n1,2\n3,3\n2,4\n",
            "line 4",
        ),
        (
            "duplicate",
            "frequency_hz,magnitude\n1,2\n2,3\n2,4\n",
            "line 4",
        ),
        (
            "nan",
            "# comment\nfrequency_hz,magnitude\n1,2\nNaN,3\n3,4\n",
            "line 4",
        ),
        ("bad_header", "freq,mag\n1,2\n", "line 1"),
    ];
    for (name, text, line) in cases {
        let path = tmp(&format!("{name}.csv"));
        std::fs::write(&path, text).unwrap();
        let out = bin()
            .args(["identify", "--frf"])
            .arg(&path)
            .output()
            .unwrap();
        let err = String::from_utf8(out.stderr).unwrap();
        assert_eq!(out.status.code(), Some(2), "{name}: {err}");
        assert_eq!(err.trim_end().lines().count(), 1, "{name}: {err}");
        assert!(err.contains(line), "{name}: {err}");
    }
}

#[test]
fn cli_identify_json_shape_and_impact_loop() {
    // A short axial impact (1.6 s, 22 axial decay times) through the CLI, then identify --json.
    let csv = tmp("impact_z.csv");
    let out = bin()
        .args(["impact", "--axis", "z", "--samples", "16384", "--out"])
        .arg(&csv)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(csv.with_extension("svg").exists());
    let out = bin()
        .args(["identify", "--json", "--frf"])
        .arg(&csv)
        .output()
        .unwrap();
    assert!(out.status.success());
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let keys: Vec<&String> = doc.as_object().unwrap().keys().collect();
    assert_eq!(keys, ["modes"]);
    let modes = doc["modes"].as_array().unwrap();
    let mut last = 0.0;
    for m in modes {
        let mut k: Vec<&String> = m.as_object().unwrap().keys().collect();
        k.sort();
        assert_eq!(
            k,
            ["damping_ratio", "fit", "natural_frequency_hz", "warnings"]
        );
        let f = m["natural_frequency_hz"].as_f64().unwrap();
        assert!(f > last);
        last = f;
        let mut fk: Vec<&String> = m["fit"].as_object().unwrap().keys().collect();
        fk.sort();
        assert_eq!(fk, ["damping_ratio", "natural_frequency_hz"]);
    }
    let model = Model::new(Params::default()).unwrap();
    let fa = model.derived().f_nat[4];
    let axial = modes
        .iter()
        .find(|m| rel(m["natural_frequency_hz"].as_f64().unwrap(), fa) < 5e-4)
        .expect("axial mode");
    let za = model.derived().c_a / (2.0 * model.params().m * 2.0 * PI * fa);
    assert!(
        rel(axial["damping_ratio"].as_f64().unwrap(), za) < 0.03,
        "{axial}"
    );
    assert!(
        rel(axial["fit"]["damping_ratio"].as_f64().unwrap(), za) < 0.03,
        "{axial}"
    );
    // The CSV is what identify reads: the library parses it back identically.
    let frf = frf_csv::parse(&std::fs::read_to_string(&csv).unwrap()).unwrap();
    assert_eq!(frf.len(), 16384 / 2 - 1);
    // compare against the model itself: 0 % difference on the axial mode.
    let out = bin()
        .args(["compare", "--json", "--frf"])
        .arg(&csv)
        .output()
        .unwrap();
    let cmp: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let pair = cmp["pairs"]
        .as_array()
        .unwrap()
        .iter()
        .find(|p| p["model_mode"] == 4)
        .unwrap();
    assert!(
        pair["difference_percent"].as_f64().unwrap().abs() < 0.05,
        "{pair}"
    );
}

#[test]
fn cli_half_power_points_and_calibration_refusal() {
    let out = bin()
        .args(["identify", "--json", "--half-power", "96.85,102,101.2"])
        .output()
        .unwrap();
    assert!(out.status.success());
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let w = doc["modes"][0]["warnings"][0].as_str().unwrap();
    assert!(w.contains("do not bracket"), "{w}");
    let out = bin()
        .args(["calibrate", "--target-axial-hz", "102"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8(out.stderr).unwrap();
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    assert!(
        err.contains("cannot calibrate the axial mode to 102 Hz"),
        "{err}"
    );
    let out = bin()
        .args(["calibrate", "--json", "--target-axial-hz", "1400"])
        .output()
        .unwrap();
    assert!(out.status.success());
    let cal: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(cal["relative_error"].as_f64().unwrap().abs() < 1e-12);
    let out = bin()
        .args([
            "calibrate",
            "--target-axial-hz",
            "1400",
            "--set",
            "F_preload=-3",
        ])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8(out.stderr).unwrap().contains("F_preload"));
}
