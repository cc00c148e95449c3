//! The guaranteed region (PS = 100 %): the equilibrium region itself when
//! there is no tangential load; under a pyramid model and a tangential
//! load, exact convex pieces, whether the CoM leaves that load as it is
//! (gravity along the contacts' normal) or moves it (a tilted plane),
//! checked against the exact vertex test on grids (a CoM inside a piece is
//! guaranteed, one outside every piece is not), empty under Case 1's torque
//! (its PS map stays below 100 %). The ray bracketing (`guaranteed_rays`,
//! the fallback beyond the exact construction's work bound): every ray's
//! inside CoM passes the exact guaranteed test and its outside CoM, at most
//! `gap` farther, carries a counterexample re-checked here: normal forces in
//! V_N and a direction along which friction falls short of the tangential
//! load.

use steadfast::contact::{ContactProblem, ContactSet};
use steadfast::ground::GroundProblem;
use steadfast::loads::{Loads, PointForce};
use steadfast::stability::{
    equilibrium_region, guaranteed_rays, guaranteed_region, guaranteed_stability, Counterexample,
    GuaranteedRegion,
};

use crate::region_support::{polygon, shipped_case1};
use steadfast::contact::FrictionModel;
use steadfast::stability::EquilibriumRegion;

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
    let g = guaranteed_rays(p, loads, &e, rays).unwrap();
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

/// `loads` with gravity `deg` degrees off the contacts' normal (about y):
/// moving the CoM then changes the tangential load (its moment about the
/// normal), so S moves with it.
fn tilted(loads: &Loads, deg: f64) -> Loads {
    let (s, c) = deg.to_radians().sin_cos();
    let g = steadfast::loads::STANDARD_GRAVITY;
    Loads {
        gravity: [g * s, 0.0, -g * c],
        ..loads.clone()
    }
}

/// (u, v) of `x` about `c0` in the region's plane.
fn uv(e: &EquilibriumRegion, c0: [f64; 3], x: [f64; 3]) -> [f64; 2] {
    let d = [x[0] - c0[0], x[1] - c0[1], x[2] - c0[2]];
    let dot = |a: [f64; 3]| a[0] * d[0] + a[1] * d[1] + a[2] * d[2];
    [dot(e.axes[0]), dot(e.axes[1])]
}

/// The signed distance from q to the convex polygon `poly` (counter-
/// clockwise): negative inside.
fn signed_distance(poly: &[[f64; 2]], q: [f64; 2]) -> f64 {
    let n = poly.len();
    let mut inside = f64::NEG_INFINITY;
    let mut outside: f64 = f64::INFINITY;
    let mut all_in = true;
    for k in 0..n {
        let (a, b) = (poly[k], poly[(k + 1) % n]);
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        let len = dx.hypot(dy);
        if len == 0.0 {
            continue; // a vertex repeated by rounding
        }
        // Outward side: right of a→b for a counter-clockwise polygon.
        let s = (dy * (q[0] - a[0]) - dx * (q[1] - a[1])) / len;
        inside = inside.max(s);
        all_in &= s <= 0.0;
        let t = (((q[0] - a[0]) * dx + (q[1] - a[1]) * dy) / (len * len)).clamp(0.0, 1.0);
        outside = outside.min((q[0] - a[0] - t * dx).hypot(q[1] - a[1] - t * dy));
    }
    if all_in {
        inside
    } else {
        outside
    }
}

/// The exact region of `loads` checked on a `side` × `side` grid over the
/// equilibrium region's box: every grid point farther than 1e-6 L inside a
/// piece passes the exact vertex test, every point of E farther than that
/// from every piece fails it (with a re-checked counterexample, or V_N
/// empty); each piece is convex, counter-clockwise and its mean passes.
/// Returns (pieces, area, grid points inside, points outside).
fn check_exact(p: &ContactProblem, loads: &Loads, side: usize) -> (usize, f64, usize, usize) {
    let e = polygon(equilibrium_region(p, loads).unwrap());
    let g = guaranteed_region(p, loads, &e, 16).unwrap();
    let GuaranteedRegion::Exact {
        pieces,
        area,
        cells,
    } = g
    else {
        panic!("expected the exact region, got {g:?}");
    };
    assert!(cells >= pieces.len());
    let c0 = loads.center_of_mass;
    let l = p.contacts().length();
    let test = |c: [f64; 3]| guaranteed_stability(p, &reaction(p, &moved(loads, c))).unwrap();
    let flat: Vec<Vec<[f64; 2]>> = pieces
        .iter()
        .map(|q| q.iter().map(|&x| uv(&e, c0, x)).collect())
        .collect();
    let mut sum = 0.0;
    for q in &flat {
        let n = q.len();
        let a: f64 = 0.5
            * (0..n)
                .map(|k| q[k][0] * q[(k + 1) % n][1] - q[k][1] * q[(k + 1) % n][0])
                .sum::<f64>();
        assert!(a > 0.0, "a piece not counter-clockwise: {q:?}");
        sum += a;
    }
    assert!(
        (sum - area).abs() <= 1e-9 * area.max(l * l),
        "{sum} vs {area}"
    );
    for piece in &pieces {
        let n = piece.len() as f64;
        let m: [f64; 3] = std::array::from_fn(|k| piece.iter().map(|x| x[k]).sum::<f64>() / n);
        assert!(test(m).is_guaranteed(), "a piece's mean {m:?}");
    }
    let ev: Vec<[f64; 2]> = e.vertices.iter().map(|v| uv(&e, c0, v.com)).collect();
    let (lo, hi) = ev.iter().fold(
        ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]),
        |(lo, hi), q| {
            (
                [lo[0].min(q[0]), lo[1].min(q[1])],
                [hi[0].max(q[0]), hi[1].max(q[1])],
            )
        },
    );
    let tol = 1e-6 * l;
    let (mut inside, mut outside) = (0, 0);
    for i in 0..side {
        for j in 0..side {
            let q = [
                lo[0] + (hi[0] - lo[0]) * (i as f64 + 0.5) / side as f64,
                lo[1] + (hi[1] - lo[1]) * (j as f64 + 0.5) / side as f64,
            ];
            if signed_distance(&ev, q) > -tol {
                continue; // on or outside E's edge: E's own tests cover it
            }
            let d = flat
                .iter()
                .map(|piece| signed_distance(piece, q))
                .fold(f64::INFINITY, f64::min);
            if d.abs() <= tol {
                continue;
            }
            let c: [f64; 3] =
                std::array::from_fn(|k| c0[k] + q[0] * e.axes[0][k] + q[1] * e.axes[1][k]);
            let verdict = test(c);
            if d < 0.0 {
                assert!(verdict.is_guaranteed(), "{c:?} inside a piece: {verdict:?}");
                inside += 1;
            } else {
                assert!(
                    !verdict.is_guaranteed(),
                    "{c:?} outside every piece is guaranteed"
                );
                if let Some(ce) = verdict.counterexample() {
                    recheck(p, &moved(loads, c), ce);
                }
                outside += 1;
            }
        }
    }
    (pieces.len(), area, inside, outside)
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
fn under_case1_torque_the_guaranteed_region_is_exactly_empty_as_its_ps_map_says() {
    use steadfast::stability::{percentage_map, PercentageOptions};
    let (p, loads) = shipped_case1(None);
    let e = polygon(equilibrium_region(&p, &loads).unwrap());
    let (pieces, area, inside, outside) = check_exact(&p, &loads, 25);
    assert_eq!((pieces, area, inside), (0, 0.0, 0));
    assert!(outside > 300, "{outside}");
    // The torque of 0.01 N·m needs more friction than any CoM leaves to
    // every distribution: PS stays below 100 % over the whole region.
    let map = percentage_map(&p, &loads, &e, 25, &PercentageOptions::default()).unwrap();
    assert!(map.values.iter().all(|v| v.unwrap() < 100.0));
}

#[test]
fn tilted_case1_torque_has_an_exactly_empty_region_and_the_rays_find_no_seed() {
    let (p, loads) = shipped_case1(None);
    let loads = tilted(&loads, 3.0);
    let (pieces, area, inside, outside) = check_exact(&p, &loads, 25);
    assert_eq!((pieces, area, inside), (0, 0.0, 0));
    assert!(outside > 300, "{outside}");
    let e = polygon(equilibrium_region(&p, &loads).unwrap());
    let g = guaranteed_rays(&p, &loads, &e, 16).unwrap();
    let GuaranteedRegion::NoneFound { tried } = g else {
        panic!("{g:?}");
    };
    assert!(tried > 100, "{tried}");
}

#[test]
fn under_case1_torque_with_more_friction_the_exact_region_has_a_hole_and_matches_the_vertex_test() {
    // At μ = 0.5 part of the region is guaranteed, but not over the centre
    // contact, where one distribution puts all the weight on it and its
    // friction has no moment about its own point (docs/regions.md).
    let (p, loads) = shipped_case1(Some(0.5));
    let (pieces, area, inside, outside) = check_exact(&p, &loads, 40);
    assert!(pieces >= 4 && area > 0.0, "{pieces} {area}");
    assert!(inside > 50 && outside > 50, "{inside} {outside}");
    let centre = p.contacts().frames()[4].position;
    let g = guaranteed_stability(
        &p,
        &reaction(
            &p,
            &moved(&loads, [centre[0], centre[1], loads.center_of_mass[2]]),
        ),
    )
    .unwrap();
    assert!(!g.is_guaranteed());
}

#[test]
fn tilted_case1_with_more_friction_has_exact_pieces_the_vertex_test_agrees_with() {
    let (p, loads) = shipped_case1(Some(0.5));
    let loads = tilted(&loads, 10.0);
    let (pieces, area, inside, outside) = check_exact(&p, &loads, 40);
    assert!(pieces >= 1 && area > 0.0, "{pieces} {area}");
    assert!(inside > 20 && outside > 20, "{inside} {outside}");
    // Tilting moves the region: not the level one's pieces.
    let (_, level_area, _, _) = check_exact(&p, &shipped_case1(Some(0.5)).1, 10);
    assert!(
        (area - level_area).abs() > 1e-3 * level_area,
        "{area} {level_area}"
    );
}

#[test]
fn tilted_case1_with_more_friction_each_ray_brackets_the_region_with_re_checked_evidence() {
    let (p, loads) = shipped_case1(Some(0.5));
    let cut = check_rays(&p, &tilted(&loads, 10.0), 24);
    assert!(cut >= 4, "{cut}");
}

/// A square with a lateral push that friction holds everywhere.
fn pushed_square() -> (ContactProblem, Loads) {
    let p = square(0.1, 0.4);
    let mut loads = Loads::weight(2.0, [0.05, 0.05, 0.08]);
    loads.forces.push(PointForce {
        force: [4.0, 1.5, 0.0],
        point: [0.05, 0.05, 0.08],
    });
    (p, loads)
}

#[test]
fn under_a_lateral_push_friction_holds_everywhere_the_exact_region_is_the_equilibrium_region() {
    // 4.3 N against μ·W = 7.8 N: the pieces fill E.
    let (p, loads) = pushed_square();
    let (_, area, inside, outside) = check_exact(&p, &loads, 20);
    let e = polygon(equilibrium_region(&p, &loads).unwrap());
    let ev: Vec<[f64; 2]> = e
        .vertices
        .iter()
        .map(|v| uv(&e, loads.center_of_mass, v.com))
        .collect();
    let n = ev.len();
    let e_area: f64 = 0.5
        * (0..n)
            .map(|k| ev[k][0] * ev[(k + 1) % n][1] - ev[k][1] * ev[(k + 1) % n][0])
            .sum::<f64>();
    assert!(
        (area - e_area.abs()).abs() <= 1e-9 * e_area.abs(),
        "{area} vs {e_area}"
    );
    assert!(inside > 200 && outside == 0, "{inside} {outside}");
}

#[test]
fn tilted_under_a_lateral_push_the_exact_pieces_fill_the_region_and_each_ray_reaches_its_edge() {
    let (p, loads) = pushed_square();
    assert_eq!(check_rays(&p, &tilted(&loads, 2.0), 16), 0);
    let (_, _, inside, outside) = check_exact(&p, &tilted(&loads, 2.0), 20);
    assert!(inside > 200 && outside == 0, "{inside} {outside}");
}

#[test]
fn a_motion_instant_has_its_exact_region_level_and_tilted_and_its_rays() {
    let sc = crate::motion_support::scenario("case3-2c1l.toml");
    let model = sc.build().unwrap();
    let mut ws = model.workspace();
    let loads = model.loads_at(&mut ws, 8.0).unwrap();
    check_exact(model.problem(), &loads, 20);
    check_exact(model.problem(), &tilted(&loads, 5.0), 20);
    check_rays(model.problem(), &tilted(&loads, 5.0), 12);
}

/// `runs` random contact sets and loads (3–7 contacts, pyramids of 4–8
/// faces, a lateral push and a torque, scenes up to 10⁴ contact radii from
/// the origin; gravity up to 25° off the normal when `tilt`), each region
/// checked by [`check_exact`]; returns how many have a guaranteed part.
fn random_exact_regions(seed: u64, runs_wanted: usize, tilt: bool) -> usize {
    use rand::{Rng, SeedableRng};
    let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
    let (mut nonempty, mut runs) = (0, 0);
    while runs < runs_wanted {
        let n = rng.random_range(3..=7);
        let scale = 10f64.powf(rng.random_range(-2.0..2.0));
        let far = 10f64.powf(rng.random_range(0.0..4.0)) * scale;
        let pts: Vec<[f64; 3]> = (0..n)
            .map(|_| {
                [
                    far + scale * rng.random_range(-1.0..1.0),
                    -far + scale * rng.random_range(-1.0..1.0),
                    0.0,
                ]
            })
            .collect();
        let mu = rng.random_range(0.2..1.0);
        let faces = [4, 6, 8][rng.random_range(0..3)];
        let Ok(set) = ContactSet::on_ground(&pts, mu) else {
            continue;
        };
        let p = ContactProblem::new(set, FrictionModel::pyramid(faces).unwrap());
        let m = 10f64.powf(rng.random_range(-2.0..3.0));
        let c = p.contacts().centroid();
        let com = [c[0], c[1], scale * rng.random_range(0.1..1.0)];
        let mut loads = Loads::weight(m, com);
        let w = m * 9.81 * mu;
        loads.forces.push(PointForce {
            force: [
                w * rng.random_range(-0.4..0.4),
                w * rng.random_range(-0.4..0.4),
                0.0,
            ],
            point: [c[0], c[1], com[2]],
        });
        loads
            .moments
            .push([0.0, 0.0, w * scale * rng.random_range(-0.1..0.1)]);
        if tilt {
            let (off, about) = (
                rng.random_range(0.0..25f64).to_radians(),
                rng.random_range(0.0..std::f64::consts::TAU),
            );
            let g = steadfast::loads::STANDARD_GRAVITY;
            loads.gravity = [
                g * off.sin() * about.cos(),
                g * off.sin() * about.sin(),
                -g * off.cos(),
            ];
        }
        let Ok(region) = equilibrium_region(&p, &loads) else {
            continue;
        };
        if !matches!(region, steadfast::stability::Region::Polygon { .. }) {
            continue;
        }
        runs += 1;
        let (pieces, _, inside, _) = check_exact(&p, &loads, 20);
        nonempty += usize::from(pieces > 0 && inside > 0);
    }
    nonempty
}

#[test]
fn random_contacts_and_loads_give_exact_regions_the_vertex_test_agrees_with() {
    let nonempty = random_exact_regions(11, 100, false);
    assert!(nonempty >= 30, "{nonempty} of 100 with a guaranteed part");
}

#[test]
fn random_tilted_planes_give_exact_regions_the_vertex_test_agrees_with() {
    let nonempty = random_exact_regions(12, 60, true);
    assert!(nonempty >= 15, "{nonempty} of 60 with a guaranteed part");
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

/// `c` moved by `d` along the region's axes.
fn shifted(e: &EquilibriumRegion, c: [f64; 3], d: [f64; 2]) -> [f64; 3] {
    std::array::from_fn(|k| c[k] + d[0] * e.axes[0][k] + d[1] * e.axes[1][k])
}

#[test]
fn depth_in_the_guaranteed_region_is_how_far_the_com_may_move_and_stay_guaranteed() {
    // Case 1 at μ = 0.5, level and tilted 10°: pieces with a hole. At each
    // grid point of E with depth d, the CoMs 0.9 |d| away in 16 directions
    // are all guaranteed (d > 0) or all not (d < 0), and one CoM 1.1 |d|
    // away (scanning 720 directions) is on the other side.
    for loads in [
        shipped_case1(Some(0.5)).1,
        tilted(&shipped_case1(Some(0.5)).1, 10.0),
    ] {
        let (p, _) = shipped_case1(Some(0.5));
        let e = polygon(equilibrium_region(&p, &loads).unwrap());
        let g = guaranteed_region(&p, &loads, &e, 16).unwrap();
        assert!(matches!(g, GuaranteedRegion::Exact { .. }), "{g:?}");
        let test = |c: [f64; 3]| {
            guaranteed_stability(&p, &reaction(&p, &moved(&loads, c)))
                .unwrap()
                .is_guaranteed()
        };
        let c0 = loads.center_of_mass;
        let ev: Vec<[f64; 2]> = e.vertices.iter().map(|v| uv(&e, c0, v.com)).collect();
        let (lo, hi) = ev.iter().fold(
            ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]),
            |(lo, hi), q| {
                (
                    [lo[0].min(q[0]), lo[1].min(q[1])],
                    [hi[0].max(q[0]), hi[1].max(q[1])],
                )
            },
        );
        let side = 9;
        let (mut inside, mut outside) = (0, 0);
        for i in 0..side {
            for j in 0..side {
                let q = [
                    lo[0] + (hi[0] - lo[0]) * (i as f64 + 0.5) / side as f64,
                    lo[1] + (hi[1] - lo[1]) * (j as f64 + 0.5) / side as f64,
                ];
                if signed_distance(&ev, q) > -1e-4 {
                    continue;
                }
                let c = shifted(&e, c0, q);
                let d = g.depth(&e, c).unwrap();
                if d.abs() < 1e-6 {
                    continue;
                }
                let ring = |r: f64, n: usize| {
                    (0..n).map(move |k| {
                        let a = std::f64::consts::TAU * k as f64 / n as f64;
                        [r * a.cos(), r * a.sin()]
                    })
                };
                let here = d > 0.0;
                assert_eq!(test(c), here, "{c:?} at depth {d}");
                for s in ring(0.9 * d.abs(), 16) {
                    let x = shifted(&e, c, s);
                    assert_eq!(test(x), here, "{x:?} within {d} of {c:?}");
                }
                // Beyond |d| the other side is near: the boundary point at
                // distance |d| lies in one of the directions scanned.
                let crossed = ring(1.1 * d.abs(), 720).any(|s| test(shifted(&e, c, s)) != here);
                assert!(crossed, "nothing changes 1.1·{d} m from {c:?}");
                if here {
                    inside += 1;
                } else {
                    outside += 1;
                }
            }
        }
        assert!(inside >= 3 && outside >= 3, "{inside} {outside}");
    }
    // Without tangential load the guaranteed region is E and so is its depth.
    let p = square(0.06, 0.5);
    let loads = Loads::weight(1.0, [0.02, 0.03, 0.04]);
    let e = polygon(equilibrium_region(&p, &loads).unwrap());
    let g = guaranteed_region(&p, &loads, &e, 16).unwrap();
    assert_eq!(
        g.depth(&e, loads.center_of_mass),
        Some(e.depth(loads.center_of_mass))
    );
    // Where friction holds everywhere the pieces fill E: across the lines
    // between cells the depth is E's, not the distance to those lines.
    let (p, loads) = pushed_square();
    let e = polygon(equilibrium_region(&p, &loads).unwrap());
    let g = guaranteed_region(&p, &loads, &e, 16).unwrap();
    let GuaranteedRegion::Exact { pieces, .. } = &g else {
        panic!("{g:?}");
    };
    assert!(pieces.len() >= 2, "{}", pieces.len());
    for k in 0..20 {
        let c = [0.01 + 0.004 * k as f64, 0.05 + 0.001 * k as f64, 0.08];
        let (want, got) = (e.depth(c), g.depth(&e, c).unwrap());
        if want > 0.0 {
            assert!((got - want).abs() <= 1e-9, "{c:?}: {got} vs {want}");
        }
    }
    // An empty region has no depth.
    let (p, loads) = shipped_case1(None);
    let e = polygon(equilibrium_region(&p, &loads).unwrap());
    let g = guaranteed_region(&p, &loads, &e, 16).unwrap();
    assert_eq!(g.depth(&e, loads.center_of_mass), None);
}
