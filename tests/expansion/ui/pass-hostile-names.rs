// The generated functions write short names (`convert`, `Matrix4`, `sin_cos_all`, `sin_cos_padded`, …)
// imported by `use` items inside their bodies. Items of those names beside the robot,
// a type `T` beside the generic parameter, and robots named like them, neither break the expansion nor draw a warning
// (`deny(warnings)`: no unused import, no ambiguity), and the robots still compute.
#![deny(warnings)]
#![allow(dead_code)]

use denavit::closed_form::ClosedFormIk;
use denavit::prelude::*;

fn convert() {}
fn sin_cos_all() {}
fn sin_cos_padded() {}
fn atan2_or_zero() {}
fn atan2_or_zero_all() {}
fn is_rigid() {}
fn many() {}
fn truncated() {}
fn pivot_is_positive() {}
struct Matrix4;
struct SVector;
struct T;
struct DhTable;
struct DhChain;
struct SMatrix;
struct Vector3;
struct Acceptance;
struct JointKind;
struct Convention;
struct Inertial;
struct Transform;
struct DynamicsError;
mod nalgebra {}
mod denavit_runtime {}
mod trig {}
mod closed_form {}

/// The PUMA 560 with its dynamics and closed-form IK, named like an imported type.
#[robot(file = "robots/puma560.toml", ik = "closed_form")]
struct Joint;

/// A planar 2R arm with closed-form IK, named like another.
#[robot(ik = "closed_form", revolute(q1, 0, 1m, 0), revolute(q2, 0, 0.8m, 0))]
struct IkSolutions;

/// And one named like the chain's row type.
#[robot(revolute(q1, 0.3m, 0.2m, 90deg), prismatic(0, q2, 0, 0), revolute(q3, 0, 0.1m, 0))]
struct ChainJoint;

fn main() {
    let q = denavit::prelude::SVector::<f64, 6>::new(0.1, 0.2, -0.3, 0.4, 0.5, 0.6);
    assert!(Joint.ik_all(&Joint.fk(&q)).iter().any(|s| (s - q).amax() < 1e-9));
    assert!(Joint.mass_matrix(&q)[(0, 0)] > 0.0);
    let q = denavit::prelude::SVector::<f32, 2>::new(0.3, 1.2);
    assert_eq!(IkSolutions.ik_all(&IkSolutions.fk(&q)).len(), 2);
    let q = denavit::prelude::SVector::<f64, 3>::new(0.3, 0.1, -0.2);
    let chain: denavit::prelude::DhChain<f64, 3> = ChainJoint::chain();
    assert!((ChainJoint.fk(&q) - chain.fk(&q)).amax() < 1e-12);
    assert_eq!(ChainJoint::table().joints.len(), 3);
}
