//! The generator's tuning constants in one place, each with its documented default.

/// The tuning constants of the generator: the cost model's weights, the simplifier's
/// budgets, the snapping tolerance and the expansion-time self-check.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Settings {
    /// How many additions or multiplications one `sin_cos` call is worth in the cost
    /// model ([`crate::expr::Cost`]): a libm sin_cos is a few dozen flops. Default 16.
    pub sin_cos_ops: usize,
    /// How many monomials of the canonical polynomial form per addition of the
    /// recursive form the dynamics may have and still be lowered: a lowered polynomial
    /// needs about one addition per monomial, less what sharing between entries wins
    /// back (up to 4× on the arms of `robots/`). Default 6.
    pub terms_per_add: usize,
    /// Polynomials with more monomials than this are not searched for angle sums (the
    /// search is quadratic). Default 256.
    pub contract_max: usize,
    /// Within this distance a constant is snapped to 0 or ±1 and an angle to a multiple
    /// of π/2, so that a twist of ±90° folds exactly. Default 1e-15.
    pub snap: f64,
    /// How many pseudo-random configurations the expansion-time self-check tries.
    /// Default 8.
    pub self_check_configs: usize,
    /// The tolerance of the expansion-time self-check, relative to 1 + |runtime value|.
    /// Default 1e-9.
    pub self_check_tolerance: f64,
    /// How many seeded configurations `#[robot(urdf = …)]` multiplies the URDF out at,
    /// against the K(q) of the table read from it. Default 256.
    pub urdf_check_configs: usize,
    /// The largest difference allowed there (the entries of K(q), translations relative
    /// to the chain's size); beyond it the attribute is an error. Default 1e-9.
    pub urdf_check_tolerance: f64,
}

impl Settings {
    /// The defaults, which every generated robot uses.
    pub const DEFAULT: Self = Self {
        sin_cos_ops: 16,
        terms_per_add: 6,
        contract_max: 256,
        snap: 1e-15,
        self_check_configs: 8,
        self_check_tolerance: 1e-9,
        urdf_check_configs: 256,
        urdf_check_tolerance: 1e-9,
    };
}

impl Default for Settings {
    fn default() -> Self {
        Self::DEFAULT
    }
}
