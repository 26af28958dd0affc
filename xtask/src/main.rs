//! Build, packaging and test automation for the `ballscrew` workspace.
//!
//! ```text
//! cargo xtask fmu   [--all] [--release-binaries DIR]   build the cdylib and package target/fmu/BallScrew.fmu
//!                                                    (--all: also Shaker.fmu and Controller.fmu)
//! cargo xtask test  [--rust-only|--python-only] [-- PYTEST_ARGS...]
//! cargo xtask system                              run the shaker rig, write target/system/rig.{csv,svg}
//! cargo xtask bench [-- CARGO_BENCH_ARGS...]
//! cargo xtask figures [-- FIGURES_ARGS...]   regenerate docs/figures/ and docs/paper-comparison.md
//! ```
//!
//! `cargo xtask` is an alias (see `.cargo/config.toml`) for
//! `cargo run --quiet --package xtask --`.

use std::env;
use std::ffi::OsString;
use std::fmt;
use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{self, Command, ExitStatus};
use std::time::Instant;

/// FMI `modelIdentifier`: names the binary inside the FMU and the committed XML.
const MODEL_IDENTIFIER: &str = "BallScrew";
/// Cargo package and library (cdylib) name of the model crate.
const CRATE: &str = "ballscrew";
/// Folder of the committed copies of the shipped model descriptions (<Identifier>.xml),
/// relative to the workspace root.
const MODEL_DESCRIPTION_DIR: &str = "modelDescription";
/// The shaker rig's SSP system structure, relative to the workspace root.
const RIG_SSD: &str = "systems/shaker_rig.ssd";
/// The Python co-simulation master, relative to the workspace root.
const SYSTEM_MASTER_PY: &str = "tests/python/system_master.py";
/// Python test requirements, relative to the workspace root.
const REQUIREMENTS: &str = "tests/python/requirements.txt";
/// Python test directory, relative to the workspace root.
const PYTHON_TESTS: &str = "tests/python";
/// Optional FMU benchmark script, relative to the workspace root.
const BENCH_FMU_PY: &str = "tests/python/bench_fmu.py";
/// Virtual environment directory, relative to the workspace root.
const VENV: &str = ".venv";
/// Stamp file inside the venv recording what was installed.
const VENV_STAMP: &str = ".ballscrew-requirements.stamp";

const USAGE: &str = "\
usage: cargo xtask <command> [options]

commands:
  fmu   [--all] [--release-binaries DIR]
        Build the ballscrew cdylib (release), write modelDescription/BallScrew.xml and
        package target/fmu/BallScrew.fmu, then print a default simulation summary.
        With --all, also package Shaker.fmu and Controller.fmu (the same shared library,
        which picks the model by GUID) and write their modelDescription/<Identifier>.xml.
        With DIR, also ship DIR/win64/BallScrew.dll and DIR/darwin64/BallScrew.dylib
        (and DIR/linux64/BallScrew.so when not building on Linux) if present.
  test  [--rust-only | --python-only] [-- PYTEST_ARGS...]
        Set up .venv from tests/python/requirements.txt, build and package all FMUs,
        run `cargo test --workspace --release`, then pytest on tests/python.
  system
        Package all FMUs and run the shaker rig (systems/shaker_rig.ssd) in libcosim and in
        the fmpy master; write target/system/rig.csv and target/system/rig.svg (force
        amplitude and the screw's axial response over time).
  bench [-- CARGO_BENCH_ARGS...]
        Run `cargo bench -p ballscrew`, then tests/python/bench_fmu.py if it exists.
  figures [-- FIGURES_ARGS...]
        Regenerate docs/figures/ and docs/paper-comparison.md (`ballscrew figures`;
        about 10-15 min at the default resolution, `-- --full` for full resolution).
  help  Show this message.
";

// ---------------------------------------------------------------------------
// Errors

#[derive(Debug)]
struct Error(String);

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

type Result<T> = std::result::Result<T, Error>;

fn err<T>(msg: impl Into<String>) -> Result<T> {
    Err(Error(msg.into()))
}

/// Attach context to I/O (or other) errors.
trait Context<T> {
    fn context(self, what: impl FnOnce() -> String) -> Result<T>;
}

impl<T, E: fmt::Display> Context<T> for std::result::Result<T, E> {
    fn context(self, what: impl FnOnce() -> String) -> Result<T> {
        self.map_err(|e| Error(format!("{}: {e}", what())))
    }
}

// ---------------------------------------------------------------------------
// Entry point

fn main() {
    let args: Vec<String> = env::args().skip(1).collect();
    let started = Instant::now();
    match dispatch(&args) {
        Ok(()) => {}
        Err(e) => {
            eprintln!("\nxtask: error: {e}");
            eprintln!(
                "xtask: failed after {:.0} s",
                started.elapsed().as_secs_f64()
            );
            process::exit(1);
        }
    }
}

fn dispatch(args: &[String]) -> Result<()> {
    let (cmd, rest) = match args.split_first() {
        Some((c, r)) => (c.as_str(), r),
        None => {
            eprint!("{USAGE}");
            return err("no command given");
        }
    };
    let ws = Workspace::locate()?;
    match cmd {
        "fmu" => {
            let opts = FmuOpts::parse(rest)?;
            ws.build_lib()?;
            let ids: Vec<&str> = if opts.all {
                ballscrew::fmi::MODELS
                    .iter()
                    .map(|e| e.identifier)
                    .collect()
            } else {
                vec![MODEL_IDENTIFIER]
            };
            let mut fmus = Vec::new();
            for id in ids {
                fmus.push(ws.package_fmu(id, opts.release_binaries.as_deref())?);
            }
            ws.print_summary();
            for fmu in fmus {
                println!("\nFMU ready: {}", fmu.display());
            }
            Ok(())
        }
        "test" => ws.test(&TestOpts::parse(rest)?),
        "system" => {
            if let Some(a) = rest.first() {
                return err(format!("system: unexpected argument `{a}`"));
            }
            ws.system()
        }
        "bench" => ws.bench(rest),
        "figures" => {
            let extra = rest.strip_prefix(&["--".to_string()][..]).unwrap_or(rest);
            run(ws
                .cargo()
                .args(["run", "--release", "--bin", CRATE, "--", "figures"])
                .args([
                    "--out",
                    "docs/figures",
                    "--report",
                    "docs/paper-comparison.md",
                ])
                .args(extra))
        }
        "help" | "-h" | "--help" => {
            print!("{USAGE}");
            Ok(())
        }
        other => {
            eprint!("{USAGE}");
            err(format!("unknown command `{other}`"))
        }
    }
}

// ---------------------------------------------------------------------------
// Option parsing

#[derive(Debug, Default, PartialEq)]
struct FmuOpts {
    release_binaries: Option<PathBuf>,
    all: bool,
}

impl FmuOpts {
    fn parse(args: &[String]) -> Result<Self> {
        let mut opts = FmuOpts::default();
        let mut it = args.iter();
        while let Some(a) = it.next() {
            if a == "--all" {
                opts.all = true;
            } else if a == "--release-binaries" {
                match it.next() {
                    Some(dir) => opts.release_binaries = Some(PathBuf::from(dir)),
                    None => return err("--release-binaries needs a directory argument"),
                }
            } else if let Some(dir) = a.strip_prefix("--release-binaries=") {
                opts.release_binaries = Some(PathBuf::from(dir));
            } else if a == "-h" || a == "--help" {
                print!("{USAGE}");
                process::exit(0);
            } else {
                return err(format!("fmu: unexpected argument `{a}`"));
            }
        }
        Ok(opts)
    }
}

#[derive(Debug, Default, PartialEq)]
struct TestOpts {
    rust: bool,
    python: bool,
    pytest_args: Vec<String>,
}

impl TestOpts {
    fn parse(args: &[String]) -> Result<Self> {
        let (mut rust_only, mut python_only) = (false, false);
        let mut pytest_args = Vec::new();
        let mut it = args.iter();
        while let Some(a) = it.next() {
            match a.as_str() {
                "--rust-only" => rust_only = true,
                "--python-only" => python_only = true,
                "--" => {
                    pytest_args.extend(it.by_ref().cloned());
                }
                "-h" | "--help" => {
                    print!("{USAGE}");
                    process::exit(0);
                }
                other => return err(format!("test: unexpected argument `{other}`")),
            }
        }
        if rust_only && python_only {
            return err("test: --rust-only and --python-only are mutually exclusive");
        }
        if rust_only && !pytest_args.is_empty() {
            return err("test: pytest arguments given together with --rust-only");
        }
        Ok(TestOpts {
            rust: !python_only,
            python: !rust_only,
            pytest_args,
        })
    }
}

// ---------------------------------------------------------------------------
// Host platform

/// How the host names its shared library and which FMI 2.0 platform folder it maps to.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Platform {
    /// FMI 2.0 `binaries/` sub-folder name.
    fmi_dir: &'static str,
    /// Shared-library file extension, without the dot.
    ext: &'static str,
    /// Prefix cargo puts on cdylib outputs (`lib` on Unix, empty on Windows).
    cargo_prefix: &'static str,
}

impl Platform {
    const LINUX64: Platform = Platform {
        fmi_dir: "linux64",
        ext: "so",
        cargo_prefix: "lib",
    };
    const DARWIN64: Platform = Platform {
        fmi_dir: "darwin64",
        ext: "dylib",
        cargo_prefix: "lib",
    };
    const WIN64: Platform = Platform {
        fmi_dir: "win64",
        ext: "dll",
        cargo_prefix: "",
    };
    const ALL: [Platform; 3] = [Platform::LINUX64, Platform::DARWIN64, Platform::WIN64];

    fn host() -> Result<Platform> {
        if cfg!(target_pointer_width = "64") {
            if cfg!(target_os = "linux") {
                return Ok(Platform::LINUX64);
            } else if cfg!(target_os = "macos") {
                return Ok(Platform::DARWIN64);
            } else if cfg!(target_os = "windows") {
                return Ok(Platform::WIN64);
            }
        }
        err(format!(
            "unsupported host {}-{} ({}-bit): FMI 2.0 binaries are only packaged for linux64, darwin64 and win64",
            env::consts::OS,
            env::consts::ARCH,
            usize::BITS
        ))
    }

    /// File name cargo gives the cdylib, e.g. `libballscrew.so` / `ballscrew.dll`.
    fn cargo_lib_name(&self) -> String {
        format!("{}{CRATE}.{}", self.cargo_prefix, self.ext)
    }

    /// File name inside the FMU, e.g. `BallScrew.so`.
    fn fmu_lib_name(&self, identifier: &str) -> String {
        format!("{identifier}.{}", self.ext)
    }

    /// Path inside the FMU archive, e.g. `binaries/linux64/BallScrew.so`.
    fn archive_path(&self, identifier: &str) -> String {
        format!(
            "binaries/{}/{}",
            self.fmi_dir,
            self.fmu_lib_name(identifier)
        )
    }
}

// ---------------------------------------------------------------------------
// Workspace tasks

struct Workspace {
    root: PathBuf,
    target: PathBuf,
    cargo: OsString,
}

impl Workspace {
    fn locate() -> Result<Self> {
        // xtask/Cargo.toml lives one level below the workspace root.
        let manifest_dir = Path::new(env!("CARGO_MANIFEST_DIR"));
        let root = manifest_dir
            .parent()
            .ok_or_else(|| Error("cannot locate workspace root".into()))?
            .to_path_buf();
        if !root.join("Cargo.toml").is_file() {
            return err(format!(
                "no Cargo.toml in workspace root {}",
                root.display()
            ));
        }
        let target = match env::var_os("CARGO_TARGET_DIR")
            .or_else(|| env::var_os("CARGO_BUILD_TARGET_DIR"))
        {
            Some(dir) => {
                let dir = PathBuf::from(dir);
                if dir.is_absolute() {
                    dir
                } else {
                    root.join(dir)
                }
            }
            None => root.join("target"),
        };
        let cargo = env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
        Ok(Workspace {
            root,
            target,
            cargo,
        })
    }

    fn cargo(&self) -> Command {
        let mut c = Command::new(&self.cargo);
        c.current_dir(&self.root);
        c
    }

    fn release_dir(&self) -> PathBuf {
        self.target.join("release")
    }

    fn fmu_path(&self, identifier: &str) -> PathBuf {
        self.target.join("fmu").join(format!("{identifier}.fmu"))
    }

    fn bin_path(&self) -> PathBuf {
        self.release_dir()
            .join(format!("{CRATE}{}", env::consts::EXE_SUFFIX))
    }

    fn venv_python(&self) -> PathBuf {
        let venv = self.root.join(VENV);
        if cfg!(windows) {
            venv.join("Scripts").join("python.exe")
        } else {
            venv.join("bin").join("python")
        }
    }

    /// `cargo build --release --lib -p ballscrew` (what `cargo xtask fmu` needs).
    fn build_lib(&self) -> Result<()> {
        step("building the FMU library (release)");
        run(self
            .cargo()
            .args(["build", "--release", "--lib", "-p", CRATE]))
    }

    /// `cargo build --release -p ballscrew`: the cdylib and the CLI binary.
    fn build_lib_and_bin(&self) -> Result<()> {
        step("building the FMU library and the CLI (release)");
        run(self.cargo().args(["build", "--release", "-p", CRATE]))
    }

    /// Write the model description, then zip target/fmu/<identifier>.fmu. Assumes the
    /// release cdylib has been built. Returns the FMU path.
    fn package_fmu(&self, identifier: &str, release_binaries: Option<&Path>) -> Result<PathBuf> {
        step(&format!("packaging the {identifier} FMU"));
        let host = Platform::host()?;

        let xml = ballscrew::fmi::model_description_xml_for(identifier)
            .ok_or_else(|| Error(format!("no model `{identifier}` in ballscrew::fmi::MODELS")))?;
        let html = ballscrew::fmi::documentation_html_for(identifier).expect("the model exists");
        check_model_description(&xml, identifier);
        self.sync_model_description(identifier, &xml)?;

        let lib = self.release_dir().join(host.cargo_lib_name());
        if !lib.is_file() {
            return err(format!(
                "{} not found: did `cargo build --release --lib -p {CRATE}` run?",
                lib.display()
            ));
        }
        let mut binaries = vec![(host.archive_path(identifier), lib)];
        if let Some(dir) = release_binaries {
            binaries.extend(collect_release_binaries(dir, host, identifier)?);
        }

        let fmu = self.fmu_path(identifier);
        write_fmu(&fmu, &xml, &html, &binaries)?;
        println!("wrote {}", fmu.display());
        for (inside, from) in &binaries {
            println!("  {inside}  <- {}", from.display());
        }
        Ok(fmu)
    }

    /// Every model's FMU into target/fmu/.
    fn package_all(&self) -> Result<Vec<PathBuf>> {
        ballscrew::fmi::MODELS
            .iter()
            .map(|e| self.package_fmu(e.identifier, None))
            .collect()
    }

    /// Keep the committed modelDescription/<identifier>.xml in step with the code.
    fn sync_model_description(&self, identifier: &str, xml: &str) -> Result<()> {
        let rel = format!("{MODEL_DESCRIPTION_DIR}/{identifier}.xml");
        let path = self.root.join(&rel);
        match fs::read_to_string(&path) {
            Ok(old) if old == xml => return Ok(()),
            Ok(_) => println!(
                "note: {rel} differed from the generated model description; \
                 overwritten (review and commit the change)"
            ),
            Err(_) => println!("note: writing new {rel}"),
        }
        if let Some(dir) = path.parent() {
            fs::create_dir_all(dir).context(|| format!("creating {}", dir.display()))?;
        }
        fs::write(&path, xml).context(|| format!("writing {}", path.display()))
    }

    /// `cargo xtask system`: all FMUs, then the rig through system_master.py (libcosim and
    /// fmpy), writing target/system/rig.csv and rig.svg.
    fn system(&self) -> Result<()> {
        self.ensure_venv()?;
        self.build_lib()?;
        self.package_all()?;
        let out = self.target.join("system");
        step(&format!("running {RIG_SSD} ({SYSTEM_MASTER_PY})"));
        run(Command::new(self.venv_python())
            .current_dir(&self.root)
            .arg(SYSTEM_MASTER_PY)
            .arg(RIG_SSD)
            .arg("--out")
            .arg(&out)
            .arg("--libcosim"))?;
        println!("\nwrote {0}/rig.csv and {0}/rig.svg", out.display());
        Ok(())
    }

    /// Run the CLI's default simulation summary. Never fails the caller.
    fn print_summary(&self) {
        step("default simulation summary (`ballscrew summary`)");
        let status = self
            .cargo()
            .args([
                "run",
                "--release",
                "--quiet",
                "--bin",
                CRATE,
                "--",
                "summary",
            ])
            .status();
        match status {
            Ok(s) if s.success() => {}
            Ok(s) => eprintln!(
                "warning: `ballscrew summary` failed ({}); the FMU was still packaged",
                describe(s)
            ),
            Err(e) => eprintln!(
                "warning: could not run `ballscrew summary`: {e}; the FMU was still packaged"
            ),
        }
    }

    fn test(&self, opts: &TestOpts) -> Result<()> {
        let started = Instant::now();
        if opts.python {
            self.ensure_venv()?;
        }
        self.build_lib_and_bin()?;
        // All three: the system tests run the ball screw next to the companions.
        let fmu = self.package_all()?.remove(0);

        if opts.rust {
            step("cargo test --workspace --release");
            run(self.cargo().args(["test", "--workspace", "--release"]))
                .map_err(|e| Error(format!("Rust tests failed: {e}")))?;
        }

        if opts.python {
            let bin = self.bin_path();
            if !bin.is_file() {
                return err(format!(
                    "CLI binary {} not found after the build",
                    bin.display()
                ));
            }
            step("pytest tests/python");
            let mut cmd = Command::new(self.venv_python());
            cmd.current_dir(&self.root)
                .args(["-m", "pytest", PYTHON_TESTS, "-q"])
                .args(&opts.pytest_args)
                .env("BALLSCREW_FMU", &fmu)
                .env("BALLSCREW_BIN", &bin);
            let status = status_of(&mut cmd)?;
            match status.code() {
                Some(0) => {}
                Some(5) => {
                    return err("pytest collected no tests (exit code 5): counted as a failure")
                }
                _ => return err(format!("Python tests failed: pytest {}", describe(status))),
            }
        }

        println!(
            "\nxtask: all requested test steps passed in {:.0} s",
            started.elapsed().as_secs_f64()
        );
        Ok(())
    }

    fn bench(&self, args: &[String]) -> Result<()> {
        let bench_args: &[String] = match args.split_first() {
            None => &[],
            Some((first, rest)) if first == "--" => rest,
            Some((first, _)) => {
                return err(format!(
                    "bench: unexpected argument `{first}` (pass cargo bench arguments after `--`)"
                ))
            }
        };
        step("cargo bench -p ballscrew");
        run(self.cargo().args(["bench", "-p", CRATE]).args(bench_args))?;

        let script = self.root.join(BENCH_FMU_PY);
        if script.is_file() {
            self.ensure_venv()?;
            self.build_lib_and_bin()?;
            let fmu = self.package_fmu(MODEL_IDENTIFIER, None)?;
            step(BENCH_FMU_PY);
            run(Command::new(self.venv_python())
                .current_dir(&self.root)
                .arg(&script)
                .env("BALLSCREW_FMU", &fmu)
                .env("BALLSCREW_BIN", self.bin_path()))?;
        }
        Ok(())
    }

    /// Create `.venv` if needed and install the pinned requirements unless the stamp
    /// says they are already installed.
    fn ensure_venv(&self) -> Result<()> {
        let venv = self.root.join(VENV);
        let python = self.venv_python();
        let requirements = self.root.join(REQUIREMENTS);
        let req_text =
            fs::read(&requirements).context(|| format!("reading {}", requirements.display()))?;

        // A venv left half-made (e.g. ensurepip missing) is rebuilt from scratch.
        let version = python_version(&python);
        if version.is_none() && venv.exists() {
            println!("note: {VENV} exists but its python does not run; recreating it");
            fs::remove_dir_all(&venv).context(|| format!("removing {}", venv.display()))?;
        }
        let version = match version {
            Some(v) => v,
            None => {
                step(&format!("creating Python virtual environment {VENV}"));
                let base = env::var_os("BALLSCREW_PYTHON")
                    .unwrap_or_else(|| if cfg!(windows) { "python" } else { "python3" }.into());
                let created = status_of(
                    Command::new(&base)
                        .current_dir(&self.root)
                        .args(["-m", "venv", VENV]),
                );
                if !matches!(created, Ok(s) if s.success()) {
                    let _ = fs::remove_dir_all(&venv);
                    return err(format!(
                        "`{} -m venv {VENV}` failed; on Debian/Ubuntu install the venv module with \
                         `apt-get install python3-venv` (set BALLSCREW_PYTHON to use another interpreter)",
                        base.to_string_lossy()
                    ));
                }
                python_version(&python).ok_or_else(|| {
                    Error(format!(
                        "{} does not run after creating {VENV}",
                        python.display()
                    ))
                })?
            }
        };

        let stamp_path = venv.join(VENV_STAMP);
        let stamp = format!(
            "requirements-fnv1a64={:016x}\npython={version}\n",
            fnv1a64(&req_text)
        );
        if fs::read_to_string(&stamp_path).ok().as_deref() == Some(stamp.as_str()) {
            println!("{VENV} is up to date with {REQUIREMENTS}");
            return Ok(());
        }

        step(&format!("installing {REQUIREMENTS} into {VENV}"));
        let t = Instant::now();
        let _ = fs::remove_file(&stamp_path);
        run(Command::new(&python)
            .current_dir(&self.root)
            .args([
                "-m",
                "pip",
                "install",
                "--disable-pip-version-check",
                "--no-input",
                "--progress-bar",
                "off",
                "-q",
                "-r",
            ])
            .arg(&requirements))
        .map_err(|e| Error(format!("installing the Python requirements failed: {e}")))?;
        fs::write(&stamp_path, stamp).context(|| format!("writing {}", stamp_path.display()))?;
        println!(
            "installed Python requirements in {:.0} s",
            t.elapsed().as_secs_f64()
        );
        Ok(())
    }
}

/// The interpreter's version string, or None if it does not exist or does not run.
fn python_version(python: &Path) -> Option<String> {
    if !python.is_file() {
        return None;
    }
    let out = Command::new(python)
        .args([
            "-c",
            "import sys; print(sys.version.split()[0], sys.executable)",
        ])
        .output()
        .ok()?;
    if !out.status.success() {
        return None;
    }
    Some(String::from_utf8_lossy(&out.stdout).trim().to_string())
}

/// Warn (without failing) when the XML does not look like an FMI 2.0 CS description of
/// `identifier`.
fn check_model_description(xml: &str, identifier: &str) {
    let id = format!("modelIdentifier=\"{identifier}\"");
    let id_sq = format!("modelIdentifier='{identifier}'");
    if !xml.contains(&id) && !xml.contains(&id_sq) {
        eprintln!(
            "warning: model description does not contain {id}: importers will not find \
             binaries/<platform>/{identifier}.<ext>"
        );
    }
    if !xml.contains("<CoSimulation") {
        eprintln!("warning: model description has no <CoSimulation> element");
    }
}

/// Binaries for the other platforms from `--release-binaries DIR`.
fn collect_release_binaries(
    dir: &Path,
    host: Platform,
    identifier: &str,
) -> Result<Vec<(String, PathBuf)>> {
    if !dir.is_dir() {
        return err(format!(
            "--release-binaries: {} is not a directory",
            dir.display()
        ));
    }
    let mut found = Vec::new();
    for p in Platform::ALL {
        let candidate = dir.join(p.fmi_dir).join(p.fmu_lib_name(identifier));
        if !candidate.is_file() {
            continue;
        }
        if p == host {
            println!(
                "note: ignoring {} (the binary built on this host is packaged instead)",
                candidate.display()
            );
            continue;
        }
        found.push((p.archive_path(identifier), candidate));
    }
    if found.is_empty() {
        eprintln!(
            "warning: --release-binaries {}: no win64/{identifier}.dll, darwin64/{identifier}.dylib \
             or linux64/{identifier}.so for another platform found",
            dir.display()
        );
    }
    Ok(found)
}

/// Zip the FMU: written to a temporary file first and renamed into place, so a
/// failed run never leaves a truncated FMU behind.
fn write_fmu(fmu: &Path, xml: &str, html: &str, binaries: &[(String, PathBuf)]) -> Result<()> {
    use zip::write::SimpleFileOptions;
    use zip::CompressionMethod;

    let dir = fmu.parent().expect("FMU path has a parent");
    fs::create_dir_all(dir).context(|| format!("creating {}", dir.display()))?;
    let tmp = fmu.with_extension("fmu.partial");
    let file = fs::File::create(&tmp).context(|| format!("creating {}", tmp.display()))?;

    let result = (|| -> Result<()> {
        let mut zip = zip::ZipWriter::new(file);
        let text = SimpleFileOptions::default()
            .compression_method(CompressionMethod::Deflated)
            .unix_permissions(0o644);
        let exe = text.unix_permissions(0o755);

        let ctx = |what: &str| format!("writing {what} into {}", tmp.display());
        zip.start_file("modelDescription.xml", text)
            .context(|| ctx("modelDescription.xml"))?;
        zip.write_all(xml.as_bytes())
            .context(|| ctx("modelDescription.xml"))?;
        for (inside, from) in binaries {
            let bytes = fs::read(from).context(|| format!("reading {}", from.display()))?;
            zip.start_file(inside.as_str(), exe)
                .context(|| ctx(inside))?;
            zip.write_all(&bytes).context(|| ctx(inside))?;
        }
        zip.start_file("documentation/index.html", text)
            .context(|| ctx("documentation/index.html"))?;
        zip.write_all(html.as_bytes())
            .context(|| ctx("documentation/index.html"))?;
        zip.finish()
            .context(|| format!("finishing {}", tmp.display()))?;
        Ok(())
    })();

    if let Err(e) = result {
        let _ = fs::remove_file(&tmp);
        return Err(e);
    }
    fs::rename(&tmp, fmu).context(|| format!("moving {} to {}", tmp.display(), fmu.display()))
}

/// 64-bit FNV-1a: a small, dependency-free content hash for the venv stamp.
fn fnv1a64(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

// ---------------------------------------------------------------------------
// Process helpers

fn step(what: &str) {
    println!("\n==> {what}");
    let _ = std::io::stdout().flush();
}

fn render(cmd: &Command) -> String {
    let mut s = cmd.get_program().to_string_lossy().into_owned();
    for a in cmd.get_args() {
        s.push(' ');
        s.push_str(&a.to_string_lossy());
    }
    s
}

fn describe(status: ExitStatus) -> String {
    match status.code() {
        Some(c) => format!("exited with code {c}"),
        None => format!("was terminated ({status})"),
    }
}

fn status_of(cmd: &mut Command) -> Result<ExitStatus> {
    let _ = std::io::stdout().flush();
    cmd.status()
        .context(|| format!("could not start `{}`", render(cmd)))
}

fn run(cmd: &mut Command) -> Result<()> {
    let status = status_of(cmd)?;
    if status.success() {
        Ok(())
    } else {
        err(format!("`{}` {}", render(cmd), describe(status)))
    }
}

// ---------------------------------------------------------------------------

#[cfg(test)]
mod tests {
    use super::*;

    fn s(v: &[&str]) -> Vec<String> {
        v.iter().map(|x| x.to_string()).collect()
    }

    #[test]
    fn parses_fmu_options() {
        assert_eq!(FmuOpts::parse(&[]).unwrap(), FmuOpts::default());
        let o = FmuOpts::parse(&s(&["--release-binaries", "dist"])).unwrap();
        assert_eq!(o.release_binaries, Some(PathBuf::from("dist")));
        let o = FmuOpts::parse(&s(&["--release-binaries=dist"])).unwrap();
        assert_eq!(o.release_binaries, Some(PathBuf::from("dist")));
        assert!(FmuOpts::parse(&s(&["--release-binaries"])).is_err());
        assert!(FmuOpts::parse(&s(&["--bogus"])).is_err());
        assert!(FmuOpts::parse(&s(&["--all"])).unwrap().all);
    }

    #[test]
    fn parses_test_options() {
        let all = TestOpts::parse(&[]).unwrap();
        assert!(all.rust && all.python && all.pytest_args.is_empty());
        let r = TestOpts::parse(&s(&["--rust-only"])).unwrap();
        assert!(r.rust && !r.python);
        let p = TestOpts::parse(&s(&["--python-only", "--", "-k", "env"])).unwrap();
        assert!(!p.rust && p.python);
        assert_eq!(p.pytest_args, s(&["-k", "env"]));
        assert!(TestOpts::parse(&s(&["--rust-only", "--python-only"])).is_err());
        assert!(TestOpts::parse(&s(&["--nope"])).is_err());
    }

    #[test]
    fn platform_names() {
        assert_eq!(Platform::LINUX64.cargo_lib_name(), "libballscrew.so");
        assert_eq!(Platform::DARWIN64.cargo_lib_name(), "libballscrew.dylib");
        assert_eq!(Platform::WIN64.cargo_lib_name(), "ballscrew.dll");
        assert_eq!(
            Platform::LINUX64.archive_path("BallScrew"),
            "binaries/linux64/BallScrew.so"
        );
        assert_eq!(
            Platform::DARWIN64.archive_path("BallScrew"),
            "binaries/darwin64/BallScrew.dylib"
        );
        assert_eq!(
            Platform::WIN64.archive_path("BallScrew"),
            "binaries/win64/BallScrew.dll"
        );
        let host = Platform::host().unwrap();
        assert_eq!(
            host.cargo_lib_name(),
            format!(
                "{}{CRATE}{}",
                env::consts::DLL_PREFIX,
                env::consts::DLL_SUFFIX
            )
        );
    }

    #[test]
    fn fnv_known_values() {
        assert_eq!(fnv1a64(b""), 0xcbf2_9ce4_8422_2325);
        assert_eq!(fnv1a64(b"a"), 0xaf63_dc4c_8601_ec8c);
    }

    #[test]
    fn release_binaries_and_zip_layout() {
        let dir = env::temp_dir().join(format!("xtask-test-{}", process::id()));
        let _ = fs::remove_dir_all(&dir);
        let host = Platform::host().unwrap();
        for p in Platform::ALL {
            fs::create_dir_all(dir.join(p.fmi_dir)).unwrap();
            fs::write(
                dir.join(p.fmi_dir).join(p.fmu_lib_name("BallScrew")),
                p.fmi_dir,
            )
            .unwrap();
        }
        let extra = collect_release_binaries(&dir, host, "BallScrew").unwrap();
        assert_eq!(extra.len(), 2);
        assert!(extra
            .iter()
            .all(|(inside, _)| *inside != host.archive_path("BallScrew")));

        let fmu = dir.join("out").join("BallScrew.fmu");
        write_fmu(&fmu, "<fmiModelDescription/>", "<html></html>", &extra).unwrap();
        let mut archive = zip::ZipArchive::new(fs::File::open(&fmu).unwrap()).unwrap();
        let mut names: Vec<String> = archive
            .file_names()
            .map(|n| n.unwrap().into_owned())
            .collect();
        names.sort();
        let mut expected = vec![
            "documentation/index.html".to_string(),
            "modelDescription.xml".to_string(),
        ];
        expected.extend(extra.iter().map(|(i, _)| i.clone()));
        expected.sort();
        assert_eq!(names, expected);
        let md = archive.by_name("modelDescription.xml").unwrap();
        assert_eq!(md.compression(), zip::CompressionMethod::Deflated);
        drop(md);
        assert!(!fmu.with_extension("fmu.partial").exists());
        fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn missing_release_binaries_dir_is_an_error() {
        let host = Platform::host().unwrap();
        assert!(
            collect_release_binaries(Path::new("/definitely/not/here"), host, "BallScrew").is_err()
        );
    }
}
