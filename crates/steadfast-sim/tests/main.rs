//! The integration tests of this crate, gathered in one binary (one link
//! instead of one per file); each module is one former test file, named
//! after what it checks.

mod engine_settings;
mod random_boxes;
mod thesis_cases;
