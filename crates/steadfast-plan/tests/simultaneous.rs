//! Simultaneous moves: the 3L3C translation by 4d with
//! runs of rotations merged, against the best sequential plan at the same T
//! and μ (16 s of 20 s: a 30 % saving is not reached by merging the
//! sequential plan, docs/planning.md); an independent replay of the merged
//! moves; the URDF tree of one rotation gives the chain's loads and a
//! merged move's tree ends where the lattice says; dependent rotations and
//! a merge that is not executable stay apart.

use steadfast::motion::{AnalysisOptions, MotionScenario, PotentialOnly};
use steadfast::urdf::UrdfMotionScenario;
use steadfast_plan::constraints::connected;
use steadfast_plan::moves::rotation;
use steadfast_plan::simultaneous::{combine, scenario, urdf, StepKind};
use steadfast_plan::{
    apply, configuration_bodies, motion_scenario, plan, Configuration, Goal, Joint, Move,
    PlanProblem, PlanResult, Schedule, StepScenario,
};

const ROOT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../scenarios/planning/");

fn load(name: &str) -> PlanProblem {
    let text = std::fs::read_to_string(format!("{ROOT}{name}")).unwrap();
    toml::from_str(&text).unwrap()
}

/// The plan of `3l3c-translate-simultaneous.toml`, searched once.
fn translate_plan() -> (PlanProblem, PlanResult) {
    static PLAN: std::sync::OnceLock<(PlanProblem, PlanResult)> = std::sync::OnceLock::new();
    PLAN.get_or_init(|| {
        let p = load("3l3c-translate-simultaneous.toml");
        let r = plan(&p).unwrap();
        (p, r)
    })
    .clone()
}

/// The parts at either side of a joint, from the link's own geometry (cube
/// i, or section n_cubes + 2l + s).
fn pivot_parts(c: &Configuration, link: usize, joint: Joint) -> Vec<usize> {
    let nc = c.cubes.len();
    let k = &c.links[link];
    let cube = |p: [i32; 3]| c.cubes.iter().position(|&q| q == p);
    let a = [k.a[0] + k.na[0], k.a[1] + k.na[1], k.a[2] + k.na[2]];
    let b = [k.b[0] + k.nb[0], k.b[1] + k.nb[1], k.b[2] + k.nb[2]];
    let mut v = match joint {
        Joint::J1 => vec![nc + 2 * link],
        Joint::J2 => vec![nc + 2 * link, nc + 2 * link + 1],
        Joint::J3 => vec![nc + 2 * link + 1],
    };
    v.extend(match joint {
        Joint::J1 => cube(a),
        Joint::J3 => cube(b),
        Joint::J2 => None,
    });
    v
}

#[test]
fn three_l_three_c_translation_with_simultaneous_moves_takes_16_of_the_sequential_20_s() {
    let (p, r) = translate_plan();
    assert!(r.executable && r.optimal, "{:?}", r.outcome);
    let t = p.duration.unwrap();
    // The best sequential plan at this T: the fewest 90° rotations (proved
    // optimal), each taking T (eq. 5.32 over T per 90°).
    assert_eq!(r.total_rotations, 10);
    assert_eq!(r.total_duration, r.total_rotations as f64 * t);
    let s = r.schedule.as_ref().expect("a schedule");
    let summary: Vec<String> = s
        .moves
        .iter()
        .map(|m| {
            format!(
                "{:?}{:?}",
                m.kind,
                m.joints
                    .iter()
                    .map(|j| (j.link, j.joint, j.to))
                    .collect::<Vec<_>>()
            )
        })
        .collect();
    assert!(s.executable, "{summary:?}");
    assert_eq!(s.sequential_time, r.total_duration);
    // Durations are multiples of T: exact. Two merged pairs, each a joint
    // turning on a side another joint carries; a third candidate pair is
    // certified not executable and stays apart.
    assert_eq!(s.total_time, 8.0 * t, "{summary:?}");
    assert_eq!(s.simultaneous_moves, 2);
    assert_eq!(s.merges_tried, 3);
    assert!((s.saving - 0.2).abs() < 1e-12);
    assert_eq!(
        s.total_time,
        s.moves.iter().map(|m| m.duration).sum::<f64>()
    );
    for m in &s.moves {
        if let Some(st) = &m.stability {
            assert!(st.executable && st.unknown_instants == 0 && st.unstable_instants == 0);
        }
        let slowest = m.joints.iter().map(|j| j.duration).fold(0.0, f64::max);
        assert_eq!(m.duration, slowest);
    }
}

/// Replays the schedule from the start with the library's `apply` only:
/// every step reaches the configuration it reports, the last one the goal;
/// the rotations of a simultaneous move turn disjoint sides, none moves a
/// part at another's joint, something that stays still stands on the
/// ground, and they reach the same configuration in either order.
#[test]
fn an_independent_replay_of_the_schedule_reaches_the_goal_with_tree_shaped_merged_moves() {
    let (p, r) = translate_plan();
    let s = r.schedule.unwrap();
    assert_eq!(replay(&p, &s), 2);
}

/// The replay of schedule `s` from `p`'s start (the test above): its
/// simultaneous moves, checked.
fn replay(p: &PlanProblem, s: &Schedule) -> usize {
    let mut c = p.start.clone();
    let mut merged = 0;
    for m in &s.moves {
        let next = match m.kind {
            StepKind::Attach | StepKind::Detach => {
                let (link, end) = (m.link.unwrap(), m.end.unwrap());
                let k = &c.links[link];
                let face = k.faces()[end];
                if m.kind == StepKind::Attach {
                    assert!(!k.attached[end] && c.cubes.contains(&face));
                    apply(&c, &Move::Attach { link, end }).unwrap()
                } else {
                    assert!(k.attached[end]);
                    apply(&c, &Move::Detach { link, end }).unwrap()
                }
            }
            StepKind::Rotate | StepKind::Simultaneous => {
                let moves: Vec<Move> = m
                    .joints
                    .iter()
                    .map(|j| Move::Rotate {
                        link: j.link,
                        joint: j.joint,
                        turns: (j.to - j.from) as i32 / 90,
                        side: j.side,
                    })
                    .collect();
                assert_eq!(moves.len() > 1, m.kind == StepKind::Simultaneous);
                let sides: Vec<Vec<bool>> = moves
                    .iter()
                    .map(|mv| rotation(&c, mv).unwrap().moving)
                    .collect();
                // Two sides are disjoint, or one holds the other whole; a
                // joint's parts are never both on one side, and the part it
                // stands on turns with the smallest side holding its own
                // side, or with none.
                let count = |v: &Vec<bool>| v.iter().filter(|&&b| b).count();
                let within = |a: &Vec<bool>, b: &Vec<bool>| (0..a.len()).all(|q| !a[q] || b[q]);
                for (i, mi) in moves.iter().enumerate() {
                    let Move::Rotate { link, joint, .. } = *mi else {
                        unreachable!()
                    };
                    for (j, sj) in sides.iter().enumerate() {
                        let meet = (0..sj.len()).any(|q| sides[i][q] && sj[q]);
                        assert!(
                            i == j
                                || !meet
                                || (sides[i] != *sj
                                    && (within(&sides[i], sj) || within(sj, &sides[i])))
                        );
                    }
                    let carrier = (0..sides.len())
                        .filter(|&j| j != i && within(&sides[i], &sides[j]))
                        .min_by_key(|&j| count(&sides[j]));
                    let pivots = pivot_parts(&c, link, joint);
                    let standing: Vec<usize> =
                        pivots.into_iter().filter(|&q| !sides[i][q]).collect();
                    assert!(!standing.is_empty(), "{mi:?} turns its own joint");
                    for q in standing {
                        let on = (0..sides.len())
                            .filter(|&j| sides[j][q])
                            .min_by_key(|&j| count(&sides[j]));
                        assert_eq!(on, carrier, "{mi:?} stands on the wrong side");
                    }
                }
                let n = c.cubes.len();
                let still_on_ground =
                    (0..n).any(|i| c.cubes[i][2] == 0 && !sides.iter().any(|s| s[i]));
                assert!(still_on_ground);
                // The innermost turn first, each about its axis in `c`,
                // gives the move's end; disjoint sides commute.
                let mut order: Vec<usize> = (0..moves.len()).collect();
                order.sort_by_key(|&i| sides[i].iter().filter(|&&b| b).count());
                let forward = order
                    .iter()
                    .fold(c.clone(), |x, &i| apply(&x, &moves[i]).unwrap());
                merged += usize::from(moves.len() > 1);
                // The library's own composition agrees.
                let together = combine(&c, &p.terrain, &moves).expect("combined");
                assert_eq!(together.after, forward);
                forward
            }
        };
        assert_eq!(next, m.after);
        assert!(connected(&next), "the assembly splits");
        c = next;
    }
    assert_eq!(merged, s.simultaneous_moves);
    let Goal::Translate { cells, rise } = p.goal else {
        panic!("a translation")
    };
    assert_eq!(c.canonical(), p.start.translated(cells, rise).canonical());
    merged
}

/// Every simultaneous move, written out as its URDF scenario (TOML) and
/// read back, is executable at the default bisection tolerance, as
/// `steadfast analyze` checks it.
#[test]
fn every_simultaneous_move_reread_from_its_files_is_executable() {
    let (_, r) = translate_plan();
    reread(&r.schedule.unwrap());
}

/// Each simultaneous move of `s` through TOML and back, analysed.
fn reread(s: &Schedule) {
    let mut seen = 0;
    for m in &s.moves {
        let Some(StepScenario::Tree(sc, text)) = &m.scenario else {
            continue;
        };
        let back: UrdfMotionScenario = toml::from_str(&toml::to_string(&**sc).unwrap()).unwrap();
        let model = back.build(text).unwrap();
        assert_eq!(model.joint_names().len(), m.joints.len());
        let a = model
            .analyze(&PotentialOnly, &AnalysisOptions::default())
            .unwrap();
        assert!(a.executable());
        seen += 1;
    }
    assert_eq!(seen, s.simultaneous_moves);
}

/// One rotation written as the tree of a simultaneous move (its URDF) has
/// the ground loads of the I-Cubes chain scenario of the same rotation, at
/// every instant: the URDF writer puts every body, axis and inertia where
/// the chain has them.
#[test]
fn one_rotation_as_a_urdf_tree_gives_the_chain_loads_to_1e_9() {
    let (p, r) = translate_plan();
    let settings = p.settings().unwrap();
    let t = p.duration.unwrap();
    let mut c = p.start.clone();
    let mut checked = 0;
    for m in &r.moves {
        if let Some(rot) = rotation(&c, &m.step) {
            let chain: MotionScenario = motion_scenario(&c, &p.terrain, &rot, t, &settings);
            let together = combine(&c, &p.terrain, &[m.step]).unwrap();
            assert_eq!(together.after, m.after);
            let tree_sc = scenario(&c, &p.terrain, &together, t, &settings, "x");
            let text = urdf(&c, &together).unwrap();
            let a = chain.build().unwrap();
            let b = tree_sc.build(&text).unwrap();
            let (mut wa, mut wb) = (a.workspace(), b.workspace());
            for i in 0..=40 {
                let time = t * i as f64 / 40.0;
                let x = a.ground_reaction(&mut wa, time).unwrap();
                let y = b.ground_reaction(&mut wb, time).unwrap();
                for k in 0..3 {
                    assert!((x.force[k] - y.force[k]).abs() < 1e-9);
                    assert!((x.moment[k] - y.moment[k]).abs() < 1e-9);
                }
            }
            checked += 1;
        }
        c = m.after.clone();
    }
    assert_eq!(checked, 10);
}

/// The same joint twice, and a rotation whose joint another one carries,
/// are not independent: they are not merged.
#[test]
fn dependent_rotations_are_not_combined() {
    let p = load("3l3c-translate.toml");
    let c = &p.start;
    let all = steadfast_plan::successors(c, &p.terrain, 1);
    let rots: Vec<Move> = all
        .iter()
        .filter(|(m, _, _)| matches!(m, Move::Rotate { .. }))
        .map(|(m, _, _)| *m)
        .collect();
    assert!(!rots.is_empty());
    for m in &rots {
        assert!(combine(c, &p.terrain, &[*m, *m]).is_none());
        // Alone it combines into its own successor.
        let t = combine(c, &p.terrain, &[*m]).unwrap();
        assert_eq!(Some(t.after), apply(c, m));
    }
    // Pairs whose sides meet combine only nested: one side holds the
    // other whole, and the inner joint stands on the outer side.
    let mut rejected = 0;
    for m in &rots {
        for o in &rots {
            let (a, b) = (rotation(c, m).unwrap(), rotation(c, o).unwrap());
            let meet = (0..a.moving.len()).any(|q| a.moving[q] && b.moving[q]);
            let within = |x: &[bool], y: &[bool]| (0..x.len()).all(|q| !x[q] || y[q]);
            match combine(c, &p.terrain, &[*m, *o]) {
                None => rejected += usize::from(meet),
                Some(t) => {
                    assert!(!meet || within(&a.moving, &b.moving) || within(&b.moving, &a.moving));
                    assert!(a.moving != b.moving);
                    assert_eq!(
                        t.parents.iter().filter(|q| q.is_some()).count(),
                        usize::from(meet)
                    );
                }
            }
        }
    }
    assert!(rejected > rots.len());
}

/// The 8 corners of a box (edge lengths, centre, rotation rows whose
/// columns are its axes), sorted: equal for equal boxes whatever axes name
/// them.
fn corners(dims: [f64; 3], c: [f64; 3], r: &[[f64; 3]; 3]) -> Vec<[f64; 3]> {
    let mut out: Vec<[f64; 3]> = (0..8)
        .map(|m: usize| {
            std::array::from_fn(|i| {
                c[i] + (0..3)
                    .map(|k| {
                        let s = if m >> k & 1 == 1 { 0.5 } else { -0.5 };
                        s * dims[k] * r[i][k]
                    })
                    .sum::<f64>()
            })
        })
        .collect();
    // Sorted on a 1 nm grid, so that rounding noise does not reorder them.
    out.sort_by_key(|p| p.map(|v| (v * 1e9).round() as i64));
    out
}

/// Each merged move's URDF tree, posed at the end of its motion, puts every
/// body where the configuration it reaches has it: the nested joints'
/// origins, axes and angles compose as the lattice turns do. Each body's
/// collision box (what a URDF tool draws) is that body's box, at the start
/// and at the end.
#[test]
fn each_merged_tree_ends_with_the_bodies_of_the_configuration_it_reaches() {
    let (p, r) = translate_plan();
    let s = r.schedule.unwrap();
    let mut seen = 0;
    let mut from = p.start.clone();
    for m in &s.moves {
        let start = std::mem::replace(&mut from, m.after.clone());
        let Some(StepScenario::Tree(sc, text)) = &m.scenario else {
            continue;
        };
        let model = sc.build(text).unwrap();
        let mut ws = model.workspace();
        let before = configuration_bodies(&start);
        let want = configuration_bodies(&m.after);
        let nc = m.after.cubes.len();
        for (t, bodies) in [(0.0, &before), (m.duration, &want)] {
            for pose in model.link_poses(&mut ws, t).unwrap() {
                let part = pose.name.strip_prefix("cube").map_or_else(
                    || {
                        let rest = pose.name.strip_prefix("link").unwrap();
                        let (l, sec) = rest.split_once("_section").unwrap();
                        nc + 2 * (l.parse::<usize>().unwrap() - 1) + sec.parse::<usize>().unwrap()
                            - 1
                    },
                    |i| i.parse::<usize>().unwrap() - 1,
                );
                let b = &bodies[part];
                let steadfast::icubes::BodyInertia::Box { dims } = b.inertia else {
                    panic!("the I-Cubes bodies are boxes")
                };
                let drawn = pose.collision_box.expect("every body has its box");
                let (got, want) = (
                    corners(drawn.dims, drawn.center, &drawn.rotation),
                    corners(dims, b.center_of_mass, &b.orientation),
                );
                for (g, w) in got.iter().zip(&want) {
                    for k in 0..3 {
                        assert!(
                            (g[k] - w[k]).abs() < 1e-12,
                            "{} at {t}: {got:?} vs {want:?}",
                            pose.name
                        );
                    }
                }
            }
        }
        let poses = model.link_poses(&mut ws, m.duration).unwrap();
        assert_eq!(poses.len(), want.len());
        for pose in &poses {
            let part = if let Some(i) = pose.name.strip_prefix("cube") {
                i.parse::<usize>().unwrap() - 1
            } else {
                let rest = pose.name.strip_prefix("link").unwrap();
                let (l, sec) = rest.split_once("_section").unwrap();
                nc + 2 * (l.parse::<usize>().unwrap() - 1) + sec.parse::<usize>().unwrap() - 1
            };
            for k in 0..3 {
                assert!(
                    (pose.center[k] - want[part].center_of_mass[k]).abs() < 1e-12,
                    "{}: {:?} vs {:?}",
                    pose.name,
                    pose.center,
                    want[part].center_of_mass
                );
            }
        }
        seen += 1;
    }
    assert_eq!(seen, 2);
}

/// The plan of `3l3c-translate-time.toml` (objective `time`, the search
/// expanding simultaneous moves), searched once.
fn time_plan() -> (PlanProblem, PlanResult, f64) {
    static PLAN: std::sync::OnceLock<(PlanProblem, PlanResult, f64)> = std::sync::OnceLock::new();
    PLAN.get_or_init(|| {
        let p = load("3l3c-translate-time.toml");
        let t0 = std::time::Instant::now();
        let r = plan(&p).unwrap();
        (p, r, t0.elapsed().as_secs_f64())
    })
    .clone()
}

#[test]
fn three_l_three_c_translation_planned_for_time_with_simultaneous_moves_takes_12_of_the_sequential_20_s(
) {
    let (p, r, seconds) = time_plan();
    eprintln!("the least-time search took {seconds:.1} s: {:?}", r.search);
    assert!(r.executable && r.optimal, "{:?}", r.outcome);
    let t = p.duration.unwrap();
    let s = r.schedule.as_ref().expect("a schedule");
    // The reference: the fewest 90° rotations (10, proved optimal by the
    // sequential search at the same T and μ), each taking T.
    assert_eq!(s.sequential_time, 10.0 * t);
    // Six moves of one T each, every one turning two joints at once: 40 %
    // below the sequential 20 s, beyond the 30 % asked.
    assert_eq!(s.total_time, 6.0 * t);
    assert!(s.total_time <= 0.7 * s.sequential_time);
    assert!((s.saving - 0.4).abs() < 1e-12);
    assert_eq!(s.simultaneous_moves, 6);
    assert_eq!(r.cost, Some(s.total_time));
    assert_eq!(r.total_duration, s.total_time);
    assert_eq!(r.lower_bound, Some(s.total_time));
    assert!(s.executable);
    for m in &s.moves {
        if let Some(st) = &m.stability {
            assert!(st.executable && st.unknown_instants == 0 && st.unstable_instants == 0);
        }
        let slowest = m.joints.iter().map(|j| j.duration).fold(0.0, f64::max);
        assert_eq!(m.duration, slowest);
    }
    assert_eq!(
        s.total_time,
        s.moves.iter().map(|m| m.duration).sum::<f64>()
    );
    // `moves` lists the joints one at a time: 12 quarter turns.
    assert_eq!(r.total_rotations, 12);
}

#[test]
fn an_independent_replay_of_the_least_time_plan_reaches_the_goal_with_tree_shaped_moves() {
    let (p, r, _) = time_plan();
    assert_eq!(replay(&p, r.schedule.as_ref().unwrap()), 6);
}

#[test]
fn every_simultaneous_move_of_the_least_time_plan_reread_from_its_files_is_executable() {
    let (_, r, _) = time_plan();
    reread(r.schedule.as_ref().unwrap());
}

/// The L1 distance the farthest cube of `c` has to travel to the nearest of
/// `cells`.
fn farthest(c: &Configuration, cells: &[[i32; 3]]) -> i32 {
    c.cubes
        .iter()
        .map(|q| {
            cells
                .iter()
                .map(|g| (0..3).map(|i| (g[i] - q[i]).abs()).sum::<i32>())
                .min()
                .unwrap()
        })
        .max()
        .unwrap()
}

/// A simultaneous move of k joints moves every cube at most k·M·max |turns|
/// cells (L1), M the single-turn reach: on every set of up to three
/// rotations that `combine` accepts from the configurations of random walks
/// (180° turns included; triples on 3L3C, pairs on 4L4C).
#[test]
fn one_simultaneous_move_moves_no_cube_farther_than_k_times_the_reach_bound() {
    use steadfast_plan::search::reach_per_turn;
    use steadfast_plan::simultaneous::together_successors;
    let mut checked = [0usize; 4];
    // Triples on 3L3C; pairs on 4L4C (its triples take long to enumerate).
    for (file, seed, most, walks, steps) in [
        ("3l3c-translate.toml", 31u64, 3, 1, 12),
        ("4l4c-step-2d.toml", 32, 2, 2, 12),
    ] {
        let p = load(file);
        let reach = reach_per_turn(&p.start);
        let mut rng = seed.wrapping_mul(0x9e37_79b9_7f4a_7c15) | 1;
        for _ in 0..walks {
            let mut c = p.start.clone();
            for _ in 0..steps {
                let together = together_successors(&c, &p.terrain, 2, most);
                for t in &together {
                    let k = t.moves.len() as i32;
                    let turns = t.moves.iter().map(Move::rotations).max().unwrap() as i32;
                    for (a, b) in c.cubes.iter().zip(&t.after.cubes) {
                        let l1: i32 = (0..3).map(|i| (a[i] - b[i]).abs()).sum();
                        assert!(
                            l1 <= k * reach * turns,
                            "{file}: {:?} moves a cube {l1} cells (reach {reach})",
                            t.moves
                        );
                    }
                    checked[t.moves.len()] += 1;
                }
                let singles = steadfast_plan::successors(&c, &p.terrain, 2);
                let n = together.len() + singles.len();
                let k = (next(&mut rng) % n as u64) as usize;
                c = if k < together.len() {
                    together[k].after.clone()
                } else {
                    singles[k - together.len()].1.clone()
                };
            }
        }
    }
    assert!(checked[2] > 5_000 && checked[3] > 5_000, "{checked:?}");
}

/// h(u) ≤ cost(u, v) + h(v) on every edge the least-time search expands
/// (single moves and pairs), h = ⌈D/(2M)⌉·T_min with D recomputed here,
/// along random walks over those edges, toward the shipped goal and one
/// 24 cells away (where h takes several values); h = 0 at the goal.
#[test]
fn the_least_time_heuristic_is_consistent_on_every_edge_of_random_walks() {
    use steadfast_plan::timed::{timed_heuristic, timed_successors};
    let mut rng = 41u64.wrapping_mul(0x9e37_79b9_7f4a_7c15) | 1;
    let (mut edges, mut pairs) = (0usize, 0usize);
    for (far, walks) in [(4, 2), (24, 2)] {
        let mut p = load("3l3c-translate-time.toml");
        p.goal = Goal::Translate {
            cells: far,
            rise: 0,
        };
        let t = p.duration.unwrap();
        let goal = p.start.translated(far, 0).cubes;
        let h = |c: &Configuration| timed_heuristic(&p, farthest(c, &goal)).unwrap();
        assert_eq!(h(&p.start.translated(far, 0)), 0.0);
        for _ in 0..walks {
            let mut c = p.start.clone();
            for _ in 0..30 {
                let hu = h(&c);
                let next_states = timed_successors(&c, &p.terrain, p.max_turns);
                for (moves, turns, v) in &next_states {
                    assert!(hu <= *turns as f64 * t + h(v) + 1e-12, "{moves:?}");
                    edges += 1;
                    pairs += usize::from(moves.len() == 2);
                }
                let k = (next(&mut rng) % next_states.len() as u64) as usize;
                c = next_states[k].2.clone();
            }
        }
    }
    assert!(edges > 2_000 && pairs > 500, "{edges} edges, {pairs} pairs");
}

/// A small deterministic generator (no dependency): xorshift64*.
fn next(state: &mut u64) -> u64 {
    *state ^= *state >> 12;
    *state ^= *state << 25;
    *state ^= *state >> 27;
    state.wrapping_mul(0x2545_f491_4f6c_dd1d)
}

/// The backward half of the least-time search rests on this: every pair
/// it expands, u → v, has its inverse (each joint turned back on the same
/// side) accepted by `combine` from v, reaching u, and the inverse's
/// analysis gives the same verdict, instant by instant mirrored, as the
/// pair's (checked on a sample along random walks).
#[test]
fn the_inverse_of_every_pair_is_a_pair_from_its_end_with_the_same_verdict() {
    use steadfast_plan::simultaneous::certified_step;
    use steadfast_plan::timed::timed_successors;
    let p = load("3l3c-translate-time.toml");
    let t = p.duration.unwrap();
    let settings = p.settings().unwrap();
    let mut rng = 51u64.wrapping_mul(0x9e37_79b9_7f4a_7c15) | 1;
    let (mut pairs, mut analysed, mut executable) = (0usize, 0usize, 0usize);
    for _ in 0..3 {
        let mut c = p.start.clone();
        for _ in 0..20 {
            let next_states = timed_successors(&c, &p.terrain, p.max_turns);
            for (moves, _, v) in next_states.iter().filter(|e| e.0.len() == 2) {
                let back: Vec<Move> = moves
                    .iter()
                    .map(|m| match *m {
                        Move::Rotate {
                            link,
                            joint,
                            turns,
                            side,
                        } => Move::Rotate {
                            link,
                            joint,
                            turns: -turns,
                            side,
                        },
                        other => other,
                    })
                    .collect();
                let inverse = combine(v, &p.terrain, &back).expect("the inverse combines");
                assert_eq!(inverse.after, c);
                pairs += 1;
                if pairs % 7 == 0 {
                    let there = certified_step(&c, &p.terrain, moves, t, &settings)
                        .unwrap()
                        .unwrap();
                    let back = certified_step(v, &p.terrain, &back, t, &settings)
                        .unwrap()
                        .unwrap();
                    let (a, b) = (there.stability.unwrap(), back.stability.unwrap());
                    assert_eq!(a.executable, b.executable, "{moves:?}");
                    assert_eq!(a.instants, b.instants);
                    assert_eq!(a.unstable_instants, b.unstable_instants);
                    assert_eq!(a.unknown_instants, b.unknown_instants);
                    analysed += 1;
                    executable += usize::from(a.executable);
                }
            }
            let k = (next(&mut rng) % next_states.len() as u64) as usize;
            c = next_states[k].2.clone();
        }
    }
    assert!(
        pairs > 500 && analysed > 50 && executable > 5,
        "{pairs} pairs, {analysed} analysed, {executable} executable"
    );
}

/// With two T per 90° (or a goal that is not one configuration) the
/// least-time search runs forward: on the 3L3C detour at T = 1 or 2 s it
/// finds an executable plan, optimal over single moves and pairs, faster
/// than the best sequential one (the sequential time search at the same T
/// values), ending at the target.
#[test]
fn the_forward_least_time_search_plans_the_detour_with_two_durations() {
    let mut p = load("3l3c-detour.toml");
    p.objective = steadfast_plan::Objective::Time;
    p.duration = None;
    p.durations = Some(vec![1.0, 2.0]);
    p.simultaneous = true;
    let r = plan(&p).unwrap();
    assert!(r.executable && r.optimal, "{:?}", r.outcome);
    let s = r.schedule.as_ref().unwrap();
    assert!(s.executable);
    // One move of 1 s: link 3's J3 swings cube 1 up above the middle
    // one while its J1 turns the cube back, so that the cube travels
    // without turning; against 4 rotations of 1 s.
    assert_eq!((s.total_time, s.sequential_time), (1.0, 4.0), "{s:?}");
    assert_eq!(s.simultaneous_moves, 1);
    assert!(s.total_time <= s.sequential_time, "{s:?}");
    assert_eq!(r.cost, Some(s.total_time));
    let Goal::Target { configuration } = &p.goal else {
        panic!("a target")
    };
    let end = &s.moves.last().unwrap().after;
    assert_eq!(end.canonical(), configuration.canonical());
    for m in &s.moves {
        if let Some(st) = &m.stability {
            assert!(st.executable);
        }
    }
}

/// The robot a simultaneous move is certified on, built directly
/// (`simultaneous::robot`), is the robot its URDF text reads back as: on
/// every pair of rotations from the configurations of a random walk of
/// 3L3C, the ground loads at every grid instant agree to 1e-12 of the
/// weight and the verdicts are the same.
#[test]
fn a_move_certified_on_its_robot_built_directly_is_its_urdf_text_read_back() {
    use steadfast_plan::certify::{certify_model, MoveSettings};
    use steadfast_plan::simultaneous::{robot, together_successors};
    let p = load("3l3c-translate.toml");
    let settings: MoveSettings = p.settings().unwrap();
    let mut rng = 29u64.wrapping_mul(0x9e37_79b9_7f4a_7c15) | 1;
    let mut c = p.start.clone();
    let (mut checked, mut executable) = (0, 0);
    for _ in 0..8 {
        let together = together_successors(&c, &p.terrain, 2, 2);
        for t in &together {
            let sc = scenario(&c, &p.terrain, t, 2.0, &settings, "robot.urdf");
            let from_text = sc.build(&urdf(&c, t).unwrap()).unwrap();
            let direct = sc.build_robot(robot(&c, t).unwrap()).unwrap();
            let (mut wa, mut wb) = (from_text.workspace(), direct.workspace());
            let times: Vec<f64> = from_text.grid().times().collect();
            assert_eq!(times, direct.grid().times().collect::<Vec<_>>());
            for &time in &times {
                let a = from_text.ground_reaction(&mut wa, time).unwrap();
                let b = direct.ground_reaction(&mut wb, time).unwrap();
                let w = a.force[2].abs().max(1.0);
                for k in 0..3 {
                    assert!(
                        (a.force[k] - b.force[k]).abs() <= 1e-12 * w,
                        "{:?} at {time}",
                        t.moves
                    );
                    assert!(
                        (a.moment[k] - b.moment[k]).abs() <= 1e-12 * w,
                        "{:?} at {time}",
                        t.moves
                    );
                }
            }
            let (va, vb) = (
                certify_model(&from_text).unwrap(),
                certify_model(&direct).unwrap(),
            );
            assert_eq!(va, vb, "{:?}", t.moves);
            executable += usize::from(va.executable);
            checked += 1;
        }
        let singles = steadfast_plan::successors(&c, &p.terrain, 2);
        let k = (next(&mut rng) % singles.len() as u64) as usize;
        c = singles[k].1.clone();
    }
    assert!(
        checked > 100 && executable > 0,
        "{checked} pairs, {executable} executable"
    );
}
