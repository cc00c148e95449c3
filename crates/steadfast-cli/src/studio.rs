//! `steadfast studio [FILE] [-o studio.html]`: one self-contained page that
//! runs the engine in the browser (crates/steadfast-studio compiled to
//! WebAssembly by the build script, docs/studio.md) to build a static
//! scene and see its stability live; the thesis' closing chapter (ch. 7)
//! asks for such an interface. Needs the `studio` feature (the WebAssembly
//! build takes minutes); a build without it keeps the command and refuses
//! to run it, saying how to rebuild, as `simulate` does.

/// How to get a build with the studio, as the command and its help say it.
pub const REBUILD: &str = "cargo install --locked --path crates/steadfast-cli --features studio";

/// Without the `studio` feature: refused (exit 2), naming the build that
/// has it.
#[cfg(not(feature = "studio"))]
pub fn studio(_file: Option<&str>, _out: &str) -> Result<String, crate::Failure> {
    Err(crate::Failure::Input(format!(
        "this build has no studio command; rebuild with `{REBUILD}`"
    )))
}

#[cfg(feature = "studio")]
pub use page::studio;

#[cfg(feature = "studio")]
mod page {
    use steadfast::motion::MotionScenario;
    use steadfast::scenario::{Document, Scenario};

    use crate::input::Input;
    use crate::Failure;

    const THREE: &str = include_str!("../assets/vendor/three/three.bundle.min.js");
    const THREE_LICENSE: &str = include_str!("../assets/vendor/three/LICENSE");
    const HTML: &str = include_str!("../assets/studio.html");
    const CSS: &str = include_str!("../assets/studio.css");
    const JS: &str = include_str!("../assets/studio.js");
    const DEFAULT: &str = include_str!("../assets/studio-default.toml");
    /// The engine, gzipped, and its wasm-bindgen glue (`--target web`),
    /// from build.rs.
    const WASM: &[u8] = include_bytes!(concat!(env!("OUT_DIR"), "/steadfast_studio_bg.wasm.gz"));
    const GLUE: &str = include_str!(concat!(env!("OUT_DIR"), "/steadfast_studio.js"));

    /// The page's start: a static scene or an I-Cubes motion, as JSON.
    enum Start {
        Static(Box<Scenario>),
        Motion(Box<MotionScenario>),
        /// With the text of the URDF file it names.
        Urdf(Box<steadfast::urdf::UrdfMotionScenario>, String),
        Lattice(Box<steadfast_plan::PlanProblem>),
    }

    /// `steadfast studio [FILE]`: writes the page to `out`.
    pub fn studio(file: Option<&str>, out: &str) -> Result<String, Failure> {
        let start = match file {
            Some(f) => {
                let input = Input::read(f)?;
                match &input.doc {
                    Document::Static(sc) => Start::Static(sc.clone()),
                    Document::Motion(sc) => Start::Motion(sc.clone()),
                    Document::UrdfMotion(sc) => Start::Urdf(sc.clone(), input.urdf()?),
                    Document::Plan(doc) => Start::Lattice(Box::new(
                        doc.parse()
                            .map_err(|e| Failure::Input(e.in_file(&input.name)))?,
                    )),
                }
            }
            None => Start::Static(Box::new(default_scene()?)),
        };
        // The start state is checked as the page will check it, so a
        // scenario the engine refuses is refused here, naming the field.
        let (state, title) = match &start {
            Start::Static(sc) => {
                let problem = sc.problem()?;
                sc.reaction(&problem)?;
                (serde_json::to_string(sc), sc.name.clone())
            }
            Start::Motion(sc) => {
                motion_limit(sc.build()?.grid().len())?;
                (serde_json::to_string(sc), sc.name.clone())
            }
            Start::Urdf(sc, urdf) => {
                motion_limit(sc.build(urdf)?.grid().len())?;
                (serde_json::to_string(sc), sc.name.clone())
            }
            Start::Lattice(p) => {
                p.validate()?;
                (serde_json::to_string(p), p.name.clone())
            }
        };
        // The URDF file beside a URDF robot's scenario: its name as the
        // scenario gives it, and its text.
        let urdf = match &start {
            Start::Urdf(sc, text) => serde_json::json!({"name": sc.robot.urdf, "text": text}),
            _ => serde_json::Value::Null,
        };
        let state = state.map_err(|e| Failure::Internal(format!("start state: {e}")))?;
        let page = render(
            &state,
            &urdf.to_string(),
            title.as_deref().unwrap_or("steadfast studio"),
        )?;
        crate::output::write_atomic(std::path::Path::new(out), page.as_bytes())?;
        Ok(format!(
            "wrote {out} ({} bytes; open it in a browser with WebGL)\n",
            page.len()
        ))
    }

    fn default_scene() -> Result<Scenario, Failure> {
        match crate::input::document("studio-default.toml", DEFAULT)? {
            Document::Static(sc) => Ok(*sc),
            _ => Err(Failure::Internal("the default scene is not static".into())),
        }
    }

    /// The page refuses a motion of more instants than it analyses; so
    /// does this command, first.
    fn motion_limit(n: usize) -> Result<(), Failure> {
        if n > steadfast_studio::MAX_INSTANTS {
            return Err(Failure::Input(format!(
                "discretisation.h: {n} instants: the studio analyses at most {} (use a larger h)",
                steadfast_studio::MAX_INSTANTS
            )));
        }
        Ok(())
    }

    fn render(state: &str, urdf: &str, title: &str) -> Result<String, Failure> {
        // Replaced in one pass, so that no inserted text is searched again.
        let mut out = String::with_capacity(WASM.len() * 4 / 3 + THREE.len() + 100_000);
        let mut rest = HTML;
        while let Some(i) = rest.find("{{") {
            out.push_str(&rest[..i]);
            let j = rest[i..]
                .find("}}")
                .ok_or_else(|| Failure::Internal("studio.html: unclosed {{".into()))?;
            match &rest[i + 2..i + j] {
                "TITLE" => out.push_str(&crate::html::esc(title)),
                "CSS" => out.push_str(CSS),
                "THREE_LICENSE" => out.push_str(&THREE_LICENSE.replace("*/", "* /")),
                "THREE" => out.push_str(&script_safe(THREE)),
                "WASM" => base64(WASM, &mut out),
                "STATE" => out.push_str(&script_safe(state)),
                "URDF" => out.push_str(&script_safe(urdf)),
                "GLUE" => out.push_str(&script_safe(GLUE)),
                "JS" => out.push_str(&script_safe(JS)),
                other => {
                    return Err(Failure::Internal(format!(
                        "studio.html: unknown slot {other}"
                    )))
                }
            }
            rest = &rest[i + j + 2..];
        }
        out.push_str(rest);
        Ok(out)
    }

    /// Text inside a `<script>` element cannot hold `</script`.
    fn script_safe(s: &str) -> String {
        s.replace("</script", "<\\/script")
    }

    /// Standard base64 with padding: the wasm bytes as page text.
    fn base64(bytes: &[u8], out: &mut String) {
        const A: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
        for c in bytes.chunks(3) {
            let n = (u32::from(c[0]) << 16)
                | (u32::from(*c.get(1).unwrap_or(&0)) << 8)
                | u32::from(*c.get(2).unwrap_or(&0));
            for k in 0..4 {
                if k <= c.len() {
                    out.push(A[(n >> (18 - 6 * k)) as usize & 63] as char);
                } else {
                    out.push('=');
                }
            }
        }
    }

    #[cfg(test)]
    mod tests {
        use super::base64;

        #[test]
        fn base64_matches_the_rfc_4648_examples() {
            for (i, o) in [
                ("", ""),
                ("f", "Zg=="),
                ("fo", "Zm8="),
                ("foo", "Zm9v"),
                ("foob", "Zm9vYg=="),
                ("fooba", "Zm9vYmE="),
                ("foobar", "Zm9vYmFy"),
            ] {
                let mut s = String::new();
                base64(i.as_bytes(), &mut s);
                assert_eq!(s, o, "{i}");
            }
        }
    }
}
