//! The command line's tests, one binary: the `ridelab` binary as a user runs it (`cli`,
//! `hardening`, `standards`, `sweep`, `optimize`), the golden fixtures (`golden`) and the fuzz
//! targets' saved corpora (`fuzz_corpus`) and the guide's generated reference pages
//! (`guide_reference`). One binary links once and runs the tests of every
//! file side by side.

mod cli;
mod common;
mod fuzz_corpus;
mod golden;
mod guide_reference;
mod hardening;
mod merge;
mod optimize;
mod standards;
mod sweep;
mod targets;
mod validate;
