//! The built-in models of a family (dampers, controllers, occupants), each declared by one line
//! of its family's list:
//!
//! ```text
//! /// Spencer et al.'s modified Bouc–Wen MR damper.
//! MrSpencer = "mr-spencer" => SpencerDamper, spencer::build [mr_spencer: SpencerConfig];
//! ```
//!
//! From that list come the name enum with `ALL`, `NAMES`, `name()`, parsing and `Display`
//! (`__names!`); the enum of built models with `kind()` and `build()` (`__built!`); the
//! dispatch macro (`with_damper!`, `with_controller!`, `with_occupant!`) that hands generic code
//! the concrete model once per run, so that no step matches on the model (`__dispatch!`,
//! `__map!`); and the family's scenario section with each model's own section in it, checked
//! and documented (`__sectioned!` and `__section!`, see [`ModelSection`]).
//!
//! A family's list is a macro (`damper_models!` in `damper/models.rs`, and so on) that calls
//! back the macros here with its lines, so that the lines are written once: adding a built-in
//! model is its own file (the type, its section, its `build`) plus one line there.
//!
//! Each line reads `$(#[doc])* Variant = "name" => Type, path::to::build [section: Config];`.
//! `build` takes the family's inputs (`&DamperInputs`, `&ControllerInputs`, `&OccupantInputs`)
//! and returns `Result<Type>`; a model with a section of its own reads it from them through
//! [`HasSection`], so that its file imports nothing of the family that holds it. The
//! `[section: Config]` is left out by a model without a section of its own (the ER damper,
//! whose keys are the family's) or one that shares another's (`skyhook-onoff` reads
//! `[control.skyhook]`).

mod lines;
mod section;

pub use section::{HasSection, ModelSection, SectionDoc};

#[cfg(test)]
mod tests;
