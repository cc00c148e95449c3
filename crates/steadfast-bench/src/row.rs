//! One row of the percentage, motion and batch suites, and how the suites
//! add one; below every suite, so none imports another.

use serde::Serialize;

/// One timed task of the percentage, motion and batch suites.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct TaskRow {
    /// `percentage`, `motion`, `static` or `batch`.
    pub suite: &'static str,
    /// What was timed.
    pub task: String,
    /// Median wall time of one run, µs.
    pub median_us: f64,
    /// For `batch`: checks per second.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub per_second: Option<f64>,
}

/// Appends one row.
pub(crate) fn push(
    rows: &mut Vec<TaskRow>,
    suite: &'static str,
    task: &str,
    median_us: f64,
    per_second: Option<f64>,
) {
    rows.push(TaskRow {
        suite,
        task: task.to_string(),
        median_us,
        per_second,
    });
}

/// A library error as the suites report it.
pub(crate) fn err(e: steadfast::Error) -> String {
    e.to_string()
}
