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

use serde::Serialize;

use crate::contact::{ContactProblem, FrictionModel};
use crate::error::Result;
use crate::loads::GroundReaction;
use crate::polytope::valid_normal_forces::{for_each_vertex, Vertex};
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
    /// The first vertex of V_N (in the order of the contact triples) that
    /// friction cannot hold, when there is one.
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

/// Per-contact zonotope generators (unit-μ directions, then μ_i).
struct Gens {
    k: usize,
    dirs: Vec<[f64; 3]>,
}

impl Gens {
    fn new(g: &GroundProblem, model: FrictionModel) -> Self {
        let per: Vec<Vec<[f64; 3]>> = (0..g.len()).map(|i| g.generators(i, model)).collect();
        Self {
            k: per[0].len(),
            dirs: per.into_iter().flatten().collect(),
        }
    }

    /// min over the vertex's facet normals a of Σ F h(a) − |a·w_t| per
    /// unit ‖a‖, and the minimising a; stops at the first violation.
    fn margin(&self, g: &GroundProblem, v: &Vertex) -> (f64, [f64; 3]) {
        let k = self.k;
        let mut d = [[0.0f64; 3]; 48];
        let mut c = [0.0f64; 48];
        let n = 3 * k;
        let mut dv = Vec::new();
        let mut cv = Vec::new();
        let (d, c): (&mut [[f64; 3]], &mut [f64]) = if n <= 48 {
            (&mut d[..n], &mut c[..n])
        } else {
            dv.resize(n, [0.0; 3]);
            cv.resize(n, 0.0);
            (&mut dv, &mut cv)
        };
        for (t, &i) in v.support.iter().enumerate() {
            for j in 0..k {
                d[t * k + j] = self.dirs[i * k + j];
                c[t * k + j] = v.forces[t] * g.mu[i];
            }
        }
        let w = g.wt;
        let mut worst = (f64::INFINITY, [0.0; 3]);
        for p in 0..n {
            for q in p + 1..n {
                let a = cross(d[p], d[q]);
                let an = norm(a);
                if an < 1e-10 {
                    continue;
                }
                let mut h = 0.0;
                for (dr, cr) in d.iter().zip(c.iter()) {
                    h += cr * dot(a, *dr).abs();
                }
                let m = (h - dot(a, w).abs()) / an;
                if m < worst.0 {
                    worst = (m, a.map(|x| x / an));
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
            Gens::new(&g, FrictionModel::Pyramid { faces: CONE_FACES }),
            Some(Gens::new(&g, FrictionModel::Outer { faces: CONE_FACES })),
        ),
        m => (Gens::new(&g, m), None),
    };
    let mut checked = 0usize;
    let mut failure: Option<Counterexample> = None;
    for_each_vertex(&g, |v| {
        checked += 1;
        let (m, a) = gens.margin(&g, &v);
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
                let (mo, ao) = o.margin(&g, &v);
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
