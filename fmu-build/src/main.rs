//! Packages aviator-neck's models as FMI 2.0 Co-Simulation FMUs, and assembles SSP archives.
//!
//! `cargo run --release -p fmu-build` builds the cdylib (`cargo build --profile fmu-lib --lib
//! --no-default-features`: no command line, plots or debug information) and
//! writes `target/fmu/AviatorNeck.fmu` with modelDescription.xml, binaries/linux64/AviatorNeck.so,
//! resources/ (the neck model, its licence and its SOURCE.md: provenance and required citation)
//! and documentation/index.html, the two documents
//! generated from the variable table of the packaged model.
//!
//! `--model g-profile` writes `target/fmu/GProfileSource.fmu` instead: the same library (it
//! serves every model and picks one by the GUID at fmi2Instantiate) renamed to
//! binaries/linux64/GProfileSource.so, with its own modelDescription and no resources.
//!
//! `--model elbow` writes `target/fmu/ElbowFatigue.fmu`: the same library as
//! binaries/linux64/ElbowFatigue.so, with resources/MOBL_ARMS_41.osim, its licence and its
//! SOURCE.md (the citation its licence requires).
//!
//! `--osim FILE --config FILE` packages a user's OpenSim model as a quasi-static fatigable task
//! (docs/own-model.md): `target/fmu/<name>.fmu`, `<name>` the config's, with the library as
//! `binaries/linux64/<name>.so` and resources/ holding the model, its licence (the one LICENSE*
//! file of the model's folder, or --license) and the config as `task.toml`. Without --config,
//! --osim packages another neck file as AviatorNeck.
//!
//! `cargo run -p fmu-build -- --write-model-description` regenerates the committed
//! `modelDescription/<modelIdentifier>.xml` of the chosen model instead (the test
//! `fmi_model_description` fails while a committed copy differs from what the code generates).
//!
//! `--ssp examples/ssp/SystemStructure.ssd` assembles `target/ssp/<name>.ssp` (the name of the
//! SSD's root element): the SSD as
//! `SystemStructure.ssd` and every FMU it names (`source="resources/X.fmu"`) from `target/fmu/`.

use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

use aviator_neck::fmi::elbow::{ElbowData, ElbowFatigue};
use aviator_neck::fmi::g_profile_source::GProfileSource;
use aviator_neck::fmi::neck::AviatorNeck;
use aviator_neck::fmi::osim_task::{CONFIG_FILE, OsimTask, TaskData};
use aviator_neck::fmi::{Description, FmuModel, resources};
use aviator_neck::model::packaged::PackagedModel;
use clap::{Parser, ValueEnum};
use thiserror::Error;

/// The models the library serves.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
enum ModelChoice {
    /// AviatorNeck: the fatigable neck (the default).
    AviatorNeck,
    /// GProfileSource: a +Gz profile as AviatorNeck's load_factor inputs.
    GProfile,
    /// ElbowFatigue: the fatigable elbow of Michaud et al. 2023 (MoBL-ARMS 41).
    Elbow,
}

#[derive(Debug, Parser)]
#[command(
    about = "Packages aviator-neck as target/fmu/AviatorNeck.fmu (FMI 2.0 Co-Simulation), or \
             another of its models (--model), or assembles an SSP archive (--ssp)"
)]
struct Args {
    /// Which model to package.
    #[arg(long, value_enum, default_value = "aviator-neck")]
    model: ModelChoice,
    /// Only regenerate the committed `modelDescription/<modelIdentifier>.xml` of the model.
    #[arg(long)]
    write_model_description: bool,
    /// Assemble `target/ssp/<name>.ssp` (the name of the SSD's root element) from this SSD and
    /// the FMUs it names, taken from target/fmu/ (package them first); nothing is built.
    #[arg(long, value_name = "SSD")]
    ssp: Option<PathBuf>,
    /// Model file to package (default: the HYOID 1.2 neck in the repository's data/); its
    /// folder must hold LICENSE-MIT-Use-Agreement.txt or the file given by --license.
    #[arg(long)]
    osim: Option<PathBuf>,
    /// Licence file shipped beside the model in resources/.
    #[arg(long)]
    license: Option<PathBuf>,
    /// A task config (docs/own-model.md): package --osim as a user's quasi-static fatigable task,
    /// `target/fmu/<name>.fmu`, instead of a neck.
    #[arg(long, value_name = "FILE", requires = "osim")]
    config: Option<PathBuf>,
    /// Use the already built target/fmu-lib/libaviator_neck.so instead of running cargo.
    #[arg(long)]
    no_build: bool,
}

/// A failed step, named.
#[derive(Debug, Error)]
enum BuildError {
    #[error("step 1/4 (find the model data): {0}")]
    Data(String),
    #[error("step 2/4 (read the model and generate modelDescription.xml): {0}")]
    Describe(String),
    #[error(
        "step 3/4 (build the cdylib with `cargo build --profile fmu-lib --lib -p aviator-neck --no-default-features`): {0}"
    )]
    Build(String),
    #[error("step 4/4 (write {path}): {reason}")]
    Package { path: PathBuf, reason: String },
}

fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("fmu-build sits inside the repository")
        .to_path_buf()
}

fn target_dir(root: &Path) -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("target"))
}

/// The model file and its licence.
fn model_files(args: &Args) -> Result<(PathBuf, PathBuf), BuildError> {
    let neck = PackagedModel::HyoidNeck;
    let osim = args.osim.clone().unwrap_or_else(|| neck.osim());
    let license = match &args.license {
        Some(p) => p.clone(),
        None => osim
            .parent()
            .unwrap_or(Path::new("."))
            .join(neck.license_name()),
    };
    for f in [&osim, &license] {
        if !f.is_file() {
            return Err(BuildError::Data(format!("{} does not exist", f.display())));
        }
    }
    Ok((osim, license))
}

/// Cargo profile of the FMU's library (Cargo.toml): release without debug information, in its
/// own folder, so that building it never invalidates the test build's library (a cdylib has
/// one fingerprint per profile, and the two differ in features).
const FMU_PROFILE: &str = "fmu-lib";

/// Where [`build_cdylib`] leaves the library.
fn cdylib_path(root: &Path) -> PathBuf {
    target_dir(root)
        .join(FMU_PROFILE)
        .join("libaviator_neck.so")
}

/// Builds the shared library without the `tools` feature (command line, plots, calibration): the
/// FMU links only the simulation core and its FMI layer.
fn build_cdylib(root: &Path) -> Result<PathBuf, BuildError> {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let status = Command::new(cargo)
        .current_dir(root)
        .args([
            "build",
            "--profile",
            FMU_PROFILE,
            "--lib",
            "-p",
            "aviator-neck",
            "--no-default-features",
        ])
        .status()
        .map_err(|e| BuildError::Build(format!("cannot run cargo: {e}")))?;
    if !status.success() {
        return Err(BuildError::Build(format!("cargo exited with {status}")));
    }
    let lib = cdylib_path(root);
    if !lib.is_file() {
        return Err(BuildError::Build(format!(
            "{} was not produced",
            lib.display()
        )));
    }
    Ok(lib)
}

/// Writes the zip to `fmu` (through a temporary file, so a failed run leaves no half FMU or
/// SSP).
fn write_fmu(fmu: &Path, entries: &[(String, Vec<u8>, u32)]) -> Result<(), BuildError> {
    let fail = |reason: String| BuildError::Package {
        path: fmu.to_path_buf(),
        reason,
    };
    let dir = fmu.parent().expect("fmu path has a folder");
    std::fs::create_dir_all(dir).map_err(|e| fail(format!("cannot create the folder: {e}")))?;
    let tmp = fmu.with_extension("part");
    let file = std::fs::File::create(&tmp).map_err(|e| fail(format!("cannot create: {e}")))?;
    let mut zip = zip::ZipWriter::new(file);
    for (name, bytes, mode) in entries {
        let options = zip::write::SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Deflated)
            .last_modified_time(zip::DateTime::default())
            .unix_permissions(*mode);
        zip.start_file(name.as_str(), options)
            .and_then(|()| zip.write_all(bytes).map_err(zip::result::ZipError::from))
            .map_err(|e| fail(format!("entry {name}: {e}")))?;
    }
    zip.finish()
        .map_err(|e| fail(format!("cannot finish the archive: {e}")))?;
    std::fs::rename(&tmp, fmu).map_err(|e| fail(format!("cannot move into place: {e}")))?;
    Ok(())
}

/// The cdylib to ship: built now, or the existing one with --no-build.
fn library(root: &Path, args: &Args) -> Result<PathBuf, BuildError> {
    if args.no_build {
        Ok(cdylib_path(root))
    } else {
        build_cdylib(root)
    }
}

fn read(p: &Path) -> Result<Vec<u8>, BuildError> {
    std::fs::read(p).map_err(|e| BuildError::Package {
        path: p.to_path_buf(),
        reason: format!("cannot read: {e}"),
    })
}

/// Writes `modelDescription/<identifier>.xml`.
fn write_model_description(root: &Path, identifier: &str, xml: &str) -> Result<(), BuildError> {
    let path = root
        .join("modelDescription")
        .join(format!("{identifier}.xml"));
    std::fs::create_dir_all(path.parent().expect("has a folder"))
        .and_then(|()| std::fs::write(&path, xml))
        .map_err(|e| BuildError::Package {
            path: path.clone(),
            reason: e.to_string(),
        })?;
    println!("fmu-build: wrote {}", path.display());
    Ok(())
}

/// The FMU of model `M`: its modelDescription, the library under its identifier, `resources`
/// and its documentation.
fn package<M: FmuModel>(
    root: &Path,
    args: &Args,
    description: Description<M>,
    resources: Vec<(String, Vec<u8>, u32)>,
) -> Result<(), BuildError> {
    let id = description.identifier.clone();
    if args.write_model_description {
        return write_model_description(root, &id, &description.model_description);
    }
    let lib = library(root, args)?;
    let mut entries = vec![
        (
            "modelDescription.xml".to_string(),
            description.model_description.into_bytes(),
            0o644,
        ),
        (format!("binaries/linux64/{id}.so"), read(&lib)?, 0o755),
    ];
    entries.extend(resources);
    entries.push((
        "documentation/index.html".to_string(),
        description.documentation.into_bytes(),
        0o644,
    ));
    let fmu = target_dir(root).join("fmu").join(format!("{id}.fmu"));
    write_fmu(&fmu, &entries)?;
    println!(
        "fmu-build: wrote {} ({} variables, GUID {})",
        fmu.display(),
        description.table.variables().len(),
        description.table.guid(),
    );
    Ok(())
}

fn run_neck(root: &Path, args: &Args) -> Result<(), BuildError> {
    let (osim, license) = model_files(args)?;
    let model =
        resources::read_model_file(&osim).map_err(|e| BuildError::Describe(e.to_string()))?;
    let description =
        Description::<AviatorNeck>::of(&model).map_err(|e| BuildError::Describe(e.to_string()))?;
    // The packaged model's provenance must travel with it; a user's model's does when present.
    let files = model_resources(&osim, &license, args.osim.is_none())?;
    package(root, args, description, files)?;
    if !args.write_model_description {
        println!("fmu-build: neck model {}", model.name);
    }
    Ok(())
}

/// The licence of a user's model: --license, else the one `LICENSE*` file beside the model.
fn task_license(args: &Args, osim: &Path) -> Result<PathBuf, BuildError> {
    if let Some(p) = &args.license {
        return if p.is_file() {
            Ok(p.clone())
        } else {
            Err(BuildError::Data(format!(
                "--license {} does not exist",
                p.display()
            )))
        };
    }
    let dir = osim.parent().unwrap_or(Path::new("."));
    let dir = if dir.as_os_str().is_empty() {
        Path::new(".")
    } else {
        dir
    };
    let mut found: Vec<PathBuf> = std::fs::read_dir(dir)
        .map_err(|e| BuildError::Data(format!("{} cannot be read: {e}", dir.display())))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| {
            p.is_file()
                && p.file_name()
                    .is_some_and(|n| n.to_string_lossy().starts_with("LICENSE"))
        })
        .collect();
    found.sort();
    match found.len() {
        1 => Ok(found.remove(0)),
        0 => Err(BuildError::Data(format!(
            "{} holds no LICENSE* file for {}: give the model's licence with --license",
            dir.display(),
            osim.display()
        ))),
        _ => Err(BuildError::Data(format!(
            "{} holds several LICENSE* files ({}): choose the model's with --license",
            dir.display(),
            found
                .iter()
                .map(|p| p.display().to_string())
                .collect::<Vec<_>>()
                .join(", ")
        ))),
    }
}

fn run_task(root: &Path, args: &Args, config: &Path) -> Result<(), BuildError> {
    if args.model != ModelChoice::AviatorNeck {
        return Err(BuildError::Data(
            "--config packages a user's model: leave --model out".into(),
        ));
    }
    let osim = args
        .osim
        .clone()
        .expect("clap requires --osim with --config");
    for f in [&osim, &config.to_path_buf()] {
        if !f.is_file() {
            return Err(BuildError::Data(format!("{} does not exist", f.display())));
        }
    }
    let license = task_license(args, &osim)?;
    let data = TaskData::read(&osim, config).map_err(|e| BuildError::Describe(e.to_string()))?;
    let description =
        Description::<OsimTask>::of(&data).map_err(|e| BuildError::Describe(e.to_string()))?;
    let mut files = model_resources(&osim, &license, false)?;
    files.push((format!("resources/{CONFIG_FILE}"), read(config)?, 0o644));
    package(root, args, description, files)?;
    if !args.write_model_description {
        let s = data.spec();
        println!(
            "fmu-build: task {} on {} ({} controlled, {} loads, {} muscles)",
            s.name,
            s.model.name,
            s.controlled.len(),
            s.loads.len(),
            s.model.muscles.len()
        );
    }
    Ok(())
}

fn run_g_profile(root: &Path, args: &Args) -> Result<(), BuildError> {
    if args.osim.is_some() || args.license.is_some() {
        return Err(BuildError::Data(
            "--osim and --license apply to --model aviator-neck only".into(),
        ));
    }
    let description =
        Description::<GProfileSource>::of(&()).map_err(|e| BuildError::Describe(e.to_string()))?;
    package(root, args, description, Vec::new())
}

fn run_elbow(root: &Path, args: &Args) -> Result<(), BuildError> {
    if args.osim.is_some() || args.license.is_some() {
        return Err(BuildError::Data(
            "--osim and --license apply to --model aviator-neck only".into(),
        ));
    }
    let mobl = PackagedModel::MoblArms41;
    let (osim, license) = (mobl.osim(), mobl.license());
    let source = source_file(&osim);
    for f in [&osim, &license, &source] {
        if !f.is_file() {
            return Err(BuildError::Data(format!("{} does not exist", f.display())));
        }
    }
    let data = ElbowData::read(&osim).map_err(|e| BuildError::Describe(e.to_string()))?;
    let description =
        Description::<ElbowFatigue>::of(&data).map_err(|e| BuildError::Describe(e.to_string()))?;
    let files = vec![
        (
            format!("resources/{}", mobl.osim_name()),
            read(&osim)?,
            0o644,
        ),
        (
            format!("resources/{}", mobl.license_name()),
            read(&license)?,
            0o644,
        ),
        (format!("resources/{SOURCE}"), read(&source)?, 0o644),
    ];
    package(root, args, description, files)
}

/// The name of a model folder's provenance, licence summary and required citation.
const SOURCE: &str = "SOURCE.md";

/// `SOURCE.md` beside the model file `osim`.
/// The `resources/` entries (path in the archive, bytes, mode) of a model: the .osim file, its
/// licence and, beside the model, its provenance and required citation (`SOURCE.md`), which
/// `source_required` makes an error to lack.
fn model_resources(
    osim: &Path,
    license: &Path,
    source_required: bool,
) -> Result<Vec<(String, Vec<u8>, u32)>, BuildError> {
    let entry = |p: &Path| -> Result<(String, Vec<u8>, u32), BuildError> {
        let name = p.file_name().expect("a file").to_string_lossy();
        Ok((format!("resources/{name}"), read(p)?, 0o644))
    };
    let mut files = vec![entry(osim)?, entry(license)?];
    let source = source_file(osim);
    if source.is_file() {
        files.push(entry(&source)?);
    } else if source_required {
        return Err(BuildError::Data(format!(
            "{} does not exist",
            source.display()
        )));
    }
    Ok(files)
}

fn source_file(osim: &Path) -> PathBuf {
    osim.parent().unwrap_or(Path::new(".")).join(SOURCE)
}

/// The FMUs an SSD names: every `source="resources/<file>.fmu"` attribute, each once.
fn ssd_fmu_sources(ssd: &str) -> Vec<String> {
    let mut found = Vec::new();
    let mut rest = ssd;
    while let Some(at) = rest.find("source=\"") {
        rest = &rest[at + 8..];
        let Some(end) = rest.find('"') else { break };
        let source = &rest[..end];
        if source.ends_with(".fmu") && !found.iter().any(|f| f == source) {
            found.push(source.to_string());
        }
        rest = &rest[end..];
    }
    found
}

/// The `name` attribute of the SSD's root element.
fn ssd_name(ssd: &str) -> Option<&str> {
    let root = &ssd[ssd.find("<ssd:SystemStructureDescription")?..];
    let root = &root[..root.find('>')?];
    let at = root.find(" name=\"")? + 7;
    let end = root[at..].find('"')?;
    Some(&root[at..at + end])
}

/// `target/ssp/<name>.ssp`: the SSD as SystemStructure.ssd and the FMUs it names.
fn run_ssp(root: &Path, ssd_path: &Path) -> Result<(), BuildError> {
    let ssd = std::fs::read_to_string(ssd_path).map_err(|e| BuildError::Package {
        path: ssd_path.to_path_buf(),
        reason: format!("cannot read: {e}"),
    })?;
    let mut entries = vec![(
        "SystemStructure.ssd".to_string(),
        ssd.clone().into_bytes(),
        0o644,
    )];
    let sources = ssd_fmu_sources(&ssd);
    if sources.is_empty() {
        return Err(BuildError::Data(format!(
            "{} names no FMU (no source=\"resources/<name>.fmu\")",
            ssd_path.display()
        )));
    }
    for source in &sources {
        let Some(file) = source.strip_prefix("resources/") else {
            return Err(BuildError::Data(format!(
                "{}: source=\"{source}\" is not under resources/",
                ssd_path.display()
            )));
        };
        let fmu = target_dir(root).join("fmu").join(file);
        if !fmu.is_file() {
            return Err(BuildError::Data(format!(
                "{} does not exist: package it first (cargo run --release -p fmu-build, with \
                 --model g-profile for GProfileSource.fmu)",
                fmu.display()
            )));
        }
        entries.push((source.clone(), read(&fmu)?, 0o644));
    }
    let name = ssd_name(&ssd).ok_or_else(|| {
        BuildError::Data(format!(
            "{}: no name attribute on ssd:SystemStructureDescription",
            ssd_path.display()
        ))
    })?;
    let ssp = target_dir(root).join("ssp").join(format!("{name}.ssp"));
    write_fmu(&ssp, &entries)?;
    println!(
        "fmu-build: wrote {} (SystemStructure.ssd and {})",
        ssp.display(),
        sources.join(", ")
    );
    Ok(())
}

fn run(args: &Args) -> Result<(), BuildError> {
    let root = repo_root();
    if let Some(ssd) = &args.ssp {
        return run_ssp(&root, ssd);
    }
    if let Some(config) = &args.config {
        return run_task(&root, args, config);
    }
    match args.model {
        ModelChoice::AviatorNeck => run_neck(&root, args),
        ModelChoice::GProfile => run_g_profile(&root, args),
        ModelChoice::Elbow => run_elbow(&root, args),
    }
}

fn main() -> ExitCode {
    let args = Args::parse();
    match run(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("fmu-build: error: {e}");
            ExitCode::FAILURE
        }
    }
}
