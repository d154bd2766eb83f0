//! Wan & Schimmels (1995) and Boileau & Rakheja (1998), four-DOF models with the values as
//! commonly reproduced in reviews: **unverified** against the original papers.

use super::lumped::{Link, LumpedOccupant};
use crate::error::Result;

/// Wan & Schimmels 1995 as reproduced in reviews (unverified): the contact point, then m1 36.0,
/// m2 5.5, m3 15.0, m4 (head) 4.17 kg; seat–m1 49340/2475, m1–m2 20000/330, m2–m3 10000/200,
/// m3–m4 134400/250, m1–m3 192000/909.1 (N/m / N·s/m).
pub fn wan_schimmels() -> LumpedOccupant<10> {
    LumpedOccupant::new(
        "wan-schimmels",
        &[0.0, 36.0, 5.5, 15.0, 4.17],
        &[
            Link::new(0, 1, 49340.0, 2475.0),
            Link::new(1, 2, 20000.0, 330.0),
            Link::new(2, 3, 10000.0, 200.0),
            Link::new(3, 4, 134400.0, 250.0),
            Link::new(1, 3, 192000.0, 909.1),
        ],
        Some(4),
    )
    .expect("the published set is a valid model")
}

/// Boileau & Rakheja 1998 as reproduced in reviews (unverified): the contact point, then thighs
/// and pelvis 12.78, lower torso 8.62, chest and upper torso 28.49, head and neck 5.31 kg;
/// seat–pelvis 90000/2064, pelvis–lower torso 162800/4585, lower–upper torso 183000/4750, upper
/// torso–head 310000/400 (N/m / N·s/m).
pub fn boileau_rakheja() -> LumpedOccupant<10> {
    LumpedOccupant::new(
        "boileau-rakheja",
        &[0.0, 12.78, 8.62, 28.49, 5.31],
        &[
            Link::new(0, 1, 90000.0, 2064.0),
            Link::new(1, 2, 162800.0, 4585.0),
            Link::new(2, 3, 183000.0, 4750.0),
            Link::new(3, 4, 310000.0, 400.0),
        ],
        Some(4),
    )
    .expect("the published set is a valid model")
}

/// The built-in `wan-schimmels`, as published.
pub fn wan_schimmels_from<I: ?Sized>(_: &I) -> Result<LumpedOccupant<10>> {
    Ok(wan_schimmels())
}

/// The built-in `boileau-rakheja`, as published.
pub fn boileau_rakheja_from<I: ?Sized>(_: &I) -> Result<LumpedOccupant<10>> {
    Ok(boileau_rakheja())
}
