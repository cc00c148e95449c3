//! Scenario text (TOML or JSON) read by the library's one rule set, the
//! one the CLI and Python call: fixed-size arrays take exactly their
//! length, the text is capped, a byte-order mark is ignored.

use steadfast::motion::MotionScenario;
use steadfast::scenario::{Document, Kind, Scenario};
use steadfast::text::{parse, Format, TextError};

fn parse_static(text: &str, format: Format) -> Result<Scenario, TextError> {
    match Document::parse(text, format)? {
        Document::Static(s) => Ok(*s),
        other => panic!("not static: {:?}", other.kind()),
    }
}

const TOML: &str = "mu = 0.3\ncontacts = [\n  { position = [0, 0, 0] },\n  { position = [1, 0, 0] },\n  { position = [0, 1, 0] },\n]\n[reaction]\nF_R = [0, 0, 1]\nM_O = [0, 0, 0]\n";

const JSON: &str = r#"{"mu": 0.3, "contacts": [{"position": [0, 0, 0]}, {"position": [1, 0, 0]}, {"position": [0, 1, 0]}], "reaction": {"F_R": [0, 0, 1], "M_O": [0, 0, 0]}}"#;

#[test]
fn fixed_size_arrays_take_exactly_their_elements_in_toml_and_json() {
    assert_eq!(parse_static(TOML, Format::Toml).unwrap().contacts.len(), 3);
    assert_eq!(
        parse_static(JSON, Format::Json).unwrap(),
        parse_static(TOML, Format::Toml).unwrap()
    );
    // TOML's own reader takes [0, 0, 0, 9] as [0, 0, 0].
    let long = TOML.replacen("[1, 0, 0]", "[1, 0, 0, 9]", 1);
    let e = parse_static(&long, Format::Toml).unwrap_err();
    assert_eq!(e.field, "contacts[1].position");
    assert!(e.reason.starts_with("too many elements (4)"), "{e}");
    let e = parse_static(&JSON.replacen("[1, 0, 0]", "[1, 0, 0, 9]", 1), Format::Json).unwrap_err();
    assert_eq!(e.field, "contacts[1].position");
    assert!(e.reason.starts_with("too many elements (4)"), "{e}");
    let e = parse_static(&TOML.replacen("[1, 0, 0]", "[1, 0]", 1), Format::Toml).unwrap_err();
    assert_eq!(e.field, "contacts[1].position");
    assert_eq!(e.location.map(|l| l.0), Some(4), "{e}");
    let e = parse_static(&format!("{JSON} {{}}"), Format::Json).unwrap_err();
    assert!(e.reason.contains("unexpected text after"), "{e}");
    assert_eq!(
        e.in_file("s.json"),
        format!(
            "s.json:1:{}: unexpected text after the JSON document",
            JSON.len() + 2
        )
    );
}

#[test]
fn scenario_text_over_the_cap_is_refused_before_parsing() {
    let max = steadfast::text::MAX_TEXT_BYTES;
    assert_eq!(max, 16 << 20);
    let big = format!("{TOML}#{}\n", "x".repeat(max));
    let e = parse_static(&big, Format::Toml).unwrap_err();
    assert!(e.reason.contains("16 MiB limit"), "{e}");
    assert!(Document::parse(&big, Format::Toml).is_err());
}

#[test]
fn a_leading_byte_order_mark_is_ignored() {
    let with_bom = format!("\u{feff}{TOML}");
    assert!(parse_static(&with_bom, Format::Toml).is_ok());
    assert!(parse_static(&format!("\u{feff}{JSON}"), Format::Json).is_ok());
}

#[test]
fn a_robot_table_makes_a_motion_scenario() {
    assert_eq!(
        Document::parse(TOML, Format::Toml).unwrap().kind(),
        Kind::Static
    );
    let case3 = std::fs::read_to_string(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../scenarios/thesis/case3-2c1l.toml"),
    )
    .unwrap();
    let Document::Motion(m) = Document::parse(&case3, Format::Toml).unwrap() else {
        panic!("case 3 is a motion");
    };
    assert_eq!(*m, parse::<MotionScenario>(&case3, Format::Toml).unwrap());
    let e = Document::parse(
        &case3.replace(
            "origin = [0.03, 0.06, 0.03]",
            "origin = [0.03, 0.06, 0.03, 1]",
        ),
        Format::Toml,
    )
    .unwrap_err();
    assert_eq!(e.field, "robot.passive.origin");
    assert_eq!(Format::of_path("a/b.json"), Format::Json);
    assert_eq!(Format::of_path("a/b.toml"), Format::Toml);
}

#[test]
fn the_document_kind_comes_from_the_top_level_keys() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let read = |p: &str| std::fs::read_to_string(root.join(p)).unwrap();
    let plan = read("scenarios/planning/3l3c-translate.toml");
    let d = Document::parse(&plan, Format::Toml).unwrap();
    assert_eq!(d.kind(), Kind::Plan);
    assert!(d.header().mu > 0.0);
    let Document::Plan(p) = &d else {
        unreachable!()
    };
    // The planner's read keeps the rules: a bad field has its line.
    let bad = plan.replacen("mu =", "mu = \"x\" #", 1);
    assert!(Document::parse(&bad, Format::Toml).is_err());
    assert!(p.parse::<toml::Table>().is_ok());
    let urdf = read("scenarios/urdf/arm/reach-and-lift.toml");
    let d = Document::parse(&urdf, Format::Toml).unwrap();
    assert_eq!(d.kind(), Kind::UrdfMotion);
    assert_eq!(d.urdf_path(), Some("box-arm.urdf"));
    let d = Document::parse(&read("scenarios/thesis/case1-torque.toml"), Format::Toml).unwrap();
    assert_eq!(d.kind(), Kind::Static);
    assert_eq!(d.header().h_s, Some(0.1));
}

#[test]
fn a_csv_motion_reads_its_file_through_the_front_end() {
    let case3 = std::fs::read_to_string(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../scenarios/thesis/case3-2c1l.toml"),
    )
    .unwrap();
    let start = case3.find("[[motion]]").unwrap();
    let end = case3[start..]
        .find("\n\n")
        .map_or(case3.len(), |e| start + e);
    let with_csv = format!(
        "{}[[motion]]\ncsv = \"q.csv\"\ninterpolation = \"linear\"{}",
        &case3[..start],
        &case3[end..]
    );
    // Without a reader of files, the name is refused, with its field.
    let e = Document::parse(&with_csv, Format::Toml).unwrap_err();
    assert_eq!(e.field, "motion[0].csv");
    let mut asked = Vec::new();
    let d = Document::parse_with(&with_csv, Format::Toml, &mut |p| {
        asked.push(p.to_string());
        Ok(steadfast::scenario::NamedText {
            shown: format!("dir/{p}"),
            text: "t, q\n0, 0\n1, 0.5\n".into(),
        })
    })
    .unwrap();
    assert_eq!(asked, ["q.csv"]);
    let Document::Motion(m) = d else { panic!() };
    assert_eq!(
        m.motion[0],
        steadfast::dynamics::TrajectorySpec::Samples {
            samples: vec![[0.0, 0.0], [1.0, 0.5]],
            interpolation: steadfast::dynamics::Interpolation::Linear
        }
    );
    // A bad row is named by the CSV file and its line.
    let e = Document::parse_with(&with_csv, Format::Toml, &mut |p| {
        Ok(steadfast::scenario::NamedText {
            shown: format!("dir/{p}"),
            text: "0, 0\n1\n".into(),
        })
    })
    .unwrap_err();
    assert!(
        e.in_file("s.toml")
            .starts_with("dir/q.csv:2:1: expected two numbers"),
        "{e}"
    );
}
