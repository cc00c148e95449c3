//! `steadfast plot …` and `steadfast report`: the SVGs of the thesis
//! figures (snapshots), the timing plot's structure, bad input (exit 2,
//! the field named) and self-contained reports of the thesis scenarios.

use std::path::{Path, PathBuf};

use assert_cmd::Command;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn steadfast() -> Command {
    let mut c = Command::cargo_bin("steadfast").unwrap();
    c.current_dir(root());
    c
}

/// Standard output of a successful run.
fn run(args: &[&str]) -> String {
    let out = steadfast().args(args).output().unwrap();
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

/// Standard error of a run that must fail with exit code 2.
fn bad(args: &[&str]) -> String {
    let out = steadfast().args(args).output().unwrap();
    assert_eq!(out.status.code(), Some(2), "{args:?}");
    String::from_utf8(out.stderr).unwrap()
}

fn parse(text: &str) -> roxmltree::Document<'_> {
    roxmltree::Document::parse(text).unwrap_or_else(|e| panic!("not well-formed XML: {e}"))
}

fn count(doc: &roxmltree::Document, tag: &str, attr: &str, value: &str) -> usize {
    doc.descendants()
        .filter(|n| n.has_tag_name(tag) && n.attribute(attr) == Some(value))
        .count()
}

fn has_text(doc: &roxmltree::Document, want: &str) -> bool {
    doc.descendants()
        .any(|n| n.has_tag_name("text") && n.text().map(str::trim) == Some(want))
}

const INSCRIBED: &str = "#1F77B4";
const OUTER: &str = "#FF7F0E";

#[test]
fn efficiency_plot_has_nine_inscribed_and_nine_outer_points() {
    let text = run(&["plot", "efficiency"]);
    let doc = parse(&text);
    // N = 4…20 even, plus one legend marker each (outer: triangles).
    assert_eq!(count(&doc, "circle", "fill", INSCRIBED), 9 + 1);
    assert_eq!(count(&doc, "polygon", "fill", OUTER), 9 + 1);
    assert!(has_text(&doc, "cone (exact), η = 1"));
    assert!(has_text(&doc, "efficiency η (–)"));
    assert!(has_text(&doc, "number of pyramid faces N (–)"));
    insta::assert_snapshot!("efficiency", text);
}

#[test]
fn mu_min_plot_of_fig4_7_has_the_cone_line_and_both_bounds() {
    let text = run(&["plot", "mu-min", "scenarios/thesis/fig4-7.toml"]);
    let doc = parse(&text);
    assert_eq!(count(&doc, "circle", "fill", INSCRIBED), 9 + 1);
    assert_eq!(count(&doc, "polygon", "fill", OUTER), 9 + 1);
    assert!(has_text(&doc, "cone (exact), μ_min = 0.245814"));
    assert!(has_text(&doc, "μ_min (–)"));
    insta::assert_snapshot!("mu_min_fig4_7", text);
}

#[test]
fn plot_writes_the_file_given_with_o() {
    let path = Path::new(env!("CARGO_TARGET_TMPDIR")).join("plot-efficiency.svg");
    let msg = run(&[
        "plot",
        "efficiency",
        "--faces",
        "4,8",
        "-o",
        path.to_str().unwrap(),
    ]);
    assert!(msg.starts_with("wrote "));
    let text = std::fs::read_to_string(&path).unwrap();
    assert_eq!(count(&parse(&text), "circle", "fill", INSCRIBED), 2 + 1);
}

#[test]
fn timing_plot_measures_each_model_at_each_size() {
    // Not deterministic: structure only.
    let text = run(&[
        "plot",
        "timing",
        "--contacts",
        "4,9,20",
        "--friction",
        "pyramid:4,cone",
    ]);
    let doc = parse(&text);
    assert_eq!(count(&doc, "circle", "fill", "#1F77B4"), 3 + 1);
    assert_eq!(count(&doc, "circle", "fill", "#FF7F0E"), 3 + 1);
    assert!(has_text(&doc, "pyramid:4"));
    assert!(has_text(&doc, "cone"));
    assert!(has_text(&doc, "number of contacts n_c (–, log scale)"));
}

#[test]
fn bad_plot_input_names_the_option_and_exits_2() {
    assert!(bad(&["plot", "efficiency", "--faces", "4,5"]).contains("--faces"));
    assert!(bad(&[
        "plot",
        "mu-min",
        "scenarios/thesis/fig4-7.toml",
        "--faces",
        "3"
    ])
    .contains("--faces"));
    assert!(bad(&["plot", "timing", "--contacts", "3"]).contains("--contacts"));
    assert!(bad(&["plot", "timing", "--friction", "pyramid:5"]).contains("pyramid:5"));
    assert!(bad(&["plot", "mu-min", "no-such-file.toml"]).contains("no-such-file.toml"));
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("no-such-dir/x.svg");
    assert!(bad(&["plot", "efficiency", "-o", dir.to_str().unwrap()]).contains("cannot write"));
}

/// The static thesis scenarios: every `scenarios/thesis/*.toml` that
/// `check` accepts.
fn static_scenarios() -> Vec<String> {
    let mut files: Vec<String> = std::fs::read_dir(root().join("scenarios/thesis"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .map(|p| {
            format!(
                "scenarios/thesis/{}",
                p.file_name().unwrap().to_str().unwrap()
            )
        })
        .filter(|f| {
            steadfast()
                .args(["check", f])
                .output()
                .unwrap()
                .status
                .success()
        })
        .collect();
    files.sort();
    files
}

#[test]
fn report_of_each_static_thesis_scenario_is_self_contained() {
    let files = static_scenarios();
    assert!(files.len() >= 3, "{files:?}");
    for file in files {
        let stem = Path::new(&file)
            .file_stem()
            .unwrap()
            .to_str()
            .unwrap()
            .to_string();
        let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("report-{stem}"));
        let _ = std::fs::remove_dir_all(&dir);
        run(&["report", &file, "-o", dir.to_str().unwrap()]);
        let html = std::fs::read_to_string(dir.join("report.html")).unwrap();
        for banned in [
            "http:", "https:", "src=", "href=", "<script", "<link", "url(", "@import",
        ] {
            assert!(!html.contains(banned), "{file}: report contains {banned:?}");
        }
        assert!(html.starts_with("<!DOCTYPE html>"));
        assert!(html.contains("<style>"));
        for section in [
            "Scenario",
            "Loads",
            "Potential stability",
            "Margin and μ_min",
            "Bounds by friction model",
        ] {
            assert!(
                html.contains(&format!("<h2>{section}</h2>")),
                "{file}: no {section}"
            );
        }
        assert!(html.contains("potentially stable"), "{file}");
        // The μ_min figure, inline and well-formed.
        assert_eq!(html.matches("<svg").count(), 1, "{file}");
        let (start, end) = (html.find("<svg").unwrap(), html.find("</svg>").unwrap());
        let doc = parse(&html[start..end + "</svg>".len()]);
        assert!(has_text(&doc, "μ_min (–)"));
        // result.json is exactly what `check --bounds --format json` prints.
        let json = std::fs::read_to_string(dir.join("result.json")).unwrap();
        assert_eq!(
            json,
            run(&["check", &file, "--bounds", "--format", "json"]),
            "{file}"
        );
    }
}

#[test]
fn report_of_case1_shows_the_witness_forces_and_fig4_7_its_mu_min() {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("report-evidence");
    run(&[
        "report",
        "scenarios/thesis/case1-torque.toml",
        "-o",
        dir.to_str().unwrap(),
    ]);
    let html = std::fs::read_to_string(dir.join("report.html")).unwrap();
    assert!(html.contains("Witness contact forces"));
    assert!(html.contains("<th>Fz (N)</th>"));
    assert_eq!(
        html.matches("<td>P").count(),
        2 * 5,
        "contacts and witness tables"
    );
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("report-fig4-7-evidence");
    run(&[
        "report",
        "scenarios/thesis/fig4-7.toml",
        "-o",
        dir.to_str().unwrap(),
    ]);
    let html = std::fs::read_to_string(dir.join("report.html")).unwrap();
    assert!(html.contains("<td>0.297995</td>"), "μ_min under pyramid:4");
    assert!(html.contains("Exact cone: μ_min = 0.245814"));
}

#[test]
fn report_of_an_unstable_load_shows_the_certificate() {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR"));
    let file = dir.join("tipping.toml");
    std::fs::write(
        &file,
        "mu = 0.3\nreference_point = [0, 0, 0]\n\
         [[contacts]]\nposition = [0, 0, 0]\n[[contacts]]\nposition = [0.06, 0, 0]\n\
         [[contacts]]\nposition = [0, 0.06, 0]\n\
         [reaction]\nF_R = [0, 0, 1]\nM_O = [0.5, 0, 0]\n",
    )
    .unwrap();
    let out = dir.join("report-tipping");
    run(&[
        "report",
        file.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
    ]);
    let html = std::fs::read_to_string(out.join("report.html")).unwrap();
    assert!(html.contains("not potentially stable"));
    assert!(html.contains("Farkas certificate"));
    assert!(html.contains("<th>c·w (N)</th>"));
}

#[test]
fn bad_report_input_exits_2() {
    let out = Path::new(env!("CARGO_TARGET_TMPDIR")).join("report-bad");
    assert!(
        bad(&["report", "no-such-file.toml", "-o", out.to_str().unwrap()])
            .contains("no-such-file.toml")
    );
}

#[test]
fn readme_pictures_are_current() {
    // Regenerate with `bash docs/img/regenerate.sh`.
    for (file, args) in [
        ("docs/img/efficiency.svg", vec!["plot", "efficiency"]),
        (
            "docs/img/mu-min.svg",
            vec!["plot", "mu-min", "scenarios/thesis/fig4-7.toml"],
        ),
    ] {
        let committed = std::fs::read_to_string(root().join(file)).unwrap();
        assert!(
            committed == run(&args),
            "{file} is stale: run docs/img/regenerate.sh"
        );
    }
}
