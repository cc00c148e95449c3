//! Guaranteed stability (§4.3): PS = 100 %, the body is stable for every
//! valid normal-force distribution. S is convex and V_N a polytope, so this
//! holds exactly iff every vertex of V_N, a distribution with at most three
//! loaded contacts, lies in S.
//!
//! Each vertex is tested against its own small zonotope: with only the three
//! basis contacts loaded, the tangential wrench set is spanned by their 3k
//! generators (which span R³, the basis being non-collinear), so its facet
//! normals are the cross products of those generators alone:
//! O(k²) normals per vertex instead of the O(n_c²k²) of the full S.
//!
//! The vertices are listed as the contact triangles that contain the centre
//! of pressure (`containing_triangles`), not by trying all C(n_c, 3) triples.

use serde::Serialize;

use crate::contact::{ContactProblem, FrictionModel};
use crate::error::Result;
use crate::loads::GroundReaction;
use crate::polytope::containing_triangles::for_each_vertex_by_angle;
use crate::polytope::valid_normal_forces::Vertex;
use crate::polytope::GroundProblem;
use crate::stability::membership::MEMBER_TOL;
use crate::stability::tangential::tangential_witness;
use crate::vec3::{cross, dot, norm};

/// The answer of [`guaranteed_stability`].
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Guaranteed {
    /// True iff PS = 100 %: every valid normal-force distribution is stable.
    /// False when V_N is empty (the body tips).
    pub verdict: bool,
    /// A vertex of V_N that friction cannot hold, when there is one: the
    /// first one met (the search stops there, so `vertices_checked` then
    /// counts the vertices examined up to it).
    pub counterexample: Option<Counterexample>,
    /// Vertices of V_N examined.
    pub vertices_checked: usize,
    /// V_N is empty: no normal forces ≥ 0 satisfy (4.22).
    pub valid_normal_forces_empty: bool,
}

/// A valid normal-force distribution (a vertex of V_N) outside S.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Counterexample {
    /// F_z1 … F_zn, N (zero off the three basis contacts).
    pub normal_forces: Vec<f64>,
    /// The basis contacts (0-based).
    pub support: [usize; 3],
    /// A unit direction a in (F_x, F_y, M_z/L) with |a·w_t| > Σ_i F_zi h_i(a)
    /// (pyramids; `None` for the cone, where the SOCP found no forces).
    pub direction: Option<[f64; 3]>,
    /// |a·w_t| − Σ_i F_zi h_i(a), N: how far the tangential load is beyond
    /// what friction can supply along a.
    pub shortfall: Option<f64>,
}

/// Faces of the polygons bracketing the cone in the vertex test.
const CONE_FACES: usize = 16;

/// One facet normal of a vertex zonotope, precomputed: its unit direction,
/// the support h_p(a), h_q(a) of its two owner contacts (μ included) and
/// |a·w_t|.
#[derive(Clone, Copy)]
struct Normal {
    a: [f64; 3],
    hp: f64,
    hq: f64,
    aw: f64,
}

/// Per-contact zonotope generators and the facet normals of every pair of
/// contacts (cross products of one generator of each) and of every single
/// contact (pairs of its own generators). A vertex on contacts {i, j, k}
/// needs the normals of (i, j), (i, k), (j, k), i, j and k; only the third
/// contact's support has to be computed per vertex.
struct Table {
    nc: usize,
    k: usize,
    dirs: Vec<[f64; 3]>,
    mu: Vec<f64>,
    pair: Vec<Normal>,
    pair_start: Vec<usize>,
    own: Vec<Vec<Normal>>,
}

impl Table {
    fn new(g: &GroundProblem, model: FrictionModel) -> Self {
        let nc = g.len();
        let per: Vec<Vec<[f64; 3]>> = (0..nc).map(|i| g.generators(i, model)).collect();
        let k = per[0].len();
        let dirs: Vec<[f64; 3]> = per.into_iter().flatten().collect();
        let mut t = Self {
            nc,
            k,
            dirs,
            mu: g.mu.clone(),
            pair: Vec::with_capacity(nc * nc / 2 * k * k),
            pair_start: vec![0; nc * nc + 1],
            own: Vec::with_capacity(nc),
        };
        let w = g.wt;
        let mk = |t: &Self, a: [f64; 3], p: usize, q: usize| -> Option<Normal> {
            let an = norm(a);
            (an > 1e-10).then(|| {
                let a = a.map(|x| x / an);
                Normal {
                    a,
                    hp: t.support(p, a),
                    hq: t.support(q, a),
                    aw: dot(a, w).abs(),
                }
            })
        };
        for i in 0..nc {
            let mut own = Vec::new();
            for p in 0..k {
                for q in p + 1..k {
                    let a = cross(t.dirs[i * k + p], t.dirs[i * k + q]);
                    own.extend(mk(&t, a, i, i));
                }
            }
            t.own.push(own);
        }
        for i in 0..nc {
            for j in 0..nc {
                t.pair_start[i * nc + j] = t.pair.len();
                if j <= i {
                    continue;
                }
                for p in 0..k {
                    for q in 0..k {
                        let a = cross(t.dirs[i * k + p], t.dirs[j * k + q]);
                        if let Some(n) = mk(&t, a, i, j) {
                            t.pair.push(n);
                        }
                    }
                }
            }
        }
        t.pair_start[nc * nc] = t.pair.len();
        t
    }

    /// h_c(a) = μ_c Σ_j |a·d_cj| per unit normal force.
    #[inline]
    fn support(&self, c: usize, a: [f64; 3]) -> f64 {
        let d = &self.dirs[c * self.k..(c + 1) * self.k];
        self.mu[c] * d.iter().map(|d| dot(a, *d).abs()).sum::<f64>()
    }

    fn pair(&self, i: usize, j: usize) -> &[Normal] {
        let s = i * self.nc + j;
        &self.pair[self.pair_start[s]..self.pair_start[s + 1]]
    }

    /// min over the vertex's facet normals a (unit) of Σ F h(a) − |a·w_t|,
    /// and the minimising a; stops at the first violation.
    fn margin(&self, v: &Vertex) -> (f64, [f64; 3]) {
        let [i, j, k] = v.support;
        let [fi, fj, fk] = v.forces;
        let mut worst = (f64::INFINITY, [0.0; 3]);
        // (owners p, q with loads, third contact and its load)
        let groups = [
            (self.pair(i, j), fi, fj, k, fk),
            (self.pair(i, k), fi, fk, j, fj),
            (self.pair(j, k), fj, fk, i, fi),
        ];
        for (normals, fp, fq, r, fr) in groups {
            for n in normals {
                let h = fp * n.hp + fq * n.hq + fr * self.support(r, n.a);
                let m = h - n.aw;
                if m < worst.0 {
                    worst = (m, n.a);
                    if m < -MEMBER_TOL {
                        return worst;
                    }
                }
            }
        }
        for (c, fc, o1, f1, o2, f2) in [
            (i, fi, j, fj, k, fk),
            (j, fj, i, fi, k, fk),
            (k, fk, i, fi, j, fj),
        ] {
            for n in &self.own[c] {
                let h = fc * n.hp + f1 * self.support(o1, n.a) + f2 * self.support(o2, n.a);
                let m = h - n.aw;
                if m < worst.0 {
                    worst = (m, n.a);
                    if m < -MEMBER_TOL {
                        return worst;
                    }
                }
            }
        }
        worst
    }
}

/// Whether the body is guaranteed stable (PS = 100 %) on its ground contacts
/// under `reaction`. Errors (`contacts`) when the contacts are not all on
/// one plane with one normal.
pub fn guaranteed_stability(
    problem: &ContactProblem,
    reaction: &GroundReaction,
) -> Result<Guaranteed> {
    let g = GroundProblem::new(problem, reaction)?;
    let model = problem.model();
    let (gens, outer) = match model {
        FrictionModel::Cone => (
            Table::new(&g, FrictionModel::Pyramid { faces: CONE_FACES }),
            Some(Table::new(&g, FrictionModel::Outer { faces: CONE_FACES })),
        ),
        m => (Table::new(&g, m), None),
    };
    let mut checked = 0usize;
    let mut failure: Option<Counterexample> = None;
    for_each_vertex_by_angle(&g, |v| {
        checked += 1;
        let (m, a) = gens.margin(&v);
        if m >= -MEMBER_TOL {
            return true;
        }
        let full = || {
            let mut f = vec![0.0; g.len()];
            for (t, &i) in v.support.iter().enumerate() {
                f[i] = v.forces[t];
            }
            f
        };
        let fail = match &outer {
            None => Some((Some(a), Some(-m * g.scale))),
            Some(o) => {
                let (mo, ao) = o.margin(&v);
                if mo < -MEMBER_TOL {
                    Some((Some(ao), None))
                } else if tangential_witness(&g, model, &full()).is_none() {
                    Some((None, None))
                } else {
                    None
                }
            }
        };
        match fail {
            None => true,
            Some((direction, shortfall)) => {
                failure = Some(Counterexample {
                    normal_forces: g.newtons(&full()),
                    support: v.support,
                    direction,
                    shortfall,
                });
                false
            }
        }
    });
    Ok(Guaranteed {
        verdict: checked > 0 && failure.is_none(),
        counterexample: failure,
        vertices_checked: checked,
        valid_normal_forces_empty: checked == 0,
    })
}
