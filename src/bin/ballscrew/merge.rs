//! `ballscrew merge`: the CSV shards of a sweep (`--shard`) joined into the file one run would write.

use super::{param, run_err, write_file, CliError, CliResult, MergeArgs};

/// Joins shard CSVs: rows are grouped into points (consecutive rows with one param value) and
/// the points sorted along the sweep (the direction the files show: ascending when no file has
/// two points), samples kept in file order. The header must be the same in every file.
pub fn run(a: MergeArgs) -> CliResult {
    if a.files.is_empty() {
        return param("merge needs at least one shard file");
    }
    let mut header: Option<String> = None;
    let mut points: Vec<(f64, Vec<String>)> = Vec::new();
    let mut descending = None;
    for f in &a.files {
        let text = std::fs::read_to_string(f).map_err(|e| run_err(format!("reading {f}: {e}")))?;
        let mut lines = text.lines();
        let h = lines.next().unwrap_or("").to_string();
        match &header {
            None => header = Some(h),
            Some(h0) if *h0 != h => {
                return param(format!("{f}: header differs from the first file's"))
            }
            _ => {}
        }
        let first = points.len();
        for line in lines.filter(|l| !l.is_empty()) {
            let key = line.split(',').next().unwrap_or("");
            let v: f64 = key
                .parse()
                .map_err(|_| CliError::Param(format!("{f}: bad param value `{key}`")))?;
            let in_this_file = points.len() > first;
            match points.last_mut() {
                Some((pv, rows)) if in_this_file && pv.to_bits() == v.to_bits() => {
                    rows.push(line.to_string())
                }
                _ => points.push((v, vec![line.to_string()])),
            }
        }
        if points.len() > first + 1 {
            descending = Some(points[first + 1].0 < points[first].0);
        }
    }
    let desc = descending.unwrap_or(false);
    points.sort_by(|a, b| {
        if desc {
            b.0.total_cmp(&a.0)
        } else {
            a.0.total_cmp(&b.0)
        }
    });
    for w in points.windows(2) {
        if w[0].0 == w[1].0 {
            return param(format!("point {} appears in more than one shard", w[0].0));
        }
    }
    let mut out = header.unwrap_or_default();
    out.push('\n');
    for (_, rows) in &points {
        for r in rows {
            out.push_str(r);
            out.push('\n');
        }
    }
    write_file(&a.out, &out)
}
