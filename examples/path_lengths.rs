//! Muscle-tendon lengths and moment arms of a model's muscles at given poses, as JSON on
//! standard output: what `tests/python/test_opensim_wrap.py` compares with OpenSim 4.6.
//!
//! ```sh
//! cargo run --release --example path_lengths -- MODEL.osim POSES.csv
//! ```
//!
//! `POSES.csv` has a header of coordinate names and one pose per row (rad or m); coordinates not
//! named keep their default values, couplers are not applied (every coordinate is taken as
//! given). For each pose the output lists every muscle's length (m) and its moment arms
//! `−∂l/∂q` (m or 1) about the named coordinates, from the path module with full moment arms.

use std::path::Path;

use aviator_neck::dynamics::DynamicsWorkspace;
use aviator_neck::model::osim::read_osim_file;
use aviator_neck::muscle::path::{PathWorkspace, muscle_paths};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    if args.len() != 3 {
        return Err("usage: path_lengths MODEL.osim POSES.csv".into());
    }
    let model = read_osim_file(Path::new(&args[1]))?;
    let text = std::fs::read_to_string(&args[2])?;
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().ok_or("empty poses file")?.split(',').collect();
    let columns: Vec<usize> = header
        .iter()
        .map(|n| {
            model
                .coordinate_index(n.trim())
                .ok_or_else(|| format!("unknown coordinate '{n}'"))
        })
        .collect::<Result<_, _>>()?;
    let mut dws = DynamicsWorkspace::new(&model)?;
    let mut pws = PathWorkspace::new(&model, &dws, None)?;
    let n = model.coordinates.len();
    let qd = vec![0.0; n];
    let mut out = Vec::new();
    for line in lines.filter(|l| !l.trim().is_empty()) {
        let mut q: Vec<f64> = model.coordinates.iter().map(|c| c.default_value).collect();
        for (v, &c) in line.split(',').zip(&columns) {
            q[c] = v.trim().parse()?;
        }
        muscle_paths(&model, &q, &qd, &mut dws, &mut pws)?;
        let muscles: Vec<serde_json::Value> = model
            .muscles
            .iter()
            .enumerate()
            .map(|(m, mu)| {
                let arms: serde_json::Map<String, serde_json::Value> = columns
                    .iter()
                    .map(|&c| {
                        (
                            model.coordinates[c].name.clone(),
                            pws.moment_arm[(m, c)].into(),
                        )
                    })
                    .collect();
                serde_json::json!({"name": mu.name, "length": pws.length[m], "moment_arm": arms})
            })
            .collect();
        out.push(serde_json::Value::Array(muscles));
    }
    println!("{}", serde_json::to_string(&out)?);
    Ok(())
}
