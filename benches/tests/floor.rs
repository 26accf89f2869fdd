//! The `sin_cos` floors of `floor.rs` (the benchmark helper) have the generated
//! functions' angles.

#[path = "../floor.rs"]
#[allow(dead_code)]
mod floor;

use denavit_codegen::expr::Var;
use denavit_codegen::kinematics;
use denavit_runtime::DhTable;
use floor::{roots, sin_cos_all_floor, sin_cos_floor, trig_uses};
use quote::format_ident;

fn robot(name: &str) -> DhTable {
    let path = format!("{}/../robots/{name}.toml", env!("CARGO_MANIFEST_DIR"));
    DhTable::from_path(&path).unwrap()
}

/// The joint sets of the floor's angles, evaluated on the DAG: angle k at q_i = 10^i
/// is Σ 10^i over its joints (plus any constant offset).
fn angle_values(table: &DhTable, function: &str) -> Vec<f64> {
    let model = kinematics::model(table);
    let roots = roots(&model, function).unwrap();
    let values = model.dag.values(&|v| match v {
        Var::Q(i) => 10f64.powi(i32::from(i)),
        _ => f64::NAN,
    });
    trig_uses(&model.dag, &roots).iter().map(|u| values[u.angle.index()]).collect()
}

#[test]
fn the_scara_fk_floor_is_sin_cos_of_q1_q1_plus_q2_and_q1_plus_q2_plus_q4() {
    // q1 = 1, q2 = 10, q4 = 1000: the three angles of K(q) of a SCARA.
    let mut angles = angle_values(&robot("scara"), "fk");
    angles.sort_by(f64::total_cmp);
    assert_eq!(angles, [1.0, 11.0, 1011.0]);
}

#[test]
fn the_floor_has_as_many_sin_cos_as_the_generated_function() {
    for name in ["scara", "puma560", "ur5", "panda", "iiwa7", "stanford", "planar2r", "planar3r"] {
        let table = robot(name);
        let counts = denavit_codegen::op_counts(&table).unwrap();
        for function in ["fk", "frames", "jacobian"] {
            let want = counts.iter().find(|(f, _)| *f == function).unwrap().1.sin_cos;
            let ident = format_ident!("floor");
            let tokens = sin_cos_floor(&table, function, &ident).unwrap().to_string();
            assert_eq!(tokens.matches(". sin_cos ()").count(), want, "{name} {function}: {tokens}");
        }
    }
}

#[test]
fn the_floor_is_a_function_of_q_returning_t() {
    let tokens = sin_cos_floor(&robot("ur5"), "jacobian", &format_ident!("ur5_floor")).unwrap();
    let f: syn::ItemFn = syn::parse2(tokens).unwrap();
    assert_eq!(f.sig.ident, "ur5_floor");
    assert_eq!(f.sig.inputs.len(), 1);
    assert!(matches!(f.sig.output, syn::ReturnType::Type(..)));
}

#[test]
fn only_kinematics_functions_have_a_floor() {
    assert!(sin_cos_floor(&robot("scara"), "mass_matrix", &format_ident!("f")).is_none());
}

/// The element count of every `sin_cos_all([…])` (or `sin_cos_padded([…])`, the same
/// scalar call with an odd count's last angle repeated) call's array in `text`, summed:
/// its non-empty segments between commas at depth 0 (its elements index `q[i]`; a
/// trailing comma ends none).
fn sin_cos_all_lanes(text: &str) -> usize {
    let array_len = |call: &str| {
        let (mut depth, mut elements, mut segment) = (0, 0, false);
        for ch in call.chars().skip_while(|&c| c != '[').skip(1) {
            match ch {
                ']' | ')' if depth == 0 => break,
                '[' | '(' => depth += 1,
                ']' | ')' => depth -= 1,
                ',' if depth == 0 => {
                    elements += usize::from(segment);
                    segment = false;
                }
                c => segment |= !c.is_whitespace(),
            }
        }
        elements + usize::from(segment)
    };
    // Calls only, not a `use …::{sin_cos_all}`; token streams print `sin_cos_all (`.
    let text = text.replace("sin_cos_padded", "sin_cos_all").replace("sin_cos_all (", "sin_cos_all(");
    text.split("sin_cos_all(").skip(1).map(array_len).sum()
}

#[test]
fn the_sin_cos_all_floor_passes_the_generated_code_its_array() {
    for name in ["scara", "puma560", "ur5", "panda", "iiwa7", "stanford"] {
        let path = std::path::PathBuf::from(format!("{}/../robots/{name}.toml", env!("CARGO_MANIFEST_DIR")));
        for function in ["fk", "jacobian"] {
            let generated = denavit_codegen::expand_file_functions(&path, &[function.to_owned()]).unwrap();
            let floor = sin_cos_all_floor(&robot(name), function, &format_ident!("floor")).unwrap().to_string();
            let lanes = sin_cos_all_lanes(&generated);
            assert!(lanes >= 2, "{name} {function}: {generated}");
            assert_eq!(sin_cos_all_lanes(&floor), lanes, "{name} {function}: {floor}");
            assert_eq!(floor.matches("sin_cos_all").count(), 1, "{name} {function}: {floor}");
        }
    }
}
