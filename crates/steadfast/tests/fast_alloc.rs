//! The hot loops allocate nothing once the workspace is warm.

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

use steadfast::bench_instance::{standard, standard_load};
use steadfast::contact::FrictionModel;
use steadfast::fast::{EdgeSimplex, FastAnswer, RepeatedChecker};
use steadfast::loads::GroundReaction;

struct Counting;
static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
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
            let before = ALLOCATIONS.load(Ordering::Relaxed);
            for _ in 0..10 {
                assert_eq!(lp.check(&p, &standard_load()), FastAnswer::Stable);
                assert!(matches!(lp.check(&q, &unstable), FastAnswer::Unstable(_)));
                assert!(rc.query(&standard_load()).stable);
                assert!(!rc.query(&unstable).stable);
            }
            let after = ALLOCATIONS.load(Ordering::Relaxed);
            assert_eq!(after, before, "{model} n_c = {n}");
        }
    }
}
