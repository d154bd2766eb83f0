//! A user's own occupant, `[seat.custom_occupant]`: up to eight masses on the contact point,
//! joined as a chain or a tree (or with loops).

use super::lumped::{Link, LumpedOccupant, MAX_LINKS, MAX_MASSES};
use crate::error::{Error, Result};
use crate::registry::{HasSection, ModelSection};
use serde::{Deserialize, Serialize};

/// One link of `seat.custom_occupant.links`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LinkConfig {
    /// One end (0 = the seat-contact point).
    pub from: usize,
    /// The other end.
    pub to: usize,
    /// Stiffness, N/m.
    pub k_n_m: f64,
    /// Damping, N·s/m.
    pub c_ns_m: f64,
}

/// `seat.custom_occupant`: up to eight masses on the contact point, joined as a chain or a tree
/// (or with loops).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CustomOccupantConfig {
    /// The masses, kg; the first is the seat-contact point (0 = a massless point).
    pub masses_kg: Vec<f64>,
    /// The springs and dampers between them.
    pub links: Vec<LinkConfig>,
    /// The index of the head, if the model has one.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub head: Option<usize>,
}

impl CustomOccupantConfig {
    /// The model (checked; errors name `seat.custom_occupant`).
    pub fn build(&self) -> Result<LumpedOccupant<{ 2 * MAX_MASSES }>> {
        let p = "seat.custom_occupant";
        if self.links.len() > MAX_LINKS {
            return Err(Error::invalid(
                format!("{p}.links"),
                format!("at most {MAX_LINKS} links"),
                self.links.len(),
            ));
        }
        let links: Vec<Link> =
            self.links.iter().map(|l| Link::new(l.from, l.to, l.k_n_m, l.c_ns_m)).collect();
        LumpedOccupant::new(p, &self.masses_kg, &links, self.head)
    }

    /// The built-in `custom` of `[seat.custom_occupant]`, which must be given.
    pub fn build_from(
        inputs: &impl HasSection<Option<CustomOccupantConfig>>,
    ) -> Result<LumpedOccupant<{ 2 * MAX_MASSES }>> {
        let custom = inputs.section().as_ref().ok_or_else(|| {
            Error::invalid(
                "seat.custom_occupant",
                "given for seat.occupant = \"custom\" (masses_kg and links)",
                "no section",
            )
        })?;
        custom.build()
    }
}

impl ModelSection for CustomOccupantConfig {
    type Context = ();
    const DOC: &'static str = "a user's own occupant (seat.occupant \"custom\"; no defaults): up to 8 masses on the contact point, joined as a chain or a tree";
    const KEYS: &'static [(&'static str, &'static str)] = &[
        ("masses_kg", "kg; the masses, the first the contact point (0 for a massless one; up to 8 more)"),
        (
            "links",
            "a list of { from, to, k_n_m, c_ns_m }: N/m and N·s/m between two masses, 0 the contact point",
        ),
        ("head", "the index of the head, if the model has one (optional)"),
    ];

    /// Checks the section by building it (its masses and links must make a model).
    fn validate(&self, _: &str, _: &()) -> Result<()> {
        self.build().map(|_| ())
    }
}
