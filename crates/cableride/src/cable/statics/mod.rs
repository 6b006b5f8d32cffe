//! The cable at rest: inextensible catenary, elastic catenary, Irvine's linear theory.

pub mod catenary;
pub mod elastic;
pub mod irvine;
