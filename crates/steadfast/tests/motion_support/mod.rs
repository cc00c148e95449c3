//! Shared helpers of the motion tests: the thesis scenario files.
#![allow(dead_code)]

use std::path::PathBuf;

use steadfast::motion::MotionScenario;

/// The four motion scenarios of thesis §6.5.
pub const CASES: [&str; 4] = [
    "case2-1c1l.toml",
    "case3-2c1l.toml",
    "case4-3c2l.toml",
    "case5-4c4l.toml",
];

/// `scenarios/thesis/<name>`.
pub fn path(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../scenarios/thesis")
        .join(name)
}

/// The text of a thesis scenario file.
pub fn text(name: &str) -> String {
    std::fs::read_to_string(path(name)).unwrap()
}

/// A thesis scenario, parsed.
pub fn scenario(name: &str) -> MotionScenario {
    toml::from_str(&text(name)).unwrap_or_else(|e| panic!("{name}: {e}"))
}
