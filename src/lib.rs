//! # aviator-neck
//!
//! A fatigable neck musculoskeletal model of a fighter pilot, exported as an FMI 2.0
//! Co-Simulation FMU.
//!
//! ## The step pipeline (one internal step h, default 1 ms)
//! 1. inputs (aircraft load factor at the seat, rates, posture targets) become the base motion;
//! 2. PD posture control gives desired accelerations (`control`);
//! 3. inverse dynamics gives the required generalized forces (`dynamics`);
//! 4. muscle kinematics and Hill curves give moment arms and force bounds (`muscle`);
//! 5. load sharing distributes the torque over the muscles, reserves carry the rest (`load_sharing`);
//! 6. activation drives the fatigue compartments (`fatigue`);
//! 7. forward dynamics advances q, q̇; 8. joint reactions at each cervical level.
//!
//! ## Frames and units
//! SI units throughout the core (m, s, kg, N, N·m, rad). Model frames follow OpenSim (x anterior,
//! y superior, z right). Aircraft inputs follow aerospace body axes (x forward, y right, z down),
//! in g for the load factor.

// `unsafe` is the FMI layer's alone: anywhere else it is a compile error.
#![deny(unsafe_code)]

pub mod codes;
pub mod control;
pub mod dynamics;
pub mod elbow;
pub mod fatigue;
#[allow(unsafe_code)]
pub mod fmi;
pub mod inspect;
pub mod load_sharing;
pub mod model;
pub mod muscle;
pub mod osim_task;
pub mod range;
#[cfg(feature = "tools")]
pub mod report;
pub mod scenario;
pub mod sim;
pub mod spatial;
pub mod strength;
pub mod study;
pub mod units;
