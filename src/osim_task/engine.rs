//! The quasi-static engine of a [`TaskSpec`]: a user's model held at the host's coordinate
//! targets with the host's masses on its bodies, one instant at a time, as the elbow's stepper
//! does for MoBL-ARMS 41 (the same order, so that a held load gives the static hold's numbers).
//!
//! At each instant: the required generalized forces of the controlled coordinates from inverse
//! dynamics at rest, the model's weight and the loads' (each load's weight applied at its point);
//! the muscles' lengths and moment arms about the controlled coordinates; each muscle's force
//! bounds with its fatigue capacity (Michaud et al. 2023 eqs. 6, 7, 21); static optimisation with
//! one reserve actuator per controlled coordinate; the activations (eq. 8). Then
//! [`TaskEngine::advance`] moves the fatigue over a step with those activations as the target
//! loads. The kinematics and the required forces are kept while the targets and masses stay
//! bit for bit the same (a hold), since at rest they depend on nothing else.

use nalgebra::DMatrix;

use super::config::TaskSpec;
use super::error::TaskError;
use crate::dynamics::{BaseMotion, DynamicsWorkspace, forward_kinematics_positions, rnea};
use crate::elbow::fatigue_rate;
use crate::fatigue::MuscleFatigue;
use crate::load_sharing::{LoadSharing, Settings};
use crate::muscle::hill::{ForceBounds, HillMuscle};
use crate::muscle::path::{PathWorkspace, muscle_paths};
use crate::spatial::SpatialForce;

/// A reserve carries load when it exceeds this fraction of its coordinate's required generalized
/// force, or of 1 N·m (or N) if that is larger (1). Far from the muscles' limits a reserve carries
/// ~1e-8 N·m (the load-sharing weight 1e6 makes it negligible); near them it rises smoothly
/// through this tolerance (docs/own-model.md).
pub const RESERVE_TOLERANCE: f64 = 1e-3;

/// One instant of the task.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct TaskInstant {
    /// The controlled coordinates' targets (rad or m).
    pub targets: Vec<f64>,
    /// The loads' masses (kg).
    pub masses: Vec<f64>,
    /// Generalized force each controlled coordinate requires of the actuators (N·m or N).
    pub required: Vec<f64>,
    /// The part each coordinate's reserve carries (N·m or N): non-zero only when the muscles
    /// cannot.
    pub reserve: Vec<f64>,
    /// Muscle lengths l_MT (m).
    pub length: Vec<f64>,
    /// Moment arms, muscles × controlled coordinates (m or 1).
    pub moment_arm: DMatrix<f64>,
    /// Muscle forces (N).
    pub force: Vec<f64>,
    /// Activations (1), relative to the fresh muscle.
    pub activation: Vec<f64>,
    /// MA, MR, MF per muscle (1), before this instant's step.
    pub compartments: Vec<[f64; 3]>,
}

impl TaskInstant {
    /// Whether the task fails at this instant: some reserve carries load
    /// ([`RESERVE_TOLERANCE`]).
    pub fn failed(&self) -> bool {
        self.reserve
            .iter()
            .zip(&self.required)
            .any(|(r, t)| r.abs() > RESERVE_TOLERANCE * t.abs().max(1.0))
    }
}

/// A task, its workspaces, its fatigue state and its last instant.
#[derive(Debug)]
pub struct TaskEngine {
    spec: TaskSpec,
    ws: DynamicsWorkspace,
    pws: PathWorkspace,
    hill: Vec<HillMuscle>,
    q: Vec<f64>,
    zero: Vec<f64>,
    tau: Vec<f64>,
    f_ext: Vec<SpatialForce>,
    sharing: LoadSharing,
    fatigue: Vec<MuscleFatigue>,
    bounds: Vec<ForceBounds>,
    /// Whether `last`'s kinematics and required forces are those of its targets and masses.
    kinematics_valid: bool,
    last: TaskInstant,
}

impl TaskEngine {
    /// The task `spec`, rested, evaluated with every target and mass at 0.
    pub fn new(spec: TaskSpec) -> Result<Self, TaskError> {
        let model = &spec.model;
        let ws = DynamicsWorkspace::new(model)?;
        let pws = PathWorkspace::new(model, &ws, None)?;
        let hill = model
            .muscles
            .iter()
            .map(HillMuscle::from_muscle)
            .collect::<Result<Vec<_>, _>>()?;
        let f0: Vec<f64> = hill.iter().map(|h| h.max_isometric_force).collect();
        let mut sharing = LoadSharing::new(
            spec.controlled.len(),
            &f0,
            Settings {
                criterion: spec.criterion,
                ..Settings::default()
            },
        )?;
        sharing
            .problem_mut()
            .fatigue_rate
            .fill(fatigue_rate(&spec.fatigue));
        let q: Vec<f64> = model.coordinates.iter().map(|c| c.default_value).collect();
        let (n, nm, nc) = (q.len(), hill.len(), spec.controlled.len());
        let nb = ws.n_bodies();
        let mut engine = TaskEngine {
            ws,
            pws,
            q,
            zero: vec![0.0; n],
            tau: vec![0.0; n],
            f_ext: vec![SpatialForce::zero(); nb],
            sharing,
            fatigue: vec![MuscleFatigue::rested(&spec.fatigue); nm],
            bounds: vec![ForceBounds::default(); nm],
            kinematics_valid: false,
            last: TaskInstant {
                moment_arm: DMatrix::zeros(nm, nc),
                ..TaskInstant::default()
            },
            hill,
            spec,
        };
        let targets = vec![0.0; nc];
        let masses = vec![0.0; engine.spec.loads.len()];
        engine.evaluate(&targets, &masses)?;
        Ok(engine)
    }

    /// The task.
    pub fn spec(&self) -> &TaskSpec {
        &self.spec
    }

    /// The last instant evaluated.
    pub fn last(&self) -> &TaskInstant {
        &self.last
    }

    /// Each muscle's fatigue state.
    pub fn fatigue(&self) -> &[MuscleFatigue] {
        &self.fatigue
    }

    /// Replaces the fatigue states (one per muscle); the last instant is not re-evaluated.
    pub fn set_fatigue(&mut self, fatigue: &[MuscleFatigue]) -> Result<(), TaskError> {
        if fatigue.len() != self.fatigue.len() {
            return Err(TaskError::Input {
                name: "number of fatigue states".into(),
                value: fatigue.len() as f64,
                range: format!("{} (one per muscle)", self.fatigue.len()),
            });
        }
        self.fatigue.copy_from_slice(fatigue);
        Ok(())
    }

    fn check_inputs(&self, targets: &[f64], masses: &[f64]) -> Result<(), TaskError> {
        let s = &self.spec;
        if targets.len() != s.controlled.len() || masses.len() != s.loads.len() {
            return Err(TaskError::Input {
                name: "number of targets and masses".into(),
                value: (targets.len() + masses.len()) as f64,
                range: format!("{} targets, {} masses", s.controlled.len(), s.loads.len()),
            });
        }
        for (c, &x) in s.controlled.iter().zip(targets) {
            let [lo, hi] = c.range;
            if !(x >= lo && x <= hi) {
                let unit = if c.translational { "m" } else { "rad" };
                return Err(TaskError::Input {
                    name: format!("{}.angle_target", c.name),
                    value: x,
                    range: format!("[{lo}, {hi}] {unit}"),
                });
            }
        }
        for (l, &m) in s.loads.iter().zip(masses) {
            if !(m >= 0.0 && m <= l.max_mass) {
                return Err(TaskError::Input {
                    name: format!("{}.mass", l.name),
                    value: m,
                    range: format!("[0, {}] kg", l.max_mass),
                });
            }
        }
        Ok(())
    }

    /// Lengths, moment arms and required generalized forces at `targets` with `masses`.
    fn kinematics(&mut self, targets: &[f64], masses: &[f64]) -> Result<(), TaskError> {
        let model = &self.spec.model;
        for (c, &x) in self.spec.controlled.iter().zip(targets) {
            self.q[c.index] = x;
        }
        muscle_paths(model, &self.q, &self.zero, &mut self.ws, &mut self.pws)?;
        let last = &mut self.last;
        last.length.clear();
        last.length.extend_from_slice(&self.pws.length);
        for (j, c) in self.spec.controlled.iter().enumerate() {
            for i in 0..self.hill.len() {
                last.moment_arm[(i, j)] = self.pws.moment_arm[(i, c.index)];
            }
        }
        forward_kinematics_positions(model, &self.q, &mut self.ws)?;
        self.f_ext.fill(SpatialForce::zero());
        for (l, &m) in self.spec.loads.iter().zip(masses) {
            let p = self.ws.x_ground_body[l.body].transform_point(&l.point);
            let weight = SpatialForce::from_point_force(&p, &(m * model.gravity));
            self.f_ext[l.body] += weight;
        }
        rnea(
            model,
            &self.q,
            &self.zero,
            &self.zero,
            &BaseMotion::at_rest(model.gravity),
            Some(&self.f_ext),
            &mut self.ws,
            &mut self.tau,
        )?;
        last.required.clear();
        last.required
            .extend(self.spec.controlled.iter().map(|c| self.tau[c.index]));
        last.targets.clear();
        last.targets.extend_from_slice(targets);
        last.masses.clear();
        last.masses.extend_from_slice(masses);
        Ok(())
    }

    /// Evaluates the instant at the controlled coordinates' `targets` (rad or m), each in its
    /// range, with the loads' `masses` (kg), each in [0, max_mass], and the present fatigue.
    pub fn evaluate(&mut self, targets: &[f64], masses: &[f64]) -> Result<&TaskInstant, TaskError> {
        self.check_inputs(targets, masses)?;
        let same = |a: &[f64], b: &[f64]| {
            a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
        };
        if !(self.kinematics_valid
            && same(&self.last.targets, targets)
            && same(&self.last.masses, masses))
        {
            self.kinematics_valid = false;
            self.kinematics(targets, masses)?;
            self.kinematics_valid = true;
        }
        let last = &mut self.last;
        for (i, ((b, h), m)) in self
            .bounds
            .iter_mut()
            .zip(&self.hill)
            .zip(&self.fatigue)
            .enumerate()
        {
            *b = h.bounds(last.length[i], 0.0, m.capacity().clamp(0.0, 1.0))?;
        }
        let p = self.sharing.problem_mut();
        for (i, b) in self.bounds.iter().enumerate() {
            for j in 0..last.required.len() {
                p.moment_arms[(j, i)] = last.moment_arm[(i, j)];
            }
            // a = 0 is allowed, as in Michaud et al.'s eq. 6 (F_min is the passive force).
            p.f_min[i] = b.passive;
            p.f_max[i] = b.f_max;
        }
        for (j, &t) in last.required.iter().enumerate() {
            p.tau[j] = t;
        }
        let solution = self.sharing.solve()?;
        last.reserve.clear();
        last.reserve.extend(solution.reserve.iter().copied());
        last.force.clear();
        last.force.extend(solution.force.iter().copied());
        last.activation.clear();
        last.activation.extend(
            self.bounds
                .iter()
                .zip(&last.force)
                .map(|(b, &f)| b.activation(f)),
        );
        last.compartments.clear();
        last.compartments.extend(
            self.fatigue
                .iter()
                .map(|m| [m.active(), m.resting(), m.fatigued()]),
        );
        Ok(&self.last)
    }

    /// Advances the fatigue over `dt` (s), > 0, with the last instant's activations as the
    /// target loads.
    pub fn advance(&mut self, dt: f64) -> Result<(), TaskError> {
        if !(dt.is_finite() && dt > 0.0) {
            return Err(TaskError::Input {
                name: "fatigue step dt (s)".into(),
                value: dt,
                range: "(0, inf)".into(),
            });
        }
        for (m, &a) in self.fatigue.iter_mut().zip(&self.last.activation) {
            m.step(&self.spec.fatigue, a, dt)?;
        }
        Ok(())
    }
}
