//! The composite tasks: the test suite, the rig, the benches and the summary.

use crate::ssp;
use crate::sysdeps;
use crate::util::{describe, err, run, status_of, step, Error, Result};
use crate::workspace::Workspace;
use crate::{
    TestOpts, BENCH_FMU_PY, CRATE, FEED_MASTER_PY, FEED_SSD, MODEL_IDENTIFIER, PYTHON_TESTS,
    RIG_SSD, SYSTEM_MASTER_PY,
};
use std::process::Command;
use std::time::Instant;

/// The `examples/` programs for users of each crate they call (package, example).
const USER_EXAMPLES: [(&str, &str); 3] = [
    ("ballscrew-physics", "forced_run"),
    ("ballscrew-analysis", "find_orbit"),
    ("ballscrew", "feed_drive_statics"),
];

impl Workspace {
    /// `cargo xtask system`: all FMUs, then the rig through system_master.py (libcosim and
    /// fmpy), writing target/system/rig.csv and rig.svg.
    pub(crate) fn system(&self) -> Result<()> {
        let mut needs = vec![&sysdeps::BINUTILS, &sysdeps::LIBTBB];
        if !self.venv_runs() {
            needs.push(&sysdeps::PYTHON_VENV);
        }
        sysdeps::ensure(&needs)?;
        self.ensure_venv()?;
        self.build_lib()?;
        self.package_all()?;
        let out = self.target.join("system");
        step(&format!(
            "packaging {RIG_SSD} and {FEED_SSD} with their FMUs"
        ));
        let [package, feed_package] = ssp::write_system_ssps(
            &self.root.join(RIG_SSD),
            &self.root.join(FEED_SSD),
            &self.target,
        )
        .map_err(Error)?;
        step(&format!("running {RIG_SSD} ({SYSTEM_MASTER_PY})"));
        run(Command::new(self.venv_python())
            .current_dir(&self.root)
            .arg(SYSTEM_MASTER_PY)
            .arg(RIG_SSD)
            .arg("--out")
            .arg(&out)
            .arg("--libcosim")
            .arg("--ssp")
            .arg(&package))?;
        step(&format!("running {FEED_SSD} ({FEED_MASTER_PY})"));
        run(Command::new(self.venv_python())
            .current_dir(&self.root)
            .arg(FEED_MASTER_PY)
            .arg(FEED_SSD)
            .arg("--ssp")
            .arg(&feed_package)
            .arg("--out")
            .arg(&out))?;
        println!(
            "\nwrote {0}/rig.csv, {0}/rig.svg, {0}/feed_drive.csv and {0}/feed_drive.svg",
            out.display()
        );
        Ok(())
    }

    /// Run the CLI's default simulation summary. Never fails the caller.
    pub(crate) fn print_summary(&self) {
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

    /// The style checks: rustfmt, clippy on every target with warnings as errors, and the
    /// library crates' documentation (broken links, missing docs) with warnings as errors.
    pub(crate) fn check_style(&self) -> Result<()> {
        step("cargo fmt --all --check");
        run(self.cargo().args(["fmt", "--all", "--check"])).map_err(|e| {
            Error(format!(
                "formatting differs from rustfmt (run `cargo fmt --all`): {e}"
            ))
        })?;
        step("cargo clippy --workspace --all-targets -- -D warnings");
        run(self.cargo().args([
            "clippy",
            "--workspace",
            "--all-targets",
            "--",
            "-D",
            "warnings",
        ]))
        .map_err(|e| Error(format!("clippy found problems: {e}")))?;
        step("cargo doc --no-deps --workspace --exclude xtask (RUSTDOCFLAGS=-D warnings)");
        run(self.cargo().env("RUSTDOCFLAGS", "-D warnings").args([
            "doc",
            "--no-deps",
            "--workspace",
            "--exclude",
            "xtask",
        ]))
        .map_err(|e| Error(format!("the documentation has warnings: {e}")))
    }

    pub(crate) fn test(&self, opts: &TestOpts) -> Result<()> {
        let started = Instant::now();
        self.check_descriptions()?;
        let mut needs = vec![&sysdeps::BINUTILS];
        if opts.python {
            needs.push(&sysdeps::LIBTBB);
            if !self.venv_runs() {
                needs.push(&sysdeps::PYTHON_VENV);
            }
        }
        sysdeps::ensure(&needs)?;
        if opts.rust {
            self.check_style()?;
        }
        if opts.python {
            self.ensure_venv()?;
        }
        self.build_lib()?;
        self.build_lib_and_bin()?;
        // All three: the system tests run the ball screw next to the companions.
        let fmu = self.package_all()?.remove(0);
        // The systems' .ssp packages, for the Ecos and libcosim tests of the packages.
        ssp::write_system_ssps(
            &self.root.join(RIG_SSD),
            &self.root.join(FEED_SSD),
            &self.target,
        )
        .map_err(Error)?;
        // The FMI cross-check folders, which tests/python/test_crosscheck.py validates.
        self.write_crosscheck(&fmu)?;

        if opts.rust {
            // The wheel's crate has no Rust tests and is built by maturin (install_wheel).
            step("cargo test --workspace --release --exclude ballscrew-python");
            run(self.cargo().args([
                "test",
                "--workspace",
                "--release",
                "--exclude",
                "ballscrew-python",
            ]))
            .map_err(|e| Error(format!("Rust tests failed: {e}")))?;
            // The programs for users of the library: each checks what it prints and exits
            // non-zero when that is wrong.
            for (package, example) in USER_EXAMPLES {
                step(&format!(
                    "cargo run --release -p {package} --example {example}"
                ));
                run(self.cargo().args([
                    "run",
                    "--release",
                    "-q",
                    "-p",
                    package,
                    "--example",
                    example,
                ]))
                .map_err(|e| Error(format!("example {example} failed: {e}")))?;
            }
        }

        if opts.python {
            let bin = self.bin_path();
            if !bin.is_file() {
                return err(format!(
                    "CLI binary {} not found after the build",
                    bin.display()
                ));
            }
            // The bindings' wheel, which tests/python/test_wheel_*.py import as `ballscrew`.
            self.install_wheel()?;
            step("pytest tests/python");
            let mut cmd = Command::new(self.venv_python());
            cmd.current_dir(&self.root)
                .args(["-m", "pytest", PYTHON_TESTS, "-q"])
                .args(&opts.pytest_args)
                .env("BALLSCREW_FMU", &fmu)
                .env("BALLSCREW_BIN", &bin)
                .env("BALLSCREW_CROSSCHECK", self.crosscheck_root());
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

    pub(crate) fn bench(&self, args: &[String]) -> Result<()> {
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
            self.build_lib()?;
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
}
