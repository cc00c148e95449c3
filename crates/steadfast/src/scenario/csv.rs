//! Joint motions given as CSV text (thesis §5.5 input I-3 as samples): the
//! two-column file of one I-Cubes joint (t, q) and the many-column file of
//! a URDF robot (t, then one column per joint name). The front end reads
//! the files a scenario names; these read their text. Blank lines and `#`
//! comments are skipped; every value must be finite and t strictly
//! increasing from t ≥ 0 (two columns; a URDF robot's samples are checked
//! as its trajectories are built); errors carry the file and line.

use crate::limits::MAX_TRAJECTORY_SAMPLES;
use crate::text::TextError;

/// Most rows a joint CSV file may have, checked while reading.
const MAX_CSV_ROWS: usize = 1_000_000;

/// An error at line `line` of the CSV file `shown`.
fn at(shown: &str, line: usize, reason: String) -> TextError {
    let mut e = TextError::new(Some((line, 1)), String::new(), reason);
    e.file = Some(shown.to_string());
    e
}

/// The `[t, q]` rows of a two-column CSV file named `shown` (for
/// messages): one header line (names, no number) before the first row is
/// allowed, and `#` comments may follow the values.
pub fn samples(shown: &str, text: &str) -> Result<Vec<[f64; 2]>, TextError> {
    let mut rows = Vec::new();
    let mut header_seen = false;
    let mut last_t = f64::NEG_INFINITY;
    for (n, raw) in text.lines().enumerate() {
        let line_no = n + 1;
        let line = raw.split('#').next().unwrap_or("").trim();
        if line.is_empty() {
            continue;
        }
        let cells: Vec<&str> = line.split(',').map(str::trim).collect();
        let parsed: Option<Vec<f64>> = cells.iter().map(|c| c.parse().ok()).collect();
        let v = match parsed {
            Some(v) if v.len() == 2 => v,
            None if rows.is_empty()
                && !header_seen
                && cells.iter().all(|c| c.parse::<f64>().is_err()) =>
            {
                header_seen = true;
                continue;
            }
            _ => {
                return Err(at(
                    shown,
                    line_no,
                    format!("expected two numbers `t, q`, got `{line}`"),
                ))
            }
        };
        for (name, x) in [("t", v[0]), ("q", v[1])] {
            if !x.is_finite() {
                return Err(at(
                    shown,
                    line_no,
                    format!("{name} must be a finite number, got {x}"),
                ));
            }
        }
        check_time(shown, line_no, rows.is_empty(), v[0], last_t)?;
        last_t = v[0];
        if rows.len() == MAX_TRAJECTORY_SAMPLES {
            return Err(at(
                shown,
                line_no,
                format!("at most {MAX_TRAJECTORY_SAMPLES} samples are supported"),
            ));
        }
        rows.push([v[0], v[1]]);
    }
    Ok(rows)
}

/// t ≥ 0 at the first row (the grid of §5.5 starts at 0) and strictly
/// increasing.
fn check_time(shown: &str, line: usize, first: bool, t: f64, last_t: f64) -> Result<(), TextError> {
    if first && t < 0.0 {
        return Err(at(
            shown,
            line,
            format!(
                "t = {t} s is before t = 0: the motion is checked on [0, t_f] \
                 (thesis §5.5), so its start would go unchecked; shift the times to start at t ≥ 0"
            ),
        ));
    }
    if t <= last_t {
        return Err(at(
            shown,
            line,
            format!("times must be strictly increasing, got t = {t} after t = {last_t}"),
        ));
    }
    Ok(())
}

/// One joint's samples: its name and its `[t, q]` rows.
pub type JointColumn = (String, Vec<[f64; 2]>);

/// The columns of a joint CSV file named `shown`: (joint name, `[t, q]`
/// rows), from a header `t,joint,…` and one row per sample.
pub fn joint_columns(shown: &str, text: &str) -> Result<Vec<JointColumn>, TextError> {
    let mut lines = text
        .lines()
        .enumerate()
        .map(|(n, l)| (n + 1, l.trim()))
        .filter(|(_, l)| !l.is_empty() && !l.starts_with('#'));
    let Some((n0, header)) = lines.next() else {
        let mut e = TextError::new(None, String::new(), "empty (needs a header `t,joint,…`)");
        e.file = Some(shown.to_string());
        return Err(e);
    };
    let names: Vec<&str> = header.split(',').map(str::trim).collect();
    if names.first() != Some(&"t") || names.len() < 2 {
        return Err(at(
            shown,
            n0,
            format!("the header must be `t` then one column per joint name, got `{header}`"),
        ));
    }
    for (i, n) in names.iter().enumerate().skip(1) {
        if n.is_empty() || names[..i].contains(n) {
            return Err(at(
                shown,
                n0,
                format!("column {}: empty or repeated joint name `{n}`", i + 1),
            ));
        }
    }
    let mut columns: Vec<Vec<[f64; 2]>> = vec![Vec::new(); names.len() - 1];
    // The samples themselves are checked where they become trajectories.
    for (count, (n, line)) in lines.enumerate() {
        if count >= MAX_CSV_ROWS {
            let mut e = TextError::new(
                None,
                String::new(),
                format!("more than {MAX_CSV_ROWS} rows"),
            );
            e.file = Some(shown.to_string());
            return Err(e);
        }
        let cells: Option<Vec<f64>> = line.split(',').map(|c| c.trim().parse().ok()).collect();
        match cells {
            Some(v) if v.len() == names.len() => {
                for (col, q) in columns.iter_mut().zip(&v[1..]) {
                    col.push([v[0], *q]);
                }
            }
            _ => {
                return Err(at(
                    shown,
                    n,
                    format!(
                        "expected {} numbers (`{header}`), got `{line}`",
                        names.len()
                    ),
                ))
            }
        }
    }
    Ok(names[1..]
        .iter()
        .map(|s| s.to_string())
        .zip(columns)
        .collect())
}
