//! Inspect a model at one state: every muscle's length, lengthening speed, moment arms and force
//! bounds, and the inverse-dynamics generalized forces — what `aviator-neck inspect` prints, for
//! users debugging a model and for the OpenSim cross-checks (`tests/python/test_opensim_*.py`).
//!
//! The state is given by the independent coordinates only (value (rad or m), speed, acceleration);
//! the model's couplers complete the coupled ones exactly (`q = q0 + C q_r`, `q̇ = C q̇_r`,
//! `q̈ = C q̈_r`, [`Coupling`](crate::dynamics::Coupling)), and locked coordinates stay at their
//! default value with zero speed, as OpenSim holds them. A coupled or locked coordinate may also be
//! given if its value agrees with the one it gets anyway (so a full pose exported from OpenSim can
//! be pasted back); otherwise it is an error naming the coordinate that drives it.
//!
//! ## Gravity and its frame
//!
//! The simulator takes the aircraft's load factor in aerospace body axes and maps it to the model's
//! ground, which it treats as the seat frame (x anterior, y up, z right, OpenSim's convention):
//! specific force = [`aircraft_to_model`]`(n)`·g0, gravity = −specific force. Inspect does the same
//! on the bare model, so [`Gravity::LoadFactor`] refers to the **.osim's ground frame taken as the
//! seat**: level flight (0, 0, −1) g is gravity (0, −9.80665, 0) m/s² in ground, which is exactly
//! the HYOID file's own `<gravity>`, so the default reproduces OpenSim on that file. A model whose
//! ground is not y-up, or whose file states another gravity, is inspected under its own gravity
//! with [`Gravity::Ground`] (the report always lists the file's gravity beside the one used).
//! The seat does not rotate here (zero angular velocity and acceleration), as in an OpenSim ground.
//!
//! ## Static optimisation
//!
//! On request ([`Request::static_optimization`]) the report adds the muscle forces that minimise
//! the sum of squared activations Σ aᵢ², aᵢ ∈ [a_min, 1], with one reserve actuator rⱼ per
//! independent coordinate weighted w_res (the simulator's default 10⁶ per (N·m)²), subject to
//! `R F + r = τ_required,reduced`: OpenSim's StaticOptimization criterion (activation exponent 2)
//! with reserves whose optimal force is 1/√w_res. (With a_min = 0 this is Σ ((F − F_min)/(F_max
//! − F_min))²; the HYOID muscles have a_min = 0.01, and then the activation, not the fraction of the
//! force range, is what OpenSim squares.) A muscle's force is affine in its activation,
//! F = offset + a·S, so with x = a·S the problem is the load-sharing problem of the Σ (F/F_max)²
//! criterion in x, with bounds [a_min·S, S] and τ shifted by R·offset; both solvers solve it
//! ([`SoReport`] gives both answers). Two muscle models ([`SoMuscles`]):
//!
//! * [`SoMuscles::Full`], ours: offset = F0·f_PE·cos α (the passive force), S = F0·f_L·f_V·cos α.
//! * [`SoMuscles::OpenSim`], what OpenSim 4.6's StaticOptimization does with
//!   `DeGrooteFregly2016Muscle` (checked on the HYOID model): it overrides each muscle's tension
//!   with a·S, S from `calcInextensibleTendonActiveFiberForce(s, 1)`, which for that class is the
//!   active fibre force *along the fibre*, so offset = 0 (no passive force) and S = F0·f_L·f_V
//!   (no cos α). For comparing with OpenSim like for like.

use std::collections::BTreeMap;

use nalgebra::Vector3;
use serde::Serialize;
use thiserror::Error;

use crate::dynamics::{
    BaseMotion, CoordinateRole, CouplingMode, DynamicsWorkspace, ReducedDynamics, RequiredForces,
    required_forces,
};
use crate::load_sharing::{Criterion, LoadSharing, Settings, SolverKind};
use crate::model::{Model, MotionType};
use crate::muscle::hill::{HillMuscle, hill_muscles};
use crate::muscle::path::{PathWorkspace, muscle_paths};
use crate::sim::{STANDARD_GRAVITY, aircraft_to_model};

/// Relative agreement required of a coupled or locked coordinate's given value with the one the
/// couplers give it (the values of a pose exported with 17 significant digits agree to ~1e-16).
const CONSISTENCY_TOLERANCE: f64 = 1e-9;

/// What is wrong with an inspect request, naming the coordinate, muscle or stage.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum InspectError {
    /// A name that is not one of the model's coordinates.
    #[error("unknown coordinate '{name}'; the model's coordinates are: {valid}")]
    UnknownCoordinate {
        /// The name given.
        name: String,
        /// The valid names, comma-separated (independent ones first).
        valid: String,
    },
    /// A value outside the coordinate's range.
    #[error("{name} = {value} {unit} is outside the coordinate's range [{min}, {max}] {unit}")]
    OutOfRange {
        /// Coordinate name.
        name: String,
        /// The value given.
        value: f64,
        /// Lower end of the range.
        min: f64,
        /// Upper end of the range.
        max: f64,
        /// rad or m.
        unit: &'static str,
    },
    /// A coupled or locked coordinate given a value it cannot take.
    #[error("{what} of '{name}' = {value} disagrees with {expected}: {reason}")]
    NotIndependent {
        /// Coordinate name.
        name: String,
        /// value, speed or acceleration.
        what: &'static str,
        /// The value given.
        value: f64,
        /// The value the model gives it.
        expected: f64,
        /// Why (which coordinate drives it, or that it is locked).
        reason: String,
    },
    /// The same coordinate given twice.
    #[error("{what} of '{name}' is given twice")]
    Duplicate {
        /// Coordinate name.
        name: String,
        /// value, speed or acceleration.
        what: &'static str,
    },
    /// A value that is NaN or infinite.
    #[error("{what} = {value} is not finite")]
    NotFinite {
        /// What the value is.
        what: String,
        /// The value.
        value: f64,
    },
    /// The model cannot be inspected (dynamics, paths or muscles), or a stage failed.
    #[error("{stage}: {reason}")]
    Model {
        /// The stage.
        stage: &'static str,
        /// What went wrong.
        reason: String,
    },
}

fn stage<E: std::fmt::Display>(stage: &'static str) -> impl FnOnce(E) -> InspectError {
    move |e| InspectError::Model {
        stage,
        reason: e.to_string(),
    }
}

/// The gravity the inspected state is under (see the module docs for the frame).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Gravity {
    /// Specific force at the seat over g0, aircraft body axes (x forward, y right, z down) (g);
    /// level flight is (0, 0, −1). Mapped to the model's ground as the simulator maps it.
    LoadFactor(Vector3<f64>),
    /// Gravitational acceleration in the model's ground frame (m/s²) (e.g. the file's own,
    /// [`Model::gravity`]).
    Ground(Vector3<f64>),
}

impl Default for Gravity {
    fn default() -> Self {
        Gravity::LoadFactor(Vector3::new(0.0, 0.0, -1.0))
    }
}

impl Gravity {
    /// Gravity in the model's ground frame (m/s²).
    pub fn in_ground(&self) -> Vector3<f64> {
        match self {
            Gravity::LoadFactor(n) => -aircraft_to_model(n) * STANDARD_GRAVITY,
            Gravity::Ground(g) => *g,
        }
    }
}

/// One state to inspect. Coordinates not listed take their default value (independent ones) and
/// zero speed and acceleration.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Request {
    /// Coordinate values, (name, value (rad or m)).
    pub pose: Vec<(String, f64)>,
    /// Coordinate speeds, (name, speed (rad/s or m/s)).
    pub speed: Vec<(String, f64)>,
    /// Coordinate accelerations, (name, acceleration (rad/s² or m/s²)).
    pub acceleration: Vec<(String, f64)>,
    /// Gravity the model is under.
    pub gravity: Gravity,
    /// Also solve the static optimisation with this muscle model (module docs).
    pub static_optimization: Option<SoMuscles>,
}

/// The muscle model of the static optimisation (module docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum SoMuscles {
    /// F = F0·f_PE·cos α + a·F0·f_L·f_V·cos α: the rigid-tendon Hill model of the simulator.
    Full,
    /// F = a·F0·f_L·f_V: OpenSim's StaticOptimization with DeGrooteFregly2016Muscle.
    #[serde(rename = "opensim")]
    OpenSim,
}

/// One muscle's static-optimisation answer.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SoMuscleReport {
    /// Muscle name.
    pub name: String,
    /// Force, fast solver (N).
    pub force: f64,
    /// Activation, fast solver (1).
    pub activation: f64,
    /// Force, Clarabel (N).
    pub force_clarabel: f64,
    /// Force at zero activation (the offset) (N).
    pub force_offset: f64,
    /// Force per unit activation S (N).
    pub strength: f64,
}

/// The static optimisation of one state (module docs). A muscle without fibre quantities
/// (`fiber_error`) is slack and takes no force.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SoReport {
    /// Muscle model used.
    pub muscles: SoMuscles,
    /// Reserve weight w_res [1/(N·m)²]: OpenSim reserves of optimal force 1/√w_res are alike.
    pub reserve_weight: f64,
    /// Minimum activation of each muscle is the model's; this is the largest of them (1).
    pub minimum_activation: f64,
    /// Per muscle, model order.
    pub forces: Vec<SoMuscleReport>,
    /// Reserve torque on each independent coordinate, fast solver (N·m or N).
    pub reserve: BTreeMap<String, f64>,
    /// Reserve torque on each independent coordinate, Clarabel (N·m or N).
    pub reserve_clarabel: BTreeMap<String, f64>,
    /// Σ a², fast solver (1).
    pub sum_activation_squared: f64,
    /// Largest |F_fast − F_Clarabel| over the muscles (N).
    pub solver_difference: f64,
}

/// One coordinate of the report.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CoordinateReport {
    /// Coordinate name.
    pub name: String,
    /// `independent`, `coupled` or `locked`.
    pub role: &'static str,
    /// Whether the coordinate is independent (a column of the reduced description).
    pub independent: bool,
    /// Unit of the value: rad or m (speeds per s, accelerations per s², forces N·m or N).
    pub unit: &'static str,
    /// Value (rad or m).
    pub value: f64,
    /// Speed (rad/s or m/s).
    pub speed: f64,
    /// Acceleration (rad/s² or m/s²).
    pub acceleration: f64,
    /// Inverse dynamics of the rigid bodies alone, under gravity, ignoring constraint forces:
    /// what OpenSim's `InverseDynamicsSolver` returns with every force element disabled
    /// (N·m or N).
    pub inverse_dynamics: f64,
    /// Generalized force of the passive elements (bushings) (N·m or N).
    pub passive: f64,
    /// Generalized force the actuators must supply, `inverse_dynamics − passive`: OpenSim's
    /// inverse dynamics with the bushings enabled and the muscles disabled (N·m or N).
    pub required: f64,
    /// For an independent coordinate, the required force in reduced coordinates, `(Cᵀ required)`
    /// at its column: the torque muscles and reserves must supply about it once the couplers
    /// carry the coupled coordinates with it (what load sharing balances) (N·m or N).
    pub required_reduced: Option<f64>,
}

/// One muscle of the report (rigid tendon, De Groote 2016 curves, fatigue capacity 1).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MuscleReport {
    /// Muscle name.
    pub name: String,
    /// Musculotendon length (m).
    pub length: f64,
    /// Musculotendon lengthening speed (m/s).
    pub lengthening_speed: f64,
    /// Moment arm −∂l/∂q_r about each independent coordinate, the coupled ones moving with it
    /// (OpenSim's `computeMomentArm`) (m, or 1 for a translation).
    pub moment_arm: BTreeMap<String, f64>,
    /// Fibre length over optimal fibre length l̃ (1).
    pub normalized_fiber_length: Option<f64>,
    /// Fibre lengthening speed over (maximum contraction velocity × optimal fibre length) (1).
    pub normalized_fiber_velocity: Option<f64>,
    /// Cosine of the pennation angle (1).
    pub cos_pennation: Option<f64>,
    /// Passive force along the tendon, F0·f_PE·cos α (N).
    pub passive_force: Option<f64>,
    /// Active force along the tendon at full activation, F0·f_L·f_V·cos α (N).
    pub active_force_max: Option<f64>,
    /// Smallest force, at the minimum activation (N).
    pub f_min: Option<f64>,
    /// Largest force, at full activation (N).
    pub f_max: Option<f64>,
    /// Why the fibre quantities above are absent (`null`): with a rigid tendon a musculotendon
    /// no longer than its tendon slack length has no fibre length (the simulator stops there;
    /// inspect reports it and carries on).
    pub fiber_error: Option<String>,
}

/// Everything inspect reports for one state.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Report {
    /// Model name.
    pub model: String,
    /// Gravity used, model ground frame (m/s²).
    pub gravity: [f64; 3],
    /// Gravity stated in the model file, ground frame (m/s²) (unused unless chosen).
    pub model_gravity: [f64; 3],
    /// Load factor used, aircraft body axes (g), when gravity was given as one.
    pub load_factor: Option<[f64; 3]>,
    /// Names of the independent coordinates, in reduced order (the moment arms' keys).
    pub independent_coordinates: Vec<String>,
    /// Every coordinate, in model order.
    pub coordinates: Vec<CoordinateReport>,
    /// Every muscle, in model order.
    pub muscles: Vec<MuscleReport>,
    /// The static optimisation, when requested.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub static_optimization: Option<SoReport>,
}

/// Reduced values, and the (full index, value) pairs given to coupled or locked coordinates.
type Gathered = (Vec<f64>, Vec<(usize, f64)>);

/// A model with everything needed to inspect it, built once and reused for many states.
#[derive(Debug, Clone)]
pub struct Inspector {
    model: Model,
    reduced: ReducedDynamics,
    dws: DynamicsWorkspace,
    pws: PathWorkspace,
    hill: Vec<HillMuscle>,
}

fn unit(model: &Model, i: usize) -> &'static str {
    match model.coordinates[i].motion_type {
        MotionType::Translational => "m",
        MotionType::Rotational => "rad",
        // A coupled coordinate has its driver's unit (the depth bound guards against a cycle,
        // which the coupling rejects anyway).
        MotionType::Coupled => {
            let mut c = i;
            for _ in 0..model.coordinates.len() {
                match model.couplers.iter().find(|k| k.dependent == c) {
                    Some(k) if !k.independent.is_empty() => c = k.independent[0],
                    _ => break,
                }
                if model.coordinates[c].motion_type != MotionType::Coupled {
                    return unit(model, c);
                }
            }
            "rad"
        }
    }
}

fn arr(v: &Vector3<f64>) -> [f64; 3] {
    // + 0.0 turns −0 (from negating a zero component) into 0.
    [v.x + 0.0, v.y + 0.0, v.z + 0.0]
}

impl Inspector {
    /// Checks that `model` can be inspected (dynamics, couplers, paths, Hill parameters).
    pub fn new(model: Model) -> Result<Self, InspectError> {
        let reduced =
            ReducedDynamics::new(&model, CouplingMode::Coupled).map_err(stage("coordinates"))?;
        let dws = DynamicsWorkspace::new(&model).map_err(stage("dynamics"))?;
        let pws =
            PathWorkspace::new(&model, &dws, Some(&reduced.coupling)).map_err(stage("paths"))?;
        let hill = hill_muscles(&model.muscles).map_err(stage("muscles"))?;
        Ok(Inspector {
            model,
            reduced,
            dws,
            pws,
            hill,
        })
    }

    /// The model inspected.
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// Names of the independent coordinates, in reduced order.
    pub fn independent_names(&self) -> Vec<String> {
        self.reduced
            .coupling
            .independent
            .iter()
            .map(|&i| self.model.coordinates[i].name.clone())
            .collect()
    }

    fn unknown(&self, name: &str) -> InspectError {
        let cp = &self.reduced.coupling;
        let mut names = self.independent_names();
        names.extend(
            (0..cp.n_full())
                .filter(|&i| !matches!(cp.roles[i], CoordinateRole::Independent(_)))
                .map(|i| {
                    format!(
                        "{} ({})",
                        self.model.coordinates[i].name,
                        role_name(cp.roles[i])
                    )
                }),
        );
        InspectError::UnknownCoordinate {
            name: name.to_string(),
            valid: names.join(", "),
        }
    }

    /// Splits `given` into reduced values (defaults `default(r)`) and the values given to
    /// coupled or locked coordinates, checking names, duplicates and finiteness.
    fn gather(
        &self,
        given: &[(String, f64)],
        what: &'static str,
        default: impl Fn(usize) -> f64,
    ) -> Result<Gathered, InspectError> {
        let cp = &self.reduced.coupling;
        let mut red: Vec<f64> = cp.independent.iter().map(|&i| default(i)).collect();
        let mut seen = vec![false; cp.n_full()];
        let mut others = Vec::new();
        for (name, value) in given {
            let i = self
                .model
                .coordinate_index(name)
                .ok_or_else(|| self.unknown(name))?;
            if !value.is_finite() {
                return Err(InspectError::NotFinite {
                    what: format!("{what} of '{name}'"),
                    value: *value,
                });
            }
            if std::mem::replace(&mut seen[i], true) {
                return Err(InspectError::Duplicate {
                    name: name.clone(),
                    what,
                });
            }
            match cp.roles[i] {
                CoordinateRole::Independent(r) => red[r] = *value,
                _ => others.push((i, *value)),
            }
        }
        Ok((red, others))
    }

    /// Checks the values given to coupled or locked coordinates against `full`.
    fn check_others(
        &self,
        others: &[(usize, f64)],
        full: &[f64],
        what: &'static str,
    ) -> Result<(), InspectError> {
        let cp = &self.reduced.coupling;
        for &(i, value) in others {
            let expected = full[i];
            if (value - expected).abs() <= CONSISTENCY_TOLERANCE * expected.abs().max(1.0) {
                continue;
            }
            let reason = match cp.roles[i] {
                CoordinateRole::Dependent(k) => {
                    let drivers: Vec<String> = cp
                        .entries
                        .iter()
                        .filter(|&&(row, _, _)| row == i)
                        .map(|&(_, r, _)| self.model.coordinates[cp.independent[r]].name.clone())
                        .collect();
                    format!(
                        "it is coupled (constraint '{}'); give {} instead",
                        self.model.couplers[k].name,
                        drivers.join(", ")
                    )
                }
                _ => "it is locked at its default value".to_string(),
            };
            return Err(InspectError::NotIndependent {
                name: self.model.coordinates[i].name.clone(),
                what,
                value,
                expected,
                reason,
            });
        }
        Ok(())
    }

    /// Inspects one state.
    pub fn inspect(&mut self, request: &Request) -> Result<Report, InspectError> {
        let model = &self.model;
        let cp = &self.reduced.coupling;
        let n = cp.n_full();
        let (q_red, q_other) = self.gather(&request.pose, "value", |i| {
            model.coordinates[i].default_value
        })?;
        for (r, &i) in cp.independent.iter().enumerate() {
            let c = &model.coordinates[i];
            let [min, max] = c.range;
            if !(min..=max).contains(&q_red[r]) {
                return Err(InspectError::OutOfRange {
                    name: c.name.clone(),
                    value: q_red[r],
                    min,
                    max,
                    unit: unit(model, i),
                });
            }
        }
        let (qd_red, qd_other) = self.gather(&request.speed, "speed", |_| 0.0)?;
        let (qdd_red, qdd_other) = self.gather(&request.acceleration, "acceleration", |_| 0.0)?;
        let gravity = request.gravity.in_ground();
        if let Some(v) = gravity.iter().find(|v| !v.is_finite()) {
            return Err(InspectError::NotFinite {
                what: "gravity".into(),
                value: *v,
            });
        }
        let (mut q, mut qd, mut qdd) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        cp.expand_positions(&q_red, &mut q)
            .map_err(stage("coordinates"))?;
        cp.expand_rates(&qd_red, &mut qd)
            .map_err(stage("coordinates"))?;
        cp.expand_rates(&qdd_red, &mut qdd)
            .map_err(stage("coordinates"))?;
        self.check_others(&q_other, &q, "value")?;
        self.check_others(&qd_other, &qd, "speed")?;
        self.check_others(&qdd_other, &qdd, "acceleration")?;

        let model = &self.model;
        let cp = &self.reduced.coupling;
        let base = BaseMotion::at_rest(gravity);
        let (mut tau_id, mut tau_passive) = (vec![0.0; n], vec![0.0; n]);
        let mut required = vec![0.0; n];
        let mut required_red = vec![0.0; cp.n_reduced()];
        required_forces(
            model,
            cp,
            &q,
            &qd,
            &qdd,
            &base,
            &mut self.dws,
            RequiredForces {
                inverse_dynamics: &mut tau_id,
                passive: &mut tau_passive,
                full: &mut required,
                reduced: &mut required_red,
            },
        )
        .map_err(stage("inverse dynamics"))?;

        muscle_paths(model, &q, &qd, &mut self.dws, &mut self.pws).map_err(stage("paths"))?;
        let independent = self.independent_names();
        let mut muscles = Vec::with_capacity(model.muscles.len());
        for (m, hill) in self.hill.iter().enumerate() {
            let (l, v) = (self.pws.length[m], self.pws.lengthening_speed[m]);
            let fibre = hill
                .fibre_kinematics(l, v)
                .and_then(|kin| Ok((kin, hill.force_bounds(&kin, 1.0)?)));
            let (kin, b, fiber_error) = match fibre {
                Ok((kin, b)) => (Some(kin), Some(b), None),
                Err(e) => (None, None, Some(e.to_string())),
            };
            muscles.push(MuscleReport {
                name: hill.name.clone(),
                length: l,
                lengthening_speed: v,
                moment_arm: independent
                    .iter()
                    .enumerate()
                    .map(|(r, name)| (name.clone(), self.pws.moment_arm_reduced[(m, r)]))
                    .collect(),
                normalized_fiber_length: kin.map(|k| k.norm_length),
                normalized_fiber_velocity: kin.map(|k| k.norm_velocity),
                cos_pennation: kin.map(|k| k.cos_pennation),
                passive_force: b.map(|b| b.passive),
                active_force_max: b.map(|b| b.active_max),
                f_min: b.map(|b| b.f_min),
                f_max: b.map(|b| b.f_max),
                fiber_error,
            });
        }
        let static_optimization = match request.static_optimization {
            Some(kind) => Some(self.static_optimization(kind, &muscles, &required_red)?),
            None => None,
        };
        let model = &self.model;
        let cp = &self.reduced.coupling;
        let coordinates = model
            .coordinates
            .iter()
            .enumerate()
            .map(|(i, c)| {
                let reduced = match cp.roles[i] {
                    CoordinateRole::Independent(r) => Some(required_red[r]),
                    _ => None,
                };
                CoordinateReport {
                    name: c.name.clone(),
                    role: role_name(cp.roles[i]),
                    independent: reduced.is_some(),
                    unit: unit(model, i),
                    value: q[i],
                    speed: qd[i],
                    acceleration: qdd[i],
                    inverse_dynamics: tau_id[i],
                    passive: tau_passive[i],
                    required: required[i],
                    required_reduced: reduced,
                }
            })
            .collect();
        Ok(Report {
            model: model.name.clone(),
            gravity: arr(&gravity),
            model_gravity: arr(&model.gravity),
            load_factor: match request.gravity {
                Gravity::LoadFactor(lf) => Some(arr(&lf)),
                Gravity::Ground(_) => None,
            },
            independent_coordinates: independent,
            coordinates,
            muscles,
            static_optimization,
        })
    }

    /// Solves the static optimisation of the state whose muscles are `muscles` (as just
    /// reported; the path workspace still holds its moment arms) and whose required reduced
    /// forces are `tau_red`.
    fn static_optimization(
        &self,
        kind: SoMuscles,
        muscles: &[MuscleReport],
        tau_red: &[f64],
    ) -> Result<SoReport, InspectError> {
        let nr = tau_red.len();
        let nm = muscles.len();
        let (offset, strength): (Vec<f64>, Vec<f64>) = muscles
            .iter()
            .map(
                |m| match (kind, m.passive_force, m.active_force_max, m.cos_pennation) {
                    (SoMuscles::Full, Some(p), Some(a), _) => (p, a),
                    (SoMuscles::OpenSim, _, Some(a), Some(c)) => (0.0, a / c),
                    // No fibre length (slack, see `fiber_error`): the muscle cannot pull.
                    _ => (0.0, 0.0),
                },
            )
            .unzip();
        let f0: Vec<f64> = self.hill.iter().map(|h| h.max_isometric_force).collect();
        let settings = Settings {
            criterion: Criterion::SumEffortSquared,
            ..Settings::default()
        };
        let mut answers = Vec::new();
        for solver in [SolverKind::Fast, SolverKind::Clarabel] {
            let mut ls = LoadSharing::new(nr, &f0, Settings { solver, ..settings })
                .map_err(stage("static optimisation"))?;
            let p = ls.problem_mut();
            for (r, &tau) in tau_red.iter().enumerate() {
                let mut t = tau;
                for (m, &off) in offset.iter().enumerate() {
                    let arm = self.pws.moment_arm_reduced[(m, r)];
                    p.moment_arms[(r, m)] = arm;
                    t -= arm * off;
                }
                p.tau[r] = t;
            }
            for (m, (&s, h)) in strength.iter().zip(&self.hill).enumerate() {
                p.f_min[m] = h.minimum_activation * s;
                p.f_max[m] = s;
            }
            let sol = ls.solve().map_err(stage("static optimisation"))?;
            answers.push((sol.force.clone(), sol.reserve.clone()));
        }
        let (fast, clarabel) = (&answers[0], &answers[1]);
        let activation = |m: usize, x: f64| {
            if strength[m] > 0.0 {
                x / strength[m]
            } else {
                self.hill[m].minimum_activation
            }
        };
        let forces: Vec<SoMuscleReport> = (0..nm)
            .map(|m| SoMuscleReport {
                name: muscles[m].name.clone(),
                force: offset[m] + fast.0[m],
                activation: activation(m, fast.0[m]),
                force_clarabel: offset[m] + clarabel.0[m],
                force_offset: offset[m],
                strength: strength[m],
            })
            .collect();
        let names = self.independent_names();
        let reserves = |r: &nalgebra::DVector<f64>| -> BTreeMap<String, f64> {
            names.iter().cloned().zip(r.iter().copied()).collect()
        };
        Ok(SoReport {
            muscles: kind,
            reserve_weight: settings.reserve_weight,
            minimum_activation: self
                .hill
                .iter()
                .fold(0.0, |a, h| f64::max(a, h.minimum_activation)),
            sum_activation_squared: forces.iter().map(|f| f.activation.powi(2)).sum(),
            solver_difference: forces
                .iter()
                .map(|f| (f.force - f.force_clarabel).abs())
                .fold(0.0, f64::max),
            reserve: reserves(&fast.1),
            reserve_clarabel: reserves(&clarabel.1),
            forces,
        })
    }
}

fn role_name(role: CoordinateRole) -> &'static str {
    match role {
        CoordinateRole::Independent(_) => "independent",
        CoordinateRole::Dependent(_) => "coupled",
        CoordinateRole::Locked => "locked",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inspect_gravity_level_flight_is_minus_g0_along_ground_y() {
        let g = Gravity::default().in_ground();
        assert_eq!(g, Vector3::new(0.0, -STANDARD_GRAVITY, 0.0));
        // Forward (x) and right (y) load factors map to anterior (x) and right (z), as the
        // simulator maps them; gravity is minus the specific force.
        let g = Gravity::LoadFactor(Vector3::new(2.0, 3.0, 0.0)).in_ground();
        assert_eq!(g, Vector3::new(-2.0, 0.0, -3.0) * STANDARD_GRAVITY);
        let v = Vector3::new(0.1, -9.0, 0.3);
        assert_eq!(Gravity::Ground(v).in_ground(), v);
    }
}
