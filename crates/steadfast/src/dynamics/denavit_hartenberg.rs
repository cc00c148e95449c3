//! D-H convention, thesis §5.1.1, and the transformation matrix of §5.2.1.

use nalgebra::Matrix3;
use serde::{Deserialize, Serialize};

/// The D-H parameters of joint J_k between body systems k−1 and k (§5.1.1).
/// The thesis uses revolute joints with s_k = a_k = 0 (all body-system
/// origins at P_01, eq. 5.16); `a` and `s` generalise to offset axes.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
pub struct DhJoint {
    /// α_k, rad: from u_3^(k−1) to u_3^(k) about u_1^(k).
    pub alpha: f64,
    /// θ_k, rad: the constant part of the joint angle (for a moving joint
    /// the angle is θ_k + q_k(t)).
    #[serde(default)]
    pub theta: f64,
    /// a_k, m: effective length, along u_1^(k) (0 in the thesis).
    #[serde(default)]
    pub a: f64,
    /// s_k, m: translational distance, along u_3^(k−1) (0 in the thesis).
    #[serde(default)]
    pub s: f64,
}

impl DhJoint {
    /// A thesis joint: offset angle α_k and constant angle θ_k, a = s = 0.
    pub fn new(alpha: f64, theta: f64) -> Self {
        Self {
            alpha,
            theta,
            a: 0.0,
            s: 0.0,
        }
    }
}

/// Ĉ^(k−1,k) = R_z(θ_k) · R_x(α_k), eq. (5.10).
#[inline]
pub fn dh_rotation(theta: f64, alpha: f64) -> Matrix3<f64> {
    rot_z(theta) * rot_x(alpha)
}

#[inline]
pub(crate) fn rot_z(theta: f64) -> Matrix3<f64> {
    let (s, c) = theta.sin_cos();
    Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0)
}

#[inline]
pub(crate) fn rot_x(alpha: f64) -> Matrix3<f64> {
    let (s, c) = alpha.sin_cos();
    Matrix3::new(1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c)
}
