//! The step pipeline (docs/architecture.md, "The pipeline of one internal step"): what the
//! simulator builds from the model, grouped by the stage that owns it, and [`Pipeline::step`],
//! which runs the stages in order. Each stage is a method of the part it owns and takes what it
//! reads from the others as arguments, so what flows between stages is visible in `step`.

use nalgebra::Vector3;

use super::step_error::{Stage, StepError, dynamics, path};
use super::{
    CERVICAL_JOINTS, CERVICAL_LEVELS, FailureMode, Inputs, Output, Outputs,
    POSTURE_ERROR_ALLOWANCE, Parameters, SimError, State, SuprahyoidMode, rotation_angle,
    wrap_angle, zxy_angles,
};
use crate::control::PdController;
use crate::dynamics::kinematics::ensure_positions;
use crate::dynamics::{
    BaseMotion, CoordinateLimits, Coupling, CouplingMode, DynamicsWorkspace, FreeForces,
    ReducedDynamics, RequiredForces, joint_forces, reaction_of, required_forces,
    semi_implicit_euler, stable_frequency,
};
use crate::fatigue::{FatigueModel, FixedStepFatigue, MuscleFatigue};
use crate::load_sharing::{CoordinateSharing, LoadSharing, Settings as LoadSharingSettings};
use crate::model::Model;
use crate::model::pilot::{self, PosturePreset};
use crate::muscle::hill::{ForceBounds, HillMuscle, compute_bounds_in_passes, hill_muscles};
use crate::muscle::path::{PathWorkspace, muscle_paths};
use crate::spatial::SpatialForce;

/// Largest torque-balance residual of the load sharing, relative to the largest required
/// generalized force (at least 1 N·m), that counts as round-off (≈ 450 ε: a sum of 72 products
/// and a subtraction), so forward dynamics returns the PD accelerations unchanged.
const ROUND_OFF_RESIDUAL: f64 = 1e-13;

/// Marks the end of each stage of a step; the untimed path compiles to nothing.
pub(super) trait StageClock {
    fn lap(&mut self, stage: usize);
}

/// The clock of untimed steps.
pub(super) struct NoClock;

impl StageClock for NoClock {
    #[inline(always)]
    fn lap(&mut self, _stage: usize) {}
}

/// Whether a step's outputs are read after it. The joint reactions and net loads, and the
/// head's orientation outputs (with the posture lost when the head strays, which is an output
/// of that step only), change no state, so the internal steps before a communication point
/// (whose outputs the next step overwrites unread) skip them: a tenth of a step, in the FMU's
/// 10 ms doStep nine times over.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Observed {
    /// The last step before the caller reads the outputs: every output is computed.
    Yes,
    /// A step whose outputs nobody reads: the joint reactions, net loads and head orientation
    /// outputs are left stale.
    No,
}

/// Everything derived from the model, sized once; the stages of the step run on it.
#[derive(Debug)]
pub(super) struct Pipeline {
    pub(super) body: Body,
    pub(super) control: Control,
    pub(super) required: Required,
    pub(super) muscles: Muscles,
    pub(super) sharing: CoordinateSharing,
    /// With all rotations independent: how the reserves are reported per coupled coordinate.
    report: Option<CoupledReport>,
    pub(super) fatigue: Fatigue,
    pub(super) motion: Motion,
    loads: Loads,
    /// What happens to the torque the muscles cannot supply.
    failure: FailureMode,
    /// Where the load factor input is measured (aircraft body axes, m).
    load_factor_point: Vector3<f64>,
}

impl Pipeline {
    /// One internal step of length `dt` (s) (0: evaluate only).
    #[allow(clippy::too_many_arguments)]
    pub(super) fn step(
        &mut self,
        model: &Model,
        inputs: &Inputs,
        state: &mut State,
        out: &mut Outputs,
        dt: f64,
        observed: Observed,
        clock: &mut impl StageClock,
    ) -> Result<(), StepError> {
        let base = base_motion(inputs, &self.load_factor_point);
        let body = &mut self.body;
        body.expand(state)?;
        self.control.accelerations(state, body)?;
        clock.lap(0);
        self.required.forces(model, &base, state, body)?;
        clock.lap(1);
        self.muscles.paths(model, body)?;
        clock.lap(2);
        self.fatigue.capacities(state, &mut self.muscles.capacity)?;
        self.muscles.bounds()?;
        clock.lap(3);
        let mass_factor = match self.sharing.needs_mass_factor() {
            true => Some(
                body.reduced
                    .mass_factor_at(model, &body.q, &mut body.dws)
                    .map_err(dynamics(Stage::LoadSharing))?,
            ),
            false => None,
        };
        let held = self.sharing.solve(
            &self.required.tau_red,
            &self.muscles.paths.moment_arm_reduced,
            &self.muscles.bounds,
            mass_factor,
        )?;
        out.set_posture_held(held);
        report_unmet(
            &self.sharing,
            self.report.as_mut(),
            &body.reduced.coupling.independent,
            out.get_mut(Output::UnmetTorque),
        )?;
        clock.lap(4);
        let forces = self.sharing.forces().as_slice();
        self.fatigue
            .advance(model, &self.muscles.bounds, forces, dt, state, out)?;
        clock.lap(5);
        let full_forward = self.motion.accelerations(
            model,
            body,
            &self.control.qdd_des_red,
            self.sharing.applied(),
            &self.required.tau_red,
        )?;
        clock.lap(6);
        if observed == Observed::Yes {
            self.loads.compute(
                model,
                body,
                full_forward,
                &base,
                &self.muscles.paths,
                forces,
                out,
            )?;
            self.control.head_outputs(&body.dws, self.failure, out);
        }
        clock.lap(7);
        if dt > 0.0 {
            self.motion.integrate(state, dt)?;
            if state.q.iter().chain(&state.qd).any(|v| !v.is_finite()) {
                return Err(StepError::NonFinite);
            }
        }
        clock.lap(8);
        Ok(())
    }

    /// The stages at the current state with zero step length: fills the outputs (used at start
    /// and after a state is restored) and leaves the state and the fatigue as they were.
    pub(super) fn evaluate(
        &mut self,
        model: &Model,
        inputs: &Inputs,
        state: &State,
        out: &mut Outputs,
    ) -> Result<(), StepError> {
        let mut copy = state.clone();
        self.step(
            model,
            inputs,
            &mut copy,
            out,
            0.0,
            Observed::Yes,
            &mut NoClock,
        )
    }

    /// Builds the pipeline of `model` (the assembled pilot) under `params`; also returns the
    /// names of the coordinates the `unmet_torque` outputs report.
    pub(super) fn new(
        model: &Model,
        params: &Parameters,
    ) -> Result<(Pipeline, Vec<String>), SimError> {
        let dws = DynamicsWorkspace::new(model).map_err(|e| model_err("dynamics", e))?;
        let reduced = ReducedDynamics::new(model, params.coupling)
            .map_err(|e| model_err("coordinates", e))?;
        let nr = reduced.coupling.n_reduced();
        let paths = PathWorkspace::new(model, &dws, Some(&reduced.coupling))
            .map_err(|e| model_err("muscle paths", e))?;
        let hill = hill_muscles(&model.muscles).map_err(|e| model_err("muscles", e))?;
        let n_muscles = model.muscles.len();

        let (muscle_coords, torque_coords) = muscle_driven(&reduced.coupling, &paths, n_muscles);
        let coupled = match params.coupling {
            CouplingMode::Coupled => None,
            CouplingMode::AllIndependent => Some(
                Coupling::new(model, CouplingMode::Coupled)
                    .map_err(|e| model_err("coordinates", e))?,
            ),
        };
        let (report_coupling, report_rows) = match &coupled {
            None => (&reduced.coupling, muscle_coords.clone()),
            Some(c) => (c, muscle_driven(c, &paths, n_muscles).0),
        };
        let controlled: Vec<String> = report_rows
            .iter()
            .map(|&r| {
                model.coordinates[report_coupling.independent[r]]
                    .name
                    .clone()
            })
            .collect();
        let report = coupled.map(|coupling| CoupledReport {
            reduced: vec![0.0; coupling.independent.len()],
            full: vec![0.0; model.coordinates.len()],
            rows: report_rows,
            coupling,
        });

        let f0: Vec<f64> = model
            .muscles
            .iter()
            .map(|m| m.max_isometric_force)
            .collect();
        let settings = LoadSharingSettings {
            criterion: params.criterion,
            ..LoadSharingSettings::default()
        };
        let mut sharing = LoadSharing::new(muscle_coords.len(), &f0, settings)
            .map_err(|e| model_err("load sharing", e))?;
        // The same rate for every muscle (the fatigue-weighted criterion's weights), set once.
        sharing
            .problem_mut()
            .fatigue_rate
            .fill(params.fatigue.fatigue_rate);
        let fatigue_model = FatigueModel::from_settings(&params.fatigue)
            .and_then(|m| FixedStepFatigue::new(m, params.internal_step))
            .map_err(|e| model_err("fatigue", e))?;
        let rested = MuscleFatigue::rested(fatigue_model.model());

        let joint = |name: &str| {
            model
                .joints
                .iter()
                .position(|j| j.name == name)
                .ok_or_else(|| SimError::Model(format!("the model has no joint \"{name}\"")))
        };
        let mut level_joints = [0; 8];
        for (k, name) in CERVICAL_JOINTS.iter().enumerate() {
            level_joints[k] = joint(name)?;
        }
        let skull = model
            .body_index(pilot::SKULL_BODY)
            .ok_or_else(|| SimError::Model("the model has no body \"skull\"".into()))?;

        let n = model.coordinates.len();
        let nb = model.bodies.len();
        let mut pipe = Pipeline {
            body: Body {
                dws,
                reduced,
                q: vec![0.0; n],
                qd: vec![0.0; n],
                qdd: vec![0.0; n],
            },
            control: Control {
                pd: PdController::new(params.kp, params.kd),
                q_ref: vec![0.0; nr],
                zeros_red: vec![0.0; nr],
                qdd_des_red: vec![0.0; nr],
                skull,
                head_target: nalgebra::Matrix3::identity(),
                head_target_angles: Vector3::zeros(),
            },
            required: Required {
                tau_id: vec![0.0; n],
                tau_passive: vec![0.0; n],
                tau_full: vec![0.0; n],
                limits: None,
                tau_limit_red: vec![0.0; nr],
                tau_red: vec![0.0; nr],
            },
            muscles: Muscles {
                paths,
                hill,
                bounds: vec![ForceBounds::default(); n_muscles],
                capacity: vec![1.0; n_muscles],
                suprahyoid: match params.suprahyoid {
                    SuprahyoidMode::AsInModel => Vec::new(),
                    _ => (0..n_muscles)
                        .filter(|&m| pilot::is_suprahyoid(&model.muscles[m].name))
                        .collect(),
                },
                suprahyoid_mode: params.suprahyoid,
            },
            sharing: CoordinateSharing::new(
                sharing,
                muscle_coords,
                torque_coords,
                nr,
                params.failure == FailureMode::ReservesHold,
            ),
            report,
            fatigue: Fatigue {
                model: fatigue_model,
                rested,
            },
            motion: Motion {
                round_off_residual: ROUND_OFF_RESIDUAL,
                residual_red: vec![0.0; nr],
                qdd_red: vec![0.0; nr],
            },
            loads: Loads {
                wrench: vec![SpatialForce::zero(); nb],
                tau_full: vec![0.0; n],
                level_joints,
            },
            failure: params.failure,
            load_factor_point: params.load_factor_point,
        };
        pipe.set_targets(model, params, &Inputs::default())?;
        if params.failure == FailureMode::HeadMoves {
            pipe.required.limits = Some(pipe.joint_limits(model, params.internal_step)?);
        }
        Ok((pipe, controlled))
    }

    /// Sets the posture target from the preset or, for a custom posture, from `inputs`.
    pub(super) fn set_targets(
        &mut self,
        model: &Model,
        params: &Parameters,
        inputs: &Inputs,
    ) -> Result<(), SimError> {
        let target = match params.posture {
            PosturePreset::Custom => inputs.posture,
            preset => pilot::posture_targets(preset),
        };
        let q_full = pilot::coordinate_targets(model, &target)?;
        let body = &mut self.body;
        let c = &mut self.control;
        let cp = &body.reduced.coupling;
        cp.reduced_from_full(&q_full, &mut c.q_ref)
            .map_err(|e| model_err("posture targets", e))?;
        // The head orientation the target means (the couplers' own map of q_ref, which is
        // what the PD controller tracks).
        cp.expand_positions(&c.q_ref, &mut body.q)
            .map_err(|e| model_err("posture targets", e))?;
        ensure_positions(&mut body.dws, &body.q);
        c.head_target = body.dws.x_ground_body[c.skull].rotation;
        c.head_target_angles = zxy_angles(&c.head_target);
        Ok(())
    }

    /// Joint-limit springs on every reduced coordinate, each with its range and its effective
    /// inertia at the posture target (see [`crate::dynamics::coordinate_limit`]).
    fn joint_limits(&mut self, model: &Model, h: f64) -> Result<CoordinateLimits, SimError> {
        let body = &mut self.body;
        let cp = &body.reduced.coupling;
        cp.expand_positions(&self.control.q_ref, &mut body.q)
            .map_err(|e| model_err("joint limits", e))?;
        let ranges: Vec<[f64; 2]> = cp
            .independent
            .iter()
            .map(|&i| model.coordinates[i].range)
            .collect();
        body.reduced
            .mass_matrix(model, &body.q, &mut body.dws)
            .map_err(|e| model_err("joint limits", e))?;
        let inverse = body
            .reduced
            .mass_reduced
            .clone()
            .try_inverse()
            .ok_or_else(|| SimError::Model("joint limits: the mass matrix is singular".into()))?;
        let inertia: Vec<f64> = (0..ranges.len()).map(|r| 1.0 / inverse[(r, r)]).collect();
        let omega = stable_frequency(ranges.len(), h);
        CoordinateLimits::new(&ranges, &inertia, omega, h).map_err(|e| model_err("joint limits", e))
    }
}

fn model_err(stage: &str, e: impl std::fmt::Display) -> SimError {
    SimError::Model(format!("{stage}: {e}"))
}

/// The seat's motion from the inputs, the load factor moved from where it is measured
/// (`r`, aircraft body axes, m) to the seat: f_seat = f_r − ω̇ × r − ω × (ω × r).
fn base_motion(inputs: &Inputs, r: &Vector3<f64>) -> BaseMotion {
    let (w, dw) = (&inputs.angular_velocity, &inputs.angular_acceleration);
    let transfer = dw.cross(r) + w.cross(&w.cross(r));
    BaseMotion {
        angular_velocity: super::aircraft_to_model(w),
        angular_acceleration: super::aircraft_to_model(dw),
        specific_force: super::aircraft_to_model(
            &(inputs.load_factor * super::STANDARD_GRAVITY - transfer),
        ),
    }
}

/// The multibody state of the step in full coordinates and the workspaces of the dynamics
/// algorithms; every stage that needs the body borrows it in turn.
#[derive(Debug)]
pub(super) struct Body {
    pub(super) dws: DynamicsWorkspace,
    pub(super) reduced: ReducedDynamics,
    /// Positions (rad or m), full coordinates.
    pub(super) q: Vec<f64>,
    /// Rates (rad/s or m/s), full coordinates.
    pub(super) qd: Vec<f64>,
    /// Desired accelerations (rad/s² or m/s²), full coordinates.
    pub(super) qdd: Vec<f64>,
}

impl Body {
    /// Stage 1: the full coordinates and rates of the reduced `state`.
    fn expand(&mut self, state: &State) -> Result<(), StepError> {
        let cp = &self.reduced.coupling;
        cp.expand_positions(&state.q, &mut self.q)
            .map_err(dynamics(Stage::Coordinates))?;
        cp.expand_rates(&state.qd, &mut self.qd)
            .map_err(dynamics(Stage::Coordinates))
    }
}

/// Stage 2: PD posture control towards the target, and the head's orientation against it.
#[derive(Debug)]
pub(super) struct Control {
    pd: PdController,
    /// Posture target per reduced coordinate (rad).
    pub(super) q_ref: Vec<f64>,
    zeros_red: Vec<f64>,
    /// Desired accelerations, reduced coordinates (rad/s²).
    pub(super) qdd_des_red: Vec<f64>,
    /// The skull's body index.
    skull: usize,
    /// Skull orientation in the seat frame at the posture target.
    head_target: nalgebra::Matrix3<f64>,
    /// Its pitch, roll and yaw (rad), as [`zxy_angles`].
    head_target_angles: Vector3<f64>,
}

impl Control {
    /// The desired accelerations at `state`, reduced and (into `body.qdd`) full.
    fn accelerations(&mut self, state: &State, body: &mut Body) -> Result<(), StepError> {
        self.pd.desired_accelerations(
            &state.q,
            &state.qd,
            &self.q_ref,
            &self.zeros_red,
            &self.zeros_red,
            &mut self.qdd_des_red,
        )?;
        body.reduced
            .coupling
            .expand_rates(&self.qdd_des_red, &mut body.qdd)
            .map_err(dynamics(Stage::Control))
    }

    /// The head's orientation outputs from the body's kinematics (`dws`, updated by the joint
    /// reactions); with [`FailureMode::HeadMoves`] a head further than
    /// [`POSTURE_ERROR_ALLOWANCE`] from its target also loses the posture.
    fn head_outputs(&self, dws: &DynamicsWorkspace, failure: FailureMode, out: &mut Outputs) {
        let head = &dws.x_ground_body[self.skull].rotation;
        let angles = zxy_angles(head);
        let error = rotation_angle(&(self.head_target.transpose() * head));
        out.set_vector(Output::HeadOrientation, 0, &angles);
        let off_target = (angles - self.head_target_angles).map(wrap_angle);
        out.set_vector(Output::HeadOrientationError, 0, &off_target);
        out.get_mut(Output::PostureError)[0] = error;
        // NaN loses the posture too.
        let within = error <= POSTURE_ERROR_ALLOWANCE;
        if failure == FailureMode::HeadMoves && !within {
            out.set_posture_held(false);
        }
    }
}

/// Stage 3: the generalized forces the actuators must supply, inverse dynamics less the passive
/// forces (bushings, and the joint-limit springs when the head may move).
#[derive(Debug)]
pub(super) struct Required {
    tau_id: Vec<f64>,
    tau_passive: Vec<f64>,
    tau_full: Vec<f64>,
    /// Joint-limit springs on the reduced coordinates ([`FailureMode::HeadMoves`] only: with
    /// the reserves the posture never leaves its target, which is inside the ranges).
    limits: Option<CoordinateLimits>,
    /// Their generalized forces this step, reduced coordinates (N·m).
    tau_limit_red: Vec<f64>,
    /// The required generalized forces, reduced coordinates (N·m).
    pub(super) tau_red: Vec<f64>,
}

impl Required {
    /// τ_required at the body's q, q̇ and desired q̈ under `base`.
    fn forces(
        &mut self,
        model: &Model,
        base: &BaseMotion,
        state: &State,
        body: &mut Body,
    ) -> Result<(), StepError> {
        required_forces(
            model,
            &body.reduced.coupling,
            &body.q,
            &body.qd,
            &body.qdd,
            base,
            &mut body.dws,
            RequiredForces {
                inverse_dynamics: &mut self.tau_id,
                passive: &mut self.tau_passive,
                full: &mut self.tau_full,
                reduced: &mut self.tau_red,
            },
        )
        .map_err(dynamics(Stage::InverseDynamics))?;
        if let Some(limits) = &self.limits {
            // The limit springs are passive too: they lower what the actuators must supply.
            self.tau_limit_red.fill(0.0);
            limits.add_torques(&state.q, &state.qd, &mut self.tau_limit_red);
            for (t, l) in self.tau_red.iter_mut().zip(&self.tau_limit_red) {
                *t -= l;
            }
        }
        Ok(())
    }
}

/// Stage 4: muscle paths and force bounds (fatigue lowers F_max, Michaud eq. 21).
#[derive(Debug)]
pub(super) struct Muscles {
    pub(super) paths: PathWorkspace,
    hill: Vec<HillMuscle>,
    pub(super) bounds: Vec<ForceBounds>,
    /// Fatigue capacity of each muscle this step (1).
    capacity: Vec<f64>,
    /// The suprahyoid muscles that [`Parameters::suprahyoid`] changes (none when as in the model).
    suprahyoid: Vec<usize>,
    suprahyoid_mode: SuprahyoidMode,
}

impl Muscles {
    /// Lengths, lengthening speeds and moment arms at the body's q and q̇.
    fn paths(&mut self, model: &Model, body: &mut Body) -> Result<(), StepError> {
        muscle_paths(model, &body.q, &body.qd, &mut body.dws, &mut self.paths)
            .map_err(path(Stage::MusclePaths))
    }

    /// Force bounds from the paths and each muscle's fatigue capacity ([`Muscles::capacity`],
    /// set by the fatigue stage).
    fn bounds(&mut self) -> Result<(), StepError> {
        compute_bounds_in_passes(
            &self.hill,
            &self.paths.length,
            &self.paths.lengthening_speed,
            &self.capacity,
            &mut self.bounds,
        )?;
        for &m in &self.suprahyoid {
            let b = &mut self.bounds[m];
            match self.suprahyoid_mode {
                SuprahyoidMode::AsInModel => {}
                SuprahyoidMode::NoPassiveForce => {
                    b.f_min -= b.passive;
                    b.f_max -= b.passive;
                    b.passive = 0.0;
                }
                SuprahyoidMode::Excluded => *b = ForceBounds::default(),
            }
        }
        Ok(())
    }
}

/// Maps reserves on independent rotations onto the model's coupled coordinates (τ_c = Cᵀ·τ).
#[derive(Debug)]
struct CoupledReport {
    coupling: Coupling,
    /// Coupled-reduced index of each `unmet_torque` output.
    rows: Vec<usize>,
    /// Reserves as full generalized forces (N·m).
    full: Vec<f64>,
    /// Their coupled-reduced forces (N·m).
    reduced: Vec<f64>,
}

/// Stage 5's report: the reserves as `unmet` torques, per row, or per coupled coordinate when
/// the rotations are independent (`independent`: the full index of each reduced coordinate).
fn report_unmet(
    sharing: &CoordinateSharing,
    report: Option<&mut CoupledReport>,
    independent: &[usize],
    unmet: &mut [f64],
) -> Result<(), StepError> {
    let reserve = sharing.reserve();
    match report {
        None => unmet.copy_from_slice(reserve.as_slice()),
        Some(rep) => {
            rep.full.fill(0.0);
            for (row, &r) in sharing.rows().iter().enumerate() {
                rep.full[independent[r]] = reserve[row];
            }
            rep.coupling
                .reduce_forces(&rep.full, &mut rep.reduced)
                .map_err(dynamics(Stage::UnmetTorque))?;
            for (u, &r) in unmet.iter_mut().zip(&rep.rows) {
                *u = rep.reduced[r];
            }
        }
    }
    Ok(())
}

/// Stage 6: activation (eq. 8) drives each muscle's fatigue compartments over the step. The
/// compartments live in the state only ([`State::fatigue`], [`MuscleFatigue::N_VALUES`] per
/// muscle): each is read, stepped and written back in place, so a run restored from a saved
/// state follows exactly the arithmetic of the run that saved it.
#[derive(Debug)]
pub(super) struct Fatigue {
    /// The fatigue model, with its propagators over the internal step.
    model: FixedStepFatigue,
    /// A rested muscle of this model (its fibre-group split), into which each muscle's values
    /// are read.
    pub(super) rested: MuscleFatigue,
}

impl Fatigue {
    /// Each muscle's force capacity 1 − M_F (eq. 21 of Michaud et al. 2023) from the state.
    fn capacities(&self, state: &State, capacity: &mut [f64]) -> Result<(), StepError> {
        let (values, _) = state.fatigue.as_chunks::<{ MuscleFatigue::N_VALUES }>();
        for (c, v) in capacity.iter_mut().zip(values) {
            *c = self.model.capacity_of_values(v);
        }
        Ok(())
    }

    /// Muscle forces and activations at the `bounds` into `out` and `state`, and each muscle's
    /// compartments in `state` advanced by `dt` (s) under its activation (0: not advanced).
    /// On an error in muscle m, the forces and activations of every muscle are written and the
    /// compartments of the muscles before m are advanced.
    fn advance(
        &mut self,
        model: &Model,
        bounds: &[ForceBounds],
        forces: &[f64],
        dt: f64,
        state: &mut State,
        out: &mut Outputs,
    ) -> Result<(), StepError> {
        let n = bounds.len().min(forces.len());
        let activation = &mut state.activation[..n];
        for (a, (b, &f)) in activation.iter_mut().zip(bounds.iter().zip(forces)) {
            *a = b.activation(f);
        }
        out.get_mut(Output::MuscleForce)[..n].copy_from_slice(&forces[..n]);
        out.get_mut(Output::MuscleActivation)[..n].copy_from_slice(activation);
        let (compartments, _) = state.fatigue.as_chunks_mut::<{ MuscleFatigue::N_VALUES }>();
        let (active, fatigued) = out.get_pair_mut(Output::MuscleActive, Output::MuscleFatigued);
        let stepped = if dt == self.model.step() {
            self.model
                .step_all_values(compartments, &state.activation[..n], active, fatigued)
        } else {
            self.step_all_other(compartments, &state.activation[..n], dt, active, fatigued)
        };
        stepped.map_err(|(m, source)| StepError::Fatigue {
            muscle: model.muscles[m].name.clone(),
            source,
        })
    }

    /// [`Fatigue::step_other`] for each muscle, as [`FixedStepFatigue::step_all_values`].
    #[cold]
    fn step_all_other(
        &self,
        values: &mut [[f64; MuscleFatigue::N_VALUES]],
        activation: &[f64],
        dt: f64,
        active: &mut [f64],
        fatigued: &mut [f64],
    ) -> Result<(), (usize, crate::fatigue::FatigueError)> {
        let muscles = values
            .iter_mut()
            .zip(activation)
            .zip(active.iter_mut().zip(fatigued.iter_mut()));
        for (m, ((v, &a), (act, fat))) in muscles.enumerate() {
            (*act, *fat) = self.step_other(v, a, dt).map_err(|e| (m, e))?;
        }
        Ok(())
    }

    /// One muscle's step by `dt` (s) other than the internal step (0: not advanced), on its
    /// values in the state; its active and fatigued fractions after it.
    fn step_other(
        &self,
        values: &mut [f64; MuscleFatigue::N_VALUES],
        activation: f64,
        dt: f64,
    ) -> Result<(f64, f64), crate::fatigue::FatigueError> {
        let mut muscle = self.rested;
        muscle.read_trusted_values(values);
        if dt > 0.0 {
            muscle.step(self.model.model(), activation, dt)?;
        }
        muscle.write_values(values)?;
        Ok((muscle.active(), muscle.fatigued()))
    }
}

/// Stage 7 and the integration: forward dynamics with the applied forces, then semi-implicit
/// Euler.
#[derive(Debug)]
pub(super) struct Motion {
    /// [`ROUND_OFF_RESIDUAL`]; tests set it negative to force the full forward dynamics.
    pub(super) round_off_residual: f64,
    residual_red: Vec<f64>,
    /// Accelerations, reduced coordinates (rad/s²).
    qdd_red: Vec<f64>,
}

impl Motion {
    /// The accelerations under the `applied` generalized forces (reduced, N·m), given the
    /// `required` ones and the PD accelerations `qdd_des_red` they were computed for. Returns
    /// whether the full forward dynamics ran (its full-coordinate accelerations are then in
    /// `body.reduced.qdd_full`, else the PD ones in `body.qdd` stand).
    ///
    /// The inverse dynamics of stage 3 already holds the velocity, base-motion and bushing
    /// terms: the accelerations are the PD ones plus M_r⁻¹ times what the actuators supply
    /// beyond the requirement (the load-sharing residual; the same as a full forward dynamics).
    /// The fast solver's reserves are r = τ − R·F, so that residual is round-off and M_r⁻¹ of it
    /// is below the round-off of q̈ itself: the mass matrix is factored only when the actuators
    /// miss the requirement by more (Clarabel's reserves meet the equality only to its
    /// tolerance).
    fn accelerations(
        &mut self,
        model: &Model,
        body: &mut Body,
        qdd_des_red: &[f64],
        applied: &[f64],
        required: &[f64],
    ) -> Result<bool, StepError> {
        let mut scale: f64 = 1.0;
        let mut missed: f64 = 0.0;
        for (res, (a, r)) in self
            .residual_red
            .iter_mut()
            .zip(applied.iter().zip(required))
        {
            *res = a - r;
            scale = scale.max(r.abs());
            missed = missed.max(res.abs());
        }
        if missed <= self.round_off_residual * scale {
            self.qdd_red.copy_from_slice(qdd_des_red);
            return Ok(false);
        }
        body.reduced
            .forward_dynamics_from_inverse(
                model,
                &body.q,
                qdd_des_red,
                &self.residual_red,
                &mut body.dws,
                &mut self.qdd_red,
            )
            .map_err(dynamics(Stage::ForwardDynamics))?;
        Ok(true)
    }

    /// Semi-implicit Euler over `dt` (s): rates first, then positions with the new rates.
    fn integrate(&self, state: &mut State, dt: f64) -> Result<(), StepError> {
        semi_implicit_euler(&mut state.q, &mut state.qd, &self.qdd_red, dt)
            .map_err(dynamics(Stage::Integration))
    }
}

/// Stage 8: the loads at the cervical levels.
#[derive(Debug)]
struct Loads {
    wrench: Vec<SpatialForce>,
    tau_full: Vec<f64>,
    /// Joint index of each cervical level, in [`CERVICAL_LEVELS`] order.
    level_joints: [usize; CERVICAL_LEVELS.len()],
}

impl Loads {
    /// Joint reactions with every force element applied to the bodies, as OpenSim's
    /// JointReaction (the muscles' point `forces` along their `paths` and the bushing
    /// wrenches), and the net intersegmental loads, at the accelerations of stage 7.
    #[allow(clippy::too_many_arguments)]
    fn compute(
        &mut self,
        model: &Model,
        body: &mut Body,
        full_forward: bool,
        base: &BaseMotion,
        paths: &PathWorkspace,
        forces: &[f64],
        out: &mut Outputs,
    ) -> Result<(), StepError> {
        // Stage 3's inverse dynamics ran without wrenches at this state; unless stage 7 replaced
        // its accelerations, its joint forces are reused (the wrenches superposed on them).
        let (qdd_full, free) = if full_forward {
            (&body.reduced.qdd_full, FreeForces::Recompute)
        } else {
            (&body.qdd, FreeForces::Reuse)
        };
        self.wrench.copy_from_slice(&body.dws.bushing_wrench);
        paths
            .add_muscle_wrenches(forces, &mut self.wrench)
            .map_err(path(Stage::JointReactions))?;
        joint_forces(
            model,
            &body.q,
            &body.qd,
            qdd_full,
            base,
            Some(&self.wrench),
            free,
            &mut body.dws,
            &mut self.tau_full,
        )
        .map_err(dynamics(Stage::JointReactions))?;
        let reactions = self.level_joints.map(|j| reaction_of(&body.dws, j));
        // The net intersegmental loads: the same motion with no force element applied (after
        // the reactions, so that those keep reusing stage 3's wrench-free joint forces).
        joint_forces(
            model,
            &body.q,
            &body.qd,
            qdd_full,
            base,
            None,
            free,
            &mut body.dws,
            &mut self.tau_full,
        )
        .map_err(dynamics(Stage::NetLoads))?;
        for (k, (&j, r)) in self.level_joints.iter().zip(&reactions).enumerate() {
            let n = reaction_of(&body.dws, j);
            out.set_vector(Output::LevelReactionForce, k, &r.force_in_parent);
            out.set_vector(Output::LevelReactionMoment, k, &r.moment_in_parent);
            out.set_vector(Output::LevelNetForce, k, &n.force_in_parent);
            out.set_vector(Output::LevelNetMoment, k, &n.moment_in_parent);
        }
        Ok(())
    }
}

/// Splits the reduced coordinates of `cp` into those some muscle spans (rows of the load-sharing
/// problem) and the rest (driven by PD joint torques: the torso joint carries every neck
/// muscle's origin and insertion, so no muscle has a moment arm about it).
fn muscle_driven(
    cp: &Coupling,
    paths: &PathWorkspace,
    n_muscles: usize,
) -> (Vec<usize>, Vec<usize>) {
    let mut muscle_coords = Vec::new();
    let mut torque_coords = Vec::new();
    for (r, &full) in cp.independent.iter().enumerate() {
        let spanned = (0..n_muscles).any(|m| {
            paths.spanned_coordinates(m).iter().any(|&c| {
                c == full
                    || cp
                        .entries
                        .iter()
                        .any(|&(i, col, v)| i == c && col == r && v != 0.0)
            })
        });
        if spanned {
            muscle_coords.push(r)
        } else {
            torque_coords.push(r)
        }
    }
    (muscle_coords, torque_coords)
}
