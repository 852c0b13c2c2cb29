//! The `aviator-neck` command line. Each subcommand lives in its own module; add new ones to
//! [`Command`].

mod fatigue_cmd;
mod fatigue_plot;
mod fit_cmd;
mod inspect_cmd;
mod posture_map_cmd;
mod study_cmd;

use std::process::ExitCode;

use clap::{Parser, Subcommand};

/// Fatigable neck musculoskeletal model of a fighter pilot.
#[derive(Debug, Parser)]
#[command(name = "aviator-neck", version, about, propagate_version = true)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
enum Command {
    /// Run a muscle fatigue model on a constant or CSV target and write its compartments.
    Fatigue(fatigue_cmd::FatigueArgs),
    /// Fit F, R and r of 3CCr to a series of maximal contractions.
    FatigueFit(fit_cmd::FitArgs),
    /// A model's muscle lengths, speeds, moment arms, force bounds and inverse-dynamics
    /// generalized forces at given states, as JSON or CSV.
    ///
    /// For a model and a state of its independent coordinates (the coupled ones follow the
    /// model's couplers, locked ones stay at their default), prints every muscle's length (m),
    /// lengthening speed (m/s), moment arm about each independent coordinate (m), force bounds
    /// F_min, F_max (N) (rigid tendon, De Groote 2016 curves, unfatigued), and per coordinate the
    /// inverse-dynamics generalized force (N·m or N) under gravity (constraint forces ignored, as
    /// OpenSim's InverseDynamicsSolver), the bushings' passive force, the force the actuators
    /// must supply (their difference) and, for independent coordinates, that force reduced
    /// through the couplers. Coordinates not given take their default value and zero speed and
    /// acceleration. Errors go to stderr with exit status 1.
    ///
    /// CSV output: a coordinates table (pose, coordinate, role, unit, value, speed,
    /// acceleration, inverse_dynamics, passive, required, required_reduced, so_reserve,
    /// so_reserve_clarabel), one empty line, then a muscles table (pose, muscle, length,
    /// lengthening_speed, normalized_fiber_length, normalized_fiber_velocity, cos_pennation,
    /// passive_force, active_force_max, f_min, f_max, r_<coordinate> (m) per independent
    /// coordinate, so_force, so_activation, so_force_clarabel, fiber_error); a spreadsheet shows
    /// them one above the other. The so_ columns are empty without --static-optimization; a
    /// muscle shorter than its tendon slack length has empty fibre columns and says so in
    /// fiber_error.
    Inspect(inspect_cmd::InspectArgs),
    /// The largest +Gz load factor at which a fresh neck (fatigue off) holds each posture of a
    /// grid of head yaw × head extension × torso yaw, as CSV and PNG heat maps.
    ///
    /// Each posture is a static hold: the neck is put at rest at the posture target (zero speed,
    /// so the PD control asks for no acceleration) and the load sharing must balance the load
    /// factor's weight, the bushings and the muscles' passive forces with the muscles alone
    /// (posture_held: every unmet torque within 5 % of its requirement plus 0.05 N·m). The
    /// largest load factor held is found by bisection between --g-min and --g-max, assuming a
    /// posture held at some G is held at every smaller G (only the two ends are checked). Writes
    /// DIR/posture_map.csv (head_yaw_deg, head_extension_deg, torso_yaw_deg, head_roll_deg,
    /// torso_pitch_deg, torso_roll_deg; max_g in g, empty when not held at --g-min;
    /// held_at_g_max; limiting_coordinate, the coordinate with the largest unmet torque just above
    /// max_g; c7_t1_reaction_moment_z_1g_Nm, the C7–T1 joint reaction moment about the lateral
    /// axis at 1 G with the muscle forces applied, in N·m, extension positive;
    /// c7_t1_net_moment_z_1g_Nm, the moment about that axis that holds the weight
    /// above C7–T1 at 1 G, in N·m, extension positive, negative when the head's centre of
    /// gravity is behind the joint) and one heat map DIR/max_g_torso_yaw_<deg>.png per torso yaw.
    /// Errors go to stderr with exit status 1.
    PostureMap(posture_map_cmd::PostureMapArgs),
    /// One run of the aviator study: the idealized ACM profile scaled to --peak-g, in a posture,
    /// with a helmet mass and any FMU parameter set by name, and the study's metrics
    /// (aviator_neck::study::run_study; C7–T1 compression per G, net moment per G, posterior
    /// force share, fatigue at the end, when the posture is first lost, …).
    ///
    /// Parameters are named and range-checked as in the FMU (`--param fatigue.model=1`; the
    /// names and ranges are those of modelDescription.xml). With --json the metrics are one JSON
    /// object with the field names of StudyMetrics (units in its documentation; a metric that
    /// cannot be computed, such as a slope against a constant G, and a posture never lost are
    /// null). Errors go to stderr with exit status 1.
    Study(study_cmd::StudyArgs),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Fatigue(args) => fatigue_cmd::run(&args),
        Command::FatigueFit(args) => fit_cmd::run(&args),
        Command::Inspect(args) => inspect_cmd::run(&args),
        Command::PostureMap(args) => posture_map_cmd::run(&args),
        Command::Study(args) => study_cmd::run(&args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("error: {message}");
            ExitCode::FAILURE
        }
    }
}
