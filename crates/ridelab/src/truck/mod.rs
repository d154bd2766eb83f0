//! The pitch-plane truck of the paper's Section 5.1 (Eqs. 21–22, Table 1): two axles with
//! tyres and primary suspensions, the body, and the cabin on its own suspension.
//!
//! State z (Eq. 21): [q_p1, q̇_p1, q_p2, q̇_p2, q_bc, q̇_bc, φ, φ̇, q_cc, q̇_cc, θ, θ̇] (m, m/s,
//! rad, rad/s) around static equilibrium; road inputs q_r1 (front tyre) and q_r2 (rear tyre), m.
//! The seat stands on the cabin floor point q0 = z9 − e·z11.
//!
//! ## As printed
//! - Eq. 21 gives the body no reaction from the cabin mounts f5, f6, and the cabin none from the
//!   seat: the coupling is one-way (body → cabin → seat). That is the default
//!   ([`Coupling::OneWay`]); [`Coupling::TwoWay`] adds −f5, −f6 to the body (forces and moments
//!   about the body's centre of gravity) and the seat's floor force to the cabin.
//! - Both cabin mounts use "+" lever arms: front mount at z5 + a1·z7, rear mount at z5 + b1·z7,
//!   with a1 = 1.8 m and b1 = 3.4 m. Kept as printed.
//! - The tyre stiffness is k_r in Eq. 22 and k_t in Table 1; there is no tyre damping.
//! - The primary springs (40 kN/m) deflect ≈ 0.4 m statically under the body: the model is about
//!   motion around equilibrium and gravity does not appear.

mod config;
mod linear;
mod model;

pub use config::{Coupling, FloorMotion, TruckConfig, TruckState};
pub use linear::state_matrix;
pub use model::Truck;
