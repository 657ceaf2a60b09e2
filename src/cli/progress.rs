//! The progress bar of the analysing commands, on standard error.

use guideway::analysis::Progress;

/// A progress bar on standard error, shown only when it is a terminal and the analysis is
/// long enough to be worth watching; nothing ever goes to standard output.
/// The bar is labelled with what runs (`check`, `report`, `sweep`), so that a long wait says
/// whose it is.
pub struct Bar(Option<indicatif::ProgressBar>, &'static str);

/// Fewest (speed, train) runs for which a bar is shown.
const BAR_MIN_RUNS: usize = 200;

impl Bar {
    pub fn new(what: &'static str) -> Self {
        use std::io::IsTerminal;
        Bar(
            std::io::stderr()
                .is_terminal()
                .then(indicatif::ProgressBar::hidden),
            what,
        )
    }
}

impl Drop for Bar {
    fn drop(&mut self) {
        if let Some(b) = &self.0 {
            b.finish_and_clear();
        }
    }
}

impl Progress for Bar {
    fn start(&self, total: usize) {
        if let Some(b) = &self.0
            && total >= BAR_MIN_RUNS
        {
            b.set_length(total as u64);
            b.set_draw_target(indicatif::ProgressDrawTarget::stderr());
            if let Ok(style) = indicatif::ProgressStyle::with_template(
                "{spinner} {msg}: {pos}/{len} speeds × trains [{bar:30}] {eta} left",
            ) {
                b.set_style(style.progress_chars("=> "));
            }
            b.set_message(self.1);
        }
    }
    fn tick(&self) {
        if let Some(b) = &self.0 {
            b.inc(1);
        }
    }
}
