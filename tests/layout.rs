//! The architecture as a test, for what Cargo cannot enforce.
//!
//! Cargo enforces the layers: a crate can name only the crates its manifest lists, so the
//! physics cannot name the FMI layer and the FMI layer cannot name a model (the first test
//! keeps the manifests that way). What is left is checked here on the source text, with
//! comments and string literals blanked out by a small lexer (so `unsafe{`, `use std::{fs}`,
//! an item-level `#[allow(unsafe_code)]` or a path split over lines cannot slip through):
//!
//! - `unsafe` appears only in the C boundary (the FMI layer's `export*.rs`) and in the
//!   command's one `libc::signal` call, and every `unsafe` block there carries a `SAFETY:`
//!   argument;
//! - the handles, the panic boundary and the conversion of C pointers into references live
//!   in one module, `export_boundary.rs`, shared by FMI 2.0 and 3.0;
//! - `#[no_mangle]` appears only in the export macro, and the macro gives every C function of
//!   the layer its symbol;
//! - the pure crates (declarations, solvers, physics, analysis) do no I/O;
//! - the FMI layer names no model, not even in a string.

use std::collections::BTreeSet;
use std::fs;
use std::path::{Path, PathBuf};

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// Every .rs file under `dir`.
fn sources(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    for entry in fs::read_dir(dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display())) {
        let path = entry.unwrap().path();
        if path.is_dir() {
            out.extend(sources(&path));
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
    out.sort();
    out
}

fn rel(path: &Path) -> String {
    path.strip_prefix(root())
        .unwrap()
        .to_string_lossy()
        .replace('\\', "/")
}

/// The source with every comment blanked, and string and character literals blanked (or
/// kept, with `keep_strings`), line structure preserved. Handles nested block comments, raw
/// strings `r#"…"#`, escapes, and lifetimes (which are not character literals).
fn lex(text: &str, keep_strings: bool) -> String {
    let c: Vec<char> = text.chars().collect();
    let mut out = String::with_capacity(text.len());
    let blank = |ch: char| if ch == '\n' { '\n' } else { ' ' };
    let mut i = 0;
    while i < c.len() {
        let next = c.get(i + 1).copied();
        if c[i] == '/' && next == Some('/') {
            while i < c.len() && c[i] != '\n' {
                out.push(' ');
                i += 1;
            }
        } else if c[i] == '/' && next == Some('*') {
            let mut depth = 0;
            while i < c.len() {
                if c[i] == '/' && c.get(i + 1) == Some(&'*') {
                    depth += 1;
                    out.push_str("  ");
                    i += 2;
                } else if c[i] == '*' && c.get(i + 1) == Some(&'/') {
                    depth -= 1;
                    out.push_str("  ");
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    out.push(blank(c[i]));
                    i += 1;
                }
            }
        } else if c[i] == 'r'
            && (next == Some('"') || next == Some('#'))
            && (i == 0 || !(c[i - 1].is_alphanumeric() || c[i - 1] == '_'))
        {
            // Raw string: r"…" or r#…#"…"#…#.
            let mut j = i + 1;
            let mut hashes = 0;
            while c.get(j) == Some(&'#') {
                hashes += 1;
                j += 1;
            }
            if c.get(j) != Some(&'"') {
                out.push(c[i]);
                i += 1;
                continue;
            }
            let close: String = std::iter::once('"')
                .chain(std::iter::repeat('#').take(hashes))
                .collect();
            let body_start = j + 1;
            let rest: String = c[body_start..].iter().collect();
            let len = rest
                .find(&close)
                .map(|k| rest[..k].chars().count())
                .unwrap_or(rest.chars().count());
            for &ch in &c[i..body_start] {
                out.push(if keep_strings { ch } else { blank(ch) });
            }
            for &ch in &c[body_start..body_start + len] {
                out.push(if keep_strings { ch } else { blank(ch) });
            }
            let end = (body_start + len + close.len()).min(c.len());
            for &ch in &c[body_start + len..end] {
                out.push(if keep_strings { ch } else { blank(ch) });
            }
            i = end;
        } else if c[i] == '"' {
            out.push(if keep_strings { '"' } else { ' ' });
            i += 1;
            while i < c.len() && c[i] != '"' {
                let step = if c[i] == '\\' { 2 } else { 1 };
                for k in 0..step {
                    if let Some(&ch) = c.get(i + k) {
                        out.push(if keep_strings { ch } else { blank(ch) });
                    }
                }
                i += step;
            }
            if i < c.len() {
                out.push(if keep_strings { '"' } else { ' ' });
                i += 1;
            }
        } else if c[i] == '\'' {
            // A character literal ('x', '\n', '\u{..}'), or a lifetime ('a) left as it is.
            let end = if next == Some('\\') {
                (i + 2..c.len()).find(|&k| c[k] == '\'')
            } else if c.get(i + 2) == Some(&'\'') {
                Some(i + 2)
            } else {
                None
            };
            match end {
                Some(e) => {
                    for &ch in &c[i..=e] {
                        out.push(if keep_strings { ch } else { blank(ch) });
                    }
                    i = e + 1;
                }
                None => {
                    out.push('\'');
                    i += 1;
                }
            }
        } else {
            out.push(c[i]);
            i += 1;
        }
    }
    out
}

/// The code with all whitespace removed, so that `std :: fs` or a `use` over several lines
/// reads `std::fs`, `std::{io,fs}`.
fn squeeze(code: &str) -> String {
    code.split_whitespace().collect()
}

/// Whether `pattern` occurs in `code` not preceded by an identifier character (`fs::` but
/// not `coeffs::`).
fn has_path(code: &str, pattern: &str) -> bool {
    code.match_indices(pattern).any(|(i, _)| {
        !code[..i]
            .chars()
            .next_back()
            .is_some_and(|c| c.is_alphanumeric() || c == '_')
    })
}

/// The items of every `std::{…}` group of a squeezed code, nested groups flattened.
fn std_group_items(squeezed: &str) -> Vec<String> {
    let mut items = Vec::new();
    for (i, _) in squeezed.match_indices("std::{") {
        let mut depth = 0;
        let mut group = String::new();
        for ch in squeezed[i + 5..].chars() {
            match ch {
                '{' => depth += 1,
                '}' => depth -= 1,
                _ => {}
            }
            group.push(ch);
            if depth == 0 {
                break;
            }
        }
        items.extend(
            group
                .split([',', '{', '}'])
                .filter(|t| !t.is_empty())
                .map(|t| t.to_string()),
        );
    }
    items
}

/// Whether `word` occurs in `code` as a whole identifier.
fn has_word(code: &str, word: &str) -> bool {
    code.match_indices(word).any(|(i, _)| {
        let before = code[..i].chars().next_back();
        let after = code[i + word.len()..].chars().next();
        let ident = |c: Option<char>| c.is_some_and(|c| c.is_alphanumeric() || c == '_');
        !ident(before) && !ident(after)
    })
}

/// The names listed in a manifest's `[dependencies]` table.
fn dependencies(manifest: &Path) -> BTreeSet<String> {
    let text = fs::read_to_string(manifest).unwrap();
    let mut out = BTreeSet::new();
    let mut inside = false;
    for line in text.lines() {
        let line = line.trim();
        if line.starts_with('[') {
            inside = line == "[dependencies]";
            continue;
        }
        if inside && !line.is_empty() && !line.starts_with('#') {
            if let Some((name, _)) = line.split_once('=') {
                out.insert(name.trim().to_string());
            }
        }
    }
    out
}

/// The command line's crates: none of them belongs in a library crate.
const CLI_CRATES: &[&str] = &["clap", "plotters", "indicatif", "png", "serde_json", "libc"];

#[test]
fn the_crates_depend_in_the_direction_of_the_layers() {
    // (crate, the workspace crates and heavy crates it must not depend on)
    let rules: &[(&str, &[&str])] = &[
        (
            "decl",
            &[
                "ballscrew-solver",
                "ballscrew-physics",
                "ballscrew-fmi",
                "ballscrew-fmus",
                "ballscrew-analysis",
            ],
        ),
        (
            "solver",
            &[
                "ballscrew-decl",
                "ballscrew-physics",
                "ballscrew-fmi",
                "ballscrew-fmus",
                "ballscrew-analysis",
            ],
        ),
        (
            "physics",
            &[
                "ballscrew-fmi",
                "ballscrew-fmus",
                "ballscrew-analysis",
                "rayon",
                "rustfft",
                "serde",
            ],
        ),
        (
            "fmi",
            &[
                "ballscrew-physics",
                "ballscrew-fmus",
                "ballscrew-analysis",
                "rayon",
                "rustfft",
                "serde",
            ],
        ),
        ("fmus", &["ballscrew-analysis", "rayon", "rustfft", "serde"]),
        ("analysis", &["ballscrew-fmi", "ballscrew-fmus"]),
    ];
    let mut found = Vec::new();
    let members: BTreeSet<String> = fs::read_dir(root().join("crates"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| root().join("crates").join(n).join("Cargo.toml").is_file())
        .collect();
    for name in &members {
        let Some((_, forbidden)) = rules.iter().find(|(c, _)| c == name) else {
            found.push(format!(
                "crates/{name} has no rule in tests/layout.rs: add one"
            ));
            continue;
        };
        let deps = dependencies(&root().join("crates").join(name).join("Cargo.toml"));
        for dep in forbidden.iter().chain(CLI_CRATES) {
            if deps.contains(*dep) {
                found.push(format!("crates/{name} depends on {dep}"));
            }
        }
    }
    assert!(found.is_empty(), "layer violations:\n{}", found.join("\n"));
}

/// The C boundary: the only files where `unsafe` may appear in library code (the shims, the
/// export macro, and the C types, whose callbacks are `unsafe extern "C" fn` pointers).
fn is_boundary(rel: &str) -> bool {
    rel.starts_with("crates/fmi/src/export") || rel == "crates/fmi/src/types.rs"
}

#[test]
fn unsafe_code_lives_only_in_the_c_boundary_and_argues_its_safety() {
    let mut found = Vec::new();
    let mut boundary_files = 0;
    for lib in sources(&root().join("crates"))
        .into_iter()
        .filter(|p| p.ends_with("src/lib.rs"))
        .chain([root().join("src/lib.rs")])
    {
        let code = lex(&fs::read_to_string(&lib).unwrap(), false);
        if !code.contains("#![deny(unsafe_code)]") {
            found.push(format!("{} does not deny unsafe code", rel(&lib)));
        }
    }
    let mut files = sources(&root().join("crates"));
    files.extend(sources(&root().join("src")));
    for file in files
        .iter()
        .filter(|f| f.components().all(|c| c.as_os_str() != "tests"))
    {
        let r = rel(file);
        let raw = fs::read_to_string(file).unwrap();
        let code = lex(&raw, false);
        let uses_unsafe = has_word(&code, "unsafe");
        let allows = code.contains("allow(unsafe_code)");
        if r == "src/bin/ballscrew.rs" {
            // The command resets SIGPIPE with libc: one block, nothing else.
            let blocks = code.matches("unsafe").count();
            if blocks > 1 || (blocks == 1 && !raw.contains("SAFETY:")) {
                found.push(format!("{r}: only the one SIGPIPE call may be unsafe"));
            }
            continue;
        }
        if !is_boundary(&r) {
            if uses_unsafe || allows {
                found.push(format!("{r}: `unsafe` outside the C boundary"));
            }
            continue;
        }
        boundary_files += 1;
        let shim = r.starts_with("crates/fmi/src/export") && !r.ends_with("export_fmu.rs");
        if shim && !code.contains("#![deny(unsafe_op_in_unsafe_fn)]") {
            found.push(format!("{r} must deny unsafe_op_in_unsafe_fn"));
        }
        // Every unsafe block carries a SAFETY argument on its line or in the three before.
        let code_lines: Vec<&str> = code.lines().collect();
        let raw_lines: Vec<&str> = raw.lines().collect();
        for (i, line) in code_lines.iter().enumerate() {
            let squeezed = line.replace(' ', "");
            let opens_block = squeezed.contains("unsafe{")
                || (squeezed.ends_with("unsafe")
                    && code_lines
                        .get(i + 1)
                        .is_some_and(|n| n.trim_start().starts_with('{')));
            if opens_block {
                let documented =
                    (i.saturating_sub(3)..=i).any(|k| raw_lines[k].contains("SAFETY:"));
                if !documented {
                    found.push(format!(
                        "{r}:{}: unsafe block without a SAFETY argument",
                        i + 1
                    ));
                }
            }
        }
    }
    assert!(boundary_files >= 3, "the C boundary files were not found");
    assert!(found.is_empty(), "unsafe code:\n{}", found.join("\n"));
}

#[test]
fn c_symbols_are_defined_only_by_the_export_macro_and_for_every_function() {
    let macro_file = "crates/fmi/src/export_fmu.rs";
    let mut found = Vec::new();
    let mut files = sources(&root().join("crates"));
    files.extend(sources(&root().join("src")));
    for file in &files {
        let r = rel(file);
        let code = lex(&fs::read_to_string(file).unwrap(), false);
        if r != macro_file && (code.contains("no_mangle") || code.contains("export_name")) {
            found.push(format!("{r} defines a C symbol: only the export macro may"));
        }
        if r != "crates/fmus/src/lib.rs" && code.contains("export_fmu!") && r != macro_file {
            found.push(format!("{r} invokes export_fmu!: only the FMU crate may"));
        }
    }
    // Every `fmi2*`/`fmi3*` function of the layer's shims has its forwarder in the macro.
    let fn_names = |code: &str| -> BTreeSet<String> {
        let mut names = BTreeSet::new();
        for (i, _) in code.match_indices("fn fmi") {
            let name: String = code[i + 3..]
                .chars()
                .take_while(|c| c.is_alphanumeric() || *c == '_')
                .collect();
            names.insert(name);
        }
        // Functions made by the shims' own macros: listed one per line, `fmi3Name, …;` or
        // `fmi3Name;`.
        for line in code.lines() {
            let t = line.trim();
            if t.starts_with("fmi3") || t.starts_with("fmi2") {
                let name: String = t
                    .chars()
                    .take_while(|c| c.is_alphanumeric() || *c == '_')
                    .collect();
                let rest = &t[name.len()..];
                if rest.starts_with(',') || rest.starts_with(';') {
                    names.insert(name);
                }
            }
        }
        names
    };
    let mut layer = BTreeSet::new();
    for f in ["export.rs", "export_me.rs", "export3.rs"] {
        let code = lex(
            &fs::read_to_string(root().join("crates/fmi/src").join(f)).unwrap(),
            false,
        );
        layer.extend(fn_names(&code));
    }
    let exported = fn_names(&lex(
        &fs::read_to_string(root().join(macro_file)).unwrap(),
        false,
    ));
    for missing in layer.difference(&exported) {
        found.push(format!("{missing} has no forwarder in {macro_file}"));
    }
    assert!(layer.len() > 100, "found only {} C functions", layer.len());
    assert!(found.is_empty(), "C symbols:\n{}", found.join("\n"));
}

#[test]
fn the_c_boundary_is_one_module() {
    // Handles are made, looked up and freed, panics caught and C pointers turned into
    // references in one place, whose safety argument covers every shim.
    let shared = "crates/fmi/src/export_boundary.rs";
    let only_there = [
        "catch_unwind",
        "set_hook",
        "Box::from_raw",
        "Box::into_raw",
        "from_raw_parts",
        "CStr::from_ptr",
    ];
    let mut found = Vec::new();
    let mut files = sources(&root().join("crates"));
    files.extend(sources(&root().join("src")));
    for file in files
        .iter()
        .filter(|f| f.components().all(|c| c.as_os_str() != "tests"))
    {
        let r = rel(file);
        let code = squeeze(&lex(&fs::read_to_string(file).unwrap(), false));
        for pattern in only_there {
            if r != shared && code.contains(pattern) {
                found.push(format!("{r} uses `{pattern}`: only {shared} may"));
            }
        }
    }
    let code = squeeze(&lex(
        &fs::read_to_string(root().join(shared)).unwrap(),
        false,
    ));
    assert!(
        only_there.iter().all(|p| code.contains(p)),
        "{shared} no longer holds the boundary"
    );
    assert!(found.is_empty(), "the C boundary:\n{}", found.join("\n"));
}

/// The crates that must do no I/O.
const PURE: &[&str] = &[
    "crates/decl/src",
    "crates/solver/src",
    "crates/physics/src",
    "crates/analysis/src",
];

#[test]
fn pure_crates_do_no_io() {
    // Paths, on the squeezed code (comments and strings blanked, no whitespace).
    let paths: &[(&str, &str)] = &[
        ("std::fs", "file I/O"),
        ("fs::", "file I/O"),
        ("std::io", "console or file I/O"),
        ("io::", "console or file I/O"),
        ("std::net", "network I/O"),
        ("net::", "network I/O"),
        ("std::process", "processes"),
        ("process::", "processes"),
        ("std::env", "the environment"),
        ("env::", "the environment"),
        ("println!", "console output"),
        ("print!", "console output"),
        ("eprintln!", "console output"),
        ("eprint!", "console output"),
        ("dbg!", "console output"),
    ];
    // Modules of std that do I/O, as items of a `use std::{…}` group.
    let modules = ["fs", "io", "net", "process", "env"];
    let words: &[(&str, &str)] = &[
        ("File", "file I/O"),
        ("OpenOptions", "file I/O"),
        ("stdin", "console I/O"),
        ("stdout", "console I/O"),
        ("stderr", "console I/O"),
        ("clap", "the command line"),
        ("plotters", "plotting"),
        ("indicatif", "progress bars"),
    ];
    let mut found = Vec::new();
    for dir in PURE {
        for file in sources(&root().join(dir)) {
            let code = lex(&fs::read_to_string(&file).unwrap(), false);
            let squeezed = squeeze(&code);
            for (pattern, what) in paths {
                if has_path(&squeezed, pattern) {
                    found.push(format!("{} uses `{pattern}` ({what})", rel(&file)));
                }
            }
            for item in std_group_items(&squeezed) {
                let head = item.split("::").next().unwrap_or("");
                if modules.contains(&head) {
                    found.push(format!("{} uses `std::{{{item}}}` (I/O)", rel(&file)));
                }
            }
            for (word, what) in words {
                if has_word(&code, word) {
                    found.push(format!("{} uses `{word}` ({what})", rel(&file)));
                }
            }
        }
    }
    assert!(
        found.is_empty(),
        "I/O in pure crates:\n{}",
        found.join("\n")
    );
}

/// Every use of one of `words` in the code and strings (comments blanked) of the sources
/// under `dir`, as "file <verb> `word`".
fn words_in(dir: &str, words: &[&str], verb: &str) -> Vec<String> {
    let mut found = Vec::new();
    for file in sources(&root().join(dir)) {
        let text = lex(&fs::read_to_string(&file).unwrap(), true);
        for w in words {
            if has_word(&text, w) {
                found.push(format!("{} {verb} `{w}`", rel(&file)));
            }
        }
    }
    found
}

#[test]
fn the_fmi_layer_names_no_model() {
    // Code and strings: a model's name in a message is a model named, too.
    let words = [
        "BallScrew",
        "BallScrewFmu",
        "Shaker",
        "ShakerFmu",
        "Controller",
        "ControllerFmu",
        "N_balls",
        "ballscrew",
        "ballscrew_physics",
        "ballscrew_fmus",
    ];
    let found = words_in("crates/fmi/src", &words, "names");
    assert!(
        found.is_empty(),
        "the FMI layer names a model:\n{}",
        found.join("\n")
    );
}

#[test]
fn the_solver_speaks_of_integration_only() {
    // Code and strings (comments blanked): the integrators' errors and names know no host, no
    // FMU and no model parameter; the physics and the FMI layer put them in their own words.
    let words = [
        "FMU",
        "FMI",
        "fmi2DoStep",
        "communication",
        "on_invalid",
        "validity",
        "ballscrew_physics",
        "ballscrew_fmi",
    ];
    let found = words_in("crates/solver/src", &words, "says");
    assert!(
        found.is_empty(),
        "the solver speaks of more than integration:\n{}",
        found.join("\n")
    );
}

#[test]
fn the_lexer_catches_what_the_old_check_missed() {
    let sneaky = "let a = unsafe{ *p }; // unsafe in a comment\n#[allow(unsafe_code)]\nfn f() {}\nuse std::{fs, io};\nlet s = \"unsafe {\";\nlet r = r#\"fs::read\"#;\nlet c = '\"'; let d: &'static str = \"x\";\n";
    let code = lex(sneaky, false);
    assert!(has_word(&code, "unsafe"));
    assert_eq!(code.matches("unsafe").count(), 2, "{code}"); // the block and the allow
    assert!(code.contains("allow(unsafe_code)"));
    let squeezed = squeeze(&code);
    assert!(std_group_items(&squeezed).contains(&"fs".to_string()));
    let split = squeeze(&lex(
        "use std::{\n    collections::HashMap,\n    io::{self, Write}};",
        false,
    ));
    assert_eq!(
        std_group_items(&split),
        ["collections::HashMap", "io::", "self", "Write"]
    );
    assert!(
        !code.contains("fs::read"),
        "raw strings are blanked: {code}"
    );
    assert!(code.contains("&'static str"), "lifetimes are kept: {code}");
    assert!(lex(sneaky, true).contains("\"unsafe {\""));
}
