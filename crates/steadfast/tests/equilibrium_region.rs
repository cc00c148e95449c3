//! The equilibrium region of the CoM: exact on the support polygon of a
//! flat square, and on random contact sets (flat, tilted, non-coplanar,
//! lateral loads) every CoM well inside is potentially stable and every CoM
//! well outside is not, by the general solver.

use rand::Rng;
use steadfast::contact::{Contact, ContactProblem, ContactSet, FrictionModel};
use steadfast::loads::{Loads, PointForce};
use steadfast::stability::{equilibrium_region, potential_stability, Region};

use crate::common::rng;
use crate::region_support::polygon;

#[test]
fn a_square_under_its_weight_alone_has_the_square_as_its_region() {
    let d = 0.06;
    let corners = [[0.0, 0.0, 0.0], [d, 0.0, 0.0], [d, d, 0.0], [0.0, d, 0.0]];
    let set = ContactSet::on_ground(&corners, 0.5).unwrap();
    for model in ["pyramid:4", "pyramid:8", "outer:6"] {
        let problem = ContactProblem::new(set.clone(), model.parse().unwrap());
        let loads = Loads::weight(1.0, [0.02, 0.03, 0.04]);
        let r = polygon(equilibrium_region(&problem, &loads).unwrap());
        assert_eq!(r.vertices.len(), 4, "{model}: {:?}", r.vertices);
        for c in &corners {
            assert!(
                r.vertices
                    .iter()
                    .any(|v| (v.com[0] - c[0]).abs() < 1e-9 && (v.com[1] - c[1]).abs() < 1e-9),
                "{model}: corner {c:?} missing from {:?}",
                r.vertices
            );
        }
        // The CoM keeps its height; each vertex holds with its own forces.
        for v in &r.vertices {
            assert!((v.com[2] - 0.04).abs() < 1e-12);
            assert_eq!(v.forces.len(), 4);
        }
        assert_eq!(r.edges.len(), 4);
    }
}

/// The depth of a CoM in the square's region is its distance to the nearest
/// side inside and minus its distance beyond a side outside, and it does not
/// change when the whole scene moves 10 km away.
#[test]
fn depth_in_the_square_region_is_the_distance_to_its_nearest_side() {
    let d = 0.06;
    for shift in [0.0, 1e4] {
        let corners = [[0.0, 0.0, 0.0], [d, 0.0, 0.0], [d, d, 0.0], [0.0, d, 0.0]]
            .map(|c| [c[0] + shift, c[1] - shift, c[2]]);
        let set = ContactSet::on_ground(&corners, 0.5).unwrap();
        let problem = ContactProblem::new(set, "pyramid:4".parse().unwrap());
        let at = |x: f64, y: f64| [x + shift, y - shift, 0.04];
        let loads = Loads::weight(1.0, at(0.02, 0.03));
        let r = polygon(equilibrium_region(&problem, &loads).unwrap());
        for (x, y, want) in [
            (0.02, 0.03, 0.02),
            (0.03, 0.03, 0.03),
            (0.05, 0.055, 0.005),
            (0.07, 0.03, -0.01),
            (0.03, -0.002, -0.002),
        ] {
            let got = r.depth(at(x, y));
            assert!(
                (got - want).abs() <= 1e-9 * (1.0 + shift / d) * d,
                "shift {shift}: depth at ({x}, {y}) is {got}, want {want}"
            );
        }
    }
}

/// Whether p (plane coordinates, m, relative to the given CoM) lies inside
/// the polygon by more than `margin` (> 0), outside by more (< 0), or near
/// an edge (0).
fn side(
    r: &steadfast::stability::EquilibriumRegion,
    com0: [f64; 3],
    q: [f64; 3],
    margin: f64,
) -> i32 {
    let [u, v] = r.axes;
    let proj = |x: [f64; 3]| {
        let d = [x[0] - com0[0], x[1] - com0[1], x[2] - com0[2]];
        [
            d[0] * u[0] + d[1] * u[1] + d[2] * u[2],
            d[0] * v[0] + d[1] * v[1] + d[2] * v[2],
        ]
    };
    let p = proj(q);
    let n = r.vertices.len();
    let mut inside = true;
    for (k, e) in r.edges.iter().enumerate() {
        let a = proj(r.vertices[k % n].com);
        let s = e.normal[0] * (p[0] - a[0]) + e.normal[1] * (p[1] - a[1]);
        if s > margin {
            return -1;
        }
        if s > -margin {
            inside = false;
        }
    }
    i32::from(inside)
}

#[test]
fn random_contact_sets_classify_the_com_as_the_general_solver_does() {
    let mut rng = rng(26);
    let (mut polygons, mut compared) = (0, 0);
    for _ in 0..200 {
        let n = rng.random_range(3..=7);
        let general = rng.random_bool(0.4);
        let contacts: Vec<Contact> = (0..n)
            .map(|_| {
                let mut c =
                    Contact::ground([rng.random_range(0.0..0.1), rng.random_range(0.0..0.1), 0.0]);
                if general {
                    c.position[2] = rng.random_range(-0.03..0.03);
                    c.normal = [
                        rng.random_range(-0.5..0.5),
                        rng.random_range(-0.5..0.5),
                        1.0,
                    ];
                }
                c
            })
            .collect();
        let Ok(set) = ContactSet::new(&contacts, rng.random_range(0.2..0.9)) else {
            continue;
        };
        let model: FrictionModel = ["pyramid:4", "pyramid:8", "outer:4"][rng.random_range(0..3)]
            .parse()
            .unwrap();
        let problem = ContactProblem::new(set, model);
        let c = problem.contacts().centroid();
        let com0 = [c[0], c[1], c[2] + rng.random_range(0.01..0.08)];
        let mut loads = Loads::weight(rng.random_range(0.1..3.0), com0);
        if rng.random_bool(0.5) {
            let w = loads.mass * 9.80665;
            loads.forces.push(PointForce {
                force: [
                    rng.random_range(-0.2..0.2) * w,
                    rng.random_range(-0.2..0.2) * w,
                    0.0,
                ],
                point: [c[0], c[1], c[2] + 0.05],
            });
        }
        let r = match equilibrium_region(&problem, &loads).unwrap() {
            Region::Polygon { region } => region,
            // Nothing to compare the grid with; the empty answer is checked
            // at the given CoM below.
            Region::Empty { .. } => {
                let re = loads.ground_reaction(problem.origin()).unwrap();
                assert!(!potential_stability(&problem, &problem.denoised(re)).is_stable());
                continue;
            }
            other => panic!("{other:?}"),
        };
        polygons += 1;
        // A grid over the footprint and around it.
        let margin = 1e-6 * 0.1;
        for i in 0..9 {
            for j in 0..9 {
                let q = [
                    -0.02 + 0.14 * i as f64 / 8.0,
                    -0.02 + 0.14 * j as f64 / 8.0,
                    com0[2],
                ];
                let s = side(&r, com0, q, margin);
                if s == 0 {
                    continue;
                }
                let moved = Loads {
                    center_of_mass: q,
                    ..loads.clone()
                };
                let re = problem.denoised(moved.ground_reaction(problem.origin()).unwrap());
                let v = potential_stability(&problem, &re);
                if v.is_stable() || v.is_unstable() {
                    compared += 1;
                    assert_eq!(v.is_stable(), s > 0, "CoM {q:?} side {s}, region {r:?}");
                }
            }
        }
    }
    assert!(
        polygons >= 100 && compared >= 5000,
        "{polygons} polygons, {compared} points"
    );
}

#[test]
fn the_cone_and_a_weightless_body_are_refused_by_field() {
    let set = ContactSet::on_ground(&[[0.0; 3], [0.1, 0.0, 0.0], [0.0, 0.1, 0.0]], 0.5).unwrap();
    let cone = ContactProblem::new(set.clone(), FrictionModel::Cone);
    let e = equilibrium_region(&cone, &Loads::weight(1.0, [0.02, 0.02, 0.05])).unwrap_err();
    assert_eq!(e.field(), "friction");
    let p = ContactProblem::new(set, "pyramid:4".parse().unwrap());
    let e = equilibrium_region(&p, &Loads::weight(0.0, [0.02, 0.02, 0.05])).unwrap_err();
    assert_eq!(e.field(), "loads.mass");
}

#[test]
fn the_ps_map_of_case1_equals_the_static_analysis_at_its_points() {
    use steadfast::analysis::StaticOptions;
    use steadfast::scenario::Scenario;
    use steadfast::stability::{percentage_map, PercentageOptions};
    let sc: Scenario = toml::from_str(&crate::motion_support::text("case1-torque.toml")).unwrap();
    let problem = sc.problem().unwrap();
    let loads = sc.movable_loads().unwrap();
    let r = polygon(equilibrium_region(&problem, &loads).unwrap());
    let map = percentage_map(&problem, &loads, &r, 7, &PercentageOptions::default()).unwrap();
    assert_eq!(map.values.len(), 49);
    let [u, v] = map.axes;
    let (mut inside, mut outside) = (0, 0);
    for j in 0..7 {
        for i in 0..7 {
            let (a, b) = (i as f64 * map.step[0], j as f64 * map.step[1]);
            let com: Vec<f64> = (0..3)
                .map(|k| map.origin[k] + a * u[k] + b * v[k])
                .collect();
            let mut moved = sc.clone();
            moved.loads.as_mut().unwrap().center_of_mass = [com[0], com[1], com[2]];
            let report = moved
                .analyze_static(None, &StaticOptions::default())
                .unwrap();
            let want = report.percentage.percentage().unwrap().value;
            assert_eq!(map.values[j * 7 + i], want, "point ({i}, {j})");
            if want.is_some_and(|p| p > 0.0) {
                inside += 1;
            } else {
                outside += 1;
            }
        }
    }
    // The diamond's bounding box holds points on both sides.
    assert!(
        inside > 5 && outside > 5,
        "{inside} inside, {outside} outside"
    );
    let e = percentage_map(&problem, &loads, &r, 1, &PercentageOptions::default()).unwrap_err();
    assert_eq!(e.field(), "side");
}

#[test]
fn two_contacts_under_their_weight_give_the_segment_between_them() {
    // Two ground points: the CoM must lie above the segment joining them.
    let set = ContactSet::on_ground(&[[0.0; 3], [0.1, 0.0, 0.0]], 0.5).unwrap();
    let p = ContactProblem::new(set, "pyramid:4".parse().unwrap());
    let r = polygon(equilibrium_region(&p, &Loads::weight(1.0, [0.03, 0.0, 0.05])).unwrap());
    let mut xs: Vec<f64> = r.vertices.iter().map(|v| v.com[0]).collect();
    xs.sort_by(f64::total_cmp);
    assert_eq!(xs.len(), 2, "{:?}", r.vertices);
    assert!(xs[0].abs() < 1e-9 && (xs[1] - 0.1).abs() < 1e-9, "{xs:?}");
    assert!(r.vertices.iter().all(|v| v.com[1].abs() < 1e-9));
    assert_eq!(r.edges.len(), 2);
}

#[test]
fn a_lateral_push_no_friction_can_hold_leaves_the_region_empty_with_a_certificate() {
    let d = 0.06;
    let corners = [[0.0, 0.0, 0.0], [d, 0.0, 0.0], [d, d, 0.0], [0.0, d, 0.0]];
    let set = ContactSet::on_ground(&corners, 0.2).unwrap();
    let p = ContactProblem::new(set, "pyramid:4".parse().unwrap());
    let mut loads = Loads::weight(1.0, [0.03, 0.03, 0.03]);
    // A push of half the weight at the CoM's height: μ = 0.2 cannot hold it
    // wherever the CoM is.
    loads.forces.push(PointForce {
        force: [0.5 * 9.80665, 0.0, 0.0],
        point: [0.03, 0.03, 0.03],
    });
    match equilibrium_region(&p, &loads).unwrap() {
        Region::Empty { certificate } => assert!(certificate.iter().any(|c| *c != 0.0)),
        other => panic!("{other:?}"),
    }
}

#[test]
fn a_monte_carlo_ps_map_brackets_the_exact_map_at_its_points() {
    use steadfast::scenario::Scenario;
    use steadfast::stability::{percentage_map, Method, PercentageMethod, PercentageOptions};
    // Case 1 at μ = 0.5 (n_z = 2): exact by default, forced to Monte Carlo
    // here, so that both maps exist on one grid.
    let text = crate::motion_support::text("case1-torque.toml").replace("mu = 0.3", "mu = 0.5");
    let sc: Scenario = toml::from_str(&text).unwrap();
    let problem = sc.problem().unwrap();
    let loads = sc.movable_loads().unwrap();
    let r = polygon(equilibrium_region(&problem, &loads).unwrap());
    let side = 12;
    let exact = percentage_map(&problem, &loads, &r, side, &PercentageOptions::default()).unwrap();
    assert_eq!(exact.methods.len(), 1);
    assert_eq!(exact.methods[0].method, PercentageMethod::Exact);
    assert_eq!(exact.methods[0].points, side * side);
    for (v, i) in exact.values.iter().zip(&exact.intervals) {
        assert_eq!(v.map(|v| [v, v]), *i);
    }
    let mc = PercentageOptions::with_method(Method::MonteCarlo {
        samples: 20_000,
        seed: 7,
    });
    let map = percentage_map(&problem, &loads, &r, side, &mc).unwrap();
    assert_eq!(map.intervals.len(), side * side);
    let sampled = map
        .methods
        .iter()
        .find(|m| m.method == PercentageMethod::MonteCarlo)
        .map_or(0, |m| m.points);
    assert_eq!(
        map.methods.iter().map(|m| m.points).sum::<usize>(),
        side * side
    );
    // Where V_N has volume and PS lies strictly between 0 and 100 %, the
    // estimate comes with a 95 % interval: the exact value should fall in
    // about 95 % of them, and every estimate lies in its own.
    let (mut inner, mut covered) = (0, 0);
    for k in 0..side * side {
        let (Some(want), Some(got), Some([lo, hi])) =
            (exact.values[k], map.values[k], map.intervals[k])
        else {
            continue;
        };
        // (to rounding: a Wilson bound at 0 or 100 % is computed.)
        let within = |x: f64| lo - 1e-9 <= x && x <= hi + 1e-9;
        assert!(within(got), "point {k}: {got} outside [{lo}, {hi}]");
        if want > 0.0 && want < 100.0 {
            inner += 1;
            assert!(hi - lo > 0.0 && hi - lo < 5.0, "point {k}: [{lo}, {hi}]");
            covered += usize::from(within(want));
        }
    }
    assert!(
        sampled >= inner && inner > 30,
        "{sampled} sampled, {inner} inner"
    );
    assert!(
        covered as f64 >= 0.85 * inner as f64,
        "{covered} of {inner} intervals hold the exact PS"
    );
}
