//! Every command reads its input once (pipes, `/dev/stdin` and `-` work),
//! takes every scenario kind it can handle (and says in words which it
//! cannot), refuses a grid coarser than V_N, and keeps its output clean:
//! control characters escaped, CSV quoted, `-o` through symbolic links and
//! permissions, a failing `--help` reported, JSON with a byte-order mark
//! read, the true μ range and URDF messages; contacts numbered from 1
//! wherever they are shown as contacts.

use std::path::{Path, PathBuf};
use std::process::Output;

use assert_cmd::Command;
use serde_json::Value;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn scenario(rel: &str) -> String {
    root()
        .join("scenarios")
        .join(rel)
        .to_string_lossy()
        .into_owned()
}

/// A fresh folder per test.
fn dir(tag: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("input-once-{tag}"));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn cmd() -> Command {
    Command::cargo_bin("steadfast").unwrap()
}

fn run(args: &[&str]) -> Output {
    cmd().args(args).output().unwrap()
}

/// `args` with `input` on standard input through a pipe.
fn piped(args: &[&str], input: &[u8], cwd: Option<&Path>) -> Output {
    let mut c = cmd();
    if let Some(d) = cwd {
        c.current_dir(d);
    }
    c.args(args).write_stdin(input.to_vec()).output().unwrap()
}

fn ok(out: &Output) -> String {
    assert!(
        out.status.success(),
        "exit {:?}: {}",
        out.status.code(),
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout.clone()).unwrap()
}

/// Asserts exit `code`, no panic, and every needle in stderr.
fn fails_with(out: &Output, code: i32, needles: &[&str]) -> String {
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    assert_eq!(out.status.code(), Some(code), "{err}");
    assert!(!err.contains("panicked"), "{err}");
    for n in needles {
        assert!(err.contains(n), "`{n}` not in: {err}");
    }
    err
}

fn read(path: &str) -> Vec<u8> {
    std::fs::read(path).unwrap()
}

/// The JSON of a viewer page's data element.
fn page_data(html: &str) -> Value {
    let open = r#"<script type="application/json" id="sfv-data">"#;
    let i = html.find(open).expect("a data element") + open.len();
    let j = i + html[i..].find("</script>").unwrap();
    serde_json::from_str(&html[i..j]).unwrap()
}

// ---- every input read once ---------------------------------------------------

#[test]
fn check_reads_a_scenario_piped_to_dev_stdin_like_the_file() {
    let file = scenario("thesis/case1-torque.toml");
    let direct = ok(&run(&["check", &file, "--format", "json"]));
    let through = ok(&piped(
        &["check", "/dev/stdin", "--format", "json"],
        &read(&file),
        None,
    ));
    assert_eq!(direct, through);
}

#[cfg(unix)]
#[test]
fn check_reads_a_process_substitution_like_the_file() {
    // `check <(cat f.toml)`: a /dev/fd path to a pipe, no extension.
    let file = scenario("thesis/case1-torque.toml");
    let direct = ok(&run(&["check", &file, "--format", "json"]));
    let out = std::process::Command::new("bash")
        .arg("-c")
        .arg(r#""$0" check <(cat "$1") --format json"#)
        .arg(env!("CARGO_BIN_EXE_steadfast"))
        .arg(&file)
        .output()
        .unwrap();
    assert_eq!(ok(&out), direct);
}

#[test]
fn empty_standard_input_is_called_empty() {
    let out = piped(&["check", "-"], b"", None);
    fails_with(&out, 2, &["<stdin>: empty"]);
}

#[test]
fn a_dash_reads_standard_input_for_every_command() {
    let case1 = read(&scenario("thesis/case1-torque.toml"));
    let case3 = read(&scenario("thesis/case3-2c1l.toml"));
    let d = dir("dash");
    let out = d.join("page.html");
    let o = out.to_str().unwrap();
    let report = d.join("report");
    let r = report.to_str().unwrap();
    for (args, input) in [
        (vec!["check", "-"], &case1),
        (vec!["mu-min", "-"], &case1),
        (vec!["plot", "mu-min", "-"], &case1),
        (vec!["plot", "region", "-"], &case1),
        (vec!["view", "-", "-o", o], &case1),
        (vec!["report", "-", "-o", r], &case1),
        (vec!["analyze", "-"], &case3),
        (vec!["plot", "motion", "-"], &case3),
        (vec!["view", "-", "-o", o], &case3),
        (vec!["report", "-", "-o", r], &case3),
    ]
    .into_iter()
    // Only a build with the engine reads its input
    // (simulate_refused_without_the_feature checks one without).
    .chain(
        cfg!(feature = "simulate").then_some((vec!["simulate", "-", "--duration", "0.05"], &case1)),
    ) {
        let got = piped(&args, input, None);
        assert!(
            got.status.success(),
            "{args:?}: {}",
            String::from_utf8_lossy(&got.stderr)
        );
    }
}

#[test]
fn json_on_standard_input_is_told_from_toml_by_its_first_character() {
    let toml_text = std::fs::read_to_string(scenario("thesis/case1-torque.toml")).unwrap();
    let value: toml::Value = toml::from_str(&toml_text).unwrap();
    let json_text = serde_json::to_string_pretty(&value).unwrap();
    let from_toml = ok(&piped(
        &["check", "-", "--format", "json"],
        toml_text.as_bytes(),
        None,
    ));
    let from_json = ok(&piped(
        &["check", "-", "--format", "json"],
        json_text.as_bytes(),
        None,
    ));
    assert_eq!(from_toml, from_json);
    // An error in piped JSON is named after standard input, with its line.
    let out = piped(&["check", "-"], b"{\n  \"mu\": \"x\"\n}", None);
    fails_with(&out, 2, &["<stdin>:", "mu"]);
}

#[test]
fn analyze_reads_a_piped_motion_once() {
    let file = scenario("thesis/case3-2c1l.toml");
    let direct = ok(&run(&["analyze", &file, "--format", "json"]));
    let through = ok(&piped(
        &["analyze", "/dev/stdin", "--format", "json"],
        &read(&file),
        None,
    ));
    assert_eq!(direct, through);
}

#[test]
fn a_piped_urdf_motion_takes_its_urdf_from_the_current_folder() {
    let file = scenario("urdf/icubes/case3.toml");
    let direct = ok(&run(&["analyze", &file, "--format", "json"]));
    let folder = root().join("scenarios/urdf/icubes");
    let through = ok(&piped(
        &["analyze", "-", "--format", "json"],
        &read(&file),
        Some(&folder),
    ));
    assert_eq!(direct, through);
    // From another folder the URDF is not found, and the message says where
    // it was looked for.
    let out = piped(&["analyze", "-"], &read(&file), Some(&root()));
    fails_with(&out, 2, &["robot.urdf", "current folder"]);
}

#[test]
fn a_json_file_with_a_byte_order_mark_is_read() {
    let toml_text = std::fs::read_to_string(scenario("thesis/case1-torque.toml")).unwrap();
    let value: toml::Value = toml::from_str(&toml_text).unwrap();
    let d = dir("bom");
    let f = d.join("case1.json");
    let mut bytes = "\u{feff}".as_bytes().to_vec();
    bytes.extend(serde_json::to_string(&value).unwrap().bytes());
    std::fs::write(&f, &bytes).unwrap();
    let with_bom = ok(&run(&["check", f.to_str().unwrap(), "--format", "json"]));
    let without = ok(&run(&[
        "check",
        &scenario("thesis/case1-torque.toml"),
        "--format",
        "json",
    ]));
    assert_eq!(with_bom, without);
    // Also through a pipe.
    ok(&piped(&["check", "-"], &bytes, None));
}

// ---- every command takes every scenario kind it can --------------------------

#[test]
fn view_draws_a_urdf_motion_with_its_collision_box_or_a_sphere_per_link() {
    let d = dir("view-urdf");
    let out = d.join("arm.html");
    let said = ok(&run(&[
        "view",
        &scenario("urdf/arm/reach-and-lift.toml"),
        "-o",
        out.to_str().unwrap(),
    ]));
    assert!(said.contains("frames"), "{said}");
    let data = page_data(&std::fs::read_to_string(&out).unwrap());
    assert_eq!(data["kind"], "motion");
    let bodies = data["bodies"].as_array().unwrap();
    assert!(bodies.len() >= 3, "{bodies:?}");
    // The base's collision is one box: drawn as it, at its centre; the
    // other links have no collision geometry: spheres.
    for b in bodies {
        assert!(b["link"].is_string(), "{b}");
        assert!(b["mass"].as_f64().unwrap() > 0.0, "{b}");
        let boxed = b["link"] == "base";
        assert_eq!(!b["dims"].is_null(), boxed, "{b}");
    }
    assert_eq!(bodies[0]["link"], "base");
    assert_eq!(bodies[0]["dims"], serde_json::json!([0.3, 0.2, 0.06]));
    assert_eq!(
        data["frames"][0]["poses"][0].as_array().unwrap()[..3],
        [0.0, 0.0, 0.03]
    );
    assert!(data["note"].as_str().unwrap().contains("URDF links"));
    let frames = data["frames"].as_array().unwrap();
    assert!(frames.len() > 10);
    for f in frames {
        assert_eq!(f["poses"].as_array().unwrap().len(), bodies.len());
    }
    // The base rests; the arm's last link moves (it lifts the payload).
    let pose = |f: &Value, k: usize| -> Vec<f64> {
        f["poses"][k].as_array().unwrap()[..3]
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect()
    };
    let (first, last) = (&frames[0], frames.last().unwrap());
    assert_eq!(pose(first, 0), pose(last, 0));
    let k = bodies.len() - 1;
    let moved: f64 = pose(first, k)
        .iter()
        .zip(pose(last, k))
        .map(|(a, b)| (a - b).powi(2))
        .sum::<f64>()
        .sqrt();
    assert!(moved > 0.01, "the last link moved {moved} m");
}

#[test]
fn urdf_link_spheres_sit_at_the_icubes_body_centres() {
    // Thesis Case 3 twice: the I-Cubes file and its URDF twin. The URDF's
    // link mass centres are the I-Cubes bodies' centres at every frame.
    let d = dir("view-twins");
    let (a, b) = (d.join("icubes.html"), d.join("urdf.html"));
    ok(&run(&[
        "view",
        &scenario("thesis/case3-2c1l.toml"),
        "-o",
        a.to_str().unwrap(),
    ]));
    ok(&run(&[
        "view",
        &scenario("urdf/icubes/case3.toml"),
        "-o",
        b.to_str().unwrap(),
    ]));
    let (ic, ur) = (
        page_data(&std::fs::read_to_string(&a).unwrap()),
        page_data(&std::fs::read_to_string(&b).unwrap()),
    );
    let centres = |v: &Value| -> Vec<Vec<[f64; 3]>> {
        v["frames"]
            .as_array()
            .unwrap()
            .iter()
            .map(|f| {
                let mut c: Vec<[f64; 3]> = f["poses"]
                    .as_array()
                    .unwrap()
                    .iter()
                    .map(|p| std::array::from_fn(|i| p[i].as_f64().unwrap()))
                    .collect();
                c.sort_by(|x, y| x.partial_cmp(y).unwrap());
                c
            })
            .collect()
    };
    let (ci, cu) = (centres(&ic), centres(&ur));
    assert_eq!(ci.len(), cu.len());
    for (fi, fu) in ci.iter().zip(&cu) {
        assert_eq!(fi.len(), fu.len(), "{fi:?} vs {fu:?}");
        for (p, q) in fi.iter().zip(fu) {
            for k in 0..3 {
                assert!((p[k] - q[k]).abs() < 1e-5, "{fi:?} vs {fu:?}");
            }
        }
    }
}

#[test]
fn report_of_a_urdf_motion_embeds_the_viewer() {
    let d = dir("report-urdf");
    let out = run(&[
        "report",
        &scenario("urdf/arm/reach-and-lift.toml"),
        "-o",
        d.to_str().unwrap(),
    ]);
    ok(&out);
    let html = std::fs::read_to_string(d.join("report.html")).unwrap();
    let data = page_data(&html);
    assert_eq!(data["kind"], "motion");
    assert!(!data["bodies"].as_array().unwrap().is_empty());
}

#[cfg(feature = "simulate")]
#[test]
fn simulate_refuses_a_urdf_scenario_in_words() {
    let out = run(&["simulate", &scenario("urdf/arm/reach-and-lift.toml")]);
    fails_with(
        &out,
        2,
        &[
            "reach-and-lift.toml",
            "a motion scenario of a URDF robot",
            "the rapier cross-check builds I-Cubes body systems only",
        ],
    );
}

// ---- a grid coarser than V_N ----------------------------------------------------

#[test]
fn a_grid_coarser_than_the_total_normal_load_is_refused_naming_method_hs() {
    let file = scenario("thesis/case1-torque.toml");
    let out = run(&["check", &file, "--method", "grid", "--hs", "1e300"]);
    fails_with(
        &out,
        2,
        &["method.hs", "1e300", "total normal load", "F_Rz"],
    );
}

#[test]
fn a_grid_coarser_than_v_n_along_one_axis_is_refused_naming_it() {
    // Case 1 (n_z = 2): V_N's extents along F_z4 and F_z5 from the exact
    // method's plot; an h_s between the smaller one and F_Rz passes the
    // total-load check but not the extent check.
    let file = scenario("thesis/case1-torque.toml");
    let v: Value = serde_json::from_str(&ok(&run(&["check", &file, "--format", "json"]))).unwrap();
    let f_rz = v["loads"]["F_R"][2].as_f64().unwrap();
    let vn = v["percentage"]["plot"]["valid_normal_forces"]
        .as_array()
        .unwrap();
    let extent = |k: usize| {
        let xs: Vec<f64> = vn.iter().map(|p| p[k].as_f64().unwrap()).collect();
        xs.iter().cloned().fold(f64::MIN, f64::max) - xs.iter().cloned().fold(f64::MAX, f64::min)
    };
    let (e4, e5) = (extent(0), extent(1));
    let smaller = e4.min(e5);
    assert!(smaller < 0.9 * f_rz, "extents {e4}, {e5}, F_Rz {f_rz}");
    let hs = (smaller + f_rz) / 2.0;
    let axis = if e4 < e5 { "F_z4" } else { "F_z5" };
    let out = run(&["check", &file, "--method", "grid", "--hs", &hs.to_string()]);
    let err = fails_with(
        &out,
        2,
        &["method.hs", &format!("V_N's extent along {axis}")],
    );
    // The largest h_s the message offers runs.
    let i = err.find("take h_s ≤ ").unwrap() + "take h_s ≤ ".len();
    let limit = &err[i..i + err[i..].find(" N").unwrap()];
    let limit_value: f64 = limit.parse().unwrap();
    assert!(
        (limit_value - smaller).abs() <= 1e-5 * smaller,
        "{limit} vs {smaller}"
    );
    ok(&run(&["check", &file, "--method", "grid", "--hs", limit]));
    // The thesis' own h_s still runs.
    ok(&run(&["check", &file, "--method", "grid"]));
}

// ---- output hygiene ---------------------------------------------------------------

/// Case 1 with its name replaced by `name` (a TOML basic string).
fn case1_named(d: &Path, name: &str) -> String {
    let text = std::fs::read_to_string(scenario("thesis/case1-torque.toml")).unwrap();
    let start = text.find("name = ").unwrap();
    let end = start + text[start..].find('\n').unwrap();
    let text = format!("{}name = \"{name}\"{}", &text[..start], &text[end..]);
    let f = d.join("named.toml");
    std::fs::write(&f, text).unwrap();
    f.to_string_lossy().into_owned()
}

#[test]
fn control_characters_in_a_name_are_escaped_in_tables_svg_and_pages() {
    let d = dir("controls");
    let f = case1_named(&d, "x\\u001b[2J\\r\\npotential  stable\\u202e");
    let table = ok(&run(&["check", &f]));
    assert!(
        !table.contains('\u{1b}') && !table.contains('\r'),
        "{table:?}"
    );
    assert!(!table.contains('\u{202e}'), "{table:?}");
    assert!(
        table.contains("x\\u{1b}[2J\\r\\npotential  stable\\u{202e}"),
        "{table}"
    );
    // The forged line is not a line of its own.
    assert!(
        !table.lines().any(|l| l.starts_with("potential  stable")),
        "{table}"
    );
    let svg = ok(&run(&["plot", "mu-min", &f]));
    assert!(!svg.contains('\u{1b}') && svg.contains("\\u{1b}"), "{svg}");
    roxmltree::Document::parse(&svg).expect("the SVG is well-formed XML");
    let page = d.join("view.html");
    ok(&run(&["view", &f, "-o", page.to_str().unwrap()]));
    let html = std::fs::read_to_string(&page).unwrap();
    let title = &html[html.find("<title>").unwrap()..html.find("</title>").unwrap()];
    assert!(
        title.contains("\\u{1b}") && !title.contains('\u{1b}'),
        "{title}"
    );
    // JSON keeps the exact text.
    let json: Value = serde_json::from_str(&ok(&run(&["check", &f, "--format", "json"]))).unwrap();
    assert_eq!(json["scenario"], "x\u{1b}[2J\r\npotential  stable\u{202e}");
}

#[test]
fn control_characters_in_an_error_message_are_escaped() {
    let d = dir("error-controls");
    let f = d.join("bad.toml");
    std::fs::write(&f, "\"a\\u001b[31mb\" = 1\n").unwrap();
    let err = fails_with(&run(&["check", f.to_str().unwrap()]), 2, &["\\u{1b}"]);
    assert!(!err.contains('\u{1b}'), "{err:?}");
}

#[test]
fn csv_headers_quote_joint_names_with_commas_and_quotes() {
    let d = dir("csv-quote");
    let folder = root().join("scenarios/urdf/icubes");
    for f in ["case3.toml", "case3.urdf"] {
        let text = std::fs::read_to_string(folder.join(f)).unwrap();
        let text = text.replace("joint_1", "j,1 &quot;x&quot;");
        let text = if f.ends_with(".toml") {
            text.replace("[motion.j,1 &quot;x&quot;]", "[motion.'j,1 \"x\"']")
        } else {
            text
        };
        std::fs::write(d.join(f), text).unwrap();
    }
    let toml_file = d.join("case3.toml");
    let csv = ok(&run(&[
        "analyze",
        toml_file.to_str().unwrap(),
        "--format",
        "csv",
    ]));
    let header = csv.lines().next().unwrap();
    assert!(header.starts_with("t,\"j,1 \"\"x\"\"\",F_Rx,"), "{header}");
    // Every row has as many fields as the header when read by RFC 4180.
    fn fields(line: &str) -> usize {
        let (mut n, mut quoted) = (1, false);
        for c in line.chars() {
            match c {
                '"' => quoted = !quoted,
                ',' if !quoted => n += 1,
                _ => {}
            }
        }
        n
    }
    let n = fields(header);
    for row in csv.lines().skip(1) {
        assert_eq!(fields(row), n, "{row}");
    }
}

#[cfg(unix)]
#[test]
fn output_through_a_symlink_replaces_its_target_and_keeps_permissions() {
    use std::os::unix::fs::PermissionsExt;
    let d = dir("symlink");
    let target = d.join("real.svg");
    std::fs::write(&target, "old").unwrap();
    std::fs::set_permissions(&target, std::fs::Permissions::from_mode(0o600)).unwrap();
    let link = d.join("link.svg");
    std::os::unix::fs::symlink("real.svg", &link).unwrap();
    ok(&run(&["plot", "efficiency", "-o", link.to_str().unwrap()]));
    let meta = std::fs::symlink_metadata(&link).unwrap();
    assert!(meta.file_type().is_symlink(), "the link was replaced");
    let text = std::fs::read_to_string(&target).unwrap();
    assert!(text.starts_with("<svg"), "{text}");
    let mode = std::fs::metadata(&target).unwrap().permissions().mode() & 0o777;
    assert_eq!(mode, 0o600);
    // A dangling link gets its target created.
    let dangling = d.join("dangling.svg");
    std::os::unix::fs::symlink("made.svg", &dangling).unwrap();
    ok(&run(&[
        "plot",
        "efficiency",
        "-o",
        dangling.to_str().unwrap(),
    ]));
    assert!(std::fs::symlink_metadata(&dangling)
        .unwrap()
        .file_type()
        .is_symlink());
    assert!(std::fs::read_to_string(d.join("made.svg"))
        .unwrap()
        .starts_with("<svg"));
}

#[cfg(target_os = "linux")]
#[test]
fn help_onto_a_full_device_exits_1_with_a_message() {
    for args in [vec!["--help"], vec!["check", "--help"], vec!["--version"]] {
        let full = std::fs::OpenOptions::new()
            .write(true)
            .open("/dev/full")
            .unwrap();
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_steadfast"))
            .args(&args)
            .stdout(full)
            .output()
            .unwrap();
        fails_with(&out, 1, &["standard output", "cannot write"]);
    }
    // Help on a working output still exits 0.
    assert!(ok(&run(&["--help"])).contains("Usage"));
}

#[test]
fn the_mu_range_message_starts_at_zero() {
    let d = dir("mu-range");
    let text = std::fs::read_to_string(scenario("thesis/case1-torque.toml")).unwrap();
    let start = text.find("mu = ").unwrap();
    let end = start + text[start..].find('\n').unwrap();
    for mu in ["-2e6", "2e6", "-0.5"] {
        let f = d.join("mu.toml");
        std::fs::write(&f, format!("{}mu = {mu}{}", &text[..start], &text[end..])).unwrap();
        let err = fails_with(
            &run(&["check", f.to_str().unwrap()]),
            2,
            &["mu", "[0, 1e6]"],
        );
        assert!(!err.contains("-1e6"), "{err}");
    }
}

#[test]
fn an_empty_urdf_robot_is_said_to_have_no_links() {
    let d = dir("empty-urdf");
    let text = std::fs::read_to_string(scenario("urdf/icubes/case3.toml")).unwrap();
    std::fs::write(d.join("case3.toml"), text).unwrap();
    std::fs::write(d.join("case3.urdf"), "<robot name=\"empty\"/>\n").unwrap();
    let f = d.join("case3.toml");
    let err = fails_with(&run(&["analyze", f.to_str().unwrap()]), 2, &["no links"]);
    assert!(!err.contains("loop"), "{err}");
}

// ---- contact numbering -------------------------------------------------------------

#[test]
fn a_counterexample_names_its_contacts_from_1_like_the_table() {
    // Case 1 is not guaranteed stable: its counterexample's support and the
    // non-zero normal forces of the table line are the same contacts.
    let file = scenario("thesis/case1-torque.toml");
    let v: Value = serde_json::from_str(&ok(&run(&["check", &file, "--format", "json"]))).unwrap();
    let ce = &v["guaranteed"]["counterexample"];
    let support: Vec<u64> = ce["support"]
        .as_array()
        .unwrap_or_else(|| panic!("no counterexample in {v}"))
        .iter()
        .map(|x| x.as_u64().unwrap())
        .collect();
    let n_c = v["contacts"].as_u64().unwrap();
    assert!(
        support.iter().all(|&i| (1..=n_c).contains(&i)),
        "{support:?}"
    );
    let forces = ce["normal_forces"].as_array().unwrap();
    for (i, f) in forces.iter().enumerate() {
        if f.as_f64().unwrap() != 0.0 {
            assert!(support.contains(&(i as u64 + 1)), "{support:?} {forces:?}");
        }
    }
    let table = ok(&run(&["check", &file]));
    let line = table.lines().find(|l| l.starts_with("guaranteed")).unwrap();
    for (i, f) in forces.iter().enumerate() {
        if f.as_f64().unwrap() != 0.0 {
            assert!(line.contains(&format!("P{}:", i + 1)), "{line}");
        }
    }
}
