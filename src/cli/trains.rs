//! `guideway trains`: the train library, and one train's forces so a user can check a train
//! before trusting a result.

use super::args::{TrainFormat, TrainsArgs, TrainsCommand};
use super::{CliError, EXIT_PASS, emit};
use guideway::trains::{self, view::TrainView};
use guideway::units::format_sig;

pub fn run(a: &TrainsArgs) -> Result<i32, CliError> {
    match &a.command {
        None | Some(TrainsCommand::List) => {
            let mut s = String::new();
            for t in trains::groups().into_iter().chain(trains::library()) {
                s.push_str(&format!("{:<17} {}  [{}]\n", t.id, t.description, t.source));
            }
            s.push_str(&format!(
                "{:<17} N point forces of 170 kN at a spacing d, N (10 to 20) and d (2.5 m to 3.5 m) read from Figure 6.14 by the designer and given in the design file: `{}`, for example `trains: [en-1991-2, {}]`  [{}]\n",
                "hslm-b",
                trains::hslm_b::DESIGN_FORM,
                trains::hslm_b::EXAMPLE,
                trains::hslm_b::SOURCE
            ));
            s.push_str("\nmaglev-hsm also takes a size: maglev-hsm-S (S sections), maglev-hsm-SxN (N forces per section), maglev-hsm-S-distributed.\n");
            emit(None, &s)?;
        }
        Some(TrainsCommand::Show { name, format }) => {
            if trains::normalize(name) == trains::required::HSLM_B {
                return Err(CliError::Usage {
                    message: "HSLM-B has no forces of its own: its N and d are read from EN 1991-2:2003 Figure 6.14 for the span".into(),
                    hint: Some(format!(
                        "give them in the design file, `{}` (N from 10 to 20, d from 2.5 m to 3.5 m): N forces of 170 kN, d apart",
                        trains::hslm_b::DESIGN_FORM
                    )),
                });
            }
            let t = trains::by_name(name).ok_or_else(|| CliError::Usage {
                message: format!("unknown train `{name}`"),
                hint: Some(format!(
                    "the library has: {}",
                    guideway::model::library::names().join(", ")
                )),
            })?;
            let mut view = TrainView::new(&t.train, &t.characteristic_lengths);
            if let Some(i) = trains::info(&t.id) {
                view = view.with_source(i.source);
            }
            let text = match format {
                TrainFormat::Json => {
                    let mut s = serde_json::to_string_pretty(&view).unwrap_or_default();
                    s.push('\n');
                    s
                }
                TrainFormat::Text => {
                    let mut s = format!(
                        "{}: {} forces, {} kN in all, {} m from the first to the last load\n",
                        view.name,
                        view.force_count,
                        format_sig(view.total_kn, 6),
                        format_sig(view.length_m, 6)
                    );
                    if let Some(src) = &view.source {
                        s.push_str(&format!("source: {src}\n"));
                    }
                    for l in &view.characteristic_lengths {
                        s.push_str(&format!(
                            "regular length: {} = {} m\n",
                            l.name,
                            format_sig(l.length_m, 6)
                        ));
                    }
                    s.push_str("\n   #   offset_m   load_kN\n");
                    for (i, f) in view.forces.iter().enumerate() {
                        s.push_str(&format!(
                            "{:>4}  {:>9.3}  {:>8.2}\n",
                            i + 1,
                            f.offset_m,
                            f.load_kn
                        ));
                    }
                    for p in &view.patches {
                        s.push_str(&format!(
                            "patch from {:.3} m, {:.3} m long, {:.3} kN/m\n",
                            p.offset_m, p.length_m, p.intensity_kn_per_m
                        ));
                    }
                    s
                }
            };
            emit(None, &text)?;
        }
    }
    Ok(EXIT_PASS)
}
