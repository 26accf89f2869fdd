//! SIMD: what the generated bodies run on. Lanes of configurations ([`lanes`]) behind
//! the scalar trait of a generated body ([`Real`](lanes::Real)), sine, cosine and atan2
//! of many angles at once ([`trig`]), and batches of configurations through the
//! generated bodies ([`batch`]).

pub mod batch;
pub mod lanes;
mod real;
pub mod trig;
