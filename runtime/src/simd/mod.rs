//! SIMD: what the generated bodies run on. Sine, cosine and atan2 of many angles at
//! once ([`trig`], on nothing else of the crate), the scalar trait of a generated body
//! ([`Real`](lanes::Real), `real.rs`, on [`trig::SinCos`]), lanes of configurations
//! that are one ([`lanes`]), and batches of configurations through the generated
//! bodies ([`batch`], on the lanes).

pub mod batch;
pub mod lanes;
mod real;
pub mod trig;
