//! Reading scenario files: TOML by default, JSON for `.json` files (and,
//! for a name without either extension such as `-` or `/dev/stdin`, a
//! document whose first character is `{`). Both formats follow one set of
//! rules (a fixed-size array such as a position takes exactly its number of
//! elements; nothing may follow the document; a leading UTF-8 byte-order
//! mark is skipped), and errors carry the line and column where the parser
//! knows them and the path of the offending field; validation errors (from
//! the library) name the field. Every input is read once (a pipe cannot be
//! read twice), with a cap of [`MAX_INPUT_BYTES`], into the library's
//! [`Document`], which every command matches on; the files a scenario names
//! (CSV samples, a URDF robot) are read here, relative to it.

use std::io::Read;
use std::path::{Path, PathBuf};

use steadfast::scenario::{Document, Kind, NamedText};
use steadfast::text::Format;

use crate::Failure;

/// The largest scenario or CSV file read, bytes (16 MiB): the thesis'
/// scenarios are under 4 kB, and 16 MiB of CSV is about a million samples.
pub const MAX_INPUT_BYTES: u64 = steadfast::text::MAX_TEXT_BYTES as u64;

/// How standard input is named in messages when given as `-`.
pub const STDIN_NAME: &str = "<stdin>";

/// The text of `reader`, named `shown` in messages, read with a limit of
/// [`MAX_INPUT_BYTES`] (so `/dev/zero` or a huge file is refused after
/// 16 MiB, not read whole); a leading byte-order mark is dropped.
fn read_capped(shown: &str, reader: impl Read) -> Result<String, Failure> {
    let mut bytes = Vec::new();
    reader
        .take(MAX_INPUT_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| Failure::Input(format!("{shown}: cannot read: {e}")))?;
    if bytes.len() as u64 > MAX_INPUT_BYTES {
        return Err(Failure::Input(format!(
            "{shown}: larger than the {} MiB limit on input files",
            MAX_INPUT_BYTES >> 20
        )));
    }
    let mut text = String::from_utf8(bytes).map_err(|e| {
        Failure::Input(format!(
            "{shown}: not UTF-8 text (invalid byte at offset {})",
            e.utf8_error().valid_up_to()
        ))
    })?;
    if text.starts_with('\u{feff}') {
        text.drain(..'\u{feff}'.len_utf8());
    }
    Ok(text)
}

/// The text of `path` (a scenario, or a CSV or URDF file it names), read
/// once with a limit of [`MAX_INPUT_BYTES`].
pub fn read_text(path: &Path) -> Result<String, Failure> {
    let shown = path.display().to_string();
    let file = std::fs::File::open(path)
        .map_err(|e| Failure::Input(format!("{shown}: cannot read: {e}")))?;
    read_capped(&shown, file)
}

/// A scenario file read once into the library's [`Document`]: its name
/// for messages and the folder its relative paths (CSV, URDF) are taken
/// from.
pub struct Input {
    /// The file as given (`<stdin>` for `-`), the prefix of messages.
    pub name: String,
    /// What the file holds.
    pub doc: Document,
    dir: PathBuf,
    /// Read from standard input or a pipe: relative paths are taken from
    /// the current folder.
    piped: bool,
}

impl Input {
    /// Reads `path` once (`-` is standard input) into its document. A path
    /// that is not a regular file (`/dev/stdin`, a pipe from `<(…)`) takes
    /// its relative paths from the current folder, as `-` does.
    pub fn read(path: &str) -> Result<Self, Failure> {
        let (name, text) = if path == "-" {
            let text = read_capped(STDIN_NAME, std::io::stdin().lock())?;
            (STDIN_NAME.to_string(), text)
        } else {
            (path.to_string(), read_text(Path::new(path))?)
        };
        let regular = path != "-" && std::fs::metadata(path).is_ok_and(|m| m.is_file());
        let dir = if regular {
            Path::new(path)
                .parent()
                .filter(|p| !p.as_os_str().is_empty())
                .unwrap_or(Path::new("."))
                .to_path_buf()
        } else {
            PathBuf::from(".")
        };
        // An empty pipe usually means the command feeding it failed: say
        // so, rather than name the first missing field (as for a file).
        if !regular && text.trim().is_empty() {
            return Err(Failure::Input(format!(
                "{name}: empty: no scenario to read"
            )));
        }
        Self::from_text(name, &text, dir, !regular)
    }

    /// The document of `text`, named `name` (its extension, else its first
    /// character, gives the format), with relative paths from `dir`.
    pub fn from_text(name: String, text: &str, dir: PathBuf, piped: bool) -> Result<Self, Failure> {
        let hint = |m: String| {
            if piped {
                format!("{m}{PIPED_HINT}")
            } else {
                m
            }
        };
        let mut files = |p: &str| {
            let path = dir.join(p);
            match read_text(&path) {
                Ok(text) => Ok(NamedText {
                    shown: path.display().to_string(),
                    text,
                }),
                Err(Failure::Input(m) | Failure::Io(m) | Failure::Internal(m)) => Err(hint(m)),
            }
        };
        let doc = Document::parse_with(text, Format::of(&name, text), &mut files)
            .map_err(|e| Failure::Input(e.in_file(&name)))?;
        Ok(Self {
            name,
            doc,
            dir,
            piped,
        })
    }

    /// The kind of the document.
    pub fn kind(&self) -> Kind {
        self.doc.kind()
    }

    /// The text of the URDF file a URDF motion names (relative to the
    /// scenario file), read once.
    pub fn urdf(&self) -> Result<String, Failure> {
        let Some(p) = self.doc.urdf_path() else {
            return Err(Failure::Internal(format!(
                "{}: not a URDF motion scenario",
                self.name
            )));
        };
        read_text(&self.dir.join(p)).map_err(|e| match e {
            Failure::Input(m) => {
                let m = format!("{}: robot.urdf: {m}", self.name);
                Failure::Input(if self.piped { m + PIPED_HINT } else { m })
            }
            other => other,
        })
    }

    /// `command` cannot take this kind of scenario: the error names the
    /// kind, how it was recognised, and the command that reads it.
    pub fn refuse(&self, command: &str) -> Failure {
        let kind = self.kind();
        Failure::Input(format!(
            "{}: a {} (it has {}): `{command}` does not read it; use `steadfast {}`",
            self.name,
            kind.label(),
            kind.mark(),
            reader_of(kind)
        ))
    }
}

/// The command that reads a kind of scenario.
pub fn reader_of(kind: Kind) -> &'static str {
    match kind {
        Kind::Static => "check",
        Kind::Motion | Kind::UrdfMotion => "analyze",
        Kind::Plan => "plan",
    }
}

/// Said of a file a scenario names that cannot be read, when the scenario
/// came through a pipe.
const PIPED_HINT: &str = " (a scenario read from standard input or a pipe takes its relative paths from the current folder)";

/// The document of `text`, the contents of `name`, reading no other file
/// (the fuzz targets' entry point).
pub fn document(name: &str, text: &str) -> Result<Document, Failure> {
    Document::parse(text, Format::of(name, text)).map_err(|e| Failure::Input(e.in_file(name)))
}
