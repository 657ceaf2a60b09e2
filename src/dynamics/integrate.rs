//! Piecewise-exact time stepping of one damped modal oscillator: the response is exact when the
//! modal force varies linearly within each step (Nigam and Jennings 1969). Owns the step
//! coefficients only; the sweep loop lives in `response`.

use nalgebra::Matrix4;

/// Step coefficients of q'' + 2 zeta omega q' + omega² q = p(t) (p per unit modal mass, N/kg
/// for mass-normalized modes) over a step `dt` with p linear between p0 and p1:
///
/// q1 = a[0][0] q0 + a[0][1] v0 + b[0][0] p0 + b[0][1] p1, and likewise v1 with row 1.
///
/// The coefficients are the exact state-transition of the augmented system (q, v, p, dp)
/// exp(G dt), so they hold for any zeta >= 0 (undamped, under- and over-damped) to round-off,
/// the same values as the closed-form Nigam-Jennings recurrence (Chopra 2012, Table 5.2.1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepCoefficients {
    pub a: [[f64; 2]; 2],
    pub b: [[f64; 2]; 2],
}

impl StepCoefficients {
    /// `omega` rad/s, `zeta` fraction of critical, `dt` s.
    pub fn new(omega: f64, zeta: f64, dt: f64) -> Self {
        // State y = (q, v, p, r) with p(tau) = p0 + r tau / dt, r = p1 - p0 constant.
        #[rustfmt::skip]
        let g = Matrix4::new(
            0.0, 1.0, 0.0, 0.0,
            -omega * omega, -2.0 * zeta * omega, 1.0, 0.0,
            0.0, 0.0, 0.0, 1.0 / dt,
            0.0, 0.0, 0.0, 0.0,
        );
        let e = (g * dt).exp();
        // y1 = E y0 with p0 = p0 and r = p1 - p0.
        let a = [[e[(0, 0)], e[(0, 1)]], [e[(1, 0)], e[(1, 1)]]];
        let b = [
            [e[(0, 2)] - e[(0, 3)], e[(0, 3)]],
            [e[(1, 2)] - e[(1, 3)], e[(1, 3)]],
        ];
        StepCoefficients { a, b }
    }

    /// One step from (q0, v0) with the force going from p0 to p1; returns (q1, v1).
    #[inline]
    pub fn step(&self, q0: f64, v0: f64, p0: f64, p1: f64) -> (f64, f64) {
        (
            self.a[0][0] * q0 + self.a[0][1] * v0 + self.b[0][0] * p0 + self.b[0][1] * p1,
            self.a[1][0] * q0 + self.a[1][1] * v0 + self.b[1][0] * p0 + self.b[1][1] * p1,
        )
    }
}

/// The response (q, v) at time `h` s of an oscillator at rest (`omega` rad/s, `zeta`) to the
/// unit ramp load p(tau) = tau (per unit modal mass and per second): what a corner of the
/// load inside a step adds to the step's end state beyond the step's linear load. Closed form
/// (Chopra 2012, Table 5.2.1: h times the coefficient of p1) for zeta < 1; for omega h < 0.01
/// where the closed form loses digits to cancellation, the Taylor series q = h³/6 - zeta omega
/// h⁴/12 + (4 zeta² - 1) omega² h⁵/120 + zeta (4 - 8 zeta²) omega³ h⁶/720 and its derivative
/// (from q''' = 1 - 2 zeta omega q'' - omega² q' at rest); the state-transition matrix for
/// zeta >= 1.
pub fn ramp_response(omega: f64, zeta: f64, h: f64) -> (f64, f64) {
    let x = omega * h;
    if zeta >= 1.0 {
        let c = StepCoefficients::new(omega, zeta, h);
        (h * c.b[0][1], h * c.b[1][1])
    } else if x < 0.01 {
        let (h2, h3) = (h * h, h * h * h);
        let c5 = (4.0 * zeta * zeta - 1.0) * omega * omega;
        let c6 = zeta * (4.0 - 8.0 * zeta * zeta) * omega * omega * omega;
        (
            h3 / 6.0 - zeta * omega * h3 * h / 12.0 + c5 * h3 * h2 / 120.0 + c6 * h3 * h3 / 720.0,
            h2 / 2.0 - zeta * omega * h3 / 3.0 + c5 * h2 * h2 / 24.0 + c6 * h3 * h2 / 120.0,
        )
    } else {
        let root = (1.0 - zeta * zeta).sqrt();
        let wd = omega * root;
        let e = (-zeta * x).exp();
        let (s, c) = (wd * h).sin_cos();
        let k = omega * omega;
        let q = h
            * (1.0 - 2.0 * zeta / x
                + e * ((2.0 * zeta * zeta - 1.0) / (wd * h) * s + 2.0 * zeta / x * c))
            / k;
        let v = (1.0 - e * (zeta / root * s + c)) / k;
        (q, v)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The ramp response against the state-transition matrix, on both sides of the series'
    /// switch, over- and undamped: h times the coefficient of p1, to 1e-9 of its size (the
    /// series' truncation at omega h = 0.01 is about 1e-11 of it).
    #[test]
    fn ramp_response_is_h_times_the_coefficient_of_p1() {
        for (w, z) in [
            (42.5, 0.02),
            (4467.0, 0.02),
            (7.3, 0.0),
            (30.0, 1.5),
            (300.0, 0.3),
        ] {
            for x in [1e-6, 0.005, 0.0099, 0.0101, 0.3, 1.0, 2.5] {
                let h = x / w;
                let c = StepCoefficients::new(w, z, h);
                let (q, v) = ramp_response(w, z, h);
                let (wq, wv) = (h * c.b[0][1], h * c.b[1][1]);
                assert!(
                    (q - wq).abs() <= 1e-9 * wq.abs(),
                    "q {q} vs {wq} at {w} {z} {x}"
                );
                assert!(
                    (v - wv).abs() <= 1e-9 * wv.abs(),
                    "v {v} vs {wv} at {w} {z} {x}"
                );
            }
        }
        // Against the plain physics for a tiny step: q = h³/6, v = h²/2.
        let (q, v) = ramp_response(10.0, 0.05, 1e-4);
        assert!((q / (1e-12 / 6.0) - 1.0).abs() < 1e-3 && (v / 0.5e-8 - 1.0).abs() < 1e-3);
    }

    #[test]
    fn matches_closed_form_nigam_jennings_coefficients() {
        // Chopra (2012), Table 5.2.1, written out for k = omega² (unit mass).
        let (w, z, h) = (7.3_f64, 0.05_f64, 0.013_f64);
        let wd = w * (1.0 - z * z).sqrt();
        let e = (-z * w * h).exp();
        let (s, c) = ((wd * h).sin(), (wd * h).cos());
        let r = z / (1.0 - z * z).sqrt();
        let k = w * w;
        let a = e * (r * s + c);
        let b = e * s / wd;
        let cc = (2.0 * z / (w * h)
            + e * (((1.0 - 2.0 * z * z) / (wd * h) - r) * s - (1.0 + 2.0 * z / (w * h)) * c))
            / k;
        let d = (1.0 - 2.0 * z / (w * h)
            + e * (-(1.0 - 2.0 * z * z) / (wd * h) * s + 2.0 * z / (w * h) * c))
            / k;
        let ap = -e * (w / (1.0 - z * z).sqrt() * s);
        let bp = e * (c - r * s);
        let cp = (-1.0 / h + e * ((w / (1.0 - z * z).sqrt() + r / h) * s + c / h)) / k;
        let dp = (1.0 - e * (r * s + c)) / (k * h);
        let co = StepCoefficients::new(w, z, h);
        let got = [
            co.a[0][0], co.a[0][1], co.b[0][0], co.b[0][1], co.a[1][0], co.a[1][1], co.b[1][0],
            co.b[1][1],
        ];
        let want = [a, b, cc, d, ap, bp, cp, dp];
        for (g, x) in got.iter().zip(want) {
            assert!((g - x).abs() <= 1e-10 * x.abs().max(1e-6), "{g} vs {x}");
        }
    }
}
