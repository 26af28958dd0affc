//! Errors and process helpers shared by every task.

use std::fmt;
use std::io::Write;
use std::process::{Command, ExitStatus};

#[derive(Debug)]
pub(crate) struct Error(pub(crate) String);

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

pub(crate) type Result<T> = std::result::Result<T, Error>;

pub(crate) fn err<T>(msg: impl Into<String>) -> Result<T> {
    Err(Error(msg.into()))
}

/// Attach context to I/O (or other) errors.
pub(crate) trait Context<T> {
    fn context(self, what: impl FnOnce() -> String) -> Result<T>;
}

impl<T, E: fmt::Display> Context<T> for std::result::Result<T, E> {
    fn context(self, what: impl FnOnce() -> String) -> Result<T> {
        self.map_err(|e| Error(format!("{}: {e}", what())))
    }
}

/// 64-bit FNV-1a: a small, dependency-free content hash for the venv stamp.
pub(crate) fn fnv1a64(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

pub(crate) fn step(what: &str) {
    println!("\n==> {what}");
    let _ = std::io::stdout().flush();
}

pub(crate) fn render(cmd: &Command) -> String {
    let mut s = cmd.get_program().to_string_lossy().into_owned();
    for a in cmd.get_args() {
        s.push(' ');
        s.push_str(&a.to_string_lossy());
    }
    s
}

pub(crate) fn describe(status: ExitStatus) -> String {
    match status.code() {
        Some(c) => format!("exited with code {c}"),
        None => format!("was terminated ({status})"),
    }
}

pub(crate) fn status_of(cmd: &mut Command) -> Result<ExitStatus> {
    let _ = std::io::stdout().flush();
    cmd.status()
        .context(|| format!("could not start `{}`", render(cmd)))
}

pub(crate) fn run(cmd: &mut Command) -> Result<()> {
    let status = status_of(cmd)?;
    if status.success() {
        Ok(())
    } else {
        err(format!("`{}` {}", render(cmd), describe(status)))
    }
}
