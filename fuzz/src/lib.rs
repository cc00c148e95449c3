//! Shared pieces of the fuzz targets: the CLI's own scenario and CSV reader
//! (compiled from its source, so the fuzzed code is the shipped code) and
//! the bounds that keep one input under libFuzzer's time limit, and the
//! entry point that runs a target with or without libFuzzer.

pub mod alloc_limit;
pub mod replay;

/// A target's entry point: libFuzzer's (`libfuzzer_sys::fuzz_target!`) with
/// the `libfuzzer` feature, which `cargo fuzz` builds (scripts/fuzz.sh);
/// otherwise a `main` that replays the files it is given ([`replay::run`]),
/// which the test command builds without compiling libFuzzer's C++.
#[macro_export]
macro_rules! fuzz_target {
    (init: $init:expr, |$data:ident: &[u8]| $body:block) => {
        #[cfg(feature = "libfuzzer")]
        libfuzzer_sys::fuzz_target!(init: $init, |$data: &[u8]| $body);
        #[cfg(not(feature = "libfuzzer"))]
        fn main() {
            $init;
            $crate::replay::run(|$data: &[u8]| $body);
        }
    };
}

/// The CLI's failure type, which its reader returns.
pub enum Failure {
    /// Bad input (the CLI's exit 2).
    Input(String),
    /// An internal failure (the CLI's exit 1).
    Internal(String),
    /// A file that cannot be read (the CLI's exit 1).
    Io(String),
}

#[path = "../../crates/steadfast-cli/src/input.rs"]
#[allow(dead_code)]
pub mod input;

/// Splits a fuzz input into a format and a text: a first byte with its low
/// bit set selects JSON, otherwise TOML.
pub fn split(data: &[u8]) -> Option<(&'static str, &str)> {
    let (&first, rest) = data.split_first()?;
    let text = std::str::from_utf8(rest).ok()?;
    let name = if first & 1 == 1 {
        "fuzz.json"
    } else {
        "fuzz.toml"
    };
    Some((name, text))
}

/// Work bounds of the targets (far below the library's limits, which are
/// sized for real runs, not for a 1 s fuzz budget).
pub const MAX_CONTACTS: usize = 24;
/// Faces of a pyramid in a target.
pub const MAX_FACES: usize = 32;
/// Instants of a motion in a target.
pub const MAX_INSTANTS: usize = 64;
/// Links of a URDF tree in a target.
pub const MAX_LINKS: usize = 64;
/// `limits.max_nodes` of a planning problem in a target (configurations
/// expanded; each costs a motion check per successor).
pub const PLAN_MAX_NODES: usize = 8;
/// `limits.max_open` of a planning problem in a target.
pub const PLAN_MAX_OPEN: usize = 256;
/// `steps_per_turn` (N_d per 90°) of a planning problem in a target.
pub const PLAN_MAX_STEPS: usize = 16;
