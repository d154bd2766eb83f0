//! A lumped biodynamic occupant: up to [`MAX_MASSES`] masses joined by springs and dampers, and
//! the seat-contact point, which may carry a mass (the part of the body that moves with the seat)
//! or none.
//!
//! On a rigid seat the contact point moves with the seat: that is where the models' published
//! apparent masses and seat-to-head transmissibilities are defined. On the suspension seat the
//! contact point rests on the cushion (k2, c2 of the paper): the cushion in series with the
//! model's own link from the seat to the body. A massless contact point has no inertia: its
//! velocity follows from the balance of the cushion's and the links' forces, a first-order state.

use super::interface::{Cushion, Occupant};
use crate::error::{require_non_negative, require_positive, Error, Result};
use nalgebra::{Complex, DMatrix, DVector, SVector};

/// The most masses of a lumped occupant, the contact point included.
pub const MAX_MASSES: usize = 9;
/// The most links of a lumped occupant.
pub const MAX_LINKS: usize = 16;

/// A spring and a damper between masses `a` and `b` (0 is the seat-contact point).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Link {
    /// One end.
    pub a: usize,
    /// The other end.
    pub b: usize,
    /// Stiffness, N/m.
    pub k_n_m: f64,
    /// Damping, N·s/m.
    pub c_ns_m: f64,
}

impl Link {
    /// A spring of `k_n_m` (N/m) and a damper of `c_ns_m` (N·s/m) between masses `a` and `b`.
    pub fn new(a: usize, b: usize, k_n_m: f64, c_ns_m: f64) -> Self {
        Self { a, b, k_n_m, c_ns_m }
    }
}

/// A lumped occupant with `S` states (2 per mass, the contact point's included: its velocity
/// slot stays zero when it has no mass). State `2i` is the displacement of mass i (m), `2i + 1`
/// its velocity (m/s), i = 0 the contact point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LumpedOccupant<const S: usize> {
    masses_kg: [f64; MAX_MASSES],
    n_masses: usize,
    links: [Link; MAX_LINKS],
    n_links: usize,
    head: Option<usize>,
}

/// What drives the occupant in a frequency response.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Support {
    /// A rigid seat: the contact point moves with it.
    RigidSeat,
    /// A seat frame under the cushion: the contact point rests on it.
    Cushion(Cushion),
}

/// The occupant's response to a harmonic motion of its support, per unit of it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Response {
    /// Apparent mass, the force the occupant puts on its support over the support's
    /// acceleration, kg (complex).
    pub apparent_mass_kg: Complex<f64>,
    /// Contact-point motion over the support's.
    pub contact: Complex<f64>,
    /// Head motion over the support's, for models with a head.
    pub head: Option<Complex<f64>>,
}

impl<const S: usize> LumpedOccupant<S> {
    /// The occupant of `masses_kg` (index 0 the contact point, ≥ 0; the others > 0) joined by
    /// `links`, the head at index `head`. `key` names the scenario section in errors.
    pub fn new(key: &str, masses_kg: &[f64], links: &[Link], head: Option<usize>) -> Result<Self> {
        let n = masses_kg.len();
        if !(2..=MAX_MASSES).contains(&n) || 2 * n > S {
            return Err(Error::invalid(
                format!("{key}.masses_kg"),
                format!("2 to {} masses (the contact point first)", (S / 2).min(MAX_MASSES)),
                n,
            ));
        }
        require_non_negative(&format!("{key}.masses_kg[0]"), masses_kg[0])?;
        for (i, m) in masses_kg.iter().enumerate().skip(1) {
            require_positive(&format!("{key}.masses_kg[{i}]"), *m)?;
        }
        if links.is_empty() || links.len() > MAX_LINKS {
            return Err(Error::invalid(
                format!("{key}.links"),
                format!("1 to {MAX_LINKS} links"),
                links.len(),
            ));
        }
        for (i, l) in links.iter().enumerate() {
            if l.a >= n || l.b >= n || l.a == l.b {
                return Err(Error::invalid(
                    format!("{key}.links[{i}]"),
                    format!("two different masses of 0..{}", n - 1),
                    format!("{} and {}", l.a, l.b),
                ));
            }
            require_non_negative(&format!("{key}.links[{i}].k_n_m"), l.k_n_m)?;
            require_non_negative(&format!("{key}.links[{i}].c_ns_m"), l.c_ns_m)?;
        }
        if let Some(h) = head {
            if h == 0 || h >= n {
                return Err(Error::invalid(format!("{key}.head"), format!("a mass of 1..{}", n - 1), h));
            }
        }
        // Every mass must hang on the contact point through links (else it floats free).
        let mut reached = [false; MAX_MASSES];
        reached[0] = true;
        for _ in 0..n {
            for l in links {
                if reached[l.a] || reached[l.b] {
                    (reached[l.a], reached[l.b]) = (true, true);
                }
            }
        }
        if let Some(i) = (0..n).find(|i| !reached[*i]) {
            return Err(Error::invalid(
                format!("{key}.links"),
                "a path from every mass to the contact point (0)",
                format!("mass {i} unlinked"),
            ));
        }
        let mut o = Self {
            masses_kg: [0.0; MAX_MASSES],
            n_masses: n,
            links: [Link::default(); MAX_LINKS],
            n_links: links.len(),
            head,
        };
        o.masses_kg[..n].copy_from_slice(masses_kg);
        o.links[..links.len()].copy_from_slice(links);
        Ok(o)
    }

    /// The same occupant with every mass, stiffness and damping times `factor` (> 0): the total
    /// mass scaled, natural frequencies and damping ratios kept.
    pub fn scaled(&self, factor: f64) -> Self {
        let mut o = *self;
        o.masses_kg.iter_mut().for_each(|m| *m *= factor);
        o.links.iter_mut().for_each(|l| {
            l.k_n_m *= factor;
            l.c_ns_m *= factor;
        });
        o
    }

    /// The masses, the contact point first, kg.
    pub fn masses_kg(&self) -> &[f64] {
        &self.masses_kg[..self.n_masses]
    }

    /// The links.
    pub fn links(&self) -> &[Link] {
        &self.links[..self.n_links]
    }

    /// The head's index, if the model has one.
    pub fn head(&self) -> Option<usize> {
        self.head
    }

    /// The damping of the links at the contact point when it carries no mass, N·s/m (its
    /// velocity needs damping beside it); `None` when it has mass.
    pub fn massless_contact_damping_ns_m(&self) -> Option<f64> {
        self.massless_contact().then(|| self.contact_links().map(|(_, l)| l.c_ns_m).sum())
    }

    /// Whether the contact point carries no mass.
    fn massless_contact(&self) -> bool {
        self.masses_kg[0] == 0.0
    }

    /// The contact point's velocity: its own state, or for a massless point the balance of the
    /// cushion's and the links' forces, (m/s).
    #[inline(always)]
    fn contact_velocity(&self, s: &SVector<f64, S>, q1: f64, v1: f64, cushion: &Cushion) -> f64 {
        if !self.massless_contact() {
            return s[1];
        }
        Self::balance(
            s[0] - q1,
            v1,
            cushion,
            self.contact_links().map(|(o, l)| (l, s[0] - s[2 * o], s[2 * o + 1])),
        )
    }

    /// The links at the contact point, each with the mass at its other end.
    #[inline(always)]
    fn contact_links(&self) -> impl Iterator<Item = (usize, &Link)> {
        self.links().iter().filter_map(|l| match (l.a, l.b) {
            (0, o) | (o, 0) => Some((o, l)),
            _ => None,
        })
    }

    /// The rate r that balances, at a massless point, the cushion stretched by `dx` (m) over a
    /// frame moving at `v` and each link stretched by its `dx` to a mass moving at its `v`:
    /// −k2·dx − c2·(r − v) + Σ[−k·dx − c·(r − v_o)] = 0. With displacements and velocities it
    /// is the point's velocity; with velocities and accelerations, its acceleration.
    #[inline(always)]
    fn balance<'a>(
        dx: f64,
        v: f64,
        cushion: &Cushion,
        links: impl Iterator<Item = (&'a Link, f64, f64)>,
    ) -> f64 {
        let (mut num, mut den) =
            (-cushion.stiffness_n_m * dx + cushion.damping_ns_m * v, cushion.damping_ns_m);
        for (l, dx_l, v_l) in links {
            num += -l.k_n_m * dx_l + l.c_ns_m * v_l;
            den += l.c_ns_m;
        }
        num / den
    }

    /// The response at `freq_hz` to a harmonic motion of `support`, assembled from the links'
    /// end points: (−ω²·M + jω·C + K)·X = F for the free masses.
    pub fn response(&self, freq_hz: f64, support: Support) -> Result<Response> {
        let w = 2.0 * std::f64::consts::PI * freq_hz;
        let jw = Complex::new(0.0, w);
        let n = self.n_masses;
        // Unknowns: the free masses (1..n), and the contact point on a cushion; the support's
        // motion is 1.
        let first = match support {
            Support::RigidSeat => 1,
            Support::Cushion(_) => 0,
        };
        let m = n - first;
        let mut a = DMatrix::<Complex<f64>>::zeros(m, m);
        let mut rhs = DVector::<Complex<f64>>::zeros(m);
        for i in first..n {
            a[(i - first, i - first)] += Complex::new(-w * w * self.masses_kg[i], 0.0);
        }
        let mut couple = |i: usize, j: Option<usize>, z: Complex<f64>| {
            // A link of impedance z between unknown i and j (None: the support).
            a[(i, i)] += z;
            match j {
                Some(j) => a[(i, j)] -= z,
                None => rhs[i] += z,
            }
        };
        for l in self.links() {
            let z = Complex::new(l.k_n_m, 0.0) + jw * l.c_ns_m;
            let idx = |k: usize| if k < first { None } else { Some(k - first) };
            if let Some(ia) = idx(l.a) {
                couple(ia, idx(l.b), z);
            }
            if let Some(ib) = idx(l.b) {
                couple(ib, idx(l.a), z);
            }
        }
        if let Support::Cushion(c) = support {
            couple(0, None, Complex::new(c.stiffness_n_m, 0.0) + jw * c.damping_ns_m);
        }
        let x = a.lu().solve(&rhs).ok_or_else(|| {
            Error::Numerical(format!("the occupant's response at {freq_hz} Hz is singular"))
        })?;
        let motion = |i: usize| if i < first { Complex::new(1.0, 0.0) } else { x[i - first] };
        // Newton: the support's force is the sum of the masses' inertial forces.
        let am: Complex<f64> = (0..n).map(|i| motion(i) * self.masses_kg[i]).sum();
        Ok(Response { apparent_mass_kg: am, contact: motion(0), head: self.head.map(motion) })
    }
}

impl<const S: usize> Occupant for LumpedOccupant<S> {
    type State = SVector<f64, S>;

    fn mass_kg(&self) -> f64 {
        self.masses_kg().iter().sum()
    }

    #[inline(always)]
    fn contact(&self, s: &SVector<f64, S>, q1: f64, v1: f64, cushion: &Cushion) -> (f64, f64) {
        (s[0], self.contact_velocity(s, q1, v1, cushion))
    }

    /// Each mass: m·ẍ = Σ of its links' forces (and the cushion's on the contact point).
    #[inline(always)]
    fn derivative(&self, s: &SVector<f64, S>, q1: f64, v1: f64, cushion: &Cushion) -> (SVector<f64, S>, f64) {
        let v0 = self.contact_velocity(s, q1, v1, cushion);
        let vel = |i: usize| if i == 0 { v0 } else { s[2 * i + 1] };
        let mut force = [0.0; MAX_MASSES];
        for l in self.links() {
            let f = l.k_n_m * (s[2 * l.a] - s[2 * l.b]) + l.c_ns_m * (vel(l.a) - vel(l.b));
            force[l.a] -= f;
            force[l.b] += f;
        }
        let on_frame = cushion.force_n(s[0] - q1, v0 - v1);
        force[0] -= on_frame;
        let mut ds = SVector::<f64, S>::zeros();
        for i in 0..self.n_masses {
            ds[2 * i] = vel(i);
            if i > 0 || !self.massless_contact() {
                ds[2 * i + 1] = force[i] / self.masses_kg[i];
            }
        }
        (ds, on_frame)
    }

    /// A massless contact point: the time derivative of its force balance.
    #[inline(always)]
    fn contact_accel(&self, ds: &SVector<f64, S>, v1: f64, a1: f64, cushion: &Cushion) -> f64 {
        if !self.massless_contact() {
            return ds[1];
        }
        let v0 = ds[0];
        Self::balance(
            v0 - v1,
            a1,
            cushion,
            self.contact_links().map(|(o, l)| (l, v0 - ds[2 * o], ds[2 * o + 1])),
        )
    }

    fn head_accel(&self, ds: &SVector<f64, S>) -> Option<f64> {
        self.head.map(|h| ds[2 * h + 1])
    }
}
