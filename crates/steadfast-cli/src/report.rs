//! `steadfast report FILE -o DIR`: one self-contained HTML page (inline CSS
//! and SVG, no links to other files; its only scripts are the inline 3-D
//! viewer of [`crate::view`], between its markers) and the JSON result:
//! `check --bounds` of a static scenario, `analyze` of a motion scenario
//! (one with a `[robot]` table).

use std::fmt::Write;
use std::path::Path;

use steadfast::analysis::{PotentialReport, StaticReport};
use steadfast::contact::ContactProblem;
use steadfast::motion::AssessorKind;
use steadfast::scenario::Scenario;
use steadfast::stability::{Guaranteed, MuMin, Verdict};
use steadfast::FrictionModel;

use crate::analyze::{self, Motion, MotionRequest};
use crate::check::{check_out, load_scale, mu_min_text, witness_rows};
use crate::html::esc;
use crate::input::Input;
use crate::output::{json, num, vec};
use crate::percentage::PercentageArgs;
use crate::plot::{self, svg};
use crate::Failure;
use steadfast::scenario::Kind;

/// Writes `DIR/report.html` and `DIR/result.json`.
pub fn report(file: &str, friction: Option<FrictionModel>, dir: &str) -> Result<String, Failure> {
    let input = Input::read(file)?;
    let (page, result) = match input.kind() {
        Kind::Static => static_report(&input, friction)?,
        Kind::Motion | Kind::UrdfMotion => motion_report(&input, friction)?,
        Kind::Plan => return Err(input.refuse("report")),
    };
    let dir_path = Path::new(dir);
    std::fs::create_dir_all(dir_path)
        .map_err(|e| Failure::Io(format!("{dir}: cannot create: {e}")))?;
    // The old report is replaced only when both new files are written.
    let (html, json_path) = (dir_path.join("report.html"), dir_path.join("result.json"));
    crate::output::write_all_atomic(&[
        (html.as_path(), page.as_bytes()),
        (json_path.as_path(), result.as_bytes()),
    ])?;
    // The note goes to standard error: standard output is for results.
    eprintln!(
        "wrote {}/report.html and {}/result.json",
        dir.trim_end_matches('/'),
        dir.trim_end_matches('/')
    );
    Ok(String::new())
}

/// The page and `check --bounds --format json` of a static scenario.
fn static_report(
    input: &Input,
    friction: Option<FrictionModel>,
) -> Result<(String, String), Failure> {
    let file = input.name.as_str();
    let args = PercentageArgs::default();
    let (sc, problem, reaction, out) = check_out(input, friction, true, &args, "report")?;
    let result = json(&out)?;
    let faces: Vec<usize> = (4..=20).step_by(2).collect();
    let rows = plot::mu_min_rows(&problem, &reaction, &faces)?;
    let title = plot::scenario_title(&sc, file);
    let mu_svg = svg::mu_min_svg(&plot::mu_min_plot(&rows, title.clone()))?;
    let region_svg = match plot::region(&problem, &reaction, &args, sc.h_s, &title)? {
        Some(r) => Some(r.svg()?),
        None => None,
    };
    let page = html(&Page {
        file,
        scenario: &sc,
        problem: &problem,
        out: &out,
        mu_rows: &rows,
        figures: &[("μ_min vs number of faces", &mu_svg)],
        region: region_svg.as_deref(),
    });
    let viewer = crate::view::static_section(file, &sc, &problem, &reaction, &out)?;
    Ok((with_viewer(page, &viewer), result))
}

/// The page and `analyze --format json` of a motion scenario.
fn motion_report(
    input: &Input,
    friction: Option<FrictionModel>,
) -> Result<(String, String), Failure> {
    let file = input.name.as_str();
    let args = PercentageArgs::default();
    let req = MotionRequest {
        friction,
        ..MotionRequest::defaults(&args)
    };
    let m = analyze::analyze(input, &req, "report")?;
    let result = analyze::json_text(&m)?;
    let figure = svg::motion_svg(&plot::motion_plot(&m, plot::motion_subtitle(&m, file)))?;
    let viewer = crate::view::motion_section(&m, file)?;
    Ok((with_viewer(motion_html(file, &m, &figure), &viewer), result))
}

/// The page with the 3-D viewer section as its last part.
fn with_viewer(page: String, viewer: &str) -> String {
    match page.rfind("</body>") {
        Some(i) => format!("{}<h2>3-D view</h2>\n{viewer}{}", &page[..i], &page[i..]),
        None => page + viewer,
    }
}

/// The head of a page and its title.
fn head(title: &str, file: &str) -> String {
    format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <title>steadfast report: {t}</title>\n<style>\n{CSS}\n</style>\n</head>\n<body>\n\
         <h1>{t}</h1>\n<p class=\"muted\">steadfast {v} report of <code>{f}</code></p>\n",
        t = esc(title),
        v = env!("CARGO_PKG_VERSION"),
        f = esc(file),
    )
}

fn figure(svg: &str, caption: &str) -> String {
    format!(
        "<figure>\n{}<figcaption>{}</figcaption>\n</figure>\n",
        inline_svg(svg),
        esc(caption)
    )
}

/// The motion page: scenario, intervals, verdict, a subset of the instants
/// and the figure.
fn motion_html(file: &str, m: &Motion, svg: &str) -> String {
    let sc = &m.scenario;
    let a = &m.analysis;
    let grid = m.model.grid();
    let title = sc.name.clone().unwrap_or_else(|| file.to_string());
    let mut s = head(&title, file);
    s.push_str("<h2>Scenario</h2>\n");
    if let Some(d) = &sc.description {
        let _ = writeln!(s, "<p>{}</p>", esc(d));
    }
    s.push_str(&table(
        &["quantity", "value"],
        &[
            vec!["common μ".into(), num(sc.mu)],
            vec![
                "friction model".into(),
                m.model.problem().model().to_string(),
            ],
            vec![
                "contacts n_c".into(),
                m.model.problem().contacts().len().to_string(),
            ],
            vec!["joints".into(), m.model.joint_count().to_string()],
            vec!["step h (s)".into(), num(grid.step())],
            vec!["instants".into(), grid.len().to_string()],
            vec!["boundaries refined to (s)".into(), num(m.options.tolerance)],
            vec![
                "assessor".into(),
                if m.assessor == AssessorKind::Potential {
                    "potential stability only".into()
                } else {
                    "complete: potential, percentage and guaranteed stability".into()
                },
            ],
        ],
    ));
    let executable = a.executable();
    let _ = write!(
        s,
        "<h2>Verdict</h2>\n<p><span class=\"verdict {}\">{}</span></p>\n",
        if executable { "stable" } else { "unstable" },
        if executable {
            "executable: never unstable or unknown"
        } else {
            "not executable: unstable or unknown somewhere"
        }
    );
    s.push_str(
        "<h2>Intervals</h2>\n<p>unstable: PS = 0; partial: 0 &lt; PS &lt; 100 %; \
         guaranteed: PS = 100 %; unknown: the potential check could not decide.</p>\n",
    );
    let rows: Vec<Vec<String>> = a
        .intervals()
        .iter()
        .map(|i| {
            vec![
                num(i.from),
                num(i.to),
                i.class.label_under(m.assessor).into(),
            ]
        })
        .collect();
    s.push_str(&table(&["from (s)", "to (s)", "class"], &rows));
    s.push_str(&figure(
        svg,
        "PS(t) over the classified intervals; ground reaction F_R(t), M_O(t)",
    ));
    let shown = analyze::table_rows(a);
    let _ = writeln!(
        s,
        "<h2>Instants</h2>\n<p>{} of {} instants: evenly spaced ones and those on either \
         side of every interval boundary (all of them: <code>result.json</code>).</p>",
        shown.len(),
        a.steps().len()
    );
    let mut head_row = vec!["t (s)".to_string()];
    head_row.extend((0..m.model.joint_count()).map(|k| analyze::joint_header(&m.model, k)));
    head_row.extend(
        [
            "F_R (N)",
            "M_O (N·m)",
            "potential",
            "PS (%)",
            "guaranteed",
            "class",
        ]
        .map(String::from),
    );
    let heads: Vec<&str> = head_row.iter().map(String::as_str).collect();
    let rows: Vec<Vec<String>> = shown
        .iter()
        .map(|&k| {
            let st = &a.steps()[k];
            let mut r = vec![num(st.t)];
            r.extend(a.theta(k).iter().map(|&q| num(q)));
            r.push(vec(&st.reaction.force));
            r.push(vec(&st.reaction.moment));
            r.push(st.assessment.potential.label().into());
            r.push(st.assessment.percentage.map_or_else(|| "-".into(), num));
            r.push(
                st.assessment
                    .guaranteed
                    .map_or_else(|| "-".into(), |g| g.to_string()),
            );
            r.push(st.class().label_under(m.assessor).into());
            r
        })
        .collect();
    s.push_str(&table(&heads, &rows));
    s.push_str("</body>\n</html>\n");
    s
}

/// Everything the page shows.
struct Page<'a> {
    file: &'a str,
    scenario: &'a Scenario,
    problem: &'a ContactProblem,
    out: &'a StaticReport,
    mu_rows: &'a [(FrictionModel, MuMin)],
    /// (caption, SVG text).
    figures: &'a [(&'a str, &'a str)],
    /// Fig. 6.3 (n_z ∈ {1, 2}), SVG text.
    region: Option<&'a str>,
}

/// A table with a header row; cells are escaped.
fn table(head: &[&str], rows: &[Vec<String>]) -> String {
    let mut s = String::from("<table>\n<tr>");
    for h in head {
        let _ = write!(s, "<th>{}</th>", esc(h));
    }
    s.push_str("</tr>\n");
    for r in rows {
        s.push_str("<tr>");
        for c in r {
            let _ = write!(s, "<td>{}</td>", esc(c));
        }
        s.push_str("</tr>\n");
    }
    s.push_str("</table>\n");
    s
}

/// Inline SVG: HTML puts `<svg>` in the SVG namespace by itself, so the
/// namespace URL (the page's only `http:` string) is dropped.
fn inline_svg(svg: &str) -> String {
    svg.replacen(r#" xmlns="http://www.w3.org/2000/svg""#, "", 1)
}

fn verdict_word(v: &Verdict) -> (&'static str, &'static str) {
    match v {
        Verdict::Stable { .. } => ("stable", "potentially stable"),
        Verdict::Unstable { .. } => ("unstable", "not potentially stable"),
        Verdict::Unknown { .. } => ("unknown", "unknown"),
    }
}

/// The evidence of one verdict: witness forces, certificate or reason.
fn evidence(p: &PotentialReport, problem: &ContactProblem, scale: f64) -> String {
    match &p.verdict {
        Verdict::Stable { forces } => {
            let rows = witness_rows(forces, problem, scale);
            format!(
                "<p>Witness contact forces (ground frame), re-checked against the \
                 equilibrium and friction constraints to a relative tolerance of {:e}:</p>\n{}",
                p.tolerance,
                table(
                    &["contact", "position (m)", "Fx (N)", "Fy (N)", "Fz (N)"],
                    &rows
                )
            )
        }
        Verdict::Unstable { certificate } => {
            let c = &certificate.direction;
            format!(
                "<p>Farkas certificate, re-checked: a wrench direction c with c·W ≥ 0 for \
                 every admissible contact wrench W about the contacts' centroid C, yet c·w &lt; 0 for the load.</p>\n{}",
                table(
                    &["c_F", "c_M", "c·w (N)"],
                    &[vec![
                        vec(&c[..3]),
                        vec(&c[3..]),
                        num(certificate.load_value)
                    ]]
                )
            )
        }
        Verdict::Unknown { reason } => {
            format!(
                "<p>The solver could not decide: {}</p>\n",
                esc(&reason.to_string())
            )
        }
    }
}

const CSS: &str = "\
body{font-family:system-ui,sans-serif;max-width:960px;margin:2em auto;padding:0 1em;color:#222;line-height:1.45}
h1{font-size:1.6em;margin-bottom:.2em}h2{font-size:1.25em;margin-top:1.6em;border-bottom:1px solid #ccc}
table{border-collapse:collapse;margin:.6em 0}th,td{border:1px solid #ccc;padding:.25em .6em;text-align:left}
th{background:#f2f2f2}td{font-variant-numeric:tabular-nums}
.verdict{display:inline-block;padding:.3em .8em;border-radius:4px;font-weight:bold}
.stable{background:#d9f0d3;color:#1b7837}.unstable{background:#fddbc7;color:#b2182b}.unknown{background:#eee;color:#555}
figure{margin:1em 0}figure svg{max-width:100%;height:auto;border:1px solid #eee}
.muted{color:#666;font-size:.9em}";

fn html(p: &Page) -> String {
    let out = p.out;
    let sc = p.scenario;
    let title = plot::scenario_title(sc, p.file);
    let mut s = head(&title, p.file);

    s.push_str("<h2>Scenario</h2>\n");
    if let Some(d) = &sc.description {
        let _ = writeln!(s, "<p>{}</p>", esc(d));
    }
    s.push_str(&table(
        &["quantity", "value"],
        &[
            vec!["common μ".into(), num(sc.mu)],
            vec!["friction model".into(), out.potential.friction.to_string()],
            vec!["contacts n_c".into(), out.contacts.to_string()],
            vec!["reference point O (m)".into(), vec(&out.reference_point)],
        ],
    ));
    let contacts: Vec<Vec<String>> = p
        .problem
        .contacts()
        .frames()
        .iter()
        .enumerate()
        .map(|(i, c)| {
            vec![
                format!("P{}", i + 1),
                vec(&c.position),
                vec(&c.normal),
                num(c.mu),
            ]
        })
        .collect();
    s.push_str(&table(
        &["contact", "position (m)", "inward normal", "μ"],
        &contacts,
    ));

    s.push_str("<h2>Loads</h2>\n<p>The ground reaction (thesis eq. 4.1), about O.</p>\n");
    let (f, m) = (&out.reaction.force, &out.reaction.moment);
    s.push_str(&table(
        &["", "x", "y", "z"],
        &[
            vec!["F_R (N)".into(), num(f[0]), num(f[1]), num(f[2])],
            vec!["M_O (N·m)".into(), num(m[0]), num(m[1]), num(m[2])],
        ],
    ));

    let (class, word) = verdict_word(&out.potential.verdict);
    let _ = write!(
        s,
        "<h2>Potential stability</h2>\n<p><span class=\"verdict {class}\">{word}</span> \
         under {} (solver {})</p>\n",
        esc(&out.potential.friction.to_string()),
        esc(out.potential.solver.label())
    );
    s.push_str(&evidence(&out.potential, p.problem, load_scale(out)));

    s.push_str("<h2>Margin and μ_min</h2>\n");
    s.push_str(&table(
        &["quantity", "value", "meaning"],
        &[
            vec![
                "robustness margin ε".into(),
                out.margin.value().map_or("unknown".into(), num),
                out.margin_norm().into(),
            ],
            vec![
                "μ_min".into(),
                mu_min_text(&out.mu_min),
                format!(
                    "smallest common μ that keeps the body still under {}",
                    out.potential.friction
                ),
            ],
        ],
    ));

    if let Some(bounds) = &out.bounds {
        s.push_str(
            "<h2>Bounds by friction model</h2>\n<p>The inscribed pyramid says “stable” only \
             when truly stable, the outer one says “unstable” only when truly unstable.</p>\n",
        );
        let rows: Vec<Vec<String>> = bounds
            .iter()
            .map(|b| {
                let ev = match &b.verdict {
                    Verdict::Stable { .. } => "witness forces re-checked".to_string(),
                    Verdict::Unstable { certificate } => {
                        format!("certificate, c·w = {} N", num(certificate.load_value))
                    }
                    Verdict::Unknown { reason } => reason.to_string(),
                };
                vec![
                    b.friction.to_string(),
                    verdict_word(&b.verdict).1.into(),
                    ev,
                ]
            })
            .collect();
        s.push_str(&table(&["model", "verdict", "evidence"], &rows));
    }

    s.push_str(&percentage_section(out, p.region));

    s.push_str("<h2>μ_min by friction model</h2>\n");
    let mut by_faces: Vec<Vec<String>> = Vec::new();
    let mut cone = String::from("–");
    for (model, mu) in p.mu_rows {
        match model {
            FrictionModel::Pyramid { faces } => {
                by_faces.push(vec![faces.to_string(), mu_min_text(mu), String::new()])
            }
            FrictionModel::Outer { faces } => {
                if let Some(r) = by_faces.iter_mut().find(|r| r[0] == faces.to_string()) {
                    r[2] = mu_min_text(mu);
                }
            }
            FrictionModel::Cone => cone = mu_min_text(mu),
        }
    }
    let _ = writeln!(s, "<p>Exact cone: μ_min = {}</p>", esc(&cone));
    s.push_str(&table(
        &["faces N", "μ_min inscribed pyramid", "μ_min outer pyramid"],
        &by_faces,
    ));
    for (caption, svg) in p.figures {
        s.push_str(&figure(svg, caption));
    }
    s.push_str("</body>\n</html>\n");
    s
}

/// Percentage stability (value, method, interval), guaranteed stability
/// (verdict, counterexample) and Fig. 6.3, or why they are unavailable.
fn percentage_section(out: &StaticReport, region: Option<&str>) -> String {
    let mut s = String::from("<h2>Percentage and guaranteed stability</h2>\n");
    let (Some(ps), Some(g)) = (out.percentage.percentage(), out.percentage.guaranteed()) else {
        let why = out
            .percentage
            .not_applicable()
            .map(|n| n.label())
            .unwrap_or_default();
        let _ = writeln!(s, "<p>Unavailable: {}.</p>", esc(why));
        return s;
    };
    let interval = ps.interval.map_or_else(
        || "–".into(),
        |[lo, hi]| format!("[{}, {}]", num(lo), num(hi)),
    );
    let mut rows = vec![
        vec![
            "percentage stability PS (%)".into(),
            match (&ps.unknown, ps.value) {
                (Some(why), _) => format!("unknown: {why}"),
                (None, v) => v.map_or_else(|| "undefined".into(), num),
            },
        ],
        vec!["method".into(), ps.method().to_string()],
        vec!["interval (%)".into(), interval],
        vec!["n_z = n_c − 3".into(), ps.dimension.to_string()],
        vec![
            "V_N".into(),
            serde_json::to_value(ps.measure)
                .ok()
                .and_then(|v| v.as_str().map(String::from))
                .unwrap_or_default(),
        ],
        vec![
            "guaranteed stable (PS = 100 %)".into(),
            match g {
                Guaranteed::Yes { .. } => "yes".into(),
                Guaranteed::Unknown { reason, .. } => format!("unknown: {reason}"),
                Guaranteed::No { .. } | Guaranteed::Tips { .. } => "no".into(),
            },
        ],
    ];
    if let Some(c) = g.counterexample() {
        let f: Vec<String> = c.normal_forces.iter().map(|&x| num(x)).collect();
        rows.push(vec![
            "counterexample: F_z1 … F_zn (N)".into(),
            format!("({})", f.join(", ")),
        ]);
        if let Some(sh) = c.shortfall {
            rows.push(vec!["counterexample shortfall (N)".into(), num(sh)]);
        }
    }
    s.push_str(&table(&["quantity", "value"], &rows));
    if let Some(svg) = region {
        s.push_str(&figure(
            svg,
            "V_N, S and the thesis' grid points (Fig. 6.3)",
        ));
    }
    s
}
