//! The cable under a moving load: inputs ([`conductor`], [`case`]), the models
//! ([`two_spring`], [`beam`], [`taut_string`] over [`modal`], [`lumped`]), one response API
//! for all of them ([`response`]), and comparisons between them ([`compare`], [`study`]).

pub mod beam;
pub mod case;
pub mod compare;
pub mod conductor;
pub mod lumped;
pub mod modal;
pub mod response;
pub mod study;
pub mod taut_string;
pub mod two_spring;
