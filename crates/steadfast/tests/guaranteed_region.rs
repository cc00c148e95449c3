//! The guaranteed region (PS = 100 %): the equilibrium region itself when
//! there is no tangential load; none found under Case 1's torque (its PS
//! map stays below 100 %); with more friction, under a lateral push and a
//! motion's inertial load (Case 3 at t = 8 s), every ray's inside CoM
//! passes the exact guaranteed test and its outside CoM, at most `gap`
//! farther, carries a counterexample re-checked here: normal forces in V_N
//! and a direction along which friction falls short of the tangential load.

use steadfast::contact::{ContactProblem, ContactSet};
use steadfast::ground::GroundProblem;
use steadfast::loads::{Loads, PointForce};
use steadfast::stability::{
    equilibrium_region, guaranteed_region, guaranteed_stability, Counterexample, GuaranteedRegion,
};

use crate::region_support::{polygon, shipped_case1};

fn moved(loads: &Loads, com: [f64; 3]) -> Loads {
    Loads {
        center_of_mass: com,
        ..loads.clone()
    }
}

fn reaction(p: &ContactProblem, loads: &Loads) -> steadfast::GroundReaction {
    p.denoised(loads.ground_reaction(p.origin()).unwrap())
}

/// The counterexample at `loads` re-checked from the problem's own rows:
/// its normal forces satisfy the normal equations (4.8) with three
/// contacts loaded, and along its direction a the tangential load exceeds
/// the most friction can supply, Σ F_zi μ_i max_e a·(B_i R_i e).
fn recheck(p: &ContactProblem, loads: &Loads, c: &Counterexample) {
    let g = GroundProblem::new(p, &reaction(p, loads)).unwrap();
    let f: Vec<f64> = c.normal_forces.iter().map(|x| x / g.scale()).collect();
    assert!(f.iter().all(|&x| x >= -1e-12), "{f:?}");
    assert!(f.iter().filter(|&&x| x > 0.0).count() <= 3);
    let b = g.normal_load();
    for (row, want) in b.iter().enumerate() {
        let s: f64 = (0..g.len()).map(|i| f[i] * g.a_z(i)[row]).sum();
        assert!((s - want).abs() < 1e-9, "row {row}: {s} vs {want}");
    }
    let a = c.direction.unwrap();
    let wt = g.tangential_load();
    let load = (a[0] * wt[0] + a[1] * wt[1] + a[2] * wt[2]).abs();
    let edges = p.model().edges();
    let supply: f64 = (0..g.len())
        .map(|i| {
            let h = edges
                .iter()
                .map(|&e| {
                    let w = g.tangential_wrench(i, e);
                    a[0] * w[0] + a[1] * w[1] + a[2] * w[2]
                })
                .fold(f64::NEG_INFINITY, f64::max);
            f[i] * g.mu(i) * h
        })
        .sum();
    assert!(load > supply, "a·w_t = {load} ≤ {supply}");
}

/// Every ray of `loads`' guaranteed region re-checked; returns how many
/// rays end inside the equilibrium region (with a counterexample).
fn check_rays(p: &ContactProblem, loads: &Loads, rays: usize) -> usize {
    let e = polygon(equilibrium_region(p, loads).unwrap());
    let g = guaranteed_region(p, loads, &e, rays).unwrap();
    let GuaranteedRegion::Rays {
        seed,
        rays: found,
        gap,
        tests,
    } = g
    else {
        panic!("expected rays, got {g:?}");
    };
    assert_eq!(found.len(), rays);
    assert!(tests > rays);
    let test = |c: [f64; 3]| guaranteed_stability(p, &reaction(p, &moved(loads, c))).unwrap();
    assert!(test(seed).is_guaranteed());
    let mut cut = 0;
    for r in &found {
        assert!(test(r.inside).is_guaranteed(), "{r:?}");
        if let Some(out) = r.outside {
            let d: f64 = (0..3)
                .map(|k| (out[k] - r.inside[k]).powi(2))
                .sum::<f64>()
                .sqrt();
            assert!(d <= gap * (1.0 + 1e-9), "{d} > {gap}");
            let verdict = test(out);
            assert!(!verdict.is_guaranteed());
            match &r.counterexample {
                Some(c) => {
                    recheck(p, &moved(loads, out), c);
                    cut += 1;
                }
                None => assert!(verdict.tips(), "{verdict:?}"),
            }
        }
    }
    cut
}

fn square(d: f64, mu: f64) -> ContactProblem {
    let corners = [[0.0, 0.0, 0.0], [d, 0.0, 0.0], [d, d, 0.0], [0.0, d, 0.0]];
    ContactProblem::new(
        ContactSet::on_ground(&corners, mu).unwrap(),
        "pyramid:4".parse().unwrap(),
    )
}

#[test]
fn with_no_tangential_load_the_guaranteed_region_is_the_equilibrium_region() {
    let p = square(0.06, 0.5);
    let loads = Loads::weight(1.0, [0.02, 0.03, 0.04]);
    let e = polygon(equilibrium_region(&p, &loads).unwrap());
    assert_eq!(
        guaranteed_region(&p, &loads, &e, 16).unwrap(),
        GuaranteedRegion::Equilibrium
    );
    // And indeed: a grid inside the square is guaranteed throughout.
    for i in 1..10 {
        for j in 1..10 {
            let c = [0.006 * i as f64, 0.006 * j as f64, 0.04];
            let g = guaranteed_stability(&p, &reaction(&p, &moved(&loads, c))).unwrap();
            assert!(g.is_guaranteed(), "{c:?}");
        }
    }
}

#[test]
fn under_case1_torque_no_com_is_found_guaranteed_as_its_ps_map_says() {
    use steadfast::stability::{percentage_map, PercentageOptions};
    let (p, loads) = shipped_case1(None);
    let e = polygon(equilibrium_region(&p, &loads).unwrap());
    let g = guaranteed_region(&p, &loads, &e, 16).unwrap();
    let GuaranteedRegion::NoneFound { tried } = g else {
        panic!("{g:?}");
    };
    assert!(tried > 100, "{tried}");
    // The torque of 0.01 N·m needs more friction than any CoM leaves to
    // every distribution: PS stays below 100 % over the whole region.
    let map = percentage_map(&p, &loads, &e, 25, &PercentageOptions::default()).unwrap();
    assert!(map.values.iter().all(|v| v.unwrap() < 100.0));
}

#[test]
fn under_case1_torque_with_more_friction_each_ray_brackets_the_region_with_re_checked_evidence() {
    // μ = 0.3 leaves no CoM guaranteed (above); at 0.5 part of the region
    // is, and some rays leave it inside the equilibrium region.
    let (p, loads) = shipped_case1(Some(0.5));
    let cut = check_rays(&p, &loads, 24);
    assert!(cut >= 4, "{cut}");
}

#[test]
fn under_a_lateral_push_friction_holds_everywhere_each_ray_reaches_the_edge_guaranteed() {
    let p = square(0.1, 0.4);
    let mut loads = Loads::weight(2.0, [0.05, 0.05, 0.08]);
    loads.forces.push(PointForce {
        force: [4.0, 1.5, 0.0],
        point: [0.05, 0.05, 0.08],
    });
    // 4.3 N against μ·W = 7.8 N: every sample of every ray is guaranteed,
    // out to the equilibrium region's edge.
    assert_eq!(check_rays(&p, &loads, 16), 0);
}

#[test]
fn a_motion_instant_brackets_its_guaranteed_region_too() {
    let sc = crate::motion_support::scenario("case3-2c1l.toml");
    let model = sc.build().unwrap();
    let mut ws = model.workspace();
    let loads = model.loads_at(&mut ws, 8.0).unwrap();
    check_rays(model.problem(), &loads, 12);
}

#[test]
fn fewer_than_three_rays_are_refused_by_name() {
    let p = square(0.06, 0.5);
    let loads = Loads::weight(1.0, [0.03, 0.03, 0.04]);
    let e = polygon(equilibrium_region(&p, &loads).unwrap());
    assert_eq!(
        guaranteed_region(&p, &loads, &e, 2).unwrap_err().field(),
        "rays"
    );
}
