//! `region --format svg`: the footprint seen from above (against gravity)
//! with the equilibrium region, the PS map's contour lines and the CoM, in
//! the region's plane (u, v), drawn to scale. A plain SVG writer: pure, no
//! I/O, deterministic text (coordinates with two decimals).

use std::fmt::Write;

use steadfast::contact::ContactProblem;
use steadfast::stability::{
    ps_contour, EquilibriumRegion, GuaranteedRegion, PercentageMap, PercentageMethod,
};

/// The PS levels drawn as contour lines, %.
pub const CONTOUR_LEVELS: [f64; 4] = [25.0, 50.0, 75.0, 99.0];

/// What the picture shows, in the plane's coordinates (u, v), m.
pub struct RegionPicture {
    /// The first line of the caption.
    pub title: String,
    /// The contact points seen from above.
    pub contacts: Vec<[f64; 2]>,
    /// The equilibrium region's vertices, counter-clockwise.
    pub equilibrium: Vec<[f64; 2]>,
    /// The CoM as given.
    pub com: [f64; 2],
    /// Contour lines: (level %, segments).
    pub contours: Vec<(f64, Vec<[[f64; 2]; 2]>)>,
    /// Whether some of the map's values are Monte Carlo estimates.
    pub estimated: bool,
    /// The guaranteed region, when asked for.
    pub guaranteed: Option<GuaranteedPicture>,
    /// The robust region: (ε, its vertices).
    pub robust: Option<(f64, Vec<[f64; 2]>)>,
}

/// The guaranteed region as drawn.
pub enum GuaranteedPicture {
    /// It is the equilibrium region (no tangential load).
    Equilibrium,
    /// None found.
    NoneFound,
    /// Exactly: convex pieces (none when it is empty).
    Pieces(Vec<Vec<[f64; 2]>>),
    /// Rays: the seed, each ray's inside CoM, and the outside CoMs.
    Rays {
        /// The seed.
        seed: [f64; 2],
        /// Each ray's inside CoM, in angular order.
        inside: Vec<[f64; 2]>,
        /// The outside CoMs (with counterexamples).
        outside: Vec<[f64; 2]>,
    },
}

impl GuaranteedPicture {
    /// `g` in the plane of `region`.
    pub fn new(region: &EquilibriumRegion, g: &GuaranteedRegion) -> Self {
        let axes = &region.axes;
        match g {
            GuaranteedRegion::Equilibrium => Self::Equilibrium,
            GuaranteedRegion::NoneFound { .. } => Self::NoneFound,
            GuaranteedRegion::Exact { pieces, .. } => Self::Pieces(
                pieces
                    .iter()
                    .map(|q| q.iter().map(|&x| project(axes, x)).collect())
                    .collect(),
            ),
            GuaranteedRegion::Rays { seed, rays, .. } => Self::Rays {
                seed: project(axes, *seed),
                inside: rays.iter().map(|r| project(axes, r.inside)).collect(),
                outside: rays
                    .iter()
                    .filter_map(|r| r.outside.map(|o| project(axes, o)))
                    .collect(),
            },
        }
    }
}

/// p in the plane (u, v).
pub(crate) fn project(axes: &[[f64; 3]; 2], p: [f64; 3]) -> [f64; 2] {
    let d = |a: [f64; 3]| a[0] * p[0] + a[1] * p[1] + a[2] * p[2];
    [d(axes[0]), d(axes[1])]
}

impl RegionPicture {
    /// The picture of `region` on `problem`'s contacts with the CoM `com`
    /// and, when given, the contours of `map`.
    pub fn new(
        title: String,
        problem: &ContactProblem,
        region: &EquilibriumRegion,
        com: [f64; 3],
        map: Option<&PercentageMap>,
    ) -> Self {
        let axes = &region.axes;
        Self {
            title,
            contacts: problem
                .contacts()
                .frames()
                .iter()
                .map(|f| project(axes, f.position))
                .collect(),
            equilibrium: region
                .vertices
                .iter()
                .map(|v| project(axes, v.com))
                .collect(),
            com: project(axes, com),
            contours: map.map_or_else(Vec::new, |m| {
                CONTOUR_LEVELS
                    .iter()
                    .map(|&l| (l, contour(m, axes, l)))
                    .collect()
            }),
            estimated: map.is_some_and(|m| {
                m.methods
                    .iter()
                    .any(|x| x.method == PercentageMethod::MonteCarlo)
            }),
            guaranteed: None,
            robust: None,
        }
    }
}

/// Convex hull (counter-clockwise, Andrew's monotone chain) of `pts`.
pub fn hull(pts: &[[f64; 2]]) -> Vec<[f64; 2]> {
    let mut p: Vec<[f64; 2]> = pts.to_vec();
    p.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    p.dedup();
    if p.len() < 3 {
        return p;
    }
    let turn = |o: [f64; 2], a: [f64; 2], b: [f64; 2]| {
        (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
    };
    let mut h: Vec<[f64; 2]> = Vec::with_capacity(2 * p.len());
    for pass in [p.clone(), p.iter().rev().copied().collect()] {
        let start = h.len();
        for q in pass {
            while h.len() >= start + 2 && turn(h[h.len() - 2], h[h.len() - 1], q) <= 0.0 {
                h.pop();
            }
            h.push(q);
        }
        h.pop();
    }
    h
}

/// The level-`level` PS line over `map` ([`ps_contour`]), in the picture's
/// plane coordinates.
fn contour(map: &PercentageMap, axes: &[[f64; 3]; 2], level: f64) -> Vec<[[f64; 2]; 2]> {
    ps_contour(map, level)
        .into_iter()
        .map(|[a, b]| [project(axes, a), project(axes, b)])
        .collect()
}

const W: f64 = 640.0;
const H: f64 = 560.0;
const CAPTION: f64 = 114.0;

/// The SVG text of `p`.
pub fn region_svg(p: &RegionPicture) -> String {
    let support = hull(&p.contacts);
    let all = || {
        p.contacts
            .iter()
            .chain(&p.equilibrium)
            .chain(std::iter::once(&p.com))
    };
    let lo = |k: usize| all().map(|q| q[k]).fold(f64::INFINITY, f64::min);
    let hi = |k: usize| all().map(|q| q[k]).fold(f64::NEG_INFINITY, f64::max);
    let (x0, x1, y0, y1) = (lo(0), hi(0), lo(1), hi(1));
    let span = (x1 - x0).max(y1 - y0).max(1e-9);
    let pad = 0.08 * span;
    let scale = ((W - 40.0) / (x1 - x0 + 2.0 * pad)).min((H - 40.0) / (y1 - y0 + 2.0 * pad));
    let (cx, cy) = ((x0 + x1) / 2.0, (y0 + y1) / 2.0);
    // Seen from above: u to the right, v up.
    let px = |q: [f64; 2]| (W / 2.0 + (q[0] - cx) * scale, H / 2.0 - (q[1] - cy) * scale);
    let pts = |vs: &[[f64; 2]]| {
        vs.iter()
            .map(|&q| {
                let (x, y) = px(q);
                format!("{x:.2},{y:.2}")
            })
            .collect::<Vec<_>>()
            .join(" ")
    };
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{h}" viewBox="0 0 {W} {h}" font-family="sans-serif" font-size="13">"#,
        h = H + CAPTION
    );
    let _ = writeln!(s, r##"<rect width="100%" height="100%" fill="#FFFFFF"/>"##);
    if support.len() >= 3 {
        let _ = writeln!(
            s,
            r##"<polygon class="support" points="{}" fill="#D9D9D9" stroke="#606060" stroke-width="1.5"/>"##,
            pts(&support)
        );
    } else if support.len() == 2 {
        let _ = writeln!(
            s,
            r##"<polyline class="support" points="{}" fill="none" stroke="#606060" stroke-width="3"/>"##,
            pts(&support)
        );
    }
    match p.equilibrium.len() {
        0 => {}
        1 => {
            let (x, y) = px(p.equilibrium[0]);
            let _ = writeln!(
                s,
                r##"<circle class="equilibrium" cx="{x:.2}" cy="{y:.2}" r="4" fill="#1B7837"/>"##
            );
        }
        _ => {
            let _ = writeln!(
                s,
                r##"<polygon class="equilibrium" points="{}" fill="#A6DBA0" fill-opacity="0.8" stroke="#1B7837" stroke-width="2"/>"##,
                pts(&p.equilibrium)
            );
        }
    }
    if let Some((_, vs)) = &p.robust {
        if vs.len() >= 2 {
            let _ = writeln!(
                s,
                r##"<polygon class="robust" points="{}" fill="none" stroke="#B35806" stroke-width="2"/>"##,
                pts(vs)
            );
        }
    }
    // A level PS never reaches has no line.
    for (level, segs) in p.contours.iter().filter(|(_, segs)| !segs.is_empty()) {
        let mut d = String::new();
        for [a, b] in segs {
            let ((ax, ay), (bx, by)) = (px(*a), px(*b));
            let _ = write!(d, "M{ax:.2} {ay:.2}L{bx:.2} {by:.2}");
        }
        let _ = writeln!(
            s,
            r##"<path class="contour" data-level="{level}" d="{d}" fill="none" stroke="#2166AC" stroke-width="1.2"/>"##
        );
        // The label at the longest segment's midpoint.
        let longest = segs.iter().max_by(|a, b| {
            let l = |q: &[[f64; 2]; 2]| (q[1][0] - q[0][0]).hypot(q[1][1] - q[0][1]);
            l(a).total_cmp(&l(b))
        });
        if let Some([a, b]) = longest {
            let (x, y) = px([(a[0] + b[0]) / 2.0, (a[1] + b[1]) / 2.0]);
            let _ = writeln!(
                s,
                r##"<text class="contour-label" x="{x:.2}" y="{y:.2}" fill="#2166AC" font-size="11">{level} %</text>"##
            );
        }
    }
    if let Some(GuaranteedPicture::Pieces(pieces)) = &p.guaranteed {
        // One path of all pieces: their union filled, no inner edges.
        let mut d = String::new();
        for q in pieces {
            for (k, &v) in q.iter().enumerate() {
                let (x, y) = px(v);
                let _ = write!(d, "{}{x:.2} {y:.2}", if k == 0 { "M" } else { "L" });
            }
            d.push('Z');
        }
        let _ = writeln!(
            s,
            r##"<path class="guaranteed" d="{d}" fill="#00441B" fill-opacity="0.35" stroke="none"/>"##
        );
    }
    if let Some(GuaranteedPicture::Rays {
        seed,
        inside,
        outside,
    }) = &p.guaranteed
    {
        // The rays themselves, not a polygon through their ends: the
        // region need not be star-shaped about the seed.
        let (sx, sy) = px(*seed);
        let mut d = String::new();
        for &q in inside {
            let (x, y) = px(q);
            let _ = write!(d, "M{sx:.2} {sy:.2}L{x:.2} {y:.2}");
        }
        let _ = writeln!(
            s,
            r##"<path class="guaranteed" d="{d}" fill="none" stroke="#00441B" stroke-width="1.2" stroke-dasharray="4 2"/>"##
        );
        for &o in outside {
            let (x, y) = px(o);
            let _ = writeln!(
                s,
                r##"<circle class="counterexample" cx="{x:.2}" cy="{y:.2}" r="2.5" fill="#D73027"/>"##
            );
        }
        let (x, y) = px(*seed);
        let _ = writeln!(
            s,
            r##"<circle class="seed" cx="{x:.2}" cy="{y:.2}" r="3.5" fill="none" stroke="#00441B" stroke-width="1.5"/>"##
        );
    }
    for &c in &p.contacts {
        let (x, y) = px(c);
        let _ = writeln!(
            s,
            r##"<circle class="contact" cx="{x:.2}" cy="{y:.2}" r="4" fill="#303030"/>"##
        );
    }
    let (x, y) = px(p.com);
    let _ = writeln!(
        s,
        r##"<path class="com" d="M{:.2} {y:.2}H{:.2}M{x:.2} {:.2}V{:.2}" stroke="#D73027" stroke-width="2.5"/>"##,
        x - 7.0,
        x + 7.0,
        y - 7.0,
        y + 7.0
    );
    // A scale bar: the round length nearest a quarter of the width.
    let want = 0.25 * W / scale;
    let bar = [1.0, 2.0, 5.0]
        .iter()
        .flat_map(|m| (-6..3).map(move |e| m * 10f64.powi(e)))
        .min_by(|a, b| (a - want).abs().total_cmp(&(b - want).abs()))
        .unwrap_or(want);
    let yb = H - 12.0;
    let _ = writeln!(
        s,
        r##"<path class="scale" d="M20 {yb}h{:.2}" stroke="#000000" stroke-width="2"/><text x="20" y="{}">{} m</text>"##,
        bar * scale,
        yb - 6.0,
        crate::output::num(bar)
    );
    let mut line = H + 20.0;
    let mut caption = |s: &mut String, text: &str| {
        let _ = writeln!(
            s,
            r##"<text x="20" y="{line}">{}</text>"##,
            text.replace('&', "&amp;").replace('<', "&lt;")
        );
        line += 18.0;
    };
    caption(&mut s, &p.title);
    caption(
        &mut s,
        "grey: support polygon of the contacts (dots); green: the CoM's equilibrium region",
    );
    match &p.guaranteed {
        None => {}
        Some(GuaranteedPicture::Equilibrium) => caption(
            &mut s,
            "guaranteed region (PS = 100 %): the equilibrium region itself (no tangential load)",
        ),
        Some(GuaranteedPicture::NoneFound) => caption(
            &mut s,
            "guaranteed region (PS = 100 %): no guaranteed centre of mass found",
        ),
        Some(GuaranteedPicture::Pieces(pieces)) if pieces.is_empty() => caption(
            &mut s,
            "guaranteed region (PS = 100 %): empty, exactly",
        ),
        Some(GuaranteedPicture::Pieces(_)) => caption(
            &mut s,
            "dark green: guaranteed region (PS = 100 %), exact",
        ),
        Some(GuaranteedPicture::Rays { .. }) => caption(
            &mut s,
            "dashed: rays from the circle, guaranteed at each sample; red: just beyond, counterexamples",
        ),
    }
    if let Some((eps, _)) = &p.robust {
        caption(
            &mut s,
            &format!(
                "orange: robust region, margin ≥ {}",
                crate::output::num(*eps)
            ),
        );
    }
    if p.contours.is_empty() {
        caption(
            &mut s,
            "red cross: the centre of mass as given; seen from above",
        );
    } else if p.estimated {
        caption(
            &mut s,
            "blue: PS contours (25, 50, 75, 99 %) of Monte Carlo estimates; red cross: the centre of mass as given",
        );
    } else {
        caption(
            &mut s,
            "blue: PS contours (25, 50, 75, 99 %); red cross: the centre of mass as given",
        );
    }
    s.push_str("</svg>\n");
    s
}
