//! Running the `ballscrew` command from the integration tests, and their scratch files.

use std::process::{Command, Output};

/// Runs `ballscrew` with `args`, on `threads` rayon threads when given.
pub fn ballscrew(args: &[&str], threads: Option<&str>) -> Output {
    let mut c = Command::new(env!("CARGO_BIN_EXE_ballscrew"));
    c.args(args);
    if let Some(t) = threads {
        c.env("RAYON_NUM_THREADS", t);
    }
    c.output().unwrap()
}

/// A path `name` in this test binary's scratch directory `ballscrew-<suite>-<pid>` (created).
pub fn tmp(suite: &str, name: &str) -> String {
    let dir = std::env::temp_dir().join(format!("ballscrew-{suite}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name).to_string_lossy().into_owned()
}
