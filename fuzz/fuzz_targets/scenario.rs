//! Scenario parsing (TOML and JSON) into the CLI's one document (static,
//! motion, URDF motion or plan, by its keys), then each kind's validation. Any input must give a value or an error, never a panic.
#![cfg_attr(feature = "libfuzzer", no_main)]

use steadfast::scenario::Document;
use steadfast_fuzz::alloc_limit::{report_at_exit, LimitedAlloc};
use steadfast_fuzz::fuzz_target;
use steadfast_fuzz::{input, split};
use steadfast_plan::PlanProblem;

/// Any single allocation over 1 GiB aborts (a crash to libFuzzer).
#[global_allocator]
static ALLOC: LimitedAlloc = LimitedAlloc;

fuzz_target!(init: report_at_exit(), |data: &[u8]| {
    let Some((name, text)) = split(data) else {
        return;
    };
    let Ok(doc) = input::document(name, text) else {
        return;
    };
    let _ = doc.header();
    match doc {
        Document::Static(sc) => {
            if let Ok(problem) = sc.problem() {
                let _ = sc.reaction(&problem);
            }
        }
        Document::Motion(sc) => {
            let _ = sc.trajectories();
            let _ = sc.grid();
            let _ = sc.contact_set();
        }
        Document::UrdfMotion(sc) => {
            let _ = sc.grid();
        }
        Document::Plan(doc) => {
            let _ = doc.parse::<PlanProblem>();
        }
    }
});
