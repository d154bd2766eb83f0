//! The built-in controllers by name (`control.controller`, `--controller`), from the list in
//! `models.rs`; the controllers name themselves by it.

controller_models!(__names!(
    /// The controllers by name.
    kind ControllerKind ("controller"), default Smc;
));

impl ControllerKind {
    /// The family the paper's controller is compared with in `reproduce`'s tables and by
    /// `compare`'s default: the paper's and the classic laws (the designed SMC and the LQR are
    /// chosen by name).
    pub const TABLE: &'static [ControllerKind] = Self::ALL.as_slice().split_at(7).0;
}
