//! Static stability margin S_SM (thesis 8.1-8.2): the signed shortest distance from the ground
//! projection of the centre of gravity to the edges of the support polygon, the convex hull
//! of the feet in support (McGhee and Frank's static stability [84]). Positive inside (the
//! robot is statically stable), negative outside, zero on an edge. Lengths in metres; the
//! ground is the plane normal to gravity, taken as the world x-y plane (gravity along −z).
//!
//! [`robot_stability_margin`] projects the centre of mass of a [`RobotModel`] in a pose.

use nalgebra::{Isometry3, Point2, Point3, Vector2};

use crate::model::{ModelError, RobotModel};

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum StabilityError {
    #[error("no contact points: there is no support polygon")]
    NoContacts,
    #[error("contact point {index} is not finite")]
    NonFiniteContact { index: usize },
    #[error("centre of gravity ({0}, {1}) is not finite")]
    NonFiniteCog(f64, f64),
    #[error("{0}")]
    Model(#[from] ModelError),
}

/// Cross product z of (b − a) × (c − a): > 0 when a, b, c turn counter-clockwise.
fn cross(a: &Point2<f64>, b: &Point2<f64>, c: &Point2<f64>) -> f64 {
    (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x)
}

/// Distance from `p` to the segment [a, b] [m].
fn segment_distance(p: &Point2<f64>, a: &Point2<f64>, b: &Point2<f64>) -> f64 {
    let ab: Vector2<f64> = b - a;
    let len2 = ab.norm_squared();
    let t = if len2 > 0.0 { ((p - a).dot(&ab) / len2).clamp(0.0, 1.0) } else { 0.0 };
    (p - (a + ab * t)).norm()
}

/// The support polygon: convex hull of the contact points' ground projections, vertices
/// counter-clockwise, collinear points dropped (Andrew's monotone chain). It may degenerate to
/// a segment (2 vertices) or a point (1) when the contacts are collinear or coincide.
#[derive(Debug, Clone, PartialEq)]
pub struct SupportPolygon {
    vertices: Vec<Point2<f64>>,
}

impl SupportPolygon {
    /// Hull of contact points in the world frame [m] (their z is ignored: projection on the
    /// ground along gravity).
    pub fn from_contacts(contacts: &[Point3<f64>]) -> Result<Self, StabilityError> {
        let pts: Vec<Point2<f64>> = contacts.iter().map(|p| Point2::new(p.x, p.y)).collect();
        Self::from_ground_points(&pts)
    }

    /// Hull of points already on the ground plane [m].
    pub fn from_ground_points(points: &[Point2<f64>]) -> Result<Self, StabilityError> {
        if points.is_empty() {
            return Err(StabilityError::NoContacts);
        }
        if let Some(index) = points.iter().position(|p| !p.x.is_finite() || !p.y.is_finite()) {
            return Err(StabilityError::NonFiniteContact { index });
        }
        let mut pts = points.to_vec();
        pts.sort_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
        pts.dedup();
        if pts.len() < 3 {
            return Ok(SupportPolygon { vertices: pts });
        }
        let mut hull: Vec<Point2<f64>> = Vec::with_capacity(2 * pts.len());
        for pass in 0..2 {
            let start = hull.len();
            let iter: Box<dyn Iterator<Item = &Point2<f64>>> = if pass == 0 { Box::new(pts.iter()) } else { Box::new(pts.iter().rev()) };
            for p in iter {
                while hull.len() >= start + 2 && cross(&hull[hull.len() - 2], &hull[hull.len() - 1], p) <= 0.0 {
                    hull.pop();
                }
                hull.push(*p);
            }
            hull.pop(); // the last point starts the other chain
        }
        Ok(SupportPolygon { vertices: hull })
    }

    /// Vertices, counter-clockwise [m].
    pub fn vertices(&self) -> &[Point2<f64>] {
        &self.vertices
    }

    /// Area [m²] (0 for a segment or point).
    pub fn area(&self) -> f64 {
        let n = self.vertices.len();
        if n < 3 {
            return 0.0;
        }
        0.5 * (0..n)
            .map(|i| {
                let (a, b) = (&self.vertices[i], &self.vertices[(i + 1) % n]);
                a.x * b.y - b.x * a.y
            })
            .sum::<f64>()
    }

    /// Signed distance from a ground point to the polygon's boundary [m]: positive inside,
    /// negative outside. A degenerate polygon (segment, point) has no inside: the margin is
    /// minus the distance to it (0 on it), i.e. never positive.
    pub fn margin(&self, p: &Point2<f64>) -> Result<f64, StabilityError> {
        if !p.x.is_finite() || !p.y.is_finite() {
            return Err(StabilityError::NonFiniteCog(p.x, p.y));
        }
        let v = &self.vertices;
        let n = v.len();
        if n == 1 {
            return Ok(-(p - v[0]).norm());
        }
        if n == 2 {
            return Ok(-segment_distance(p, &v[0], &v[1]));
        }
        let edges = (0..n).map(|i| (&v[i], &v[(i + 1) % n]));
        let inside = edges.clone().all(|(a, b)| cross(a, b, p) >= 0.0);
        let d = edges.map(|(a, b)| segment_distance(p, a, b)).fold(f64::INFINITY, f64::min);
        Ok(if inside { d } else { -d })
    }
}

/// S_SM of the ground projection `cog` of the centre of gravity for contact points in the
/// world frame [m].
pub fn stability_margin(cog: &Point2<f64>, contacts: &[Point3<f64>]) -> Result<f64, StabilityError> {
    SupportPolygon::from_contacts(contacts)?.margin(cog)
}

/// S_SM of a robot: its centre of mass for joint values `q` ([`RobotModel::movable_joints`]
/// order, rad) with the root at `root_pose`, projected on the ground, against the support
/// polygon of `contacts` (world frame) [m].
pub fn robot_stability_margin(
    model: &RobotModel,
    q: &[f64],
    root_pose: &Isometry3<f64>,
    contacts: &[Point3<f64>],
) -> Result<f64, StabilityError> {
    let c = model.center_of_mass(q, root_pose)?;
    stability_margin(&Point2::new(c.x, c.y), contacts)
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng, rngs::StdRng};

    fn p2(x: f64, y: f64) -> Point2<f64> {
        Point2::new(x, y)
    }

    fn poly(pts: &[(f64, f64)]) -> SupportPolygon {
        SupportPolygon::from_ground_points(&pts.iter().map(|&(x, y)| p2(x, y)).collect::<Vec<_>>()).unwrap()
    }

    #[test]
    fn square_by_hand() {
        // Unordered corners plus interior and edge points: the hull is the square.
        let sq = poly(&[(1.0, 1.0), (-1.0, -1.0), (0.2, 0.1), (1.0, -1.0), (0.0, 1.0), (-1.0, 1.0)]);
        assert_eq!(sq.vertices().len(), 4);
        assert!((sq.area() - 4.0).abs() < 1e-15, "counter-clockwise: positive area");
        assert!((sq.margin(&p2(0.0, 0.0)).unwrap() - 1.0).abs() < 1e-15);
        assert!((sq.margin(&p2(0.5, 0.0)).unwrap() - 0.5).abs() < 1e-15);
        assert!((sq.margin(&p2(0.5, -0.9)).unwrap() - 0.1).abs() < 1e-15);
        assert!(sq.margin(&p2(1.0, 0.3)).unwrap().abs() < 1e-15);
        assert!((sq.margin(&p2(3.0, 0.0)).unwrap() + 2.0).abs() < 1e-15);
        assert!((sq.margin(&p2(2.0, 2.0)).unwrap() + 2f64.sqrt()).abs() < 1e-15);
    }

    #[test]
    fn triangle_incircle() {
        // 3-4-5 triangle: inradius = area / semi-perimeter = 6 / 6 = 1 at the incentre (1, 1).
        let t = poly(&[(0.0, 0.0), (4.0, 0.0), (0.0, 3.0)]);
        assert!((t.margin(&p2(1.0, 1.0)).unwrap() - 1.0).abs() < 1e-15);
        // Just outside the hypotenuse 3x + 4y = 12, along its normal by 0.25.
        let q = p2(1.6 + 0.25 * 0.6, 1.8 + 0.25 * 0.8);
        assert!((t.margin(&q).unwrap() + 0.25).abs() < 1e-14);
    }

    #[test]
    fn degenerate_supports_are_never_stable() {
        let seg = poly(&[(0.0, 0.0), (2.0, 0.0), (1.0, 0.0)]);
        assert_eq!(seg.vertices().len(), 2);
        assert_eq!(seg.margin(&p2(1.0, 0.0)).unwrap(), 0.0);
        assert!((seg.margin(&p2(1.0, 0.5)).unwrap() + 0.5).abs() < 1e-15);
        let pt = poly(&[(1.0, 1.0), (1.0, 1.0)]);
        assert!((pt.margin(&p2(1.0, 2.0)).unwrap() + 1.0).abs() < 1e-15);
        assert_eq!(SupportPolygon::from_ground_points(&[]).unwrap_err(), StabilityError::NoContacts);
        assert!(SupportPolygon::from_ground_points(&[p2(f64::NAN, 0.0)]).is_err());
        assert!(poly(&[(0.0, 0.0), (1.0, 0.0), (0.0, 1.0)]).margin(&p2(f64::NAN, 0.0)).is_err());
    }

    /// Second method for random polygons: the margin m of an inside point is the radius of the
    /// largest disc around it inside the hull. Points on a circle of radius 0.999 m are all
    /// inside (by the hull's half-planes, a separate test), and some on 1.001 m are not;
    /// outside points are at distance −m from the nearest of many boundary samples.
    #[test]
    fn margin_is_the_largest_inscribed_disc_for_random_hulls() {
        let mut rng = StdRng::seed_from_u64(5);
        let inside = |h: &SupportPolygon, p: &Point2<f64>| {
            let v = h.vertices();
            (0..v.len()).all(|i| cross(&v[i], &v[(i + 1) % v.len()], p) >= 0.0)
        };
        for _ in 0..200 {
            let pts: Vec<Point2<f64>> = (0..8).map(|_| p2(rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0))).collect();
            let h = SupportPolygon::from_ground_points(&pts).unwrap();
            // Every input point is inside the hull or on it.
            assert!(pts.iter().all(|p| h.margin(p).unwrap() >= -1e-12));
            let c = p2(rng.random_range(-1.2..1.2), rng.random_range(-1.2..1.2));
            let m = h.margin(&c).unwrap();
            if m > 1e-3 {
                let ring = |r: f64| {
                    (0..720).map(move |k| {
                        let a = k as f64 * std::f64::consts::TAU / 720.0;
                        p2(c.x + r * a.cos(), c.y + r * a.sin())
                    })
                };
                assert!(ring(0.999 * m).all(|p| inside(&h, &p)));
                assert!(ring(1.001 * m).any(|p| !inside(&h, &p)));
            } else if m < -1e-3 {
                let v = h.vertices();
                let mut best = f64::INFINITY;
                for i in 0..v.len() {
                    let (a, b) = (v[i], v[(i + 1) % v.len()]);
                    for k in 0..=2000 {
                        best = best.min((c - (a + (b - a) * (k as f64 / 2000.0))).norm());
                    }
                }
                assert!((best + m).abs() < 2e-3, "{best} vs {m}");
                assert!(!inside(&h, &c));
            }
        }
    }

    #[test]
    fn cricket_home_pose_is_stable_and_a_lifted_leg_costs_margin() {
        use crate::model::{Leg, RobotModel, default_urdf_path};
        let m = RobotModel::from_urdf_file(&default_urdf_path()).unwrap();
        let home = m.home_pose();
        let body = Isometry3::identity();
        let poses = m.link_poses(&home, &body).unwrap();
        let tip = |leg: Leg| Point3::from(poses[m.link_idx(&leg.link_name("sprocket")).unwrap()].translation.vector);
        let four: Vec<Point3<f64>> = Leg::ALL.iter().map(|&l| tip(l)).collect();
        let s4 = robot_stability_margin(&m, &home, &body, &four).unwrap();
        // Mirror-symmetric pose: CoM on the body axis, margin = half the tips' lateral spread.
        let half_width = four[0].y;
        assert!((s4 - half_width).abs() < 1e-12, "{s4} vs {half_width}");
        // Three tips (FL lifted): the margin is the CoM's distance to the FR-RL diagonal.
        let three = [tip(Leg::FR), tip(Leg::RL), tip(Leg::RR)];
        let s3 = robot_stability_margin(&m, &home, &body, &three).unwrap();
        let c = m.center_of_mass(&home, &body).unwrap();
        let (a, b) = (tip(Leg::FR), tip(Leg::RL));
        let line_dist = ((b - a).xy().perp(&(Point2::new(c.x, c.y) - a.xy()))).abs() / (b - a).xy().norm();
        assert!((s3.abs() - line_dist).abs() < 1e-12);
        assert!(s3.abs() < 1e-9, "CoM on the diagonal of a symmetric stance: {s3}");
        // Shift the body back (thesis 8.2, sub-phase 1a): the margin with FL lifted grows.
        let back = Isometry3::translation(-0.1, 0.0, 0.0);
        let s3b = robot_stability_margin(&m, &home, &back, &three).unwrap();
        assert!(s3b > 0.03, "{s3b}");
    }
}
