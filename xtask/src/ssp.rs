//! An SSP 1.0 package (`.ssp`) from a system structure description (`.ssd`).
//!
//! The package is a zip archive with the description as `SystemStructure.ssd` at its root
//! and every FMU a component references under `resources/`; each component's `source` is
//! rewritten to `resources/<file name>`, the form that Ecos, OMSimulator and libcosim open
//! directly. Sources in the `.ssd` are resolved against the `.ssd`'s own folder (the SSP rule
//! for relative references), so the committed `systems/shaker_rig.ssd` keeps pointing at
//! `../target/fmu/*.fmu` and runs in place.
//!
//! The description is rewritten event by event with quick-xml: only the `source` attribute
//! of `Component` elements changes; comments, layout and every other attribute pass through
//! byte for byte.

use std::collections::BTreeMap;
use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};

use quick_xml::events::attributes::Attribute;
use quick_xml::events::{BytesStart, BytesText, Event};
use quick_xml::{Reader, Writer};

/// Name of the system structure description inside an `.ssp`.
pub const SSD_IN_SSP: &str = "SystemStructure.ssd";
/// Folder of the FMUs inside an `.ssp`.
pub const RESOURCES: &str = "resources";

/// The rig's package, relative to the target directory.
pub const RIG_SSP: &str = "system/shaker_rig.ssp";
/// The feed drive's package, relative to the target directory.
pub const FEED_SSP: &str = "system/feed_drive.ssp";

/// Packages the shaker rig (`rig`, packaged as [`RIG_SSP`]) and the feed drive (`feed`, as
/// [`FEED_SSP`]) under `target`; returns the two packages' paths in that order.
pub fn write_system_ssps(rig: &Path, feed: &Path, target: &Path) -> Result<[PathBuf; 2], String> {
    Ok([
        write_system_ssp(rig, target, RIG_SSP)?,
        write_system_ssp(feed, target, FEED_SSP)?,
    ])
}

/// Packages `ssd` as `<target>/<package>` and says so; returns its path.
pub fn write_system_ssp(ssd: &Path, target: &Path, package: &str) -> Result<PathBuf, String> {
    let out = target.join(package);
    let package = write_ssp(ssd, &out)?;
    println!("wrote {}", out.display());
    for (name, from) in &package.resources {
        println!("  {RESOURCES}/{name}  <- {}", from.display());
    }
    Ok(out)
}

/// Result of [`write_ssp`]: what went into the package.
#[derive(Debug)]
pub struct Package {
    /// (name inside the package, file it was copied from), in name order.
    pub resources: Vec<(String, PathBuf)>,
}

/// Packages `ssd` (with the FMUs it references) into the `.ssp` at `out`. Written to a
/// temporary file first and renamed into place, so a failed run leaves no truncated package.
pub fn write_ssp(ssd: &Path, out: &Path) -> Result<Package, String> {
    let text = fs::read_to_string(ssd).map_err(|e| format!("reading {}: {e}", ssd.display()))?;
    let base = ssd
        .parent()
        .map(Path::to_path_buf)
        .unwrap_or_else(|| PathBuf::from("."));
    let note = format!(
        " Packaged by `cargo xtask system` from {}: the components' sources point into {RESOURCES}/. ",
        ssd.file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default()
    );
    let (packaged, resources) =
        rewrite_sources(&text, &base, &note).map_err(|e| format!("{}: {e}", ssd.display()))?;

    let dir = out.parent().unwrap_or_else(|| Path::new("."));
    fs::create_dir_all(dir).map_err(|e| format!("creating {}: {e}", dir.display()))?;
    let tmp = out.with_extension("ssp.partial");
    let result = write_zip(&tmp, &packaged, &resources);
    if let Err(e) = result {
        let _ = fs::remove_file(&tmp);
        return Err(e);
    }
    fs::rename(&tmp, out)
        .map_err(|e| format!("moving {} to {}: {e}", tmp.display(), out.display()))?;
    Ok(Package {
        resources: resources.into_iter().collect(),
    })
}

/// Rewrites every `Component`'s `source` to `resources/<file name>` and inserts `note` as a
/// comment after the XML declaration. Returns the new text and the resources (name inside
/// the package -> file on disk, resolved against `base`). Errors: unreadable XML, a source
/// that is a URI rather than a path or not an .fmu, a missing FMU, two different FMUs with
/// one file name.
fn rewrite_sources(
    ssd: &str,
    base: &Path,
    note: &str,
) -> Result<(String, BTreeMap<String, PathBuf>), String> {
    let mut reader = Reader::from_str(ssd);
    let mut writer = Writer::new(Vec::with_capacity(ssd.len() + 256));
    let mut resources: BTreeMap<String, PathBuf> = BTreeMap::new();
    let mut components = 0usize;
    loop {
        let pos = reader.buffer_position();
        let event = reader
            .read_event()
            .map_err(|e| format!("XML error at byte {pos}: {e}"))?;
        let w = |r: std::io::Result<()>| r.map_err(|e| format!("writing XML: {e}"));
        match event {
            Event::Eof => break,
            Event::Decl(d) => {
                w(writer.write_event(Event::Decl(d)))?;
                w(writer.write_event(Event::Text(BytesText::from_escaped("\n"))))?;
                w(writer.write_event(Event::Comment(BytesText::from_escaped(note))))?;
            }
            Event::Start(e) if e.local_name().as_ref() == b"Component" => {
                components += 1;
                let e = relocate(&e, base, &mut resources)?;
                w(writer.write_event(Event::Start(e)))?;
            }
            Event::Empty(e) if e.local_name().as_ref() == b"Component" => {
                components += 1;
                let e = relocate(&e, base, &mut resources)?;
                w(writer.write_event(Event::Empty(e)))?;
            }
            other => w(writer.write_event(other))?,
        }
    }
    if components == 0 {
        return Err("no Component element: not a system structure description".into());
    }
    let text = String::from_utf8(writer.into_inner()).map_err(|e| format!("not UTF-8: {e}"))?;
    Ok((text, resources))
}

/// A copy of the `Component` start tag `e` with `source` pointing into `resources/`.
fn relocate(
    e: &BytesStart<'_>,
    base: &Path,
    resources: &mut BTreeMap<String, PathBuf>,
) -> Result<BytesStart<'static>, String> {
    let mut out = e.to_owned();
    out.clear_attributes();
    let mut source = None;
    for attr in e.attributes() {
        let attr = attr.map_err(|e| format!("bad attribute in a Component: {e}"))?;
        if attr.key.as_ref() == b"source" {
            let value = attr
                .unescape_value()
                .map_err(|e| format!("bad source attribute: {e}"))?
                .into_owned();
            let inside = add_resource(&value, base, resources)?;
            out.push_attribute(("source", inside.as_str()));
            source = Some(value);
        } else {
            out.push_attribute(Attribute {
                key: attr.key,
                value: attr.value.clone(),
            });
        }
    }
    if source.is_none() {
        return Err("a Component has no source attribute".into());
    }
    Ok(out)
}

/// Registers the FMU `source` (a path relative to `base` or absolute) and returns its name
/// inside the package.
fn add_resource(
    source: &str,
    base: &Path,
    resources: &mut BTreeMap<String, PathBuf>,
) -> Result<String, String> {
    if let Some((scheme, _)) = source.split_once(':') {
        // A drive letter (C:\...) is a path; anything longer before the colon is a URI.
        if scheme.len() > 1 {
            return Err(format!(
                "source `{source}` is a URI; only file paths can be packaged"
            ));
        }
    }
    if !source.to_ascii_lowercase().ends_with(".fmu") {
        // A nested .ssd or .ssp would need its own references packaged too.
        return Err(format!(
            "source `{source}` is not an .fmu; only FMU components can be packaged"
        ));
    }
    let file = base.join(source);
    if !file.is_file() {
        return Err(format!(
            "source `{source}`: {} does not exist (run `cargo xtask fmu --all`)",
            file.display()
        ));
    }
    let name = file
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .ok_or_else(|| format!("source `{source}` names no file"))?;
    let canonical = fs::canonicalize(&file).map_err(|e| format!("{}: {e}", file.display()))?;
    match resources.get(&name) {
        Some(known) if *known != canonical => {
            return Err(format!(
                "two different FMUs are both named {name}: {} and {}",
                known.display(),
                canonical.display()
            ))
        }
        Some(_) => {}
        None => {
            resources.insert(name.clone(), canonical);
        }
    }
    Ok(format!("{RESOURCES}/{name}"))
}

fn write_zip(tmp: &Path, ssd: &str, resources: &BTreeMap<String, PathBuf>) -> Result<(), String> {
    use zip::write::SimpleFileOptions;
    use zip::CompressionMethod;

    let file = fs::File::create(tmp).map_err(|e| format!("creating {}: {e}", tmp.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let ctx = |what: &str, e: &dyn std::fmt::Display| {
        format!("writing {what} into {}: {e}", tmp.display())
    };
    let text = SimpleFileOptions::default()
        .compression_method(CompressionMethod::Deflated)
        .unix_permissions(0o644);
    // An FMU is a zip itself: stored, not compressed again.
    let stored = text.compression_method(CompressionMethod::Stored);
    zip.start_file(SSD_IN_SSP, text)
        .map_err(|e| ctx(SSD_IN_SSP, &e))?;
    zip.write_all(ssd.as_bytes())
        .map_err(|e| ctx(SSD_IN_SSP, &e))?;
    for (name, from) in resources {
        let inside = format!("{RESOURCES}/{name}");
        let bytes = fs::read(from).map_err(|e| format!("reading {}: {e}", from.display()))?;
        zip.start_file(inside.as_str(), stored)
            .map_err(|e| ctx(&inside, &e))?;
        zip.write_all(&bytes).map_err(|e| ctx(&inside, &e))?;
    }
    zip.finish()
        .map_err(|e| format!("finishing {}: {e}", tmp.display()))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("xtask-ssp-{}-{name}", std::process::id()));
        let _ = fs::remove_dir_all(&dir);
        fs::create_dir_all(dir.join("fmu")).unwrap();
        dir
    }

    const SSD: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<!-- paths are relative to this file -->
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    name="s" version="1.0">
  <ssd:System name="s">
    <ssd:Elements>
      <ssd:Component name="A" source="fmu/A.fmu" type="application/x-fmu-sharedlibrary">
        <ssd:Connectors/>
      </ssd:Component>
      <ssd:Component name="B &amp; C" source="fmu/A.fmu"/>
      <ssd:Component name="D" source="fmu/D &amp; E.fmu"/>
    </ssd:Elements>
  </ssd:System>
</ssd:SystemStructureDescription>
"#;

    #[test]
    fn rewrites_only_the_sources_and_packages_each_fmu_once() {
        let dir = scratch("ok");
        fs::write(dir.join("fmu/A.fmu"), b"a").unwrap();
        fs::write(dir.join("fmu/D & E.fmu"), b"de").unwrap();
        fs::write(dir.join("s.ssd"), SSD).unwrap();
        let out = dir.join("out/s.ssp");
        let pkg = write_ssp(&dir.join("s.ssd"), &out).unwrap();
        let names: Vec<_> = pkg.resources.iter().map(|(n, _)| n.as_str()).collect();
        assert_eq!(names, ["A.fmu", "D & E.fmu"]);

        let mut zip = zip::ZipArchive::new(fs::File::open(&out).unwrap()).unwrap();
        let mut entries: Vec<String> = (0..zip.len())
            .map(|i| zip.by_index(i).unwrap().name().unwrap().into_owned())
            .collect();
        entries.sort();
        assert_eq!(
            entries,
            [
                "SystemStructure.ssd",
                "resources/A.fmu",
                "resources/D & E.fmu"
            ]
        );
        let mut ssd = String::new();
        std::io::Read::read_to_string(&mut zip.by_name(SSD_IN_SSP).unwrap(), &mut ssd).unwrap();
        let expected = SSD
            .replace("source=\"fmu/A.fmu\"", "source=\"resources/A.fmu\"")
            .replace(
                "source=\"fmu/D &amp; E.fmu\"",
                "source=\"resources/D &amp; E.fmu\"",
            )
            .replacen(
                "?>\n",
                "?>\n<!-- Packaged by `cargo xtask system` from s.ssd: the components' sources point into resources/. -->\n",
                1,
            );
        assert_eq!(ssd, expected);
        let mut a = Vec::new();
        std::io::Read::read_to_end(&mut zip.by_name("resources/A.fmu").unwrap(), &mut a).unwrap();
        assert_eq!(a, b"a");
        let _ = fs::remove_dir_all(&dir);
    }

    #[test]
    fn missing_fmu_uri_and_name_clash_are_errors() {
        let dir = scratch("err");
        fs::write(dir.join("s.ssd"), SSD).unwrap();
        let out = dir.join("s.ssp");
        let e = write_ssp(&dir.join("s.ssd"), &out).unwrap_err();
        assert!(
            e.contains("fmu/A.fmu") && e.contains("does not exist"),
            "{e}"
        );
        assert!(!out.exists() && !out.with_extension("ssp.partial").exists());

        let uri = SSD.replace("fmu/A.fmu", "proxyfmu://localhost?file=A.fmu");
        fs::write(dir.join("u.ssd"), uri).unwrap();
        let e = write_ssp(&dir.join("u.ssd"), &out).unwrap_err();
        assert!(e.contains("is a URI"), "{e}");

        fs::create_dir_all(dir.join("other")).unwrap();
        fs::write(dir.join("fmu/A.fmu"), b"a").unwrap();
        fs::write(dir.join("other/A.fmu"), b"other a").unwrap();
        fs::write(dir.join("fmu/D & E.fmu"), b"de").unwrap();
        let clash = SSD.replacen("source=\"fmu/A.fmu\"/>", "source=\"other/A.fmu\"/>", 1);
        fs::write(dir.join("c.ssd"), clash).unwrap();
        let e = write_ssp(&dir.join("c.ssd"), &out).unwrap_err();
        assert!(e.contains("two different FMUs are both named A.fmu"), "{e}");

        let nested = SSD.replace("fmu/A.fmu", "sub/inner.ssd");
        fs::write(dir.join("s2.ssd"), nested).unwrap();
        let e = write_ssp(&dir.join("s2.ssd"), &out).unwrap_err();
        assert!(e.contains("is not an .fmu"), "{e}");

        fs::write(dir.join("n.ssd"), "<a><b/></a>").unwrap();
        let e = write_ssp(&dir.join("n.ssd"), &out).unwrap_err();
        assert!(e.contains("no Component"), "{e}");
        let _ = fs::remove_dir_all(&dir);
    }
}
