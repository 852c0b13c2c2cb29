//! Muscle–tendon path geometry: length `l`, lengthening speed `l̇` and moment arms
//! `r_j = −∂l/∂q_j`, analytic from the point Jacobians.
//!
//! A path is the polyline through its active points (a `ConditionalPathPoint` is active while its
//! coordinate is inside its range widened by 1e-5, as OpenSim tests it; a `MovingPathPoint`'s
//! location is a function of coordinates). With `u_k` the unit vector from active point k to
//! k+1, a unit tension pulls point k with `f_k = u_k − u_{k−1}`, and by virtual work
//! `−∂l/∂q_j = Σ_k f_k · ∂p_k/∂q_j`. The forces on the points of one body add up to a wrench;
//! the generalized force of a wrench on body b about coordinate j of joint J is `S_jᵀ w` if b is
//! carried by J. A muscle's wrenches sum to zero, so only joints that carry some but not all of
//! its bodies (the joints it spans) get a moment arm, precomputed once. Moving points add
//! `f_k · R_b ∂p_b/∂q`. Speeds are `l̇ = −Σ r_j q̇_j`.
//!
//! Moment arms about reduced coordinates (`q_full = q0 + C q_r`) come straight from each body's
//! Jacobian in the reduced coordinates, `J_b,r = Σ_{joints above b} S C[·, r]` (spatial motion,
//! ground coordinates), as `R_r[m, r] = Σ_bodies J_b,r · w_m,b`: the step needs only these, so
//! the full matrix is computed only when [`PathWorkspace::full_moment_arms`] is set (or without a
//! coupling).
//!
//! The same unit wrenches, scaled by the muscle tensions, are the muscles' loads on the bodies
//! for the joint reactions ([`PathWorkspace::add_muscle_wrenches`]).
//!
//! A muscle whose path has wraps (`Model::wrapping`) takes its length from
//! [`wrapped_path`] (OpenSim 4.6's wrapping), its point forces
//! and unit wrenches from the straight parts of that path (a tangent point's pull on its surface's
//! body), and its moment arms from the central difference of that length
//! ([`WRAP_DIFFERENCE_STEP`]): OpenSim's wrapped length is not stationary in its tangent points,
//! so virtual work at fixed tangent points would not be `−∂l/∂q`. For such a muscle
//! `Jᵀ w + τ_moving = Rᵀ F` then holds only to that difference. A model without wraps (the neck)
//! never enters this code.

use nalgebra::{DMatrix, Vector3};
use thiserror::Error;

use crate::dynamics::joint::AxisFunction;
use crate::dynamics::kinematics::ensure_positions;
use crate::dynamics::{Coupling, DynamicsError, DynamicsWorkspace};
use crate::model::{Model, PathPointKind};
use crate::muscle::wrap::{Vertex, WrapInput, WrappedPath, wrapped_path};
use crate::spatial::{SpatialForce, SpatialMotion, Transform};

/// Errors of the muscle path module.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum PathError {
    /// A muscle whose path cannot be used.
    #[error("muscle '{muscle}': {reason}")]
    Muscle {
        /// Muscle name.
        muscle: String,
        /// What is wrong.
        reason: String,
    },
    /// From the kinematics.
    #[error(transparent)]
    Dynamics(#[from] DynamicsError),
}

/// A path point that is not simply fixed on its body.
#[derive(Debug, Clone)]
enum SpecialKind {
    /// Active while `coordinate` is inside `range` (bounds included).
    Conditional { coordinate: usize, range: [f64; 2] },
    /// Location on the body given per axis by a function of a coordinate.
    Moving {
        functions: [AxisFunction; 3],
        coordinates: [usize; 3],
    },
}

/// What every path point needs each step, kept small (32 bytes) for the one loop over all points.
#[derive(Debug, Clone, Copy)]
struct PointModel {
    /// Location on its body (m) (a moving point's is replaced each step).
    location: Vector3<f64>,
    /// Body index.
    body: u32,
    /// Index into the flat body-slot arrays ([`PathWorkspace::slot_wrench`]).
    slot: u32,
}

/// A conditional or moving point: the few that need more than a fixed location. Split from the
/// fixed ones at construction so the loop over all points has no branch on the point's kind.
#[derive(Debug, Clone)]
struct SpecialPoint {
    /// Flat point index.
    point: usize,
    kind: SpecialKind,
}

/// The coupling as the paths need it.
///
/// A body's Jacobian column `J_b,r` differs from its parent's only below a joint that moves with
/// reduced coordinate r, and is structurally zero until the first such joint. So each distinct
/// column is computed once (an *entry*, from its parent's entry plus the joint's terms) and each
/// body lists only its columns that can be nonzero, with the entry that holds them: the
/// per-step work and the moment-arm sums skip the zeros instead of multiplying by them.
#[derive(Debug, Clone)]
struct ReducedMap {
    n_reduced: usize,
    /// Full index of each reduced coordinate (q̇_r is read from q̇_full there).
    independent: Vec<usize>,
    /// Per full coordinate, (reduced column, C entry).
    coordinate_columns: Vec<Vec<(usize, f64)>>,
    /// Distinct Jacobian columns, ground coordinates (rad or m per unit q_r), in tree order.
    entries: Vec<SpatialMotion>,
    /// How each entry is computed, in `entries` order (parents first).
    updates: Vec<EntryUpdate>,
    /// (dof of the update's joint, C entry) of every update, flat; the terms of one column keep
    /// the coupling's order, so the sums round as a dense `J_parent + Σ S C` would.
    terms: Vec<(usize, f64)>,
    /// Per body, its (reduced column, entry) pairs in ascending column order, flat.
    body_columns: Vec<(usize, usize)>,
    /// Start of each body's pairs in `body_columns` (one more than bodies).
    body_columns_start: Vec<usize>,
}

/// `entries[i] = entries[from] (or 0) + Σ S_d v` over `terms[first..end]`, S of `joint`, for
/// the i-th update. u32 fields (16 bytes, a quarter of a cache line) because the pass reads all
/// of them every step.
#[derive(Debug, Clone, Copy)]
struct EntryUpdate {
    /// The parent's entry, or [`NO_ENTRY`] while the column is structurally zero above.
    from: u32,
    joint: u32,
    first: u32,
    end: u32,
}

/// [`EntryUpdate::from`] of a column that starts at this joint.
const NO_ENTRY: u32 = u32::MAX;

impl ReducedMap {
    fn new(dws: &DynamicsWorkspace, cp: &Coupling, nc: usize) -> Self {
        let nb = dws.n_bodies();
        let nr = cp.n_reduced();
        let mut joint_columns = vec![Vec::new(); dws.joints.len()];
        let mut coordinate_columns = vec![Vec::new(); nc];
        for &(i, r, v) in &cp.entries {
            let (j, d) = dws.coordinate_dof[i];
            joint_columns[j].push((d, r, v));
            coordinate_columns[i].push((r, v));
        }
        // Entry of each (body, column), None while the column is structurally zero.
        let mut column_entry: Vec<Vec<Option<usize>>> = vec![vec![None; nr]; nb];
        let mut updates = Vec::new();
        let mut terms = Vec::new();
        for (j, joint) in dws.joints.iter().enumerate() {
            let (p, c) = (joint.parent, joint.child);
            column_entry[c] = column_entry[p].clone();
            let mut done: Vec<usize> = Vec::new();
            for &(_, r, _) in &joint_columns[j] {
                if done.contains(&r) {
                    continue;
                }
                done.push(r);
                let first = terms.len();
                terms.extend(
                    joint_columns[j]
                        .iter()
                        .filter(|t| t.1 == r)
                        .map(|&(d, _, v)| (d, v)),
                );
                let entry = updates.len();
                updates.push(EntryUpdate {
                    from: column_entry[p][r].map_or(NO_ENTRY, index_u32),
                    joint: index_u32(j),
                    first: index_u32(first),
                    end: index_u32(terms.len()),
                });
                column_entry[c][r] = Some(entry);
            }
        }
        let mut body_columns = Vec::new();
        let mut body_columns_start = vec![0];
        for columns in &column_entry {
            body_columns.extend(
                columns
                    .iter()
                    .enumerate()
                    .filter_map(|(r, e)| e.map(|e| (r, e))),
            );
            body_columns_start.push(body_columns.len());
        }
        ReducedMap {
            n_reduced: nr,
            independent: cp.independent.clone(),
            coordinate_columns,
            entries: vec![SpatialMotion::zero(); updates.len()],
            updates,
            terms,
            body_columns,
            body_columns_start,
        }
    }

    /// The (reduced column, entry) pairs of body `b`'s possibly nonzero Jacobian columns.
    fn columns(&self, b: usize) -> &[(usize, usize)] {
        &self.body_columns[self.body_columns_start[b]..self.body_columns_start[b + 1]]
    }

    /// Every entry `J_b,r` at the current joint kinematics, by one pass down the tree.
    fn update_jacobians(&mut self, dws: &DynamicsWorkspace) {
        for (i, u) in self.updates.iter().enumerate() {
            let mut e = match self.entries.get(u.from as usize) {
                Some(&f) => f,
                None => SpatialMotion::zero(),
            };
            let s = &dws.joint_kinematics[u.joint as usize].s_ground;
            for &(d, v) in &self.terms[u.first as usize..u.end as usize] {
                e += s[d] * v;
            }
            self.entries[i] = e;
        }
    }
}

#[derive(Debug, Clone)]
struct MuscleModel {
    /// Range in the flat point arrays.
    first_point: usize,
    n_points: usize,
    /// Range in the flat body-slot arrays.
    first_slot: usize,
    n_slots: usize,
    /// Spanned joints with the (muscle-local) slots of the bodies each carries.
    spanned: Vec<(usize, Vec<usize>)>,
    /// Coordinates whose moment arm may be nonzero.
    coordinates: Vec<usize>,
    /// Range in [`PathWorkspace::arm_columns`] (empty without a coupling).
    arm_columns: std::ops::Range<usize>,
    /// Range of its conditional and moving points in [`PathWorkspace::special`].
    special: std::ops::Range<usize>,
    /// Whether it has conditional points (whose activity [`path_points`] follows; without
    /// them every point is active and [`active_path`] does the same sums).
    conditional: bool,
    /// Range of its moving-point terms in [`PathWorkspace::moving`].
    moving: std::ops::Range<usize>,
}

/// One reduced moment arm a muscle computes: where it goes and which speed it adds to.
#[derive(Debug, Clone, Copy)]
struct ArmColumn {
    /// Reduced column r.
    reduced: usize,
    /// Full index of reduced coordinate r (q̇_r is read from q̇_full there).
    full: u32,
    /// The muscle m.
    muscle: u32,
    /// Index of (m, r) in the column-major storage of `moment_arm_reduced`.
    store: u32,
}

/// One term `J_b,r · w_s` of a reduced moment arm (the slot s is implied: products are grouped
/// by slot, [`PathWorkspace::slot_products`] of them per slot). u32 indices halve the table.
#[derive(Debug, Clone, Copy)]
struct ArmProduct {
    /// Index of `J_b,r` in [`ReducedMap::entries`].
    entry: u32,
    /// Index of (m, r) in the column-major storage of `moment_arm_reduced`, where the products
    /// are summed.
    store: u32,
}

/// A reduced column that some muscle has a moment arm about, with the rows of
/// `moment_arm_reduced` it can be nonzero in: zeroed before the products, read for the speeds.
#[derive(Debug, Clone)]
struct ArmBand {
    /// Reduced column r.
    reduced: usize,
    /// Full index of reduced coordinate r (q̇_r is read from q̇_full there).
    full: usize,
    /// The muscles from the first to the last with an arm about r.
    rows: std::ops::Range<usize>,
}

/// What the pass along the paths reads of a muscle (8 bytes, against about 150 of a
/// [`MuscleModel`], whose lines the pass would otherwise bring into the cache every step).
#[derive(Debug, Clone, Copy)]
struct PathSpan {
    /// First point in the flat point arrays.
    first: u32,
    /// Number of points.
    len: u16,
    /// [`MuscleModel::conditional`].
    conditional: bool,
    /// Whether its point forces are kept ([`PathWorkspace::point_force`]): it has moving points
    /// (whose terms read them) or wraps.
    forces: bool,
}

/// Path structure (fixed) and per-state results for every muscle.
#[derive(Debug, Clone)]
pub struct PathWorkspace {
    muscles: Vec<MuscleModel>,
    /// Per muscle, its points as the pass along the paths needs them.
    spans: Vec<PathSpan>,
    points: Vec<PointModel>,
    /// Flat slot of each point ([`PointModel::slot`] alone, the one field the pass along the
    /// paths reads: 4 bytes a point instead of 32).
    point_slot: Vec<u32>,
    /// The conditional and moving points, flat in muscle and path order.
    special: Vec<SpecialPoint>,
    /// Every point's flat index, grouped by body, in body order.
    body_point_index: Vec<u32>,
    /// The location on its body (m) of each point of `body_point_index`, in the same order (a
    /// separate array: a pair with the index would pad to 32 bytes).
    body_point_location: Vec<Vector3<f64>>,
    /// The bodies that carry path points, with how many `body_points` each has.
    point_bodies: Vec<(u32, u32)>,
    /// (body, muscle) of each slot (flat over muscles): what [`Self::add_muscle_wrenches`]
    /// reads besides the wrenches, in one array of 8 bytes a slot.
    slot_load: Vec<(u32, u32)>,
    n_bodies: usize,
    /// The reduced columns with moment arms, ascending, each with its band of muscles.
    arm_bands: Vec<ArmBand>,
    /// Per muscle, the reduced moment arms it computes, in ascending column order; flat over
    /// muscles. Its other entries of `moment_arm_reduced` are zero from the start and never
    /// written.
    arm_columns: Vec<ArmColumn>,
    /// Per muscle, the Jacobian–wrench products its reduced moment arms sum, slot by slot; flat.
    products: Vec<ArmProduct>,
    /// Number of products of each body slot (flat over muscles, like `slot_load`).
    slot_products: Vec<u32>,
    /// Per slot, the slot of the next muscle whose products it also computes, or `u32::MAX`
    /// ([`pair_muscles`]).
    slot_partner: Vec<u32>,
    /// Per moving-point term, (index in the storage of `moment_arm_reduced`, C entry) of its
    /// reduced columns.
    moving_reduced: Vec<Vec<(usize, f64)>>,

    // ---- valid after muscle_paths ----
    /// Muscle–tendon length l_MT per muscle (m).
    pub length: Vec<f64>,
    /// Lengthening speed dl_MT/dt per muscle (m/s).
    pub lengthening_speed: Vec<f64>,
    /// Moment arms `−∂l/∂q` (muscles × full coordinates) (m or 1).
    pub moment_arm: DMatrix<f64>,
    /// Moment arms about the reduced coordinates `R C` (muscles × reduced), when a coupling was given.
    /// Exactly 0 about a coordinate that moves all or none of a muscle's bodies together (the
    /// torso's, for the neck muscles).
    pub moment_arm_reduced: DMatrix<f64>,
    /// Whether [`muscle_paths`] also fills the full `moment_arm` (always without a coupling).
    pub full_moment_arms: bool,
    reduced: Option<ReducedMap>,
    /// Every path point in ground, flat over muscles in path order (m).
    pub point_ground: Vec<Vector3<f64>>,
    /// Whether each point is active.
    pub point_active: Vec<bool>,
    /// Force on each point per newton of tension, ground axes (1) (zero when inactive), kept
    /// only for the muscles that read it again: those with moving or conditional points or
    /// wraps. The others' stay zero (writing them was a twelfth of the stage's cache misses).
    point_force: Vec<Vector3<f64>>,
    /// Wrench per newton of tension on each (muscle, body) slot, ground coordinates about the
    /// ground origin (m, 1).
    pub slot_wrench: Vec<SpatialForce>,
    /// Moving-point terms: (muscle, coordinate) of each `MovingPathPoint` location component.
    moving: Vec<(usize, usize)>,
    /// Generalized force per newton of tension of each moving-point term (m or 1): the part of
    /// the moment arm that is not a load on a body (the point slides on its body).
    pub moving_generalized: Vec<f64>,
    /// The muscles whose paths wrap (none for the neck, which then never enters this code).
    wrapped: Option<Box<WrappedMuscles>>,
}

impl PathWorkspace {
    /// Precomputes the path structure of every muscle of `model` (the kinematics workspace gives
    /// the tree) and sizes the results; with a `coupling`, moment arms about its reduced
    /// coordinates are computed too.
    pub fn new(
        model: &Model,
        dws: &DynamicsWorkspace,
        coupling: Option<&Coupling>,
    ) -> Result<Self, PathError> {
        let nb = model.bodies.len();
        let nc = model.coordinates.len();
        let mut muscles = Vec::with_capacity(model.muscles.len());
        let mut points = Vec::new();
        let mut special = Vec::new();
        let mut slot_body = Vec::new();
        for m in &model.muscles {
            let err = |reason: String| PathError::Muscle {
                muscle: m.name.clone(),
                reason,
            };
            if m.path.len() < 2 {
                return Err(err(format!(
                    "its path has {} points; at least 2 are needed",
                    m.path.len()
                )));
            }
            let first_point = points.len();
            let first_special = special.len();
            let first_slot = slot_body.len();
            let mut bodies: Vec<usize> = Vec::new();
            let mut coordinates: Vec<usize> = Vec::new();
            for p in &m.path {
                if p.body >= nb {
                    return Err(err(format!(
                        "point '{}' is on body {} of {nb}",
                        p.name, p.body
                    )));
                }
                if !p.location.iter().all(|x| x.is_finite()) {
                    return Err(err(format!("point '{}' has a non-finite location", p.name)));
                }
                let slot = match bodies.iter().position(|&b| b == p.body) {
                    Some(s) => s,
                    None => {
                        bodies.push(p.body);
                        bodies.len() - 1
                    }
                };
                let kind = match &p.kind {
                    PathPointKind::Fixed => None,
                    PathPointKind::Conditional { coordinate, range } => {
                        if *coordinate >= nc {
                            return Err(err(format!(
                                "conditional point '{}' tests coordinate {coordinate} of {nc}",
                                p.name
                            )));
                        }
                        Some(SpecialKind::Conditional {
                            coordinate: *coordinate,
                            range: *range,
                        })
                    }
                    PathPointKind::Moving {
                        location,
                        coordinates: cs,
                    } => {
                        if cs.iter().any(|&c| c >= nc) {
                            return Err(err(format!(
                                "moving point '{}' uses a coordinate out of range",
                                p.name
                            )));
                        }
                        for &c in cs {
                            if !coordinates.contains(&c) {
                                coordinates.push(c);
                            }
                        }
                        Some(SpecialKind::Moving {
                            functions: [
                                AxisFunction::new(&location[0]),
                                AxisFunction::new(&location[1]),
                                AxisFunction::new(&location[2]),
                            ],
                            coordinates: *cs,
                        })
                    }
                };
                if let Some(kind) = kind {
                    special.push(SpecialPoint {
                        point: points.len(),
                        kind,
                    });
                }
                points.push(PointModel {
                    location: p.location,
                    body: index_u32(p.body),
                    slot: index_u32(first_slot + slot),
                });
            }
            // The bodies of the surfaces the path wraps over carry its tangent points.
            let m_index = muscles.len();
            for w in model.wrapping.of_muscle(m_index) {
                let b = model.wrapping.surfaces[w.surface].body;
                if !bodies.contains(&b) {
                    bodies.push(b);
                }
            }
            let mut spanned = Vec::new();
            for (j, joint) in dws.joints.iter().enumerate() {
                let carried: Vec<usize> = (0..bodies.len())
                    .filter(|&s| dws.in_subtree(bodies[s], j))
                    .collect();
                if !carried.is_empty() && carried.len() < bodies.len() && joint.dofs() > 0 {
                    for &c in &joint.coordinates {
                        if !coordinates.contains(&c) {
                            coordinates.push(c);
                        }
                    }
                    spanned.push((j, carried));
                }
            }
            coordinates.sort_unstable();
            slot_body.extend_from_slice(&bodies);
            muscles.push(MuscleModel {
                first_point,
                n_points: m.path.len(),
                first_slot,
                n_slots: bodies.len(),
                spanned,
                coordinates,
                arm_columns: 0..0,
                special: first_special..special.len(),
                conditional: special[first_special..]
                    .iter()
                    .any(|s| matches!(s.kind, SpecialKind::Conditional { .. })),
                moving: 0..0,
            });
        }
        let mut moving = Vec::new();
        for (m, mm) in muscles.iter_mut().enumerate() {
            let first = moving.len();
            for p in &special[mm.special.clone()] {
                if let SpecialKind::Moving { coordinates, .. } = &p.kind {
                    moving.extend(coordinates.iter().map(|&c| (m, c)));
                }
            }
            mm.moving = first..moving.len();
        }
        let nm = muscles.len();
        let np = points.len();
        let ns = slot_body.len();
        let reduced = match coupling {
            Some(cp) => {
                dim("coupling coordinates", cp.n_full(), nc)?;
                Some(ReducedMap::new(dws, cp, nc))
            }
            None => None,
        };
        // Per muscle, the products J_b,r · w_s its reduced moment arms sum, and the columns they
        // fill. A column in which every slot's body has the same Jacobian entry (or none) is left
        // out: its arm is J·Σ_s w_s, exactly 0 since a muscle's unit wrenches sum to zero (its
        // point forces do, and so do their moments, the forces lying along the path), which the
        // sum would only give as round-off (~1e-17 m). Those are the columns of the joints that
        // carry all the muscle's bodies: the torso's for every neck muscle, the cervical levels'
        // for a muscle between skull and hyoid, and so on. Moving points' coordinates add their
        // columns.
        let mut arm_columns = Vec::new();
        let mut products = Vec::new();
        let mut slot_products = vec![0; slot_body.len()];
        let mut moving_reduced = vec![Vec::new(); moving.len()];
        if let Some(rm) = &reduced {
            let mut t = 0;
            for (m, mm) in muscles.iter_mut().enumerate() {
                let bodies = &slot_body[mm.first_slot..mm.first_slot + mm.n_slots];
                let entry =
                    |b: usize, r: usize| rm.columns(b).iter().find(|c| c.0 == r).map(|c| c.1);
                let first_column = arm_columns.len();
                let mut summed = Vec::new();
                for r in 0..rm.n_reduced {
                    let e0 = entry(bodies[0], r);
                    if !bodies.iter().all(|&b| entry(b, r) == e0) {
                        summed.push(r);
                    }
                }
                let mut moved = Vec::new();
                while t < moving.len() && moving[t].0 == m {
                    moved.extend(rm.coordinate_columns[moving[t].1].iter().map(|c| c.0));
                    t += 1;
                }
                for r in 0..rm.n_reduced {
                    if summed.contains(&r) || moved.contains(&r) {
                        arm_columns.push(ArmColumn {
                            reduced: r,
                            full: index_u32(rm.independent[r]),
                            muscle: index_u32(m),
                            store: index_u32(m + r * nm),
                        });
                    }
                }
                for (slot, &b) in bodies.iter().enumerate() {
                    for &(r, e) in rm.columns(b) {
                        if summed.contains(&r) {
                            products.push(ArmProduct {
                                entry: index_u32(e),
                                store: index_u32(m + r * nm),
                            });
                            slot_products[mm.first_slot + slot] += 1;
                        }
                    }
                }
                for (tm, per_term) in moving.iter().zip(moving_reduced.iter_mut()) {
                    if tm.0 == m {
                        *per_term = rm.coordinate_columns[tm.1]
                            .iter()
                            .map(|&(r, v)| (m + r * nm, v))
                            .collect();
                    }
                }
                mm.arm_columns = first_column..arm_columns.len();
            }
        }
        let (body_points, point_bodies) = points_by_body(&points);
        let (body_point_index, body_point_location) = body_points.into_iter().unzip();
        let spans = muscles
            .iter()
            .enumerate()
            .map(|(m, mm)| PathSpan {
                first: index_u32(mm.first_point),
                len: u16::try_from(mm.n_points).expect("a path has fewer than 65536 points"),
                conditional: mm.conditional,
                forces: !mm.moving.is_empty() || model.wrapping.of_muscle(m).next().is_some(),
            })
            .collect();
        let point_slot = points.iter().map(|p| p.slot).collect();
        let slot_partner = pair_muscles(&muscles, &slot_body, &mut products, &mut slot_products);
        let wrapped = if model.wrapping.is_empty() {
            None
        } else {
            Some(Box::new(WrappedMuscles::new(
                model, dws, &muscles, &points, &slot_body, coupling,
            )?))
        };
        let n_reduced = reduced.as_ref().map_or(0, |r| r.n_reduced);
        let slot_load = muscles
            .iter()
            .enumerate()
            .flat_map(|(m, mm)| std::iter::repeat_n(index_u32(m), mm.n_slots))
            .zip(&slot_body)
            .map(|(m, &b)| (index_u32(b), m))
            .collect();
        Ok(PathWorkspace {
            muscles,
            spans,
            points,
            point_slot,
            special,
            body_point_index,
            body_point_location,
            point_bodies,
            slot_load,
            n_bodies: nb,
            arm_bands: arm_bands(&arm_columns),
            arm_columns,
            products,
            slot_products,
            slot_partner,
            moving_reduced,
            length: vec![0.0; nm],
            lengthening_speed: vec![0.0; nm],
            moment_arm: DMatrix::zeros(nm, nc),
            moment_arm_reduced: DMatrix::zeros(nm, n_reduced),
            full_moment_arms: reduced.is_none(),
            reduced,
            point_ground: vec![Vector3::zeros(); np],
            point_active: vec![true; np],
            point_force: vec![Vector3::zeros(); np],
            slot_wrench: vec![SpatialForce::zero(); ns],
            moving_generalized: vec![0.0; moving.len()],
            moving,
            wrapped,
        })
    }

    /// Number of muscles.
    pub fn n_muscles(&self) -> usize {
        self.muscles.len()
    }

    /// Coordinates about which muscle `m` can have a nonzero moment arm (full indices).
    pub fn spanned_coordinates(&self, m: usize) -> &[usize] {
        &self.muscles[m].coordinates
    }

    /// Adds the generalized forces of the moving path points, `tension[m]` (N) times their
    /// per-newton terms, to `tau_full` (full coordinates). With [`Self::add_muscle_wrenches`] this
    /// makes up the muscles' whole action: `Jᵀ w + τ_moving = Rᵀ F`.
    pub fn add_moving_point_forces(
        &self,
        tension: &[f64],
        tau_full: &mut [f64],
    ) -> Result<(), PathError> {
        dim("tension", tension.len(), self.muscles.len())?;
        dim("tau_full", tau_full.len(), self.moment_arm.ncols())?;
        for (&(m, c), &g) in self.moving.iter().zip(&self.moving_generalized) {
            tau_full[c] += g * tension[m];
        }
        Ok(())
    }

    /// Adds each muscle's load on the bodies, `tension[m]` (N) times its unit wrenches, to
    /// `wrench_ground[b]` (ground coordinates about the ground origin, indexed by body).
    pub fn add_muscle_wrenches(
        &self,
        tension: &[f64],
        wrench_ground: &mut [SpatialForce],
    ) -> Result<(), PathError> {
        dim("tension", tension.len(), self.muscles.len())?;
        dim("wrench_ground", wrench_ground.len(), self.n_bodies)?;
        // One flat pass over the slots (muscle order, so each body adds its muscles in order),
        // `wrench += w·t` written out: the SpatialForce operators are calls from this module.
        for (&(b, m), w) in self.slot_load.iter().zip(&self.slot_wrench) {
            let t = tension[m as usize];
            let g = &mut wrench_ground[b as usize];
            g.angular += w.angular * t;
            g.linear += w.linear * t;
        }
        Ok(())
    }
}

/// Points grouped by body, in body order, each group in point order: (flat index, location in
/// the body's frame (m)).
type PointsByBody = Vec<(u32, Vector3<f64>)>;

/// The points grouped by body, and each group's (body, group size).
fn points_by_body(points: &[PointModel]) -> (PointsByBody, Vec<(u32, u32)>) {
    let mut order: Vec<usize> = (0..points.len()).collect();
    order.sort_by_key(|&k| (points[k].body, k));
    let mut bodies: Vec<(u32, u32)> = Vec::new();
    for &k in &order {
        match bodies.last_mut() {
            Some((b, n)) if *b == points[k].body => *n += 1,
            _ => bodies.push((points[k].body, 1)),
        }
    }
    let grouped = order
        .iter()
        .map(|&k| (index_u32(k), points[k].location))
        .collect();
    (grouped, bodies)
}

/// Pairs muscle m with m + 1 when both have the same bodies in the same slot order and the
/// same products (so the same reduced columns): the step then computes the two muscles'
/// products side by side, reading each Jacobian entry once for both. Their arms are stored next
/// to each other (`m + r·n`, column-major), so each pair of sums is one load and one store. The
/// second muscle's products leave the table; returns each slot's partner (`u32::MAX` if none).
/// Every arm still adds its slots' products in slot order, so the sums are the same.
fn pair_muscles(
    muscles: &[MuscleModel],
    slot_body: &[usize],
    products: &mut Vec<ArmProduct>,
    slot_products: &mut [u32],
) -> Vec<u32> {
    let ns = slot_body.len();
    let mut slot_partner = vec![u32::MAX; ns];
    let mut start = vec![0usize; ns + 1];
    for s in 0..ns {
        start[s + 1] = start[s] + slot_products[s] as usize;
    }
    let of_slot = |s: usize| &products[start[s]..start[s + 1]];
    // The products of slot `s` of muscle `m`, with the muscle taken out of the store index.
    let same = |a: usize, b: usize, s: usize, t: usize| {
        let (pa, pb) = (of_slot(s), of_slot(t));
        pa.len() == pb.len()
            && pa
                .iter()
                .zip(pb)
                .all(|(p, q)| p.entry == q.entry && p.store as usize - a == q.store as usize - b)
    };
    let mut dropped = vec![false; ns];
    let mut m = 0;
    while m + 1 < muscles.len() {
        let (a, b) = (&muscles[m], &muscles[m + 1]);
        let slots_a = a.first_slot..a.first_slot + a.n_slots;
        let pairable = a.n_slots == b.n_slots
            && slots_a.clone().any(|s| slot_products[s] > 0)
            && slots_a.clone().all(|s| {
                let t = s - a.first_slot + b.first_slot;
                slot_body[s] == slot_body[t] && same(m, m + 1, s, t)
            });
        if !pairable {
            m += 1;
            continue;
        }
        for s in slots_a {
            let t = s - a.first_slot + b.first_slot;
            slot_partner[s] = index_u32(t);
            dropped[t] = true;
        }
        m += 2;
    }
    let mut kept = Vec::with_capacity(products.len());
    for s in 0..ns {
        if dropped[s] {
            slot_products[s] = 0;
        } else {
            kept.extend_from_slice(&products[start[s]..start[s + 1]]);
        }
    }
    *products = kept;
    slot_partner
}

/// Two slot wrenches side by side, component by component.
#[inline]
fn wrench_pair(a: &SpatialForce, b: &SpatialForce) -> [[f64; 2]; 6] {
    [
        [a.angular.x, b.angular.x],
        [a.angular.y, b.angular.y],
        [a.angular.z, b.angular.z],
        [a.linear.x, b.linear.x],
        [a.linear.y, b.linear.y],
        [a.linear.z, b.linear.z],
    ]
}

/// `e · w` for both wrenches of a pair, each summed as [`SpatialMotion::dot`] sums it
/// (`(ω_x n_x + ω_y n_y) + ω_z n_z`, the same for the linear part, then their sum).
#[inline]
fn dot_pair(e: &SpatialMotion, w: &[[f64; 2]; 6]) -> [f64; 2] {
    let x = [
        e.angular.x,
        e.angular.y,
        e.angular.z,
        e.linear.x,
        e.linear.y,
        e.linear.z,
    ];
    let mut out = [0.0; 2];
    for (l, o) in out.iter_mut().enumerate() {
        let angular = x[0] * w[0][l] + x[1] * w[1][l] + x[2] * w[2][l];
        let linear = x[3] * w[3][l] + x[4] * w[4][l] + x[5] * w[5][l];
        *o = angular + linear;
    }
    out
}

/// The reduced columns that `arm_columns` fill, ascending, each with the range of muscles that
/// have an arm about it.
fn arm_bands(arm_columns: &[ArmColumn]) -> Vec<ArmBand> {
    let mut bands: Vec<ArmBand> = Vec::new();
    let mut columns: Vec<&ArmColumn> = arm_columns.iter().collect();
    columns.sort_by_key(|c| (c.reduced, c.muscle));
    for c in columns {
        let m = c.muscle as usize;
        match bands.last_mut() {
            Some(b) if b.reduced == c.reduced => b.rows.end = m + 1,
            _ => bands.push(ArmBand {
                reduced: c.reduced,
                full: c.full as usize,
                rows: m..m + 1,
            }),
        }
    }
    bands
}

/// An index as stored in the compact per-step tables (models have far fewer than 2³² points,
/// bodies or Jacobian entries).
fn index_u32(i: usize) -> u32 {
    u32::try_from(i).expect("model index fits in u32")
}

fn dim(what: &'static str, got: usize, expected: usize) -> Result<(), PathError> {
    if got == expected {
        Ok(())
    } else {
        Err(PathError::Dynamics(DynamicsError::Dimension {
            what,
            expected,
            got,
        }))
    }
}

/// Lengths, lengthening speeds, moment arms (reduced when the workspace has a coupling, full
/// when [`PathWorkspace::full_moment_arms`] is set), point positions and unit wrenches of every
/// muscle at (q, q̇) (full vectors; with a coupling, q̇ must be `C q̇_r`).
///
/// The work goes in flat passes over all muscles' points, slots and arms (rather than muscle by
/// muscle, whose per-muscle slicing cost as much as the arithmetic); each sum still adds its
/// terms in the same order.
pub fn muscle_paths(
    model: &Model,
    q: &[f64],
    qd: &[f64],
    dws: &mut DynamicsWorkspace,
    pws: &mut PathWorkspace,
) -> Result<(), PathError> {
    straight_paths(model, q, qd, dws, pws)?;
    if pws.wrapped.is_some() {
        wrap_paths(q, qd, dws, pws);
    }
    Ok(())
}

/// Every muscle's path as the polyline through its active points (all of [`muscle_paths`] for a
/// model without wraps, which so runs exactly this).
fn straight_paths(
    model: &Model,
    q: &[f64],
    qd: &[f64],
    dws: &mut DynamicsWorkspace,
    pws: &mut PathWorkspace,
) -> Result<(), PathError> {
    dws.check_model(model)?;
    let nc = dws.n_coordinates();
    dim("q", q.len(), nc)?;
    dim("qd", qd.len(), nc)?;
    dim("muscles", model.muscles.len(), pws.muscles.len())?;
    dim("bodies", dws.n_bodies(), pws.n_bodies)?;
    ensure_positions(dws, q);
    let PathWorkspace {
        muscles,
        spans,
        points,
        point_slot,
        special,
        body_point_index,
        body_point_location,
        point_bodies,
        length,
        lengthening_speed,
        moment_arm,
        moment_arm_reduced,
        full_moment_arms,
        reduced,
        point_ground,
        point_active,
        point_force,
        slot_wrench,
        moving_generalized,
        moving,
        arm_bands,
        products,
        slot_products,
        slot_partner,
        moving_reduced,
        ..
    } = pws;
    let full = *full_moment_arms || reduced.is_none();
    if let Some(rm) = reduced.as_mut() {
        rm.update_jacobians(dws);
    }
    // Every point where its body puts it, body by body with no branch on the point's kind; then
    // the few conditional points' activity and moving points' locations.
    // The poses as a local slice: otherwise its length and address are reloaded for every point
    // (the stores to the points might, for the compiler, change them).
    let x_ground_body = &dws.x_ground_body[..];
    let mut rest = &body_point_index[..];
    let mut locations = &body_point_location[..];
    for &(b, n) in point_bodies.iter() {
        let (these, later) = rest.split_at(n as usize);
        let (at, further) = locations.split_at(n as usize);
        rest = later;
        locations = further;
        // A local copy keeps the pose in registers across the body's points.
        let x = x_ground_body[b as usize];
        for (&k, location) in these.iter().zip(at) {
            point_ground[k as usize] = x.transform_point(location);
        }
    }
    point_active.fill(true);
    for sp in special.iter() {
        match &sp.kind {
            SpecialKind::Conditional { coordinate, range } => {
                point_active[sp.point] = conditional_active(q[*coordinate], range);
            }
            SpecialKind::Moving {
                functions,
                coordinates,
            } => {
                let mut l = Vector3::zeros();
                for i in 0..3 {
                    l[i] = functions[i].eval(q[coordinates[i]]).0;
                }
                let x = &dws.x_ground_body[points[sp.point].body as usize];
                point_ground[sp.point] = x.transform_point(&l);
            }
        }
    }
    // Lengths, point forces and the slots' unit wrenches, muscle by muscle along each path.
    // active_path sets each slot it starts (every slot of a path without conditional points,
    // except a wrap's, which the wraps set); a conditional path's slots are zeroed here.
    for ((span, l), mm) in spans.iter().zip(length.iter_mut()).zip(muscles.iter()) {
        let first = span.first as usize;
        let pts = first..first + span.len as usize;
        if !span.conditional {
            let (slots, ground) = (&point_slot[pts.clone()], &point_ground[pts.clone()]);
            *l = if span.forces {
                active_path::<true>(slots, ground, &mut point_force[pts], slot_wrench)
            } else {
                active_path::<false>(slots, ground, &mut point_force[pts], slot_wrench)
            };
            continue;
        }
        slot_wrench[mm.first_slot..mm.first_slot + mm.n_slots].fill(SpatialForce::zero());
        *l = path_points(
            &point_slot[pts.clone()],
            &point_ground[pts.clone()],
            &point_active[pts.clone()],
            &mut point_force[pts],
            slot_wrench,
        );
    }
    // Moving-point terms (the point slides on its body), in muscle and path order.
    let mut terms = moving_generalized.iter_mut();
    for sp in special.iter() {
        if let SpecialKind::Moving {
            functions,
            coordinates,
        } = &sp.kind
        {
            let r = &dws.x_ground_body[points[sp.point].body as usize].rotation;
            for i in 0..3 {
                let slope = functions[i].eval(q[coordinates[i]]).1;
                if let Some(g) = terms.next() {
                    *g = point_force[sp.point].dot(&r.column(i)) * slope;
                }
            }
        }
    }
    if let Some(rm) = reduced.as_ref() {
        // R_r[m, r] = Σ_slots J_b,r · w_s, each arm adding its slots in order, over the
        // precomputed products (structural zeros and columns that sum to zero left out),
        // grouped by slot so that each wrench is read once; then the moving-point terms. The
        // sums go straight into the matrix, whose bands are zeroed first (the entries outside
        // them are zero from the start and never written).
        let nm = spans.len();
        let stored = moment_arm_reduced.as_mut_slice();
        for band in arm_bands.iter() {
            stored[band.reduced * nm..][band.rows.clone()].fill(0.0);
        }
        let mut rest = &products[..];
        let slots = slot_products.iter().zip(slot_partner.iter());
        for (w, (&n, &partner)) in slot_wrench.iter().zip(slots) {
            let (these, later) = rest.split_at(n as usize);
            rest = later;
            if let Some(w2) = slot_wrench.get(partner as usize) {
                // The same products for the next muscle, side by side (its arms are stored
                // next to these).
                let w = wrench_pair(w, w2);
                for p in these {
                    let d = dot_pair(&rm.entries[p.entry as usize], &w);
                    let s = &mut stored[p.store as usize..p.store as usize + 2];
                    s[0] += d[0];
                    s[1] += d[1];
                }
                continue;
            }
            // A local copy keeps the wrench in registers across the products.
            let w = *w;
            for p in these {
                stored[p.store as usize] += rm.entries[p.entry as usize].dot(&w);
            }
        }
        for (per_term, &g) in moving_reduced.iter().zip(moving_generalized.iter()) {
            for &(store, v) in per_term {
                stored[store] += v * g;
            }
        }
        // l̇ = −Σ_r R_r[m, r] q̇_r, summed in column order, a band at a time. The band's zeros
        // change no sum (x − 0·q̇ is x, and a sum that starts at +0 never becomes −0), so each
        // speed has the bits of the sum over its own arms only.
        lengthening_speed.fill(0.0);
        for band in arm_bands.iter() {
            let qd_r = qd[band.full];
            let column = &stored[band.reduced * nm..][band.rows.clone()];
            for (l, &a) in lengthening_speed[band.rows.clone()].iter_mut().zip(column) {
                *l -= a * qd_r;
            }
        }
    }
    if full {
        for (m, mm) in muscles.iter().enumerate() {
            let slots = &slot_wrench[mm.first_slot..mm.first_slot + mm.n_slots];
            for &c in &mm.coordinates {
                moment_arm[(m, c)] = 0.0;
            }
            for (j, carried) in &mm.spanned {
                let mut w = SpatialForce::zero();
                for &s in carried {
                    w += slots[s];
                }
                let joint = &dws.joints[*j];
                let kin = &dws.joint_kinematics[*j];
                for (d, &c) in joint.coordinates.iter().enumerate() {
                    moment_arm[(m, c)] += kin.s_ground[d].dot(&w);
                }
            }
            for t in mm.moving.clone() {
                let c = moving[t].1;
                moment_arm[(m, c)] += moving_generalized[t];
            }
            if reduced.is_none() {
                let mut speed = 0.0;
                for &c in &mm.coordinates {
                    speed -= moment_arm[(m, c)] * qd[c];
                }
                lengthening_speed[m] = speed;
            }
        }
    }
    Ok(())
}

/// Replaces the wrapped muscles' straight results by their wrapped ones (after
/// [`straight_paths`], at the same state).
#[cold]
#[inline(never)]
fn wrap_paths(q: &[f64], qd: &[f64], dws: &DynamicsWorkspace, pws: &mut PathWorkspace) {
    let full = pws.full_moment_arms || pws.reduced.is_none();
    let PathWorkspace {
        muscles,
        points,
        special,
        length,
        lengthening_speed,
        moment_arm,
        moment_arm_reduced,
        reduced,
        point_ground,
        point_active,
        point_force,
        slot_wrench,
        moving_generalized,
        arm_columns,
        wrapped,
        ..
    } = pws;
    let Some(wm) = wrapped.as_mut() else { return };
    wm.finish(
        WrapOutputs {
            length,
            lengthening_speed,
            moment_arm,
            moment_arm_reduced,
            point_force,
            slot_wrench,
            moving_generalized,
        },
        WrapStructure {
            muscles,
            points,
            special,
            arm_columns,
            point_ground,
            point_active,
            reduced: reduced.is_some(),
            full,
        },
        dws,
        q,
        qd,
    );
}

/// What [`WrappedMuscles::finish`] overwrites for the wrapped muscles.
struct WrapOutputs<'a> {
    length: &'a mut [f64],
    lengthening_speed: &'a mut [f64],
    moment_arm: &'a mut DMatrix<f64>,
    moment_arm_reduced: &'a mut DMatrix<f64>,
    point_force: &'a mut [Vector3<f64>],
    slot_wrench: &'a mut [SpatialForce],
    moving_generalized: &'a mut [f64],
}

/// The path structure and point positions [`WrappedMuscles::finish`] reads.
struct WrapStructure<'a> {
    muscles: &'a [MuscleModel],
    points: &'a [PointModel],
    special: &'a [SpecialPoint],
    arm_columns: &'a [ArmColumn],
    point_ground: &'a [Vector3<f64>],
    point_active: &'a [bool],
    /// Whether the reduced moment arms are computed.
    reduced: bool,
    /// Whether the full moment arms are computed.
    full: bool,
}

/// One muscle's path from its points' ground positions and activity: fills their unit-tension
/// forces, adds each active point's wrench to its body slot in `slots` (all muscles' slots,
/// zeroed by the caller),
/// and returns the path length (m).
///
/// One pass over the points: a point's force `u_out − u_in` is complete once the next active
/// point is known, and its wrench is added then, so the slots receive their points in path
/// order (the same sums as a separate pass would form).
fn path_points(
    point_slot: &[u32],
    ground: &[Vector3<f64>],
    active: &[bool],
    force: &mut [Vector3<f64>],
    slots: &mut [SpatialForce],
) -> f64 {
    let mut total = 0.0;
    // The last active point so far: index, position and force (its outgoing term pending).
    let mut prev: Option<(usize, Vector3<f64>, Vector3<f64>)> = None;
    for (k, (&p, &is_active)) in ground.iter().zip(active).enumerate() {
        if !is_active {
            force[k] = Vector3::zeros();
            continue;
        }
        let mut f = Vector3::zeros();
        if let Some((i, pi, mut fi)) = prev {
            let d = p - pi;
            let len = d.norm();
            total += len;
            if len > 1e-12 {
                let u = d / len;
                fi += u;
                f -= u;
            }
            force[i] = fi;
            add_point_force(&mut slots[point_slot[i] as usize], &pi, &fi);
        }
        prev = Some((k, p, f));
    }
    if let Some((i, pi, fi)) = prev {
        force[i] = fi;
        add_point_force(&mut slots[point_slot[i] as usize], &pi, &fi);
    }
    total
}

/// [`path_points`] for a path whose points are all active: the same forces, wrenches and
/// length to the bit, without tracking the last active point. A point's force is
/// `(0 − u_in) + u_out` as there (an absent or degenerate segment's `u` is zero: adding or
/// subtracting +0 changes no value that path_points forms, which is never −0).
///
/// A muscle's slots are numbered in the order its path first reaches their bodies, so a point
/// whose slot is the next unreached one starts that slot: the slot is set to `0 + (p × f, f)`,
/// the sums `+=` into a zeroed slot forms, without the zeroing pass or the load. `FORCES`:
/// whether the point forces are stored.
fn active_path<const FORCES: bool>(
    point_slot: &[u32],
    ground: &[Vector3<f64>],
    force: &mut [Vector3<f64>],
    slots: &mut [SpatialForce],
) -> f64 {
    let mut total = 0.0;
    let mut u_in = Vector3::zeros();
    let n = ground.len().min(point_slot.len()).min(force.len());
    let mut unreached = point_slot.first().copied().unwrap_or(0);
    for k in 0..n {
        let p = ground[k];
        let mut u_out = Vector3::zeros();
        if k + 1 < n {
            let d = ground[k + 1] - p;
            let len = d.norm();
            total += len;
            if len > 1e-12 {
                u_out = d / len;
            }
        }
        let mut f = Vector3::zeros();
        f -= u_in;
        f += u_out;
        if FORCES {
            force[k] = f;
        }
        let s = point_slot[k];
        let w = &mut slots[s as usize];
        if s == unreached {
            unreached += 1;
            *w = SpatialForce {
                angular: Vector3::zeros() + p.cross(&f),
                linear: Vector3::zeros() + f,
            };
        } else {
            add_point_force(w, &p, &f);
        }
        u_in = u_out;
    }
    total
}

/// `w += (p × f, f)`: the wrench of force `f` at point `p` added to `w`, as
/// `w += SpatialForce::from_point_force(p, f)` sums it, written out so that it is inlined (the
/// operator is a call from this module).
#[inline]
fn add_point_force(w: &mut SpatialForce, p: &Vector3<f64>, f: &Vector3<f64>) {
    w.angular += p.cross(f);
    w.linear += f;
}

/// OpenSim's test of a `ConditionalPathPoint`: active while the coordinate is within its range,
/// widened by 1e-5 (rad or m) at both ends.
fn conditional_active(value: f64, range: &[f64; 2]) -> bool {
    value >= range[0] - 1e-5 && value <= range[1] + 1e-5
}

/// Step of the central differences that give a wrapped path's moment arms (rad or m).
///
/// A wrapped length is OpenSim's, and OpenSim's is not stationary in its tangent points (the
/// cylinder's are slid by a heuristic, the ellipsoid's converge to a tolerance, the ellipsoid's
/// curve is a polyline), so the virtual work of the tension at fixed tangent points (OpenSim's
/// `computeMomentArm`) is not `−∂l/∂q`; the difference `−(l(q + h) − l(q − h))/2h` is, to
/// O(h²) and the round-off of l over h (about 1e-10 m for the arm models).
pub const WRAP_DIFFERENCE_STEP: f64 = 1e-6;

/// A path point of a wrapped muscle, as the differences re-evaluate it.
#[derive(Debug, Clone)]
struct WrapPoint {
    body: usize,
    /// Its flat slot.
    slot: usize,
    location: Vector3<f64>,
    kind: Option<SpecialKind>,
}

/// One muscle whose path has wraps.
#[derive(Debug, Clone)]
struct WrappedMuscle {
    muscle: usize,
    /// Its first point in the flat point arrays.
    first_point: usize,
    points: Vec<WrapPoint>,
    /// Body and surface pose in the body of each wrap, in `PathWrapSet` order.
    wrap_frames: Vec<(usize, Transform)>,
    /// The wraps with their surfaces' poses in ground, updated per evaluation.
    inputs: Vec<WrapInput>,
    /// Flat slot of each wrap's body.
    wrap_slots: Vec<usize>,
    /// Its slots in the flat slot arrays.
    slots: std::ops::Range<usize>,
    /// The path at the state of the last [`muscle_paths`].
    path: WrappedPath,
}

/// The wrapped muscles of a model, with what their moment-arm differences need.
#[derive(Debug, Clone)]
struct WrappedMuscles {
    muscles: Vec<WrappedMuscle>,
    /// Kinematics at the states displaced forwards and backwards: two workspaces, so that the
    /// muscles differenced along one direction after another share each side's kinematics
    /// (the workspace keeps them while q is bitwise the same).
    dws: DynamicsWorkspace,
    dws_minus: DynamicsWorkspace,
    q: Vec<f64>,
    ground: Vec<Vector3<f64>>,
    active: Vec<bool>,
    path: WrappedPath,
    /// Per reduced coordinate, its column of the coupling: (full coordinate, C entry).
    directions: Vec<Vec<(usize, f64)>>,
}

impl WrappedMuscles {
    fn new(
        model: &Model,
        dws: &DynamicsWorkspace,
        muscles: &[MuscleModel],
        points: &[PointModel],
        slot_body: &[usize],
        coupling: Option<&Coupling>,
    ) -> Result<Self, PathError> {
        let mut wrapped = Vec::new();
        let (mut max_points, mut max_wraps) = (0, 0);
        for (m, (mu, mm)) in model.muscles.iter().zip(muscles).enumerate() {
            let wraps: Vec<_> = model.wrapping.of_muscle(m).collect();
            if wraps.is_empty() {
                continue;
            }
            let slots = mm.first_slot..mm.first_slot + mm.n_slots;
            let mut wrap_frames = Vec::new();
            let mut inputs = Vec::new();
            let mut wrap_slots = Vec::new();
            for w in wraps {
                let s = &model.wrapping.surfaces[w.surface];
                let x_body_surface = Transform::from_isometry(&s.x_body_surface);
                wrap_frames.push((s.body, x_body_surface));
                let slot = slots
                    .clone()
                    .find(|&k| slot_body[k] == s.body)
                    .expect("every wrap body has a slot");
                wrap_slots.push(slot);
                inputs.push(WrapInput {
                    surface: w.surface,
                    shape: s.shape,
                    quadrant: s.quadrant,
                    method: w.method,
                    range: w.range,
                    active: s.active,
                    x_ground_surface: Transform::identity(),
                });
            }
            let points = mu
                .path
                .iter()
                .enumerate()
                .map(|(j, p)| WrapPoint {
                    body: p.body,
                    slot: points[mm.first_point + j].slot as usize,
                    location: p.location,
                    kind: match &p.kind {
                        PathPointKind::Fixed => None,
                        PathPointKind::Conditional { coordinate, range } => {
                            Some(SpecialKind::Conditional {
                                coordinate: *coordinate,
                                range: *range,
                            })
                        }
                        PathPointKind::Moving {
                            location,
                            coordinates,
                        } => Some(SpecialKind::Moving {
                            functions: [
                                AxisFunction::new(&location[0]),
                                AxisFunction::new(&location[1]),
                                AxisFunction::new(&location[2]),
                            ],
                            coordinates: *coordinates,
                        }),
                    },
                })
                .collect::<Vec<_>>();
            max_points = max_points.max(points.len());
            max_wraps = max_wraps.max(inputs.len());
            wrapped.push(WrappedMuscle {
                muscle: m,
                first_point: mm.first_point,
                path: WrappedPath::with_capacity(points.len(), inputs.len()),
                points,
                wrap_frames,
                inputs,
                wrap_slots,
                slots,
            });
        }
        let directions = match coupling {
            Some(cp) => {
                let mut d = vec![Vec::new(); cp.n_reduced()];
                for &(i, r, v) in &cp.entries {
                    d[r].push((i, v));
                }
                d
            }
            None => Vec::new(),
        };
        Ok(WrappedMuscles {
            muscles: wrapped,
            dws: dws.clone(),
            dws_minus: dws.clone(),
            q: vec![0.0; dws.n_coordinates()],
            ground: vec![Vector3::zeros(); max_points],
            active: vec![true; max_points],
            path: WrappedPath::with_capacity(max_points, max_wraps),
            directions,
        })
    }

    /// The wrapped lengths, point forces and slot wrenches at the kinematics of `dws`, from the
    /// points' ground positions and activity.
    fn apply(
        &mut self,
        dws: &DynamicsWorkspace,
        point_ground: &[Vector3<f64>],
        point_active: &[bool],
        length: &mut [f64],
        point_force: &mut [Vector3<f64>],
        slot_wrench: &mut [SpatialForce],
    ) {
        for wm in &mut self.muscles {
            set_surface_poses(&mut wm.inputs, &wm.wrap_frames, &dws.x_ground_body);
            let pts = wm.first_point..wm.first_point + wm.points.len();
            length[wm.muscle] = wrapped_path(
                &point_ground[pts.clone()],
                &point_active[pts.clone()],
                &wm.inputs,
                &mut wm.path,
            );
            // Unit tension pulls each vertex along its straight neighbours (none across a
            // curve); a tangent point's pull is a load on its surface's body.
            point_force[pts].fill(Vector3::zeros());
            slot_wrench[wm.slots.clone()].fill(SpatialForce::zero());
            let v = &wm.path.vertices;
            let unit = |i: usize| {
                let d = v[i + 1].1 - v[i].1;
                let n = d.norm();
                if n > 1e-12 { d / n } else { Vector3::zeros() }
            };
            for i in 0..v.len() {
                let mut f = Vector3::zeros();
                if i > 0 && !wm.path.is_curve(i - 1) {
                    f -= unit(i - 1);
                }
                if i + 1 < v.len() && !wm.path.is_curve(i) {
                    f += unit(i);
                }
                let slot = match v[i].0 {
                    Vertex::Point(k) => {
                        point_force[wm.first_point + k] = f;
                        wm.points[k].slot
                    }
                    Vertex::Tangent { wrap, .. } => wm.wrap_slots[wrap],
                };
                add_point_force(&mut slot_wrench[slot], &v[i].1, &f);
            }
        }
    }

    /// Replaces the wrapped muscles' straight results by their wrapped ones: lengths, point
    /// forces, slot wrenches and moving-point terms from the wrapped path, moment arms (reduced,
    /// full, as computed for all muscles) by central differences, and speeds `−R q̇`.
    fn finish(
        &mut self,
        out: WrapOutputs,
        st: WrapStructure,
        dws: &DynamicsWorkspace,
        q: &[f64],
        qd: &[f64],
    ) {
        self.apply(
            dws,
            st.point_ground,
            st.point_active,
            out.length,
            out.point_force,
            out.slot_wrench,
        );
        for k in 0..self.muscles.len() {
            let m = self.muscles[k].muscle;
            let mm = &st.muscles[m];
            // Moving-point terms with the wrapped path's point forces.
            let mut t = mm.moving.start;
            for sp in &st.special[mm.special.clone()] {
                if let SpecialKind::Moving {
                    functions,
                    coordinates,
                } = &sp.kind
                {
                    let r = &dws.x_ground_body[st.points[sp.point].body as usize].rotation;
                    for i in 0..3 {
                        let slope = functions[i].eval(q[coordinates[i]]).1;
                        out.moving_generalized[t] =
                            out.point_force[sp.point].dot(&r.column(i)) * slope;
                        t += 1;
                    }
                }
            }
            if st.reduced {
                let stored = out.moment_arm_reduced.as_mut_slice();
                let mut speed = 0.0;
                for c in mm.arm_columns.clone() {
                    let column = st.arm_columns[c];
                    let direction = std::mem::take(&mut self.directions[column.reduced]);
                    let a = self.difference(k, q, &direction);
                    self.directions[column.reduced] = direction;
                    stored[column.store as usize] = a;
                    speed -= a * qd[column.full as usize];
                }
                out.lengthening_speed[m] = speed;
            }
            if st.full {
                let mut speed = 0.0;
                for &c in &mm.coordinates {
                    let a = self.difference(k, q, &[(c, 1.0)]);
                    out.moment_arm[(m, c)] = a;
                    speed -= a * qd[c];
                }
                if !st.reduced {
                    out.lengthening_speed[m] = speed;
                }
            }
        }
    }

    /// `−(l(q + h·d) − l(q − h·d))/2h` for wrapped muscle `k` along direction `d` (full
    /// coordinates, sparse).
    fn difference(&mut self, k: usize, q: &[f64], direction: &[(usize, f64)]) -> f64 {
        let h = WRAP_DIFFERENCE_STEP;
        let plus = self.length_at(k, q, direction, h);
        let minus = self.length_at(k, q, direction, -h);
        -(plus - minus) / (2.0 * h)
    }

    /// Wrapped muscle `k`'s length at `q + step·d` (m).
    fn length_at(&mut self, k: usize, q: &[f64], direction: &[(usize, f64)], step: f64) -> f64 {
        self.q.copy_from_slice(q);
        for &(i, v) in direction {
            self.q[i] += step * v;
        }
        let dws = if step > 0.0 {
            &mut self.dws
        } else {
            &mut self.dws_minus
        };
        ensure_positions(dws, &self.q);
        let wm = &mut self.muscles[k];
        let x = &dws.x_ground_body;
        for (j, p) in wm.points.iter().enumerate() {
            let (g, a) = point_at(p, x, &self.q);
            self.ground[j] = g;
            self.active[j] = a;
        }
        set_surface_poses(&mut wm.inputs, &wm.wrap_frames, x);
        let n = wm.points.len();
        wrapped_path(
            &self.ground[..n],
            &self.active[..n],
            &wm.inputs,
            &mut self.path,
        )
    }
}

/// Ground position (m) and activity of a path point at the kinematics `x` and coordinates `q`.
fn point_at(p: &WrapPoint, x: &[Transform], q: &[f64]) -> (Vector3<f64>, bool) {
    let xb = &x[p.body];
    match &p.kind {
        None => (xb.transform_point(&p.location), true),
        Some(SpecialKind::Conditional { coordinate, range }) => (
            xb.transform_point(&p.location),
            conditional_active(q[*coordinate], range),
        ),
        Some(SpecialKind::Moving {
            functions,
            coordinates,
        }) => {
            let mut l = Vector3::zeros();
            for i in 0..3 {
                l[i] = functions[i].eval(q[coordinates[i]]).0;
            }
            (xb.transform_point(&l), true)
        }
    }
}

/// Each wrap's surface pose in ground from its body's.
fn set_surface_poses(inputs: &mut [WrapInput], frames: &[(usize, Transform)], x: &[Transform]) {
    for (input, (body, x_body_surface)) in inputs.iter_mut().zip(frames) {
        input.x_ground_surface = x[*body].compose(x_body_surface);
    }
}
