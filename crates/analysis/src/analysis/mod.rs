//! Analyses of the paper's Section 3 on the same model core as the FMU: Poincaré sampling,
//! parameter sweeps (fresh and by continuation), amplitude spectra, RMS curves, motion
//! classification and Lyapunov exponents. Pure: no I/O; the CLI (`src/bin/ballscrew.rs`)
//! does the files, plots and progress bars.

pub mod attractor;
pub mod ballscrew;
pub mod branches;
pub mod classify;
pub mod coexist;
pub mod continuation;
pub mod feed_drive;
pub mod lyapunov;
pub mod map;
pub mod orbit;
pub mod poincare;
pub mod rms;
pub mod setter;
pub mod spectrum;
pub mod sweep;
pub mod verdict;

/// Names of the ten state components, in state order (the CSV column names).
pub use crate::model::STATE_NAMES;

/// Index of a state component by its name.
pub fn state_index(name: &str) -> Option<usize> {
    STATE_NAMES.iter().position(|n| *n == name)
}
