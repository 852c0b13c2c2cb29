//! The MoBL-ARMS 41 elbow (the 7M muscles of `model::elbow`) with the other coordinates locked:
//! what the elbow tasks need from the path model and the multibody dynamics. [`ElbowArm`] at any
//! angle, speed and acceleration (the curls); [`ElbowAtAngle`] frozen at one angle (a hold).

use nalgebra::Vector3;

use super::actuator::Actuator;
use super::error::ElbowError;
use super::static_hold::available_moment;
use crate::dynamics::{
    BaseMotion, Coupling, CouplingMode, DynamicsWorkspace, FreeForces, JointReaction,
    forward_kinematics_positions, joint_reactions, rnea,
};
use crate::model::Model;
use crate::model::elbow::{ArmPosture, ELBOW_FLEXION, mobl_elbow, mobl_elbow_from};
use crate::muscle::hill::HillMuscle;
use crate::muscle::path::{PathWorkspace, muscle_paths};
use crate::spatial::SpatialForce;

/// Elbow flexion of the static hold (deg) (Michaud et al. 2023 §2.1.3).
pub const STATIC_HOLD_ANGLE_DEG: f64 = 50.0;

/// Dumbbell as a share of the subject's maximal force (1) (Michaud et al. 2023 §2.1.2: 65 %).
pub const DUMBBELL_SHARE_OF_MVC: f64 = 0.65;

/// The body whose centre of mass carries the dumbbell (the paper's Fig. 2).
const HAND: &str = "hand";

/// The load the humerus exerts on the forearm through the elbow (humero-ulnar) joint, the joint
/// whose coordinate is elbow flexion: OpenSim's JointReaction on that joint, in the humerus's
/// axes, about the joint's centre (the origin of its child frame on the ulna). It balances the
/// forearm's and hand's weight, the load at the hand and the muscle forces on the forearm's bodies
/// (along the model file's paths). The moment's component about the flexion axis is the moment
/// the muscles' forces along those paths leave unbalanced (the reserve's, and what the
/// calibrated moment arms of eq. 14 differ from the paths').
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ElbowReaction {
    /// Force on the forearm, humerus axes (N).
    pub force: Vector3<f64>,
    /// Moment on the forearm about the joint centre, humerus axes (N·m).
    pub moment: Vector3<f64>,
}

impl ElbowReaction {
    fn of(r: &JointReaction) -> Self {
        ElbowReaction {
            force: r.force_in_parent,
            moment: r.moment_in_parent,
        }
    }

    fn add_scaled(&mut self, other: &ElbowReaction, k: f64) {
        self.force += other.force * k;
        self.moment += other.moment * k;
    }
}

/// The elbow reaction's parts at one table node: it is linear in the load and in the muscle
/// tensions, so the reaction is `gravity + load·per_kg + Σ tension_i·per_newton[i]`.
#[derive(Debug, Clone)]
struct ReactionNode {
    /// The forearm's and hand's own weight (N, N·m).
    gravity: ElbowReaction,
    /// Per kilogram at the hand's centre of mass ((N, N·m)/kg).
    per_kg: ElbowReaction,
    /// Per newton of each muscle's tension, no gravity ((N, N·m)/N).
    per_newton: Vec<ElbowReaction>,
}

/// Largest elbow flexion of the model (rad) (MoBL-ARMS 41's range).
const MAX_FLEXION: f64 = 2.269;

fn check_angle(angle: f64) -> Result<(), ElbowError> {
    if (0.0..=MAX_FLEXION).contains(&angle) {
        Ok(())
    } else {
        Err(ElbowError::Setting {
            name: "elbow angle",
            value: angle,
            range: "[0, 2.269] rad",
        })
    }
}

fn posed_mobl(posture: &ArmPosture) -> Result<Model, ElbowError> {
    pose(mobl_elbow()?.0, posture)
}

fn pose(mut model: Model, posture: &ArmPosture) -> Result<Model, ElbowError> {
    posture
        .apply(&mut model)
        .map_err(|name| ElbowError::Missing {
            what: "coordinate",
            name: name.to_string(),
        })?;
    Ok(model)
}

/// The arm at any elbow angle: the model, its workspaces, and a copy of it with the dumbbell
/// as a point mass at the hand's centre of mass (so that inverse dynamics includes its inertia).
#[derive(Debug, Clone)]
pub struct ElbowArm {
    model: Model,
    ws: DynamicsWorkspace,
    pws: PathWorkspace,
    loaded: Option<(f64, Model, DynamicsWorkspace)>,
    hill: Vec<HillMuscle>,
    elbow: usize,
    q: Vec<f64>,
    zero: Vec<f64>,
    tau: Vec<f64>,
    table: Option<PathTable>,
    /// The elbow joint (whose coordinate is elbow flexion) and the hand body.
    elbow_joint: usize,
    hand: usize,
    /// Reactions of every joint and body wrenches, scratch of [`ElbowArm::reaction`].
    reactions: Vec<JointReaction>,
    wrench: Vec<SpatialForce>,
}

/// Musculotendon lengths and moment arms tabulated over elbow flexion, for the curls: the path
/// model with wrapping costs milliseconds per call on MoBL-ARMS 41, a table lookup nanoseconds.
/// Between nodes each length is the cubic Hermite interpolant of the node lengths with slopes
/// −(moment arm), and the moment arm is minus its derivative, so the two stay consistent
/// (r = −dl/dq exactly along the interpolant).
#[derive(Debug, Clone)]
struct PathTable {
    step: f64,
    /// Per node: (lengths, moment arms) of every muscle.
    nodes: Vec<(Vec<f64>, Vec<f64>)>,
    /// Per node, the elbow reaction's parts; linear between nodes.
    reactions: Vec<ReactionNode>,
}

impl PathTable {
    /// The node below `angle` and the fraction of the step past it.
    fn bracket(&self, angle: f64) -> (usize, f64) {
        let last = self.nodes.len() - 1;
        let x = (angle / self.step).clamp(0.0, last as f64);
        let k = (x.floor() as usize).min(last - 1);
        (k, x - k as f64)
    }

    fn reaction(&self, angle: f64, load: f64, tension: &[f64]) -> ElbowReaction {
        let (k, t) = self.bracket(angle);
        let mut r = ElbowReaction::default();
        for (node, w) in [(&self.reactions[k], 1.0 - t), (&self.reactions[k + 1], t)] {
            r.add_scaled(&node.gravity, w);
            r.add_scaled(&node.per_kg, w * load);
            for (u, &f) in node.per_newton.iter().zip(tension) {
                r.add_scaled(u, w * f);
            }
        }
        r
    }

    fn lookup(&self, angle: f64, muscle: usize) -> (f64, f64) {
        let (k, t) = self.bracket(angle);
        let h = self.step;
        let (l0, r0) = (self.nodes[k].0[muscle], self.nodes[k].1[muscle]);
        let (l1, r1) = (self.nodes[k + 1].0[muscle], self.nodes[k + 1].1[muscle]);
        let (d0, d1) = (-r0 * h, -r1 * h);
        let (t2, t3) = (t * t, t * t * t);
        let l = (2.0 * t3 - 3.0 * t2 + 1.0) * l0
            + (t3 - 2.0 * t2 + t) * d0
            + (-2.0 * t3 + 3.0 * t2) * l1
            + (t3 - t2) * d1;
        let dl = ((6.0 * t2 - 6.0 * t) * l0
            + (3.0 * t2 - 4.0 * t + 1.0) * d0
            + (-6.0 * t2 + 6.0 * t) * l1
            + (3.0 * t2 - 2.0 * t) * d1)
            / h;
        (l, -dl)
    }
}

/// What the elbow reaction at one pose needs from an [`ElbowArm`] (borrowed apart from the path
/// workspace, which may be the table's own).
struct ReactionScratch<'a> {
    model: &'a Model,
    q: &'a [f64],
    zero: &'a [f64],
    hand: usize,
    joint: usize,
    ws: &'a mut DynamicsWorkspace,
    tau: &'a mut [f64],
    wrench: &'a mut [SpatialForce],
    reactions: &'a mut [JointReaction],
}

impl ReactionScratch<'_> {
    /// The elbow reaction at rest at the pose `q` of the last evaluation of `pws`, with the
    /// model's gravity on the bodies if `gravity`, `load` (kg) at the hand's centre of mass (under
    /// the model's gravity either way) and the muscle tensions (N) along the evaluated paths.
    fn reaction(
        &mut self,
        pws: &PathWorkspace,
        gravity: bool,
        load: f64,
        tension: &[f64],
    ) -> Result<ElbowReaction, ElbowError> {
        self.wrench.fill(SpatialForce::zero());
        pws.add_muscle_wrenches(tension, self.wrench)?;
        if load != 0.0 {
            forward_kinematics_positions(self.model, self.q, self.ws)?;
            let com =
                self.ws.x_ground_body[self.hand].transform_point(&self.model.bodies[self.hand].com);
            let w = SpatialForce::from_point_force(&com, &(self.model.gravity * load));
            self.wrench[self.hand].angular += w.angular;
            self.wrench[self.hand].linear += w.linear;
        }
        let g = if gravity {
            self.model.gravity
        } else {
            Vector3::zeros()
        };
        joint_reactions(
            self.model,
            self.q,
            self.zero,
            self.zero,
            &BaseMotion::at_rest(g),
            Some(self.wrench),
            FreeForces::Recompute,
            self.ws,
            self.tau,
            self.reactions,
        )?;
        Ok(ElbowReaction::of(&self.reactions[self.joint]))
    }
}

/// The elbow at one instant.
#[derive(Debug, Clone, PartialEq)]
pub struct ArmState {
    /// The seven muscles, in the model's order.
    pub muscles: Vec<Actuator>,
    /// Elbow flexion moment the muscles must supply (N·m): the forearm's and hand's weight and
    /// inertia, plus the dumbbell's if one is held.
    pub required: f64,
}

impl ElbowArm {
    /// The MoBL-ARMS 41 seven-muscle elbow at `posture`.
    pub fn mobl(posture: &ArmPosture) -> Result<Self, ElbowError> {
        Self::from_model(posed_mobl(posture)?)
    }

    /// As [`ElbowArm::mobl`], from the MoBL-ARMS 41 file at `path`.
    pub fn mobl_file(path: &std::path::Path, posture: &ArmPosture) -> Result<Self, ElbowError> {
        Self::from_model(pose(mobl_elbow_from(path)?.0, posture)?)
    }

    /// `model` (with `elbow_flexion` and a `hand` body), its locked coordinates held at their
    /// default values.
    pub fn from_model(model: Model) -> Result<Self, ElbowError> {
        let elbow = model
            .coordinate_index(ELBOW_FLEXION)
            .ok_or_else(|| ElbowError::Missing {
                what: "coordinate",
                name: ELBOW_FLEXION.to_string(),
            })?;
        let hand = model.body_index(HAND).ok_or_else(|| ElbowError::Missing {
            what: "body",
            name: HAND.to_string(),
        })?;
        let elbow_joint = model
            .joints
            .iter()
            .position(|j| j.coordinates.contains(&elbow))
            .ok_or_else(|| ElbowError::Missing {
                what: "joint of coordinate",
                name: ELBOW_FLEXION.to_string(),
            })?;
        let ws = DynamicsWorkspace::new(&model)?;
        let pws = PathWorkspace::new(&model, &ws, None)?;
        let hill = model
            .muscles
            .iter()
            .map(HillMuscle::from_muscle)
            .collect::<Result<Vec<_>, _>>()?;
        let q: Vec<f64> = model.coordinates.iter().map(|c| c.default_value).collect();
        let n = q.len();
        Ok(ElbowArm {
            model,
            pws,
            loaded: None,
            hill,
            elbow,
            q,
            zero: vec![0.0; n],
            tau: vec![0.0; n],
            table: None,
            elbow_joint,
            hand,
            reactions: vec![JointReaction::default(); ws.joints.len()],
            wrench: vec![SpatialForce::zero(); ws.n_bodies()],
            ws,
        })
    }

    /// From now on, takes lengths and moment arms from a table over [0, 2.269] rad with nodes
    /// every `step_deg` (deg), in (0, 5], built now with the path model; speeds are −r·q̇.
    pub fn tabulate(&mut self, step_deg: f64) -> Result<(), ElbowError> {
        if !(step_deg > 0.0 && step_deg <= 5.0) {
            return Err(ElbowError::Setting {
                name: "path table step (deg)",
                value: step_deg,
                range: "(0, 5]",
            });
        }
        self.table = None;
        let step = step_deg.to_radians();
        let n = (MAX_FLEXION / step).ceil() as usize;
        let step = MAX_FLEXION / n as f64;
        let mut nodes = Vec::with_capacity(n + 1);
        let mut reactions = Vec::with_capacity(n + 1);
        let m = self.hill.len();
        // The table needs the moment arms about elbow flexion only: with the other coordinates
        // reduced away, each node costs one difference along the elbow instead of one along
        // every coordinate a muscle spans (some thirty times less on MoBL-ARMS 41).
        let coupling = Coupling::new(&self.model, CouplingMode::AllIndependent)?;
        let mut reduced = if coupling.independent == [self.elbow] {
            Some(PathWorkspace::new(&self.model, &self.ws, Some(&coupling))?)
        } else {
            None
        };
        for k in 0..=n {
            let angle = k as f64 * step;
            let (lengths, arms) = match &mut reduced {
                Some(pws) => {
                    check_angle(angle)?;
                    self.q[self.elbow] = angle;
                    muscle_paths(&self.model, &self.q, &self.zero, &mut self.ws, pws)?;
                    (
                        pws.length.clone(),
                        (0..m).map(|i| pws.moment_arm_reduced[(i, 0)]).collect(),
                    )
                }
                None => {
                    let s = self.state(angle, 0.0, 0.0)?;
                    (
                        s.muscles.iter().map(|a| a.length).collect(),
                        s.muscles.iter().map(|a| a.moment_arm).collect(),
                    )
                }
            };
            nodes.push((lengths, arms));
            // The paths' unit wrenches are this node's.
            let pws = reduced.as_ref().unwrap_or(&self.pws);
            let mut scratch = ReactionScratch {
                model: &self.model,
                q: &self.q,
                zero: &self.zero,
                hand: self.hand,
                joint: self.elbow_joint,
                ws: &mut self.ws,
                tau: &mut self.tau,
                wrench: &mut self.wrench,
                reactions: &mut self.reactions,
            };
            let mut unit = vec![0.0; m];
            let gravity = scratch.reaction(pws, true, 0.0, &unit)?;
            let per_kg = scratch.reaction(pws, false, 1.0, &unit)?;
            let mut per_newton = Vec::with_capacity(m);
            for i in 0..m {
                unit[i] = 1.0;
                per_newton.push(scratch.reaction(pws, false, 0.0, &unit)?);
                unit[i] = 0.0;
            }
            reactions.push(ReactionNode {
                gravity,
                per_kg,
                per_newton,
            });
        }
        self.table = Some(PathTable {
            step,
            nodes,
            reactions,
        });
        Ok(())
    }

    /// The elbow reaction at rest at flexion `angle` (rad) with `load` (kg) at the hand's centre
    /// of mass and muscle `i` pulling with `tension[i]` (N) along its path (the seven muscles, in
    /// the model's order). From the table when the arm is tabulated (linear between nodes), else
    /// from the path model and the multibody dynamics.
    pub fn reaction(
        &mut self,
        angle: f64,
        load: f64,
        tension: &[f64],
    ) -> Result<ElbowReaction, ElbowError> {
        check_angle(angle)?;
        if !(load.is_finite() && load >= 0.0) {
            return Err(ElbowError::Setting {
                name: "hand load (kg)",
                value: load,
                range: "[0, inf)",
            });
        }
        if tension.len() != self.hill.len() {
            return Err(ElbowError::Setting {
                name: "number of muscle tensions",
                value: tension.len() as f64,
                range: "one per muscle of the model",
            });
        }
        if let Some(table) = &self.table {
            return Ok(table.reaction(angle, load, tension));
        }
        self.q[self.elbow] = angle;
        muscle_paths(
            &self.model,
            &self.q,
            &self.zero,
            &mut self.ws,
            &mut self.pws,
        )?;
        ReactionScratch {
            model: &self.model,
            q: &self.q,
            zero: &self.zero,
            hand: self.hand,
            joint: self.elbow_joint,
            ws: &mut self.ws,
            tau: &mut self.tau,
            wrench: &mut self.wrench,
            reactions: &mut self.reactions,
        }
        .reaction(&self.pws, true, load, tension)
    }

    /// The model (the dumbbell not included).
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// Holds a dumbbell of `mass` (kg) at the hand's centre of mass from now on (0: none).
    pub fn set_dumbbell(&mut self, mass: f64) -> Result<(), ElbowError> {
        if !(mass.is_finite() && mass >= 0.0) {
            return Err(ElbowError::Setting {
                name: "dumbbell mass (kg)",
                value: mass,
                range: "[0, inf)",
            });
        }
        if mass == 0.0 {
            self.loaded = None;
            return Ok(());
        }
        if self.loaded.as_ref().is_some_and(|(m, _, _)| *m == mass) {
            return Ok(());
        }
        let mut model = self.model.clone();
        let hand = model.body_index(HAND).unwrap_or_default();
        let b = &mut model.bodies[hand];
        // A point mass at the hand's centre of mass: the centre stays, and so does the inertia
        // about it.
        b.mass += mass;
        let ws = DynamicsWorkspace::new(&model)?;
        self.loaded = Some((mass, model, ws));
        Ok(())
    }

    /// The muscles and the required moment at elbow flexion `angle` (rad), speed (rad/s) and
    /// acceleration (rad/s²).
    pub fn state(&mut self, angle: f64, speed: f64, accel: f64) -> Result<ArmState, ElbowError> {
        check_angle(angle)?;
        for (name, v) in [
            ("elbow speed (rad/s)", speed),
            ("elbow acceleration", accel),
        ] {
            if !v.is_finite() {
                return Err(ElbowError::Setting {
                    name,
                    value: v,
                    range: "finite",
                });
            }
        }
        self.q[self.elbow] = angle;
        let mut qd = self.zero.clone();
        qd[self.elbow] = speed;
        let mut qdd = self.zero.clone();
        qdd[self.elbow] = accel;
        let muscles = match &self.table {
            Some(table) => self
                .hill
                .iter()
                .enumerate()
                .map(|(i, h)| {
                    let (length, moment_arm) = table.lookup(angle, i);
                    Actuator {
                        hill: h.clone(),
                        length,
                        speed: -moment_arm * speed,
                        moment_arm,
                    }
                })
                .collect(),
            None => {
                muscle_paths(&self.model, &self.q, &qd, &mut self.ws, &mut self.pws)?;
                self.hill
                    .iter()
                    .enumerate()
                    .map(|(i, h)| Actuator {
                        hill: h.clone(),
                        length: self.pws.length[i],
                        speed: self.pws.lengthening_speed[i],
                        moment_arm: self.pws.moment_arm[(i, self.elbow)],
                    })
                    .collect()
            }
        };
        let (model, ws) = match &mut self.loaded {
            Some((_, m, w)) => (&*m, w),
            None => (&self.model, &mut self.ws),
        };
        rnea(
            model,
            &self.q,
            &qd,
            &qdd,
            &BaseMotion::at_rest(model.gravity),
            None,
            ws,
            &mut self.tau,
        )?;
        Ok(ArmState {
            muscles,
            required: self.tau[self.elbow],
        })
    }

    /// Elbow moment arm of each muscle at full extension, J(0°) (m) (the pivot of the paper's
    /// eq. 14).
    pub fn moment_arms_at_extension(&mut self) -> Result<Vec<f64>, ElbowError> {
        let s = self.state(0.0, 0.0, 0.0)?;
        Ok(s.muscles.iter().map(|a| a.moment_arm).collect())
    }
}

/// The elbow at one angle, the other coordinates locked.
#[derive(Debug, Clone)]
pub struct ElbowAtAngle {
    /// Elbow flexion (rad).
    pub angle: f64,
    /// The seven muscles at the angle, in the model's order.
    pub muscles: Vec<Actuator>,
    /// Elbow moment the actuators must supply against the forearm's and hand's own weight, at
    /// rest (N·m) (RNEA with zero speed and acceleration; flexion positive).
    pub gravity_moment: f64,
    /// Elbow moment per kilogram held at the hand's centre of mass, in the model's gravity
    /// (N·m/kg) (RNEA with the load as the only force).
    pub moment_per_kg: f64,
}

impl ElbowAtAngle {
    /// The MoBL-ARMS 41 seven-muscle elbow at flexion `angle` (rad), in [0, 2.269], the other
    /// coordinates at the paper's posture ([`ArmPosture::MICHAUD_2023`]).
    pub fn mobl(angle: f64) -> Result<Self, ElbowError> {
        Self::mobl_in(angle, &ArmPosture::MICHAUD_2023)
    }

    /// As [`ElbowAtAngle::mobl`], the other coordinates at `posture`.
    pub fn mobl_in(angle: f64, posture: &ArmPosture) -> Result<Self, ElbowError> {
        check_angle(angle)?;
        Self::from_model(&posed_mobl(posture)?, angle)
    }

    /// `model` (with `elbow_flexion` and a `hand` body) at elbow flexion `angle` (rad).
    pub fn from_model(model: &Model, angle: f64) -> Result<Self, ElbowError> {
        let mut arm = ElbowArm::from_model(model.clone())?;
        let state = arm.state(angle, 0.0, 0.0)?;
        let hand = model.body_index(HAND).unwrap_or_default();
        // One kilogram at the hand's centre of mass under the model's gravity, and nothing else.
        let ws = &mut arm.ws;
        forward_kinematics_positions(model, &arm.q, ws)?;
        let com = ws.x_ground_body[hand].transform_point(&model.bodies[hand].com);
        let mut f_ext = vec![SpatialForce::zero(); ws.n_bodies()];
        f_ext[hand] = SpatialForce::from_point_force(&com, &model.gravity);
        rnea(
            model,
            &arm.q,
            &arm.zero,
            &arm.zero,
            &BaseMotion::at_rest(Vector3::zeros()),
            Some(&f_ext),
            ws,
            &mut arm.tau,
        )?;
        Ok(ElbowAtAngle {
            angle,
            muscles: state.muscles,
            gravity_moment: state.required,
            moment_per_kg: arm.tau[arm.elbow],
        })
    }

    /// MVC: the largest elbow flexion moment of fresh `actuators` at this angle (N·m), flexors at
    /// full activation and extensors passive (the paper's eq. 9).
    pub fn mvc(actuators: &[Actuator]) -> Result<f64, ElbowError> {
        let bounds = actuators
            .iter()
            .map(|a| a.bounds(1.0))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(available_moment(actuators, &bounds))
    }

    /// Dumbbell mass (kg) whose weight at the hand is `share` of what the fresh `actuators` can
    /// pull at the hand: the MVC less the arm's own gravity moment, as a rope at the hand would
    /// measure it (the paper chose the dumbbell from the rope's force, §2.1.2).
    pub fn dumbbell_mass(&self, actuators: &[Actuator], share: f64) -> Result<f64, ElbowError> {
        self.dumbbell_for_mvc(Self::mvc(actuators)?, share)
    }

    /// Dumbbell mass (kg) for an elbow MVC of `mvc` (N·m) at this angle, as
    /// [`ElbowAtAngle::dumbbell_mass`].
    pub fn dumbbell_for_mvc(&self, mvc: f64, share: f64) -> Result<f64, ElbowError> {
        let pull = mvc - self.gravity_moment;
        if !(pull > 0.0 && self.moment_per_kg > 0.0) {
            return Err(ElbowError::Setting {
                name: "MVC less the arm's gravity moment (N·m)",
                value: pull,
                range: "(0, inf) with a flexion moment per kilogram at the hand",
            });
        }
        Ok(share * pull / self.moment_per_kg)
    }

    /// Elbow moment required to hold `mass` (kg) at the hand (N·m).
    pub fn required_moment(&self, mass: f64) -> f64 {
        self.gravity_moment + mass * self.moment_per_kg
    }
}
