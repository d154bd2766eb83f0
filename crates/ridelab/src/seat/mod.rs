//! The seat suspension of the paper's Section 2.3 (Eqs. 9–13): the simulated [`Seat`] of a
//! frame, a spring, any [`Damper`](crate::damper::Damper), a cushion and any
//! [`Occupant`](crate::occupant::Occupant), and the paper's [`LinearSeat`] (Eq. 10) that the
//! controller's and the estimator's models use.
//!
//! ## The paper's 1.6 Hz
//! The paper reports a natural frequency of 1.6 Hz for the uncontrolled seat (Section 4.2). With
//! the printed parameters (m1 = 20 kg, m2 = 50 kg, k1 = k_s + k_e = 7414.86 N/m,
//! k2 = 8228.78 N/m, c1 = 1429.84 N·s/m, c2 = 152.8 N·s/m) the model gives:
//! - undamped natural frequencies 1.33 Hz and 4.71 Hz (floor held still);
//! - damped modes: one oscillatory pair at 1.77 Hz (ζ = 0.33) and two real poles, because c1 is
//!   large;
//! - the peak of the passive transmissibility |q2/q0| at 1.60 Hz (|q2/q0| = 2.07), the number the
//!   paper reads off its measured Fig. 6;
//! - 1.64 Hz for √(k1/(m1 + m2))/2π, the seat with a rigid cushion.
//!
//! So "1.6 Hz" matches the transmissibility peak, not an undamped natural frequency.
//! `ridelab modes` prints all of these; nothing is tuned.

mod config;
mod elements;
mod linear;
mod suspension;

pub use config::SeatConfig;
pub use elements::*;
pub use linear::{LinearSeat, MassUncertainty, PaperState};
pub use suspension::{Seat, SeatState};
