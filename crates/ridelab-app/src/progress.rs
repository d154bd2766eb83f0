//! Progress bars on stderr, which are also where a cancelled run stops.

/// A progress bar on stderr (hidden when stderr is not a terminal); each step of progress is
/// also where a cancelled run stops ([`crate::cancel`]).
pub struct Progress(indicatif::ProgressBar);

impl Progress {
    /// One more step done.
    pub fn inc(&self, n: u64) {
        crate::cancel::check();
        self.0.inc(n);
    }
    /// `pos` steps done.
    pub fn set_position(&self, pos: u64) {
        crate::cancel::check();
        self.0.set_position(pos);
    }
    /// `pos` steps done, from a thread that watches another's work (no cancellation check).
    pub fn observe(&self, pos: u64) {
        self.0.set_position(pos);
    }
    /// The label.
    pub fn set_message(&self, msg: String) {
        crate::cancel::check();
        self.0.set_message(msg);
    }
    /// Removes the bar.
    pub fn finish_and_clear(&self) {
        self.0.finish_and_clear();
    }
}

/// A progress bar of `len` steps labelled `what`.
pub fn progress_bar(len: u64, what: &str) -> Progress {
    let bar = indicatif::ProgressBar::new(len);
    if let Ok(style) = indicatif::ProgressStyle::with_template(
        "{msg:>16} [{bar:40}] {pos}/{len} {elapsed_precise} (eta {eta})",
    ) {
        bar.set_style(style.progress_chars("=> "));
    }
    bar.set_message(what.to_string());
    Progress(bar)
}
