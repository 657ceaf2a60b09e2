//! Euler-Bernoulli finite elements with Hermite cubic shape functions: mesh, element stiffness
//! and consistent mass, pinned-support constraints, and fields interpolated (differentiated and
//! integrated exactly) between nodes with the element shape functions. A field may jump in
//! value or slope at a node (influence lines of moment and shear do); the modes never do.
//! Pure numerics, no I/O.

use super::beam::Beam;
use nalgebra::DMatrix;

/// A mesh of a beam: node coordinates (m) and, per element, EI (N·m²) and mass (kg/m).
#[derive(Debug, Clone)]
pub(crate) struct Mesh {
    pub nodes: Vec<f64>,
    pub ei: Vec<f64>,
    pub mass: Vec<f64>,
    /// Node indices that sit on a support (w = 0 there, rotation free).
    pub supported: Vec<usize>,
}

impl Mesh {
    /// A mesh with `per_span[i]` equal elements in span i, plus extra nodes at `extra` (m),
    /// each splitting the element that contains it.
    pub fn new(beam: &Beam, per_span: &[usize], extra: &[f64]) -> Self {
        let supports = beam.supports();
        let mut nodes = vec![0.0];
        let mut ei = Vec::new();
        let mut mass = Vec::new();
        let mut supported = vec![0];
        for (i, span) in beam.spans.iter().enumerate() {
            let (a, b) = (supports[i], supports[i + 1]);
            let n = per_span[i].max(1);
            let mut cuts: Vec<f64> = (1..n)
                .map(|k| a + span.length * k as f64 / n as f64)
                .collect();
            for &x in extra {
                if x > a && x < b {
                    cuts.push(x);
                }
            }
            cuts.sort_by(f64::total_cmp);
            cuts.dedup_by(|p, q| (*p - *q).abs() <= 1e-9 * span.length);
            cuts.retain(|&x| x - a > 1e-9 * span.length && b - x > 1e-9 * span.length);
            for x in cuts.into_iter().chain(std::iter::once(b)) {
                nodes.push(x);
                ei.push(span.ei);
                mass.push(span.mass);
            }
            supported.push(nodes.len() - 1);
        }
        Mesh {
            nodes,
            ei,
            mass,
            supported,
        }
    }

    pub fn elements(&self) -> usize {
        self.nodes.len() - 1
    }

    /// Map from global DOF (2 per node: w, rotation) to free-DOF index.
    pub fn free_dofs(&self) -> (Vec<Option<usize>>, usize) {
        let mut map = vec![None; 2 * self.nodes.len()];
        let mut next = 0;
        for node in 0..self.nodes.len() {
            if !self.supported.contains(&node) {
                map[2 * node] = Some(next);
                next += 1;
            }
            map[2 * node + 1] = Some(next);
            next += 1;
        }
        (map, next)
    }

    /// Assembled stiffness and consistent mass on the free DOFs (Przemieniecki 1968, the
    /// Hermite cubic beam element; units N/m, N, N·m and kg, kg·m, kg·m²).
    pub fn assemble(&self) -> (DMatrix<f64>, DMatrix<f64>, Vec<Option<usize>>) {
        let (map, n) = self.free_dofs();
        let mut k = DMatrix::zeros(n, n);
        let mut m = DMatrix::zeros(n, n);
        for e in 0..self.elements() {
            let h = self.nodes[e + 1] - self.nodes[e];
            let ke = element_stiffness(self.ei[e], h);
            let me = element_mass(self.mass[e], h);
            let dofs = [2 * e, 2 * e + 1, 2 * e + 2, 2 * e + 3];
            for (i, di) in dofs.iter().enumerate() {
                let Some(gi) = map[*di] else { continue };
                for (j, dj) in dofs.iter().enumerate() {
                    let Some(gj) = map[*dj] else { continue };
                    k[(gi, gj)] += ke[i][j];
                    m[(gi, gj)] += me[i][j];
                }
            }
        }
        (k, m, map)
    }

    /// Builds the nodal field (w, rotation at each node) from a free-DOF vector.
    pub fn field(&self, map: &[Option<usize>], free: &[f64]) -> HermiteField {
        let nn = self.nodes.len();
        let mut w = vec![0.0; nn];
        let mut r = vec![0.0; nn];
        for node in 0..nn {
            if let Some(i) = map[2 * node] {
                w[node] = free[i];
            }
            if let Some(i) = map[2 * node + 1] {
                r[node] = free[i];
            }
        }
        HermiteField::new(self.nodes.clone(), w, r)
    }
}

pub(crate) fn element_stiffness(ei: f64, h: f64) -> [[f64; 4]; 4] {
    let c = ei / (h * h * h);
    let h2 = h * h;
    [
        [12.0 * c, 6.0 * h * c, -12.0 * c, 6.0 * h * c],
        [6.0 * h * c, 4.0 * h2 * c, -6.0 * h * c, 2.0 * h2 * c],
        [-12.0 * c, -6.0 * h * c, 12.0 * c, -6.0 * h * c],
        [6.0 * h * c, 2.0 * h2 * c, -6.0 * h * c, 4.0 * h2 * c],
    ]
}

fn element_mass(m: f64, h: f64) -> [[f64; 4]; 4] {
    let c = m * h / 420.0;
    let h2 = h * h;
    [
        [156.0 * c, 22.0 * h * c, 54.0 * c, -13.0 * h * c],
        [22.0 * h * c, 4.0 * h2 * c, 13.0 * h * c, -3.0 * h2 * c],
        [54.0 * c, 13.0 * h * c, 156.0 * c, -22.0 * h * c],
        [-13.0 * h * c, -3.0 * h2 * c, -22.0 * h * c, 4.0 * h2 * c],
    ]
}

/// A break of a field at a node: moving toward +x past `at` the value jumps by `jump` and the
/// slope by `kink` (at the first and inner nodes the field takes the new value at the node
/// itself; at the last node, `last`, only beyond it).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Break {
    pub at: f64,
    pub jump: f64,
    pub kink: f64,
    pub last: bool,
}

/// A piecewise-cubic field given, per element, by its value and slope at both ends,
/// interpolated with the Hermite shape functions. Built from nodal values it is C1; built
/// from element ends ([`HermiteField::from_ends`]) it may jump in value or slope at a node,
/// where [`HermiteField::value`] takes the limit from the right (from the left at the last
/// node). Zero outside [first node, last node].
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct HermiteField {
    nodes: Vec<f64>,
    /// Per element: (value, slope) at its left end, then at its right end.
    ends: Vec<[f64; 4]>,
    /// Integral of the field from the first node to each node.
    cumulative: Vec<f64>,
}

impl HermiteField {
    pub fn new(nodes: Vec<f64>, w: Vec<f64>, r: Vec<f64>) -> Self {
        let ends = (0..nodes.len().saturating_sub(1))
            .map(|e| [w[e], r[e], w[e + 1], r[e + 1]])
            .collect();
        Self::from_ends(nodes, ends)
    }

    /// A field from per-element end values `[w_left, slope_left, w_right, slope_right]`.
    pub fn from_ends(nodes: Vec<f64>, ends: Vec<[f64; 4]>) -> Self {
        let mut cumulative = vec![0.0; nodes.len()];
        for (e, c) in ends.iter().enumerate() {
            let h = nodes[e + 1] - nodes[e];
            // Exact integral of a Hermite cubic over its element.
            let full = h * (0.5 * (c[0] + c[2]) + h * (c[1] - c[3]) / 12.0);
            cumulative[e + 1] = cumulative[e] + full;
        }
        HermiteField {
            nodes,
            ends,
            cumulative,
        }
    }

    pub fn scale(&mut self, f: f64) {
        for v in self.ends.iter_mut().flatten().chain(&mut self.cumulative) {
            *v *= f;
        }
    }

    /// The nodes, m, ascending: the field is one cubic between neighbours.
    pub fn nodes(&self) -> &[f64] {
        &self.nodes
    }

    /// The element end values `[w_left, slope_left, w_right, slope_right]`.
    pub fn ends(&self) -> &[[f64; 4]] {
        &self.ends
    }

    /// The value at each node (from the right, the last from the left).
    pub fn nodal_values(&self) -> Vec<f64> {
        let mut v: Vec<f64> = self.ends.iter().map(|c| c[0]).collect();
        if let Some(c) = self.ends.last() {
            v.push(c[2]);
        }
        v
    }

    /// Where the field extended by zero off its nodes jumps in value, or (at inner nodes) in
    /// slope: a [`Break`] per such node. Empty for a C1 field vanishing at both ends.
    pub fn breaks(&self) -> Vec<Break> {
        let mut out = Vec::new();
        let (Some(first), Some(last)) = (self.ends.first(), self.ends.last()) else {
            return out;
        };
        if first[0] != 0.0 {
            out.push(Break {
                at: self.nodes[0],
                jump: first[0],
                kink: 0.0,
                last: false,
            });
        }
        for e in 1..self.ends.len() {
            let jump = self.ends[e][0] - self.ends[e - 1][2];
            let kink = self.ends[e][1] - self.ends[e - 1][3];
            if jump != 0.0 || kink != 0.0 {
                out.push(Break {
                    at: self.nodes[e],
                    jump,
                    kink,
                    last: false,
                });
            }
        }
        if last[2] != 0.0 {
            out.push(Break {
                at: self.nodes[self.nodes.len() - 1],
                jump: -last[2],
                kink: 0.0,
                last: true,
            });
        }
        out
    }

    pub fn element(&self, x: f64) -> Option<usize> {
        let n = self.nodes.len();
        if n < 2 || !(x >= self.nodes[0] && x <= self.nodes[n - 1]) {
            return None;
        }
        let i = self.nodes.partition_point(|&p| p <= x);
        Some(i.clamp(1, n - 1) - 1)
    }

    /// The element on the given side of x: the one containing x, or at a node the element
    /// ending there (`right == false`) or starting there. `None` off the mesh or beyond an end.
    pub fn side_element(&self, x: f64, right: bool) -> Option<usize> {
        let e = self.element(x)?;
        if right {
            // Only at the last node does the located element end at x.
            (x < self.nodes[e + 1]).then_some(e)
        } else if x == self.nodes[e] {
            e.checked_sub(1)
        } else {
            Some(e)
        }
    }

    /// Field value at x (0 outside the mesh).
    pub fn value(&self, x: f64) -> f64 {
        match self.element(x) {
            Some(e) => self.value_in(e, x),
            None => 0.0,
        }
    }

    /// [`HermiteField::value`] at x, for a run of ascending x: `hint` is the element of the
    /// previous x of the run (0 to start) and is moved to x's, walking forward instead of
    /// bisecting; the same element as [`HermiteField::element`] finds, so the same value to
    /// the bit.
    pub fn value_from(&self, hint: &mut usize, x: f64) -> f64 {
        let n = self.nodes.len();
        if n < 2 || !(x >= self.nodes[0] && x <= self.nodes[n - 1]) {
            return 0.0;
        }
        let mut e = (*hint).min(n - 2);
        if self.nodes[e] > x {
            e = 0;
        }
        while e + 2 < n && self.nodes[e + 1] <= x {
            e += 1;
        }
        *hint = e;
        self.value_in(e, x)
    }

    /// Field value at x known to lie in element e (from [`HermiteField::element`] of a field
    /// on the same nodes).
    pub fn value_in(&self, e: usize, x: f64) -> f64 {
        self.value_with(e, &self.basis(e, x))
    }

    /// The four Hermite shape functions of element e at x (left value, left slope, right
    /// value, right slope), the same for every field on this mesh.
    #[inline]
    pub fn basis(&self, e: usize, x: f64) -> [f64; 4] {
        let h = self.nodes[e + 1] - self.nodes[e];
        let s = (x - self.nodes[e]) / h;
        let s2 = s * s;
        let s3 = s2 * s;
        [
            1.0 - 3.0 * s2 + 2.0 * s3,
            h * (s - 2.0 * s2 + s3),
            3.0 * s2 - 2.0 * s3,
            h * (s3 - s2),
        ]
    }

    /// Field value in element e from the shape functions `n` of [`HermiteField::basis`] at a
    /// point of it (on the same mesh).
    #[inline]
    pub fn value_with(&self, e: usize, n: &[f64; 4]) -> f64 {
        let c = &self.ends[e];
        n[0] * c[0] + n[1] * c[1] + n[2] * c[2] + n[3] * c[3]
    }

    /// Slope of the field at x known to lie in element e: the derivative of the Hermite
    /// interpolation.
    pub fn slope_in(&self, e: usize, x: f64) -> f64 {
        let h = self.nodes[e + 1] - self.nodes[e];
        let s = (x - self.nodes[e]) / h;
        let s2 = s * s;
        // d/ds of the four shape functions; dx = h ds.
        let d1 = 6.0 * (s2 - s);
        let d2 = h * (1.0 - 4.0 * s + 3.0 * s2);
        let d3 = -d1;
        let d4 = h * (3.0 * s2 - 2.0 * s);
        let c = &self.ends[e];
        (d1 * c[0] + d2 * c[1] + d3 * c[2] + d4 * c[3]) / h
    }

    /// Second derivative of the field at x in element e (linear in the element), 1/m².
    pub fn curvature_in(&self, e: usize, x: f64) -> f64 {
        let h = self.nodes[e + 1] - self.nodes[e];
        let s = (x - self.nodes[e]) / h;
        let c = &self.ends[e];
        ((12.0 * s - 6.0) * (c[0] - c[2]) / h + (6.0 * s - 4.0) * c[1] + (6.0 * s - 2.0) * c[3]) / h
    }

    /// Third derivative of the field in element e (constant in the element), 1/m³.
    pub fn third_in(&self, e: usize) -> f64 {
        let h = self.nodes[e + 1] - self.nodes[e];
        let c = &self.ends[e];
        (12.0 * (c[0] - c[2]) / h + 6.0 * (c[1] + c[3])) / (h * h)
    }

    /// Slope of the field at x (0 outside the mesh).
    pub fn slope(&self, x: f64) -> f64 {
        match self.element(x) {
            Some(e) => self.slope_in(e, x),
            None => 0.0,
        }
    }

    /// Integral of the field from the first node to x (clamped to the mesh).
    pub fn antiderivative(&self, x: f64) -> f64 {
        let n = self.nodes.len();
        if n < 2 || x <= self.nodes[0] {
            return 0.0;
        }
        if x >= self.nodes[n - 1] {
            return self.cumulative[n - 1];
        }
        let Some(e) = self.element(x) else { return 0.0 };
        let h = self.nodes[e + 1] - self.nodes[e];
        let s = (x - self.nodes[e]) / h;
        let s2 = s * s;
        let s3 = s2 * s;
        let s4 = s3 * s;
        // Antiderivatives of the Hermite shape functions, times dx = h ds.
        let i1 = s - s3 + 0.5 * s4;
        let i2 = h * (0.5 * s2 - 2.0 * s3 / 3.0 + 0.25 * s4);
        let i3 = s3 - 0.5 * s4;
        let i4 = h * (0.25 * s4 - s3 / 3.0);
        let c = &self.ends[e];
        self.cumulative[e] + h * (i1 * c[0] + i2 * c[1] + i3 * c[2] + i4 * c[3])
    }

    /// Exact integral of the field over [a, b], m·(field units).
    pub fn integral(&self, a: f64, b: f64) -> f64 {
        self.antiderivative(b) - self.antiderivative(a)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Walking forward through a run of ascending x gives the bits of bisecting for each x: at
    /// nodes (a node shared by two elements, the last node), inside elements, off the mesh on
    /// both sides, on a mesh with a zero-length element (a field that jumps there), and after
    /// a step back (the walk starts again).
    #[test]
    fn a_walk_through_ascending_x_gives_the_values_of_bisection() {
        let nodes = vec![0.0, 0.7, 1.1, 1.1, 2.0, 3.5];
        let ends: Vec<[f64; 4]> = (0..nodes.len() - 1)
            .map(|e| {
                let e = e as f64;
                [1.0 + e, 0.3 * e - 0.5, -0.4 * e, 2.0 - e]
            })
            .collect();
        let field = HermiteField::from_ends(nodes.clone(), ends);
        let mut xs: Vec<f64> = (-10..=45).map(|k| k as f64 * 0.0875).collect();
        xs.extend(nodes.iter().copied());
        xs.sort_by(f64::total_cmp);
        let mut hint = 0;
        for &x in &xs {
            assert_eq!(
                field.value_from(&mut hint, x).to_bits(),
                field.value(x).to_bits(),
                "x = {x}"
            );
        }
        let mut hint = 4;
        assert_eq!(field.value_from(&mut hint, 0.35), field.value(0.35));
        assert_eq!(hint, 0);
    }

    #[test]
    fn hermite_field_reproduces_a_cubic_and_its_integral() {
        // f(x) = x^3 - 2x, f' = 3x^2 - 2, on nodes 0, 0.7, 2.
        let f = |x: f64| x * x * x - 2.0 * x;
        let df = |x: f64| 3.0 * x * x - 2.0;
        let nodes = vec![0.0, 0.7, 2.0];
        let field = HermiteField::new(
            nodes.clone(),
            nodes.iter().map(|&x| f(x)).collect(),
            nodes.iter().map(|&x| df(x)).collect(),
        );
        for x in [0.1, 0.5, 0.7, 1.3, 1.99] {
            assert!((field.value(x) - f(x)).abs() < 1e-12, "value at {x}");
        }
        let exact = |a: f64, b: f64| {
            let big = |x: f64| x.powi(4) / 4.0 - x * x;
            big(b) - big(a)
        };
        assert!((field.integral(0.2, 1.5) - exact(0.2, 1.5)).abs() < 1e-12);
        assert!((field.integral(-1.0, 3.0) - exact(0.0, 2.0)).abs() < 1e-12);
        for x in [0.0, 0.1, 0.7, 1.3, 2.0] {
            assert!((field.slope(x) - df(x)).abs() < 1e-12, "slope at {x}");
        }
        assert_eq!(field.value(2.5), 0.0);
        // f'' = 6x, f''' = 6: reproduced exactly by a single cubic on each element.
        for x in [0.1, 0.5, 1.3, 1.99] {
            let e = field.element(x).unwrap();
            assert!(
                (field.curvature_in(e, x) - 6.0 * x).abs() < 1e-10,
                "f'' at {x}"
            );
            assert!((field.third_in(e) - 6.0).abs() < 1e-10, "f''' at {x}");
        }
        assert_eq!(field.side_element(0.7, false), Some(0));
        assert_eq!(field.side_element(0.7, true), Some(1));
        assert_eq!(field.side_element(2.0, true), None);
        assert_eq!(field.side_element(0.0, false), None);
        assert!(field.breaks().iter().all(|b| b.at != 0.7));
    }

    #[test]
    fn mesh_puts_nodes_on_supports_and_extra_points() {
        let beam = Beam {
            spans: vec![
                crate::dynamics::Span {
                    length: 10.0,
                    ei: 1.0,
                    mass: 1.0,
                },
                crate::dynamics::Span {
                    length: 5.0,
                    ei: 2.0,
                    mass: 1.0,
                },
            ],
        };
        let mesh = Mesh::new(&beam, &[2, 1], &[3.0, 12.0]);
        assert_eq!(mesh.nodes, vec![0.0, 3.0, 5.0, 10.0, 12.0, 15.0]);
        assert_eq!(mesh.supported, vec![0, 3, 5]);
        assert_eq!(mesh.ei, vec![1.0, 1.0, 1.0, 2.0, 2.0]);
    }
}
