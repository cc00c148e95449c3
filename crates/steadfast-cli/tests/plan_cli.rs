//! `steadfast plan`: JSON fields, every exported move re-analyzed as
//! executable by `steadfast analyze`, and bad input (exit 2).

use std::path::PathBuf;

use assert_cmd::Command;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn steadfast() -> Command {
    let mut c = Command::cargo_bin("steadfast").unwrap();
    c.current_dir(root());
    c
}

/// The exported moves in `dir` (its `.toml` files; the export's own list
/// `.steadfast-export` aside), sorted.
fn exported_moves(dir: &std::path::Path) -> Vec<PathBuf> {
    let mut files: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    files.sort();
    files
}

fn names(dir: &std::path::Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

fn export(plan: &str, dir: &std::path::Path) -> std::process::Output {
    steadfast()
        .args(["plan", plan, "--export", dir.to_str().unwrap()])
        .output()
        .unwrap()
}

#[test]
fn exporting_twice_replaces_the_first_export_whole() {
    let dir = std::env::temp_dir().join(format!("steadfast-plan-twice-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    // One plan, then another (the same problem under another file name)
    // into the same folder.
    let other = std::env::temp_dir().join(format!("second-plan-{}.toml", std::process::id()));
    std::fs::copy(root().join("scenarios/planning/3l3c-detour.toml"), &other).unwrap();
    let out = export("scenarios/planning/3l3c-detour.toml", &dir);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let first = names(&dir);
    // Named after the plan and the move's number (the rotations only).
    assert!(
        first.contains(&"3l3c-detour-move-03.toml".to_string()),
        "{first:?}"
    );
    assert!(first
        .iter()
        .all(|n| n == ".steadfast-export" || n.starts_with("3l3c-detour-move-")));
    assert!(
        first.contains(&".steadfast-export".to_string()),
        "{first:?}"
    );
    let out = export(other.to_str().unwrap(), &dir);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let second = names(&dir);
    // Only the second plan's moves, named after it: none of the first's left.
    let prefix = format!("second-plan-{}-move-", std::process::id());
    for n in &second {
        assert!(
            n == ".steadfast-export" || n.starts_with(&prefix),
            "{n} left in {second:?}"
        );
    }
    assert_eq!(second.len(), first.len());
    let listed = std::fs::read_to_string(dir.join(".steadfast-export")).unwrap();
    let moves = exported_moves(&dir);
    assert!(!moves.is_empty());
    for m in &moves {
        let name = m.file_name().unwrap().to_string_lossy().into_owned();
        assert!(listed.lines().any(|l| l == name), "{name} not listed");
    }
    // A file the export did not write: the folder is refused, untouched.
    std::fs::write(dir.join("notes.txt"), "mine").unwrap();
    let out = export("scenarios/planning/3l3c-detour.toml", &dir);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("--export") && err.contains(dir.to_str().unwrap()),
        "{err}"
    );
    assert!(err.contains("notes.txt"), "{err}");
    let mut after = second.clone();
    after.push("notes.txt".into());
    after.sort();
    assert_eq!(names(&dir), after);
    let _ = std::fs::remove_dir_all(&dir);
    let _ = std::fs::remove_file(&other);
}

#[test]
fn export_refuses_a_non_empty_folder_it_did_not_write() {
    let dir = std::env::temp_dir().join(format!("steadfast-plan-foreign-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("move-01.toml"), "mine").unwrap();
    let out = export("scenarios/planning/3l3c-detour.toml", &dir);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains(dir.to_str().unwrap()) && err.contains("not empty"),
        "{err}"
    );
    assert_eq!(
        std::fs::read_to_string(dir.join("move-01.toml")).unwrap(),
        "mine"
    );
    assert_eq!(names(&dir), vec!["move-01.toml".to_string()]);
    let _ = std::fs::remove_dir_all(&dir);
}

/// Each of `files` re-analysed by `steadfast analyze` on its own, as
/// executable.
fn assert_each_reanalysed_executable(files: &[PathBuf]) {
    for f in files {
        let out = steadfast()
            .args(["analyze", f.to_str().unwrap(), "--format", "json"])
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{}: {}",
            f.display(),
            String::from_utf8_lossy(&out.stderr)
        );
        let a: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        assert_eq!(a["executable"], true, "{}", f.display());
    }
}

/// `steadfast plan scenarios/planning/FILE --format json --export DIR`,
/// successful: the export folder (named by `tag`) and the JSON.
fn plan_exported(file: &str, tag: &str) -> (std::path::PathBuf, serde_json::Value) {
    let dir = std::env::temp_dir().join(format!("steadfast-plan-{tag}{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let out = steadfast()
        .args([
            "plan",
            &format!("scenarios/planning/{file}"),
            "--format",
            "json",
        ])
        .args(["--export", dir.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    (dir, serde_json::from_slice(&out.stdout).unwrap())
}

#[test]
fn every_exported_move_is_reanalysed_as_executable() {
    let (dir, v) = plan_exported("3l3c-detour.toml", "");
    assert_eq!(v["total_rotations"], 4);
    assert_eq!(v["executable"], true);
    assert_eq!(v["optimal"], true);
    assert!(v["search"]["nodes_expanded"].as_u64().unwrap() > 0);
    assert!(v["search"]["stability_checks"].as_u64().unwrap() > 0);
    assert!(v["search"]["check_seconds"].as_f64().is_some());
    let mu_min = v["margins"]["mu_min"].as_f64().unwrap();
    let t_min = v["margins"]["duration_min"].as_f64().unwrap();
    assert!(mu_min > 0.0 && mu_min < 0.5 && t_min > 0.0 && t_min < 2.0);
    let moves = v["moves"].as_array().unwrap();
    let rotations: Vec<_> = moves.iter().filter(|m| m["kind"] == "rotate").collect();
    assert_eq!(rotations.len(), 4);
    for m in &rotations {
        for k in [
            "link",
            "joint",
            "angle",
            "rotations",
            "duration",
            "stability",
            "module",
        ] {
            assert!(!m[k].is_null(), "{k} missing in {m}");
        }
        assert_eq!(m["stability"]["executable"], true);
    }
    let files = exported_moves(&dir);
    assert_eq!(files.len(), rotations.len());
    for f in &files {
        let out = steadfast()
            .args(["analyze", f.to_str().unwrap(), "--format", "json"])
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let a: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        assert_eq!(a["executable"], true, "{}", f.display());
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_table_names_the_outcome_and_the_search_figures() {
    let out = steadfast()
        .args(["plan", "scenarios/planning/3l3c-detour.toml"])
        .output()
        .unwrap();
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains("outcome: solved"), "{text}");
    assert!(text.contains("total rotations: 4"), "{text}");
    assert!(text.contains("stability checks"), "{text}");
    assert!(text.contains("smallest μ"), "{text}");
}

/// `4l4c-step.toml` planned on the lattice (`off_lattice = false`), written
/// in `dir`.
fn step_on_the_lattice(dir: &std::path::Path) -> String {
    let src = std::fs::read_to_string(root().join("scenarios/planning/4l4c-step.toml")).unwrap();
    assert!(src.contains("\noff_lattice = true"));
    std::fs::create_dir_all(dir).unwrap();
    let file = dir.join("4l4c-step-lattice.toml");
    std::fs::write(
        &file,
        src.replace("\noff_lattice = true", "\noff_lattice = false"),
    )
    .unwrap();
    file.to_str().unwrap().to_string()
}

#[test]
fn the_table_prints_the_outcome_in_the_words_of_the_json() {
    let dir = std::env::temp_dir().join(format!("steadfast-plan-words-{}", std::process::id()));
    for file in [
        "scenarios/planning/3l3c-detour.toml".to_string(),
        step_on_the_lattice(&dir),
    ] {
        let file = file.as_str();
        let json = steadfast()
            .args(["plan", file, "--format", "json"])
            .output()
            .unwrap();
        let v: serde_json::Value = serde_json::from_slice(&json.stdout).unwrap();
        let word = v["outcome"].as_str().unwrap();
        let table = steadfast().args(["plan", file]).output().unwrap();
        let text = String::from_utf8(table.stdout).unwrap();
        let line = text
            .lines()
            .find(|l| l.starts_with("outcome: "))
            .unwrap_or_else(|| panic!("{text}"));
        assert_eq!(line, format!("outcome: {word}"), "{file}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_plan_input_exits_2_naming_the_field() {
    let dir = std::env::temp_dir().join(format!("steadfast-plan-bad-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let src = std::fs::read_to_string(root().join("scenarios/planning/3l3c-detour.toml")).unwrap();
    for (from, to, field) in [
        ("mu = 0.5", "mu = -1.0", "mu"),
        ("duration = 2.0 ", "duration = 0.0 ", "duration"),
        ("j2 = [1, 0, 1]", "j2 = [1, 1, 1]", "start.links[0]"),
        (
            "objective = \"rotations\"",
            "objective = \"speed\"",
            "objective",
        ),
    ] {
        let f = dir.join("bad.toml");
        assert!(src.contains(from), "{from}");
        std::fs::write(&f, src.replacen(from, to, 1)).unwrap();
        let out = steadfast()
            .args(["plan", f.to_str().unwrap()])
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(2), "{field}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(field), "{field}: {err}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_viewer_page_animates_every_rotation_of_the_plan() {
    let (plan, v) = plan_viewed("3l3c-detour.toml", "detour");
    assert_eq!(v["kind"], "motion");
    // 3 cubes and 3 links of two sub-links each, in one fixed order.
    assert_eq!(v["bodies"].as_array().unwrap().len(), 9);
    let t_f = v["t_f"].as_f64().unwrap();
    assert!((t_f - plan["total_duration"].as_f64().unwrap()).abs() < 1e-9);
    let frames = v["frames"].as_array().unwrap();
    let times: Vec<f64> = frames.iter().map(|f| f["t"].as_f64().unwrap()).collect();
    assert!(times.windows(2).all(|w| w[0] <= w[1]));
    assert!(times[0] == 0.0 && (times.last().unwrap() - t_f).abs() < 1e-6);
    assert_eq!(v["report"]["executable"], true);
}

#[test]
fn the_climb_of_a_2d_step_exports_moves_that_reanalyze_as_executable() {
    let dir = std::env::temp_dir().join(format!("steadfast-plan-climb-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    // The shipped benchmark with a node limit in place of its 60 s: the
    // guided pass holds its plan after about 1 150 expansions, the A* bound
    // gets the rest (a count, so the test does not depend on the load).
    let src = std::fs::read_to_string(root().join("scenarios/planning/4l4c-step-2d.toml")).unwrap();
    assert!(src.contains("max_nodes = 2000000"));
    let file = dir.join("climb.toml");
    std::fs::write(
        &file,
        src.replace("max_nodes = 2000000", "max_nodes = 4000"),
    )
    .unwrap();
    let moves_dir = dir.join("moves");
    let out = steadfast()
        .args(["plan", file.to_str().unwrap(), "--format", "json"])
        .args(["--export", moves_dir.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["executable"], true, "{v}");
    let rotations = v["total_rotations"].as_u64().unwrap();
    let bound = v["lower_bound"].as_f64().unwrap();
    assert!(bound >= 1.0 && bound <= rotations as f64);
    if v["optimal"] == false {
        assert_eq!(v["outcome"], "found");
        assert_eq!(v["stopped_by"], "node_limit");
    }
    assert!(v["search"]["first_plan_seconds"].as_f64().is_some());
    let last = &v["moves"].as_array().unwrap().last().unwrap()["after"]["cubes"];
    for c in last.as_array().unwrap() {
        assert!(c[2].as_i64().unwrap() >= 2, "{c}");
    }
    let files = exported_moves(&moves_dir);
    let exported = v["moves"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|m| m["kind"] == "rotate")
        .count();
    assert_eq!(files.len(), exported);
    for f in &files {
        let out = steadfast()
            .args(["analyze", f.to_str().unwrap(), "--format", "json"])
            .output()
            .unwrap();
        assert!(out.status.success(), "{}", f.display());
        let a: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        assert_eq!(a["executable"], true, "{}", f.display());
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_step_of_height_d_is_reported_unclimbable_on_the_lattice_with_its_proof() {
    let dir = std::env::temp_dir().join(format!("steadfast-plan-parity-{}", std::process::id()));
    let file = step_on_the_lattice(&dir);
    let out = steadfast()
        .args(["plan", &file, "--format", "json"])
        .output()
        .unwrap();
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["outcome"], "no_plan");
    assert!(v["certificate"].as_str().unwrap().contains("parity"));
    assert!(v["lower_bound"].is_null());
    let _ = std::fs::remove_dir_all(&dir);
}

/// The 3L3C translation with simultaneous moves
/// exports its schedule, each simultaneous move a URDF motion scenario with
/// its URDF beside it, and `steadfast analyze` finds every file executable
/// on its own; the JSON lists every joint a move turns and the total time.
#[test]
fn every_exported_move_of_a_simultaneous_schedule_is_reanalysed_as_executable() {
    let (dir, v) = plan_exported("3l3c-translate-simultaneous.toml", "sim-");
    let s = &v["schedule"];
    assert_eq!(v["total_duration"], 20.0);
    assert_eq!(s["sequential_time"], 20.0);
    assert_eq!(s["total_time"], 16.0);
    assert_eq!(s["executable"], true);
    let steps = s["moves"].as_array().unwrap();
    let turning: Vec<_> = steps
        .iter()
        .filter(|m| m["kind"] == "rotate" || m["kind"] == "simultaneous")
        .collect();
    let together: Vec<_> = steps
        .iter()
        .filter(|m| m["kind"] == "simultaneous")
        .collect();
    assert_eq!((turning.len(), together.len()), (8, 2));
    for m in &together {
        let joints = m["joints"].as_array().unwrap();
        assert_eq!(joints.len(), 2);
        for j in joints {
            for k in ["link", "joint", "side", "from", "to", "duration", "name"] {
                assert!(!j[k].is_null(), "{k} missing in {j}");
            }
        }
        assert_eq!(m["stability"]["executable"], true);
    }
    let files = exported_moves(&dir);
    assert_eq!(files.len(), turning.len());
    let urdfs = names(&dir).iter().filter(|n| n.ends_with(".urdf")).count();
    assert_eq!(urdfs, 2);
    assert_each_reanalysed_executable(&files);
    let _ = std::fs::remove_dir_all(&dir);
}

/// The 3L3C translation planned for least time with simultaneous moves
/// (`3l3c-translate-time.toml`: objective `time`, the search expanding
/// pairs of rotations): 12 s against the sequential 20 s at the same T
/// and μ, every move listing the joints it turns, and every exported move
/// re-analysed as executable by `steadfast analyze` on its own.
#[test]
fn the_least_time_plan_with_simultaneous_moves_exports_moves_that_reanalyse_as_executable() {
    let (dir, v) = plan_exported("3l3c-translate-time.toml", "time-");
    let s = &v["schedule"];
    assert_eq!(v["executable"], true);
    assert_eq!(v["optimal"], true);
    assert_eq!(v["total_duration"], 12.0);
    assert_eq!(s["sequential_time"], 20.0);
    assert_eq!(s["total_time"], 12.0);
    assert!(s["total_time"].as_f64().unwrap() <= 0.7 * 20.0);
    assert_eq!(s["executable"], true);
    let steps = s["moves"].as_array().unwrap();
    let turning: Vec<_> = steps
        .iter()
        .filter(|m| m["kind"] == "rotate" || m["kind"] == "simultaneous")
        .collect();
    let together = turning
        .iter()
        .filter(|m| m["kind"] == "simultaneous")
        .count();
    assert_eq!((turning.len(), together), (6, 6));
    for m in &turning {
        for j in m["joints"].as_array().unwrap() {
            for k in ["link", "joint", "side", "from", "to", "duration", "name"] {
                assert!(!j[k].is_null(), "{k} missing in {j}");
            }
        }
        assert_eq!(m["stability"]["executable"], true);
    }
    let files = exported_moves(&dir);
    assert_eq!(files.len(), turning.len());
    let urdfs = names(&dir).iter().filter(|n| n.ends_with(".urdf")).count();
    assert_eq!(urdfs, together);
    assert_each_reanalysed_executable(&files);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_plan_ending_with_a_tilt_exports_it_with_its_urdf_and_it_reanalyses_as_executable() {
    let (dir, v) = plan_exported("4l4c-step-first-cube.toml", "tilt-");
    assert_eq!(v["executable"], true);
    let tilt = &v["tilt"]["move"];
    assert_eq!(tilt["joints"], serde_json::json!(["link1_J1", "link1_J3"]));
    assert!((tilt["tilt"]["angle"].as_f64().unwrap() + 30f64.to_radians()).abs() < 1e-12);
    assert_eq!(tilt["stability"]["executable"], true);
    // The tilt is the last file, after the 20 moves of the plan.
    let files = exported_moves(&dir);
    let last = files.last().unwrap();
    assert!(
        last.ends_with("4l4c-step-first-cube-move-20.toml"),
        "{last:?}"
    );
    assert!(dir.join("4l4c-step-first-cube-move-20.urdf").is_file());
    assert_each_reanalysed_executable(std::slice::from_ref(last));
    let table = steadfast()
        .args(["plan", "scenarios/planning/4l4c-step-first-cube.toml"])
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&table.stdout);
    assert!(
        text.contains("tilt: link1_J1 by -30° with link1_J3 by 30° (compensated, off the lattice)"),
        "{text}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// `steadfast plan scenarios/planning/FILE --format json --view PAGE`: the
/// plan's JSON and the page's data.
fn plan_viewed(file: &str, tag: &str) -> (serde_json::Value, serde_json::Value) {
    let page =
        std::env::temp_dir().join(format!("steadfast-view-{tag}-{}.html", std::process::id()));
    let out = steadfast()
        .args([
            "plan",
            &format!("scenarios/planning/{file}"),
            "--format",
            "json",
        ])
        .args(["--view", page.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let plan: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let html = std::fs::read_to_string(&page).unwrap();
    let start = html.find("id=\"sfv-data\">").unwrap() + "id=\"sfv-data\">".len();
    let end = start + html[start..].find("</script>").unwrap();
    let _ = std::fs::remove_file(&page);
    (plan, serde_json::from_str(&html[start..end]).unwrap())
}

/// Every cube of the page's last frame at the centre of its cell in `end`
/// (the viewer rounds to 1e-6 m), or moved from there by `shift`.
fn last_frame_cubes_at(
    v: &serde_json::Value,
    end: &serde_json::Value,
    shift: &[(usize, [f64; 3])],
) {
    let d = 0.06;
    let last = v["frames"].as_array().unwrap().last().unwrap();
    for (i, cell) in end["cubes"].as_array().unwrap().iter().enumerate() {
        let s = shift
            .iter()
            .find(|(k, _)| *k == i)
            .map_or([0.0; 3], |(_, s)| *s);
        for k in 0..3 {
            let want = (cell[k].as_f64().unwrap() + 0.5) * d + s[k];
            let got = last["poses"][i][k].as_f64().unwrap();
            assert!(
                (got - want).abs() < 2e-6,
                "cube {i} axis {k}: {got} against {want}"
            );
        }
    }
}

#[test]
fn the_view_of_a_schedule_draws_its_simultaneous_moves_as_boxes_ending_where_it_ends() {
    let (plan, v) = plan_viewed("3l3c-translate-simultaneous.toml", "schedule");
    let schedule = &plan["schedule"];
    assert!(schedule["simultaneous_moves"].as_u64().unwrap() >= 2);
    assert!((v["t_f"].as_f64().unwrap() - schedule["total_time"].as_f64().unwrap()).abs() < 1e-9);
    let bodies = v["bodies"].as_array().unwrap();
    assert_eq!(bodies.len(), 9);
    assert!(
        bodies.iter().all(|b| b["dims"].is_array()),
        "every body a box"
    );
    let end = &schedule["moves"].as_array().unwrap().last().unwrap()["after"];
    last_frame_cubes_at(&v, end, &[]);
    // After quarter turns every box is back on the lattice's axes.
    let last = v["frames"].as_array().unwrap().last().unwrap();
    for pose in last["poses"].as_array().unwrap() {
        let r: Vec<f64> = pose.as_array().unwrap()[3..]
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect();
        for row in r.chunks(3) {
            let ones = row.iter().filter(|x| (x.abs() - 1.0).abs() < 1e-5).count();
            let zeros = row.iter().filter(|x| x.abs() < 1e-5).count();
            assert!(ones == 1 && zeros == 2, "{r:?}");
        }
    }
}

#[test]
fn the_view_of_a_plan_ending_with_a_tilt_ends_with_the_cube_on_the_step() {
    let (plan, v) = plan_viewed("4l4c-step-first-cube.toml", "tilt");
    // The step (x ≥ 7d, height d) is drawn, up to 3d beyond the parts.
    let d = 0.06;
    let terrain = v["terrain"].as_array().unwrap();
    assert_eq!(terrain.len(), 1, "{terrain:?}");
    let corner = |k: usize, i: usize| terrain[0][k][i].as_f64().unwrap();
    assert!((corner(0, 0) - 7.0 * d).abs() < 1e-12 && corner(0, 2) == 0.0);
    assert!((corner(1, 2) - d).abs() < 1e-12 && corner(1, 0) > 9.0 * d);
    let tilt = &plan["tilt"]["move"];
    let t_f = plan["total_duration"].as_f64().unwrap() + tilt["duration"].as_f64().unwrap();
    assert!((v["t_f"].as_f64().unwrap() - t_f).abs() < 1e-9);
    let moves = plan["moves"].as_array().unwrap();
    let end = &moves.last().unwrap()["after"];
    // The cube the tilt carried is the one at (8, 0, 2) before it.
    let moved = end["cubes"]
        .as_array()
        .unwrap()
        .iter()
        .position(|c| c == &serde_json::json!([8, 0, 2]))
        .unwrap();
    let t: Vec<f64> = tilt["translation"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    last_frame_cubes_at(&v, end, &[(moved, [t[0], t[1], t[2]])]);
}

/// The 4L4C climb of the step of height d, off the lattice: every motion
/// exported with its URDF, and `steadfast analyze` finds each file
/// executable on its own; the table names its outcome as the JSON does.
#[test]
fn the_climb_of_the_step_of_height_d_exports_moves_that_reanalyze_as_executable() {
    let file = "scenarios/planning/4l4c-step.toml";
    let dir = std::env::temp_dir().join(format!("steadfast-plan-off-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let out = steadfast()
        .args(["plan", file, "--format", "json"])
        .args(["--export", dir.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["outcome"], "solved");
    assert_eq!(v["executable"], true);
    let p = &v["off_lattice"];
    let last = p["moves"].as_array().unwrap().last().unwrap()["after"]["cubes"]
        .as_array()
        .unwrap()
        .clone();
    let on_top = last
        .iter()
        .filter(|c| (c[2].as_f64().unwrap() - 1.0).abs() < 1e-9 && c[0].as_f64().unwrap() >= 7.0)
        .count();
    assert_eq!(on_top, 4, "{last:?}");
    let files = exported_moves(&dir);
    assert_eq!(files.len() as u64, p["motions"].as_u64().unwrap());
    for f in &files {
        assert!(f.with_extension("urdf").exists(), "{}", f.display());
    }
    assert_each_reanalysed_executable(&files);
    let table = steadfast().args(["plan", file]).output().unwrap();
    let text = String::from_utf8(table.stdout).unwrap();
    assert!(text.lines().any(|l| l == "outcome: solved"), "{text}");
    assert!(text.contains("off the lattice:"), "{text}");
    let _ = std::fs::remove_dir_all(&dir);
}
