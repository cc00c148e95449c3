//! Output formats: aligned tables for people, JSON for programs.
//!
//! Text from a scenario file (a name, a description, a joint name) reaches
//! people's terminals, SVGs and pages through [`printable`], so a file
//! cannot move the cursor, start a line of its own or recolour the output;
//! CSV fields go through [`csv_field`] (RFC 4180 quoting).

use std::borrow::Cow;
use std::fmt::Write;
use std::io::Write as _;
use std::path::{Path, PathBuf};

use clap::ValueEnum;
use serde::Serialize;

use crate::Failure;

/// How a command prints its result.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Format {
    /// Aligned text for people.
    Table,
    /// One JSON document with stable field names.
    Json,
}

/// Writes a command's result to standard output. A closed pipe (`| head`)
/// ends the output quietly; any other failure (`> /dev/full`) is an I/O
/// error, so the exit code says the output is incomplete.
pub fn write_stdout(text: &str) -> Result<(), Failure> {
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        Err(e) => Err(Failure::Io(format!("standard output: cannot write: {e}"))),
    }
}

/// Whether `c` is escaped by [`printable`]: a control character (C0 with
/// tab, line feed, carriage return and escape; DEL; C1) or a character that
/// reorders the text around it (the bidirectional embeddings, overrides and
/// isolates, U+202A–U+202E and U+2066–U+2069, and the marks U+200E, U+200F,
/// U+061C).
fn is_unprintable(c: char) -> bool {
    c.is_control()
        || matches!(
            c,
            '\u{202a}'..='\u{202e}' | '\u{2066}'..='\u{2069}' | '\u{200e}' | '\u{200f}' | '\u{61c}'
        )
}

/// `s` for people: every character of `is_unprintable` written as an
/// escape (`\n`, `\r`, `\t`, else `\u{1b}`), the rest unchanged. A
/// backslash is kept as it is: the escapes only have to be visible, not
/// reversible (the JSON output keeps the exact text).
pub fn printable(s: &str) -> Cow<'_, str> {
    if !s.chars().any(is_unprintable) {
        return Cow::Borrowed(s);
    }
    let mut o = String::with_capacity(s.len() + 8);
    for c in s.chars() {
        match c {
            '\n' => o.push_str("\\n"),
            '\r' => o.push_str("\\r"),
            '\t' => o.push_str("\\t"),
            c if is_unprintable(c) => {
                let _ = write!(o, "\\u{{{:x}}}", c as u32);
            }
            c => o.push(c),
        }
    }
    Cow::Owned(o)
}

/// A message for standard error: as [`printable`], but its own line breaks
/// kept (the messages' text comes partly from the input).
pub fn printable_message(s: &str) -> String {
    s.split('\n')
        .map(|l| printable(l).into_owned())
        .collect::<Vec<_>>()
        .join("\n")
}

/// One CSV field (RFC 4180): quoted, with quotes doubled, when it holds a
/// comma, a quote, a line break or leading or trailing spaces; as it is
/// otherwise.
pub fn csv_field(s: &str) -> Cow<'_, str> {
    let needs = s.contains([',', '"', '\n', '\r'])
        || s.starts_with(char::is_whitespace)
        || s.ends_with(char::is_whitespace);
    if needs {
        Cow::Owned(format!("\"{}\"", s.replace('"', "\"\"")))
    } else {
        Cow::Borrowed(s)
    }
}

/// Writes `contents` to `path` atomically: see [`write_all_atomic`].
pub fn write_atomic(path: &Path, contents: &[u8]) -> Result<(), Failure> {
    write_all_atomic(&[(path, contents)])
}

/// Writes each `(path, contents)` atomically: all into temporary files in
/// their directories, flushed to disk, and only when every one is written,
/// renamed over their paths. A failure (a full disk, a missing or read-only
/// directory) leaves the existing files as they were and no temporary file
/// behind; the error names the path (exit 1). A path that exists but is
/// not a regular file (`/dev/stdout`, a pipe) is written directly. A
/// symbolic link is followed: the file it points to is replaced (created if
/// missing), the link stays. A replaced file keeps its permissions.
pub fn write_all_atomic(files: &[(&Path, &[u8])]) -> Result<(), Failure> {
    let io = |path: &Path, what: &str, e: std::io::Error| {
        Failure::Io(format!("{}: cannot {what}: {e}", path.display()))
    };
    let mut temps: Vec<(PathBuf, PathBuf)> = Vec::new();
    let cleanup = |temps: &[(PathBuf, PathBuf)]| {
        for (t, _) in temps {
            let _ = std::fs::remove_file(t);
        }
    };
    for &(given, contents) in files {
        let path = match resolve_links(given) {
            Ok(p) => p,
            Err(e) => {
                cleanup(&temps);
                return Err(io(given, "write", e));
            }
        };
        let path = path.as_path();
        let existing = std::fs::metadata(path).ok();
        match &existing {
            Some(m) if m.is_dir() => {
                cleanup(&temps);
                return Err(Failure::Io(format!(
                    "{}: cannot write: is a directory",
                    given.display()
                )));
            }
            Some(m) if !m.is_file() => {
                let direct = std::fs::OpenOptions::new()
                    .write(true)
                    .truncate(true)
                    .open(path)
                    .and_then(|mut f| f.write_all(contents).and_then(|()| f.flush()));
                if let Err(e) = direct {
                    cleanup(&temps);
                    return Err(io(given, "write", e));
                }
                continue;
            }
            _ => {}
        }
        let tmp = temp_path(path);
        let written = std::fs::OpenOptions::new()
            .write(true)
            .create_new(true)
            .open(&tmp)
            .and_then(|mut f| {
                // The file being replaced keeps its mode (a 600 file stays 600).
                if let Some(m) = &existing {
                    f.set_permissions(m.permissions())?;
                }
                f.write_all(contents).and_then(|()| f.sync_all())
            });
        if let Err(e) = written {
            let _ = std::fs::remove_file(&tmp);
            cleanup(&temps);
            return Err(io(given, "write", e));
        }
        temps.push((tmp, path.to_path_buf()));
    }
    for (k, (tmp, path)) in temps.iter().enumerate() {
        if let Err(e) = std::fs::rename(tmp, path) {
            cleanup(&temps[k..]);
            return Err(io(path, "replace", e));
        }
    }
    Ok(())
}

/// `path` with its symbolic links followed to the file they name (which
/// need not exist yet), so that the rename replaces that file, not the
/// link; a chain longer than 40 links is an error, as in the kernel.
fn resolve_links(path: &Path) -> std::io::Result<PathBuf> {
    let mut p = path.to_path_buf();
    for _ in 0..40 {
        match std::fs::symlink_metadata(&p) {
            Ok(m) if m.file_type().is_symlink() => {
                let target = std::fs::read_link(&p)?;
                p = match p.parent() {
                    Some(dir) if target.is_relative() => dir.join(target),
                    _ => target,
                };
            }
            _ => return Ok(p),
        }
    }
    Err(std::io::Error::other("too many levels of symbolic links"))
}

/// `DIR/.NAME.PID.N.tmp` next to `path`: same directory, so the rename
/// cannot cross file systems; unique per process and call.
fn temp_path(path: &Path) -> PathBuf {
    use std::sync::atomic::{AtomicUsize, Ordering};
    static COUNT: AtomicUsize = AtomicUsize::new(0);
    let name = path
        .file_name()
        .map_or_else(|| "out".into(), |n| n.to_string_lossy().into_owned());
    let n = COUNT.fetch_add(1, Ordering::Relaxed);
    path.with_file_name(format!(".{name}.{}.{n}.tmp", std::process::id()))
}

/// Pretty JSON with a trailing newline.
pub fn json<T: Serialize>(value: &T) -> Result<String, Failure> {
    serde_json::to_string_pretty(value)
        .map(|s| s + "\n")
        .map_err(|e| Failure::Internal(format!("cannot write JSON: {e}")))
}

/// A number in a compact form that keeps 6 significant digits.
pub fn num(x: f64) -> String {
    if x == 0.0 {
        "0".into()
    } else if x.abs() >= 1e-3 && x.abs() < 1e6 {
        let s = format!("{x:.6}");
        let s = s.trim_end_matches('0').trim_end_matches('.');
        s.to_string()
    } else {
        format!("{x:.5e}")
    }
}

/// `[a, b, c]` with [`num`] entries.
pub fn vec(v: &[f64]) -> String {
    let parts: Vec<String> = v.iter().map(|&x| num(x)).collect();
    format!("[{}]", parts.join(", "))
}

/// Rows of cells printed as left-aligned columns, each cell
/// [`printable`].
pub fn table(rows: &[Vec<String>]) -> String {
    let rows: Vec<Vec<Cow<str>>> = rows
        .iter()
        .map(|r| r.iter().map(|c| printable(c)).collect())
        .collect();
    let cols = rows.iter().map(Vec::len).max().unwrap_or(0);
    let widths: Vec<usize> = (0..cols)
        .map(|c| {
            rows.iter()
                .filter_map(|r| r.get(c))
                .map(|s| s.chars().count())
                .max()
                .unwrap_or(0)
        })
        .collect();
    let mut out = String::new();
    for r in &rows {
        let mut line = String::new();
        for (c, cell) in r.iter().enumerate() {
            let pad = widths[c] - cell.chars().count();
            line.push_str(cell);
            if c + 1 < r.len() {
                line.push_str(&" ".repeat(pad + 2));
            }
        }
        let _ = writeln!(out, "{}", line.trim_end());
    }
    out
}

/// [`table`]'s layout written to `w` row by row, each cell [`printable`]:
/// `rows()` is called twice, once for the column widths and once to write,
/// so a long table (one row per interval of a motion) is never whole in
/// memory.
pub fn write_table<I>(w: &mut dyn std::io::Write, rows: impl Fn() -> I) -> std::io::Result<()>
where
    I: Iterator<Item = Vec<String>>,
{
    let mut widths: Vec<usize> = Vec::new();
    for r in rows() {
        if widths.len() < r.len() {
            widths.resize(r.len(), 0);
        }
        for (c, cell) in r.iter().enumerate() {
            widths[c] = widths[c].max(printable(cell).chars().count());
        }
    }
    let mut line = String::new();
    for r in rows() {
        line.clear();
        for (c, cell) in r.iter().enumerate() {
            let cell = printable(cell);
            line.push_str(&cell);
            if c + 1 < r.len() {
                let pad = widths[c] - cell.chars().count();
                line.extend(std::iter::repeat_n(' ', pad + 2));
            }
        }
        writeln!(w, "{}", line.trim_end())?;
    }
    Ok(())
}

/// Streams a command's output to standard output, buffered, as `render`
/// writes it; errors as [`write_stdout`]: a closed pipe ends the output
/// quietly, any other failure is an I/O error.
pub fn stream_stdout(
    render: impl FnOnce(&mut dyn std::io::Write) -> std::io::Result<()>,
) -> Result<(), Failure> {
    let mut out = std::io::BufWriter::with_capacity(1 << 16, std::io::stdout().lock());
    match render(&mut out).and_then(|()| out.flush()) {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        Err(e) => Err(Failure::Io(format!("standard output: cannot write: {e}"))),
    }
}
