//! Loads on the body and the ground reaction they require, thesis eq. (4.1).
//!
//! F_R = −(F_ex + m_b g) and M_O = −(Σ r × F + M_ex) about the reference
//! point O: the force and moment the ground must supply for equilibrium.

use serde::{Deserialize, Serialize};

use crate::error::{
    bounded, bounded3, Error, Result, MAX_FORCE, MAX_GRAVITY, MAX_LENGTH, MAX_MASS, MAX_MOMENT,
};
use crate::numerics::vec3::{add, cross, norm, scale, sub};

/// Standard gravity, m/s², pointing along −z of the ground frame.
pub const STANDARD_GRAVITY: f64 = 9.80665;

/// F_R and M_O of eq. (4.1): the resultant force and the accompanying moment
/// (about O) that the ground must apply to the body. Serialised with the
/// thesis' names, `F_R` and `M_O`, as every JSON document of the CLI.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct GroundReaction {
    /// F_R, N, in the ground frame.
    #[serde(rename = "F_R")]
    pub force: [f64; 3],
    /// M_O, N·m, about the reference point O.
    #[serde(rename = "M_O")]
    pub moment: [f64; 3],
}

impl GroundReaction {
    /// The centre of pressure, with M_O taken about `origin`: the point p on
    /// the plane z = `plane_z` where the ground reaction acts as F_R plus a
    /// free moment about z. With r = p − O,
    /// M_O = r × F_R + τ e_z, so M_x = r_y F_z − r_z F_y and
    /// M_y = r_z F_x − r_x F_z:
    /// r_x = (r_z F_x − M_y)/F_z, r_y = (M_x + r_z F_y)/F_z (for O = O_0 and
    /// the ground z = 0: x = −M_Oy/F_Rz, y = M_Ox/F_Rz). Only where the ground
    /// pushes (F_Rz > 0); a pulling or vanishing F_Rz has no such point.
    pub fn centre_of_pressure(&self, origin: [f64; 3], plane_z: f64) -> Option<[f64; 3]> {
        let ([fx, fy, fz], moment) = (self.force, self.moment);
        let scale = fx.abs().max(fy.abs()).max(fz.abs());
        if !(fz > 1e-9 * scale && fz > 0.0) {
            return None;
        }
        let rz = plane_z - origin[2];
        let rx = (rz * fx - moment[1]) / fz;
        let ry = (moment[0] + rz * fy) / fz;
        let p = [origin[0] + rx, origin[1] + ry, plane_z];
        p.iter().all(|x| x.is_finite()).then_some(p)
    }

    /// A ground reaction given directly (as the thesis often does).
    pub fn new(force: [f64; 3], moment: [f64; 3]) -> Result<Self> {
        Ok(Self {
            force: bounded3("reaction.F_R", force, MAX_FORCE, " N")?,
            moment: bounded3("reaction.M_O", moment, MAX_MOMENT, " N·m")?,
        })
    }

    /// The same wrench expressed about another point `o_new` (both points in
    /// the ground frame): M_new = M_O + (O − O_new) × F_R.
    pub fn about(&self, o_old: [f64; 3], o_new: [f64; 3]) -> Self {
        Self {
            force: self.force,
            moment: add(self.moment, cross(sub(o_old, o_new), self.force)),
        }
    }

    /// Rounding noise removed, judged in the contacts' normal frame: with
    /// C the `pivot`, L the `lever` and s = max(‖F_R‖, ‖M_C‖/L) the load's
    /// scale there, a force component below 10⁻¹⁴·s and a moment component
    /// below 10⁻¹⁴·s·L is 0 (a planar motion has F_Ry ≈ 1e-19 N, not a
    /// force), and −0 is +0. Each change moves the load by at most 10⁻¹⁴ of
    /// its own scale about C, far inside every tolerance, wherever O is: a
    /// far O makes M_O's largest component a huge lever |O − C|·‖F_R‖,
    /// which says nothing of how small a real torque may be.
    pub fn denoised_about(self, origin: [f64; 3], pivot: [f64; 3], lever: f64) -> Self {
        let m_c = self.about(origin, pivot).moment;
        let s = norm(self.force).max(norm(m_c) / lever);
        let clean = |v: [f64; 3], floor: f64| v.map(|x| if x.abs() <= floor { 0.0 } else { x });
        Self {
            force: clean(self.force, 1e-14 * s),
            moment: clean(self.moment, 1e-14 * s * lever),
        }
    }

    /// The six components as (F_R, M_O) stacked.
    pub fn as_array(&self) -> [f64; 6] {
        let [fx, fy, fz] = self.force;
        let [mx, my, mz] = self.moment;
        [fx, fy, fz, mx, my, mz]
    }
}

/// An external force F_ex applied at a point O_1.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct PointForce {
    /// Force, N.
    pub force: [f64; 3],
    /// Point of application, m, ground frame.
    pub point: [f64; 3],
}

/// Everything acting on the body except the ground: its weight and the
/// external forces and moments (the left side of eq. 4.1).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct Loads {
    /// m_b, kg (≥ 0).
    pub mass: f64,
    /// C_m, the centre of mass, m.
    pub center_of_mass: [f64; 3],
    /// g, m/s²; the default is standard gravity along −z.
    pub gravity: [f64; 3],
    /// External forces at points.
    pub forces: Vec<PointForce>,
    /// External free moments M_ex, N·m.
    pub moments: Vec<[f64; 3]>,
    /// a, the centre of mass's acceleration, m/s² (zero at rest): the body
    /// is then held in motion, its d'Alembert force −m a acting at the CoM
    /// and moving with it (eqs. 5.24–5.25 for one body).
    #[serde(default)]
    pub com_acceleration: [f64; 3],
    /// L̇, the rate of the angular momentum about the CoM, N·m (zero at
    /// rest): −L̇ adds to the free moments (eqs. 5.26–5.27 for one body).
    #[serde(default)]
    pub angular_momentum_rate: [f64; 3],
}

impl Loads {
    /// A body of mass `mass` with centre of mass `com` under standard gravity
    /// and no other load.
    pub fn weight(mass: f64, com: [f64; 3]) -> Self {
        Self {
            mass,
            center_of_mass: com,
            gravity: [0.0, 0.0, -STANDARD_GRAVITY],
            forces: Vec::new(),
            moments: Vec::new(),
            com_acceleration: [0.0; 3],
            angular_momentum_rate: [0.0; 3],
        }
    }

    /// Eq. (4.1): the ground reaction about `o` that balances these loads.
    pub fn ground_reaction(&self, o: [f64; 3]) -> Result<GroundReaction> {
        let m = bounded("loads.mass", self.mass, MAX_MASS, " kg")?;
        if m < 0.0 {
            return Err(Error::invalid("loads.mass", "must be non-negative"));
        }
        let c = bounded3(
            "loads.center_of_mass",
            self.center_of_mass,
            MAX_LENGTH,
            " m",
        )?;
        let g = bounded3("loads.gravity", self.gravity, MAX_GRAVITY, " m/s²")?;
        bounded3("reference_point", o, MAX_LENGTH, " m")?;
        if (m * norm(g)).max(norm(g)) > MAX_FORCE {
            return Err(Error::invalid(
                "loads.mass",
                format!("the weight m·g exceeds the supported {MAX_FORCE:e} N"),
            ));
        }
        let a = bounded3(
            "loads.com_acceleration",
            self.com_acceleration,
            MAX_GRAVITY,
            " m/s²",
        )?;
        let rate = bounded3(
            "loads.angular_momentum_rate",
            self.angular_momentum_rate,
            MAX_MOMENT,
            " N·m",
        )?;
        if m * norm(a) > MAX_FORCE {
            return Err(Error::invalid(
                "loads.com_acceleration",
                format!("the inertial force m·a exceeds the supported {MAX_FORCE:e} N"),
            ));
        }
        // The weight and the d'Alembert force at the CoM: m (g − a).
        let weight = scale(sub(g, a), m);
        let mut f = weight;
        let mut mom = sub(cross(sub(c, o), weight), rate);
        for (k, pf) in self.forces.iter().enumerate() {
            let fe = bounded3(
                &format!("loads.forces[{k}].force"),
                pf.force,
                MAX_FORCE,
                " N",
            )?;
            let p = bounded3(
                &format!("loads.forces[{k}].point"),
                pf.point,
                MAX_LENGTH,
                " m",
            )?;
            f = add(f, fe);
            mom = add(mom, cross(sub(p, o), fe));
        }
        for (k, me) in self.moments.iter().enumerate() {
            mom = add(
                mom,
                bounded3(&format!("loads.moments[{k}]"), *me, MAX_MOMENT, " N·m")?,
            );
        }
        Ok(GroundReaction {
            force: scale(f, -1.0),
            moment: scale(mom, -1.0),
        })
    }
}
