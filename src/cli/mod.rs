//! The command line, the binary's own: clap arguments ([`args`]) and one module per
//! subcommand, each turning arguments into library calls ([`guideway::pipeline`] for the
//! analysing ones) and the results into output files, standard output and an exit code.

pub mod args;
pub mod check;
pub mod compare;
pub mod envelope;
pub mod identify;
pub mod init;
pub mod io;
pub mod progress;
#[cfg(feature = "report")]
pub mod report;
pub mod schema;
pub mod sweep;
pub mod trains;

use clap::Parser;
use guideway::dynamics::AnalysisError;
use guideway::model::InputError;
use guideway::model::error::FileKind;
use guideway::pipeline::CheckError;

/// Every check passes.
pub const EXIT_PASS: i32 = 0;
/// At least one check fails (or a regression beyond tolerance, with `--fail-on-regression`).
pub const EXIT_FAIL: i32 = 1;
/// The input (design file, rules file, arguments) is invalid: nothing was written.
pub const EXIT_INPUT: i32 = 2;
/// The analysis or guideway itself failed: nothing was written.
pub const EXIT_INTERNAL: i32 = 3;

/// Why a command stopped without a verdict.
#[derive(Debug, thiserror::Error)]
pub enum CliError {
    #[error(transparent)]
    Input(#[from] InputError),
    #[error("analysis failed: {0}")]
    Analysis(#[from] AnalysisError),
    #[error("{message}")]
    Usage {
        message: String,
        hint: Option<String>,
    },
    #[error("cannot write {path}: {reason}")]
    Write { path: String, reason: String },
}

impl From<CheckError> for CliError {
    fn from(e: CheckError) -> Self {
        match e {
            CheckError::Input(e) => CliError::Input(e),
            CheckError::Analysis(e) => CliError::Analysis(e),
            CheckError::Refused { message, hint } => CliError::Usage { message, hint },
        }
    }
}

impl CliError {
    pub fn exit_code(&self) -> i32 {
        match self {
            CliError::Input(_) | CliError::Usage { .. } => EXIT_INPUT,
            CliError::Analysis(_) | CliError::Write { .. } => EXIT_INTERNAL,
        }
    }

    fn hint(&self) -> Option<String> {
        match self {
            CliError::Usage { hint, .. } => hint.clone(),
            CliError::Input(InputError::Syntax { kind, .. }) => match kind {
                FileKind::Design => Some(
                    "run `guideway schema` for the fields a design file takes \
                     (`cargo run -- schema` from a clone)"
                        .into(),
                ),
                FileKind::Rules => Some(
                    "rules files and every check kind are described in rules/README.md; \
                     `guideway rules` lists the shipped rule sets"
                        .into(),
                ),
                FileKind::Unknown => None,
            },
            _ => None,
        }
    }
}

/// Refuses an output path that names one of the input files (`check d.yaml -o d.yaml`):
/// inputs are never touched.
pub(crate) fn refuse_overwrite(
    output: Option<&std::path::Path>,
    inputs: &[&std::path::Path],
) -> Result<(), CliError> {
    refuse_outputs_over_inputs(output.as_slice(), inputs)
}

/// Refuses (exit 2, before any work) any output that is one of the inputs: the same path, a
/// link to it, or another name of the same file (a hard link); and two outputs that name the
/// same file. An output that does not exist yet cannot be an input; two such outputs are the
/// same when their folders' canonical paths and their file names agree. Standard output is
/// no one's input here.
pub fn refuse_outputs_over_inputs(
    outputs: &[&std::path::Path],
    inputs: &[&std::path::Path],
) -> Result<(), CliError> {
    let ids: Vec<(FileId, &std::path::Path)> = inputs
        .iter()
        .filter_map(|i| file_id(i).map(|id| (id, *i)))
        .collect();
    let mut places: Vec<(Place, &std::path::Path)> = vec![];
    for out in outputs {
        if let Some(o) = file_id(out)
            && let Some((_, i)) = ids.iter().find(|(id, _)| *id == o)
        {
            return Err(CliError::Usage {
                message: format!(
                    "the output {} would overwrite the input file {}",
                    out.display(),
                    i.display()
                ),
                hint: Some("write the output to another file".into()),
            });
        }
        let here = place(out);
        if let Some((_, first)) = places.iter().find(|(p, _)| *p == here) {
            return Err(CliError::Usage {
                message: format!(
                    "the outputs {} and {} are the same file",
                    first.display(),
                    out.display()
                ),
                hint: Some("give each output its own file".into()),
            });
        }
        places.push((here, out));
    }
    Ok(())
}

/// Where an output lands: the file it names when that exists (links followed), else the
/// canonical path of its folder with its file name (the path as given when the folder does
/// not exist yet).
#[derive(Debug, PartialEq, Eq)]
enum Place {
    Existing(FileId),
    New(std::path::PathBuf),
}

fn place(p: &std::path::Path) -> Place {
    if let Some(id) = file_id(p) {
        return Place::Existing(id);
    }
    let parent = p
        .parent()
        .filter(|f| !f.as_os_str().is_empty())
        .unwrap_or(std::path::Path::new("."));
    match (std::fs::canonicalize(parent), p.file_name()) {
        (Ok(folder), Some(name)) => Place::New(folder.join(name)),
        _ => Place::New(p.to_path_buf()),
    }
}

#[cfg(unix)]
type FileId = (u64, u64);
#[cfg(not(unix))]
type FileId = std::path::PathBuf;

/// The identity of an existing regular file (device and inode on Unix), links followed.
fn file_id(p: &std::path::Path) -> Option<FileId> {
    let m = std::fs::metadata(p).ok().filter(|m| m.is_file())?;
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        Some((m.dev(), m.ino()))
    }
    #[cfg(not(unix))]
    {
        let _ = m;
        std::fs::canonicalize(p).ok()
    }
}

/// Writes `text` to `path` (atomically) or to standard output.
pub(crate) fn emit(path: Option<&std::path::Path>, text: &str) -> Result<(), CliError> {
    match io::emit(path, text) {
        // A reader that stops early (`| head`) is not a failure of ours.
        Err(e) if path.is_none() && e.kind() == std::io::ErrorKind::BrokenPipe => return Ok(()),
        r => r,
    }
    .map_err(|e| write_error(path.unwrap_or(std::path::Path::new("standard output")), &e))
}

/// The error of a failed write to `path`.
pub(crate) fn write_error(path: &std::path::Path, e: &std::io::Error) -> CliError {
    CliError::Write {
        path: path.display().to_string(),
        reason: e.to_string(),
    }
}

/// Writes every output or none (see [`guideway::atomic::write_all_atomic`]).
pub(crate) fn write_all(outputs: &[(&std::path::Path, &[u8])]) -> Result<(), CliError> {
    io::write_all_atomic(outputs).map_err(|(p, e)| write_error(&p, &e))
}

/// Parses the arguments, runs the command, prints any error and returns the exit code.
pub fn run() -> i32 {
    let cli = args::Cli::parse();
    let result = match cli.command {
        args::Command::Check(a) => check::run(&a),
        #[cfg(feature = "report")]
        args::Command::Report(a) => report::run(&a),
        args::Command::Sweep(a) => sweep::run(&a),
        args::Command::Envelope(a) => envelope::run(&a),
        args::Command::Compare(a) => compare::run(&a),
        args::Command::Schema => schema::run(),
        args::Command::Init(a) => init::run(&a),
        args::Command::Rules => check::list_rules(),
        args::Command::Trains(a) => trains::run(&a),
        args::Command::Identify(a) => identify::run(&a),
    };
    match result {
        Ok(code) => code,
        Err(e) => {
            let mut text = String::new();
            for (i, line) in e.to_string().lines().enumerate() {
                if i == 0 {
                    text.push_str("error: ");
                }
                text.push_str(line);
                text.push('\n');
            }
            if let Some(h) = e.hint() {
                text.push_str(&format!("hint: {h}\n"));
            }
            diagnostic(&text);
            e.exit_code()
        }
    }
}

/// Longest message line printed, in characters: a value quoted from an input is cut, not
/// echoed whole.
pub const MAX_MESSAGE_LINE_CHARS: usize = 400;

/// Writes a diagnostic to standard error. Every line goes through the terminal sanitiser
/// (control and bidirectional characters as `\u{..}` escapes) and is cut at
/// [`MAX_MESSAGE_LINE_CHARS`]. A closed or full standard error is not a failure of the run:
/// the message is dropped and the exit code stands.
pub(crate) fn diagnostic(text: &str) {
    use std::io::Write;
    let mut out = String::with_capacity(text.len().min(1 << 16));
    for line in text.lines() {
        out.push_str(&guideway::sanitize::excerpt(line, MAX_MESSAGE_LINE_CHARS));
        out.push('\n');
    }
    let _ = std::io::stderr().lock().write_all(out.as_bytes());
}
