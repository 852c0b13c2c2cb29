//! `WrapEllipsoid`: the ellipsoid (x/a)² + (y/b)² + (z/c)² = 1 about the surface frame's origin,
//! semi-axes a, b, c (m).
//!
//! OpenSim's construction (Peter Loan's, after SIMM), all in coordinates scaled by
//! 3/(a + b + c) so that they are near 1:
//! 1. The segment wraps only if its line crosses the ellipsoid twice between its ends.
//! 2. A wrapping plane through p1 and p2 is chosen by a point c1 on the surface: with the
//!    `hybrid` method, Frans' technique (c1 the surface point closest to where the segment crosses
//!    the coordinate plane most nearly normal to it) blended with the fan technique (the mean
//!    direction from 298 points of the chord to their closest surface points); with `midpoint`,
//!    the surface point closest to the chord's midpoint. A quadrant reflects c1 to its side.
//! 3. The tangent points r1, r2 in that plane are found by a damped Gauss–Newton iteration on
//!    four residuals (in the plane, on the surface, tangent), stopped when their squared sum is
//!    below 1e-8.
//! 4. The curve from r1 to r2 is the plane's section of the ellipsoid, sampled as a polyline of
//!    ⌊|r1 − r2|/1 mm⌋ chords (at most 499) by rays from a point of the plane; its length is the
//!    polyline's. If the quadrant is active and the short way runs back towards p1 or p2, the
//!    long way round is taken.
//!
//! The closest-point routines are Eberly's (Graphics Gems IV) with OpenSim's special cases near
//! the coordinate planes.

use std::f64::consts::PI;

use nalgebra::{Matrix4, Vector3, Vector4};

use super::{Outcome, ROUNDOFF_ERROR, Wrap, dot, dsign, normalize_or_zero};
use crate::model::{Quadrant, WrapMethod};

const TINY: f64 = 0.00000001;
/// Below this alignment of the segment with a coordinate axis only the fan is used…
const MU_BLEND_MIN: f64 = 0.7073;
/// …above this only Frans' technique.
const MU_BLEND_MAX: f64 = 0.9;
const NUM_FAN_SAMPLES: usize = 300;
const SV_BOUNDARY_BLEND: f64 = 0.3;

fn sqr(x: f64) -> f64 {
    x * x
}

fn equal_within_error(a: f64, b: f64) -> bool {
    (a - b).abs() <= ROUNDOFF_ERROR
}

/// Wraps `p1 → p2` (m, surface frame) over the ellipsoid of semi-axes `radii` (m).
pub fn wrap(
    radii: &Vector3<f64>,
    quadrant: Quadrant,
    method: WrapMethod,
    point1: &Vector3<f64>,
    point2: &Vector3<f64>,
) -> Outcome {
    let (axis, sign) = (quadrant.axis, quadrant.sign);
    let factor = 3.0 / (radii[0] + radii[1] + radii[2]);
    let p1 = point1 * factor;
    let p2 = point2 * factor;
    let m = Vector3::zeros();
    let a = radii * factor;
    let e = Ellipsoid { a, dims: *radii };
    let mut p1e = -1.0;
    let mut p2e = -1.0;
    for i in 0..3 {
        p1e += sqr((p1[i] - m[i]) / a[i]);
        p2e += sqr((p2[i] - m[i]) / a[i]);
    }
    if p1e < -0.0001 || p2e < -0.0001 {
        return Outcome::InsideRadius;
    }
    let p1p2 = p1 - p2;
    let (p1m, _) = normalize_or_zero(&(p1 - m));
    let (p2m, _) = normalize_or_zero(&(p2 - m));
    let ppm = dot(&p1m, &p2m) - 1.0;
    if ppm.abs() < 0.0001 {
        return Outcome::NoWrap;
    }
    // Does the line through p1 and p2 cross the ellipsoid (twice, between the ends)?
    let f1 = p1p2.component_div(&a);
    let f2 = (p2 - m).component_div(&a);
    let aa = dot(&f1, &f1);
    let bb = 2.0 * dot(&f1, &f2);
    let cc = dot(&f2, &f2) - 1.0;
    let disc = sqr(bb) - 4.0 * aa * cc;
    if disc < 0.0 {
        return Outcome::NoWrap;
    }
    let l1 = (-bb + disc.sqrt()) / (2.0 * aa);
    let l2 = (-bb - disc.sqrt()) / (2.0 * aa);
    if !(0.0 < l1 && l1 < 1.0 && 0.0 < l2 && l2 < 1.0) {
        return Outcome::NoWrap;
    }
    let mut r1 = p2 + p1p2 * l1;
    let mut r2 = p2 + p1p2 * l2;

    // ---- the wrapping plane, through p1, p2 and c1 ----
    let r1r2 = r2 - r1;
    let (mut mu, _) = normalize_or_zero(&p1p2);
    let mut t = Vector3::zeros();
    let mut t_sv = [Vector3::zeros(); 3];
    let mut t_c1 = [Vector3::zeros(); 3];
    for i in 0..3 {
        mu[i] = mu[i].abs();
        t[i] = (m[i] - r1[i]) / r1r2[i];
        t_sv[i] = r1 + r1r2 * t[i];
        e.closest_point(&t_sv[i], &mut t_c1[i], Some(i));
    }
    let mut best = 0;
    for i in 1..3 {
        if mu[i] > mu[best] {
            best = i;
        }
    }
    let mut c1 = Vector3::repeat(f64::NAN);
    let mut sv = Vector3::repeat(f64::NAN);
    let mut fan_weight = f64::NEG_INFINITY;
    match method {
        WrapMethod::Hybrid => {
            if mu[best] > MU_BLEND_MIN {
                // Fade Frans' result out where its crossing nears or leaves the chord's ends.
                let tb = t[best];
                let s = if !(0.0..=1.0).contains(&tb) {
                    0.0
                } else if tb < SV_BOUNDARY_BLEND {
                    tb / SV_BOUNDARY_BLEND
                } else if tb > 1.0 - SV_BOUNDARY_BLEND {
                    (1.0 - tb) / SV_BOUNDARY_BLEND
                } else {
                    1.0
                };
                if s < 1.0 {
                    mu[best] = MU_BLEND_MIN + s * (mu[best] - MU_BLEND_MIN);
                }
            }
            if mu[best] > MU_BLEND_MIN {
                c1 = t_c1[best];
                sv = t_sv[best];
            }
            if mu[best] < MU_BLEND_MAX {
                // The fan: the mean direction from points of the chord to the surface.
                let mut v_sum = Vector3::zeros();
                t_sv[2] = r1 + r1r2 * 0.5;
                for i in 1..NUM_FAN_SAMPLES - 1 {
                    let tt = i as f64 / NUM_FAN_SAMPLES as f64;
                    t_sv[0] = r1 + r1r2 * tt;
                    e.closest_point(&t_sv[0], &mut t_c1[0], None);
                    let (v, _) = normalize_or_zero(&(t_c1[0] - t_sv[0]));
                    v_sum += v;
                }
                let (v_sum, _) = normalize_or_zero(&v_sum);
                t_c1[0] = t_sv[2] + v_sum;
                if mu[best] <= MU_BLEND_MIN {
                    e.closest_point(&t_c1[0], &mut c1, None);
                    sv = t_sv[2];
                    fan_weight = 1.0;
                } else {
                    let tt = (mu[best] - MU_BLEND_MIN) / (MU_BLEND_MAX - MU_BLEND_MIN);
                    let one_minus_t = 1.0 - tt;
                    let fan = t_c1[0];
                    e.closest_point(&fan, &mut t_c1[1], None);
                    for i in 0..3 {
                        t_c1[2][i] = tt * c1[i] + one_minus_t * t_c1[1][i];
                        sv[i] = tt * sv[i] + one_minus_t * t_sv[2][i];
                    }
                    e.closest_point(&t_c1[2], &mut c1, None);
                    fan_weight = one_minus_t;
                }
            }
        }
        WrapMethod::Midpoint => {
            sv = r1 + (r2 - r1) * 0.5;
            e.closest_point(&sv, &mut c1, None);
        }
    }
    let _ = sv;
    r1 = c1;
    r2 = c1;
    if sign != 0 && dsign(c1[axis] - m[axis]) != sign {
        // c1 on the inactive side: reflect it, and move it back towards the boundary by the
        // fan's weight. (OpenSim's test of an unset fan weight compares −∞ with −∞ within a
        // tolerance, which never holds, so an unset weight stays −∞ and nothing moves.)
        let orig = c1;
        c1[axis] = -c1[axis];
        r1 = c1;
        r2 = c1;
        let fan_weight = fan_weight.min(1.0);
        if fan_weight > 0.0 {
            let bisection = (orig[axis] + c1[axis]) / 2.0;
            c1[axis] += fan_weight * (bisection - c1[axis]);
            let tc1 = c1;
            e.closest_point(&tc1, &mut c1, None);
        }
    }
    let p1c1 = p1 - c1;
    let (vs, _) = normalize_or_zero(&p1p2.cross(&p1c1));
    let vs4 = -dot(&vs, &c1);
    tangent_point(p1e, &mut r1, &p1, &m, &a, &vs, vs4);
    tangent_point(p2e, &mut r2, &p2, &m, &a, &vs, vs4);

    // ---- the curve from r1 to r2 ----
    let mut far_side_wrap = false;
    let mut curve = section_curve(&r1, &r2, &m, &a, &vs, vs4, far_side_wrap, factor);
    if sign != 0
        && curve.n_points > 2
        && let (Some(w1), Some(w2)) = (curve.first_interior, curve.last_interior)
    {
        // Wrong way round if the first or last chord turns back towards p1 or p2.
        let (r1p1, _) = normalize_or_zero(&(p1 - r1));
        let (r1w1, _) = normalize_or_zero(&(w1 - r1));
        let (r2p2, _) = normalize_or_zero(&(p2 - r2));
        let (r2w2, _) = normalize_or_zero(&(w2 - r2));
        if dot(&r1p1, &r1w1) > 0.0 || dot(&r2p2, &r2w2) > 0.0 {
            far_side_wrap = true;
            curve = section_curve(&r1, &r2, &m, &a, &vs, vs4, far_side_wrap, factor);
        }
    }
    Outcome::Mandatory(Wrap {
        r1: r1 / factor,
        r2: r2 / factor,
        length: curve.length / factor,
    })
}

/// The ellipsoid in scaled coordinates, and its unscaled semi-axes (OpenSim's special cases are
/// ranked by those).
struct Ellipsoid {
    a: Vector3<f64>,
    dims: Vector3<f64>,
}

impl Ellipsoid {
    /// The surface point closest to `p`, written to `out` (left as it is in the rare case that
    /// Newton's method does not converge in 64 steps, as OpenSim leaves it). Near a coordinate
    /// plane (or on `special`'s), the 2-D problem in that plane's section.
    fn closest_point(&self, p: &Vector3<f64>, out: &mut Vector3<f64>, special: Option<usize>) {
        let [a, b, c] = [self.a[0], self.a[1], self.a[2]];
        let (u, v, w) = (p[0], p[1], p[2]);
        let special = special.or_else(|| {
            let mut best = None;
            let mut min_sum = f64::INFINITY;
            for i in 0..3 {
                if equal_within_error(0.0, p[i]) {
                    let sum: f64 = (0..3).filter(|&j| j != i).map(|j| self.dims[j]).sum();
                    if min_sum > sum {
                        best = Some(i);
                        min_sum = sum;
                    }
                }
            }
            best
        });
        match special {
            Some(0) => {
                out[0] = u;
                (out[1], out[2]) = closest_point_to_ellipse(b, c, v, w);
                return;
            }
            Some(1) => {
                out[1] = v;
                (out[2], out[0]) = closest_point_to_ellipse(c, a, w, u);
                return;
            }
            Some(_) => {
                out[2] = w;
                (out[0], out[1]) = closest_point_to_ellipse(a, b, u, v);
                return;
            }
            None => {}
        }
        let (a2, b2, c2) = (a * a, b * b, c * c);
        let (u2, v2, w2) = (u * u, v * v, w * w);
        let (a2u2, b2v2, c2w2) = (a2 * u2, b2 * v2, c2 * w2);
        let mut t = if (u / a) * (u / a) + (v / b) * (v / b) + (w / c) * (w / c) < 1.0 {
            0.0
        } else {
            a.max(b).max(c) * (u * u + v * v + w * w).sqrt()
        };
        for _ in 0..64 {
            let (pp, qq, rr) = (t + a2, t + b2, t + c2);
            let (p2, q2, r2) = (pp * pp, qq * qq, rr * rr);
            let f = p2 * q2 * r2 - a2u2 * q2 * r2 - b2v2 * p2 * r2 - c2w2 * p2 * q2;
            if f.abs() < 1e-09 {
                *out = Vector3::new(a2 * u / pp, b2 * v / qq, c2 * w / rr);
                return;
            }
            let (pq, pr, qr) = (pp * qq, pp * rr, qq * rr);
            let pqr = pp * qq * rr;
            let fp = 2.0
                * (pqr * (qr + pr + pq)
                    - a2u2 * qr * (qq + rr)
                    - b2v2 * pr * (pp + rr)
                    - c2w2 * pq * (pp + qq));
            t -= f / fp;
        }
    }
}

/// The point of the ellipse (x/a)² + (y/b)² = 1 closest to (u, v) (Eberly; OpenSim's special
/// cases near the axes).
fn closest_point_to_ellipse(a: f64, b: f64, u: f64, v: f64) -> (f64, f64) {
    let (a2, b2) = (a * a, b * b);
    let (a2u2, b2v2) = (a2 * u * u, b2 * v * v);
    let near_x = equal_within_error(0.0, u);
    let near_y = equal_within_error(0.0, v);
    if near_x && near_y {
        return if a < b {
            (if u < 0.0 { -a } else { a }, v)
        } else {
            (u, if v < 0.0 { -b } else { b })
        };
    }
    if near_x {
        if a >= b || v.abs() >= b - a2 / b {
            return (u, if v >= 0.0 { b } else { -b });
        }
        let y = b2 * v / (b2 - a2);
        let ydb = y / b;
        return (a * (1.0 - ydb * ydb).abs().sqrt(), y);
    }
    if near_y {
        if b >= a || u.abs() >= a - b2 / a {
            return (if u >= 0.0 { a } else { -a }, v);
        }
        let x = a2 * u / (a2 - b2);
        let xda = x / a;
        return (x, b * (1.0 - xda * xda).abs().sqrt());
    }
    let mut t = if (u / a) * (u / a) + (v / b) * (v / b) < 1.0 {
        0.0
    } else {
        a.max(b) * (u * u + v * v).sqrt()
    };
    let (mut pp, mut qq) = (0.0, 0.0);
    for _ in 0..64 {
        pp = t + a2;
        qq = t + b2;
        let f = pp * pp * qq * qq - a2u2 * qq * qq - b2v2 * pp * pp;
        if f.abs() < 1e-09 {
            break;
        }
        let fp = 2.0 * (pp * qq * (pp + qq) - a2u2 * qq - b2v2 * pp);
        t -= f / fp;
    }
    (a2 * u / pp, b2 * v / qq)
}

/// Moves `r1` (scaled coordinates; it starts at c1) to the point of the plane (vs, vs4) where the
/// line from `p1` touches the ellipsoid: damped Gauss–Newton on the residuals (in the plane, on
/// the surface, r1 on its tangent plane, p1 on it), with OpenSim's step control.
fn tangent_point(
    p1e: f64,
    r1: &mut Vector3<f64>,
    p1: &Vector3<f64>,
    m: &Vector3<f64>,
    a: &Vector3<f64>,
    vs: &Vector3<f64>,
    vs4: f64,
) {
    if p1e.abs() < 0.0001 {
        *r1 = *p1;
        return;
    }
    let normal = |r: &Vector3<f64>| {
        Vector3::new(
            2.0 * (r[0] - m[0]) / sqr(a[0]),
            2.0 * (r[1] - m[1]) / sqr(a[1]),
            2.0 * (r[2] - m[2]) / sqr(a[2]),
        )
    };
    let residuals = |r: &Vector3<f64>, d1: f64| {
        let nr1 = normal(r);
        let mut e1 = -1.0;
        for i in 0..3 {
            e1 += sqr((r[i] - m[i]) / a[i]);
        }
        let ee = [dot(vs, r) + vs4, e1, dot(&nr1, r) + d1, dot(&nr1, p1) + d1];
        let ssq = sqr(ee[0]) + sqr(ee[1]) + sqr(ee[2]) + sqr(ee[3]);
        (ee, ssq)
    };
    let nr1 = normal(r1);
    let mut d1 = -dot(&nr1, r1);
    let (mut ee, mut ssq) = residuals(r1, d1);
    let mut ssqo = ssq;
    let mut alpha = 0.01;
    let mut nit = 0;
    while ssq > TINY && nit < 50 {
        nit += 1;
        let mut dedth = Matrix4::zeros();
        for i in 0..3 {
            dedth[(i, 0)] = vs[i];
            dedth[(i, 1)] = 2.0 * (r1[i] - m[i]) / sqr(a[i]);
            dedth[(i, 2)] = 2.0 * (2.0 * r1[i] - m[i]) / sqr(a[i]);
            dedth[(i, 3)] = 2.0 * p1[i] / sqr(a[i]);
        }
        dedth[(3, 2)] = 1.0;
        dedth[(3, 3)] = 1.0;
        let (p1r1, _) = normalize_or_zero(&(p1 - *r1));
        let (p1m, _) = normalize_or_zero(&(p1 - m));
        let pcos = dot(&p1r1, &p1m);
        let dd = if pcos > 0.1 {
            1.0 - pcos.powi(100)
        } else {
            1.0
        };
        let mut v: Vector4<f64> = Vector4::zeros();
        for i in 0..4 {
            for j in 0..4 {
                v[i] -= dedth[(i, j)] * ee[j];
            }
        }
        let mut dedth2 = Matrix4::zeros();
        for i in 0..4 {
            for j in 0..4 {
                for k in 0..4 {
                    dedth2[(i, j)] += dedth[(i, k)] * dedth[(j, k)];
                }
            }
        }
        let diag = dedth2.diagonal();
        let mut vt: Vector4<f64> = Vector4::zeros();
        let mut nit2 = 0;
        while ssq >= ssqo && nit2 < 1000 {
            for i in 0..4 {
                dedth2[(i, i)] = diag[i] * (1.0 + alpha);
            }
            let inv = dedth2.try_inverse().unwrap_or(Matrix4::repeat(f64::NAN));
            for i in 0..4 {
                vt[i] = 0.0;
                for j in 0..4 {
                    vt[i] += dd * inv[(i, j)] * v[j] / 16.0;
                }
            }
            for i in 0..3 {
                r1[i] += vt[i];
            }
            d1 += vt[3];
            ssqo = ssq;
            (_, ssq) = residuals(r1, d1);
            alpha *= 4.0;
            nit2 += 1;
        }
        alpha /= 8.0;
        let mut fakt = 0.5;
        nit2 = 0;
        while ssq <= ssqo && nit2 < 1000 {
            fakt *= 2.0;
            for i in 0..3 {
                r1[i] += vt[i] * fakt;
            }
            d1 += vt[3] * fakt;
            ssqo = ssq;
            (_, ssq) = residuals(r1, d1);
            nit2 += 1;
        }
        for i in 0..3 {
            r1[i] -= vt[i] * fakt;
        }
        d1 -= vt[3] * fakt;
        (ee, ssq) = residuals(r1, d1);
        ssqo = ssq;
    }
}

/// The polyline from r1 to r2 along the plane's section of the ellipsoid (scaled coordinates).
struct Curve {
    /// Length of the polyline (scaled).
    length: f64,
    /// Number of its points, r1 and r2 included.
    n_points: usize,
    first_interior: Option<Vector3<f64>>,
    last_interior: Option<Vector3<f64>>,
}

/// Samples the section of the ellipsoid by the plane (vs, vs4) from `r1` to `r2` (the long way
/// round if `far_side`), one chord per scaled millimetre of |r1 − r2| (at most 499), by rays from
/// the plane's crossing of the axis most nearly normal to it.
#[allow(clippy::too_many_arguments)]
fn section_curve(
    r1: &Vector3<f64>,
    r2: &Vector3<f64>,
    m: &Vector3<f64>,
    a: &Vector3<f64>,
    vs: &Vector3<f64>,
    vs4: f64,
    far_side: bool,
    factor: f64,
) -> Curve {
    const SEGMENT: f64 = 0.001;
    let len = (r1 - r2).norm() / factor;
    if len < SEGMENT {
        return Curve {
            length: len * factor,
            n_points: 2,
            first_interior: None,
            last_interior: None,
        };
    }
    let n = ((len / SEGMENT) as usize).clamp(1, 499);
    let mut imax = 0;
    for i in 1..3 {
        if vs[i].abs() > vs[imax].abs() {
            imax = i;
        }
    }
    let mut u = Vector3::zeros();
    u[imax] = 1.0;
    let mu = (-dot(vs, m) - vs4) / dot(vs, &u);
    let a0 = m + u * mu;
    let (ar1, _) = normalize_or_zero(&(r1 - a0));
    let (ar2, _) = normalize_or_zero(&(r2 - a0));
    let phi0 = dot(&ar1, &ar2).acos();
    let dphi = if far_side {
        -(2.0 * PI - phi0) / n as f64
    } else {
        phi0 / n as f64
    };
    let (vsz, _) = normalize_or_zero(&ar1.cross(&ar2));
    let vsy = vsz.cross(&ar1);
    let f2 = (a0 - m).component_div(a);
    let mut length = 0.0;
    let mut previous = *r1;
    let (mut first, mut last) = (None, None);
    for i in 0..n - 1 {
        let phi = (i + 1) as f64 * dphi;
        let (s, c) = (phi.sin(), phi.cos());
        let r = Vector3::new(
            ar1[0] * c + vsy[0] * s + vsz[0] * 0.0,
            ar1[1] * c + vsy[1] * s + vsz[1] * 0.0,
            ar1[2] * c + vsy[2] * s + vsz[2] * 0.0,
        );
        let f1 = r.component_div(a);
        let aa = dot(&f1, &f1);
        let bb = 2.0 * dot(&f1, &f2);
        let cc = dot(&f2, &f2) - 1.0;
        let mu3 = (-bb + (sqr(bb) - 4.0 * aa * cc).sqrt()) / (2.0 * aa);
        let point = a0 + r * mu3;
        length += (point - previous).norm();
        previous = point;
        if i == 0 {
            first = Some(point);
        }
        last = Some(point);
    }
    length += (r2 - previous).norm();
    Curve {
        length,
        n_points: n + 1,
        first_interior: first,
        last_interior: last,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::muscle::wrap::sphere;

    /// An ellipsoid with equal semi-axes is a sphere: the same tangent points (to the tangent
    /// iteration's tolerance) and the same length, less the polyline's chord error (an arc of
    /// angle φ in n chords is shorter by about R·φ³/(24 n²)).
    #[test]
    fn ellipsoid_with_equal_axes_is_the_sphere() {
        let r = 0.03;
        let radii = Vector3::repeat(r);
        let cases = [
            (
                Vector3::new(-0.12, -0.01, 0.003),
                Vector3::new(0.11, -0.012, -0.002),
            ),
            (
                Vector3::new(-0.05, 0.08, 0.02),
                Vector3::new(0.07, -0.06, 0.01),
            ),
            (
                Vector3::new(0.01, -0.1, 0.06),
                Vector3::new(0.02, 0.09, -0.05),
            ),
        ];
        for (p1, p2) in cases {
            let s = Outcome::expect_wrap(sphere::wrap(r, Quadrant::ALL, &p1, &p2));
            for method in [WrapMethod::Hybrid, WrapMethod::Midpoint] {
                let e = Outcome::expect_wrap(wrap(&radii, Quadrant::ALL, method, &p1, &p2));
                let total = |w: &Wrap| (w.r1 - p1).norm() + w.length + (p2 - w.r2).norm();
                let phi = (s.r1.normalize().dot(&s.r2.normalize())).acos();
                let n = ((e.r1 - e.r2).norm() / 0.001).floor();
                let chord_error = r * phi.powi(3) / (24.0 * n * n);
                assert!(
                    (total(&e) - total(&s) + chord_error).abs() < 2e-6,
                    "{method:?}: {} vs {} (chord error {chord_error})",
                    total(&e),
                    total(&s)
                );
                assert!((e.r1 - s.r1).norm() < 2e-4 && (e.r2 - s.r2).norm() < 2e-4);
            }
        }
    }

    /// An elongated ellipsoid crossed along its short axis in its symmetry plane: the curve is
    /// the ellipse's arc there, which the 1 mm polyline approximates.
    #[test]
    fn planar_section_is_the_ellipse() {
        let radii = Vector3::new(0.04, 0.02, 0.03);
        let p1 = Vector3::new(-0.1, -0.005, 0.0);
        let p2 = Vector3::new(0.1, -0.005, 0.0);
        let w = Outcome::expect_wrap(wrap(&radii, Quadrant::ALL, WrapMethod::Hybrid, &p1, &p2));
        // On the surface and in the plane z = 0.
        for r in [w.r1, w.r2] {
            let on = (r.x / radii.x).powi(2) + (r.y / radii.y).powi(2) - 1.0;
            assert!(on.abs() < 1e-3 && r.z.abs() < 1e-6, "{r:?}");
            assert!(r.y < 0.0);
        }
        // The arc of the ellipse between the tangent points, integrated finely.
        let angle = |r: &Vector3<f64>| (r.y / radii.y).atan2(r.x / radii.x);
        let (t1, t2) = (angle(&w.r1), angle(&w.r2));
        let steps = 100_000;
        let mut arc = 0.0;
        let at = |t: f64| Vector3::new(radii.x * t.cos(), radii.y * t.sin(), 0.0);
        for k in 0..steps {
            let (ta, tb) = (
                t1 + (t2 - t1) * k as f64 / steps as f64,
                t1 + (t2 - t1) * (k + 1) as f64 / steps as f64,
            );
            arc += (at(tb) - at(ta)).norm();
        }
        assert!((w.length - arc).abs() < 5e-6, "{} vs {arc}", w.length);
    }

    #[test]
    fn a_segment_that_misses_does_not_wrap() {
        let radii = Vector3::new(0.04, 0.02, 0.03);
        let p1 = Vector3::new(-0.1, 0.05, 0.0);
        let p2 = Vector3::new(0.1, 0.05, 0.0);
        assert_eq!(
            wrap(&radii, Quadrant::ALL, WrapMethod::Hybrid, &p1, &p2),
            Outcome::NoWrap
        );
    }
}
