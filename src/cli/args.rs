//! Command-line arguments (clap derive). The doc comments are the help text.

use clap::{Parser, Subcommand, ValueEnum};
use std::path::PathBuf;

/// Checks railway and maglev guideway bridges against design-code rules.
///
/// Exit codes: 0 all checks pass, 1 at least one check fails, 2 invalid input or rules,
/// 3 internal or analysis failure.
#[derive(Debug, Parser)]
#[command(name = "guideway", version, about, long_about)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Validate a design, run the dynamics and apply a rule set; print a verdict per check.
    Check(CheckArgs),
    /// Run the check and write the submission report: HTML, PDF and the JSON result.
    #[cfg(feature = "report")]
    Report(ReportArgs),
    /// Print the per-speed results of the speed sweep (CSV or JSON).
    Sweep(SweepArgs),
    /// Print the envelope along the deck, one row per position (CSV or JSON): the max and
    /// min of deflection, acceleration, moment, shear, rotation and reactions with the speed
    /// and train of each, and the crawl's.
    Envelope(EnvelopeArgs),
    /// Check several designs (or variants of one) side by side, ranked by worst utilization;
    /// or study utilization against span length.
    Compare(CompareArgs),
    /// Print a JSON Schema of the design file, for editors.
    Schema,
    /// Write a commented starter design file.
    Init(InitArgs),
    /// List the rule sets shipped with guideway.
    Rules,
    /// List the train library, or show one train's forces.
    Trains(TrainsArgs),
    /// Identify natural frequencies and damping from a measured record (CSV).
    Identify(IdentifyArgs),
}

#[derive(Debug, clap::Args)]
pub struct IdentifyArgs {
    /// The record: CSV with a header row, a time column or a given rate, and a data column.
    pub record: PathBuf,
    /// The data column (default: the first numeric column that is not time).
    #[arg(long, value_name = "NAME")]
    pub column: Option<String>,
    /// The time column in s (default: a column named t, time or time_s).
    #[arg(long, value_name = "NAME", conflicts_with = "rate")]
    pub time_column: Option<String>,
    /// Sampling rate in Hz, when the record has no time column.
    #[arg(long, value_name = "HZ")]
    pub rate: Option<f64>,
    /// The free-decay window in s, START..END (either end may be left out); default: chosen
    /// automatically after the train has passed.
    #[arg(long, value_name = "START..END")]
    pub window: Option<String>,
    #[arg(long, value_enum, default_value_t = TrainFormat::Text)]
    pub format: TrainFormat,
    /// Write the spectrum and decay plots to this SVG file.
    #[arg(long, value_name = "FILE.svg")]
    pub plot: Option<PathBuf>,
}

#[derive(Debug, clap::Args)]
pub struct TrainsArgs {
    #[command(subcommand)]
    pub command: Option<TrainsCommand>,
}

#[derive(Debug, Subcommand)]
pub enum TrainsCommand {
    /// List the trains of the library (the default).
    List,
    /// Print one train's forces: offsets behind the head and loads.
    Show {
        /// A library name such as `hslm-a4`, `maglev-hsm` or `maglev-hsm-5x8`.
        name: String,
        #[arg(long, value_enum, default_value_t = TrainFormat::Text)]
        format: TrainFormat,
    },
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum TrainFormat {
    Text,
    Json,
}

#[derive(Debug, clap::Args)]
pub struct CheckArgs {
    /// The design file (YAML).
    pub file: PathBuf,
    /// Rule set: a shipped id (such as `shanghai-hsm`) or a path to a rules file. Overrides the
    /// design file's `rules:`.
    #[arg(long, value_name = "ID|PATH")]
    pub rules: Option<String>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = CheckFormat::Text)]
    pub format: CheckFormat,
    /// Write the output to this file (whole or not at all) instead of standard output.
    #[arg(long, short, value_name = "FILE")]
    pub output: Option<PathBuf>,
    /// An earlier `--format json` result: show each check's change in value and utilization
    /// and mark the checks that got worse.
    #[arg(long, value_name = "OLD.json")]
    pub baseline: Option<PathBuf>,
    /// With --baseline: exit 1 when a check's utilization rose by more than TOLERANCE
    /// (absolute, 0.01 = one percentage point; default 0), even if it still passes.
    #[arg(long, value_name = "TOLERANCE", num_args = 0..=1, default_missing_value = "0", requires = "baseline")]
    pub fail_on_regression: Option<f64>,
    #[command(flatten)]
    pub paths: PathArgs,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum CheckFormat {
    Text,
    Json,
    Junit,
    Markdown,
}

#[derive(Debug, clap::Args)]
pub struct ReportArgs {
    /// The design file (YAML).
    pub file: PathBuf,
    /// Rule set: a shipped id or a path to a rules file. Overrides the design file's `rules:`.
    #[arg(long, value_name = "ID|PATH")]
    pub rules: Option<String>,
    /// Write <design name>.html, .pdf and .json into this folder (created if missing), each
    /// unless named with --html, --pdf or --json. With no output named at all, they go to the
    /// current folder.
    #[arg(long, value_name = "DIR")]
    pub out_dir: Option<PathBuf>,
    /// Write the HTML report to this file (its folder is created if missing). Only the files
    /// named are written, plus those of --out-dir when it is given.
    #[arg(long, value_name = "FILE")]
    pub html: Option<PathBuf>,
    /// Write the PDF report to this file (its folder is created if missing).
    #[arg(long, value_name = "FILE")]
    pub pdf: Option<PathBuf>,
    /// Write the JSON check result to this file (its folder is created if missing).
    #[arg(long, value_name = "FILE")]
    pub json: Option<PathBuf>,
    /// Write the results tables as an Excel workbook (.xlsx), one sheet per table:
    /// the checks, the maxima per train, the key speeds and every analysed speed.
    #[arg(long, value_name = "FILE")]
    pub xlsx: Option<PathBuf>,
    /// A folder whose `report.html` replaces the built-in HTML template.
    #[arg(long, value_name = "DIR")]
    pub templates: Option<PathBuf>,
    #[command(flatten)]
    pub paths: PathArgs,
}

#[derive(Debug, clap::Args)]
pub struct SweepArgs {
    /// The design file (YAML).
    pub file: PathBuf,
    /// Output format.
    #[arg(long, value_enum, default_value_t = SweepFormat::Csv)]
    pub format: SweepFormat,
    /// Write the output to this file (whole or not at all) instead of standard output.
    #[arg(long, short, value_name = "FILE")]
    pub output: Option<PathBuf>,
    #[command(flatten)]
    pub paths: PathArgs,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum SweepFormat {
    Csv,
    Json,
}

#[derive(Debug, clap::Args)]
pub struct EnvelopeArgs {
    /// The design file (YAML).
    pub file: PathBuf,
    /// Output format.
    #[arg(long, value_enum, default_value_t = SweepFormat::Csv)]
    pub format: SweepFormat,
    /// Write the output to this file (whole or not at all) instead of standard output.
    #[arg(long, short, value_name = "FILE")]
    pub output: Option<PathBuf>,
    #[command(flatten)]
    pub paths: PathArgs,
}

#[derive(Debug, clap::Args)]
pub struct InitArgs {
    /// Where to write the starter file.
    #[arg(default_value = "design.yaml")]
    pub file: PathBuf,
    /// Overwrite the file if it exists.
    #[arg(long)]
    pub force: bool,
}

#[derive(Debug, clap::Args)]
pub struct CompareArgs {
    /// The design files (YAML). A file with a `variants:` section, or any file with --vary, is
    /// a base whose variants are compared (not the base itself); with --study, exactly one
    /// base file.
    #[arg(required = true, num_args = 1..)]
    pub files: Vec<PathBuf>,
    /// Rule set for every design: a shipped id or a path to a rules file. Without it, each
    /// design is checked against its own `rules:`.
    #[arg(long, value_name = "ID|PATH")]
    pub rules: Option<String>,
    /// Vary a field of the base file: `bridge.spans=[20 m];[25 m];[31 m]`. Values are YAML,
    /// separated by `;`; list items are reached with an index (`bridge.spans[0]=30 m`).
    /// Several --vary: every combination. Each variant is named by what changed. Replaces a
    /// file's own `variants:`.
    #[arg(long = "vary", value_name = "PATH=V1;V2;...")]
    pub vary: Vec<String>,
    /// Study span length: `span=FROM..TO:STEP` in m (such as `span=15..40:1`). Every span is
    /// scaled so that the longest is the studied length; the output is the utilization of
    /// each check against span.
    #[arg(long, value_name = "span=FROM..TO:STEP", conflicts_with = "vary")]
    pub study: Option<String>,
    /// With --study: f1 from a rule of thumb `A*L^B` (Hz, L in m), such as `94.76*L^-0.748`
    /// or `80/L`; the mass per length is kept and EI follows.
    #[arg(
        long,
        visible_alias = "f1",
        value_name = "A*L^B",
        requires = "study",
        conflicts_with = "hold_section"
    )]
    pub f1_rule: Option<String>,
    /// With --study: keep each span's EI and mass per length (the default), so f1 ∝ 1/L².
    #[arg(long, requires = "study")]
    pub hold_section: bool,
    /// Output format (csv: --study only).
    #[arg(long, value_enum, default_value_t = CompareFormat::Text)]
    pub format: CompareFormat,
    /// Write the output to this file (whole or not at all) instead of standard output.
    #[arg(long, short, value_name = "FILE")]
    pub output: Option<PathBuf>,
    /// Also write the comparison as one self-contained HTML page (table and overlaid plots);
    /// with --study, the study (utilization against span length and its table).
    #[arg(long, value_name = "FILE")]
    pub html: Option<PathBuf>,
    /// Also write the comparison, or with --study the study, as PDF (A4, fonts embedded).
    #[arg(long, value_name = "FILE")]
    pub pdf: Option<PathBuf>,
    #[command(flatten)]
    pub paths: PathArgs,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum CompareFormat {
    Text,
    Json,
    Markdown,
    Csv,
}

/// Where the files a design names may live.
#[derive(Debug, Clone, Copy, clap::Args)]
pub struct PathArgs {
    /// Let the design read the files it names (`rules:`, trains files, measurement histories)
    /// anywhere, also by absolute or `../` paths and through links leading out. Without it they
    /// must lie inside the design file's folder, so a design from elsewhere (a pull request in
    /// CI) cannot make guideway read other files on the machine.
    #[arg(long)]
    pub allow_outside_paths: bool,
}

impl PathArgs {
    pub fn policy(&self) -> guideway::pipeline::PathPolicy {
        if self.allow_outside_paths {
            guideway::pipeline::PathPolicy::Anywhere
        } else {
            guideway::pipeline::PathPolicy::DesignFolder
        }
    }
}
