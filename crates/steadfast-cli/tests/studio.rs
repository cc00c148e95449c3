//! `steadfast studio`: without the `studio` feature (the default) it is
//! refused, exit 2, naming the rebuild; with it the page is self-contained
//! and holds the start state, and what the studio cannot open is refused in
//! words. The browser side is tested in studio-tests/ (scripts/studio.sh).

use crate::support::steadfast;

#[cfg(not(feature = "studio"))]
#[test]
fn studio_is_refused_with_the_rebuild_command_and_exit_2() {
    let out = steadfast(&["studio", "scenarios/thesis/case1-torque.toml"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("this build has no studio command"), "{err}");
    assert!(
        err.contains("cargo install --locked --path crates/steadfast-cli --features studio"),
        "{err}"
    );
    let top = String::from_utf8(steadfast(&["--help"]).stdout).unwrap();
    let line = top
        .lines()
        .find(|l| l.trim_start().starts_with("studio"))
        .unwrap_or_else(|| panic!("{top}"));
    assert!(line.contains("not in this build"), "{line}");
}

#[cfg(feature = "studio")]
#[test]
fn studio_page_is_self_contained_and_starts_from_the_file() {
    let out = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("studio-case1.html");
    let o = out.to_str().unwrap();
    let r = steadfast(&["studio", "scenarios/thesis/case1-torque.toml", "-o", o]);
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let html = std::fs::read_to_string(&out).unwrap();
    for banned in [
        "<script src",
        "<link",
        "src=\"http",
        "href=\"http",
        "@import",
    ] {
        assert!(!html.contains(banned), "page contains {banned:?}");
    }
    assert!(html.contains("\"weight\":1.0"), "the start state");
    assert!(
        html.contains("id=\"sts-wasm\">H4sI"),
        "the wasm inlined, gzipped (1f 8b 08)"
    );
    assert!(html.len() < 3_000_000, "{} bytes", html.len());
}

#[cfg(feature = "studio")]
#[test]
fn studio_opens_a_urdf_robot_with_its_urdf_and_refuses_a_bad_field_with_exit_2() {
    let out = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("studio-arm.html");
    let r = steadfast(&[
        "studio",
        "scenarios/urdf/arm/reach-and-lift.toml",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let html = std::fs::read_to_string(&out).unwrap();
    assert!(
        html.contains("{\"name\":\"box-arm.urdf\",\"text\":\"<?xml"),
        "the URDF beside the state"
    );
    let bad = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("studio-bad.toml");
    std::fs::write(
        &bad,
        "mu = -1\n[[contacts]]\nposition = [0, 0, 0]\n[reaction]\nF_R = [0, 0, 1]\nM_O = [0, 0, 0]\n",
    )
    .unwrap();
    let r = steadfast(&["studio", bad.to_str().unwrap(), "-o", "/dev/null"]);
    let err = String::from_utf8_lossy(&r.stderr);
    assert_eq!(r.status.code(), Some(2), "{err}");
    assert!(err.contains("mu"), "{err}");
}

#[cfg(feature = "studio")]
#[test]
fn studio_opens_an_icubes_motion_and_refuses_one_with_too_many_instants() {
    let out = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("studio-case3.html");
    let o = out.to_str().unwrap();
    let r = steadfast(&["studio", "scenarios/thesis/case3-2c1l.toml", "-o", o]);
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let html = std::fs::read_to_string(&out).unwrap();
    assert!(
        html.contains("\"robot\":{"),
        "the motion as the start state"
    );
    let fine = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("studio-fine.toml");
    let text =
        std::fs::read_to_string(crate::support::root().join("scenarios/thesis/case3-2c1l.toml"))
            .unwrap()
            .replace("h = 2.0 ", "h = 0.00005 ");
    std::fs::write(&fine, text).unwrap();
    let r = steadfast(&["studio", fine.to_str().unwrap(), "-o", "/dev/null"]);
    let err = String::from_utf8_lossy(&r.stderr);
    assert_eq!(r.status.code(), Some(2), "{err}");
    assert!(
        err.contains("discretisation.h") && err.contains("at most 100001"),
        "{err}"
    );
}
