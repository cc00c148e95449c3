//! PS as an exact ratio of volumes, eq. (4.23), in a chart of V_N (eq.
//! 4.24): S's rows pulled back into the chart cut V_N. For n_z ≤ 3 the box
//! is clipped (`ground::volume::clip`, which also gives the plot's polygons);
//! for 4 ≤ n_z ≤ 7 the vertices of V_N and of S ∩ V_N are enumerated and
//! triangulated (`ground::volume::polytope`).

use super::chart::{chart, plot_vertices, s_halfspaces, volumes};
use super::cone::cone_exact;
use super::degenerate::degenerate;
use super::options::PercentageOptions;
use super::outcome::{ConeBracketing, Percentage, Plot};
use crate::contact::{ContactProblem, FrictionModel};
use crate::error::{Error, Result};
use crate::ground::valid_normal_forces::Vertex;
use crate::ground::volume::polytope::{self, VolumeFailure, MAX_DIM};
use crate::ground::volume::Clipped;
use crate::ground::{Chart, GroundProblem, StableSet};

/// vol(V_N) and vol(S ∩ V_N) for 4 ≤ n_z ≤ 7 by vertex enumeration.
fn polytope_volumes(
    g: &GroundProblem,
    chart: &Chart,
    s: &StableSet,
) -> std::result::Result<(f64, f64), VolumeFailure> {
    let side = g.b[0].max(0.0);
    polytope::volumes(
        chart.dim(),
        side,
        &chart.vn_halfspaces(),
        &s_halfspaces(chart, s),
    )
}

/// The result of one model's exact ratio (or the cone's bracket).
struct Ratio {
    value: f64,
    interval: [f64; 2],
    /// The N of the bracketing pyramids (cone).
    faces: Option<usize>,
    /// vol(V_N).
    vn: f64,
    /// vol of a part of S proven stable (the inner pyramid's for the cone).
    s_inner: f64,
    /// The shapes, for the plot (n_z ≤ 3).
    shapes: Option<(Clipped, Clipped)>,
}

/// Most faces of the cone's bracketing pyramids for n_z ≥ 4 (S's rows grow
/// as the square of the generators, n_c·N/2).
const HIGH_DIM_CONE_FACES: usize = crate::contact::friction::ConeBracket::HIGH_DIM_VOLUME;

/// The error of an exact volume asked for beyond n_z = [`MAX_DIM`].
pub(super) fn too_many_dimensions(nz: usize) -> Error {
    failure(nz, VolumeFailure::Dimension)
}

fn failure(nz: usize, e: VolumeFailure) -> Error {
    Error::invalid(
        "method",
        match e {
            VolumeFailure::Dimension => format!(
                "exact volumes are implemented for n_z ≤ {MAX_DIM}, here n_z = {nz}: use the Monte Carlo method (`monte-carlo`)"
            ),
            VolumeFailure::TooManyVertices => format!(
                "S ∩ V_N has more than {} vertices (n_z = {nz}): use the Monte Carlo method (`monte-carlo`)",
                polytope::MAX_VERTICES
            ),
        },
    )
}

/// One pyramid model's volumes, with the shapes when clipped (n_z ≤ 3).
struct ModelVolumes {
    vn: f64,
    s: f64,
    shapes: Option<(Clipped, Clipped)>,
}

/// One pyramid model's volumes, by clipping (n_z ≤ 3) or by vertices.
fn pyramid_volumes(
    g: &GroundProblem,
    chart: &Chart,
    model: FrictionModel,
    nz: usize,
) -> Result<ModelVolumes> {
    let s = StableSet::new(g, model).expect("a pyramid model");
    if nz <= 3 {
        let v = volumes(g, chart, &s);
        Ok(ModelVolumes {
            vn: v.vn,
            s: v.s,
            shapes: Some((v.vn_shape, v.s_shape)),
        })
    } else {
        let (vn, vs) = polytope_volumes(g, chart, &s).map_err(|e| failure(nz, e))?;
        Ok(ModelVolumes {
            vn,
            s: vs,
            shapes: None,
        })
    }
}

/// The cone for n_z ≥ 3: pyramid:N ⊂ cone ⊂ outer:N, N doubling from 8.
fn cone_pyramids(
    g: &GroundProblem,
    chart: &Chart,
    options: &PercentageOptions,
    nz: usize,
) -> Result<Ratio> {
    let cap = if nz <= 3 {
        options.max_faces.max(8)
    } else {
        options.max_faces.clamp(8, HIGH_DIM_CONE_FACES)
    };
    let mut n = crate::contact::friction::ConeBracket::LADDER[0];
    loop {
        let inner = pyramid_volumes(g, chart, FrictionModel::Pyramid { faces: n }, nz)?;
        let vs_out = pyramid_volumes(g, chart, FrictionModel::Outer { faces: n }, nz)?.s;
        let (vv, vs_in, shapes) = (inner.vn, inner.s, inner.shapes);
        let (lo, hi) = (100.0 * vs_in / vv, (100.0 * vs_out / vv).min(100.0));
        if hi - lo <= options.cone_width || 2 * n > cap {
            return Ok(Ratio {
                value: (lo + hi) / 2.0,
                interval: [lo, hi],
                faces: Some(n),
                vn: vv,
                s_inner: vs_in,
                shapes,
            });
        }
        n *= 2;
    }
}

/// PS exactly (pyramids, n_z ≤ 7) or as a certified interval (the cone).
/// Errors name `method` beyond n_z = 7.
pub(super) fn exact(
    problem: &ContactProblem,
    g: &GroundProblem,
    verts: &[Vertex],
    options: &PercentageOptions,
    base: Percentage,
) -> Result<Percentage> {
    let nz = base.dimension;
    if nz > MAX_DIM {
        return Err(too_many_dimensions(nz));
    }
    let chart = chart(g, options.independent.as_deref())?;
    let model = problem.model();
    if model == FrictionModel::Cone && nz <= 2 {
        return Ok(cone_exact(g, verts, &chart, options, base));
    }
    let r = match model {
        FrictionModel::Cone => cone_pyramids(g, &chart, options, nz)?,
        m => {
            let ModelVolumes {
                vn: vv,
                s: vs,
                shapes,
            } = pyramid_volumes(g, &chart, m, nz)?;
            let v = (100.0 * vs / vv).min(100.0);
            Ratio {
                value: v,
                interval: [v, v],
                faces: None,
                vn: vv,
                s_inner: vs,
                shapes,
            }
        }
    };
    let side = g.b[0].max(0.0);
    if r.vn <= 1e-12 * side.powi(nz as i32) {
        return Ok(degenerate(g, verts, model, base));
    }
    // Only a proven part of S counts: the outer pyramid's may be non-empty
    // where the cone's is empty (the dispatcher's solver decides then).
    let potentially_stable = r.s_inner > 0.0;
    let plot = match (&r.shapes, nz == 2) {
        (Some((vn, sp)), true) => {
            let pts = |c: &Clipped| plot_vertices(c, g.scale);
            Some(Plot {
                independent: chart.independent.clone(),
                valid_normal_forces: pts(vn),
                stable_set: if sp.measure() > 0.0 {
                    pts(sp)
                } else {
                    Vec::new()
                },
            })
        }
        _ => None,
    };
    let mut out = Percentage {
        value: Some(r.value),
        interval: Some(r.interval),
        potentially_stable,
        ..base
    };
    out.set_plot(plot);
    if let Some(faces) = r.faces {
        out.set_bracket(ConeBracketing::Pyramids { faces });
    }
    Ok(out)
}
