//! The inputs of the Pinocchio comparison (`benches/pinocchio/run.sh`): for each robot
//! named on the command line, its DH table (standard convention, SI units) and the
//! benchmarks' cycle of 1024 states (q within the limits, q̇, q̈ and τ as
//! `support/timing.rs` draws them), each with the runtime twin's K(q), J(q), D(q), τ
//! C(q, q̇) q̇, q̈ and the derivatives (∂τ/∂q, ∂τ/∂q̇, ∂q̈/∂q, ∂q̈/∂q̇, D⁻¹), which the C++
//! side checks its model against before timing.
//!
//!     cargo run --release -p denavit-benches --example pinocchio_inputs -- OUT_DIR puma560 iiwa7

#[path = "../support/cycle.rs"]
#[allow(dead_code)]
mod cycle;
#[path = "../support/timing.rs"]
#[allow(dead_code)]
mod timing;

use std::fmt::Write as _;
use std::path::Path;

use denavit::nalgebra::Matrix4;
use denavit::transform::transform_matrix;
use denavit::{with_dof, Convention, DhChain, DhTable, Dynamics, DynamicsDerivatives, JointKind, Kinematics};

/// Space-separated numbers.
fn numbers<'a>(xs: impl IntoIterator<Item = &'a f64>) -> String {
    xs.into_iter().map(|x| format!("{x:e}")).collect::<Vec<_>>().join(" ")
}

/// A 4×4 row-major.
fn rows(m: &Matrix4<f64>) -> String {
    numbers(m.transpose().as_slice())
}

/// The table as the C++ side reads it: `dof N`, `gravity`, `base` and `tool` (4×4, row
/// major), one `joint` line per row (R or P, θ, d, a, α, mass, com, inertia
/// [ixx iyy izz ixy ixz iyz]).
fn header(table: &DhTable) -> Result<String, String> {
    if table.convention != Convention::Standard {
        return Err(format!("{}: the comparison takes standard DH tables", table.name));
    }
    let mut s = format!("dof {}\ngravity {}\n", table.dof(), numbers(&table.gravity));
    let frame = |t: &Option<denavit::Transform>| t.as_ref().map_or_else(Matrix4::identity, transform_matrix::<f64>);
    writeln!(s, "base {}\ntool {}", rows(&frame(&table.base)), rows(&frame(&table.tool))).ok();
    for j in &table.joints {
        let i = j.inertial.as_ref().ok_or(format!("{}: a link without inertial parameters", table.name))?;
        let kind = if j.kind == JointKind::Revolute { "R" } else { "P" };
        let m = &i.inertia;
        let inertia = [m[(0, 0)], m[(1, 1)], m[(2, 2)], m[(0, 1)], m[(0, 2)], m[(1, 2)]];
        writeln!(s, "joint {kind} {} {} {}", numbers(&[j.theta, j.d, j.a, j.alpha, i.mass]), numbers(i.com.as_slice()), numbers(&inertia)).ok();
    }
    Ok(s)
}

/// `states 1024`, then per state one line: q, q̇, q̈, τ_fd (the τ of the forward-dynamics
/// benchmark), then the runtime's K (row major), J (column major), D (column major),
/// τ = ID(q, q̇, q̈), C q̇, q̈ = FD(q, q̇, τ_fd), and (column major) ∂τ/∂q, ∂τ/∂q̇ at
/// (q, q̇, q̈), ∂q̈/∂q, ∂q̈/∂q̇ and D⁻¹ at (q, q̇, τ_fd).
fn states<const N: usize>(table: &DhTable) -> Result<String, String> {
    let chain = DhChain::<f64, N>::from_table(table).map_err(|e| e.to_string())?;
    let xs = timing::Inputs::cycle(table, &chain);
    let mut s = format!("states {}\n", xs.len());
    for x in &xs {
        let cqd = chain.coriolis(&x.q, &x.qd) * x.qd;
        let fd = chain.forward_dynamics(&x.q, &x.qd, &x.tau);
        let (dtau_dq, dtau_dqd) = chain.inverse_dynamics_derivatives(&x.q, &x.qd, &x.qdd);
        let (dqdd_dq, dqdd_dqd, minv) = chain.forward_dynamics_derivatives(&x.q, &x.qd, &x.tau);
        let parts = [
            numbers(x.q.as_slice()),
            numbers(x.qd.as_slice()),
            numbers(x.qdd.as_slice()),
            numbers(x.tau.as_slice()),
            rows(&chain.fk(&x.q)),
            numbers(chain.jacobian(&x.q).as_slice()),
            numbers(chain.mass_matrix(&x.q).as_slice()),
            numbers(chain.inverse_dynamics(&x.q, &x.qd, &x.qdd).as_slice()),
            numbers(cqd.as_slice()),
            numbers(fd.as_slice()),
            numbers(dtau_dq.as_slice()),
            numbers(dtau_dqd.as_slice()),
            numbers(dqdd_dq.as_slice()),
            numbers(dqdd_dqd.as_slice()),
            numbers(minv.as_slice()),
        ];
        writeln!(s, "{}", parts.join(" ")).ok();
    }
    Ok(s)
}

fn main() -> Result<(), String> {
    let mut args = std::env::args().skip(1);
    let out = args.next().ok_or("usage: pinocchio_inputs OUT_DIR ROBOT…")?;
    std::fs::create_dir_all(&out).map_err(|e| e.to_string())?;
    for robot in args {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../robots").join(format!("{robot}.toml"));
        let table = DhTable::from_path(&path).map_err(|e| e.to_string())?;
        let body = with_dof!(table.dof(), states(&table), Err(format!("{robot}: no const N for {} joints", table.dof())))?;
        let text = header(&table)? + &body;
        std::fs::write(Path::new(&out).join(format!("{robot}.txt")), text).map_err(|e| e.to_string())?;
    }
    Ok(())
}
