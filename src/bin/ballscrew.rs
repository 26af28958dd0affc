//! The `ballscrew` command-line tool. This branch wires only the identification subcommands.

use ballscrew::identify::cli::{self, CliError};
use clap::{Parser, Subcommand};

#[derive(Parser)]
#[command(name = "ballscrew", version, about = "Ball screw model: analysis, identification and calibration")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Natural frequencies and damping ratios from a measured FRF (half-power and SDOF fit).
    Identify(cli::IdentifyArgs),
    /// Simulated impact test on the model: FRF as CSV and SVG, identified against the model.
    Impact(cli::ImpactArgs),
    /// Stiffness factor that puts the axial or radial mode at a measured frequency.
    Calibrate(cli::CalibrateArgs),
    /// Model FRF against a measured FRF, with natural frequency differences.
    Compare(cli::CompareArgs),
}

fn main() {
    let result = match Cli::parse().command {
        Command::Identify(a) => cli::run_identify(&a),
        Command::Impact(a) => cli::run_impact(&a),
        Command::Calibrate(a) => cli::run_calibrate(&a),
        Command::Compare(a) => cli::run_compare(&a),
    };
    if let Err(CliError(message)) = result {
        eprintln!("error: {message}");
        std::process::exit(CliError::EXIT_STATUS);
    }
}
