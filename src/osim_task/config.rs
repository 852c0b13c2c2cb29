//! The task config: a TOML file (docs/own-model.md) that says which coordinates of a user's
//! OpenSim model a host drives, where the others are locked, which masses hang where, which
//! muscles share the load by which criterion and how they fatigue. [`TaskConfig`] is the file
//! as written; [`TaskSpec::build`] checks it against the model and resolves every name, so that
//! an error names the config key, the file and the values the key allows.

use std::collections::BTreeMap;
use std::path::Path;

use nalgebra::Vector3;
use serde::Deserialize;

use super::error::{ConfigError, TaskError};
use super::posture::{POSTURE_PRESETS, PosturePreset};
use crate::fatigue::FatigueModel;
use crate::fatigue::presets::{find_preset, preset_names};
use crate::load_sharing::Criterion;
use crate::model::osim::{ReadOptions, read_osim_str_with};
use crate::model::{BodyIndex, CoordinateIndex, Model, MotionType};

/// Most controlled coordinates a config may list (the FMU's input slots are fixed).
pub const MAX_CONTROLLED: usize = 8;
/// Most loads a config may list.
pub const MAX_LOADS: usize = 8;
/// Default largest mass of a load's input (kg).
pub const DEFAULT_MAX_MASS: f64 = 50.0;
/// Largest `max_mass` a load may declare (kg).
pub const MAX_MASS_LIMIT: f64 = 1000.0;
/// Farthest a load's point may lie from its body's origin (m).
pub const MAX_POINT_DISTANCE: f64 = 2.0;
/// FMU names the project's own models use, which a task may not take.
pub const RESERVED_NAMES: [&str; 3] = ["AviatorNeck", "ElbowFatigue", "GProfileSource"];

/// The criteria by config name, in [`Criterion::ALL`] order.
pub const CRITERION_NAMES: [(&str, Criterion); 4] = [
    ("min-max-effort", Criterion::MinMaxEffort),
    ("sum-force-squared", Criterion::SumForceSquared),
    ("sum-effort-squared", Criterion::SumEffortSquared),
    ("fatigue-weighted", Criterion::FatigueWeighted),
];

/// The config name of `criterion`.
pub fn criterion_name(criterion: Criterion) -> &'static str {
    CRITERION_NAMES
        .iter()
        .find(|(_, c)| *c == criterion)
        .map_or("", |(n, _)| n)
}

/// The file as written (every key of docs/own-model.md; unknown keys are errors).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TaskConfig {
    /// The FMU's name: its modelIdentifier, `<name>.fmu` and `binaries/linux64/<name>.so`.
    pub name: String,
    /// One sentence for the modelDescription.
    #[serde(default)]
    pub description: Option<String>,
    /// The muscles that share the load (default: every muscle of the file).
    #[serde(default)]
    pub muscles: Option<Vec<String>>,
    /// Load-sharing criterion by name ([`CRITERION_NAMES`]; default `sum-force-squared`).
    #[serde(default)]
    pub criterion: Option<String>,
    /// A posture preset for the locked coordinates ([`POSTURE_PRESETS`]; default: the file's
    /// default values).
    #[serde(default)]
    pub posture: Option<String>,
    /// Every muscle's fatigue model.
    pub fatigue: FatigueConfig,
    /// Values of locked coordinates (rad or m), over the preset's and the file's.
    #[serde(default)]
    pub locked: BTreeMap<String, f64>,
    /// The coordinates the host drives, in input order.
    pub controlled: Vec<ControlledConfig>,
    /// Masses at points on bodies, each an input, in input order.
    #[serde(default)]
    pub load: Vec<LoadConfig>,
}

/// `[fatigue]`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FatigueConfig {
    /// A preset of [`crate::fatigue::presets`].
    pub preset: String,
    /// Fatigue rate F over the preset's (1/s) (3CC and 3CCr presets).
    #[serde(default)]
    pub fatigue_rate: Option<f64>,
    /// Recovery rate R over the preset's (1/s) (3CC and 3CCr presets).
    #[serde(default)]
    pub recovery_rate: Option<f64>,
    /// Rest multiplier r over the preset's (1) (3CCr presets).
    #[serde(default)]
    pub rest_multiplier: Option<f64>,
}

/// One `[[controlled]]`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ControlledConfig {
    /// The coordinate's name in the model.
    pub coordinate: String,
    /// The input's range (rad or m) (default: the coordinate's range in the file).
    #[serde(default)]
    pub range: Option<[f64; 2]>,
}

/// One `[[load]]`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LoadConfig {
    /// The input's name, `<name>.mass`.
    pub name: String,
    /// The body it hangs on.
    pub body: String,
    /// Where on the body, in the body's frame (m) (default: the body's centre of mass).
    #[serde(default)]
    pub point: Option<[f64; 3]>,
    /// Largest mass the input accepts (kg) (default [`DEFAULT_MAX_MASS`]).
    #[serde(default)]
    pub max_mass: Option<f64>,
}

/// A driven coordinate, resolved.
#[derive(Debug, Clone, PartialEq)]
pub struct Controlled {
    /// Its name.
    pub name: String,
    /// Its index in the model.
    pub index: CoordinateIndex,
    /// The input's range (rad or m).
    pub range: [f64; 2],
    /// Whether it is a length (m) rather than an angle (rad).
    pub translational: bool,
}

/// A load, resolved.
#[derive(Debug, Clone, PartialEq)]
pub struct Load {
    /// The input's name.
    pub name: String,
    /// The body it hangs on.
    pub body: BodyIndex,
    /// Where, in the body's frame (m).
    pub point: Vector3<f64>,
    /// Largest mass the input accepts (kg).
    pub max_mass: f64,
}

/// A config checked against its model: the model with the muscles selected and the other
/// coordinates locked at their values, every name resolved.
#[derive(Debug, Clone, PartialEq)]
pub struct TaskSpec {
    /// The FMU's name.
    pub name: String,
    /// The description (the config's, or one made from the model's name).
    pub description: String,
    /// The model: controlled coordinates free, the others locked at their default values.
    pub model: Model,
    /// The driven coordinates.
    pub controlled: Vec<Controlled>,
    /// The loads.
    pub loads: Vec<Load>,
    /// The criterion.
    pub criterion: Criterion,
    /// Every muscle's fatigue model.
    pub fatigue: FatigueModel,
    /// The fatigue preset's name.
    pub fatigue_preset: String,
}

/// The muscle names of a model file's `ForceSet` (elements whose class ends in `Muscle`), in
/// file order: what `muscles` may list, found before the model is read with only those.
fn muscle_names_in(osim_text: &str) -> Vec<String> {
    let Ok(doc) = roxmltree::Document::parse(osim_text) else {
        return Vec::new();
    };
    doc.descendants()
        .filter(|n| n.has_tag_name("ForceSet"))
        .flat_map(|set| set.children().filter(|c| c.has_tag_name("objects")))
        .flat_map(|objects| objects.children().filter(|c| c.is_element()))
        .filter(|c| c.tag_name().name().ends_with("Muscle"))
        .filter_map(|c| c.attribute("name").map(str::to_string))
        .collect()
}

fn is_b_name(s: &str) -> bool {
    let mut chars = s.chars();
    matches!(chars.next(), Some(c) if c == '_' || c.is_ascii_alphabetic())
        && chars.all(|c| c == '_' || c.is_ascii_alphanumeric())
}

fn list(names: impl IntoIterator<Item = impl AsRef<str>>) -> String {
    let v: Vec<String> = names.into_iter().map(|s| s.as_ref().to_string()).collect();
    if v.is_empty() {
        "none in this model".to_string()
    } else {
        v.join(", ")
    }
}

fn unit(motion: MotionType) -> &'static str {
    match motion {
        MotionType::Translational => "m",
        _ => "rad",
    }
}

impl TaskConfig {
    /// Parses the TOML `text` of the file `file` (named in errors).
    pub fn parse(text: &str, file: &str) -> Result<Self, ConfigError> {
        toml::from_str(text).map_err(|e| {
            let key = match e.span() {
                Some(span) => {
                    let line = text[..span.start.min(text.len())].matches('\n').count() + 1;
                    format!("line {line}")
                }
                None => "(file)".to_string(),
            };
            ConfigError {
                file: file.to_string(),
                key,
                message: e.message().trim().to_string(),
                allowed: "the keys and types of docs/own-model.md".to_string(),
            }
        })
    }
}

impl TaskSpec {
    /// Reads the model file `osim` and the config file `config`, and checks one against the
    /// other.
    pub fn from_files(osim: &Path, config: &Path) -> Result<Self, TaskError> {
        let read = |p: &Path| {
            std::fs::read_to_string(p).map_err(|e| ConfigError {
                file: p.display().to_string(),
                key: "(file)".to_string(),
                message: format!("cannot be read: {e}"),
                allowed: "a readable UTF-8 file".to_string(),
            })
        };
        let osim_text = read(osim)?;
        let config_text = read(config)?;
        Self::build(
            &osim_text,
            &osim.display().to_string(),
            &config_text,
            &config.display().to_string(),
        )
    }

    /// The task of config text `config_text` (file `config_file`) on the model text
    /// `osim_text` (file `osim_file`).
    pub fn build(
        osim_text: &str,
        osim_file: &str,
        config_text: &str,
        config_file: &str,
    ) -> Result<Self, TaskError> {
        let config = TaskConfig::parse(config_text, config_file)?;
        let bad = |key: &str, message: String, allowed: String| ConfigError {
            file: config_file.to_string(),
            key: key.to_string(),
            message,
            allowed,
        };

        if !is_b_name(&config.name) || config.name.len() > 64 {
            return Err(bad(
                "name",
                format!("\"{}\" is not a usable FMU name", config.name),
                "a letter or _, then letters, digits or _, at most 64 characters".into(),
            )
            .into());
        }
        if RESERVED_NAMES.contains(&config.name.as_str()) {
            return Err(bad(
                "name",
                format!("\"{}\" is one of the project's own FMUs", config.name),
                format!("any other name than {}", RESERVED_NAMES.join(", ")),
            )
            .into());
        }

        // Muscles: checked against the file's ForceSet before the model is read with them alone.
        let selected: Option<Vec<&str>> = match &config.muscles {
            None => None,
            Some(names) => {
                let all = muscle_names_in(osim_text);
                if names.is_empty() {
                    return Err(bad(
                        "muscles",
                        "lists no muscle".into(),
                        format!("leave it out for all, or some of {}", list(&all)),
                    )
                    .into());
                }
                for (k, n) in names.iter().enumerate() {
                    if !all.contains(n) {
                        return Err(bad(
                            &format!("muscles[{k}]"),
                            format!("no muscle \"{n}\" in {osim_file}"),
                            list(&all),
                        )
                        .into());
                    }
                    if names[..k].contains(n) {
                        return Err(bad(
                            &format!("muscles[{k}]"),
                            format!("\"{n}\" is listed twice"),
                            "each muscle once".into(),
                        )
                        .into());
                    }
                }
                Some(names.iter().map(String::as_str).collect())
            }
        };
        let options = ReadOptions {
            only_forces: selected.as_deref(),
            ..Default::default()
        };
        let (mut model, _report) = read_osim_str_with(osim_text, osim_file, &options)?;
        model.require_applied_forces()?;
        if model.muscles.is_empty() {
            return Err(bad(
                "muscles",
                format!("{osim_file} has no muscle to share the load"),
                "a model with at least one muscle".into(),
            )
            .into());
        }

        let criterion = match &config.criterion {
            None => Criterion::SumForceSquared,
            Some(name) => CRITERION_NAMES
                .iter()
                .find(|(n, _)| n == name)
                .map(|(_, c)| *c)
                .ok_or_else(|| {
                    bad(
                        "criterion",
                        format!("unknown criterion \"{name}\""),
                        list(CRITERION_NAMES.iter().map(|(n, _)| n)),
                    )
                })?,
        };

        let fatigue = fatigue_model(&config.fatigue, &bad)?;

        let coordinate_names = list(model.coordinates.iter().map(|c| c.name.as_str()));
        let coupler_of = |model: &Model, c: CoordinateIndex| {
            model
                .couplers
                .iter()
                .find(|cc| cc.dependent == c || cc.independent.contains(&c))
                .map(|cc| cc.name.clone())
        };

        // Controlled coordinates.
        if config.controlled.is_empty() || config.controlled.len() > MAX_CONTROLLED {
            return Err(bad(
                "controlled",
                format!("{} entries", config.controlled.len()),
                format!("1 to {MAX_CONTROLLED} [[controlled]] tables"),
            )
            .into());
        }
        let mut controlled = Vec::with_capacity(config.controlled.len());
        for (k, c) in config.controlled.iter().enumerate() {
            let key = format!("controlled[{k}].coordinate");
            let Some(index) = model.coordinate_index(&c.coordinate) else {
                return Err(bad(
                    &key,
                    format!("no coordinate \"{}\" in {osim_file}", c.coordinate),
                    coordinate_names.clone(),
                )
                .into());
            };
            if controlled.iter().any(|x: &Controlled| x.index == index) {
                return Err(bad(
                    &key,
                    format!("\"{}\" is controlled twice", c.coordinate),
                    "each coordinate once".into(),
                )
                .into());
            }
            let coord = &model.coordinates[index];
            if coord.motion_type == MotionType::Coupled {
                return Err(bad(
                    &key,
                    format!(
                        "\"{}\" drives both rotations and translations (Coupled)",
                        c.coordinate
                    ),
                    "a rotational or translational coordinate".into(),
                )
                .into());
            }
            if let Some(cc) = coupler_of(&model, index) {
                return Err(bad(
                    &key,
                    format!(
                        "\"{}\" is coupled by CoordinateCouplerConstraint \"{cc}\", which the \
                         quasi-static task does not reduce",
                        c.coordinate
                    ),
                    "a coordinate of no CoordinateCouplerConstraint".into(),
                )
                .into());
            }
            if config.locked.contains_key(&c.coordinate) {
                return Err(bad(
                    &format!("locked.{}", c.coordinate),
                    format!("\"{}\" is also controlled", c.coordinate),
                    "coordinates that are not controlled".into(),
                )
                .into());
            }
            let file_range = coord.range;
            let u = unit(coord.motion_type);
            let range = c.range.unwrap_or(file_range);
            let rkey = format!("controlled[{k}].range");
            let inside = |x: f64| x >= file_range[0] && x <= file_range[1];
            if !(range[0].is_finite()
                && range[1].is_finite()
                && range[0] < range[1]
                && inside(range[0])
                && inside(range[1]))
            {
                return Err(bad(
                    &rkey,
                    format!(
                        "[{}, {}] {u} is not an increasing range inside the coordinate's",
                        range[0], range[1]
                    ),
                    format!(
                        "[lo, hi] with lo < hi inside the coordinate's range [{}, {}] {u}",
                        file_range[0], file_range[1]
                    ),
                )
                .into());
            }
            if !(range[0] <= 0.0 && range[1] >= 0.0) {
                return Err(bad(
                    &rkey,
                    format!(
                        "[{}, {}] {u} does not contain 0, the input's start value",
                        range[0], range[1]
                    ),
                    "a range that contains 0".into(),
                )
                .into());
            }
            controlled.push(Controlled {
                name: c.coordinate.clone(),
                index,
                range,
                translational: coord.motion_type == MotionType::Translational,
            });
        }

        // Locked coordinates: the preset's values, then the config's.
        if let Some(name) = &config.posture {
            let preset = POSTURE_PRESETS
                .iter()
                .find(|p| p.name == name)
                .ok_or_else(|| {
                    bad(
                        "posture",
                        format!("unknown posture preset \"{name}\""),
                        list(POSTURE_PRESETS.iter().map(|p| p.name)),
                    )
                })?;
            apply_preset(preset, &mut model, &controlled)
                .map_err(|(coordinate, why)| bad("posture", why, coordinate))?;
        }
        for (name, &value) in &config.locked {
            let key = format!("locked.{name}");
            let Some(index) = model.coordinate_index(name) else {
                return Err(bad(
                    &key,
                    format!("no coordinate \"{name}\" in {osim_file}"),
                    coordinate_names.clone(),
                )
                .into());
            };
            if let Some(cc) = model.couplers.iter().find(|cc| cc.dependent == index) {
                return Err(bad(
                    &key,
                    format!(
                        "\"{name}\" follows CoordinateCouplerConstraint \"{}\"; set its \
                         independent coordinate instead",
                        cc.name
                    ),
                    "coordinates that no coupler drives".into(),
                )
                .into());
            }
            let c = &mut model.coordinates[index];
            let [lo, hi] = c.range;
            if !(value.is_finite() && value >= lo && value <= hi) {
                return Err(bad(
                    &key,
                    format!(
                        "{value} {} is outside the coordinate's range",
                        unit(c.motion_type)
                    ),
                    format!("[{lo}, {hi}] {}", unit(c.motion_type)),
                )
                .into());
            }
            c.default_value = value;
        }
        for (i, c) in model.coordinates.iter_mut().enumerate() {
            c.locked = !controlled.iter().any(|x| x.index == i);
        }
        // The couplers' dependent coordinates follow their independent ones, as OpenSim
        // assembles a pose; a coupler may drive another's independent coordinate, so one pass
        // per coupler settles any chain.
        for _ in 0..model.couplers.len() {
            for cc in &model.couplers {
                if let [independent] = cc.independent[..] {
                    let x = model.coordinates[independent].default_value;
                    model.coordinates[cc.dependent].default_value = cc.function.value(x);
                }
            }
        }

        // Loads.
        if config.load.len() > MAX_LOADS {
            return Err(bad(
                "load",
                format!("{} entries", config.load.len()),
                format!("0 to {MAX_LOADS} [[load]] tables"),
            )
            .into());
        }
        let body_names = || list(model.bodies.iter().skip(1).map(|b| b.name.as_str()));
        let mut loads: Vec<Load> = Vec::with_capacity(config.load.len());
        for (k, l) in config.load.iter().enumerate() {
            if !is_b_name(&l.name) || loads.iter().any(|x| x.name == l.name) {
                return Err(bad(
                    &format!("load[{k}].name"),
                    format!("\"{}\" is not a usable, unique input name", l.name),
                    "a letter or _, then letters, digits or _, different for every load".into(),
                )
                .into());
            }
            let body = match model.body_index(&l.body) {
                Some(b) if b > 0 => b,
                _ => {
                    return Err(bad(
                        &format!("load[{k}].body"),
                        format!("no moving body \"{}\" in {osim_file}", l.body),
                        body_names(),
                    )
                    .into());
                }
            };
            let point = l
                .point
                .map_or(model.bodies[body].com, |p| Vector3::new(p[0], p[1], p[2]));
            if !(point.iter().all(|x| x.is_finite()) && point.norm() <= MAX_POINT_DISTANCE) {
                return Err(bad(
                    &format!("load[{k}].point"),
                    format!("[{}, {}, {}] m", point.x, point.y, point.z),
                    format!(
                        "a point in the body's frame within {MAX_POINT_DISTANCE} m of its origin"
                    ),
                )
                .into());
            }
            let max_mass = l.max_mass.unwrap_or(DEFAULT_MAX_MASS);
            if !(max_mass > 0.0 && max_mass <= MAX_MASS_LIMIT) {
                return Err(bad(
                    &format!("load[{k}].max_mass"),
                    format!("{max_mass} kg"),
                    format!("(0, {MAX_MASS_LIMIT}] kg"),
                )
                .into());
            }
            loads.push(Load {
                name: l.name.clone(),
                body,
                point,
                max_mass,
            });
        }
        let description = config.description.clone().unwrap_or_else(|| {
            format!(
                "Quasi-static fatigable task on the OpenSim model {}: {} driven, {} muscles",
                model.name,
                list(controlled.iter().map(|c| c.name.as_str())),
                model.muscles.len()
            )
        });
        Ok(TaskSpec {
            name: config.name,
            description,
            model,
            controlled,
            loads,
            criterion,
            fatigue,
            fatigue_preset: config.fatigue.preset,
        })
    }
}

/// The preset's values set as default values (where the locked coordinates are held); errors
/// with the coordinate the model lacks or that is controlled.
fn apply_preset(
    preset: &PosturePreset,
    model: &mut Model,
    controlled: &[Controlled],
) -> Result<(), (String, String)> {
    for &(name, value) in preset.values {
        let Some(i) = model.coordinate_index(name) else {
            return Err((
                format!("a model with the coordinates of preset \"{}\"", preset.name),
                format!("the model has no coordinate \"{name}\" that the preset sets"),
            ));
        };
        if controlled.iter().any(|c| c.index == i) {
            continue;
        }
        model.coordinates[i].default_value = value;
    }
    Ok(())
}

/// The `[fatigue]` table's model: the preset, with F, R and r replaced where given.
fn fatigue_model(
    f: &FatigueConfig,
    bad: &dyn Fn(&str, String, String) -> ConfigError,
) -> Result<FatigueModel, ConfigError> {
    let preset = find_preset(&f.preset).map_err(|_| {
        bad(
            "fatigue.preset",
            format!("unknown preset \"{}\"", f.preset),
            preset_names().join(", "),
        )
    })?;
    let mut model = preset.model;
    let rate = |key: &str, v: Option<f64>| -> Result<Option<f64>, ConfigError> {
        match v {
            Some(x) if !(x > 0.0 && x <= 1.0) => {
                Err(bad(key, format!("{x} 1/s"), "(0, 1] 1/s".to_string()))
            }
            v => Ok(v),
        }
    };
    let fr = rate("fatigue.fatigue_rate", f.fatigue_rate)?;
    let rr = rate("fatigue.recovery_rate", f.recovery_rate)?;
    if let Some(r) = f.rest_multiplier
        && !(1.0..=100.0).contains(&r)
    {
        return Err(bad(
            "fatigue.rest_multiplier",
            format!("{r}"),
            "[1, 100]".to_string(),
        ));
    }
    let base = match &mut model {
        FatigueModel::ThreeCc(p) => Some(p),
        FatigueModel::ThreeCcr(p) => Some(&mut p.base),
        _ => None,
    };
    match base {
        Some(b) => {
            if let Some(x) = fr {
                b.fatigue_rate = x;
            }
            if let Some(x) = rr {
                b.recovery_rate = x;
            }
        }
        None if fr.is_some() || rr.is_some() => {
            return Err(bad(
                "fatigue.fatigue_rate",
                format!("preset \"{}\" is not a 3CC or 3CCr model", preset.name),
                "F and R overrides for 3CC and 3CCr presets only".to_string(),
            ));
        }
        None => {}
    }
    if let Some(r) = f.rest_multiplier {
        match &mut model {
            FatigueModel::ThreeCcr(p) => p.rest_multiplier = r,
            _ => {
                return Err(bad(
                    "fatigue.rest_multiplier",
                    format!("preset \"{}\" is not a 3CCr model", preset.name),
                    "a 3CCr preset".to_string(),
                ));
            }
        }
    }
    model.validate().map_err(|e| {
        bad(
            "fatigue",
            e.to_string(),
            "parameters the fatigue model accepts".to_string(),
        )
    })?;
    Ok(model)
}
