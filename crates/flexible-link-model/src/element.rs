//! The two-node Euler–Bernoulli element: cubic Hermite shape functions and element matrices.
//!
//! Local coordinate s ∈ [0, l], ξ = s / l; element DOFs (v₁, ψ₁, v₂, ψ₂).

use nalgebra::{Matrix4, Vector4};

/// Hermite shape functions N(ξ) for an element of length `l`.
pub fn shape(xi: f64, l: f64) -> Vector4<f64> {
    let (x2, x3) = (xi * xi, xi * xi * xi);
    Vector4::new(
        1.0 - 3.0 * x2 + 2.0 * x3,
        l * (xi - 2.0 * x2 + x3),
        3.0 * x2 - 2.0 * x3,
        l * (x3 - x2),
    )
}

/// dN/ds at ξ.
pub fn slope(xi: f64, l: f64) -> Vector4<f64> {
    let x2 = xi * xi;
    Vector4::new(
        (6.0 * x2 - 6.0 * xi) / l,
        1.0 - 4.0 * xi + 3.0 * x2,
        (6.0 * xi - 6.0 * x2) / l,
        3.0 * x2 - 2.0 * xi,
    )
}

/// d²N/ds² at ξ: linear along the element, so the FE curvature is piecewise linear.
pub fn curvature(xi: f64, l: f64) -> Vector4<f64> {
    Vector4::new(
        (12.0 * xi - 6.0) / (l * l),
        (6.0 * xi - 4.0) / l,
        (6.0 - 12.0 * xi) / (l * l),
        (6.0 * xi - 2.0) / l,
    )
}

/// Element stiffness EI/l³ [12, 6l, −12, 6l; …] (docs/MODEL.md, section Finite elements).
pub fn stiffness(ei: f64, l: f64) -> Matrix4<f64> {
    let l2 = l * l;
    Matrix4::new(
        12.0,
        6.0 * l,
        -12.0,
        6.0 * l,
        6.0 * l,
        4.0 * l2,
        -6.0 * l,
        2.0 * l2,
        -12.0,
        -6.0 * l,
        12.0,
        -6.0 * l,
        6.0 * l,
        2.0 * l2,
        -6.0 * l,
        4.0 * l2,
    ) * (ei / (l2 * l))
}

/// Consistent mass ρSl/420 [156, 22l, 54, −13l; …] (docs/MODEL.md, section Finite elements).
pub fn mass(rho_s: f64, l: f64) -> Matrix4<f64> {
    let l2 = l * l;
    Matrix4::new(
        156.0,
        22.0 * l,
        54.0,
        -13.0 * l,
        22.0 * l,
        4.0 * l2,
        13.0 * l,
        -3.0 * l2,
        54.0,
        13.0 * l,
        156.0,
        -22.0 * l,
        -13.0 * l,
        -3.0 * l2,
        -22.0 * l,
        4.0 * l2,
    ) * (rho_s * l / 420.0)
}

/// Four-point Gauss–Legendre rule on [0, 1]: exact to degree 7, enough for every integrand here
/// (x·N is quartic, P(x)·N′ᵀN′ of degree 6).
pub const GAUSS_4: [(f64, f64); 4] = [
    (0.069_431_844_202_973_71, 0.173_927_422_568_726_93),
    (0.330_009_478_207_571_87, 0.326_072_577_431_273_07),
    (0.669_990_521_792_428_1, 0.326_072_577_431_273_07),
    (0.930_568_155_797_026_3, 0.173_927_422_568_726_93),
];

/// Rotation load ∫ ρS x Nᵀ ds of an element starting at `x_start` (x from the motor axis).
pub fn rotation_load(rho_s: f64, x_start: f64, l: f64) -> Vector4<f64> {
    GAUSS_4.iter().fold(Vector4::zeros(), |acc, &(xi, w)| {
        acc + shape(xi, l) * (rho_s * (x_start + xi * l) * w * l)
    })
}

/// Geometric stiffness per unit θ̇²: ∫ P(x) N′ᵀN′ ds, with the centrifugal tension
/// P(x) = ρS (x_end² − x²)/2 + `tension_end` inside the element.
pub fn geometric_stiffness(rho_s: f64, x_start: f64, l: f64, tension_end: f64) -> Matrix4<f64> {
    let x_end = x_start + l;
    GAUSS_4.iter().fold(Matrix4::zeros(), |acc, &(xi, w)| {
        let x = x_start + xi * l;
        let p = 0.5 * rho_s * (x_end * x_end - x * x) + tension_end;
        let d = slope(xi, l);
        acc + d * d.transpose() * (p * w * l)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The closed-form matrices (docs/MODEL.md, section Finite elements) against quadrature of
    /// the shape functions.
    #[test]
    fn closed_forms_match_quadrature_of_shape_functions() {
        let (l, ei, rho_s) = (0.07, 0.193, 0.05226);
        let mut k = Matrix4::zeros();
        let mut m = Matrix4::zeros();
        for &(xi, w) in &GAUSS_4 {
            let b = curvature(xi, l);
            let n = shape(xi, l);
            k += b * b.transpose() * (ei * w * l);
            m += n * n.transpose() * (rho_s * w * l);
        }
        assert!((k - stiffness(ei, l)).norm() < 1e-12 * k.norm());
        assert!((m - mass(rho_s, l)).norm() < 1e-12 * m.norm());
    }

    #[test]
    fn shape_functions_interpolate_nodal_values() {
        let l = 0.3;
        assert_eq!(shape(0.0, l), Vector4::new(1.0, 0.0, 0.0, 0.0));
        assert_eq!(shape(1.0, l), Vector4::new(0.0, 0.0, 1.0, 0.0));
        assert!((slope(0.0, l) - Vector4::new(0.0, 1.0, 0.0, 0.0)).norm() < 1e-15);
        assert!((slope(1.0, l) - Vector4::new(0.0, 0.0, 0.0, 1.0)).norm() < 1e-15);
        // A rigid rotation v = s has zero curvature.
        let rigid = Vector4::new(0.0, 1.0, l, 1.0);
        assert!(curvature(0.37, l).dot(&rigid).abs() < 1e-12);
    }

    /// ∫ ρS x N ds reproduces the first moment of the element's mass for a rigid translation
    /// (N₁ + N₃ = 1): ρS (x_b² − x_a²)/2.
    #[test]
    fn rotation_load_sums_to_first_moment() {
        let (rho_s, a, l) = (2.0, 0.1, 0.25);
        let f = rotation_load(rho_s, a, l);
        let b = a + l;
        assert!((f[0] + f[2] - rho_s * (b * b - a * a) / 2.0).abs() < 1e-15);
    }
}
