//! The committed modelDescription/AviatorNeck.xml (and GProfileSource.xml and ElbowFatigue.xml,
//! the other models the library serves, and Arm26Hold.xml, a user's task: the arm26 example
//! config of docs/own-model.md) is exactly what the code generates, it parses
//! with the `fmi` crate's FMI 2.0 schema, and it obeys the spec rules no validator checks
//! (docs/fmi.md §2.1 faults I, N, O, P): VRs unique per base type, no `initial` on inputs,
//! InitialUnknowns in index order, dependencies only on Knowns.
//!
//! Regenerate the committed copy on purpose with
//! `cargo run --release -p fmu-build -- --write-model-description` (add `--model g-profile`
//! for GProfileSource.xml, `--model elbow` for ElbowFatigue.xml, `--osim data/arm26/arm26.osim
//! --config examples/own-model/arm26.toml` for Arm26Hold.xml).

mod fmi_support;

use std::collections::HashSet;
use std::str::FromStr;

use fmi::fmi2::schema::{Causality, Fmi2ModelDescription};

use aviator_neck::fmi::Description;
use aviator_neck::fmi::elbow::{ElbowData, ElbowFatigue};
use aviator_neck::fmi::g_profile_source::GProfileSource;
use aviator_neck::fmi::osim_task::{OsimTask, TaskData};
use aviator_neck::model::packaged::PackagedModel;

/// The committed modelDescription of the model `identifier`.
fn committed_of(identifier: &str) -> String {
    let path = format!(
        "{}/modelDescription/{identifier}.xml",
        env!("CARGO_MANIFEST_DIR")
    );
    std::fs::read_to_string(&path).unwrap_or_else(|e| {
        panic!(
            "{path}: {e}; generate it with `cargo run --release -p fmu-build -- --write-model-description` (with `--model g-profile` for GProfileSource, `--model elbow` for ElbowFatigue, `--osim data/arm26/arm26.osim --config examples/own-model/arm26.toml` for Arm26Hold)"
        )
    })
}

fn committed() -> String {
    committed_of("AviatorNeck")
}

/// Each served model: its identifier, the committed and the generated modelDescription.
fn models() -> Vec<(&'static str, String, String)> {
    vec![
        (
            "AviatorNeck",
            committed(),
            fmi_support::description().model_description,
        ),
        (
            "GProfileSource",
            committed_of("GProfileSource"),
            Description::<GProfileSource>::of(&())
                .unwrap()
                .model_description,
        ),
        (
            "ElbowFatigue",
            committed_of("ElbowFatigue"),
            Description::<ElbowFatigue>::of(
                &ElbowData::read(&PackagedModel::MoblArms41.osim()).unwrap(),
            )
            .unwrap()
            .model_description,
        ),
        (
            "Arm26Hold",
            committed_of("Arm26Hold"),
            Description::<OsimTask>::of(
                &TaskData::read(
                    &PackagedModel::Arm26.osim(),
                    &std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
                        .join("examples/own-model/arm26.toml"),
                )
                .unwrap(),
            )
            .unwrap()
            .model_description,
        ),
    ]
}

#[test]
fn committed_model_description_equals_the_generated_one_byte_for_byte() {
    for (identifier, committed, generated) in models() {
        same_text(identifier, &committed, &generated);
    }
}

fn same_text(identifier: &str, committed: &str, generated: &str) {
    if generated != committed {
        let line = generated
            .lines()
            .zip(committed.lines())
            .position(|(a, b)| a != b)
            .map(|i| i + 1)
            .unwrap_or(generated.lines().count().min(committed.lines().count()) + 1);
        panic!(
            "modelDescription/{identifier}.xml differs from what the code generates, first at line \
             {line}:\n  committed: {:?}\n  generated: {:?}\nIf the change is intended, regenerate it \
             with `cargo run --release -p fmu-build -- --write-model-description` and commit it.",
            committed.lines().nth(line - 1),
            generated.lines().nth(line - 1)
        );
    }
}

#[test]
fn committed_model_description_parses_and_obeys_the_unvalidated_rules() {
    let mut guids = HashSet::new();
    for (identifier, xml, _) in models() {
        obeys_the_unvalidated_rules(identifier, &xml);
        let md = Fmi2ModelDescription::from_str(&xml).unwrap();
        assert!(
            guids.insert(md.guid.clone()),
            "{identifier}: GUID {} reused",
            md.guid
        );
    }
}

fn obeys_the_unvalidated_rules(identifier: &str, xml: &str) {
    let xml = xml.to_string();
    let md = Fmi2ModelDescription::from_str(&xml).expect("parses with fmi-schema");
    assert_eq!(md.fmi_version, "2.0");
    let cs = md.co_simulation.as_ref().expect("CoSimulation");
    assert_eq!(cs.model_identifier, identifier);
    let vars = &md.model_variables.variables;

    // I: no two variables of one base type share a value reference (no accidental aliases).
    let mut seen = HashSet::new();
    for v in vars {
        let base = format!("{:?}", v.elem)
            .split('(')
            .next()
            .unwrap()
            .to_string();
        assert!(
            seen.insert((base, v.value_reference)),
            "{} reuses a VR",
            v.name
        );
    }

    // N: inputs carry no initial attribute (checked on the text: the parser fills defaults).
    let doc = roxmltree::Document::parse(&xml).unwrap();
    let svs: Vec<roxmltree::Node> = doc
        .descendants()
        .filter(|n| n.has_tag_name("ScalarVariable"))
        .collect();
    assert_eq!(svs.len(), vars.len());
    for sv in &svs {
        if sv.attribute("causality") == Some("input") {
            assert!(
                sv.attribute("initial").is_none(),
                "{:?}",
                sv.attribute("name")
            );
        }
    }

    // O and P: Unknowns in ascending index order, with explicit dependencies on Knowns only.
    let index_of = |i: usize| &vars[i - 1];
    let unknowns = |tag: &str| -> Vec<(usize, Option<String>)> {
        doc.descendants()
            .find(|n| n.has_tag_name(tag))
            .unwrap_or_else(|| panic!("no {tag}"))
            .children()
            .filter(|n| n.has_tag_name("Unknown"))
            .map(|n| {
                (
                    n.attribute("index").unwrap().parse().unwrap(),
                    n.attribute("dependencies").map(String::from),
                )
            })
            .collect()
    };
    let outputs: Vec<usize> = vars
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(i, _)| i + 1)
        .collect();
    for tag in ["Outputs", "InitialUnknowns"] {
        let list = unknowns(tag);
        let indices: Vec<usize> = list.iter().map(|(i, _)| *i).collect();
        assert_eq!(indices, outputs, "{tag}: every output, in index order");
        for (i, deps) in &list {
            let deps = deps
                .as_deref()
                .unwrap_or_else(|| panic!("{tag} {i}: dependencies must be explicit"));
            let deps: Vec<usize> = deps
                .split_whitespace()
                .map(|d| d.parse().unwrap())
                .collect();
            assert!(deps.windows(2).all(|w| w[0] < w[1]), "{tag} {i}: ascending");
            for d in deps {
                let known = index_of(d);
                let ok = match tag {
                    // At communication points only inputs are Knowns (no states declared).
                    "Outputs" => known.causality == Causality::Input,
                    // During initialisation: inputs and initial="exact" variables.
                    _ => matches!(known.causality, Causality::Input | Causality::Parameter),
                };
                assert!(
                    ok,
                    "{tag} {i} depends on {} which is not a Known",
                    known.name
                );
            }
        }
    }
}

#[test]
fn the_packaged_fmu_carries_the_committed_model_description() {
    let import = fmi_support::import();
    let path = fmi_support::fmu_path();
    let mut zip = zip::ZipArchive::new(std::fs::File::open(&path).unwrap()).unwrap();
    let mut xml = String::new();
    std::io::Read::read_to_string(&mut zip.by_name("modelDescription.xml").unwrap(), &mut xml)
        .unwrap();
    assert_eq!(xml, committed());
    for entry in [
        "binaries/linux64/AviatorNeck.so",
        "resources/HYOID_1.2_ScaledStrenght_UpdatedInertia.osim",
        "resources/LICENSE-MIT-Use-Agreement.txt",
        "resources/SOURCE.md",
        "documentation/index.html",
    ] {
        let file = zip
            .by_name(entry)
            .unwrap_or_else(|_| panic!("{entry} missing"));
        assert_eq!(
            file.compression(),
            zip::CompressionMethod::Deflated,
            "{entry}"
        );
    }
    // The model's provenance and required citation, as in data/.
    let mut source = Vec::new();
    std::io::Read::read_to_end(
        &mut zip.by_name("resources/SOURCE.md").unwrap(),
        &mut source,
    )
    .unwrap();
    let dir = aviator_neck::model::packaged::PackagedModel::HyoidNeck.dir();
    assert_eq!(source, std::fs::read(dir.join("SOURCE.md")).unwrap());
    drop(import);
}
