//! Reading a design from disk: the design file, the trains files and measured histories it
//! names, and its rule set, each through one place that records every file read and applies
//! the [`PathPolicy`] for where named files may live. Variants of a base file are read the
//! same way, so that a variant resolves its trains files as its base does.

use super::CheckError;
use crate::identify::Record;
use crate::model::{self, Design, InputError};
use crate::rules::{self, RuleSet};
use crate::variants::{self, Variant};
use sha2::{Digest, Sha256};
use std::cell::RefCell;
use std::path::{Path, PathBuf};

/// Where the files a design names (`train: my-trains.yaml`, `history: rec.csv`, a `rules:`
/// path) may live.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub enum PathPolicy {
    /// Inside the design file's folder (or below it): a design cannot make guideway read
    /// files elsewhere on the machine.
    #[default]
    DesignFolder,
    /// Anywhere the user running guideway may read.
    Anywhere,
}

/// Which rule set to read with the design.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RulesSource<'a> {
    /// The design's own `rules:` (none when it names none).
    Design,
    /// A shipped id or a path given by the caller (`--rules`), instead of the design's.
    Given(&'a str),
    /// No rule set (a plain sweep).
    Skip,
}

/// A rule set with where it came from.
#[derive(Debug, Clone)]
pub struct LoadedRules {
    pub rules: RuleSet,
    /// File name or path, as shown to the user.
    pub file: String,
    pub sha256: String,
}

/// A measured deflection history named by `measurements.peaks[peak].history`.
#[derive(Debug, Clone)]
pub struct MeasuredHistory {
    /// Index into the design's `measurements.peaks`.
    pub peak: usize,
    /// The file as written in the design.
    pub file: String,
    /// Time of each sample, s.
    pub time_s: Vec<f64>,
    /// Deflection, mm (as recorded: its sign is the recorder's).
    pub deflection_mm: Vec<f64>,
}

/// A design with its provenance and everything it names.
#[derive(Debug, Clone)]
pub struct LoadedDesign {
    pub design: Design,
    /// The design file (for a variant: its base file, against which names are resolved).
    pub path: PathBuf,
    pub sha256: String,
    pub histories: Vec<MeasuredHistory>,
}

/// What [`load`] read: the design, its rule set (if one was asked for) and every file read.
#[derive(Debug, Clone)]
pub struct Loaded {
    pub design: LoadedDesign,
    pub rules: Option<LoadedRules>,
    /// Every file read, in the order read: the design, trains files, measured histories and
    /// the rules file (shipped rule sets are not files). Outputs must not name any of them.
    pub files: Vec<PathBuf>,
}

/// The SHA-256 of `bytes` as lower-case hex.
pub fn sha256_hex(bytes: &[u8]) -> String {
    let d = Sha256::digest(bytes);
    d.iter().map(|b| format!("{b:02x}")).collect()
}

/// The canonical path of `path`, or of its nearest ancestor that exists (a path through a
/// missing folder cannot be opened, so what follows the ancestor leads nowhere).
fn nearest_existing(path: &Path) -> Option<PathBuf> {
    let mut p = path;
    loop {
        if let Ok(c) = std::fs::canonicalize(p) {
            return Some(c);
        }
        p = match p.parent() {
            // A relative name's last ancestor is the working folder.
            Some(q) if q.as_os_str().is_empty() && p != Path::new(".") => Path::new("."),
            Some(q) if !q.as_os_str().is_empty() => q,
            _ => return None,
        };
    }
}

pub use super::read::read_text;
use super::read::{MAX_RECORD_BYTES, MAX_YAML_BYTES, read_input};

/// Reads files named by one design, relative to its folder, under one policy, and keeps the
/// list of what it read.
struct Reader {
    folder: PathBuf,
    policy: PathPolicy,
    files: RefCell<Vec<PathBuf>>,
}

impl Reader {
    fn new(design: &Path, policy: PathPolicy) -> Self {
        Reader {
            folder: design.parent().map(Path::to_path_buf).unwrap_or_default(),
            policy,
            files: RefCell::new(vec![]),
        }
    }

    /// The path of a name written in the design, or why it is refused. A name that does not
    /// exist is judged by its nearest existing ancestor, so that whether a file outside the
    /// folder exists is not told either.
    fn resolve(&self, name: &str) -> Result<PathBuf, String> {
        let path = self.folder.join(name);
        if self.policy == PathPolicy::DesignFolder {
            let folder = if self.folder.as_os_str().is_empty() {
                Path::new(".")
            } else {
                &self.folder
            };
            let inside = match std::fs::canonicalize(folder) {
                Ok(f) => nearest_existing(&path).is_some_and(|p| p.starts_with(f)),
                Err(_) => false,
            };
            if !inside {
                return Err(format!(
                    "`{}` lies outside the design file's folder {}; a design names only files \
                     inside its folder unless paths anywhere are allowed \
                     (guideway --allow-outside-paths)",
                    crate::sanitize::excerpt(name, 100),
                    crate::sanitize::terminal(&folder.display().to_string())
                ));
            }
        }
        Ok(path)
    }

    /// A design, rules or trains file (YAML, at most [`MAX_YAML_BYTES`]).
    fn read(&self, path: &Path) -> Result<String, InputError> {
        self.read_at_most(path, MAX_YAML_BYTES)
    }

    fn read_at_most(&self, path: &Path, max: u64) -> Result<String, InputError> {
        let text = read_input(path, max)?;
        self.files.borrow_mut().push(path.to_path_buf());
        Ok(text)
    }

    /// The trains-file loader the validator calls (`train: my-trains.yaml`).
    fn trains(&self) -> impl Fn(&str) -> Result<(String, String), String> + '_ {
        move |name: &str| {
            let p = self.resolve(name)?;
            let text = self.read(&p).map_err(|e| match e {
                InputError::Read { reason, .. } => reason,
                other => other.to_string(),
            })?;
            Ok((p.display().to_string(), text))
        }
    }

    /// The measured histories a validated design names: a CSV with a time column `t` in s and
    /// the deflection in mm.
    fn histories(&self, design: &Design) -> Result<Vec<MeasuredHistory>, InputError> {
        let mut out = vec![];
        for (k, m) in design.measurements.peaks.iter().enumerate() {
            let Some(h) = &m.history else { continue };
            let field = format!("measurements.peaks[{k}].history");
            let hint = || Some("a CSV with a time column t (s) and the deflection in mm".into());
            let path = self
                .resolve(h)
                .map_err(|why| design.field_error(&field, why, hint()))?;
            let text = self.read_at_most(&path, MAX_RECORD_BYTES).map_err(|e| {
                let why = match e {
                    InputError::Read { reason, .. } => reason,
                    other => other.to_string(),
                };
                design.field_error(
                    &field,
                    format!(
                        "cannot read measured history `{}`: {why}",
                        crate::sanitize::excerpt(h, 100)
                    ),
                    hint(),
                )
            })?;
            let rec: Record =
                crate::identify::parse_record(&text, &Default::default()).map_err(|e| {
                    design.field_error(
                        &field,
                        format!("{}: {}", path.display(), super::read::parse_message(&e)),
                        hint(),
                    )
                })?;
            out.push(MeasuredHistory {
                peak: k,
                file: h.clone(),
                time_s: (0..rec.samples.len()).map(|i| rec.time_s(i)).collect(),
                deflection_mm: rec.samples,
            });
        }
        Ok(out)
    }

    /// The rule set: a given one, else the design's. A shipped id wins over a file of the same
    /// name; a path in the design file is relative to the design file's folder (and under the
    /// policy), a given path to the working folder.
    fn rules(
        &self,
        source: RulesSource,
        design: &Design,
    ) -> Result<Option<LoadedRules>, CheckError> {
        let (spec, named_in_design) = match (source, &design.rules) {
            (RulesSource::Skip, _) | (RulesSource::Design, None) => return Ok(None),
            (RulesSource::Given(a), _) => (a.to_string(), false),
            (RulesSource::Design, Some(r)) => (r.clone(), true),
        };
        if let Some((file, text)) = rules::builtin(&spec) {
            let rules = rules::parse_rules(file, text)?;
            return Ok(Some(LoadedRules {
                rules,
                file: file.to_string(),
                sha256: sha256_hex(text.as_bytes()),
            }));
        }
        let path = if named_in_design {
            self.resolve(&spec)
                .map_err(|why| design.field_error("rules", why, None))?
        } else {
            PathBuf::from(&spec)
        };
        if !path.exists() {
            return Err(CheckError::Refused {
                message: format!("rule set `{spec}` is neither a shipped rule set nor a file"),
                hint: Some(format!(
                    "shipped rule sets: {}",
                    rules::builtin_ids().join(", ")
                )),
            });
        }
        let text = self.read(&path)?;
        let file = path.display().to_string();
        let rules = rules::parse_rules(&file, &text)?;
        Ok(Some(LoadedRules {
            rules,
            file,
            sha256: sha256_hex(text.as_bytes()),
        }))
    }
}

/// Reads and validates the design file at `path` with the trains files and measured
/// histories it names, and the rule set `rules` asks for. Named files are looked for next to
/// the design file and must satisfy `policy`; a refused or unreadable one is an input error
/// naming the field.
pub fn load(path: &Path, rules: RulesSource, policy: PathPolicy) -> Result<Loaded, CheckError> {
    load_base(path, rules, policy).map(|b| b.loaded)
}

/// A base file read for its variants: its text (from which variants are made) beside the
/// loaded design.
#[derive(Debug, Clone)]
pub struct Base {
    pub loaded: Loaded,
    pub text: String,
}

/// [`load`] for a file whose variants are to be checked: the text is kept.
pub fn load_base(path: &Path, rules: RulesSource, policy: PathPolicy) -> Result<Base, CheckError> {
    let reader = Reader::new(path, policy);
    let text = reader.read(path)?;
    let design =
        model::parse_design_with(&path.display().to_string(), &text, Some(&reader.trains()))?;
    let loaded = finish(reader, design, path, sha256_hex(text.as_bytes()), rules)?;
    Ok(Base { loaded, text })
}

/// Validates one variant of `base` (see [`variants::parse_variant`]) and reads what it names,
/// relative to the base file's folder and under the same policy as the base.
pub fn load_variant(
    base: &Base,
    variant: &Variant,
    rules: RulesSource,
    policy: PathPolicy,
) -> Result<Loaded, CheckError> {
    let path = &base.loaded.design.path;
    let reader = Reader::new(path, policy);
    let file = path.display().to_string();
    let design = variants::parse_variant(
        &file,
        &base.loaded.design.design,
        variant,
        Some(&reader.trains()),
    )?;
    let mut loaded = finish(
        reader,
        design,
        path,
        sha256_hex(variant.text.as_bytes()),
        rules,
    )?;
    loaded.files.insert(0, path.clone());
    Ok(loaded)
}

fn finish(
    reader: Reader,
    design: Design,
    path: &Path,
    sha256: String,
    rules: RulesSource,
) -> Result<Loaded, CheckError> {
    let histories = reader.histories(&design)?;
    let rules = reader.rules(rules, &design)?;
    Ok(Loaded {
        design: LoadedDesign {
            design,
            path: path.to_path_buf(),
            sha256,
            histories,
        },
        rules,
        files: reader.files.into_inner(),
    })
}
