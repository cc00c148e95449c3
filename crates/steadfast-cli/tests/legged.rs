//! Legged robots (scenarios/legged/): the shipped examples give the
//! intervals the guide documents with their stance kept, the stance check
//! catches a foot that lifts or slides, and bad stance input is named.

use std::path::PathBuf;

use crate::support::{root, steadfast};

fn run(args: &[&str]) -> (i32, String, String) {
    let out = steadfast(args);
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8(out.stdout).unwrap(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn json(file: &str) -> serde_json::Value {
    let (code, out, err) = run(&["analyze", file, "--format", "json"]);
    assert_eq!(code, 0, "{file}: {err}");
    serde_json::from_str(&out).unwrap()
}

fn intervals(doc: &serde_json::Value) -> Vec<(f64, f64, String)> {
    doc["intervals"]
        .as_array()
        .unwrap()
        .iter()
        .map(|i| {
            let f = |k: &str| i[k].as_f64().unwrap();
            (f("from"), f("to"), i["class"].as_str().unwrap().to_string())
        })
        .collect()
}

/// A shipped legged scenario rewritten by `edit`, beside a copy of its
/// files (the URDF and the CSV are named relative to it).
fn edited(file: &str, edit: impl Fn(String) -> String) -> String {
    // Tests run in parallel: a folder per edit.
    static EDITS: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let k = EDITS.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let src = root().join("scenarios/legged");
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("legged-{k}"));
    std::fs::create_dir_all(&dir).unwrap();
    for e in std::fs::read_dir(&src).unwrap() {
        let p = e.unwrap().path();
        if p.extension().is_some_and(|x| x == "urdf" || x == "csv") {
            std::fs::copy(&p, dir.join(p.file_name().unwrap())).unwrap();
        }
    }
    let text = std::fs::read_to_string(src.join(file)).unwrap();
    let out = dir.join(format!("edited-{file}"));
    std::fs::write(&out, edit(text)).unwrap();
    out.display().to_string()
}

#[test]
fn the_shipped_legged_examples_give_their_documented_intervals_with_the_stance_kept() {
    type Intervals = &'static [(f64, f64, &'static str)];
    let expect: [(&str, Intervals, bool); 6] = [
        ("quadruped-stand.toml", &[(0.0, 1.0, "guaranteed")], true),
        ("quadruped-lift-foot.toml", &[(0.0, 1.0, "unstable")], false),
        (
            "quadruped-step-1-shift.toml",
            &[(0.0, 1.5, "guaranteed")],
            true,
        ),
        ("quadruped-step-2-lift.toml", &[(0.0, 1.0, "partial")], true),
        ("biped-squat.toml", &[(0.0, 2.0, "guaranteed")], true),
        ("biped-weight-shift.toml", &[(0.0, 2.0, "guaranteed")], true),
    ];
    for (file, want, executable) in expect {
        let doc = json(&format!("scenarios/legged/{file}"));
        let got = intervals(&doc);
        assert_eq!(got.len(), want.len(), "{file}: {got:?}");
        for (g, w) in got.iter().zip(want) {
            assert!(
                (g.0 - w.0).abs() < 1e-9 && (g.1 - w.1).abs() < 1e-9 && g.2 == w.2,
                "{file}: {got:?}"
            );
        }
        assert_eq!(doc["executable"], executable, "{file}");
        let stance = &doc["stance"];
        assert_eq!(stance["slips"].as_array().unwrap().len(), 0, "{file}");
        // The inverse kinematics keeps the feet put between the 10 ms
        // samples too (h = 25 ms falls between them): the cubic
        // interpolation's error, far below the tolerance.
        let largest = stance["largest"]["displacement"].as_f64().unwrap();
        assert!(largest < 1e-9, "{file}: {largest}");
        assert_eq!(
            stance["links"].as_array().unwrap().len(),
            doc["contacts"].as_array().unwrap().len(),
            "{file}"
        );
        // The contacts are where the feet touch the ground at t = 0.
        for c in doc["contacts"].as_array().unwrap() {
            assert!(c[2].as_f64().unwrap().abs() < 1e-12, "{file}: {c}");
        }
    }
}

#[test]
fn a_stance_foot_that_lifts_makes_the_motion_not_executable_from_the_instant_it_leaves() {
    // The same lift with the lifting foot named in the stance.
    let file = edited("quadruped-lift-foot.toml", |t| {
        t.replace(
            r#"["FR_foot", "FL_foot", "RR_foot"]"#,
            r#"["FR_foot", "FL_foot", "RR_foot", "RL_foot"]"#,
        )
    });
    let doc = json(&file);
    assert_eq!(doc["executable"], false);
    let stance = &doc["stance"];
    let tol = stance["tolerance"].as_f64().unwrap();
    let slips = stance["slips"].as_array().unwrap();
    // From the first instant the quintic (eq. 5.32) has lifted the RL
    // foot past the tolerance to the end, every instant, the foot lifted.
    let n = doc["instants"].as_u64().unwrap() as usize;
    let first = n - slips.len();
    assert!((1..6).contains(&first), "{slips:?}");
    for (k, s) in slips.iter().enumerate() {
        assert_eq!(s["t"], doc["steps"][first + k]["t"]);
    }
    for s in slips {
        assert_eq!(s["link"], "RL_foot");
        assert!(s["displacement"].as_f64().unwrap() > tol);
        assert!(s["height"].as_f64().unwrap() > 0.0, "{s}");
    }
    let (code, out, _) = run(&["analyze", &file]);
    assert_eq!(code, 0);
    assert!(out.contains("a stance contact moved at"), "{out}");
    assert!(out.contains("executable: no"), "{out}");
}

#[test]
fn feet_carried_by_a_moving_base_slide_and_are_reported_at_ground_height() {
    // The body moves 5 cm forward with every joint held: the feet slide.
    let file = edited("quadruped-stand.toml", |t| {
        t.replace(
            "[motion]\n",
            "[robot.base]\nkind = \"trajectory\"\n\n[motion.base_x]\nkind = \"quintic\"\nq0 = 0.0\nqf = 0.05\nt_f = 1.0\n",
        )
    });
    let doc = json(&file);
    assert_eq!(doc["executable"], false);
    let slips = doc["stance"]["slips"].as_array().unwrap();
    assert!(!slips.is_empty());
    let last = slips.last().unwrap();
    assert!((last["t"].as_f64().unwrap() - 1.0).abs() < 1e-12);
    assert!((last["displacement"].as_f64().unwrap() - 0.05).abs() < 1e-9);
    assert!(last["height"].as_f64().unwrap().abs() < 1e-9, "{last}");
    // The joints are the base's six coordinates, then the URDF's.
    let joints = doc["joints"].as_array().unwrap();
    assert_eq!(joints[0], "base_x");
    assert_eq!(joints[5], "base_roll");
}

#[test]
fn the_stance_tolerance_is_relative_to_the_stance_and_is_a_field() {
    let doc = json("scenarios/legged/quadruped-stand.toml");
    let s = &doc["stance"];
    assert_eq!(s["relative_tolerance"].as_f64().unwrap(), 1e-3);
    // At least that share of the four feet's radius about their centroid
    // (the mass centre, 0.26 m above that centroid, is farther).
    let c = doc["contacts"].as_array().unwrap();
    let r = c[0][0].as_f64().unwrap().hypot(c[0][1].as_f64().unwrap());
    let tol = s["tolerance"].as_f64().unwrap();
    assert!(tol >= 1e-3 * r && tol < 1e-3 * 0.3, "{tol}");
    // A looser tolerance lets a small slide pass: 5 mm of body motion
    // against 1 cm allowed.
    let file = edited("quadruped-stand.toml", |t| {
        t.replace("mu = 0.6", "mu = 0.6\nstance_tolerance = 0.04").replace(
            "[motion]\n",
            "[robot.base]\nkind = \"trajectory\"\n\n[motion.base_x]\nkind = \"quintic\"\nq0 = 0.0\nqf = 0.005\nt_f = 1.0\n",
        )
    });
    let doc = json(&file);
    assert_eq!(doc["stance"]["slips"].as_array().unwrap().len(), 0);
}

#[test]
fn bad_stance_input_names_its_field() {
    type Edit = fn(String) -> String;
    let cases: [(&str, Edit, &str, &str); 7] = [
        (
            "quadruped-stand.toml",
            |t| t.replace(r#""FL_foot""#, r#""FL_toe""#),
            "contacts.links[1]",
            "not a link",
        ),
        (
            "quadruped-stand.toml",
            |t| t.replace(r#""FL_foot""#, r#""FR_foot""#),
            "contacts.links[1]",
            "named twice",
        ),
        (
            "quadruped-stand.toml",
            |t| t.replace(r#""FL_foot""#, r#""trunk""#),
            "contacts.links[1]",
            "no point lies on the ground",
        ),
        (
            "quadruped-stand.toml",
            |t| t.replace(r#""FL_foot""#, r#""FL_thigh""#),
            "contacts.links[1]",
            "a <collision>",
        ),
        (
            "quadruped-step-1-shift.toml",
            |t| {
                let a = t.find("contacts = {").unwrap();
                let b = a + t[a..].find('\n').unwrap();
                format!("{}contacts = \"geometry\"{}", &t[..a], &t[b..])
            },
            "contacts",
            "the base moves",
        ),
        (
            "quadruped-stand.toml",
            |t| {
                t.replace(
                    "[motion]\n",
                    "[motion.base_x]\nkind = \"quintic\"\nq0 = 0.0\nqf = 0.1\nt_f = 1.0\n",
                )
            },
            "motion.base_x",
            "robot.base.kind",
        ),
        (
            "quadruped-stand.toml",
            |t| t.replace("mu = 0.6", "mu = 0.6\nstance_tolerance = -1.0"),
            "stance_tolerance",
            "positive",
        ),
    ];
    for (file, edit, field, reason) in cases {
        let path = edited(file, edit);
        let (code, _, err) = run(&["analyze", &path]);
        assert_eq!(code, 2, "{field}: {err}");
        assert!(
            err.contains(field) && err.contains(reason),
            "{field}: {err}"
        );
    }
}

#[test]
fn a_stance_far_from_the_origin_gives_the_same_answer() {
    for file in ["quadruped-step-1-shift.toml", "quadruped-lift-foot.toml"] {
        let near = json(&format!("scenarios/legged/{file}"));
        let far = json(&edited(file, |t| {
            t.replace("base_xyz = [0.0, 0.0,", "base_xyz = [1e5, -2e5,")
        }));
        assert_eq!(intervals(&near), intervals(&far), "{file}");
        assert_eq!(near["executable"], far["executable"], "{file}");
        assert_eq!(
            far["stance"]["slips"].as_array().unwrap().len(),
            0,
            "{file}"
        );
        let (a, b) = (&near["stance"]["tolerance"], &far["stance"]["tolerance"]);
        assert!(
            (a.as_f64().unwrap() - b.as_f64().unwrap()).abs() < 1e-12,
            "{a} {b}"
        );
    }
}

#[test]
fn a_swinging_foot_pushed_into_the_ground_makes_the_motion_not_executable() {
    // The rear-left leg straightens instead of lifting: its foot, not in
    // the stance, goes down through the ground.
    let file = edited("quadruped-lift-foot.toml", |t| {
        t.replace("qf = 1.3", "qf = 0.8")
            .replace("qf = -2.3", "qf = -1.2")
    });
    let doc = json(&file);
    let stance = &doc["stance"];
    assert_eq!(
        stance["clearance_links"],
        serde_json::json!(["trunk", "RL_foot"])
    );
    let below = stance["penetrations"].as_array().unwrap();
    assert!(!below.is_empty());
    for p in below {
        assert_eq!(p["link"], "RL_foot");
        assert!(p["height"].as_f64().unwrap() < -stance["tolerance"].as_f64().unwrap());
    }
    assert_eq!(doc["executable"], false);
    // The lift itself keeps the foot above the ground.
    let lift = json("scenarios/legged/quadruped-lift-foot.toml");
    assert_eq!(lift["stance"]["penetrations"].as_array().unwrap().len(), 0);
    let (_, out, _) = run(&["analyze", &file]);
    assert!(out.contains("a link went into the ground at"), "{out}");
}

/// The quaternion (w, x, y, z) of Rz(yaw) Ry(pitch) Rx(roll).
fn quaternion([r, p, y]: [f64; 3]) -> [f64; 4] {
    let (sr, cr) = (r / 2.0).sin_cos();
    let (sp, cp) = (p / 2.0).sin_cos();
    let (sy, cy) = (y / 2.0).sin_cos();
    [
        cr * cp * cy + sr * sp * sy,
        sr * cp * cy - cr * sp * sy,
        cr * sp * cy + sr * cp * sy,
        cr * cp * sy - sr * sp * cy,
    ]
}

#[test]
fn a_base_orientation_by_quaternion_columns_equals_the_same_by_angles() {
    // The body turns (yaw 3.0 → 3.3 rad, across ±π, where a quaternion's
    // angles jump by 2π and must be unwrapped) and rocks in roll and pitch,
    // every leg joint held.
    let rows: Vec<(f64, [f64; 3])> = (0..=50)
        .map(|k| {
            let t = k as f64 * 0.02;
            (t, [0.1 * (3.0 * t).sin(), -0.05 * t, 3.0 + 0.3 * t])
        })
        .collect();
    let angles: String = std::iter::once("t,base_roll,base_pitch,base_yaw\n".to_string())
        .chain(
            rows.iter()
                .map(|(t, a)| format!("{t},{},{},{}\n", a[0], a[1], a[2])),
        )
        .collect();
    let quats: String = std::iter::once("t,base_qw,base_qx,base_qy,base_qz\n".to_string())
        .chain(rows.iter().map(|(t, a)| {
            // Half of them with the opposite sign: the same rotation.
            let q = quaternion(*a).map(|v| {
                if (t * 50.0).round() as i64 % 2 == 0 {
                    v
                } else {
                    -v
                }
            });
            format!("{t},{},{},{},{}\n", q[0], q[1], q[2], q[3])
        }))
        .collect();
    let with = |csv: &'static str, text: String| {
        let file = edited("quadruped-stand.toml", move |t| {
            t.replace(
                "[motion]\n",
                &format!("[robot.base]\nkind = \"trajectory\"\n\n[motion]\ncsv = \"{csv}\"\ninterpolation = \"cubic\"\n"),
            )
        });
        let dir = std::path::Path::new(&file).parent().unwrap().to_path_buf();
        std::fs::write(dir.join(csv), &text).unwrap();
        file
    };
    let a = json(&with("angles.csv", angles));
    let q = json(&with("quats.csv", quats));
    let (sa, sq) = (
        a["steps"].as_array().unwrap(),
        q["steps"].as_array().unwrap(),
    );
    assert_eq!(sa.len(), sq.len());
    for (x, y) in sa.iter().zip(sq) {
        for key in ["F_R", "M_O"] {
            for k in 0..3 {
                let (u, v) = (x[key][k].as_f64().unwrap(), y[key][k].as_f64().unwrap());
                assert!(
                    (u - v).abs() < 1e-9 * (1.0 + u.abs()),
                    "{key} at {}: {u} vs {v}",
                    x["t"]
                );
            }
        }
    }
}

#[test]
fn quaternion_columns_must_be_whole_and_alone() {
    let cases = [
        ("t,base_qw,base_qx,base_qy\n0,1,0,0\n1,1,0,0\n", "all four columns"),
        ("t,base_qw,base_qx,base_qy,base_qz,base_yaw\n0,1,0,0,0,0\n1,1,0,0,0,0\n", "one way"),
        ("t,base_qw,base_qx,base_qy,base_qz\n0,0,0,0,0\n1,1,0,0,0\n", "no direction"),
        ("t,base_qw,base_qx,base_qy,base_qz\n0,0.7071067811865476,0,0.7071067811865476,0\n1,1,0,0,0\n", "±90°"),
    ];
    for (text, reason) in cases {
        let file = edited("quadruped-stand.toml", |t| {
            t.replace(
                "[motion]\n",
                "[robot.base]\nkind = \"trajectory\"\n\n[motion]\ncsv = \"q.csv\"\ninterpolation = \"cubic\"\n",
            )
        });
        std::fs::write(
            std::path::Path::new(&file).parent().unwrap().join("q.csv"),
            text,
        )
        .unwrap();
        let (code, _, err) = run(&["analyze", &file]);
        assert_eq!(code, 2, "{err}");
        assert!(
            err.contains("motion.csv") && err.contains(reason),
            "{reason}: {err}"
        );
    }
    let file = edited("quadruped-stand.toml", |t| {
        t.replace("base_xyz = [0.0, 0.0, 0.298682683739]", "base_xyz = [0.0, 0.0, 0.298682683739]\nbase_rpy = [0.0, 0.0, 0.1]")
            .replace(
                "[motion]\n",
                "[robot.base]\nkind = \"trajectory\"\n\n[motion]\ncsv = \"q.csv\"\ninterpolation = \"cubic\"\n",
            )
    });
    std::fs::write(
        std::path::Path::new(&file).parent().unwrap().join("q.csv"),
        "t,base_qw,base_qx,base_qy,base_qz\n0,1,0,0,0\n1,1,0,0,0\n",
    )
    .unwrap();
    let (code, _, err) = run(&["analyze", &file]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("robot.base_rpy") && err.contains("zero"),
        "{err}"
    );
}
