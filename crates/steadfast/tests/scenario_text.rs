//! Scenario text (TOML or JSON) read by the library's one rule set, the
//! one the CLI and Python call: fixed-size arrays take exactly their
//! length, the text is capped, a byte-order mark is ignored.

use steadfast::text::{parse_motion, parse_scenario, parse_static, AnyScenario, Format};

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
    assert!(parse_scenario(&big, Format::Toml).is_err());
}

#[test]
fn a_leading_byte_order_mark_is_ignored() {
    let with_bom = format!("\u{feff}{TOML}");
    assert!(parse_static(&with_bom, Format::Toml).is_ok());
    assert!(parse_static(&format!("\u{feff}{JSON}"), Format::Json).is_ok());
}

#[test]
fn a_robot_table_makes_a_motion_scenario() {
    assert!(matches!(
        parse_scenario(TOML, Format::Toml).unwrap(),
        AnyScenario::Static(_)
    ));
    let case3 = std::fs::read_to_string(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../scenarios/thesis/case3-2c1l.toml"),
    )
    .unwrap();
    let AnyScenario::Motion(m) = parse_scenario(&case3, Format::Toml).unwrap() else {
        panic!("case 3 is a motion");
    };
    assert_eq!(*m, parse_motion(&case3, Format::Toml).unwrap());
    let e = parse_motion(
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
