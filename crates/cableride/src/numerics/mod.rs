//! Small numerical building blocks shared by the models.
//!
//! - [`roots`]: bracketing root finders ([`brent`], [`roots::illinois`]).
//! - [`quadrature`]: composite Gauss–Legendre quadrature ([`gauss_legendre`]).
//! - `banded` (crate-private): a banded matrix, its LU factorisation and the generalised banded eigen count.
//! - [`sdof`]: closed forms of the damped single-degree oscillator m ü + c u̇ + k u = f.

pub(crate) mod banded;
pub mod quadrature;
pub mod roots;
pub mod sdof;

pub use quadrature::gauss_legendre;
pub use roots::brent;
