//! The architecture as a test: the physics, the solvers, the simulation and the analysis
//! libraries name neither the FMI layer nor the command line's crates, and do no I/O; only the
//! C boundary holds `unsafe` code.

use std::fs;
use std::path::{Path, PathBuf};

/// Every .rs file under `dir` (or `dir` itself when it is a file).
fn sources(dir: &Path) -> Vec<PathBuf> {
    if dir.is_file() {
        return vec![dir.to_path_buf()];
    }
    let mut out = Vec::new();
    for entry in fs::read_dir(dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display())) {
        let path = entry.unwrap().path();
        if path.is_dir() {
            out.extend(sources(&path));
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
    out
}

/// The code of a file without comments (line and doc comments), so that docs may mention
/// what the code may not use.
fn code(path: &Path) -> String {
    fs::read_to_string(path)
        .unwrap()
        .lines()
        .map(|l| match l.find("//") {
            Some(i) => &l[..i],
            None => l,
        })
        .collect::<Vec<_>>()
        .join("\n")
}

const PURE: &[&str] = &[
    "src/model",
    "src/companions",
    "src/solver",
    "src/simulation.rs",
    "src/analysis",
    "src/identify",
];

const FORBIDDEN: &[(&str, &str)] = &[
    ("crate::fmi", "the FMI layer"),
    ("crate::fmus", "the FMI faces"),
    ("clap", "the command line's argument parser"),
    ("plotters", "plotting"),
    ("indicatif", "progress bars"),
    ("std::fs", "file I/O"),
    ("File::", "file I/O"),
    ("std::io::stdin", "console I/O"),
    ("std::io::stdout", "console I/O"),
    ("std::io::stderr", "console I/O"),
    ("println!", "console output"),
    ("eprintln!", "console output"),
    ("print!(", "console output"),
    ("eprint!(", "console output"),
    ("unsafe ", "unsafe code"),
];

#[test]
fn pure_modules_name_no_fmi_no_cli_crate_and_do_no_io() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut found = Vec::new();
    for dir in PURE {
        for file in sources(&root.join(dir)) {
            let text = code(&file);
            for (pattern, what) in FORBIDDEN {
                if text.contains(pattern) {
                    found.push(format!(
                        "{} uses `{pattern}` ({what})",
                        file.strip_prefix(root).unwrap().display()
                    ));
                }
            }
        }
    }
    assert!(found.is_empty(), "layer violations:\n{}", found.join("\n"));
}

#[test]
fn unsafe_code_lives_only_in_the_c_boundary() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let lib = fs::read_to_string(root.join("src/lib.rs")).unwrap();
    assert!(lib.contains("#![deny(unsafe_code)]"));
    for file in sources(&root.join("src")) {
        let rel = file
            .strip_prefix(root)
            .unwrap()
            .to_string_lossy()
            .replace('\\', "/");
        let text = code(&file);
        let allowed = text.contains("#![allow(unsafe_code)]");
        let boundary = rel.starts_with("src/fmi/export") || rel.starts_with("src/bin/");
        assert!(
            !allowed || boundary,
            "{rel} allows unsafe code outside the C boundary"
        );
        if allowed && rel.starts_with("src/fmi/export") {
            assert!(
                text.contains("#![deny(unsafe_op_in_unsafe_fn)]"),
                "{rel} must deny unsafe_op_in_unsafe_fn"
            );
            // Every unsafe block has a SAFETY comment on its own line or within the three
            // lines before it (a comment may precede a multi-line statement).
            let raw = fs::read_to_string(&file).unwrap();
            let lines: Vec<&str> = raw.lines().collect();
            for (i, line) in lines.iter().enumerate() {
                let code_part = line.split("//").next().unwrap();
                if code_part.contains("unsafe {") {
                    let documented =
                        (i.saturating_sub(3)..=i).any(|k| lines[k].contains("SAFETY:"));
                    assert!(
                        documented,
                        "{rel}:{}: unsafe block without SAFETY comment",
                        i + 1
                    );
                }
            }
        }
    }
}
