//! The user guide's Rust examples as doc-tests (`cargo test --doc`): `mdbook test` cannot link
//! the workspace's crates, so the chapters with Rust blocks are included here, where rustdoc
//! compiles and runs each block against this library (the README's too). Only built for
//! doc-tests.

/// The guide's chapter *Extending ridelab in Rust*.
#[doc = include_str!("../../../docs/guide/src/tutorials/library.md")]
pub struct ExtendingInRust;

/// The README's taste of the library.
#[doc = include_str!("../../../README.md")]
pub struct Readme;
