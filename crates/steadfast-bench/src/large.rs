//! `steadfast bench --suite large`: the large contact sets of
//! `scenarios/large/` (written by `scripts/large-grid.py`), each item of
//! `check` timed and its peak resident memory measured on its own.
//!
//! Every item runs in a fresh child process (the running binary again,
//! with the arguments its caller gives [`run`], told by [`ITEM_ENV`] what
//! to run), so its peak RSS (VmHWM of /proc/self/status)
//! is its own, and a watchdog in the child stops an item that passes the
//! time or memory budget instead of taking the machine down.

use std::hint::black_box;
use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use serde::Serialize;
use steadfast::fast::RepeatedChecker;
use steadfast::scenario::Scenario;
use steadfast::stability::{
    guaranteed_stability, mu_min, percentage_stability, potential_stability, robustness_margin,
    PercentageOptions,
};
use steadfast::text::{parse, Format};
use steadfast::{analyze_static, GroundReaction, StaticOptions};

use crate::timing::duration;

/// Free moments about z added for the extra guaranteed-stability rows, m
/// (N·m per newton of weight): one the grid cannot hold at every vertex of
/// V_N, one that needs facet LPs near the centre of pressure.
const TWISTS: [f64; 2] = [0.02, 0.0003];

/// Set in a child: `ITEM<TAB>FILE<TAB>TWIST`.
pub const ITEM_ENV: &str = "STEADFAST_BENCH_LARGE_ITEM";

/// Seconds an item may run before the watchdog stops it.
const TIME_BUDGET_S: f64 = 60.0;
/// Resident memory an item may reach before the watchdog stops it, MB.
const MEMORY_BUDGET_MB: f64 = 4096.0;

/// The scenarios, relative to the repository root.
const FILES: [&str; 2] = [
    "scenarios/large/grid-1024.toml",
    "scenarios/large/grid-10000.toml",
];

/// What one row times.
const ITEMS: [&str; 7] = [
    "potential",
    "margin",
    "mu_min",
    "guaranteed",
    "percentage",
    "check",
    "repeated-setup",
];

/// One item on one scenario.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct LargeRow {
    /// The scenario file.
    pub scenario: String,
    /// n_c.
    pub contacts: usize,
    /// potential, margin, mu_min, guaranteed, percentage, check (all of
    /// them, as `steadfast check` does), repeated-setup; "+twist t" when a
    /// free moment of t N·m per newton of weight was added about z.
    pub item: String,
    /// Wall time, s (median of up to 5 runs when one run is under 0.1 s);
    /// `None` when the item was stopped.
    pub seconds: Option<f64>,
    /// Peak resident memory of the child process, MB (parsing included).
    pub peak_rss_mb: Option<f64>,
    /// `ok`, `timeout` or `memory` (stopped by the watchdog), or `error`.
    pub status: String,
    /// What the item found, in short.
    pub outcome: String,
}

fn status_kb(field: &str) -> Option<f64> {
    let s = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = s.lines().find(|l| l.starts_with(field))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

/// Finds `scenarios/large/` from the working directory or the binary's.
fn locate(file: &str) -> Option<PathBuf> {
    let mut starts = vec![std::env::current_dir().ok()?];
    if let Ok(exe) = std::env::current_exe() {
        starts.push(exe);
    }
    for s in starts {
        for dir in s.ancestors() {
            let p = dir.join(file);
            if p.is_file() {
                return Some(p);
            }
        }
    }
    None
}

/// Runs the suite: every item of every scenario in its own child, without
/// and (guaranteed) with twisting moments. A child is the running binary
/// started with `child_args` (those that bring it back here, printing its
/// rows as JSON); in a child (`ITEM_ENV` set), times its one item.
pub fn run(child_args: &[&str]) -> Result<Vec<LargeRow>, String> {
    if let Ok(spec) = std::env::var(ITEM_ENV) {
        return Ok(vec![child(&spec)]);
    }
    let exe = std::env::current_exe().map_err(|e| format!("bench: {e}"))?;
    let mut rows = Vec::new();
    for file in FILES {
        let path = locate(file).ok_or_else(|| {
            format!("{file}: not found (run from the repository; scripts/large-grid.py writes it)")
        })?;
        let mut items: Vec<(&str, f64)> = ITEMS.iter().map(|i| (*i, 0.0)).collect();
        items.extend(TWISTS.iter().map(|&t| ("guaranteed", t)));
        for (item, twist) in items {
            let spec = format!("{item}\t{}\t{twist}", path.display());
            let out = Command::new(&exe)
                .args(child_args)
                .env(ITEM_ENV, &spec)
                .stdin(Stdio::null())
                .stderr(Stdio::inherit())
                .output()
                .map_err(|e| format!("bench: cannot run {}: {e}", exe.display()))?;
            let text = String::from_utf8_lossy(&out.stdout);
            let v: serde_json::Value = serde_json::from_str(&text)
                .map_err(|e| format!("bench: child output for {item}: {e}: {text}"))?;
            let r = &v[0];
            rows.push(LargeRow {
                scenario: file.to_string(),
                contacts: r["contacts"].as_u64().unwrap_or(0) as usize,
                item: r["item"].as_str().unwrap_or(item).to_string(),
                seconds: r["seconds"].as_f64(),
                peak_rss_mb: r["peak_rss_mb"].as_f64(),
                status: r["status"].as_str().unwrap_or("error").to_string(),
                outcome: r["outcome"].as_str().unwrap_or("").to_string(),
            });
        }
    }
    Ok(rows)
}

/// Reads the scenario named by `spec` and times its item.
fn child(spec: &str) -> LargeRow {
    let mut parts = spec.split('\t');
    let item = parts.next().unwrap_or("").to_string();
    let file = parts.next().unwrap_or("").to_string();
    let twist: f64 = parts.next().and_then(|t| t.parse().ok()).unwrap_or(0.0);
    let label = if twist > 0.0 {
        format!("{item}+twist {twist}")
    } else {
        item.clone()
    };
    let mut row = LargeRow {
        scenario: file.clone(),
        contacts: 0,
        item: label,
        seconds: None,
        peak_rss_mb: None,
        status: "error".into(),
        outcome: String::new(),
    };
    let loaded = (|| -> Result<_, String> {
        let mut text = String::new();
        std::fs::File::open(Path::new(&file))
            .and_then(|mut f| f.read_to_string(&mut text))
            .map_err(|e| format!("{file}: {e}"))?;
        let sc: Scenario =
            parse::<Scenario>(&text, Format::Toml).map_err(|e| format!("{file}: {e}"))?;
        let p = sc.problem().map_err(|e| e.to_string())?;
        let mut r = sc.reaction(&p).map_err(|e| e.to_string())?;
        r.moment[2] += twist * r.force[2];
        Ok((p, r))
    })();
    let (p, r) = match loaded {
        Ok(x) => x,
        Err(e) => {
            row.outcome = e;
            return row;
        }
    };
    row.contacts = p.contacts().len();
    watchdog(row.clone());
    let once = |p: &steadfast::ContactProblem, r: &GroundReaction| -> String {
        match item.as_str() {
            "potential" => verdict_word(&potential_stability(p, r)),
            "margin" => {
                let v = potential_stability(p, r);
                format!("{:?}", robustness_margin(p, r, &v).value())
            }
            "mu_min" => format!("{:?}", mu_min(p, r)),
            "guaranteed" => match guaranteed_stability(p, r) {
                Ok(g) => format!(
                    "{} ({:?}, {} LPs or vertices)",
                    if g.is_guaranteed() {
                        "guaranteed"
                    } else {
                        "not guaranteed"
                    },
                    g.method(),
                    g.vertices_checked()
                ),
                Err(e) => e.to_string(),
            },
            "percentage" => match percentage_stability(p, r, &PercentageOptions::default()) {
                Ok(ps) => format!("PS {:?} % ({})", ps.value, ps.method()),
                Err(e) => e.to_string(),
            },
            "check" => match analyze_static(p, r, &StaticOptions::default()) {
                Ok(rep) => verdict_word(&rep.potential.verdict),
                Err(e) => e.to_string(),
            },
            "repeated-setup" => {
                let rc = black_box(RepeatedChecker::new(p));
                format!("{}", rc.path())
            }
            other => format!("unknown item {other}"),
        }
    };
    // The margin needs the verdict: it is computed outside the clock.
    let t = Instant::now();
    let outcome = if item == "margin" {
        let v = potential_stability(&p, &r);
        let t = Instant::now();
        let m = robustness_margin(&p, &r, &v);
        row.seconds = Some(t.elapsed().as_secs_f64());
        format!("{:?}", m.value())
    } else {
        let o = once(&p, &r);
        row.seconds = Some(t.elapsed().as_secs_f64());
        o
    };
    let first = row.seconds.unwrap_or(0.0);
    if first < 0.1 && item != "margin" {
        let mut times = vec![first];
        for _ in 0..4 {
            let t = Instant::now();
            black_box(once(&p, &r));
            times.push(t.elapsed().as_secs_f64());
        }
        times.sort_by(f64::total_cmp);
        row.seconds = Some(times[times.len() / 2]);
    }
    row.outcome = outcome;
    row.status = "ok".into();
    row.peak_rss_mb = status_kb("VmHWM:").map(|kb| kb / 1024.0);
    row
}

fn verdict_word(v: &steadfast::Verdict) -> String {
    match v {
        steadfast::Verdict::Stable { .. } => "stable".into(),
        steadfast::Verdict::Unstable { .. } => "unstable".into(),
        steadfast::Verdict::Unknown { reason } => format!("unknown: {reason}"),
    }
}

/// Stops the child, printing its row, when it passes the time or memory
/// budget.
fn watchdog(row: LargeRow) {
    let start = Instant::now();
    std::thread::spawn(move || loop {
        std::thread::sleep(Duration::from_millis(20));
        let rss = status_kb("VmRSS:").unwrap_or(0.0) / 1024.0;
        let over = if rss > MEMORY_BUDGET_MB {
            Some("memory")
        } else if start.elapsed().as_secs_f64() > TIME_BUDGET_S {
            Some("timeout")
        } else {
            None
        };
        if let Some(why) = over {
            let mut r = row.clone();
            r.status = why.into();
            r.peak_rss_mb = status_kb("VmHWM:").map(|kb| kb / 1024.0);
            r.outcome = format!(
                "stopped after {:.1} s at {rss:.0} MB (budget {TIME_BUDGET_S} s, {MEMORY_BUDGET_MB} MB)",
                start.elapsed().as_secs_f64()
            );
            println!("{}", serde_json::to_string(&[r]).unwrap_or_default());
            std::process::exit(0);
        }
    });
}

/// The rows as an aligned text table.
pub fn table(rows: &[LargeRow]) -> String {
    let mut s = format!(
        "{:>8}  {:<24}  {:>10}  {:>9}  {:<8}  outcome\n",
        "contacts", "item", "time", "peak RSS", "status"
    );
    for r in rows {
        s.push_str(&format!(
            "{:>8}  {:<24}  {:>10}  {:>9}  {:<8}  {}\n",
            r.contacts,
            r.item,
            r.seconds.map_or("-".into(), |t| duration(t * 1e6)),
            r.peak_rss_mb.map_or("-".into(), |m| format!("{m:.0} MB")),
            r.status,
            r.outcome
        ));
    }
    s
}
