//! `WrapSphere`: a sphere of radius `R` (m) about the surface frame's origin.
//!
//! The wrapped path lies in the plane through p1, p2 and the centre: two tangents from p1 and p2
//! and the great-circle arc between their tangent points r1, r2, of length `R·acos(r̂1·r̂2)`.
//! A segment wraps only if the straight line crosses the sphere between its ends. With a
//! quadrant, tangent points on the active side are chosen; when they lie on opposite sides of the
//! line, OpenSim takes the arc the other way round and gives it the length `−R·(2π − angle)`
//! (negative; reproduced as OpenSim computes it).

use std::f64::consts::PI;

use nalgebra::Vector3;

use super::{Outcome, Wrap, closest_point_on_line, dot, dsign, normalize_or_zero};
use crate::model::Quadrant;

/// Wraps `p1 → p2` (m, surface frame) over the sphere of `radius` (m).
pub fn wrap(radius: f64, quadrant: Quadrant, p1: &Vector3<f64>, p2: &Vector3<f64>) -> Outcome {
    let (axis, sign) = (quadrant.axis, quadrant.sign);
    let p1m = *p1;
    let p2m = *p2;
    if p1m.norm() < radius || p2m.norm() < radius {
        return Outcome::InsideRadius;
    }
    // Where the line p2 + l·(p1 − p2) meets the sphere: both crossings strictly between the ends.
    let ri = p1 - p2;
    let mp = -p2;
    let a = dot(&ri, &ri);
    let b = -2.0 * dot(&mp, &ri);
    let c = dot(&mp, &mp) - radius * radius;
    let disc = b * b - 4.0 * a * c;
    if disc < 0.0 {
        return Outcome::NoWrap;
    }
    let l1 = (-b + disc.sqrt()) / (2.0 * a);
    let l2 = (-b - disc.sqrt()) / (2.0 * a);
    if !(0.0 < l1 && l1 < 1.0 && 0.0 < l2 && l2 < 1.0) || l1 < l2 {
        return Outcome::NoWrap;
    }
    let (p1p2, _) = normalize_or_zero(&(p1 - p2));
    let (np2, _) = normalize_or_zero(&p2m);
    let hp2 = p1p2.cross(&np2);
    if hp2.norm() < 0.00001 {
        // The line passes through the centre: OpenSim reuses the previous call's tangent points,
        // which a stateless path has not got; the wrapping plane is undefined, so no wrap.
        return Outcome::NoWrap;
    }
    let (n, _) = normalize_or_zero(&hp2);
    let (r1a, r1b) = tangent_candidates(p1, &n, radius);
    let (r2a, r2b) = tangent_candidates(p2, &n, radius);
    let (r1am, _) = normalize_or_zero(&r1a);
    let (r1bm, _) = normalize_or_zero(&r1b);
    let (r2am, _) = normalize_or_zero(&r2a);
    let (r2bm, _) = normalize_or_zero(&r2b);
    let j1 = dot(&r1am, &r2am);
    let j2 = dot(&r1am, &r2bm);
    let j3 = dot(&r1bm, &r2am);
    let j4 = dot(&r1bm, &r2bm);
    // The closest pair.
    let (mut r1, mut r2) = if j1 > j2 && j1 > j3 && j1 > j4 {
        (r1a, r2a)
    } else if j2 > j3 && j2 > j4 {
        (r1a, r2b)
    } else if j3 > j4 {
        (r1b, r2a)
    } else {
        (r1b, r2b)
    };
    let mut mandatory = false;
    let mut far_side_wrap = false;
    if sign != 0 {
        let on = |v: f64| dsign(v) == sign;
        if on(p1[axis]) || on(p2[axis]) {
            let (mm, tt) = closest_point_on_line(&Vector3::zeros(), p1, &p1p2);
            // p1p2 points from p2 to p1.
            let tt = -tt;
            if mm.norm_squared() < radius * radius && tt > 0.0 && tt < 1.0 {
                mandatory = true;
            } else if dsign(p1[axis]) == dsign(p2[axis]) || on(mm[axis]) {
                return Outcome::NoWrap;
            }
        }
        if !on(p1[axis]) || !on(p2[axis]) {
            let mut wrap_axis = Vector3::zeros();
            wrap_axis[axis] = f64::from(sign);
            let (sum_musc, _) = normalize_or_zero(&(-p1 - p2));
            let (r11, r22);
            if dot(&r1am, &sum_musc) > dot(&r1bm, &sum_musc) {
                (r1, r11) = (r1a, r1b);
            } else {
                (r1, r11) = (r1b, r1a);
            }
            if dot(&r2am, &sum_musc) > dot(&r2bm, &sum_musc) {
                (r2, r22) = (r2a, r2b);
            } else {
                (r2, r22) = (r2b, r2a);
            }
            let (sum_musc, _) = normalize_or_zero(&((r1 - p1) + (r2 - p2)));
            if dot(&sum_musc, &wrap_axis) < 0.0 {
                (r1, r2) = (r11, r22);
            }
            let sum_musc = (r1 - p1) + (r2 - p2);
            let sum_r = r1 + r2;
            if dot(&sum_r, &sum_musc) < 0.0 {
                far_side_wrap = true;
            }
        }
    }
    let (r1n, _) = normalize_or_zero(&r1);
    let (r2n, _) = normalize_or_zero(&r2);
    let mut angle = dot(&r1n, &r2n).acos();
    if far_side_wrap {
        angle = -(2.0 * PI - angle);
    }
    let w = Wrap {
        r1,
        r2,
        length: radius * angle,
    };
    if mandatory {
        Outcome::Mandatory(w)
    } else {
        Outcome::Wrapped(w)
    }
}

/// The two tangent points of the lines from `p` touching the sphere in the plane of normal `n`
/// through the centre.
fn tangent_candidates(
    p: &Vector3<f64>,
    n: &Vector3<f64>,
    radius: f64,
) -> (Vector3<f64>, Vector3<f64>) {
    let (y, _) = normalize_or_zero(&(-p));
    let z = n.cross(&y);
    let dist = p.norm();
    let a1 = (radius / dist).asin();
    let (s, c) = a1.sin_cos();
    // Rows of R·Rx(±a1)ᵀ's second column: the direction of each tangent from p.
    let along = dist * c;
    (p + (y * c - z * s) * along, p + (y * c + z * s) * along)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two points on opposite sides, their segment passing the centre at h < R: two tangents
    /// and a great-circle arc, the planar construction of a cylinder's cross-section
    /// ([`super::super::planar_wrap_by_hand`]).
    #[test]
    fn great_circle_by_hand() {
        let r = 0.03;
        let (p1, p2, arc, tangent) = super::super::planar_wrap_by_hand(r, 0.12, 0.01);
        let w = Outcome::expect_wrap(wrap(r, Quadrant::ALL, &p1, &p2));
        assert!((w.length - arc).abs() < 1e-12, "{} vs {arc}", w.length);
        assert!(((w.r1 - p1).norm() - tangent).abs() < 1e-12);
        assert!((w.r1.norm() - r).abs() < 1e-12 && (w.r2.norm() - r).abs() < 1e-12);
        assert!(w.r1.z.abs() < 1e-12 && w.r1.y < 0.0);
        // Tilting the whole configuration about x changes nothing but the plane.
        let rot = nalgebra::Rotation3::from_axis_angle(&Vector3::x_axis(), 0.7);
        let w2 = Outcome::expect_wrap(wrap(r, Quadrant::ALL, &(rot * p1), &(rot * p2)));
        assert!((w2.length - w.length).abs() < 1e-12);
    }

    #[test]
    fn a_segment_that_misses_does_not_wrap() {
        let p1 = Vector3::new(-0.1, 0.05, 0.0);
        let p2 = Vector3::new(0.1, 0.05, 0.0);
        assert_eq!(wrap(0.03, Quadrant::ALL, &p1, &p2), Outcome::NoWrap);
        assert_eq!(
            wrap(0.03, Quadrant::ALL, &Vector3::new(0.0, 0.01, 0.0), &p2),
            Outcome::InsideRadius
        );
    }
}
