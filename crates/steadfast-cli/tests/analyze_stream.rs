//! `analyze` writes its per-instant output (JSON, CSV) and its table to
//! standard output as it renders, instead of building one string: the
//! snapshots were taken from the whole-string output before streaming, so
//! these tests check that the bytes did not change. And a motion whose
//! joints × instants pass `steadfast::limits::MAX_JOINT_INSTANTS` is
//! refused before anything of that size is allocated.

use std::path::PathBuf;

use assert_cmd::Command;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn stdout(args: &[&str]) -> String {
    let out = Command::cargo_bin("steadfast")
        .unwrap()
        .current_dir(root())
        .args(args)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

const CASE4: &str = "scenarios/thesis/case4-3c2l.toml";
const SNAKE: &str = "scenarios/urdf/snake/lift-head.toml";

#[test]
fn streamed_table_of_case4_equals_the_whole_string_output() {
    let text = stdout(&["analyze", CASE4, "--step", "0.4"]);
    insta::assert_snapshot!("case4_table", text);
}

#[test]
fn streamed_json_of_case4_equals_the_whole_string_output() {
    let text = stdout(&["analyze", CASE4, "--step", "0.4", "--format", "json"]);
    insta::assert_snapshot!("case4_json", text);
}

#[test]
fn streamed_csv_of_case4_equals_the_whole_string_output() {
    let text = stdout(&["analyze", CASE4, "--step", "0.4", "--format", "csv"]);
    insta::assert_snapshot!("case4_csv", text);
}

#[test]
fn streamed_json_and_csv_of_a_urdf_snake_equal_the_whole_string_output() {
    let args = ["analyze", SNAKE, "--step", "0.1", "--potential-only"];
    let json = stdout(&[&args[..], &["--format", "json"]].concat());
    insta::assert_snapshot!("snake_json", json);
    let csv = stdout(&[&args[..], &["--format", "csv"]].concat());
    insta::assert_snapshot!("snake_csv", csv);
}

/// A URDF chain: `revolute` moving joints, then `fixed` fixed links, each
/// link a small box; and its scenario on `n_d` intervals, in a fresh folder.
fn chain_scenario(tag: &str, revolute: usize, fixed: usize, n_d: usize) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("chain-{tag}"));
    std::fs::create_dir_all(&dir).unwrap();
    let link = |k: usize| {
        format!(
            r#"<link name="l{k}"><inertial><mass value="0.1"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial></link>"#
        )
    };
    let mut urdf = String::from(r#"<?xml version="1.0"?><robot name="chain">"#);
    urdf.push_str(&link(0));
    let mut toml = String::from(
        "mu = 0.5\ncontacts = [\n  { position = [-0.1, -0.1, 0.0] },\n  \
         { position = [0.1, -0.1, 0.0] },\n  { position = [0.0, 0.1, 0.0] },\n]\n\
         [robot]\nurdf = \"chain.urdf\"\n",
    );
    toml.push_str(&format!("[discretisation]\nn_d = {n_d}\nt_f = 1.0\n"));
    for k in 1..=revolute + fixed {
        urdf.push_str(&link(k));
        let kind = if k <= revolute { "revolute" } else { "fixed" };
        urdf.push_str(&format!(
            r#"<joint name="j{k}" type="{kind}"><origin xyz="0 0 0.01"/><parent link="l{}"/><child link="l{k}"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>"#,
            k - 1
        ));
        if k <= revolute {
            toml.push_str(&format!(
                "[motion.j{k}]\nkind = \"quintic\"\nq0 = 0.0\nqf = 0.001\nt_f = 1.0\n"
            ));
        }
    }
    urdf.push_str("</robot>\n");
    std::fs::write(dir.join("chain.urdf"), urdf).unwrap();
    let file = dir.join("chain.toml");
    std::fs::write(&file, toml).unwrap();
    file
}

fn refused(file: &std::path::Path) -> String {
    let out = Command::cargo_bin("steadfast")
        .unwrap()
        .args(["analyze", file.to_str().unwrap(), "--format", "json"])
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(2),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(out.stdout.is_empty());
    String::from_utf8(out.stderr).unwrap()
}

#[test]
fn a_thousand_joints_at_two_hundred_thousand_intervals_are_refused_naming_both() {
    // Each factor within its own limit (1 000 moving joints, N_d ≤ 10⁶);
    // the product, 2·10⁸ joint angles, was 5.9 GB and an abort.
    let err = refused(&chain_scenario("joints", 1000, 0, 200_000));
    assert!(err.contains("discretisation.n_d × joints"), "{err}");
    assert!(err.contains("200001 instants × 1000 joints"), "{err}");
}

#[test]
fn many_fixed_links_at_a_million_intervals_are_refused_naming_the_bodies() {
    // The base, one moving and 200 fixed links.
    let err = refused(&chain_scenario("bodies", 1, 200, 1_000_000));
    assert!(err.contains("discretisation.n_d × bodies"), "{err}");
    assert!(err.contains("1000001 instants × 202 bodies"), "{err}");
}
