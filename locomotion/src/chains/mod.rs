//! Hand-built serial chains: the 3-link leg with a wheel of thesis 5.2 (Table 5-2) and a
//! planar 2-link arm whose dynamics are known in closed form (the check of the DeNOC code).
//! Chains of the Cricket itself come from the URDF through [`crate::model`].
pub mod planar_arm;
pub mod walking_leg;

use nalgebra::{Matrix3, Vector3};

/// Inertia tensor about the mass centre of a uniform solid cylinder of mass `mass` [kg],
/// radius `radius` [m] and length `length` [m] whose axis is the unit vector `axis`
/// [kg·m²]: m r²/2 about the axis, m (3 r² + l²)/12 about any diameter through the centre.
pub fn solid_cylinder_inertia(mass: f64, radius: f64, length: f64, axis: &Vector3<f64>) -> Matrix3<f64> {
    let i_axis = mass * radius * radius / 2.0;
    let i_diam = mass * (3.0 * radius * radius + length * length) / 12.0;
    let a = axis.normalize();
    Matrix3::identity() * i_diam + a * a.transpose() * (i_axis - i_diam)
}
