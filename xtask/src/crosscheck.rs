//! `cargo xtask crosscheck`: BallScrew.fmu in the layout of the FMI cross-check repositories
//! (modelica/fmi-cross-check, checked by `fmpy.cross_check.validate_vendor_repo`):
//!
//! ```text
//! target/crosscheck/fmus/2.0/{cs,me}/linux64/<tool>/<tool version>/BallScrew/
//!     BallScrew.fmu  BallScrew_in.csv  BallScrew_ref.csv  BallScrew_ref.opt  ReadMe.md
//! ```
//!
//! `<tool>` is the exporting tool as the modelDescription's `generationTool` names it
//! (`ballscrew`), `<tool version>` the crate version. The reference is computed by the
//! library itself ([`ballscrew::simulation::Simulation`], the computation the co-simulation
//! FMU runs), with the constant inputs of `_in.csv` applied from the start. (Constant, not
//! ramps: fmpy's Model Exchange loop sets inputs only at communication points while CVode may
//! already have stepped past them, so a time-varying input would test fmpy's input handling
//! rather than the FMU.)

use crate::util::{err, Context, Result};
use crate::workspace::Workspace;
use crate::MODEL_IDENTIFIER;
use ballscrew::model::{Model, Params};
use ballscrew::simulation::Simulation;
use std::fmt::Write as _;
use std::fs;
use std::path::{Path, PathBuf};

/// Exporting tool folder name (the `generationTool` of the modelDescription).
const TOOL: &str = "ballscrew";
/// Platform folder.
const PLATFORM: &str = "linux64";
/// Start, stop time and the reference's output interval (s).
const START: f64 = 0.0;
const STOP: f64 = 0.1;
const STEP: f64 = 1e-4;
/// Relative tolerance of the reference (the FMU's default `rel_tol`).
const REL_TOL: f64 = 1e-8;
/// The inputs (index, name, value), constant from the start: a radial and an axial load.
const INPUTS: [(usize, &str, f64); 2] = [(0, "F_x", 300.0), (2, "F_z", 800.0)];
/// The variables of the reference (at most 10 by the cross-check rules).
const OUTPUTS: [&str; 6] = ["x", "z", "phi_y", "v_z", "F_Nz", "Q_max"];

fn reference_csv() -> Result<String> {
    let model = Model::new(Params::default()).map_err(|e| crate::util::Error(e.to_string()))?;
    let mut sim = Simulation::new(model, START);
    let mut csv = format!("\"time\",{}\n", quoted(&OUTPUTS));
    let n = ((STOP - START) / STEP).round() as usize;
    for k in 0..=n {
        let t = START + k as f64 * STEP;
        if k == 0 {
            for (i, _, u) in INPUTS {
                sim.set_input(i, u);
            }
        }
        let y = sim.state();
        let o = sim.outputs();
        let values = [y[0], y[2], y[4], y[7], o.load[2], o.q_max];
        let _ = writeln!(csv, "{},{}", fmt(t), values.map(fmt).join(","));
        if k < n {
            sim.advance(START + (k + 1) as f64 * STEP)
                .map_err(|e| crate::util::Error(format!("reference run: {e}")))?;
        }
    }
    Ok(csv)
}

fn quoted(names: &[&str]) -> String {
    names
        .iter()
        .map(|n| format!("\"{n}\""))
        .collect::<Vec<_>>()
        .join(",")
}

fn fmt(v: f64) -> String {
    format!("{v:e}")
}

fn input_csv() -> String {
    let names: Vec<&str> = INPUTS.iter().map(|i| i.1).collect();
    let mut csv = format!("\"time\",{}\n", quoted(&names));
    for t in [START, STOP] {
        let values: Vec<String> = INPUTS.iter().map(|i| fmt(i.2)).collect();
        let _ = writeln!(csv, "{},{}", fmt(t), values.join(","));
    }
    csv
}

fn ref_opt() -> String {
    format!("StartTime,{START}\nStopTime,{STOP}\nStepSize,{STEP:e}\nRelTol,{REL_TOL:e}\n")
}

fn readme(kind: &str) -> String {
    let interface = if kind == "cs" {
        "co-simulation (the FMU's own adaptive Dormand-Prince 5(4) solver, rel_tol = 1e-8)"
    } else {
        "Model Exchange (the importer integrates 11 continuous states: x … w_y and exc_phase)"
    };
    format!(
        "# BallScrew\n\n\
         Nonlinear 5-DOF dynamic model of a preloaded single-nut ball screw (exact Hertz \
         contact of every ball), exported by `ballscrew` {version} for FMI 2.0 {interface}.\n\n\
         The same archive holds both interfaces.\n\n\
         ## Reference\n\n\
         `BallScrew_ref.csv` was computed by the `ballscrew` library itself (the computation \
         the co-simulation FMU runs) with every parameter at its start value, from {START} s \
         to {STOP} s, sampled every {STEP:e} s, relative tolerance {REL_TOL:e}. The inputs \
         of `BallScrew_in.csv` are constant from the start: F_x = 300 N, F_z = 800 N. The \
         shaft starts at its static equilibrium under its weight and the preload, so the \
         run is the free, damped response of the radial and axial modes to the load steps \
         and their coupling through the contacts.\n\n\
         Outputs: {outputs}.\n\n\
         Written by `cargo xtask crosscheck`.\n",
        version = env!("CARGO_PKG_VERSION"),
        outputs = OUTPUTS.join(", "),
    )
}

impl Workspace {
    /// Builds the FMU library, packages BallScrew.fmu and writes both cross-check folders.
    pub(crate) fn crosscheck(&self) -> Result<()> {
        self.build_lib()?;
        let fmu = self.package_fmu(MODEL_IDENTIFIER, None)?;
        self.write_crosscheck(&fmu)?;
        Ok(())
    }

    /// The cross-check root (`target/crosscheck`, holding `fmus/`).
    pub(crate) fn crosscheck_root(&self) -> PathBuf {
        self.target.join("crosscheck")
    }

    /// Writes both cross-check folders around the packaged `fmu`.
    pub(crate) fn write_crosscheck(&self, fmu: &Path) -> Result<()> {
        let version = ballscrew_version();
        let reference = reference_csv()?;
        let root = self.crosscheck_root();
        for kind in ["cs", "me"] {
            let dir: PathBuf = root
                .join("fmus")
                .join("2.0")
                .join(kind)
                .join(PLATFORM)
                .join(TOOL)
                .join(&version)
                .join(MODEL_IDENTIFIER);
            fs::create_dir_all(&dir).context(|| format!("creating {}", dir.display()))?;
            let id = MODEL_IDENTIFIER;
            fs::copy(fmu, dir.join(format!("{id}.fmu")))
                .context(|| format!("copying {}", fmu.display()))?;
            let files = [
                (format!("{id}_ref.csv"), reference.clone()),
                (format!("{id}_in.csv"), input_csv()),
                (format!("{id}_ref.opt"), ref_opt()),
                ("ReadMe.md".to_string(), readme(kind)),
            ];
            for (name, text) in files {
                let path = dir.join(name);
                fs::write(&path, text).context(|| format!("writing {}", path.display()))?;
            }
            println!("cross-check folder: {}", dir.display());
        }
        Ok(())
    }
}

fn ballscrew_version() -> String {
    // The model crate's version, as its modelDescription states it.
    let xml = ballscrew::fmus::model_description_xml();
    let key = "generationTool=\"ballscrew ";
    match xml.find(key) {
        Some(i) => xml[i + key.len()..]
            .split_whitespace()
            .next()
            .unwrap_or("0")
            .to_string(),
        None => "0".to_string(),
    }
}

/// `cargo xtask crosscheck` takes no arguments.
pub(crate) fn parse(args: &[String]) -> Result<()> {
    match args.first() {
        None => Ok(()),
        Some(a) => err(format!("crosscheck: unexpected argument `{a}`")),
    }
}
