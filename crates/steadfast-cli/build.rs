//! With the `studio` feature: the studio's engine (crates/steadfast-studio)
//! compiled to WebAssembly and given its JavaScript glue, for
//! `steadfast studio` to inline (docs/studio.md). Without it: nothing, so
//! the default build compiles no wasm.

fn main() {
    println!("cargo::rerun-if-changed=build.rs");
    #[cfg(feature = "studio")]
    studio::build();
}

#[cfg(feature = "studio")]
mod studio {
    use std::path::{Path, PathBuf};
    use std::process::Command;

    /// The engine crate and the wasm-bindgen version it and this build
    /// script share (Cargo.lock pins both; they must be equal).
    const CRATE: &str = "steadfast-studio";
    const TARGET: &str = "wasm32-unknown-unknown";

    pub fn build() {
        let here = PathBuf::from(std::env::var("CARGO_MANIFEST_DIR").expect("set by cargo"));
        let root = here.join("../..");
        let out = PathBuf::from(std::env::var("OUT_DIR").expect("set by cargo"));
        for p in [
            "Cargo.lock",
            "crates/steadfast/src",
            "crates/steadfast/Cargo.toml",
            "crates/steadfast-plan/src",
            "crates/steadfast-plan/Cargo.toml",
            "crates/steadfast-studio",
        ] {
            println!("cargo::rerun-if-changed={}", root.join(p).display());
        }
        let wasm = compile(&root, &out.join("wasm-target"));
        // The glue as an ES module (`--target web`): the page inlines it in a
        // module script and instantiates the inlined bytes with `initSync`.
        let mut bindgen = wasm_bindgen_cli_support::Bindgen::new();
        bindgen
            .input_path(&wasm)
            .web(true)
            .expect("wasm-bindgen --target web")
            .typescript(false)
            // Names and producers are for debuggers; they were 0.2 MB.
            .remove_name_section(true)
            .remove_producers_section(true);
        if let Err(e) = bindgen.generate(&out) {
            panic!("wasm-bindgen on {}: {e:#}", wasm.display());
        }
        gzip(&out.join("steadfast_studio_bg.wasm"));
    }

    /// The page carries the wasm gzipped (about a third of its size; the
    /// browser's DecompressionStream inflates it), so that it stays well
    /// under 3 MB as base64 with three.js beside it.
    fn gzip(wasm: &Path) {
        use std::io::Write;
        let bytes = std::fs::read(wasm).unwrap_or_else(|e| panic!("{}: {e}", wasm.display()));
        let mut z = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::best());
        z.write_all(&bytes).expect("gzip in memory");
        let gz = z.finish().expect("gzip in memory");
        let to = wasm.with_extension("wasm.gz");
        std::fs::write(&to, gz).unwrap_or_else(|e| panic!("{}: {e}", to.display()));
    }

    /// A nested cargo builds the cdylib for wasm32 in its own target folder
    /// (the outer build holds the lock of its own), optimised for size:
    /// the workspace's release profile with opt-level "s", LTO and one
    /// codegen unit, set here
    /// so that the host's profiles stay as they are.
    fn compile(root: &Path, target_dir: &Path) -> PathBuf {
        let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
        let mut cmd = Command::new(cargo);
        cmd.args(["rustc", "--release", "--locked", "-p", CRATE])
            .args(["--target", TARGET, "--crate-type", "cdylib"])
            .arg("--manifest-path")
            .arg(root.join("Cargo.toml"))
            .arg("--target-dir")
            .arg(target_dir)
            .env("CARGO_PROFILE_RELEASE_OPT_LEVEL", "s")
            .env("CARGO_PROFILE_RELEASE_LTO", "true")
            .env("CARGO_PROFILE_RELEASE_CODEGEN_UNITS", "1")
            .env("CARGO_PROFILE_RELEASE_PANIC", "abort")
            .env("CARGO_PROFILE_RELEASE_DEBUG", "false");
        // The host build's flags and wrappers (clippy, coverage) are not
        // the wasm build's.
        for v in [
            "RUSTFLAGS",
            "CARGO_ENCODED_RUSTFLAGS",
            "CARGO_TARGET_DIR",
            "CARGO_BUILD_TARGET",
            "RUSTC_WRAPPER",
            "RUSTC_WORKSPACE_WRAPPER",
            "CARGO_BUILD_RUSTC_WRAPPER",
        ] {
            cmd.env_remove(v);
        }
        let status = cmd
            .status()
            .unwrap_or_else(|e| panic!("cannot run cargo for the studio's wasm: {e}"));
        if !status.success() {
            panic!(
                "building {CRATE} for {TARGET} failed ({status}); \
                 is the target installed? `rustup target add {TARGET}`"
            );
        }
        target_dir
            .join(TARGET)
            .join("release/steadfast_studio.wasm")
    }
}
