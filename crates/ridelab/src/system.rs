//! The built models of one run: the damper, the seat with its occupant, the truck, the roads'
//! presets, the controllers' parameters and the integration step. Experiments take a `System`
//! (or the models in it) and their own configuration; the scenario file builds it.

use crate::control::{
    AnyController, CommandLimits, ControlConfig, ControllerInputs, ControllerKind, EndStopGuard, Guarded,
};
use crate::cosim::{BoxedBlock, HeldSeatBlock};
use crate::damper::{AnyDamper, Damper, DamperConfig, DamperInputs, DamperModel, ErDamper};
use crate::error::{require_positive, Error, Result};
use crate::fluid::BinghamFluid;
use crate::linear;
use crate::occupant::{AnyOccupant, RigidOccupant};
use crate::road::{RoadConfig, RoadSignal};
use crate::seat::{LinearSeat, Seat, SeatConfig, SuspensionElements};
use crate::sim::{check_step, SeatOn, TruckOnRoad};
use crate::truck::{Truck, TruckConfig};
use nalgebra::DMatrix;

/// The models of one run.
#[derive(Debug, Clone, PartialEq)]
pub struct System {
    /// The occupant model of `seat.occupant` at its reference mass ([`System::occupant`] gives
    /// it for the driver mass).
    pub occupant: AnyOccupant,
    /// The seat's damper, of the model `damper.model` names; generic code takes the concrete
    /// one through [`with_seat!`](crate::with_seat) or [`with_damper!`](crate::with_damper).
    pub damper: AnyDamper,
    /// The paper's ER damper of the damper section (with the field lag of the controllers'
    /// section), whatever `damper.model` says: `reproduce`, the durability test and the ER
    /// identification use it (and refuse other models).
    pub er_damper: ErDamper,
    /// The seat's masses, springs and cushion; `driver_mass_kg` is the occupant's mass and
    /// `nominal_driver_mass_kg` the controller's model's.
    pub seat: SeatConfig,
    /// The suspension's spring, friction and end stops (`seat.spring`, `seat.friction`,
    /// `seat.end_stops`); each seat carries its own load on them.
    pub elements: SuspensionElements,
    /// The truck.
    pub truck: Truck,
    /// The road presets and synthesis settings.
    pub roads: RoadConfig,
    /// The controllers' parameters and sample rate.
    pub control: ControlConfig,
    /// The fixed RK4 step, s.
    pub dt_s: f64,
}

/// The paper's seat: the ER damper and a rigid driver.
pub type PaperSeat = Seat<ErDamper, RigidOccupant>;

impl Default for System {
    /// The paper as printed.
    fn default() -> Self {
        let (fluid, damper) = (BinghamFluid::default(), DamperConfig::default());
        let (seat, truck, roads, control) =
            (SeatConfig::default(), TruckConfig::default(), RoadConfig::default(), ControlConfig::default());
        // The paper's printed values, not user input: a test checks that they build.
        Self::new(&fluid, &damper, seat, truck, roads, control, 1.0e-3)
            .expect("the paper's defaults are a valid system")
    }
}

impl System {
    /// The models of the sections, each checked (errors name the scenario key), and the step
    /// checked against the fastest mode of the truck carrying the seat.
    pub fn new(
        fluid: &BinghamFluid,
        damper: &DamperConfig,
        seat: SeatConfig,
        truck: TruckConfig,
        roads: RoadConfig,
        control: ControlConfig,
        dt_s: f64,
    ) -> Result<Self> {
        fluid.validate("fluid")?;
        damper.validate("damper")?;
        seat.validate("seat")?;
        truck.validate("truck")?;
        roads.validate("road")?;
        let inputs = DamperInputs { config: damper, fluid, field_lag_s: control.field_lag_s };
        let (seat_damper, er_damper) = (AnyDamper::build(damper.model, &inputs)?, ErDamper::build(&inputs)?);
        control.validate(&CommandLimits {
            field_max_kv_mm: damper.field_max_kv_mm,
            command: seat_damper.command_signal(),
            range: seat_damper.command_range(),
        })?;
        let occupant = seat.occupant_model()?;
        let elements = SuspensionElements::build(&seat)?;
        let s = Self {
            damper: seat_damper,
            er_damper,
            occupant,
            elements,
            seat,
            truck: Truck::new(truck),
            roads,
            control,
            dt_s,
        };
        s.check_contact()?;
        s.end_stop_guard()?;
        s.check_step()?;
        Ok(s)
    }

    /// Rejects a step too large for RK4 on the truck carrying the seat.
    /// The seat linearised at its stiffest (the friction's slope F_c/v_f as damping) counts.
    pub fn check_step(&self) -> Result<()> {
        check_step("truck + seat", self.dt_s, &linear::eigenvalues(&self.state_matrix(true)))
    }

    /// The same system with another driver mass (kg, > 0) on the seat.
    pub fn with_driver_mass(&self, driver_mass_kg: f64) -> Result<Self> {
        require_positive("seat.driver_mass_kg", driver_mass_kg)?;
        let mut s = self.clone();
        s.seat.driver_mass_kg = driver_mass_kg;
        s.check_step()?;
        Ok(s)
    }

    /// The same system with the seat section `seat`: its occupant and elements built and
    /// checked, the guard and the step checked again.
    pub fn with_seat_section(&self, seat: SeatConfig) -> Result<Self> {
        seat.validate("seat")?;
        let mut s = self.clone();
        s.occupant = seat.occupant_model()?;
        s.elements = SuspensionElements::build(&seat)?;
        s.seat = seat;
        s.check_contact()?;
        s.end_stop_guard()?;
        s.check_step()?;
        Ok(s)
    }

    /// A massless contact point needs damping beside it: its velocity is the balance of the
    /// cushion's and its links' forces.
    fn check_contact(&self) -> Result<()> {
        let links = self.occupant.massless_contact_damping_ns_m();
        match links {
            Some(c) if c + self.seat.c2_ns_m <= 0.0 => Err(Error::invalid(
                "seat.c2_ns_m",
                format!(
                    "> 0 with a massless contact point whose links have no damping (seat.occupant = \"{}\")",
                    self.seat.occupant
                ),
                self.seat.c2_ns_m,
            )),
            _ => Ok(()),
        }
    }

    /// The occupant on the seat: `seat.occupant` for a driver of `seat.driver_mass_kg`.
    pub fn occupant(&self) -> AnyOccupant {
        self.occupant.for_driver(self.seat.driver_mass_kg, self.seat.occupant_mass)
    }

    /// The seat with `damper` and the paper's rigid driver of `seat.driver_mass_kg`.
    pub fn seat_with<D: Damper>(&self, damper: D) -> Seat<D, RigidOccupant> {
        Seat::new(&self.seat, &self.elements, damper, RigidOccupant::new(self.seat.driver_mass_kg))
    }

    /// The paper's seat: the ER damper of the damper section and the rigid driver, whatever
    /// `damper.model` and `seat.occupant` say (`reproduce` and the ER identification use it,
    /// and refuse other models). Everything that simulates the seat of the scenario takes it
    /// through [`with_seat!`](crate::with_seat).
    pub fn er_seat(&self) -> PaperSeat {
        self.seat_with(self.er_damper)
    }

    /// Whether the seat is the paper's: the ER damper, the rigid driver, the linear spring, no
    /// friction and the end stops counted only.
    pub fn is_paper_seat(&self) -> bool {
        self.damper.kind() == DamperModel::Er
            && matches!(self.occupant, AnyOccupant::Rigid(_))
            && self.elements.is_paper()
    }

    /// The paper's linear seat (Eq. 10) with the actual driver mass and the seat's damper's
    /// passive linear part.
    pub fn linear_seat(&self) -> LinearSeat {
        self.linear_seat_of(self.seat.driver_mass_kg)
    }

    /// The controller's model: the linear seat with the nominal driver mass m20.
    pub fn nominal_seat(&self) -> LinearSeat {
        self.linear_seat_of(self.seat.nominal_driver_mass_kg)
    }

    /// The linear seat (Eq. 10) with a rigid driver of `driver_mass_kg`: the spring's
    /// small-amplitude stiffness carrying m1 and that driver, the damper's passive linear part.
    fn linear_seat_of(&self, driver_mass_kg: f64) -> LinearSeat {
        let spring = self.elements.carrying(self.seat.m1_kg + driver_mass_kg).spring.stiffness_n_m();
        LinearSeat::new(&self.seat, spring, &self.damper.linear(), driver_mass_kg)
    }

    /// The built-in controller `kind` with the scenario's parameters, commanding the seat's
    /// damper in its own unit, inside the end-stop guard of `control.end_stop_guard` (off by
    /// default: then the controller's demand passes as it is).
    pub fn controller(&self, kind: ControllerKind) -> Result<Guarded<AnyController>> {
        Ok(Guarded { inner: self.bare_controller(kind)?, guard: self.end_stop_guard()? })
    }

    /// The end-stop guard of `control.end_stop_guard` for the seat's end stops and damper.
    pub fn end_stop_guard(&self) -> Result<EndStopGuard> {
        let largest = self.damper.command_range().1;
        EndStopGuard::new(
            "control.end_stop_guard",
            &self.control.end_stop_guard,
            self.seat.end_stops.gap_m,
            largest,
        )
    }

    /// The built-in controller `kind` without the guard.
    pub fn bare_controller(&self, kind: ControllerKind) -> Result<AnyController> {
        let (nominal, actual) = (self.nominal_seat(), self.linear_seat());
        let inputs = ControllerInputs {
            sections: &self.control,
            command: self.damper.command_signal(),
            sample_rate_hz: self.control.sample_rate_hz,
            field_lag_s: self.control.field_lag_s,
            nominal: &nominal,
            actual: &actual,
        };
        AnyController::build(kind, &inputs)
    }

    /// The paper's seat on the truck driven by `road`.
    pub fn ride_plant<'a>(
        &self,
        road: &'a RoadSignal,
    ) -> SeatOn<TruckOnRoad<&'a RoadSignal>, ErDamper, RigidOccupant> {
        SeatOn { base: TruckOnRoad { truck: self.truck, road }, seat: self.er_seat() }
    }

    /// The state matrix of the truck carrying the linearised seat (the damper's passive linear
    /// part; 16 × 16 with the paper's driver).
    pub fn ride_state_matrix(&self) -> DMatrix<f64> {
        self.state_matrix(false)
    }

    /// The state matrix of the truck carrying the linearised seat, at its stiffest (the
    /// friction's slope as damping) or not.
    fn state_matrix(&self, stiffest: bool) -> DMatrix<f64> {
        let still = RoadSignal::new(0.0, 1.0, Vec::new(), None, 0.0);
        crate::with_seat!(self, |seat| {
            let seat = if stiffest { seat.linearised_stiffest() } else { seat.linearised() };
            SeatOn { base: TruckOnRoad { truck: self.truck, road: &still }, seat }
                .state_matrix(&Default::default())
        })
    }

    /// The seat under the built-in controller `kind` as a co-simulation block driven by a floor
    /// motion held over each step.
    pub fn seat_block(&self, kind: ControllerKind) -> Result<Box<dyn BoxedBlock>> {
        let controller = self.controller(kind)?;
        crate::with_seat!(self, |seat| {
            let b = HeldSeatBlock::held(seat, controller, self.dt_s, self.control.sample_rate_hz)?;
            Ok(Box::new(b) as Box<dyn BoxedBlock>)
        })
    }
}

/// Evaluates `$body` with `$seat` bound to the seat of the system `$system` (its damper of
/// `damper.model` and its occupant of `seat.occupant`) as a concrete [`Seat`]: one match per
/// run, the body monomorphised for each pair of models.
///
/// ```
/// use ridelab::damper::Damper;
/// let mut s = ridelab::scenario::Scenario::default();
/// s.damper.model = ridelab::damper::DamperModel::MrSpencer;
/// let system = s.system().unwrap();
/// let unit = ridelab::with_seat!(system, |seat| seat.damper.command_signal().unit);
/// assert_eq!(unit, "V");
/// ```
#[macro_export]
macro_rules! with_seat {
    ($system:expr, |$seat:ident| $body:expr) => {{
        let system: &$crate::System = &$system;
        $crate::with_damper!(system.damper, |damper| {
            $crate::with_occupant!(system.occupant(), |occupant| {
                let $seat = $crate::seat::Seat::new(&system.seat, &system.elements, damper, occupant);
                $body
            })
        })
    }};
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_printed_defaults_are_a_valid_system() {
        let (fluid, damper) = (BinghamFluid::default(), DamperConfig::default());
        let cfg =
            (SeatConfig::default(), TruckConfig::default(), RoadConfig::default(), ControlConfig::default());
        assert!(System::new(&fluid, &damper, cfg.0, cfg.1, cfg.2, cfg.3, 1e-3).is_ok());
        let d = System::default();
        assert!(d.check_step().is_ok());
        assert_eq!(d.linear_seat().k1, 6300.0 + 1114.86);
        assert_eq!(d.nominal_seat().m2, 50.0);
        assert!(d.with_driver_mass(-1.0).is_err());
    }
}
