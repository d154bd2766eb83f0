//! The paper's analyses and tests as functions: each takes the models it uses (a
//! [`System`](crate::system::System), or a seat, a damper) and its own settings, and returns a
//! typed result that the command-line tool writes.

pub mod damper_test;
pub mod durability;
pub mod modes;
pub mod occupant;
pub mod real_seat;
pub mod reproduce;
pub mod resonance;
pub mod rig;
pub mod seat_test;
pub mod surface;
pub mod transmissibility;
pub mod validation;
