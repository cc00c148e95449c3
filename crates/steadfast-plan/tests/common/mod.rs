//! Boxes and their separating-axis test, shared by the geometric tests:
//! written here, apart from the planner's own (src/constraints.rs).
#![allow(dead_code)]

use steadfast::dynamics::BodyPose;

/// A box: centre, half edges, unit axes.
#[derive(Clone, Copy, Debug)]
pub struct Box3 {
    /// Centre, m.
    pub c: [f64; 3],
    /// Half edges, m.
    pub h: [f64; 3],
    /// Unit axes.
    pub u: [[f64; 3]; 3],
}

pub fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

pub fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

impl Box3 {
    /// A posed body's box.
    pub fn from_pose(p: &BodyPose) -> Self {
        let dims = p.dims.expect("I-Cubes bodies are boxes");
        Self {
            c: p.center,
            h: dims.map(|v| v / 2.0),
            u: std::array::from_fn(|j| std::array::from_fn(|i| p.rotation[i][j])),
        }
    }

    /// Half its extent along unit n.
    pub fn radius(&self, n: [f64; 3]) -> f64 {
        (0..3).map(|k| self.h[k] * dot(self.u[k], n).abs()).sum()
    }

    /// Its eight corners.
    pub fn vertices(&self) -> Vec<[f64; 3]> {
        let mut out = Vec::with_capacity(8);
        for s in 0..8 {
            let sign = |k: usize| if s >> k & 1 == 1 { 1.0 } else { -1.0 };
            out.push(std::array::from_fn(|i| {
                self.c[i]
                    + (0..3)
                        .map(|k| sign(k) * self.h[k] * self.u[k][i])
                        .sum::<f64>()
            }));
        }
        out
    }
}

/// How deep two boxes interpenetrate: the least overlap along the 15
/// separating axes (negative: apart).
pub fn depth(a: &Box3, b: &Box3) -> f64 {
    let d: [f64; 3] = std::array::from_fn(|i| b.c[i] - a.c[i]);
    let mut axes: Vec<[f64; 3]> = a.u.iter().chain(&b.u).copied().collect();
    for x in a.u {
        for y in b.u {
            let n = cross(x, y);
            let l = dot(n, n).sqrt();
            if l > 1e-9 {
                axes.push(n.map(|v| v / l));
            }
        }
    }
    axes.iter()
        .map(|&n| a.radius(n) + b.radius(n) - dot(d, n).abs())
        .fold(f64::INFINITY, f64::min)
}
