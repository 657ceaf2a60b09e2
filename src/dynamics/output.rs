//! Response quantities as data: what the engine evaluates (an [`Output`]: a [`Quantity`] at a
//! position) and what it returns for each (signed extremes with their time, head position and
//! speed). Owns the quantity list and the DAF rule; never integrates and never prints.
//!
//! Every quantity is a linear functional of the modal coordinates: a row c_n(x) applied to the
//! modal displacements q_n (static-type quantities: deflection, rotation, bending moment,
//! shear and support reaction) or to the modal accelerations (acceleration). A static-type
//! quantity also has an exact static influence line, which gives the quasi-static crawl (the
//! DAF reference) and the static correction of the omitted modes (its exact static value minus
//! the modal static part sum c_n P_n / omega_n² of the included modes). Adding a quantity is
//! therefore a shape row, a static influence line and a rule kind.
//!
//! Positions may lie on supports, where deflection-type references vanish: there the DAF is
//! undefined and [`daf`] returns `None` rather than dividing by zero.

use serde::Serialize;

/// A response quantity the engine can evaluate at a position.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Quantity {
    /// Deflection w, m, downward positive: sum phi_n(x) q_n plus the static correction of the
    /// omitted modes when it is on.
    Deflection,
    /// Rotation w' = dw/dx, rad (positive where the deflection grows toward +x): sum
    /// phi_n'(x) q_n plus the static correction of the omitted modes when it is on.
    Rotation,
    /// Bending moment M = -EI w'', N·m, sagging positive: -EI sum phi_n''(x) q_n plus the
    /// static correction of the omitted modes when it is on.
    BendingMoment,
    /// Shear force V = dM/dx = -EI w''', N (positive where the moment grows toward +x). It
    /// jumps under a force and over a support: at a section the value of larger magnitude of
    /// those just left and right of it (only one side exists at the beam's ends).
    Shear,
    /// Support reaction, N, upward positive (so it balances downward loads), at the support
    /// whose position is the output's x: the jump V(x+) - V(x-) of the shear there.
    Reaction,
    /// Acceleration d²w/dt², m/s², downward positive: the modal sum sum phi_n(x) q_n'' of the
    /// included modes, never corrected.
    Acceleration,
}

impl Quantity {
    /// Whether the quantity is a row on the modal displacements (and so has a static influence
    /// line, a static correction and a DAF), rather than on the modal accelerations.
    pub fn is_static_type(self) -> bool {
        match self {
            Quantity::Deflection
            | Quantity::Rotation
            | Quantity::BendingMoment
            | Quantity::Shear
            | Quantity::Reaction => true,
            Quantity::Acceleration => false,
        }
    }

    /// SI unit of the quantity.
    pub fn unit(self) -> &'static str {
        match self {
            Quantity::Deflection => "m",
            Quantity::Rotation => "rad",
            Quantity::BendingMoment => "N·m",
            Quantity::Shear | Quantity::Reaction => "N",
            Quantity::Acceleration => "m/s²",
        }
    }
}

/// One response quantity at one position x (m from the left abutment; supports allowed).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Output {
    pub quantity: Quantity,
    /// Position, m.
    pub x: f64,
}

impl Output {
    pub fn deflection(x: f64) -> Self {
        Output {
            quantity: Quantity::Deflection,
            x,
        }
    }

    pub fn rotation(x: f64) -> Self {
        Output {
            quantity: Quantity::Rotation,
            x,
        }
    }

    pub fn bending_moment(x: f64) -> Self {
        Output {
            quantity: Quantity::BendingMoment,
            x,
        }
    }

    pub fn shear(x: f64) -> Self {
        Output {
            quantity: Quantity::Shear,
            x,
        }
    }

    /// The reaction of the support at `x` (m; must be a support's position).
    pub fn reaction(x: f64) -> Self {
        Output {
            quantity: Quantity::Reaction,
            x,
        }
    }

    pub fn acceleration(x: f64) -> Self {
        Output {
            quantity: Quantity::Acceleration,
            x,
        }
    }

    /// The deflection and the acceleration at each point, in point order (deflection first):
    /// the outputs behind the per-point view ([`super::PointPeak`]).
    pub fn at_points(points: &[f64]) -> Vec<Output> {
        points
            .iter()
            .flat_map(|&x| [Output::deflection(x), Output::acceleration(x)])
            .collect()
    }
}

/// One signed extreme of an output during one passage.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Extreme {
    /// Signed value, SI units of the quantity.
    pub value: f64,
    /// Time, s (t = 0 when the head enters at x = 0); the first time the value is reached.
    pub time: f64,
    /// Head position at that time, m (beyond the beam during free vibration).
    pub head: f64,
}

/// Of two signed maxima, `second` where its `value` exceeds that of `first`, else `first`
/// (the first on a tie or a NaN): the envelope step of every fold of extremes (over sides,
/// speeds, positions and trains).
pub(crate) fn larger<T>(first: T, second: T, value: impl Fn(&T) -> f64) -> T {
    if value(&second) > value(&first) {
        second
    } else {
        first
    }
}

/// Of two signed minima, `second` where its `value` undercuts that of `first`, else `first`
/// (the first on a tie or a NaN); see [`larger`].
pub(crate) fn smaller<T>(first: T, second: T, value: impl Fn(&T) -> f64) -> T {
    if value(&second) < value(&first) {
        second
    } else {
        first
    }
}

/// Signed maximum and minimum of one output during one passage.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Extremes {
    pub max: Extreme,
    pub min: Extreme,
}

impl Extremes {
    /// The envelope of two: the larger maximum and the smaller minimum (the first on a tie).
    pub fn merge(&self, other: &Extremes) -> Extremes {
        Extremes {
            max: larger(self.max, other.max, |e| e.value),
            min: smaller(self.min, other.min, |e| e.value),
        }
    }

    /// The extreme of larger magnitude (the earlier one when both are equal), signed.
    pub fn peak(&self) -> Extreme {
        let (hi, lo) = (self.max.value, -self.min.value);
        if hi > lo || (hi == lo && self.max.time <= self.min.time) {
            self.max
        } else {
            self.min
        }
    }

    /// The peak magnitude max(|max|, |min|).
    pub fn peak_abs(&self) -> f64 {
        self.peak().value.abs()
    }
}

/// One signed extreme of a static-type output while the train crawls across the beam.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct StaticExtreme {
    /// Signed value, SI units of the quantity.
    pub value: f64,
    /// Head position at which it occurs, m.
    pub head: f64,
}

/// Signed maximum and minimum of the exact quasi-static crawl of a static-type output: the
/// reference of its DAF.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct StaticExtremes {
    pub max: StaticExtreme,
    pub min: StaticExtreme,
}

impl StaticExtremes {
    /// The envelope of two: the larger maximum and the smaller minimum (the first on a tie).
    pub fn merge(&self, other: &StaticExtremes) -> StaticExtremes {
        StaticExtremes {
            max: larger(self.max, other.max, |e| e.value),
            min: smaller(self.min, other.min, |e| e.value),
        }
    }

    /// The extreme of larger magnitude (the maximum when both are equal), signed.
    pub fn peak(&self) -> StaticExtreme {
        if self.max.value >= -self.min.value {
            self.max
        } else {
            self.min
        }
    }

    /// The peak magnitude max(|max|, |min|).
    pub fn peak_abs(&self) -> f64 {
        self.peak().value.abs()
    }
}

/// Dynamic amplification of one output: peak |dynamic| / peak |quasi-static| (Fryba 1972;
/// EN 1991-2 6.4.6.5). `None` where the static reference is zero (a deflection on a support,
/// an unloaded train) or not finite: the ratio is undefined there.
pub fn daf(dynamic: &Extremes, reference: &StaticExtremes) -> Option<f64> {
    let st = reference.peak_abs();
    (st.is_finite() && st > 0.0).then(|| dynamic.peak_abs() / st)
}

/// One signed extreme of an output over a sweep, with the speed at which it occurs.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SweepExtreme {
    /// Signed value, SI units of the quantity.
    pub value: f64,
    /// Speed, m/s.
    pub speed: f64,
    /// Time within that passage, s.
    pub time: f64,
    /// Head position at that time, m.
    pub head: f64,
}

impl SweepExtreme {
    pub(crate) fn at(speed: f64, e: &Extreme) -> Self {
        SweepExtreme {
            value: e.value,
            speed,
            time: e.time,
            head: e.head,
        }
    }
}

/// Signed maximum and minimum of one output over every speed of a sweep.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SweepExtremes {
    pub max: SweepExtreme,
    pub min: SweepExtreme,
}

/// The envelope over speeds of per-speed extremes `(speed, extremes)`; the first speed wins a
/// tie. `None` when there are no speeds.
pub fn envelope<'a>(
    per_speed: impl IntoIterator<Item = (f64, &'a Extremes)>,
) -> Option<SweepExtremes> {
    let mut best: Option<SweepExtremes> = None;
    for (speed, e) in per_speed {
        let (hi, lo) = (
            SweepExtreme::at(speed, &e.max),
            SweepExtreme::at(speed, &e.min),
        );
        best = Some(match best {
            None => SweepExtremes { max: hi, min: lo },
            Some(b) => SweepExtremes {
                max: if hi.value > b.max.value { hi } else { b.max },
                min: if lo.value < b.min.value { lo } else { b.min },
            },
        });
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The envelope step of every fold: the strictly larger maximum and the strictly smaller
    /// minimum win; a tie, zeros of both signs and a NaN on either side keep the first (so a
    /// fold keeps the first speed, position or train that reaches an extreme).
    #[test]
    fn larger_and_smaller_keep_the_first_unless_beaten() {
        let v = |e: &(f64, char)| e.0;
        assert_eq!(larger((1.0, 'a'), (2.0, 'b'), v), (2.0, 'b'));
        assert_eq!(larger((2.0, 'a'), (1.0, 'b'), v), (2.0, 'a'));
        assert_eq!(smaller((1.0, 'a'), (2.0, 'b'), v), (1.0, 'a'));
        assert_eq!(smaller((2.0, 'a'), (-1.0, 'b'), v), (-1.0, 'b'));
        for (a, b) in [
            (3.0, 3.0),
            (0.0, -0.0),
            (-0.0, 0.0),
            (1.0, f64::NAN),
            (f64::NAN, 1.0),
        ] {
            assert_eq!(larger((a, 'a'), (b, 'b'), v).1, 'a', "{a} {b}");
            assert_eq!(smaller((a, 'a'), (b, 'b'), v).1, 'a', "{a} {b}");
        }
    }

    fn ex(max: f64, tmax: f64, min: f64, tmin: f64) -> Extremes {
        Extremes {
            max: Extreme {
                value: max,
                time: tmax,
                head: 10.0 * tmax,
            },
            min: Extreme {
                value: min,
                time: tmin,
                head: 10.0 * tmin,
            },
        }
    }

    #[test]
    fn peak_takes_the_larger_magnitude_and_the_earlier_on_a_tie() {
        assert_eq!(ex(2.0, 1.0, -3.0, 2.0).peak().value, -3.0);
        assert_eq!(ex(3.0, 1.0, -2.0, 2.0).peak().time, 1.0);
        assert_eq!(ex(3.0, 2.0, -3.0, 1.0).peak().time, 1.0);
        assert_eq!(ex(3.0, 1.0, -3.0, 2.0).peak().time, 1.0);
        assert_eq!(ex(3.0, 1.0, -3.0, 2.0).peak_abs(), 3.0);
    }

    #[test]
    fn daf_is_none_where_the_static_reference_vanishes() {
        let zero = StaticExtremes {
            max: StaticExtreme {
                value: 0.0,
                head: 0.0,
            },
            min: StaticExtreme {
                value: 0.0,
                head: 0.0,
            },
        };
        assert_eq!(daf(&ex(1e-20, 0.0, 0.0, 0.0), &zero), None);
        let st = StaticExtremes {
            max: StaticExtreme {
                value: 2.0,
                head: 1.0,
            },
            min: StaticExtreme {
                value: -0.5,
                head: 3.0,
            },
        };
        assert_eq!(daf(&ex(2.4, 0.0, -1.0, 0.0), &st), Some(1.2));
    }

    #[test]
    fn envelope_keeps_the_speed_of_each_extreme() {
        let a = ex(1.0, 0.1, -2.0, 0.2);
        let b = ex(3.0, 0.3, -1.0, 0.4);
        let e = envelope([(10.0, &a), (20.0, &b)]).unwrap();
        assert_eq!((e.max.value, e.max.speed, e.max.time), (3.0, 20.0, 0.3));
        assert_eq!((e.min.value, e.min.speed, e.min.head), (-2.0, 10.0, 2.0));
        assert_eq!(envelope(std::iter::empty()), None);
    }
}
