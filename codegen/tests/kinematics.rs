//! The model's DAG evaluated numerically equals `DhChain` (fk, frames, jacobian), for
//! known robots and random tables; emitted code parses and is deterministic.

mod common;

use denavit_codegen::check::{check_model, configuration};
use denavit_codegen::expr::Var;
use denavit_codegen::kinematics::model;
use denavit_codegen::{generate, op_counts, self_check, GenerateError};
use denavit_runtime::nalgebra::SVector;
use denavit_runtime::{Convention, DhChain, DhTable, Joint, JointKind, Kinematics, Transform};
use proc_macro2::{Ident, Span};
use proptest::prelude::*;

/// An explicit comparison for a robot with N = 6 at many configurations, relative 1e-12.
fn agrees_with_chain_6(table: &DhTable) {
    let m = model(table);
    let chain = DhChain::<f64, 6>::from_table(table).unwrap();
    for seed in 100..200 {
        let q = configuration(table, seed);
        let v = m.dag.values(&|var| match var {
            Var::Q(i) => q[usize::from(i)],
            _ => f64::NAN,
        });
        let qv = SVector::<f64, 6>::from_column_slice(&q);
        let (k, j) = (chain.fk(&qv), chain.jacobian(&qv));
        for e in 0..12 {
            let (got, want) = (v[m.fk[e].index()], k[(e / 4, e % 4)]);
            assert!((got - want).abs() <= 1e-12 * (1.0 + want.abs()), "fk {e}: {got} vs {want}");
        }
        for (c, col) in m.jacobian.iter().enumerate() {
            for r in 0..6 {
                let (got, want) = (v[col[r].index()], j[(r, c)]);
                assert!((got - want).abs() <= 1e-12 * (1.0 + want.abs()), "J ({r}, {c}): {got} vs {want}");
            }
        }
    }
}

#[test]
fn puma_and_ur5_agree_with_the_runtime() {
    agrees_with_chain_6(&common::puma());
    agrees_with_chain_6(&common::ur5());
}

#[test]
fn known_robots_agree_with_the_runtime_at_1e_12() {
    for t in [common::scara(), common::puma(), common::ur5(), common::panda()] {
        check_model(&t, &model(&t), 1e-12, 200).unwrap();
    }
}

#[test]
fn a_wrong_model_is_caught_by_the_self_check() {
    let mut wrong = common::puma();
    let m = model(&wrong);
    wrong.joints[1].a += 1e-3;
    let err = check_model(&wrong, &m, 1e-9, 4).unwrap_err();
    let GenerateError::SelfCheck(msg) = err else { panic!("{err:?}") };
    assert!(msg.starts_with("fk[(0, 3)] differs"), "{msg}");
}

fn ident() -> Ident {
    Ident::new("Robot", Span::call_site())
}

#[test]
fn emitted_tokens_parse_as_items() {
    for t in [common::scara(), common::puma(), common::panda()] {
        let g = generate(&t, &ident()).unwrap();
        let file: syn::File = syn::parse2(g.items.clone()).unwrap();
        let text = prettyplease::unparse(&file);
        assert!(text.contains("fn jacobian"));
        assert!(g.doc.contains("| `fk` |"));
    }
}

#[test]
fn scara_code_has_the_lecture_names() {
    let g = generate(&common::scara(), &ident()).unwrap();
    let text = g.items.to_string();
    // fk: the sines and cosines of q1, q1 + q2 and q1 + q2 + q4 in one call (the last
    // twice: an even count of lanes).
    let fk = "let ([s124 , s1 , s12 , _] , [c124 , c1 , c12 , _]) = sin_cos_padded ([q124 , q [0] , q12 , q12])";
    assert!(text.contains(fk), "{text}");
    assert!(text.contains("let q12 = q [0] + q [1] ;") && text.contains("let q124 = q12 + q [3] ;"), "{text}");
}

#[test]
fn generation_is_deterministic() {
    for t in [common::puma(), common::panda()] {
        let a = generate(&t, &ident()).unwrap().items.to_string();
        let b = generate(&t, &ident()).unwrap().items.to_string();
        assert_eq!(a, b);
    }
}

#[test]
fn an_invalid_table_is_an_error_not_a_panic() {
    let empty = DhTable::new("none", Convention::Standard);
    assert!(matches!(generate(&empty, &ident()), Err(GenerateError::Table(_))));
    assert!(op_counts(&empty).is_err());
    assert!(self_check(&empty).is_err());
}

fn twist() -> impl Strategy<Value = f64> {
    use std::f64::consts::{FRAC_PI_2, PI};
    prop_oneof![Just(0.0), Just(FRAC_PI_2), Just(-FRAC_PI_2), Just(PI), -PI..PI]
}

fn length() -> impl Strategy<Value = f64> {
    prop_oneof![Just(0.0), -1.0..1.0]
}

fn joint() -> impl Strategy<Value = Joint> {
    (any::<bool>(), twist(), length(), length(), twist()).prop_map(|(rev, th, d, a, al)| match rev {
        true => Joint::revolute(th, d, a, al),
        false => Joint::prismatic(th, d, a, al),
    })
}

fn transform() -> impl Strategy<Value = Option<Transform>> {
    let t = (length(), length(), length(), twist(), twist(), twist())
        .prop_map(|(x, y, z, r, p, w)| Transform { xyz: [x, y, z], rpy: [r, p, w] });
    prop_oneof![Just(None), t.prop_map(Some)]
}

fn table() -> impl Strategy<Value = DhTable> {
    (prop::collection::vec(joint(), 1..=8), any::<bool>(), transform(), transform()).prop_map(|(js, modified, base, tool)| {
        let conv = if modified { Convention::Modified } else { Convention::Standard };
        let mut t = DhTable::new("random", conv).with_joints(js).unwrap();
        t.base = base;
        t.tool = tool;
        t
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn random_tables_agree_with_the_runtime(t in table()) {
        prop_assert_eq!(check_model(&t, &model(&t), 1e-12, 6), Ok(()));
    }

    #[test]
    fn a_prismatic_column_is_the_axis(t in table()) {
        let m = model(&t);
        let zero = m.dag.nodes().iter().position(|n| *n == denavit_codegen::expr::Node::Const(0)).unwrap();
        for (col, j) in m.jacobian.iter().zip(&t.joints) {
            if j.kind == JointKind::Prismatic {
                prop_assert!(col[3..].iter().all(|id| id.index() == zero));
            }
        }
    }
}
