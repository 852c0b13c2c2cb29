//! `WrapCylinder`: a circular cylinder of radius `R` (m) along the surface frame's z axis, centred
//! on its origin, of length `L` (m) (the path wraps only if a tangent point lies within ±L/2).
//!
//! The path leaves the straight line at the tangent points r1, r2 of the planes through p1 and
//! p2 that touch the cylinder, and follows a helix between them: with θ the angle between r1 and
//! r2 about the axis and z the axial distance, its length is √((R·θ)² + z²). Seen along the axis,
//! the tangent points are exact; their axial positions come from OpenSim's construction (the
//! plane through p1, p2 and the "apex" where the segment passes the axis), and, when the path has
//! more than one wrap, are refined until each straight part meets the helix within 0.1°.

use std::f64::consts::PI;

use nalgebra::Vector3;

use super::{
    Outcome, Wrap, closest_point_on_line, distance_squared_to_line, dot, dsign, intersect_lines,
    intersect_segment_plane, normalize_or_zero,
};
use crate::model::Quadrant;

/// A point of the axis, and its direction (OpenSim's `p0`, `dn`).
const AXIS_POINT: Vector3<f64> = Vector3::new(0.0, 0.0, -1.0);
const AXIS: Vector3<f64> = Vector3::new(0.0, 0.0, 1.0);
/// Refinements of the tangent points at most.
const MAX_ITERATIONS: usize = 100;
/// Angle within which a straight part must meet the helix (rad), 0.1°.
const TANGENCY_THRESHOLD: f64 = 0.1 * PI / 180.0;

/// Wraps `p1 → p2` (m, surface frame) over the cylinder of `radius` and `length` (m).
pub fn wrap(
    radius: f64,
    length: f64,
    quadrant: Quadrant,
    single_wrap: bool,
    p1: &Vector3<f64>,
    p2: &Vector3<f64>,
) -> Outcome {
    let r_squared = radius * radius;
    let (axis, sign) = (quadrant.axis, quadrant.sign);
    let constrained = sign != 0;
    if distance_squared_to_line(p1, &AXIS_POINT, &AXIS) < r_squared
        || distance_squared_to_line(p2, &AXIS_POINT, &AXIS) < r_squared
    {
        return Outcome::InsideRadius;
    }
    // Where the segment passes closest to the cylinder's axis (between its ends).
    let half = 0.5 * length;
    let (near12, t12, near00, _) = intersect_lines(
        p1,
        p2,
        &Vector3::new(0.0, 0.0, -half),
        &Vector3::new(0.0, 0.0, half),
    );
    let crosses = (near12 - near00).norm_squared() < r_squared && t12 > 0.0 && t12 < 1.0;
    let mut mandatory = false;
    if !constrained {
        if crosses {
            mandatory = true;
        } else {
            return Outcome::NoWrap;
        }
    }
    let (p11, _) = closest_point_on_line(p1, &AXIS_POINT, &AXIS);
    let (p22, _) = closest_point_on_line(p2, &AXIS_POINT, &AXIS);
    let (r1a, r1b, p11_dist) = tangent_candidates(p1, &p11, radius);
    let (r2a, r2b, p22_dist) = tangent_candidates(p2, &p22, radius);

    let (mut r1, mut r2);
    let mut far_side_wrap = false;
    let mut long_wrap = false;
    if constrained {
        let on = |v: f64| dsign(v) == sign;
        if on(p1[axis]) || on(p2[axis]) {
            if crosses {
                mandatory = true;
            } else if dsign(p1[axis]) == dsign(p2[axis]) || on(near12[axis]) {
                return Outcome::NoWrap;
            }
        }
        let (r1am, r1bm, r2am, r2bm) = (r1a - p11, r1b - p11, r2a - p22, r2b - p22);
        let alpha = (dot(&r1am, &r2bm) / (r1am.norm() * r2bm.norm())).acos();
        let beta = (dot(&r1bm, &r2am) / (r1bm.norm() * r2am.norm())).acos();
        // Take the tangent points on the active side; if r1a and r1b agree, r2a decides.
        let b_a = |far_if_alpha_larger: bool| (r1b, r2a, (alpha > beta) != far_if_alpha_larger);
        let a_b = |far_if_alpha_larger: bool| (r1a, r2b, (alpha > beta) == far_if_alpha_larger);
        let chosen = match (on(r1a[axis]), on(r1b[axis])) {
            (true, true) => {
                if on(r2a[axis]) {
                    b_a(true)
                } else {
                    a_b(true)
                }
            }
            (true, false) => a_b(true),
            (false, true) => b_a(true),
            (false, false) => {
                if on(r2a[axis]) {
                    b_a(true)
                } else if on(r2b[axis]) {
                    a_b(true)
                } else if alpha > beta {
                    (r1a, r2b, true)
                } else {
                    (r1b, r2a, true)
                }
            }
        };
        (r1, r2, far_side_wrap) = chosen;
        let sum_musc = (r1 - p1) + (r2 - p2);
        let sum_r = (r1 - p11) + (r2 - p22);
        if dot(&sum_r, &sum_musc) < 0.0 {
            long_wrap = true;
        }
    } else {
        let (r1am, _) = normalize_or_zero(&(r1a - p11));
        let (r1bm, _) = normalize_or_zero(&(r1b - p11));
        let (r2am, _) = normalize_or_zero(&(r2a - p22));
        let (r2bm, _) = normalize_or_zero(&(r2b - p22));
        let d1 = dot(&r1am, &r2am);
        let d2 = dot(&r1am, &r2bm);
        let d3 = dot(&r1bm, &r2am);
        let d4 = dot(&r1bm, &r2bm);
        (r1, r2) = if d1 > d2 && d1 > d3 && d1 > d4 {
            (r1a, r2a)
        } else if d2 > d3 && d2 > d4 {
            (r1a, r2b)
        } else if d3 > d4 {
            (r1b, r2a)
        } else {
            (r1b, r2b)
        };
    }

    // The apex: where the wrapped path crosses the bisector of r1 and r2, on the cylinder.
    let t = p11_dist / (p11_dist + p22_dist);
    let mpt = p1 + (p2 - p1) * t;
    let (axis_point, _) = closest_point_on_line(&mpt, &AXIS_POINT, &AXIS);
    let (l1, _) = normalize_or_zero(&(p1 - axis_point));
    let (l2, _) = normalize_or_zero(&(p2 - axis_point));
    let (plane_normal, _) = normalize_or_zero(&l1.cross(&l2));
    let (vert1, _) = normalize_or_zero(&AXIS.cross(&plane_normal));
    let (vert2, _) = normalize_or_zero(&plane_normal.cross(&AXIS));
    let apex1 = axis_point + vert1 * radius;
    let apex2 = axis_point + vert2 * radius;
    let nearer1 = (mpt - apex1).norm_squared() < (mpt - apex2).norm_squared();
    let apex = if nearer1 != far_side_wrap {
        apex1
    } else {
        apex2
    };

    // Slide r1 and r2 along the axis to the plane through p1, p2 and the apex.
    let (uu, _) = normalize_or_zero(&(p1 - apex));
    let (vv, _) = normalize_or_zero(&(p2 - apex));
    let (plane_normal, _) = normalize_or_zero(&uu.cross(&vv));
    let d = -p1[0] * plane_normal[0] - p1[1] * plane_normal[1] - p1[2] * plane_normal[2];
    let slide = |r: &Vector3<f64>| {
        intersect_segment_plane(&(r - AXIS * 10.0), &(r + AXIS * 10.0), &plane_normal, d)
    };
    let (r1p, r2p) = (slide(&r1), slide(&r2));
    if let Some(r1p) = r1p {
        let (r1a, _) = closest_point_on_line(&r1p, &p11, &p22);
        if (r1a - p22).norm_squared() < (p11 - p22).norm_squared() {
            r1 = r1p;
        }
    }
    if let Some(r2p) = r2p {
        let (r2a, _) = closest_point_on_line(&r2p, &p11, &p22);
        if (r2a - p11).norm_squared() < (p22 - p11).norm_squared() {
            r2 = r2p;
        }
    }
    // Both tangent points beyond the cylinder's ends: no wrap.
    let beyond = |r: &Vector3<f64>| r[2] < -half || r[2] > half;
    if beyond(&r1) && beyond(&r2) {
        return Outcome::NoWrap;
    }
    let length = spiral(radius, p1, p2, long_wrap, single_wrap, &mut r1, &mut r2);
    let w = Wrap { r1, r2, length };
    if mandatory {
        Outcome::Mandatory(w)
    } else {
        Outcome::Wrapped(w)
    }
}

/// The two tangent points, seen along the axis, of the lines from `p` touching the cylinder
/// (`axis_point` is p's foot on the axis), and p's distance from the axis.
fn tangent_candidates(
    p: &Vector3<f64>,
    axis_point: &Vector3<f64>,
    radius: f64,
) -> (Vector3<f64>, Vector3<f64>, f64) {
    let (vv, dist) = normalize_or_zero(&(p - axis_point));
    let sin_theta = radius / dist;
    let along = radius * sin_theta;
    let foot = axis_point + vv * along;
    let across = (radius * radius - along * along).sqrt();
    let uu = AXIS.cross(&vv);
    (foot + uu * across, foot - uu * across, dist)
}

/// Length (m) of the helix from `r1` to `r2` (the long way round if `far_side`); with several
/// wraps on the path, first slides r1 and r2 until the straight parts from p1 and p2 meet it
/// within [`TANGENCY_THRESHOLD`] (OpenSim samples the helix every 2 mm and tests its first chord).
fn spiral(
    radius: f64,
    p1: &Vector3<f64>,
    p2: &Vector3<f64>,
    far_side: bool,
    single_wrap: bool,
    r1: &mut Vector3<f64>,
    r2: &mut Vector3<f64>,
) -> f64 {
    let sense = if far_side { -1.0 } else { 1.0 };
    let mut iterations = 0;
    loop {
        let (r1a, _) = closest_point_on_line(r1, &AXIS_POINT, &AXIS);
        let (r2a, _) = closest_point_on_line(r2, &AXIS_POINT, &AXIS);
        let axial = dot(&(r2a - r1a), &AXIS);
        let uu = *r1 - r1a;
        let vv = *r2 - r2a;
        let mut theta = dot(&uu.cross(&vv), &AXIS).atan2(dot(&uu, &vv));
        if far_side {
            theta = 2.0 * PI - theta;
        }
        let x = radius * theta;
        let length = (x * x + axial * axial).sqrt();
        if single_wrap {
            return length;
        }
        let segments = ((length / 0.002) as i64).max(1);
        if segments < 2 || iterations >= MAX_ITERATIONS {
            return length;
        }
        // The point of the helix at fraction t from r1 (r1 as it is when it is called).
        let at = |r1: &Vector3<f64>, t: f64| {
            let (s, c) = (sense * t * theta).sin_cos();
            Vector3::new(c * r1.x - s * r1.y, s * r1.x + c * r1.y, r1.z) + AXIS * (t * axial)
        };
        let t = 1.0 / segments as f64;
        let w1 = at(r1, t);
        let moved1 = adjust_tangent_point(p1, r1, &w1);
        let w2 = at(r1, 1.0 - t);
        let moved2 = adjust_tangent_point(p2, r2, &w2);
        if !(moved1 || moved2) {
            return length;
        }
        iterations += 1;
    }
}

/// Slides `r` along the axis if the line from `p` to `r` and the chord from `r` to `w` make
/// angles with the axis that differ by more than the threshold; whether it moved.
fn adjust_tangent_point(p: &Vector3<f64>, r: &mut Vector3<f64>, w: &Vector3<f64>) -> bool {
    let (pr, _) = normalize_or_zero(&(*r - p));
    let (rw, _) = normalize_or_zero(&(w - *r));
    let alpha = dot(&pr, &AXIS).acos();
    let omega = dot(&rw, &AXIS).acos();
    if (alpha - omega).abs() > TANGENCY_THRESHOLD {
        let (pa, _) = closest_point_on_line(p, r, &AXIS);
        let (wa, _) = closest_point_on_line(w, r, &AXIS);
        let (_, _, meet, _) = intersect_lines(p, w, &pa, &wa);
        *r += (meet - *r) * 1.5;
        true
    } else {
        false
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Across the cylinder at right angles to its axis: the planar tangent construction
    /// ([`super::super::planar_wrap_by_hand`]).
    #[test]
    fn planar_wrap_matches_the_tangent_construction() {
        let r = 0.02;
        let (a, h) = (0.1, 0.005);
        let (p1, p2, arc, tangent) = super::super::planar_wrap_by_hand(r, a, h);
        let d = (a * a + h * h).sqrt();
        let o = wrap(r, 0.5, Quadrant::ALL, true, &p1, &p2);
        assert!(matches!(o, Outcome::Mandatory(_)), "{o:?}");
        let w = Outcome::expect_wrap(o);
        let straight = 2.0 * tangent;
        let total = (w.r1 - p1).norm() + w.length + (p2 - w.r2).norm();
        assert!((w.length - arc).abs() < 1e-12, "{} vs {arc}", w.length);
        assert!((total - (straight + arc)).abs() < 1e-12);
        assert!((w.r1.xy().norm() - r).abs() < 1e-12 && w.r1.z.abs() < 1e-12);
        assert!(w.r1.y < 0.0 && w.r2.y < 0.0);
        // Constrained to +y, the path goes round the far side.
        let q = Quadrant { axis: 1, sign: 1 };
        let w = Outcome::expect_wrap(wrap(r, 0.5, q, true, &p1, &p2));
        assert!(w.r1.y > 0.0 && w.r2.y > 0.0);
        let long = r * (PI + 2.0 * (h / a).atan() - 2.0 * (r / d).acos());
        assert!((w.length - long).abs() < 1e-12, "{} vs {long}", w.length);
    }

    /// Along a helix: ends at different heights; the wrapped length is the unrolled right
    /// triangle √((R·θ)² + Δz²) plus the two tangents, which the tangency refinement (several
    /// wraps) leaves unchanged to within its 0.1° tolerance.
    #[test]
    fn helical_wrap_is_the_unrolled_triangle() {
        let r = 0.02;
        let p1 = Vector3::new(-0.1, -0.005, -0.03);
        let p2 = Vector3::new(0.1, -0.005, 0.03);
        for single in [true, false] {
            let w = Outcome::expect_wrap(wrap(r, 0.5, Quadrant::ALL, single, &p1, &p2));
            let theta = (w.r1.xy().angle(&w.r2.xy())).abs();
            let by_hand = ((r * theta).powi(2) + (w.r2.z - w.r1.z).powi(2)).sqrt();
            assert!((w.length - by_hand).abs() < 1e-12);
            assert!((w.r1.xy().norm() - r).abs() < 1e-9 && (w.r2.xy().norm() - r).abs() < 1e-9);
        }
    }

    #[test]
    fn a_segment_that_misses_or_starts_inside_does_not_wrap() {
        let q = Quadrant::ALL;
        let p1 = Vector3::new(-0.1, 0.05, 0.0);
        let p2 = Vector3::new(0.1, 0.05, 0.0);
        assert_eq!(wrap(0.02, 0.5, q, true, &p1, &p2), Outcome::NoWrap);
        let inside = Vector3::new(0.0, 0.01, 0.3);
        assert_eq!(
            wrap(0.02, 0.5, q, true, &inside, &p2),
            Outcome::InsideRadius
        );
        // Beyond the cylinder's ends.
        let (a, b) = (
            Vector3::new(-0.1, -0.001, 0.4),
            Vector3::new(0.1, -0.001, 0.4),
        );
        assert_eq!(wrap(0.02, 0.5, q, true, &a, &b), Outcome::NoWrap);
    }
}
