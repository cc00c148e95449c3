//! The hot loops allocate nothing once the workspace is warm.
//!
//! Allocations are counted per thread: libtest's main thread allocates while
//! it starts waiting for the test thread, and on a loaded machine that can
//! fall inside the measured window (CI stop 17 saw 4 such allocations).

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

use steadfast::bench_instance::{standard, standard_load};
use steadfast::contact::FrictionModel;
use steadfast::fast::{BatchQuery, EdgeSimplex, FastAnswer, RepeatedChecker};
use steadfast::loads::GroundReaction;

struct Counting;
thread_local! {
    // `const` initialisation: reading it never allocates.
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

fn allocations() -> usize {
    ALLOCATIONS.with(Cell::get)
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        // `try_with`: a thread being torn down has no counter left.
        let _ = ALLOCATIONS.try_with(|n| n.set(n.get() + 1));
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn one_shot_and_repeated_checks_do_not_allocate() {
    let unstable = GroundReaction {
        force: [3.0, 0.0, 5.0],
        moment: [0.0, 0.0, 0.0],
    };
    for model in [FrictionModel::pyramid(4).unwrap(), FrictionModel::Cone] {
        for n in [4, 64, 1024] {
            let p = standard(n, model).unwrap();
            let q = standard(n, model).unwrap();
            let mut lp = EdgeSimplex::new();
            let mut rc = RepeatedChecker::new(&p);
            // Warm-up sizes the buffers.
            lp.check(&p, &standard_load());
            let before = allocations();
            for _ in 0..10 {
                assert_eq!(lp.check(&p, &standard_load()), FastAnswer::Stable);
                assert!(matches!(lp.check(&q, &unstable), FastAnswer::Unstable(_)));
                assert!(rc.query(&standard_load()).stable);
                assert!(!rc.query(&unstable).stable);
            }
            let after = allocations();
            assert_eq!(after, before, "{model} n_c = {n}");
        }
    }
}

#[test]
fn a_ground_problem_from_raw_points_allocates_only_its_frames() {
    use steadfast::{ContactProblem, ContactSet};
    let p = standard(1024, FrictionModel::pyramid(4).unwrap()).unwrap();
    let points: Vec<[f64; 3]> = p.contacts().frames().iter().map(|f| f.position).collect();
    let model = p.model();
    let before = allocations();
    let set = ContactSet::on_ground(&points, 0.3).unwrap();
    let q = ContactProblem::new(set, model)
        .with_origin([0.0; 3])
        .unwrap();
    let after = allocations();
    assert_eq!(after - before, 1, "one Vec of frames, nothing per contact");
    assert_eq!(q.contacts().len(), 1024);
}

/// `BatchQuery::stable_into` on a batch short enough to stay on the calling
/// thread writes into the caller's slice and allocates nothing, screened
/// or not (O far from the contacts: the f64 path).
#[test]
fn batch_query_into_a_slice_does_not_allocate() {
    let model = FrictionModel::pyramid(4).unwrap();
    let near = standard(64, model).unwrap();
    let far = standard(64, model)
        .unwrap()
        .with_origin([5.0, 0.0, 0.0])
        .unwrap();
    // Loads about C, then each problem's wrenches about its own O.
    let about_c: Vec<GroundReaction> = (0..1000)
        .map(|k| {
            let r = near.about_pivot(&standard_load());
            let t = k as f64 / 1000.0;
            GroundReaction {
                force: [r.force[0] + t, r.force[1] - t, r.force[2]],
                moment: [r.moment[0], r.moment[1], r.moment[2] * (1.0 - 2.0 * t)],
            }
        })
        .collect();
    for p in [&near, &far] {
        let w: Vec<[f64; 6]> = about_c
            .iter()
            .map(|r| r.about(p.pivot(), p.origin()).as_array())
            .collect();
        let batch = BatchQuery::new(p);
        assert_eq!(batch.screened(), std::ptr::eq(p, &near));
        let mut out = vec![false; w.len()];
        // Warm-up: rayon's pool is built on first use.
        batch.stable_into(&w, &mut out).unwrap();
        let before = allocations();
        batch.stable_into(&w, &mut out).unwrap();
        assert_eq!(allocations(), before);
        assert!(out.iter().any(|&s| s) && out.iter().any(|&s| !s));
    }
}
