//! `steadfast region`: on every shipped static scenario, on a motion at an
//! instant (`--at T`: thesis Case 3 at several instants, where the CoM
//! inside the region must be exactly `analyze`'s potential verdict), and
//! the errors that name `--at`.

use serde_json::Value;

use crate::support::{root, shipped, steadfast};

fn json(args: &[&str]) -> Value {
    let out = steadfast(args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

/// `steadfast region FILE ARGS…` as JSON, FILE a temporary scenario of
/// `text` (removed after the run).
fn region_json_of(tag: &str, text: &str, args: &[&str]) -> Value {
    let file = std::env::temp_dir().join(format!(
        "steadfast-region-{tag}-{}.toml",
        std::process::id()
    ));
    std::fs::write(&file, text).unwrap();
    let mut all = vec!["region", file.to_str().unwrap()];
    all.extend_from_slice(args);
    let out = json(&all);
    std::fs::remove_file(&file).unwrap();
    out
}

fn refused(args: &[&str]) -> String {
    let out = steadfast(args);
    assert_eq!(out.status.code(), Some(2), "{args:?}");
    String::from_utf8(out.stderr).unwrap()
}

fn f(v: &Value) -> f64 {
    v.as_f64().unwrap()
}

/// The signed distance (m, positive inside) of the point `p` (3-D) from the
/// boundary of the region's polygon, along its axes; `None` unless the
/// region is a polygon of at least three vertices.
fn depth_inside(region: &Value, p: [f64; 3]) -> Option<f64> {
    let axes = region["axes"].as_array()?;
    let proj = |c: [f64; 3]| {
        let a = |k: usize| (0..3).map(|i| f(&axes[k][i]) * c[i]).sum::<f64>();
        [a(0), a(1)]
    };
    let vs: Vec<[f64; 2]> = region["vertices"]
        .as_array()?
        .iter()
        .map(|v| proj([0, 1, 2].map(|i| f(&v["com"][i]))))
        .collect();
    if vs.len() < 3 {
        return None;
    }
    let q = proj(p);
    let mut depth = f64::INFINITY;
    for k in 0..vs.len() {
        let (a, b) = (vs[k], vs[(k + 1) % vs.len()]);
        let (ex, ey) = (b[0] - a[0], b[1] - a[1]);
        let len = ex.hypot(ey);
        // Counter-clockwise: inside is to the left of each edge.
        depth = depth.min((ex * (q[1] - a[1]) - ey * (q[0] - a[0])) / len);
    }
    Some(depth)
}

#[test]
fn region_runs_on_every_shipped_static_scenario_with_loads() {
    let mut ran = 0;
    for p in shipped() {
        let text = std::fs::read_to_string(&p).unwrap();
        let s = p.to_string_lossy().into_owned();
        if text.contains("[robot") || s.contains("/planning/") || s.contains("/urdf/") {
            continue;
        }
        if text.contains("[reaction]") {
            assert!(refused(&["region", &s]).contains("not `reaction`"), "{s}");
            continue;
        }
        let out = json(&["region", &s, "--format", "json"]);
        assert!(out.get("at").is_none(), "{s}");
        let kind = out["equilibrium"]["kind"].as_str().unwrap();
        assert!(
            ["polygon", "empty", "unbounded"].contains(&kind),
            "{s}: {kind}"
        );
        ran += 1;
    }
    assert!(ran >= 3, "{ran}");
}

#[test]
fn case3_at_each_instant_has_its_com_inside_the_region_exactly_when_analyze_finds_it_stable() {
    let file = "scenarios/thesis/case3-2c1l.toml";
    // The instants of `analyze --step 0.5` (0, 0.5, …, 10 s).
    let analysis = json(&[
        "analyze",
        file,
        "--potential-only",
        "--step",
        "0.5",
        "--format",
        "json",
    ]);
    let instants = analysis["steps"].as_array().unwrap();
    assert_eq!(instants.len(), 21);
    let mut inside = 0;
    for inst in instants.iter().step_by(3) {
        let t = f(&inst["t"]);
        let stable = inst["potential"].as_str() == Some("stable");
        let out = json(&["region", file, "--at", &t.to_string(), "--format", "json"]);
        assert_eq!(f(&out["at"]["t"]), t);
        let loads = &out["at"]["loads"];
        // The motion's load at T: the robot's whole mass (2 cubes, 1 link).
        assert!((f(&loads["mass"]) - 0.605).abs() < 1e-12, "{loads}");
        let com = [0, 1, 2].map(|i| f(&loads["center_of_mass"][i]));
        let region = &out["equilibrium"];
        assert_eq!(region["kind"], "polygon", "t = {t}");
        let depth = depth_inside(region, com).unwrap();
        // Away from the boundary (t ≈ 5.908 s) the two must agree.
        assert!(depth.abs() > 1e-4, "t = {t}: depth {depth}");
        assert_eq!(depth > 0.0, stable, "t = {t}: depth {depth} m");
        inside += usize::from(stable);
        // Every vertex's forces hold the load there: they sum to the weight
        // and the inertial force (F_R of eq. 4.1).
        let fz_need =
            -(f(&loads["forces"][0]["force"][2]) + f(&loads["mass"]) * f(&loads["gravity"][2]));
        for v in region["vertices"].as_array().unwrap() {
            let fz: f64 = v["forces"]
                .as_array()
                .unwrap()
                .iter()
                .map(|c| f(&c[2]))
                .sum();
            assert!(
                (fz - fz_need).abs() < 1e-9 * fz_need,
                "t = {t}: {fz} vs {fz_need}"
            );
        }
    }
    // Case 3 is unstable before 5.9 s and stable after (thesis §6.5).
    assert!((2..=5).contains(&inside), "{inside}");
}

#[test]
fn a_urdf_motion_at_an_instant_has_a_region() {
    let out = json(&[
        "region",
        "scenarios/urdf/icubes/case3.toml",
        "--at",
        "7.5",
        "--format",
        "json",
    ]);
    assert_eq!(out["equilibrium"]["kind"], "polygon");
    let com = [0, 1, 2].map(|i| f(&out["at"]["loads"]["center_of_mass"][i]));
    assert!(depth_inside(&out["equilibrium"], com).unwrap() > 0.0);
}

#[test]
fn at_is_named_when_the_file_is_static_the_motion_has_no_instant_or_t_is_outside_it() {
    let e = refused(&["region", "scenarios/thesis/case1-torque.toml", "--at", "1"]);
    assert!(e.starts_with("error: --at:") && e.contains("static"), "{e}");
    let e = refused(&["region", "scenarios/thesis/case3-2c1l.toml"]);
    assert!(e.starts_with("error: --at:") && e.contains("motion"), "{e}");
    for t in ["-0.5", "10.001", "NaN"] {
        let e = refused(&["region", "scenarios/thesis/case3-2c1l.toml", "--at", t]);
        assert!(
            e.starts_with("error: --at:") && e.contains("[0, 10] s"),
            "{t}: {e}"
        );
    }
}

/// The `region` lines of docs/img/regenerate.sh: (arguments without
/// `-o FILE`, FILE).
fn region_pictures() -> Vec<(Vec<String>, String)> {
    let script = std::fs::read_to_string(root().join("docs/img/regenerate.sh")).unwrap();
    script
        .lines()
        .filter_map(|l| l.strip_prefix("run region "))
        .map(|rest| {
            let mut args: Vec<String> = rest.split_whitespace().map(String::from).collect();
            let o = args.iter().position(|a| a == "-o").unwrap();
            let file = args.remove(o + 1);
            args.remove(o);
            args.insert(0, "region".into());
            (args, file)
        })
        .collect()
}

#[test]
fn the_region_pictures_in_the_docs_are_what_the_command_draws_now() {
    let pictures = region_pictures();
    assert_eq!(pictures.len(), 6);
    let guide = std::fs::read_to_string(root().join("docs/regions.md")).unwrap();
    for (args, file) in pictures {
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let out = steadfast(&args);
        assert!(out.status.success(), "{args:?}");
        let now = String::from_utf8(out.stdout).unwrap();
        let path = root().join(&file);
        if std::env::var_os("STEADFAST_BLESS").is_some() {
            std::fs::write(&path, &now).unwrap();
        }
        let committed = std::fs::read_to_string(&path).unwrap();
        assert!(
            committed == now,
            "{file} is stale: run docs/img/regenerate.sh"
        );
        // Shown in the guide.
        let shown = file.trim_start_matches("docs/");
        assert!(
            guide.contains(shown),
            "docs/regions.md does not show {shown}"
        );
    }
}

#[test]
fn the_case1_picture_has_the_square_footprint_the_diamond_and_contours_inside_it() {
    let out = steadfast(&[
        "region",
        "scenarios/thesis/case1-torque.toml",
        "--ps-map",
        "30",
        "--format",
        "svg",
    ]);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    let doc = roxmltree::Document::parse(&text).unwrap();
    let class = |c: &str| {
        doc.descendants()
            .filter(|n| n.attribute("class") == Some(c))
            .collect::<Vec<_>>()
    };
    let points = |n: &roxmltree::Node| -> Vec<[f64; 2]> {
        n.attribute("points")
            .unwrap()
            .split(' ')
            .map(|p| {
                let (x, y) = p.split_once(',').unwrap();
                [x.parse().unwrap(), y.parse().unwrap()]
            })
            .collect()
    };
    // Five contacts (the corners and the centre), four on the hull.
    assert_eq!(class("contact").len(), 5);
    assert_eq!(points(&class("support")[0]).len(), 4);
    let diamond = points(&class("equilibrium")[0]);
    assert_eq!(diamond.len(), 4);
    assert_eq!(class("com").len(), 1);
    let levels: Vec<&str> = class("contour")
        .iter()
        .map(|n| n.attribute("data-level").unwrap())
        .collect();
    // PS stays below 47 % in Case 1: only the 25 % line is drawn.
    assert_eq!(levels, ["25"]);
    // PS > 0 only inside the region: every contour point is in the diamond
    // or within one grid cell of it (a crossing interpolated between a grid
    // point inside and one outside); pixels, y down: the vertices run
    // clockwise on screen.
    let width = diamond
        .iter()
        .map(|q| q[0])
        .fold(f64::NEG_INFINITY, f64::max)
        - diamond.iter().map(|q| q[0]).fold(f64::INFINITY, f64::min);
    let cell = width / 29.0;
    let inside = |q: [f64; 2]| {
        (0..4).all(|k| {
            let (a, b) = (diamond[k], diamond[(k + 1) % 4]);
            let len = (b[0] - a[0]).hypot(b[1] - a[1]);
            (b[0] - a[0]) * (q[1] - a[1]) - (b[1] - a[1]) * (q[0] - a[0]) <= 1.5 * cell * len
        })
    };
    for n in class("contour") {
        let d = n.attribute("d").unwrap();
        let nums: Vec<f64> = d
            .split(['M', 'L', ' '])
            .filter(|s| !s.is_empty())
            .map(|s| s.parse().unwrap())
            .collect();
        assert!(!nums.is_empty());
        for q in nums.chunks(2) {
            assert!(inside([q[0], q[1]]), "{q:?} outside {diamond:?}");
        }
    }
}

#[test]
fn what_guaranteed_is_the_equilibrium_region_or_exact_pieces_level_and_tilted() {
    // Case 3 at rest (t = 0): the weight alone, no tangential load.
    let out = json(&[
        "region",
        "scenarios/thesis/case3-2c1l.toml",
        "--at",
        "0",
        "--what",
        "guaranteed",
        "--format",
        "json",
    ]);
    assert_eq!(out["guaranteed"]["kind"], "equilibrium");
    assert!(out.get("ps_map").is_none());
    // Case 1's torque is more than any CoM leaves every distribution.
    let out = json(&[
        "region",
        "scenarios/thesis/case1-torque.toml",
        "--what",
        "guaranteed,ps",
        "--grid",
        "12",
        "--format",
        "json",
    ]);
    // (exactly: the weight and torque do not move with the CoM, and S under
    // pyramid:4 is a polyhedron).
    assert_eq!(out["guaranteed"]["kind"], "exact");
    assert_eq!(out["guaranteed"]["pieces"].as_array().unwrap().len(), 0);
    assert!(out["guaranteed"]["cells"].as_u64().unwrap() > 1);
    assert_eq!(out["ps_map"]["side"], 12);
    // n_z = 2: every point exact, its interval [PS, PS].
    let map = &out["ps_map"];
    assert_eq!(
        map["methods"],
        serde_json::json!([{"method": "exact", "points": 144}])
    );
    let values = map["values"].as_array().unwrap();
    let intervals = map["intervals"].as_array().unwrap();
    assert_eq!(intervals.len(), 144);
    for (v, i) in values.iter().zip(intervals) {
        let want = if v.is_null() {
            Value::Null
        } else {
            serde_json::json!([v, v])
        };
        assert_eq!(*i, want, "{v} {i}");
    }
    // With μ = 0.5 part of the region is guaranteed: exact convex pieces
    // under the pyramid, …
    let out = json(&[
        "region",
        "docs/img/regions/case1-mu0.5.toml",
        "--what",
        "guaranteed",
        "--format",
        "json",
    ]);
    let g = &out["guaranteed"];
    assert_eq!(g["kind"], "exact");
    assert!(!g["pieces"].as_array().unwrap().is_empty());
    assert!(f(&g["area"]) > 0.0);
    // … and with gravity 10° off the contacts' normal (the CoM then moves
    // the tangential load's moment about the normal, so S moves with it):
    // exact pieces still, different ones, each inside the equilibrium
    // region (their vertices within 1e-9 m of it).
    let text = std::fs::read_to_string("../../docs/img/regions/case1-mu0.5.toml")
        .unwrap()
        .replace("[loads]\n", "[loads]\ngravity = [1.7035, 0.0, -9.6609]\n");
    let out = region_json_of(
        "tilted",
        &text,
        &["--what", "guaranteed", "--rays", "12", "--format", "json"],
    );
    let tilted = &out["guaranteed"];
    assert_eq!(tilted["kind"], "exact");
    let pieces = tilted["pieces"].as_array().unwrap();
    assert!(!pieces.is_empty());
    assert!(f(&tilted["area"]) > 0.0);
    assert!((f(&tilted["area"]) - f(&g["area"])).abs() > 1e-3 * f(&g["area"]));
    for piece in pieces {
        for v in piece.as_array().unwrap() {
            let p = [f(&v[0]), f(&v[1]), f(&v[2])];
            let d = depth_inside(&out["equilibrium"], p);
            assert!(d.is_some_and(|d| d > -1e-9), "{p:?}: {d:?}");
        }
    }
    // Non-coplanar contacts have no guaranteed stability to ask about.
    let e = refused(&[
        "region",
        "scenarios/thesis/case6-two-face.toml",
        "--what",
        "guaranteed",
    ]);
    assert!(e.starts_with("error: --what guaranteed:"), "{e}");
    let e = refused(&[
        "region",
        "scenarios/thesis/case1-torque.toml",
        "--what",
        "guaranteed",
        "--rays",
        "2",
    ]);
    assert!(e.starts_with("error: --rays:"), "{e}");
}

#[test]
fn margin_gives_the_robust_region_inside_the_equilibrium_region_and_contains_the_com_below_its_margin(
) {
    let file = "scenarios/thesis/case1-torque.toml";
    let check = json(&["check", file, "--format", "json"]);
    let m = f(&check["margin"]);
    for (eps, com_inside) in [(0.5 * m, true), (1.5 * m, false)] {
        let out = json(&[
            "region",
            file,
            "--margin",
            &eps.to_string(),
            "--format",
            "json",
        ]);
        let r = &out["robust"];
        // Case 1 is symmetric about the cube's centre, the CoM as given:
        // no CoM is more robust, so above its margin the region is empty.
        if !com_inside {
            assert_eq!(r["kind"], "empty", "{eps}");
            continue;
        }
        assert_eq!(r["kind"], "polygon", "{eps}");
        assert_eq!(f(&r["margin"]), eps);
        // As a region object: vertices in the plane of the equilibrium one.
        let as_region = serde_json::json!({
            "axes": out["equilibrium"]["axes"],
            "vertices": r["vertices"].as_array().unwrap().iter()
                .map(|v| serde_json::json!({"com": v})).collect::<Vec<_>>(),
        });
        let com = [0.03, 0.03, 0.03];
        let depth = depth_inside(&as_region, com).unwrap();
        assert_eq!(depth > 0.0, com_inside, "ε = {eps}: depth {depth}");
        // Inside the equilibrium region.
        for v in r["vertices"].as_array().unwrap() {
            let p = [0, 1, 2].map(|i| f(&v[i]));
            assert!(depth_inside(&out["equilibrium"], p).unwrap() > -1e-12);
        }
    }
    let e = refused(&["region", file, "--what", "robust"]);
    assert!(e.starts_with("error: --what robust:"), "{e}");
    let e = refused(&["region", file, "--margin", "-0.1"]);
    assert!(e.starts_with("error: --margin:"), "{e}");
}

#[test]
fn under_a_com_acceleration_the_region_moves_with_the_height_as_the_zmp_does() {
    // Case 1 held in motion, a = 1 m/s² along x: its d'Alembert force −m a
    // acts at the CoM, so raising the CoM by Δh moves the region by
    // Δh·a/g along x (the zero-moment point p = c − h a/g), unchanged in
    // shape; at rest the height changes nothing.
    let text = std::fs::read_to_string("../../scenarios/thesis/case1-torque.toml").unwrap();
    let moving = text.replace(
        "moments = [[0.0, 0.0, 0.01]]",
        "moments = [[0.0, 0.0, 0.01]]\ncom_acceleration = [1.0, 0.0, 0.0]",
    );
    assert_ne!(moving, text);
    for (body, shift) in [(&moving, 0.07 / 9.80665), (&text, 0.0)] {
        let out = region_json_of(
            "accel",
            body,
            &["--heights", "0.03,0.1", "--format", "json"],
        );
        let h = out["heights"].as_array().unwrap();
        assert_eq!(h.len(), 2);
        assert_eq!(f(&h[1]["height"]), 0.1);
        let a = h[0]["equilibrium"]["vertices"].as_array().unwrap();
        let b = h[1]["equilibrium"]["vertices"].as_array().unwrap();
        assert_eq!(a.len(), b.len());
        for (p, q) in a.iter().zip(b) {
            let d: Vec<f64> = (0..3).map(|k| f(&q["com"][k]) - f(&p["com"][k])).collect();
            assert!((d[0] - shift).abs() < 1e-9, "{d:?} vs {shift}");
            assert!(d[1].abs() < 1e-9 && (d[2] - 0.07).abs() < 1e-12, "{d:?}");
        }
    }
    let e = refused(&[
        "region",
        "scenarios/thesis/case1-torque.toml",
        "--heights",
        "nan",
    ]);
    assert!(e.starts_with("error: --heights:"), "{e}");
}
