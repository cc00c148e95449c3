//! Exact volumes of small H-polytopes {f : g·f ≤ h} (n_z ≤ 3): clip a box by
//! each halfspace, then measure: an interval, a polygon (shoelace) or a
//! polyhedron (faces fanned from an inner point).

/// Halfspaces g·f ≤ h.
pub(crate) type Halfspace = (Vec<f64>, f64);

/// Absolute tolerance of a clip (the box is O(1) in scaled units).
const EPS: f64 = 1e-13;

/// A convex polytope of dimension ≤ 3 produced by clipping.
#[derive(Clone, Debug, PartialEq)]
pub enum Clipped {
    /// 1-D: [lo, hi], empty when lo > hi.
    Interval(f64, f64),
    /// 2-D: vertices in counter-clockwise order.
    Polygon(Vec<[f64; 2]>),
    /// 3-D: faces, each a convex polygon.
    Polyhedron(Vec<Vec<[f64; 3]>>),
}

impl Clipped {
    /// The box [0, side]^dim.
    pub fn cube(dim: usize, side: f64) -> Option<Self> {
        let s = side;
        match dim {
            1 => Some(Clipped::Interval(0.0, s)),
            2 => Some(Clipped::Polygon(vec![
                [0.0, 0.0],
                [s, 0.0],
                [s, s],
                [0.0, s],
            ])),
            3 => {
                let p = |i: usize| {
                    [
                        if i & 1 != 0 { s } else { 0.0 },
                        if i & 2 != 0 { s } else { 0.0 },
                        if i & 4 != 0 { s } else { 0.0 },
                    ]
                };
                let faces = [
                    [0, 2, 3, 1],
                    [4, 5, 7, 6],
                    [0, 1, 5, 4],
                    [2, 6, 7, 3],
                    [0, 4, 6, 2],
                    [1, 3, 7, 5],
                ];
                Some(Clipped::Polyhedron(
                    faces
                        .iter()
                        .map(|f| f.iter().map(|&i| p(i)).collect())
                        .collect(),
                ))
            }
            _ => None,
        }
    }

    /// Keeps the part with g·f ≤ h.
    pub fn clip(&mut self, g: &[f64], h: f64) {
        match self {
            Clipped::Interval(lo, hi) => {
                if g[0].abs() <= EPS {
                    if h < -EPS {
                        *lo = 1.0;
                        *hi = 0.0;
                    }
                } else if g[0] > 0.0 {
                    *hi = hi.min(h / g[0]);
                } else {
                    *lo = lo.max(h / g[0]);
                }
            }
            Clipped::Polygon(p) => {
                let d = |q: &[f64; 2]| g[0] * q[0] + g[1] * q[1] - h;
                *p = clip_loop(p, d);
            }
            Clipped::Polyhedron(faces) => clip3(faces, [g[0], g[1], g[2]], h),
        }
    }

    /// Length, area or volume.
    pub fn measure(&self) -> f64 {
        match self {
            Clipped::Interval(lo, hi) => (hi - lo).max(0.0),
            Clipped::Polygon(p) => {
                let n = p.len();
                if n < 3 {
                    return 0.0;
                }
                let mut a = 0.0;
                for k in 0..n {
                    let (u, v) = (p[k], p[(k + 1) % n]);
                    a += u[0] * v[1] - u[1] * v[0];
                }
                (a / 2.0).abs()
            }
            Clipped::Polyhedron(faces) => {
                let pts: Vec<[f64; 3]> = faces.iter().flatten().copied().collect();
                if faces.len() < 4 || pts.is_empty() {
                    return 0.0;
                }
                let n = pts.len() as f64;
                let c = pts.iter().fold([0.0; 3], |s, p| {
                    [s[0] + p[0] / n, s[1] + p[1] / n, s[2] + p[2] / n]
                });
                let mut v = 0.0;
                for f in faces.iter() {
                    for k in 1..f.len().saturating_sub(1) {
                        let a = crate::numerics::vec3::sub(f[0], c);
                        let b = crate::numerics::vec3::sub(f[k], c);
                        let d = crate::numerics::vec3::sub(f[k + 1], c);
                        v += crate::numerics::vec3::dot(a, crate::numerics::vec3::cross(b, d))
                            .abs()
                            / 6.0;
                    }
                }
                v
            }
        }
    }

    /// True when nothing is left.
    pub fn is_empty(&self) -> bool {
        match self {
            Clipped::Interval(lo, hi) => lo > hi,
            Clipped::Polygon(p) => p.is_empty(),
            Clipped::Polyhedron(f) => f.is_empty(),
        }
    }

    /// The vertices (deduplicated for polyhedra), as vectors.
    pub fn vertices(&self) -> Vec<Vec<f64>> {
        match self {
            Clipped::Interval(lo, hi) if lo <= hi => vec![vec![*lo], vec![*hi]],
            Clipped::Interval(..) => Vec::new(),
            Clipped::Polygon(p) => p.iter().map(|q| q.to_vec()).collect(),
            Clipped::Polyhedron(f) => {
                let mut out: Vec<[f64; 3]> = Vec::new();
                for q in f.iter().flatten() {
                    if !out.iter().any(|o| {
                        crate::numerics::vec3::norm(crate::numerics::vec3::sub(*o, *q)) < 1e-12
                    }) {
                        out.push(*q);
                    }
                }
                out.iter().map(|q| q.to_vec()).collect()
            }
        }
    }
}

/// Sutherland–Hodgman on one closed loop against d(q) ≤ 0.
fn clip_loop<P: Copy + Lerp>(p: &[P], d: impl Fn(&P) -> f64) -> Vec<P> {
    let n = p.len();
    let mut out = Vec::with_capacity(n + 1);
    for k in 0..n {
        let (a, b) = (p[k], p[(k + 1) % n]);
        let (da, db) = (d(&a), d(&b));
        if da <= EPS {
            out.push(a);
        }
        if (da < -EPS && db > EPS) || (da > EPS && db < -EPS) {
            out.push(a.lerp(&b, da / (da - db)));
        }
    }
    out
}

trait Lerp {
    fn lerp(&self, other: &Self, t: f64) -> Self;
}

impl<const N: usize> Lerp for [f64; N] {
    fn lerp(&self, o: &Self, t: f64) -> Self {
        let mut r = *self;
        for (x, y) in r.iter_mut().zip(o) {
            *x += t * (y - *x);
        }
        r
    }
}

/// Clips a convex polyhedron by g·x ≤ h and closes it with the cap face.
fn clip3(faces: &mut Vec<Vec<[f64; 3]>>, g: [f64; 3], h: f64) {
    let d = |q: &[f64; 3]| crate::numerics::vec3::dot(g, *q) - h;
    if faces.iter().flatten().all(|q| d(q) <= EPS) {
        return;
    }
    let mut cap: Vec<[f64; 3]> = Vec::new();
    let mut out = Vec::with_capacity(faces.len() + 1);
    for f in faces.iter() {
        let c = clip_loop(f, d);
        for q in &c {
            if d(q).abs() <= EPS
                && !cap.iter().any(|o| {
                    crate::numerics::vec3::norm(crate::numerics::vec3::sub(*o, *q)) < 1e-13
                })
            {
                cap.push(*q);
            }
        }
        // A face lying in the cutting plane is replaced by the cap.
        if c.len() >= 3 && !c.iter().all(|q| d(q).abs() <= EPS) {
            out.push(c);
        }
    }
    if cap.len() >= 3 {
        // Order the cap around its centroid in the cutting plane.
        let n = cap.len() as f64;
        let c = cap.iter().fold([0.0; 3], |s, p| {
            [s[0] + p[0] / n, s[1] + p[1] / n, s[2] + p[2] / n]
        });
        let gn = crate::numerics::vec3::norm(g);
        let nrm = g.map(|x| x / gn);
        let u0 = crate::numerics::vec3::sub(cap[0], c);
        let u = if crate::numerics::vec3::norm(u0) > 0.0 {
            u0
        } else {
            [1.0, 0.0, 0.0]
        };
        let v = crate::numerics::vec3::cross(nrm, u);
        cap.sort_by(|p, q| {
            let ang = |p: &[f64; 3]| {
                let r = crate::numerics::vec3::sub(*p, c);
                crate::numerics::vec3::dot(r, v).atan2(crate::numerics::vec3::dot(r, u))
            };
            ang(p).total_cmp(&ang(q))
        });
        out.push(cap);
    }
    if out.len() < 4 {
        out.clear();
    }
    *faces = out;
}

/// Clips [0, side]^dim by every halfspace; `None` for dim 0 or dim > 3.
pub(crate) fn clip_all(dim: usize, side: f64, hs: &[Halfspace]) -> Option<Clipped> {
    let mut p = Clipped::cube(dim, side)?;
    for (g, h) in hs {
        if p.is_empty() {
            break;
        }
        p.clip(g, *h);
    }
    Some(p)
}
