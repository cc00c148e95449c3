//! `plan`: a planning problem read as the CLI's `plan` reads it (TOML or
//! JSON by the first byte), validated and planned with its search limits
//! lowered to a few nodes, so that the lattice, the moves, the constraints,
//! the parity certificate, the searches, the motion check of each move and
//! the margins all run within the time limit.
#![cfg_attr(feature = "libfuzzer", no_main)]

use steadfast::scenario::Document;
use steadfast_fuzz::alloc_limit::{report_at_exit, LimitedAlloc};
use steadfast_fuzz::fuzz_target;
use steadfast_fuzz::{input, split, PLAN_MAX_NODES, PLAN_MAX_OPEN, PLAN_MAX_STEPS};
use steadfast_plan::{plan, PlanProblem};

/// Any single allocation over 1 GiB aborts (a crash to libFuzzer).
#[global_allocator]
static ALLOC: LimitedAlloc = LimitedAlloc;

fuzz_target!(init: report_at_exit(), |data: &[u8]| {
    let Some((name, text)) = split(data) else {
        return;
    };
    let Ok(Document::Plan(doc)) = input::document(name, text) else {
        return;
    };
    let Ok(mut problem) = doc.parse::<PlanProblem>() else {
        return;
    };
    if problem.steps_per_turn > PLAN_MAX_STEPS {
        return;
    }
    // Lowered, never raised: a 0 stays invalid and is rejected by
    // `validate`; the wall-clock limit is left to the problem (a bound in
    // nodes keeps the run deterministic).
    let l = &mut problem.limits;
    l.max_nodes = l.max_nodes.min(PLAN_MAX_NODES);
    l.max_open = l.max_open.min(PLAN_MAX_OPEN);
    let _ = plan(&problem);
});
