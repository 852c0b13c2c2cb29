//! The models this one shared library serves, and `fmi2Instantiate`'s choice among them by the
//! GUID the host passes. Each FMU ships the same library renamed to its `modelIdentifier`
//! (fmu-build `--model`); a model is served by implementing [`FmuModel`] and adding one line to
//! [`MODELS`].

use std::path::Path;

use fmi_sys::fmi2::fmi2CallbackFunctions;

use super::component::Component;
use super::elbow::ElbowFatigue;
use super::fmu_model::FmuModel;
use super::g_profile_source::GProfileSource;
use super::instance::Instance;
use super::neck::AviatorNeck;
use super::osim_task::OsimTask;

/// What `fmi2Instantiate` was given, once checked.
#[derive(Debug, Clone, Copy)]
pub struct Request<'a> {
    /// `fmuGUID`.
    pub guid: &'a str,
    /// The folder `fmuResourceLocation` names.
    pub resource_dir: &'a Path,
    /// The host's callbacks.
    pub callbacks: fmi2CallbackFunctions,
    /// `instanceName`.
    pub instance_name: &'a str,
    /// `loggingOn`.
    pub logging_on: bool,
}

/// Why a model did not instantiate.
#[derive(Debug, Clone, PartialEq)]
pub enum Refusal {
    /// The GUID is not this model's, which is `ours`.
    OtherGuid {
        /// The model's GUID.
        ours: String,
        /// The full message.
        message: String,
    },
    /// The model could not be instantiated.
    Failed(String),
}

/// An instance of `M` if the request's GUID is `M`'s, else why not.
pub type Instantiator = fn(&Request) -> Result<Box<dyn Component>, Refusal>;

/// Every served model: those that need no resources first (cheap to try), then a user's task
/// (which needs its config, `task.toml`, before it reads any model, and so comes before the elbow,
/// whose MoBL-ARMS 41 file a task may carry too), the elbow (which looks for its own MoBL-ARMS 41
/// file only), the neck (the default, whose reasons a host with a wrong GUID sees) last.
pub const MODELS: &[(&str, Instantiator)] = &[
    (GProfileSource::IDENTIFIER, instantiate::<GProfileSource>),
    (OsimTask::IDENTIFIER, instantiate::<OsimTask>),
    (ElbowFatigue::IDENTIFIER, instantiate::<ElbowFatigue>),
    (AviatorNeck::IDENTIFIER, instantiate::<AviatorNeck>),
];

/// An instance of `M` for `request`, if the GUID is `M`'s.
pub fn instantiate<M: FmuModel>(request: &Request) -> Result<Box<dyn Component>, Refusal> {
    let failed = |e: &dyn std::fmt::Display| Refusal::Failed(e.to_string());
    let data = M::load(request.resource_dir).map_err(|e| failed(&e))?;
    let inst = Instance::<M>::new(
        data,
        request.callbacks,
        request.instance_name,
        request.logging_on,
    )
    .map_err(|e| failed(&e))?;
    if inst.guid() != request.guid {
        return Err(Refusal::OtherGuid {
            ours: inst.guid().to_string(),
            message: format!(
                "fmuGUID {} does not match this FMU's {} (modelDescription.xml and resources/ \
                 come from different builds)",
                request.guid,
                inst.guid()
            ),
        });
    }
    Ok(Box::new(inst))
}

/// The instance of the model whose GUID the request names; if none, the last model's (the
/// neck's) reason, naming the GUIDs of the others.
pub fn instantiate_by_guid(request: &Request) -> Result<Box<dyn Component>, String> {
    let mut others = Vec::new();
    let mut last = String::new();
    for (k, (identifier, instantiate)) in MODELS.iter().enumerate() {
        match instantiate(request) {
            Ok(component) => return Ok(component),
            Err(refusal) if k + 1 == MODELS.len() => {
                last = match refusal {
                    Refusal::OtherGuid { message, .. } | Refusal::Failed(message) => message,
                }
            }
            Err(Refusal::OtherGuid { ours, .. }) => others.push(format!("{identifier}'s {ours}")),
            Err(Refusal::Failed(reason)) => others.push(format!("{identifier} ({reason})")),
        }
    }
    if others.is_empty() {
        Err(last)
    } else {
        Err(format!(
            "{last}; nor is it the GUID of {}",
            others.join(" or ")
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::instance::{table_for, table_of};
    use crate::fmi::test_support::{capturing_callbacks, neck_model, neck_model_file};

    fn request<'a>(guid: &'a str, dir: &'a Path) -> Request<'a> {
        Request {
            guid,
            resource_dir: dir,
            callbacks: capturing_callbacks(),
            instance_name: "by-guid",
            logging_on: true,
        }
    }

    #[test]
    fn the_guid_picks_the_model_and_a_wrong_one_names_every_model() {
        let neck_dir = neck_model_file().parent().unwrap().to_path_buf();
        let empty = tempfile::tempdir().unwrap();
        let profile = table_of::<GProfileSource>(&()).unwrap().guid();
        let neck = table_for(&neck_model()).unwrap().guid();
        // The profile needs no resources; the neck finds its model file.
        let mut c = instantiate_by_guid(&request(&profile, empty.path())).unwrap();
        assert_eq!(c.guid(), profile);
        assert!(c.as_any().is::<Instance<GProfileSource>>());
        let mut c = instantiate_by_guid(&request(&neck, &neck_dir)).unwrap();
        assert_eq!(c.guid(), neck);
        assert!(c.as_any().is::<Instance<AviatorNeck>>());
        // The elbow finds its MoBL-ARMS 41 file; the neck's folder has none.
        let mobl = crate::model::packaged::PackagedModel::MoblArms41.osim();
        let elbow_dir = mobl.parent().unwrap();
        let elbow = table_of::<ElbowFatigue>(&crate::fmi::elbow::ElbowData::read(&mobl).unwrap())
            .unwrap()
            .guid();
        let mut c = instantiate_by_guid(&request(&elbow, elbow_dir)).unwrap();
        assert_eq!(c.guid(), elbow);
        assert!(c.as_any().is::<Instance<ElbowFatigue>>());
        assert!(instantiate_by_guid(&request(&elbow, &neck_dir)).is_err());
        // A user's task: its config beside its model picks OsimTask; a task on MoBL-ARMS 41
        // leaves the elbow's GUID to the elbow.
        let task_dir = tempfile::tempdir().unwrap();
        let examples = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/own-model");
        std::fs::copy(&mobl, task_dir.path().join("MOBL_ARMS_41.osim")).unwrap();
        std::fs::copy(
            examples.join("mobl-arms-41-7m.toml"),
            task_dir.path().join(crate::fmi::osim_task::CONFIG_FILE),
        )
        .unwrap();
        let data = OsimTask::load(task_dir.path()).unwrap();
        let task = table_of::<OsimTask>(&data).unwrap().guid();
        let mut c = instantiate_by_guid(&request(&task, task_dir.path())).unwrap();
        assert_eq!(c.guid(), task);
        assert!(c.as_any().is::<Instance<OsimTask>>());
        let mut c = instantiate_by_guid(&request(&elbow, task_dir.path())).unwrap();
        assert!(c.as_any().is::<Instance<ElbowFatigue>>());
        assert!(instantiate_by_guid(&request(&task, &neck_dir)).is_err());
        let m = instantiate_by_guid(&request("{wrong}", &neck_dir))
            .err()
            .expect("refused");
        assert!(
            m.contains(&format!(
                "fmuGUID {{wrong}} does not match this FMU's {neck}"
            )) && m.contains(&format!("GProfileSource's {profile}")),
            "{m}"
        );
    }
}
