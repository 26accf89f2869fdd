//! The simplifier, read as algebra: each case parses an s-expression, simplifies it,
//! and compares the printed result; a failure prints the rules that fired.

use denavit_codegen::expr::{Dag, Var};

fn assert_simplifies(input: &str, want: &str) {
    let mut dag = Dag::new();
    let id = dag.parse(input).unwrap();
    let got = dag.simplify(id);
    let printed = dag.print(got);
    assert_eq!(printed, want, "{input} simplified to {printed}, not {want}; rules fired: {:?}", dag.fired());
    // And the value is unchanged (an independent numeric check).
    let vars = |v: Var| match v {
        Var::Q(i) => 0.3 + 0.7 * f64::from(i),
        _ => 1.3,
    };
    let (a, b) = (dag.eval(id, &vars), dag.eval(got, &vars));
    assert!((a - b).abs() < 1e-12 * (1.0 + a.abs()), "{input}: {a} vs {b}");
}

fn assert_builds(input: &str, want: &str) {
    let mut dag = Dag::new();
    let id = dag.parse(input).unwrap();
    assert_eq!(dag.print(id), want, "rules fired: {:?}", dag.fired());
}

#[test]
fn pythagoras() {
    assert_simplifies("(+ (* (sin q1) (sin q1)) (* (cos q1) (cos q1)))", "1");
}

#[test]
fn pythagoras_inside_a_sum_leaves_the_rest() {
    assert_simplifies("(+ (* 0.5 (sin q2) (sin q2)) (* 0.5 (cos q2) (cos q2)) q1)", "(+ 0.5 q1)");
}

#[test]
fn like_terms_collect_and_cancel() {
    assert_simplifies("(- (+ (* 2 q1) q2) (+ q1 q1))", "q2");
}

#[test]
fn common_factor_is_pulled_out() {
    assert_simplifies("(+ (* (cos q1) (cos q2)) (* (cos q1) (sin q2)))", "(* (cos q1) (+ (cos q2) (sin q2)))");
}

#[test]
fn parallel_link_position_stays_as_is() {
    // a1·c1 + a2·c12 has no common factor.
    assert_simplifies("(+ (* 0.125 (cos q1)) (* 0.225 (cos (+ q1 q2))))", "(+ (* 0.125 (cos q1)) (* 0.225 (cos (+ q1 q2))))");
}

#[test]
fn twist_of_a_quarter_turn_is_exact() {
    assert_builds("(sin 1.5707963267948966)", "1");
    assert_builds("(cos 1.5707963267948966)", "0");
    assert_builds("(cos 3.141592653589793)", "-1");
    assert_builds("(sin -1.5707963267948966)", "-1");
}

#[test]
fn joint_offset_of_a_quarter_turn_swaps_sin_and_cos() {
    assert_builds("(sin (+ q2 -1.5707963267948966))", "(- (cos q2))");
    assert_builds("(cos (+ q2 1.5707963267948966))", "(- (sin q2))");
}

#[test]
fn joint_offset_of_an_eighth_turn_stays_and_ends() {
    // ±π/4 exactly: no quarter turn to take out (this once recursed until the stack ran out).
    assert_builds("(sin (+ q7 -0.7853981633974483))", "(sin (+ q7 -0.7853981633974483))");
    assert_builds("(cos (+ q7 0.7853981633974483))", "(cos (+ q7 0.7853981633974483))");
    // 5π/4 = π + π/4: sin(x + 5π/4) = −sin(x + π/4).
    assert_builds("(sin (+ q7 3.9269908169872414))", "(- (sin (+ q7 0.7853981633974483)))");
}

#[test]
fn one_zero_and_minus_one_fold() {
    assert_builds("(+ (* 1 q1) (* 0 q2) 0)", "q1");
    assert_builds("(* -1 q1)", "(- q1)");
    assert_builds("(+ q2 (* -1 q1))", "(- q2 q1)");
    assert_builds("(- (- q1))", "q1");
}

/// `a` and `b`, built in that order, are one node.
fn assert_one_node(a: &str, b: &str) {
    let mut dag = Dag::new();
    let (x, y) = (dag.parse(a).unwrap(), dag.parse(b).unwrap());
    assert_eq!(x, y, "{a} and {b}: rules fired: {:?}", dag.fired());
}

#[test]
fn equal_subexpressions_are_one_node() {
    assert_one_node("(* (cos q1) (+ q2 q3))", "(* (+ q3 q2) (cos q1))");
}

#[test]
fn print_and_parse_round_trip() {
    let mut dag = Dag::new();
    let text = "(- (* 0.5 (sin q1) (cos (+ q1 q2))) (/ qd1 (sqrt p1)))";
    let id = dag.parse(text).unwrap();
    let printed = dag.print(id);
    let again = dag.parse(&printed).unwrap();
    let vars = |_: Var| 0.7;
    assert!((dag.eval(id, &vars) - dag.eval(again, &vars)).abs() < 1e-15);
}

#[test]
fn bad_input_is_an_error() {
    let mut dag = Dag::new();
    assert!(dag.parse("(+ q1").is_err());
    assert!(dag.parse("(sin q1 q2)").is_err());
    assert!(dag.parse("(frob q1)").is_err());
    assert!(dag.parse("q1 q2").is_err());
}

#[test]
fn a_term_added_and_taken_away_cancels() {
    assert_builds("(+ q1 (- q2 q1))", "q2");
    assert_builds("(- (+ q1 q2) q2)", "q1");
    assert_builds("(- q1 (+ q1 q2))", "(- q2)");
    assert_builds("(- q1 (- q1 q2))", "q2");
    assert_builds("(- (- q1 q2) q1)", "(- q2)");
}

#[test]
fn squares_of_a_vector_turned_by_an_angle_sum_to_its_square() {
    // (z s)² + (z c)² = z², the squared norm of (z s, z c): Newton–Euler's ω_x² + ω_y²
    // after a quarter-turn twist.
    assert_builds("(+ (* (* (sin q1) qd1) (* (sin q1) qd1)) (* (* (cos q1) qd1) (* (cos q1) qd1)))", "(* qd1 qd1)");
    assert_builds("(+ (* (cos q2) (cos q2)) (* (sin q2) (sin q2)))", "1");
}

#[test]
fn a_product_with_the_opposite_constant_is_a_negation() {
    let mut dag = Dag::new();
    let a = dag.parse("(* -0.25 q1)").unwrap();
    let b = dag.parse("(* 0.25 q1)").unwrap();
    assert_eq!(dag.node(b), denavit_codegen::expr::Node::Neg(a), "rules fired: {:?}", dag.fired());
    assert!(dag.fired().contains(&"mul-is-neg-of-opposite-constant"));
}

#[test]
fn a_scaled_product_regrouped_is_the_same_node() {
    assert_one_node("(* (sin q6) (* 0.5 (cos q6)))", "(* (cos q6) (* 0.5 (sin q6)))");
}

#[test]
fn constants_meet_on_either_side_of_a_product() {
    // q1 comes before the constant 5, so 5 is the second child of q1·5.
    assert_builds("(* 2 (* q1 5))", "(* q1 10)");
}

fn simplified(inputs: &[&str]) -> (Dag, Vec<denavit_codegen::expr::Id>) {
    let mut dag = Dag::new();
    let ids: Vec<_> = inputs.iter().map(|s| dag.parse(s).unwrap()).collect();
    let out = dag.simplify_all(&ids);
    let vars = |v: Var| match v {
        Var::Q(i) => 0.3 + 0.7 * f64::from(i),
        _ => 1.3,
    };
    for (a, b) in ids.iter().zip(&out) {
        let (x, y) = (dag.eval(*a, &vars), dag.eval(*b, &vars));
        assert!((x - y).abs() < 1e-12 * (1.0 + x.abs()), "{x} vs {y}");
    }
    (dag, out)
}

#[test]
fn one_minus_a_cosine_squared_is_the_sine_squared_at_hand() {
    // 0.5 q1 (1 − c2²) + s2 q3: s2 is computed anyway, so s2·s2 saves the subtraction.
    let (dag, out) = simplified(&["(+ (* 0.5 q1 (sin q2) (sin q2)) (* (sin q2) q3))"]);
    assert!(dag.fired().contains(&"sine-square"), "{:?}", dag.fired());
    assert!(!dag.print(out[0]).contains("cos"), "{}", dag.print(out[0]));
}

#[test]
fn the_sine_of_an_angle_sum_at_hand_is_built_by_angle_addition() {
    // sin(q1 + q2) from s1, c1, s2, c2 already computed: 2 mul + 1 add, not a sin_cos.
    let (dag, out) = simplified(&["(+ (* 0.3 (sin (+ q1 q2))) (* 0.2 (sin q1)) (* 0.7 (cos q2)) (* (cos q1) (sin q2) q3))"]);
    assert!(dag.fired().contains(&"angle-addition"), "{:?}", dag.fired());
    assert_eq!(dag.count(&out).sin_cos, 2, "{}", dag.print(out[0]));
}

#[test]
fn a_constant_minus_its_multiple_keeps_the_product() {
    // k − k·x, not k·(1 − x): the same cost, and k·x can be shared.
    assert_simplifies("(* 3 (- 1 (sin q1)))", "(- 3 (* 3 (sin q1)))");
}

#[test]
fn substitution_replaces_a_variable_and_folds() {
    let mut dag = Dag::new();
    let e = dag.parse("(+ (* qdd1 (sin q1)) (* qdd2 qd1))").unwrap();
    let (x, zero) = (dag.parse("(cos q2)").unwrap(), dag.parse("0").unwrap());
    let with = |v: Var| match v {
        Var::Qdd(0) => Some(x),
        Var::Qdd(1) => Some(zero),
        _ => None,
    };
    let got = dag.substitute(&[e], &with);
    assert_eq!(dag.print(got[0]), "(* (sin q1) (cos q2))");
    // A root without the variables is itself.
    let q1 = dag.parse("(sin q1)").unwrap();
    assert_eq!(dag.substitute(&[q1], &with), [q1]);
}
