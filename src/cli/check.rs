//! `guideway check`: the library's check of one design, printed as the verdict; exit 0/1.

use super::args::{CheckArgs, CheckFormat};
use super::io;
use super::progress::Bar;
use super::{CliError, EXIT_FAIL, EXIT_PASS, emit};
use guideway::format::{self, CheckDocument, baseline};
use guideway::pipeline::{self, Checked, PathPolicy, RulesSource};
use guideway::rules;
use std::path::{Path, PathBuf};

/// The rule set `--rules` names, else the design's own.
pub fn rules_source(arg: Option<&str>) -> RulesSource<'_> {
    arg.map_or(RulesSource::Design, RulesSource::Given)
}

/// Loads, analyses and evaluates one design, refusing before the analysis an output that
/// names any file read; the progress bar (on a terminal) is labelled `what`.
pub fn check_design(
    path: &Path,
    rules_arg: Option<&str>,
    policy: PathPolicy,
    outputs: &[&Path],
    what: &'static str,
) -> Result<Checked, CliError> {
    let loaded = pipeline::load(path, rules_source(rules_arg), policy)?;
    refuse_outputs(outputs, &loaded.files)?;
    Ok(pipeline::check(loaded, &Bar::new(what))?)
}

/// Refuses any output that names one of the files read (or another output).
pub fn refuse_outputs(outputs: &[&Path], files: &[PathBuf]) -> Result<(), CliError> {
    let inputs: Vec<&Path> = files.iter().map(PathBuf::as_path).collect();
    super::refuse_outputs_over_inputs(outputs, &inputs)
}

pub fn run(a: &CheckArgs) -> Result<i32, CliError> {
    if let Some(t) = a.fail_on_regression
        && !(t.is_finite() && t >= 0.0)
    {
        return Err(CliError::Usage {
            message: format!("--fail-on-regression takes a tolerance >= 0 (got {t})"),
            hint: Some("0.01 allows a rise of one percentage point of utilization".into()),
        });
    }
    let mut inputs: Vec<&Path> = vec![a.file.as_path()];
    if let Some(b) = &a.baseline {
        inputs.push(b.as_path());
    }
    if let Some(r) = &a.rules {
        inputs.push(Path::new(r));
    }
    super::refuse_overwrite(a.output.as_deref(), &inputs)?;
    let outputs: Vec<&Path> = a.output.as_deref().into_iter().collect();
    let mut c = check_design(
        &a.file,
        a.rules.as_deref(),
        a.paths.policy(),
        &outputs,
        "check",
    )?;
    if let Some(b) = &a.baseline {
        let text = io::read_input(b, io::MAX_JSON_BYTES)?;
        let file = b.display().to_string();
        let old = baseline::parse_baseline(&file, &text).map_err(|e| CliError::Usage {
            message: e.to_string(),
            hint: Some("a baseline is the output of `guideway check --format json`".into()),
        })?;
        let cmp = baseline::compare(
            &old,
            &c.document,
            &file,
            &pipeline::sha256_hex(text.as_bytes()),
            a.fail_on_regression.unwrap_or(0.0),
        );
        c.document.baseline = Some(cmp);
    }
    let cmp = c.document.baseline.as_ref();
    let text = match a.format {
        CheckFormat::Text => {
            // Text is for terminals: file names and quoted values go through the sanitiser.
            let t = format::text::render(&c.document)
                + &cmp.map(baseline::render_text).unwrap_or_default();
            guideway::sanitize::terminal(&t).into_owned()
        }
        CheckFormat::Json => c.document.to_json(),
        CheckFormat::Junit => format::junit::render(&c.document),
        CheckFormat::Markdown => {
            format::markdown::render(&c.document)
                + &cmp.map(baseline::render_markdown).unwrap_or_default()
        }
    };
    emit(a.output.as_deref(), &text)?;
    let regressed = a.fail_on_regression.is_some() && cmp.is_some_and(|c| c.regressions > 0);
    Ok(if regressed {
        EXIT_FAIL
    } else {
        exit_for(&c.document)
    })
}

pub fn exit_for(doc: &CheckDocument) -> i32 {
    if doc.status == rules::Status::Pass {
        EXIT_PASS
    } else {
        EXIT_FAIL
    }
}

/// `guideway rules`: the shipped rule sets.
pub fn list_rules() -> Result<i32, CliError> {
    let mut s = String::new();
    for (id, file, text) in rules::BUILTIN {
        let rs = rules::parse_rules(file, text)?;
        s.push_str(&format!("{id:<16} {} (version {})\n", rs.title, rs.version));
        for c in &rs.checks {
            s.push_str(&format!("  {:<12} {}  [{}]\n", c.code, c.title, c.clause));
        }
    }
    emit(None, &s)?;
    Ok(EXIT_PASS)
}
