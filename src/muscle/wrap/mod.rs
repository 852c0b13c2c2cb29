//! Wrapping of one straight path segment over one surface, as OpenSim 4.6 computes it
//! (`WrapObject::wrapLine` of `WrapCylinder`, `WrapSphere`, `WrapEllipsoid`, `WrapTorus`), and the order in
//! which a path's wraps are applied ([`wrapped_path`], OpenSim's `GeometryPath::applyWrapObjects`).
//!
//! Everything here is in the surface's own frame (m): the cylinder's axis is its z axis, sphere and
//! ellipsoid are centred on its origin, the torus is about its z axis. A segment from `p1` to `p2` either does not touch the
//! surface, or is replaced by `p1 → r1`, a curve on the surface from `r1` to `r2` of length
//! [`Wrap::length`], and `r2 → p2`. The `quadrant` keeps the curve on one side (the half-space
//! `sign·x[axis] ≥ 0`).
//!
//! These are OpenSim's algorithms, heuristics included, so that lengths agree with OpenSim's to
//! round-off: the cylinder's tangent points are slid along the axis by a plane construction and,
//! when the path has several wraps, adjusted until the straight parts meet the spiral within
//! 0.1°; the ellipsoid's wrapping plane blends Frans' axial technique with a fan of 298
//! closest-point directions, its tangent points come from a damped Gauss–Newton iteration that
//! stops at a squared residual of 1e-8 (normalised units), and its curve is a polyline of 1 mm
//! chords in that plane; the sphere's far-side wrap has OpenSim's negative length. Such a length
//! is not stationary in the tangent points, so the virtual-work moment arm (tangent points fixed
//! on the surface) is not `−∂l/∂q`; the path module differentiates the length instead.

pub mod cylinder;
pub mod ellipsoid;
pub mod path;
pub mod sphere;
pub mod torus;

use nalgebra::{Matrix3, Vector3};

use crate::model::{Quadrant, WrapMethod, WrapShape};

pub use path::{Vertex, WrapInput, WrappedPath, wrapped_path};

/// Tangent points and curve length of a segment that wraps.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Wrap {
    /// Where the path meets the surface from `p1` (m, surface frame).
    pub r1: Vector3<f64>,
    /// Where it leaves the surface towards `p2` (m, surface frame).
    pub r2: Vector3<f64>,
    /// Length of the curve on the surface from `r1` to `r2` (m).
    pub length: f64,
}

/// What wrapping one segment gives (OpenSim's `WrapAction`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Outcome {
    /// The segment does not touch the surface.
    NoWrap,
    /// An end point is inside the surface: no wrap.
    InsideRadius,
    /// It wraps, but another segment of the path might wrap with a smaller length change.
    Wrapped(Wrap),
    /// It wraps and this segment must take the wrap (the straight segment crosses the surface).
    Mandatory(Wrap),
    /// Reported as wrapped with nothing to wrap (OpenSim's torus when its cylinder does not
    /// wrap): no tangent points, but "wrapped" for the wrap-order rule.
    Reported,
}

impl Outcome {
    /// OpenSim's `noWrap`.
    pub fn is_no_wrap(&self) -> bool {
        matches!(self, Outcome::NoWrap)
    }

    /// The wrap of a test case that must wrap (panics otherwise).
    #[cfg(test)]
    pub(crate) fn expect_wrap(self) -> Wrap {
        match self {
            Outcome::Wrapped(w) | Outcome::Mandatory(w) => w,
            o => panic!("expected a wrap, got {o:?}"),
        }
    }
}

/// The planar tangent construction the surface tests check against, by hand: from (−a, −h, 0) to
/// (a, −h, 0) (m) past a circle of radius `r` (m) about the origin in the xy plane, with h < r.
/// Each end is at d = √(a² + h²) from the centre, its tangent has length √(d² − r²) and touches at
/// acos(r/d) from the end's direction, and the arc on the −y side spans the angle between the two
/// end directions, π − 2·atan(h/a), less twice that. Returns the two ends, the arc length and
/// one tangent's length (m).
#[cfg(test)]
pub(crate) fn planar_wrap_by_hand(
    r: f64,
    a: f64,
    h: f64,
) -> (Vector3<f64>, Vector3<f64>, f64, f64) {
    let d = (a * a + h * h).sqrt();
    let arc = r * (std::f64::consts::PI - 2.0 * (h / a).atan() - 2.0 * (r / d).acos());
    (
        Vector3::new(-a, -h, 0.0),
        Vector3::new(a, -h, 0.0),
        arc,
        (d * d - r * r).sqrt(),
    )
}

/// Wraps the segment `p1 → p2` (m, surface frame) over `shape`. `single_wrap` is whether the path
/// has one wrap only (OpenSim then skips the cylinder's tangency refinement).
pub fn wrap_segment(
    shape: &WrapShape,
    quadrant: Quadrant,
    method: WrapMethod,
    single_wrap: bool,
    p1: &Vector3<f64>,
    p2: &Vector3<f64>,
) -> Outcome {
    match *shape {
        WrapShape::Cylinder { radius, length } => {
            cylinder::wrap(radius, length, quadrant, single_wrap, p1, p2)
        }
        WrapShape::Sphere { radius } => sphere::wrap(radius, quadrant, p1, p2),
        WrapShape::Ellipsoid { radii } => ellipsoid::wrap(&radii, quadrant, method, p1, p2),
        WrapShape::Torus { inner, outer } => {
            torus::wrap(inner, outer, quadrant, single_wrap, p1, p2)
        }
    }
}

// ---- the vector helpers the three algorithms share (OpenSim's WrapMath) ----

/// OpenSim's `DSIGN`: +1 for a ≥ 0, else −1.
fn dsign(a: f64) -> i32 {
    if a >= 0.0 { 1 } else { -1 }
}

/// `a·b` summed in index order, as SimTK sums it.
fn dot(a: &Vector3<f64>, b: &Vector3<f64>) -> f64 {
    a.x * b.x + a.y * b.y + a.z * b.z
}

/// The unit vector along `v` and `|v|`, or zero when `|v|` is below machine epsilon.
fn normalize_or_zero(v: &Vector3<f64>) -> (Vector3<f64>, f64) {
    let mag = dot(v, v).sqrt();
    if mag >= f64::EPSILON {
        (v * (1.0 / mag), mag)
    } else {
        (Vector3::zeros(), mag)
    }
}

/// The point of the line through `line_point` along `line` closest to `p`, and its parameter
/// along `line` (in units of `|line|`).
fn closest_point_on_line(
    p: &Vector3<f64>,
    line_point: &Vector3<f64>,
    line: &Vector3<f64>,
) -> (Vector3<f64>, f64) {
    let (v1, mag) = normalize_or_zero(&(p - line_point));
    let (v2, mag2) = normalize_or_zero(line);
    let t = dot(&v1, &v2) * mag;
    (line_point + v2 * t, t / mag2)
}

/// Squared distance of `p` from the line through `line_point` along `line`.
fn distance_squared_to_line(
    p: &Vector3<f64>,
    line_point: &Vector3<f64>,
    line: &Vector3<f64>,
) -> f64 {
    let d = line_point - p;
    let n = line / dot(line, line).sqrt();
    let e = d - n * dot(&d, &n);
    dot(&e, &e)
}

/// The closest points of the lines `p1 → p2` and `p3 → p4`, and their parameters along each
/// (0 at the first point, 1 at the second); NaN for parallel lines.
fn intersect_lines(
    p1: &Vector3<f64>,
    p2: &Vector3<f64>,
    p3: &Vector3<f64>,
    p4: &Vector3<f64>,
) -> (Vector3<f64>, f64, Vector3<f64>, f64) {
    let (vec1, mag1) = normalize_or_zero(&(p2 - p1));
    let (vec2, mag2) = normalize_or_zero(&(p4 - p3));
    let cross = vec1.cross(&vec2);
    let denom = dot(&cross, &cross);
    if denom.abs() <= ROUNDOFF_ERROR {
        let nan = Vector3::repeat(f64::NAN);
        return (nan, f64::NAN, nan, f64::NAN);
    }
    let d = p3 - p1;
    let t = Matrix3::from_rows(&[d.transpose(), vec1.transpose(), cross.transpose()]).determinant()
        / denom;
    let int2 = p3 + vec2 * t;
    let s = Matrix3::from_rows(&[d.transpose(), vec2.transpose(), cross.transpose()]).determinant()
        / denom;
    let int1 = p1 + vec1 * s;
    (int1, s / mag1, int2, t / mag2)
}

/// Where the segment `a → b` crosses the plane `n·x + d = 0` (ends included within 1e-5), if
/// it does.
fn intersect_segment_plane(
    a: &Vector3<f64>,
    b: &Vector3<f64>,
    n: &Vector3<f64>,
    d: f64,
) -> Option<Vector3<f64>> {
    const LINE_EPSILON: f64 = 0.00001;
    let v = b - a;
    let along = dot(&v, n);
    if along.abs() < LINE_EPSILON {
        return None;
    }
    let t = (-d - n[0] * a[0] - n[1] * a[1] - n[2] * a[2]) / along;
    if !(-LINE_EPSILON..=1.0 + LINE_EPSILON).contains(&t) {
        return None;
    }
    Some(a + v * t)
}

/// OpenSim's `ROUNDOFF_ERROR`, the tolerance of its `EQUAL_WITHIN_ERROR`.
const ROUNDOFF_ERROR: f64 = 0.0000000000002;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lines_meet_where_they_cross() {
        let (a, s, b, t) = intersect_lines(
            &Vector3::new(-1.0, 0.0, 0.0),
            &Vector3::new(1.0, 0.0, 0.0),
            &Vector3::new(0.0, -2.0, 1.0),
            &Vector3::new(0.0, 2.0, 1.0),
        );
        assert!((a - Vector3::zeros()).norm() < 1e-15 && (s - 0.5).abs() < 1e-15);
        assert!((b - Vector3::new(0.0, 0.0, 1.0)).norm() < 1e-15 && (t - 0.5).abs() < 1e-15);
        assert!(
            distance_squared_to_line(
                &Vector3::new(3.0, 4.0, 7.0),
                &Vector3::zeros(),
                &Vector3::z()
            ) == 25.0
        );
    }
}
