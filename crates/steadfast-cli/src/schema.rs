//! `steadfast schema`: the JSON Schemas of every JSON output and of the
//! scenario formats, generated from the Rust types that write and read
//! them (schemars), so a schema cannot drift from the document. The
//! committed copies are `docs/schema/NAME.schema.json`; a test fails when
//! they differ from what this module generates.
//!
//! Output schemas describe the serialised form (`for_serialize`: fields
//! that are skipped when empty are optional); scenario schemas the form
//! read (`for_deserialize`: fields with defaults are optional, unknown
//! fields are refused where the reader refuses them).

use std::fmt::Write as _;
use std::path::Path;

use schemars::generate::SchemaSettings;
use schemars::{JsonSchema, Schema};
use serde_json::Value;

use crate::output::table;
use crate::Failure;

/// One schema: its name (the file is `NAME.schema.json`), what it
/// describes, and how it is generated.
pub struct Entry {
    /// The name, e.g. `check` or `scenario-static`.
    pub name: &'static str,
    /// What the schema describes, for `steadfast schema` and the README.
    pub describes: &'static str,
    generate: fn() -> Schema,
}

impl Entry {
    /// The schema as a JSON value.
    pub fn schema(&self) -> Value {
        let mut s = (self.generate)();
        let obj = s.ensure_object();
        obj.insert("title".into(), self.title().into());
        let described = obj
            .get("description")
            .and_then(Value::as_str)
            .map(String::from);
        obj.insert(
            "description".into(),
            match described {
                Some(d) => format!("{}. {d}", self.describes),
                None => format!("{}.", self.describes),
            }
            .into(),
        );
        s.to_value()
    }

    /// The schema as committed: pretty JSON with a trailing newline.
    pub fn text(&self) -> String {
        serde_json::to_string_pretty(&self.schema()).expect("a schema is JSON") + "\n"
    }

    /// The file name under `docs/schema/`.
    pub fn file_name(&self) -> String {
        format!("{}.schema.json", self.name)
    }

    fn title(&self) -> String {
        format!("steadfast {}", self.name)
    }
}

/// The schema of an output document of `T`, closed: a field the types do
/// not name fails validation, so every field a command writes is described.
fn output<T: JsonSchema>() -> Schema {
    let mut s = SchemaSettings::draft2020_12()
        .for_serialize()
        .into_generator()
        .into_root_schema_for::<T>();
    if let Some(o) = s.as_object_mut() {
        let mut v = Value::Object(std::mem::take(o));
        close(&mut v, false);
        if let Value::Object(closed) = v {
            *o = closed;
        }
    }
    s
}

/// Marks every object schema under `v` closed (`unevaluatedProperties:
/// false`), except the branches of `oneOf`/`anyOf`/`allOf` (`branch`): a
/// branch sees only its own properties, so closing it would refuse the
/// fields of the object it is part of (a flattened enum's tag and its
/// siblings); the object around it, closed, sees them all.
fn close(v: &mut Value, branch: bool) {
    match v {
        Value::Object(o) => {
            let object = o.contains_key("properties")
                || o.get("type").and_then(Value::as_str) == Some("object");
            if object && !branch && !o.contains_key("additionalProperties") {
                o.insert("unevaluatedProperties".into(), false.into());
            }
            for (k, child) in o.iter_mut() {
                let is_branch = matches!(k.as_str(), "oneOf" | "anyOf" | "allOf");
                match child {
                    Value::Array(items) if is_branch => {
                        for c in items {
                            close(c, true);
                        }
                    }
                    Value::Object(_) if k == "properties" || k == "$defs" => {
                        for (_, c) in child.as_object_mut().into_iter().flatten() {
                            close(c, false);
                        }
                    }
                    _ => close(child, false),
                }
            }
        }
        Value::Array(items) => {
            for c in items {
                close(c, false);
            }
        }
        _ => {}
    }
}

/// The schema of a scenario file read as `T`.
fn input<T: JsonSchema>() -> Schema {
    SchemaSettings::draft2020_12()
        .for_deserialize()
        .into_generator()
        .into_root_schema_for::<T>()
}

/// `bench --format json`: an array of the rows of the suite asked for.
fn bench() -> Schema {
    let mut g = SchemaSettings::draft2020_12()
        .for_serialize()
        .into_generator();
    let potential = g.subschema_for::<Vec<steadfast_bench::BenchRow>>();
    let peers = g.subschema_for::<Vec<steadfast_bench::peers::PeerRow>>();
    let large = g.subschema_for::<Vec<steadfast_bench::large::LargeRow>>();
    let tasks = g.subschema_for::<Vec<steadfast_bench::TaskRow>>();
    let defs: serde_json::Map<String, Value> = g.take_definitions(true);
    let mut s = schemars::json_schema!({
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "description": "The rows of the suite asked for (--suite), one per timed item",
        "anyOf": [
            { "description": "--suite potential (the default)", "allOf": [potential] },
            { "description": "--suite peers", "allOf": [peers] },
            { "description": "--suite large", "allOf": [large] },
            { "description": "--suite percentage, motion, static or batch", "allOf": [tasks] }
        ]
    });
    s.insert("$defs".into(), Value::Object(defs));
    s
}

/// Every schema, in the order `steadfast schema` lists them (`simulate`'s
/// only in a build with the `simulate` feature: its types are rapier's
/// side of the CLI).
pub fn entries() -> Vec<Entry> {
    #[cfg_attr(not(feature = "simulate"), allow(unused_mut))]
    let mut all = vec![
        Entry {
            name: "check",
            describes: "The output of `steadfast check --format json` (and `report`'s result.json for a static scenario)",
            generate: output::<steadfast::analysis::StaticReport>,
        },
        Entry {
            name: "mu-min",
            describes: "The output of `steadfast mu-min --format json`",
            generate: output::<crate::check::MuMinOut>,
        },
        Entry {
            name: "region",
            describes: "The output of `steadfast region --format json`",
            generate: output::<crate::region::RegionOut>,
        },
        Entry {
            name: "efficiency",
            describes: "The output of `steadfast efficiency --format json`",
            generate: output::<Vec<crate::check::EfficiencyRow>>,
        },
        Entry {
            name: "analyze",
            describes: "The output of `steadfast analyze --format json` (and `report`'s result.json for a motion), I-Cubes or URDF",
            generate: output::<steadfast::motion::MotionReport<'static>>,
        },
        Entry {
            name: "plan",
            describes: "The output of `steadfast plan --format json`",
            generate: output::<steadfast_plan::PlanResult>,
        },
        Entry {
            name: "bench",
            describes: "The output of `steadfast bench --format json`",
            generate: bench,
        },
        Entry {
            name: "scenario-static",
            describes: "A static scenario file (TOML or JSON; no [robot] table): contacts and one load",
            generate: input::<steadfast::scenario::Scenario>,
        },
        Entry {
            name: "scenario-motion",
            describes: "An I-Cubes motion scenario file (TOML or JSON; a [robot] table of body systems)",
            generate: crate::schema::motion_scenario,
        },
        Entry {
            name: "scenario-urdf-motion",
            describes: "A URDF robot's motion scenario file (TOML or JSON; a [robot] table naming a urdf file)",
            generate: crate::schema::urdf_motion_scenario,
        },
        Entry {
            name: "scenario-plan",
            describes: "A planning problem file of `steadfast plan` (TOML or JSON; `start` and `goal`)",
            generate: input::<steadfast_plan::PlanProblem>,
        },
    ];
    #[cfg(feature = "simulate")]
    all.insert(
        4,
        Entry {
            name: "simulate",
            describes: "The output of `steadfast simulate --format json`",
            generate: output::<crate::simulate::Out<'static>>,
        },
    );
    all
}

/// The file form of an I-Cubes `[[motion]]` entry that the reader turns
/// into samples before the typed read (`csv = "theta.csv"` with
/// `interpolation`), added beside the typed forms.
fn motion_scenario() -> Schema {
    let mut s = input::<steadfast::motion::MotionScenario>();
    let csv = csv_form(
        "The joint's samples from a CSV file: two columns t (s) and q (rad), a header line and # comments allowed",
    );
    add_alternative(&mut s, "TrajectorySpec", csv);
    s
}

/// As [`motion_scenario`], for a URDF motion's `motion = { csv = … }`: a
/// CSV whose header is `t` then one column per joint name.
fn urdf_motion_scenario() -> Schema {
    let mut s = input::<steadfast::urdf::UrdfMotionScenario>();
    let csv = csv_form(
        "Every joint's samples from one CSV file: a header `t` then one column per joint name, one row per sample",
    );
    if let Some(motion) = s
        .get_mut("properties")
        .and_then(|p| p.get_mut("motion"))
        .and_then(Value::as_object_mut)
    {
        let typed = Value::Object(std::mem::take(motion));
        let description = typed.get("description").cloned();
        let mut either = serde_json::Map::new();
        if let Some(d) = description {
            either.insert("description".into(), d);
        }
        either.insert("anyOf".into(), Value::Array(vec![typed, csv]));
        *motion = either;
    }
    s
}

/// The schema of a `{ csv = "…", interpolation = … }` table.
fn csv_form(description: &str) -> Value {
    serde_json::json!({
        "type": "object",
        "description": description,
        "properties": {
        "csv": { "type": "string", "description": "The CSV file, relative to the scenario file" },
        "interpolation": {
            "enum": ["linear", "cubic"],
            "description": "How the samples are joined: piecewise linear, or a natural cubic spline"
        }
        },
        "required": ["csv", "interpolation"],
        "additionalProperties": false
    })
}

/// Adds `alt` as one more `anyOf`/`oneOf` branch of the definition `def`.
fn add_alternative(s: &mut Schema, def: &str, alt: Value) {
    let Some(d) = s
        .get_mut("$defs")
        .and_then(|d| d.get_mut(def))
        .and_then(Value::as_object_mut)
    else {
        return;
    };
    for key in ["oneOf", "anyOf"] {
        if let Some(Value::Array(v)) = d.get_mut(key) {
            v.push(alt);
            return;
        }
    }
}

/// `steadfast schema [NAME] [-o DIR]`: with `-o`, writes the named schema
/// (every one without a name) to `DIR/NAME.schema.json`; without, prints
/// the named schema, or lists the names.
pub fn run(name: Option<&str>, out: Option<&str>) -> Result<String, Failure> {
    let all = entries();
    let chosen: Vec<&Entry> = match name {
        Some(n) => match all.iter().find(|e| e.name == n) {
            Some(e) => vec![e],
            None => {
                let names: Vec<&str> = all.iter().map(|e| e.name).collect();
                return Err(Failure::Input(format!(
                    "schema: no schema named {n:?}; the schemas are {}",
                    names.join(", ")
                )));
            }
        },
        None => all.iter().collect(),
    };
    match (name, out) {
        (_, Some(dir)) => {
            let dir = Path::new(dir);
            std::fs::create_dir_all(dir)
                .map_err(|e| Failure::Io(format!("{}: cannot create: {e}", dir.display())))?;
            let texts: Vec<(std::path::PathBuf, String)> = chosen
                .iter()
                .map(|e| (dir.join(e.file_name()), e.text()))
                .collect();
            let files: Vec<(&Path, &[u8])> = texts
                .iter()
                .map(|(p, t)| (p.as_path(), t.as_bytes()))
                .collect();
            crate::output::write_all_atomic(&files)?;
            let mut s = String::new();
            for (p, _) in &texts {
                let _ = writeln!(s, "wrote {}", p.display());
            }
            Ok(s)
        }
        (Some(_), None) => Ok(chosen[0].text()),
        (None, None) => {
            let mut rows = vec![vec!["schema".to_string(), "describes".to_string()]];
            rows.extend(
                all.iter()
                    .map(|e| vec![e.name.to_string(), e.describes.to_string()]),
            );
            Ok(table(&rows))
        }
    }
}
