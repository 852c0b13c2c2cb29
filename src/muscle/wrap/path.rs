//! A muscle's path with its wraps applied, as OpenSim 4.6's `GeometryPath::applyWrapObjects`
//! builds it: start from the active path points; take the wraps in their `PathWrapSet` order;
//! for each, remove its tangent points, then try every segment of the current path between its
//! `range` (two tangent points of one surface excepted): the first segment that must wrap takes
//! it, else the wrap that lengthens the path least, and its tangent points r1, r2 are inserted in
//! that segment. With two or more wraps this is repeated, up to 8 times, until the length changes
//! by less than 0.5 mm (so a later wrap sees an earlier one's tangent points and vice versa); if
//! after the first pass the first wrap did not wrap and the second had a point inside its
//! surface, the two swap places. The length is the sum of the straight segments (m) and of the
//! curves on the surfaces between each wrap's two tangent points.

use nalgebra::Vector3;

use super::{Outcome, wrap_segment};
use crate::model::{Quadrant, WrapMethod, WrapShape};
use crate::spatial::Transform;

/// One `PathWrap` of the path, with its surface's pose in ground at the current state.
#[derive(Debug, Clone, Copy)]
pub struct WrapInput {
    /// Index of the surface in the model (two tangent points on one surface bound a curve).
    pub surface: usize,
    /// Shape and size.
    pub shape: WrapShape,
    /// Side to wrap on.
    pub quadrant: Quadrant,
    /// Ellipsoid plane method.
    pub method: WrapMethod,
    /// OpenSim `range` (1-based path points; below 1: first or last).
    pub range: [i32; 2],
    /// Whether the surface is active.
    pub active: bool,
    /// Pose of the surface frame in ground.
    pub x_ground_surface: Transform,
}

/// What a point of the wrapped path is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Vertex {
    /// Path point k of the muscle (index into its path).
    Point(usize),
    /// A tangent point of wrap `wrap` (index into the path's wraps) on `surface`: r1, or r2 if
    /// `second`.
    Tangent {
        /// Index of the wrap in the path's wraps.
        wrap: usize,
        /// Surface index (as [`WrapInput::surface`]).
        surface: usize,
        /// r2 rather than r1.
        second: bool,
    },
}

/// The current path: its points in order, in ground (m), and each wrap's curve length (m).
///
/// A tangent point has two positions in OpenSim. Its location on its body is what the next
/// wrap's segment starts or ends at, and it is replaced each time its wrap is recomputed; but
/// the position in ground that lengths and length changes use is `Point::getLocationInGround`,
/// cached on its first use after the state changed and not refreshed when the location is set
/// again. So with several wraps, whose tangent points move between the passes, OpenSim measures
/// straight segments to where a tangent point was when it was first measured. That is kept
/// here: `cached` holds each tangent point's first-measured position.
#[derive(Debug, Clone, Default)]
pub struct WrappedPath {
    /// The points, origin to insertion (after [`wrapped_path`], tangent points at the positions
    /// their lengths were measured to).
    pub vertices: Vec<(Vertex, Vector3<f64>)>,
    /// Curve length of each wrap while its tangent points are in the path (m).
    pub curve: Vec<f64>,
    cached: Vec<[Option<Vector3<f64>>; 2]>,
    order: Vec<usize>,
    result: Vec<Code>,
    /// Segment wraps by the hash of their inputs ([`MEMO_SLOTS`] slots, a new one replacing
    /// whatever shared its slot).
    memo: Vec<Option<Memo>>,
}

/// Segment wraps remembered per path workspace. A wrap is a pure function of its segment's ends
/// in the surface frame (and the surface, method and single-wrap flag), so a segment whose ends
/// and surface did not move relative to each other is not wrapped again: the shoulder-side
/// segments while only the elbow moves, the moment-arm differences about a coordinate that does
/// not move them, the repeated passes of a multi-wrap path, a held pose. Equal means bitwise
/// equal, so the result is the one computed.
const MEMO_SLOTS: usize = 256;

#[derive(Debug, Clone, Copy)]
struct Memo {
    surface: usize,
    method: WrapMethod,
    single_wrap: bool,
    ends: [u64; 6],
    outcome: Outcome,
}

fn bits(p1: &Vector3<f64>, p2: &Vector3<f64>) -> [u64; 6] {
    [
        p1.x.to_bits(),
        p1.y.to_bits(),
        p1.z.to_bits(),
        p2.x.to_bits(),
        p2.y.to_bits(),
        p2.z.to_bits(),
    ]
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Code {
    NoWrap,
    InsideRadius,
    Wrapped,
}

impl WrappedPath {
    /// Room for a path of `n_points` points and `n_wraps` wraps, so that [`wrapped_path`] does not
    /// allocate.
    pub fn with_capacity(n_points: usize, n_wraps: usize) -> Self {
        WrappedPath {
            vertices: Vec::with_capacity(n_points + 2 * n_wraps),
            curve: vec![0.0; n_wraps],
            cached: vec![[None; 2]; n_wraps],
            order: Vec::with_capacity(n_wraps),
            result: Vec::with_capacity(n_wraps),
            memo: vec![None; MEMO_SLOTS],
        }
    }

    /// [`wrap_segment`] of `p1 → p2` (m, surface frame) over `spec`'s surface, remembered.
    fn wrap_remembered(
        &mut self,
        spec: &WrapInput,
        single_wrap: bool,
        p1: &Vector3<f64>,
        p2: &Vector3<f64>,
    ) -> Outcome {
        let ends = bits(p1, p2);
        // A multiplicative hash of the inputs picks the slot.
        let mut h = (spec.surface as u64).wrapping_add(u64::from(single_wrap) << 32);
        h = h.wrapping_add(match spec.method {
            WrapMethod::Hybrid => 0,
            WrapMethod::Midpoint => 1 << 40,
        });
        for e in ends {
            h = (h ^ e).wrapping_mul(0x9E37_79B9_7F4A_7C15).rotate_left(23);
        }
        let slot = (h >> 56) as usize % MEMO_SLOTS.max(1);
        if let Some(Some(m)) = self.memo.get(slot)
            && m.surface == spec.surface
            && m.ends == ends
            && m.method == spec.method
            && m.single_wrap == single_wrap
        {
            return m.outcome;
        }
        let outcome = wrap_segment(&spec.shape, spec.quadrant, spec.method, single_wrap, p1, p2);
        if let Some(entry) = self.memo.get_mut(slot) {
            *entry = Some(Memo {
                surface: spec.surface,
                method: spec.method,
                single_wrap,
                ends,
                outcome,
            });
        }
        outcome
    }

    /// Whether the segment from vertex `i` to `i + 1` is a curve on a surface.
    pub fn is_curve(&self, i: usize) -> bool {
        match (self.vertices[i].0, self.vertices[i + 1].0) {
            (Vertex::Tangent { surface: a, .. }, Vertex::Tangent { surface: b, .. }) => a == b,
            _ => false,
        }
    }

    /// The position in ground of vertex `i` as lengths measure it (m): a tangent point's
    /// first-measured position.
    fn measured(&mut self, i: usize) -> Vector3<f64> {
        let (v, p) = self.vertices[i];
        match v {
            Vertex::Point(_) => p,
            Vertex::Tangent { wrap, second, .. } => {
                *self.cached[wrap][usize::from(second)].get_or_insert(p)
            }
        }
    }

    /// The path's length (m): straight segments and curves (OpenSim's
    /// `calcLengthAfterPathComputation`).
    fn measure(&mut self) -> f64 {
        let mut total = 0.0;
        for i in 0..self.vertices.len().saturating_sub(1) {
            let (a, b) = (self.measured(i), self.measured(i + 1));
            if self.is_curve(i) {
                if let Vertex::Tangent {
                    wrap, second: true, ..
                } = self.vertices[i + 1].0
                {
                    total += self.curve[wrap];
                }
            } else {
                total += (a - b).norm();
            }
        }
        total
    }

    /// Ends a computation: the final length (m), tangent points at their measured positions.
    fn finish(&mut self) -> f64 {
        let length = self.measure();
        for i in 0..self.vertices.len() {
            self.vertices[i].1 = self.measured(i);
        }
        length
    }

    fn remove_tangents(&mut self, wrap: usize) {
        if let Some(j) = self.vertices.iter().position(
            |v| matches!(v.0, Vertex::Tangent { wrap: w, second: false, .. } if w == wrap),
        ) {
            self.vertices.remove(j);
            self.vertices.remove(j);
        }
    }
}

/// Builds the wrapped path of one muscle into `out` from its path points' ground positions
/// (m) and activity, and returns its length (m).
pub fn wrapped_path(
    ground: &[Vector3<f64>],
    active: &[bool],
    wraps: &[WrapInput],
    out: &mut WrappedPath,
) -> f64 {
    out.vertices.clear();
    for (k, (&p, &a)) in ground.iter().zip(active).enumerate() {
        if a {
            out.vertices.push((Vertex::Point(k), p));
        }
    }
    out.cached.fill([None; 2]);
    let n_wraps = wraps.len();
    if n_wraps == 0 {
        return out.finish();
    }
    out.order.clear();
    out.order.extend(0..n_wraps);
    out.result.clear();
    out.result.resize(n_wraps, Code::NoWrap);
    let single_wrap = n_wraps == 1;
    let iterations = if n_wraps < 2 { 1 } else { 8 };
    let mut last_length = f64::INFINITY;
    let n_points = ground.len();
    for kk in 0..iterations {
        for i in 0..n_wraps {
            out.result[i] = Code::NoWrap;
            let w = out.order[i];
            out.remove_tangents(w);
            let spec = &wraps[w];
            if !spec.active {
                continue;
            }
            // The active points nearest the range's ends, and where they are in the path.
            let first = if spec.range[0] < 1 {
                0
            } else {
                spec.range[0] as usize - 1
            };
            let last = if spec.range[1] < 1 {
                n_points - 1
            } else {
                spec.range[1] as usize - 1
            };
            let Some(jfwd) = (first..=last).find(|&j| active[j]) else {
                return out.finish();
            };
            let Some(jrev) = (first..=last).rev().find(|&j| active[j]) else {
                return out.finish();
            };
            let index = |k: usize| {
                out.vertices
                    .iter()
                    .position(|v| v.0 == Vertex::Point(k))
                    .unwrap_or(0)
            };
            let (start, end) = (index(jfwd), index(jrev));
            let x = &spec.x_ground_surface;
            let mut best: Option<(usize, super::Wrap)> = None;
            let mut min_change = f64::INFINITY;
            for pt1 in start..end {
                if out.is_curve(pt1) {
                    continue;
                }
                let (g1, g2) = (out.vertices[pt1].1, out.vertices[pt1 + 1].1);
                let p1 = x.inverse_transform_point(&g1);
                let p2 = x.inverse_transform_point(&g2);
                let outcome = out.wrap_remembered(spec, single_wrap, &p1, &p2);
                out.result[i] = match outcome {
                    Outcome::NoWrap => Code::NoWrap,
                    Outcome::InsideRadius => Code::InsideRadius,
                    Outcome::Wrapped(_) | Outcome::Mandatory(_) | Outcome::Reported => {
                        Code::Wrapped
                    }
                };
                match outcome {
                    Outcome::Mandatory(wr) => {
                        best = Some((pt1 + 1, wr));
                        break;
                    }
                    Outcome::Wrapped(wr) => {
                        let (m1, m2) = (out.measured(pt1), out.measured(pt1 + 1));
                        let change = (m1 - x.transform_point(&wr.r1)).norm()
                            + wr.length
                            + (m2 - x.transform_point(&wr.r2)).norm()
                            - (m1 - m2).norm();
                        if change < min_change {
                            best = Some((pt1 + 1, wr));
                            min_change = change;
                        }
                    }
                    _ => {}
                }
            }
            if let Some((at, wr)) = best {
                let tangent = |second| Vertex::Tangent {
                    wrap: w,
                    surface: spec.surface,
                    second,
                };
                out.vertices
                    .insert(at, (tangent(false), x.transform_point(&wr.r1)));
                out.vertices
                    .insert(at + 1, (tangent(true), x.transform_point(&wr.r2)));
                out.curve[w] = wr.length;
            }
        }
        let length = out.measure();
        if (length - last_length).abs() < 0.0005 {
            break;
        }
        last_length = length;
        if kk == 0
            && n_wraps > 1
            && out.result[0] == Code::NoWrap
            && out.result[1] == Code::InsideRadius
        {
            out.order.swap(0, 1);
            out.remove_tangents(0);
        }
    }
    out.finish()
}
