//! Expansion time and operation counts of the robots in `robots/`, printed (no timed
//! assertions): `cargo test -p denavit-codegen --test timing -- --nocapture --ignored`.

use std::path::Path;
use std::time::Instant;

use denavit_codegen::{dynamics, emit, generate, ik, kinematics, op_counts};
use denavit_runtime::DhTable;
use proc_macro2::{Ident, Span};

const ROBOTS: [&str; 6] = ["scara", "puma560", "ur5", "stanford", "panda", "iiwa7"];

fn robot(name: &str) -> DhTable {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../robots").join(format!("{name}.toml"));
    DhTable::from_path(&path).unwrap()
}

#[test]
#[ignore = "prints figures"]
fn print_times_and_counts() {
    for name in ROBOTS {
        let t = robot(name);
        let start = Instant::now();
        let _ = kinematics::model(&t);
        let kin = start.elapsed();
        let start = Instant::now();
        let _ = dynamics::model(&t);
        let dyn_ = start.elapsed();
        // What closed-form IK adds: its model, its self-check (8 poses, as `generate`
        // runs it) and its emission.
        let start = Instant::now();
        let model = kinematics::model(&t);
        if let Ok(m) = ik::model(&t) {
            ik::check(&t, &m, 8).unwrap();
            let _ = emit::ik_impl(&m, &model, &Ident::new("Robot", Span::call_site()));
        }
        if name == "iiwa7" {
            // `ik_free = "A3"`: the same for `ik_all_free`.
            let m = ik::model_free(&t, 2).unwrap();
            ik::check_free(&t, &m, 8).unwrap();
            let _ = emit::ik_impl(&m, &model, &Ident::new("Robot", Span::call_site()));
        }
        let ik_time = start.elapsed();
        let start = Instant::now();
        generate(&t, &Ident::new("Robot", Span::call_site())).unwrap();
        let all = start.elapsed();
        eprintln!("{name}: kinematics model {kin:?}, dynamics model {dyn_:?}, closed-form IK {ik_time:?}, generate (with self-check) {all:?}");
        for (f, c) in op_counts(&t).unwrap() {
            eprintln!("  {f:>16}: add {:>5} mul {:>5} neg {:>4} div {:>2} sin_cos {:>2}", c.add, c.mul, c.neg, c.div, c.sin_cos);
        }
    }
}
