//! The training session of Michaud et al. 2023 §2.1.2: 3 cycles of 3 sets of 10 hammer curls
//! with the dumbbell, each set followed by 90 s of rest, and after each cycle an MVC block (3
//! pulls of 8 s on the fixed rope at 50°, 6 s of rest after each). The whole session is one
//! simulation (the paper's "including the weightlifting series, the resting periods and the MVC
//! evaluations"):
//!
//! * **curl**: the elbow follows q(t) = q_mid − q_amp·cos(2πt/T) from `low_deg` to `high_deg`
//!   and back, the required moment is inverse dynamics with the dumbbell as a point mass at the
//!   hand; load sharing as in the hold, now with each muscle's f_V at its lengthening speed;
//! * **rest**: arm supported, no dumbbell, TL = 0 for every actuator;
//! * **MVC**: isometric at `mvc_angle_deg`, flexors at maximal effort (TL = 1), extensors relaxed
//!   (TL = 0); the model's MVC is the available maximum elbow moment (eq. 9 with eq. 21).
//!
//! The fatigue of each actuator is advanced over each step with the step's TL, as in the hold.
//! The curl's tempo and range are not in the paper: they are [`SessionProtocol`]'s settings.

use super::arm::ElbowArm;
use super::error::ElbowError;
use super::model::ElbowModel;
use super::static_hold::{available_moment, elbow_sharing};
use crate::fatigue::MuscleFatigue;
use crate::muscle::hill::ForceBounds;

/// What the subject does.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SessionPhase {
    /// Hammer curls with the dumbbell.
    Curl,
    /// Rest, arm supported.
    Rest,
    /// A maximal isometric pull on the rope.
    Mvc,
}

impl SessionPhase {
    /// "curl", "rest" or "mvc".
    pub fn name(&self) -> &'static str {
        match self {
            SessionPhase::Curl => "curl",
            SessionPhase::Rest => "rest",
            SessionPhase::Mvc => "mvc",
        }
    }
}

/// The protocol (the paper's counts and rests; the curl's tempo and range are this project's).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SessionProtocol {
    /// Cycles (3).
    pub cycles: u32,
    /// Sets per cycle (3).
    pub sets: u32,
    /// Curls per set (10).
    pub curls: u32,
    /// Duration of one curl, up and down (s).
    pub curl_period: f64,
    /// Elbow flexion at the bottom of a curl (deg).
    pub low_deg: f64,
    /// Elbow flexion at the top of a curl (deg).
    pub high_deg: f64,
    /// Rest after each set (s) (90).
    pub set_rest: f64,
    /// Pulls per MVC block (3).
    pub mvc_pulls: u32,
    /// Duration of a pull (s) (8).
    pub mvc_pull: f64,
    /// Rest after each pull (s) (6).
    pub mvc_rest: f64,
    /// Elbow flexion of the MVCs (deg) (50).
    pub mvc_angle_deg: f64,
}

impl SessionProtocol {
    /// Michaud et al. 2023 §2.1.2, with a 3 s curl from 50° to 120° and back (tempo and range
    /// are not given). The bottom is the MVC angle: lower, the forearm nears the horizontal
    /// (the paper's posture, §4) and the 65 %-MVC dumbbell's moment exceeds what the fresh
    /// calibrated models can pull (with a 40° bottom they fall short from the first curls, by up
    /// to 10–13 N·m; docs/elbow.md).
    pub const MICHAUD_2023: SessionProtocol = SessionProtocol {
        cycles: 3,
        sets: 3,
        curls: 10,
        curl_period: 3.0,
        low_deg: 50.0,
        high_deg: 120.0,
        set_rest: 90.0,
        mvc_pulls: 3,
        mvc_pull: 8.0,
        mvc_rest: 6.0,
        mvc_angle_deg: 50.0,
    };

    /// The session as (phase, duration (s), cycle, set or pull) segments, in order.
    pub fn segments(&self) -> Vec<(SessionPhase, f64, u32, u32)> {
        let mut out = Vec::new();
        for c in 1..=self.cycles {
            for s in 1..=self.sets {
                out.push((
                    SessionPhase::Curl,
                    self.curls as f64 * self.curl_period,
                    c,
                    s,
                ));
                out.push((SessionPhase::Rest, self.set_rest, c, s));
            }
            for p in 1..=self.mvc_pulls {
                out.push((SessionPhase::Mvc, self.mvc_pull, c, p));
                out.push((SessionPhase::Rest, self.mvc_rest, c, p));
            }
        }
        out
    }

    /// Total duration (s).
    pub fn duration(&self) -> f64 {
        self.segments().iter().map(|s| s.1).sum()
    }

    /// Elbow angle (rad), speed (rad/s) and acceleration (rad/s²) at `t` (s) into a curl set.
    pub fn curl_kinematics(&self, t: f64) -> (f64, f64, f64) {
        let lo = self.low_deg.to_radians();
        let hi = self.high_deg.to_radians();
        let (mid, amp) = (0.5 * (lo + hi), 0.5 * (hi - lo));
        let w = 2.0 * std::f64::consts::PI / self.curl_period;
        let (s, c) = (w * t).sin_cos();
        (mid - amp * c, amp * w * s, amp * w * w * c)
    }

    fn validate(&self) -> Result<(), ElbowError> {
        let bad = |name, value, range| Err(ElbowError::Setting { name, value, range });
        if !(self.curl_period > 0.0 && self.set_rest >= 0.0 && self.mvc_rest >= 0.0) {
            return bad(
                "curl period or rest (s)",
                self.curl_period,
                "> 0 and rests >= 0",
            );
        }
        if self.mvc_pull.is_nan() || self.mvc_pull <= 0.0 {
            return bad("mvc_pull (s)", self.mvc_pull, "(0, inf)");
        }
        if !(0.0..self.high_deg).contains(&self.low_deg) || self.high_deg > 130.0 {
            return bad(
                "curl range low_deg",
                self.low_deg,
                "0 <= low < high <= 130 deg",
            );
        }
        Ok(())
    }
}

/// How the session is simulated.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SessionSettings {
    /// Step (s), in (0, 0.1].
    pub dt: f64,
    /// Keep every n-th step (>= 1).
    pub record_every: u32,
}

/// One recorded step.
#[derive(Debug, Clone, PartialEq)]
pub struct SessionSample {
    /// Time from the first curl (s).
    pub time: f64,
    /// Phase.
    pub phase: SessionPhase,
    /// Cycle (1-based).
    pub cycle: u32,
    /// Set (curl, rest) or pull (MVC, rest after it) within the cycle (1-based).
    pub index: u32,
    /// Elbow flexion (rad).
    pub angle: f64,
    /// Required elbow moment (N·m) (0 at rest and in the MVCs).
    pub required: f64,
    /// Available maximum elbow flexion moment at this angle and speed (N·m).
    pub available: f64,
    /// Moment the reserve actuator carries (N·m), when the muscles cannot.
    pub reserve: f64,
    /// Actuator forces (N).
    pub force: Vec<f64>,
    /// Target loads given to the fatigue models (1).
    pub target: Vec<f64>,
    /// MA, MR, MF per actuator (1).
    pub compartments: Vec<[f64; 3]>,
}

/// A whole session.
#[derive(Debug, Clone, PartialEq)]
pub struct SessionRun {
    /// The recorded steps.
    pub samples: Vec<SessionSample>,
    /// Per MVC pull: (cycle, pull, time of its first sample (s), the model's MVC moment at each
    /// step of the pull (N·m)), every step whatever `record_every`.
    pub mvcs: Vec<(u32, u32, f64, Vec<f64>)>,
    /// Steps in which the muscles could not supply the required moment (reserve > 1e-6 N·m).
    pub short_steps: u64,
    /// Largest reserve moment (N·m).
    pub max_reserve: f64,
}

/// Runs the training session for `model` on `arm` with a dumbbell of `dumbbell` (kg).
pub fn training_session(
    arm: &mut ElbowArm,
    model: &ElbowModel,
    dumbbell: f64,
    protocol: &SessionProtocol,
    settings: &SessionSettings,
) -> Result<SessionRun, ElbowError> {
    protocol.validate()?;
    if !(settings.dt > 0.0 && settings.dt <= 0.1) {
        return Err(ElbowError::Setting {
            name: "session dt (s)",
            value: settings.dt,
            range: "(0, 0.1]",
        });
    }
    let record_every = settings.record_every.max(1) as u64;
    let mvc_angle = protocol.mvc_angle_deg.to_radians();
    let probe = model.actuators(&arm.state(mvc_angle, 0.0, 0.0)?.muscles)?;
    let n = probe.len();
    if model.fatigue.len() != n {
        return Err(ElbowError::Setting {
            name: "number of fatigue models",
            value: model.fatigue.len() as f64,
            range: "one per actuator",
        });
    }
    let mut sharing = elbow_sharing(&probe, &model.fatigue, model.criterion)?;
    let mut fatigue: Vec<MuscleFatigue> = model.fatigue.iter().map(MuscleFatigue::rested).collect();
    let mut bounds = vec![ForceBounds::default(); n];
    let mut target = vec![0.0; n];
    let mut force = vec![0.0; n];
    let mut run = SessionRun {
        samples: Vec::new(),
        mvcs: Vec::new(),
        short_steps: 0,
        max_reserve: 0.0,
    };
    let mut step = 0u64;
    for (phase, duration, cycle, index) in protocol.segments() {
        let steps = (duration / settings.dt).round() as u64;
        if phase == SessionPhase::Mvc {
            run.mvcs.push((
                cycle,
                index,
                step as f64 * settings.dt,
                Vec::with_capacity(steps as usize),
            ));
        }
        arm.set_dumbbell(if phase == SessionPhase::Curl {
            dumbbell
        } else {
            0.0
        })?;
        for k in 0..steps {
            let time = step as f64 * settings.dt;
            let (angle, speed, accel) = match phase {
                SessionPhase::Curl => protocol.curl_kinematics(k as f64 * settings.dt),
                _ => (mvc_angle, 0.0, 0.0),
            };
            let state = arm.state(angle, speed, accel)?;
            let actuators = model.actuators(&state.muscles)?;
            for ((b, a), m) in bounds.iter_mut().zip(&actuators).zip(&fatigue) {
                *b = a.bounds(m.capacity().clamp(0.0, 1.0))?;
            }
            let available = available_moment(&actuators, &bounds);
            let (required, mut reserve) = (state.required, 0.0);
            match phase {
                SessionPhase::Curl => {
                    let p = sharing.problem_mut();
                    for (i, (a, b)) in actuators.iter().zip(&bounds).enumerate() {
                        p.moment_arms[(0, i)] = a.moment_arm;
                        p.f_min[i] = b.passive;
                        p.f_max[i] = b.f_max;
                    }
                    p.tau[0] = required;
                    let s = sharing.solve()?;
                    reserve = s.reserve[0];
                    for i in 0..n {
                        force[i] = s.force[i];
                        target[i] = bounds[i].activation(force[i]);
                    }
                    if reserve.abs() > 1e-6 {
                        run.short_steps += 1;
                        run.max_reserve = run.max_reserve.max(reserve.abs());
                    }
                }
                SessionPhase::Rest => {
                    for i in 0..n {
                        force[i] = bounds[i].passive;
                        target[i] = 0.0;
                    }
                }
                SessionPhase::Mvc => {
                    for (i, a) in actuators.iter().enumerate() {
                        let flex = a.is_flexor();
                        force[i] = if flex {
                            bounds[i].f_max
                        } else {
                            bounds[i].passive
                        };
                        target[i] = if flex { 1.0 } else { 0.0 };
                    }
                    if let Some(last) = run.mvcs.last_mut() {
                        last.3.push(available);
                    }
                }
            }
            if step.is_multiple_of(record_every) {
                run.samples.push(SessionSample {
                    time,
                    phase,
                    cycle,
                    index,
                    angle,
                    required: if phase == SessionPhase::Curl {
                        required
                    } else {
                        0.0
                    },
                    available,
                    reserve,
                    force: force.clone(),
                    target: target.clone(),
                    compartments: fatigue
                        .iter()
                        .map(|m| [m.active(), m.resting(), m.fatigued()])
                        .collect(),
                });
            }
            for ((m, fm), &tl) in fatigue.iter_mut().zip(&model.fatigue).zip(&target) {
                m.step(fm, tl, settings.dt)?;
            }
            step += 1;
        }
    }
    Ok(run)
}
