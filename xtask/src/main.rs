//! Build, packaging and test automation for the `ballscrew` workspace.
//!
//! ```text
//! cargo xtask fmu   [--all] [--release-binaries DIR]   build the cdylib and package target/fmu/BallScrew.fmu
//!                                                    (--all: also Shaker.fmu and Controller.fmu)
//! cargo xtask test  [--rust-only|--python-only] [-- PYTEST_ARGS...]
//! cargo xtask system                              package the rig and the feed drive as target/system/
//!                                                    {shaker_rig,feed_drive}.ssp, run them, write
//!                                                    target/system/{rig,feed_drive}.{csv,svg}
//! cargo xtask bench [-- CARGO_BENCH_ARGS...]
//! cargo xtask crosscheck                          target/crosscheck/fmus/2.0/{cs,me}/… (FMI cross-check layout)
//! cargo xtask figures [-- FIGURES_ARGS...]   regenerate docs/figures/ and docs/paper-comparison.md
//! cargo xtask fuzz [--seconds N] [TARGET...]  run the cargo-fuzz targets of fuzz/ (nightly)
//! cargo xtask memcheck                        an fmpy session of every FMU under valgrind
//! cargo xtask wheel                           the Python wheel target/wheels/ballscrew-*-cp39-abi3-*.whl
//! ```
//!
//! `cargo xtask` is an alias (see `.cargo/config.toml`) for
//! `cargo run --quiet --package xtask --`.

mod crosscheck;
mod descriptions;
mod fmi3;
mod fuzz;
mod memcheck;
mod package;
mod ssp;
mod sysdeps;
mod tasks;
mod util;
mod venv;
mod wheel;
mod workspace;

use std::env;
use std::path::PathBuf;
use std::process;
use std::time::Instant;
use util::{err, run, Result};
use workspace::Workspace;

/// FMI `modelIdentifier`: names the binary inside the FMU and the committed XML.
pub(crate) const MODEL_IDENTIFIER: &str = "BallScrew";
/// Cargo package and library name of the top-level crate (the library and the command).
pub(crate) const CRATE: &str = "ballscrew";
/// The package of the FMUs' shared library (crates/fmus) and its library's name.
pub(crate) const FMU_CRATE: &str = "ballscrew-fmus";
/// The library name of [`FMU_CRATE`]: cargo's file name of the cdylib is made from it.
pub(crate) const FMU_LIB: &str = "ballscrew_fmus";
/// Folder of the committed copies of the shipped model descriptions (<Identifier>.xml),
/// relative to the workspace root.
pub(crate) const MODEL_DESCRIPTION_DIR: &str = "modelDescription";
/// The shaker rig's SSP system structure, relative to the workspace root.
pub(crate) const RIG_SSD: &str = "systems/shaker_rig.ssd";
/// The feed drive's SSP system structure, relative to the workspace root.
pub(crate) const FEED_SSD: &str = "systems/feed_drive.ssd";
/// The feed drive's run in the three masters, relative to the workspace root.
pub(crate) const FEED_MASTER_PY: &str = "tools/feed_drive_master.py";
/// The Python co-simulation master, relative to the workspace root.
pub(crate) const SYSTEM_MASTER_PY: &str = "tools/system_master.py";
/// Python test requirements, relative to the workspace root.
pub(crate) const REQUIREMENTS: &str = "tests/python/requirements.txt";
/// Python test directory, relative to the workspace root.
pub(crate) const PYTHON_TESTS: &str = "tests/python";
/// Optional FMU benchmark script, relative to the workspace root.
pub(crate) const BENCH_FMU_PY: &str = "tools/bench_fmu.py";
/// Virtual environment directory, relative to the workspace root.
pub(crate) const VENV: &str = ".venv";
/// Stamp file inside the venv recording what was installed.
pub(crate) const VENV_STAMP: &str = ".ballscrew-requirements.stamp";

const USAGE: &str = "\
usage: cargo xtask <command> [options]

commands:
  fmu   [--all] [--update-descriptions] [--release-binaries DIR]
        Build the FMUs' shared library (release, without the command's crates; stripped
        copy in target/fmu/lib/, debug info kept in target/fmu/debug/), write the generated
        description to target/fmu/modelDescription/BallScrew.xml and package
        target/fmu/BallScrew.fmu, then print a default simulation summary.
        With --all, also package Shaker.fmu and Controller.fmu (the same shared library,
        which picks the model by GUID).
        With --update-descriptions, first rewrite the committed modelDescription/*.xml
        from the code (the only command that changes them; review and commit the diff).
        With DIR, also ship the libraries built on the other platforms: DIR/<tuple>/ for
        each FMI 3.0 platform tuple (x86_64-windows, x86_64-darwin, aarch64-darwin,
        x86_64-linux, aarch64-linux) holding the library as cargo names it
        (ballscrew_fmus.dll, libballscrew_fmus.dylib, libballscrew_fmus.so) or as <Identifier>.<ext>;
        the FMI 3.0 FMUs get every tuple, the FMI 2.0 FMUs win64, darwin64 (x86_64) and
        linux64 (FMI 2.0 has no aarch64 names). DIR/win64/BallScrew.dll and the like are
        read as well.
        --all also packages the rig and the feed drive as target/system/shaker_rig.ssp
        and target/system/feed_drive.ssp.
  test  [--rust-only | --python-only] [-- PYTEST_ARGS...]
        Fail, showing the diff, if modelDescription/*.xml differs from the code; set up
        .venv from tests/python/requirements.txt, build and package all FMUs, run
        `cargo test --workspace --release` (but python/), build the Python wheel and
        install it into .venv, then pytest on tests/python.
  system
        Package all FMUs and the rig as target/system/shaker_rig.ssp (SystemStructure.ssd
        and resources/*.fmu), run the shaker rig (systems/shaker_rig.ssd) in libcosim and in
        the fmpy master, and the .ssp in libcosim and Ecos; write target/system/rig.csv and
        target/system/rig.svg (force amplitude and the screw's axial response over time).
        The same for the feed drive (systems/feed_drive.ssd, a 20 mm move: FeedAxisController,
        ServoMotor, BallScrewDrive): target/system/feed_drive.ssp, run in the fmpy master,
        libcosim and Ecos (tools/feed_drive_master.py), target/system/feed_drive.{csv,svg}.
  bench [-- CARGO_BENCH_ARGS...]
        Run `cargo bench -p ballscrew`, then tools/bench_fmu.py if it exists.
  figures [-- FIGURES_ARGS...]
        Regenerate docs/figures/ and docs/paper-comparison.md (`ballscrew figures`;
        about 10-15 min at the default resolution, `-- --full` for full resolution).
  crosscheck
        Package BallScrew.fmu and write target/crosscheck/fmus/2.0/{cs,me}/linux64/ballscrew/
        <version>/BallScrew/ (FMU, _ref.csv from the library, _in.csv, _ref.opt, ReadMe.md)
        in the layout of the FMI cross-check repositories.
  fuzz  [--seconds N] [TARGET...]
        Build the cargo-fuzz targets of fuzz/ (nightly toolchain, cargo-fuzz) and run each
        (deserialize_state, frf_csv, fmi_calls, fmi_me_calls, fmi3_calls; or those named)
        for N seconds (default 60) from its seed corpus fuzz/corpus/<target>/; fail on a
        crash, a hang or a leak.
  memcheck
        Package all FMUs and run tools/memcheck_session.py (fmpy) on them under valgrind
        memcheck; fail on an invalid access or a definite leak in the FMUs' library.
  wheel
        Build the Python wheel of the bindings (python/, PyO3 with abi3: one wheel for
        CPython 3.9+) with the venv's pinned maturin:
        target/wheels/ballscrew-<version>-cp39-abi3-<platform>.whl. `cargo xtask test`
        builds it and installs it into .venv.
  help  Show this message.
";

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
            sysdeps::ensure(&[&sysdeps::BINUTILS])?;
            if opts.update_descriptions {
                ws.update_descriptions()?;
            }
            ws.build_lib()?;
            let ids: Vec<&str> = if opts.all {
                ballscrew::fmus::MODELS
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
            // The FMI 3.0 FMUs of all three models, from the same library.
            fmus.extend(ws.package_fmi3_all(opts.release_binaries.as_deref())?);
            if opts.all {
                // With every FMU fresh, the systems' packages too (the system tests run them).
                ssp::write_system_ssps(&ws.root.join(RIG_SSD), &ws.root.join(FEED_SSD), &ws.target)
                    .map_err(util::Error)?;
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
        "crosscheck" => {
            crosscheck::parse(rest)?;
            ws.crosscheck()
        }
        "fuzz" => ws.fuzz(&fuzz::FuzzOpts::parse(rest)?),
        "memcheck" => match rest.first() {
            Some(a) => err(format!("memcheck: unexpected argument `{a}`")),
            None => ws.memcheck(),
        },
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
        "wheel" => match rest.first() {
            Some(a) => err(format!("wheel: unexpected argument `{a}`")),
            None => {
                let wheel = ws.wheel()?;
                println!("\nwheel ready: {}", wheel.display());
                Ok(())
            }
        },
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
pub(crate) struct FmuOpts {
    release_binaries: Option<PathBuf>,
    all: bool,
    update_descriptions: bool,
}

impl FmuOpts {
    fn parse(args: &[String]) -> Result<Self> {
        let mut opts = FmuOpts::default();
        let mut it = args.iter();
        while let Some(a) = it.next() {
            if a == "--all" {
                opts.all = true;
            } else if a == "--update-descriptions" {
                opts.update_descriptions = true;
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
pub(crate) struct TestOpts {
    pub(crate) rust: bool,
    pub(crate) python: bool,
    pub(crate) pytest_args: Vec<String>,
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::package::{collect_release_binaries, write_fmu};
    use crate::util::fnv1a64;
    use crate::workspace::Platform;
    use std::fs;
    use std::path::Path;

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
        assert!(
            FmuOpts::parse(&s(&["--update-descriptions"]))
                .unwrap()
                .update_descriptions
        );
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
        assert_eq!(Platform::LINUX64.cargo_lib_name(), "libballscrew_fmus.so");
        assert_eq!(
            Platform::DARWIN64.cargo_lib_name(),
            "libballscrew_fmus.dylib"
        );
        assert_eq!(Platform::WIN64.cargo_lib_name(), "ballscrew_fmus.dll");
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
                "{}{FMU_LIB}{}",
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
        for p in [Platform::LINUX64, Platform::DARWIN64, Platform::WIN64] {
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
    fn release_merge_puts_every_platform_in_both_versions() {
        use crate::package::{collect_release_binaries3, RELEASE_PLATFORMS};
        let dir = env::temp_dir().join(format!("xtask-merge-{}", process::id()));
        let _ = fs::remove_dir_all(&dir);
        // One library as cargo names it per platform tuple (placeholders here).
        for (tuple, platform, _) in RELEASE_PLATFORMS {
            fs::create_dir_all(dir.join(tuple)).unwrap();
            fs::write(dir.join(tuple).join(platform.cargo_lib_name()), tuple).unwrap();
        }
        let host = Platform::host().unwrap();
        let fmi2 = collect_release_binaries(&dir, host, "Shaker").unwrap();
        let mut inside2: Vec<&str> = fmi2.iter().map(|(i, _)| i.as_str()).collect();
        inside2.push("binaries/linux64/Shaker.so");
        inside2.sort();
        assert_eq!(
            inside2,
            [
                "binaries/darwin64/Shaker.dylib",
                "binaries/linux64/Shaker.so",
                "binaries/win64/Shaker.dll"
            ]
        );
        // darwin64 is the x86_64 library.
        let darwin = &fmi2.iter().find(|(i, _)| i.contains("darwin64")).unwrap().1;
        assert_eq!(fs::read_to_string(darwin).unwrap(), "x86_64-darwin");
        let fmi3 = collect_release_binaries3(&dir, "x86_64-linux", "Shaker").unwrap();
        let mut inside3: Vec<&str> = fmi3.iter().map(|(i, _)| i.as_str()).collect();
        inside3.sort();
        assert_eq!(
            inside3,
            [
                "binaries/aarch64-darwin/Shaker.dylib",
                "binaries/aarch64-linux/Shaker.so",
                "binaries/x86_64-darwin/Shaker.dylib",
                "binaries/x86_64-windows/Shaker.dll"
            ]
        );
        for (inside, from) in &fmi3 {
            let tuple = inside.split('/').nth(1).unwrap();
            assert_eq!(fs::read_to_string(from).unwrap(), tuple);
        }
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
