//! The benchmark harness behind `steadfast bench`: in-process timings of
//! the library, kept out of the user-facing command line (which only parses
//! the flags and prints the rows).
//!
//! One module per suite: the potential check on the standard instance
//! ([`potential`], `steadfast::bench_instance`), the percentage and motion
//! tasks ([`tasks`]), batch throughput with its mat-vec bounds ([`batch`]),
//! the hpp-centroidal-dynamics comparison ([`peers`]) and the large grids
//! ([`large`]); what is asked and how flags are checked in [`options`];
//! the one timing harness in [`timing`].

pub mod batch;
pub mod large;
pub mod options;
pub mod peers;
pub mod potential;
pub mod row;
pub mod static_suite;
pub mod tasks;
pub mod timing;

pub use options::{check_flags, BenchFlags, BenchOptions, Mode, Suite, MAX_LIST, MAX_SAMPLES};
pub use potential::{run, table, BenchRow};
pub use row::TaskRow;
pub use tasks::{run_suite, task_table};
pub use timing::{duration, median_us};
