//! Firmware-style use of denavit: `#![no_std]`, f32 only, no heap, its own panic
//! handler. If anything in the dependency graph pulled in std, this crate would fail to
//! build with a duplicate `panic_impl` lang item.
//!
//!     cargo build --release --manifest-path examples/firmware/Cargo.toml
#![no_std]

use denavit::closed_form::{ClosedFormIk, ClosedFormIkFree};
use denavit::nalgebra::{Matrix4, SMatrix, SVector};
use denavit::{robot, Dynamics, Kinematics};

/// The lecture's SCARA, generated from its table.
#[robot(file = "../../robots/scara.toml")]
pub struct Scara;

/// The PUMA 560 (Corke's parameters), generated from its table.
#[robot(file = "../../robots/puma560.toml")]
pub struct Puma560;

/// TheRobotStudio's SO-ARM100 (5 DoF), generated from its table: its closed-form IK is
/// the pan–pitch–roll family's.
#[robot(file = "../../robots/so100.toml")]
pub struct So100;

/// The KUKA iiwa 7 with A3 held: its closed-form IK only (`ik_free`).
#[robot(file = "../../robots/iiwa7.toml", ik_free = "A3")]
pub struct Iiwa;

/// Every closed-form solution of K(q) = `target` (column-major 4×4) of the iiwa with
/// A3 at `q3`, at most 8, written to `out` one after the other; their number.
#[no_mangle]
pub extern "C" fn iiwa_ik_all_free(target: &[f32; 16], q3: f32, out: &mut [[f32; 7]; 8]) -> u32 {
    let all = Iiwa.ik_all_free(&Matrix4::from_column_slice(target), q3);
    let mut count = 0;
    for (o, s) in out.iter_mut().zip(all.iter()) {
        store(s, o);
        count += 1;
    }
    count
}

/// Writes a column-major matrix into `out`.
fn store<const R: usize, const C: usize>(m: &SMatrix<f32, R, C>, out: &mut [f32]) {
    for (o, x) in out.iter_mut().zip(m.iter()) {
        *o = *x;
    }
}

macro_rules! exports {
    ($robot:ident, $n:literal, $fk:ident, $jac:ident, $id:ident, $ik:ident) => {
        /// Every closed-form solution of K(q) = `target` (column-major 4×4), at most 8,
        /// written to `out` one after the other; their number.
        #[no_mangle]
        pub extern "C" fn $ik(target: &[f32; 16], out: &mut [[f32; $n]; 8]) -> u32 {
            let all = $robot.ik_all(&Matrix4::from_column_slice(target));
            let mut count = 0;
            for (o, s) in out.iter_mut().zip(all.iter()) {
                store(s, o);
                count += 1;
            }
            count
        }
        /// K(q), column-major 4×4.
        #[no_mangle]
        pub extern "C" fn $fk(q: &[f32; $n], out: &mut [f32; 16]) {
            store(&$robot.fk(&SVector::from(*q)), out);
        }
        /// J(q) = [J_v; J_ω], column-major 6×N.
        #[no_mangle]
        pub extern "C" fn $jac(q: &[f32; $n], out: &mut [f32; 6 * $n]) {
            store(&$robot.jacobian(&SVector::from(*q)), out);
        }
        /// τ = D(q) q̈ + C(q, q̇) q̇ + G(q).
        #[no_mangle]
        pub extern "C" fn $id(q: &[f32; $n], qd: &[f32; $n], qdd: &[f32; $n], out: &mut [f32; $n]) {
            let (q, qd, qdd) = (SVector::from(*q), SVector::from(*qd), SVector::from(*qdd));
            store(&$robot.inverse_dynamics(&q, &qd, &qdd), out);
        }
    };
}

exports!(Scara, 4, scara_fk, scara_jacobian, scara_inverse_dynamics, scara_ik_all);
exports!(Puma560, 6, puma560_fk, puma560_jacobian, puma560_inverse_dynamics, puma560_ik_all);
exports!(So100, 5, so100_fk, so100_jacobian, so100_inverse_dynamics, so100_ik_all);

/// Y_b(q, q̇, q̈) of the PUMA 560, column-major 6 × 36: the base regressor of τ = Y_b π_b,
/// for identification on the controller (no inertial data needed).
#[no_mangle]
pub extern "C" fn puma560_base_regressor(q: &[f32; 6], qd: &[f32; 6], qdd: &[f32; 6], out: &mut [f32; 6 * Puma560::BASE_PARAMETERS]) {
    let (q, qd, qdd) = (SVector::from(*q), SVector::from(*qd), SVector::from(*qdd));
    store(&Puma560.base_regressor(&q, &qd, &qdd), out);
}

#[panic_handler]
fn panic(_: &core::panic::PanicInfo<'_>) -> ! {
    loop {}
}
