//! The step of the climbing gaits (thesis 8.2): flat ground z = 0 before a riser at x = R,
//! a flat top at z = h beyond it (world frame, x along the path, z up) [m].

use super::GaitError;

/// A step across the path.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Step {
    /// Height of the top above the ground [m], > 0.
    pub height_m: f64,
    /// World x of the riser [m].
    pub riser_x_m: f64,
}

impl Step {
    pub fn new(height_m: f64, riser_x_m: f64) -> Result<Self, GaitError> {
        if !(height_m.is_finite() && height_m > 0.0) {
            return Err(GaitError::BadStep(format!("step height must be a positive finite number of metres, got {height_m}")));
        }
        if !riser_x_m.is_finite() {
            return Err(GaitError::BadStep(format!("riser position must be finite, got {riser_x_m}")));
        }
        Ok(Step { height_m, riser_x_m })
    }

    /// Ground height under x [m].
    pub fn ground_z(&self, x: f64) -> f64 {
        if x >= self.riser_x_m { self.height_m } else { 0.0 }
    }

    /// Signed distance [m] from a point (x, z) to the terrain solid (the ground half-space
    /// z ≤ 0 and the block x ≥ R, z ≤ h), negative inside. A circle of radius r centred
    /// there is clear by `distance − r`.
    pub fn distance(&self, x: f64, z: f64) -> f64 {
        let (r, h) = (self.riser_x_m, self.height_m);
        let to_block = if x >= r {
            if z >= h { z - h } else { -(h - z).min(x - r) }
        } else if z <= h {
            r - x
        } else {
            ((r - x).powi(2) + (z - h).powi(2)).sqrt()
        };
        to_block.min(z)
    }

    /// Outward unit normal of the terrain surface nearest the point (x, z) [m] (world x,
    /// y, z; the gradient of [`Self::distance`]), and whether that surface is the step's
    /// (riser, edge or top) rather than the floor's.
    pub fn normal(&self, x: f64, z: f64) -> (nalgebra::Vector3<f64>, bool) {
        use nalgebra::Vector3;
        let (r, h) = (self.riser_x_m, self.height_m);
        let (to_block, n) = if x >= r {
            if z >= h {
                (z - h, Vector3::z())
            } else if h - z <= x - r {
                (-(h - z), Vector3::z())
            } else {
                (-(x - r), -Vector3::x())
            }
        } else if z <= h {
            (r - x, -Vector3::x())
        } else {
            let d = ((r - x).powi(2) + (z - h).powi(2)).sqrt();
            (d, Vector3::new(x - r, 0.0, z - h) / d)
        };
        if z < to_block { (Vector3::z(), false) } else { (n, true) }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distances_to_ground_riser_edge_and_top() {
        let s = Step::new(0.2, 1.0).unwrap();
        assert!((s.distance(0.0, 0.3) - 0.3).abs() < 1e-12); // above ground, far from the step
        assert!((s.distance(0.9, 0.15) - 0.1).abs() < 1e-12); // in front of the riser
        assert!((s.distance(0.97, 0.24) - 0.05).abs() < 1e-12); // near the edge: 3-4-5
        assert!((s.distance(1.5, 0.25) - 0.05).abs() < 1e-12); // above the top
        assert!(s.distance(1.1, 0.1) < 0.0); // inside the block
        assert!(s.distance(0.5, -0.01) < 0.0); // below the ground
        assert_eq!(s.ground_z(0.99), 0.0);
        assert_eq!(s.ground_z(1.0), 0.2);
        assert!(Step::new(0.0, 1.0).is_err() && Step::new(f64::NAN, 1.0).is_err());
    }

    #[test]
    fn normals_are_the_distances_gradient() {
        // Second method: central differences of `distance`, at points near each surface.
        let s = Step::new(0.2, 1.0).unwrap();
        for (x, z, on_step) in [
            (0.0, 0.05, false),
            (0.95, 0.1, true),
            (0.97, 0.24, true),
            (1.5, 0.25, true),
            (0.5, 0.01, false),
            // Inside the block (a roller pressed in): nearer the top, nearer the riser.
            (1.05, 0.19, true),
            (1.01, 0.1, true),
        ] {
            let (n, step) = s.normal(x, z);
            let e = 1e-7;
            let gx = (s.distance(x + e, z) - s.distance(x - e, z)) / (2.0 * e);
            let gz = (s.distance(x, z + e) - s.distance(x, z - e)) / (2.0 * e);
            assert!((n.x - gx).abs() < 1e-6 && (n.z - gz).abs() < 1e-6 && n.y == 0.0, "({x}, {z}): {n} vs ({gx}, {gz})");
            assert_eq!(step, on_step, "({x}, {z})");
        }
    }
}
