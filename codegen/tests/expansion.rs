//! `expand_file`: the formatted expansion of a `robots/` file has a comment where each
//! lecture quantity starts, and angle sums named as in the lecture.

use std::path::Path;

use denavit_codegen::expand_file;

fn expansion(name: &str) -> String {
    expand_file(&Path::new(env!("CARGO_MANIFEST_DIR")).join("../robots").join(format!("{name}.toml"))).unwrap()
}

/// The body of `fn name` in the formatted text (up to the next `fn`); generic or not.
fn function<'a>(text: &'a str, name: &str) -> &'a str {
    let start = text
        .find(&format!("fn {name}("))
        .or_else(|| text.find(&format!("fn {name}<")))
        .unwrap_or_else(|| panic!("fn {name} in {text}"));
    let rest = &text[start + 3..];
    &text[start..start + 3 + rest.find("\n    fn ").unwrap_or(rest.len())]
}

/// The line after `// label` in `body`.
fn line_after<'a>(body: &'a str, label: &str) -> &'a str {
    let mut lines = body.lines().skip_while(|l| l.trim() != format!("// {label}"));
    assert!(lines.next().is_some(), "`// {label}` missing in {body}");
    lines.next().unwrap_or("").trim()
}

#[test]
fn scara_fk_comments_rotation_then_position() {
    let text = expansion("scara");
    let fk = function(&text, "fk_lanes");
    let (rot, pos) = (fk.find("// K(q): rotation").unwrap(), fk.find("// K(q): position").unwrap());
    assert!(rot < pos, "{fk}");
    // The sines and cosines of every angle come first, in one call after the angle
    // sums; then the rotation Rz(q1 + q2 + q4), then the position a₁ c₁ + a₂ c₁₂.
    let trig = fk.find("// sin and cos of the joint angles").unwrap();
    assert!(trig < rot, "{fk}");
    assert_eq!(line_after(fk, "sin and cos of the joint angles"), "let q12 = q[0] + q[1];");
    assert!(fk[trig..rot].contains("let ([s124, s1, s12, _], [c124, c1, c12, _]) = sin_cos_padded(["), "{fk}");
    assert_eq!(line_after(fk, "K(q): rotation"), "let r12 = -s124;");
    assert_eq!(line_after(fk, "K(q): position"), "let px = a1 * c1 + a2 * c12;");
    assert!(!fk.contains(".sin_cos()"), "{fk}");
}

#[test]
fn every_quantity_of_the_puma_is_marked_once_in_its_function() {
    let text = expansion("puma560");
    let marks = [
        ("frames", "⁰T_2: rotation"),
        ("frames", "⁰T_4: position"),
        ("frames", "⁰T_6: rotation"),
        ("jacobian_lanes", "J: column 1"),
        ("jacobian_lanes", "J: column 3"),
        ("mass_matrix", "D(q)"),
        ("coriolis", "Christoffel symbols c_ijk"),
        ("coriolis", "C(q, q̇): C_ij = Σ_k c_ijk q̇_k"),
        ("gravity", "G(q)"),
        ("inverse_dynamics_lanes", "τ = D q̈ + C q̇ + G, by Newton–Euler"),
        ("try_forward_dynamics", "q̈ = D⁻¹ (τ − C q̇ − G), by D = L diag(p) Lᵀ"),
        ("inverse_dynamics_derivatives", "∂τ/∂q, by differentiating the Newton–Euler τ"),
        ("inverse_dynamics_derivatives", "∂τ/∂q̇ = 2 C(q, q̇), by the Christoffel symbols"),
        ("try_mass_matrix_inverse", "D⁻¹ = Lᵀ⁻¹ diag(p)⁻¹ L⁻¹, by D = L diag(p) Lᵀ"),
        ("try_forward_dynamics_derivatives", "∂q̈/∂q = −D⁻¹ ∂τ/∂q at q̈"),
        ("try_forward_dynamics_derivatives", "∂q̈/∂q̇ = −D⁻¹ ∂τ/∂q̇ at q̈"),
    ];
    for (f, label) in marks {
        let body = function(&text, f);
        assert_eq!(body.matches(&format!("// {label}\n")).count(), 1, "`// {label}` in {f}: {body}");
        assert!(line_after(body, label).starts_with("let "), "{label}");
    }
    assert_eq!(
        text.matches("// D(q)\n").count(),
        4,
        "mass_matrix, try_forward_dynamics, try_mass_matrix_inverse and try_forward_dynamics_derivatives"
    );
    // The wrist centre is ⁰T_4's origin: ⁰T_5 and ⁰T_6 compute no position of their own.
    assert!(!text.contains("// ⁰T_6: position"));
}

#[test]
fn angle_sums_are_named_as_in_the_lecture() {
    let text = expansion("scara");
    assert!(text.contains("let q12 = q[0] + q[1];"), "{text}");
    assert!(text.contains("let ([s1, s12], [c1, c12]) = sin_cos_all(["), "{text}");
    assert!(text.contains("let q124 = q12 + q[3];"), "{text}");
}

#[test]
fn a_small_change_of_the_table_is_a_small_diff_of_the_expansion() {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("small_diff");
    std::fs::create_dir_all(&dir).unwrap();
    let source = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("../robots/scara.toml")).unwrap();
    let changed = source.replacen("a = 225.0", "a = 226.0", 1);
    assert_ne!(source, changed, "the SCARA file writes a2 as `a = 225.0`");
    let expand = |text: &str| {
        let path = dir.join("scara.toml");
        std::fs::write(&path, text).unwrap();
        expand_file(&path).unwrap()
    };
    let (before, after) = (expand(&source), expand(&changed));
    // Statement by statement the same code (the formatter may wrap a statement whose
    // constant prints longer, −7.999999999999999 for −8.0): only numbers differ (a2,
    // and the constants derived from it), and in K(q) only the line of a2.
    // (A wrapped list ends with a comma.)
    let statements = |text: &str| text.split(';').map(|s| s.split_whitespace().collect::<String>().replace(",>", ">").replace(",)", ")")).collect::<Vec<_>>();
    let (sb, sa) = (statements(&before), statements(&after));
    assert_eq!(sb.len(), sa.len(), "the same statements");
    let masked = |l: &str| l.split(|c: char| c.is_ascii_digit() || c == '.').filter(|s| !s.is_empty()).collect::<Vec<_>>().join("#");
    for (a, b) in sb.iter().zip(&sa).filter(|(a, b)| a != b) {
        assert_eq!(masked(a), masked(b), "{a}\n{b}");
    }
    let fk = |text: &str| function(text, "fk_lanes").lines().map(str::to_owned).collect::<Vec<_>>();
    let differ: Vec<(String, String)> = fk(&before).into_iter().zip(fk(&after)).filter(|(a, b)| a != b).collect();
    let a2 = "let a2: T = convert(0.22";
    assert!(differ.len() == 1 && differ[0].0.trim().starts_with(a2), "{differ:?}");
}

#[test]
fn every_generated_method_has_a_doc_comment_with_its_counts() {
    let text = expansion("puma560");
    for f in ["fk", "frames", "jacobian", "mass_matrix", "coriolis", "gravity", "inverse_dynamics", "try_forward_dynamics"] {
        let at = text.find(&format!("fn {f}(")).unwrap();
        let before: Vec<&str> = text[..at].lines().rev().skip(1).take_while(|l| l.trim_start().starts_with("///") || l.trim_start().starts_with("#[")).collect();
        let doc = before.iter().rev().map(|l| l.trim()).collect::<Vec<_>>().join("\n");
        assert!(doc.contains("/// Straight-line code:") && doc.contains("mul,"), "{f}: {doc}");
    }
    assert!(text.contains("the geometric Jacobian at the tool point in the world frame"), "{text}");
}

#[test]
fn the_scara_fk_reads_as_the_lecture() {
    let fk = function(&expansion("scara"), "fk_lanes").to_owned();
    for line in ["let px = a1 * c1 + a2 * c12;", "let py = a1 * s1 + a2 * s12;", "let pz = d1 + q[2];", "let r12 = -s124;"] {
        assert!(fk.contains(line), "{line} in {fk}");
    }
}

#[test]
fn no_name_is_bound_twice_in_a_generated_function() {
    for name in ["scara", "puma560", "stanford", "ur5", "panda", "iiwa7", "planar2r", "planar3r"] {
        // Trait methods and the inherent `pub fn`s (the IK's `__fk_cos_sin`) alike.
        let text = expansion(name).replace("\n    pub fn ", "\n    fn ");
        for f in text.split("\n    fn ").skip(1) {
            let mut names = std::collections::HashSet::new();
            for line in f.lines().map(str::trim).filter(|l| l.starts_with("let ")) {
                let pattern = line["let ".len()..].split([':', '=']).next().unwrap_or("");
                for n in pattern.split(", ").map(|n| n.trim_matches(|c| "()[] ".contains(c))).filter(|n| *n != "_") {
                    assert!(names.insert(n.trim().to_owned()), "{name}: `{n}` bound twice in fn {}", &f[..f.find('(').unwrap_or(0)]);
                }
            }
        }
    }
}

/// Each generated function imports, in `use` items at the top of its body, exactly the
/// short names it writes (a user's crate denies unused imports), and writes no
/// `::denavit::__private` path in its body but those `use`s.
#[test]
fn every_generated_function_imports_exactly_the_names_it_writes() {
    for name in ["scara", "puma560", "stanford", "ur5", "panda", "iiwa7", "planar2r", "planar3r"] {
        let text = expansion(name).replace("\n    pub fn ", "\n    fn ");
        for f in text.split("\n    fn ").skip(1) {
            let fn_name = &f[..f.find(['(', '<']).unwrap_or(0)];
            let Some(open) = f.find(" {\n") else { continue };
            let body = &f[open..f.find("\n    }\n").unwrap_or(f.len())];
            // The `use` items (one may span lines, up to its `;`), and the rest.
            let (mut imported, mut rest, mut in_use) = (String::new(), Vec::new(), false);
            for l in body.lines() {
                in_use |= l.trim_start().starts_with("use ");
                if in_use {
                    imported += l;
                    in_use = !l.trim_end().ends_with(';');
                } else {
                    rest.push(l);
                }
            }
            let names = imported.split(['{', '}', ',', ';', ' ']).filter_map(|w| w.rsplit("::").next()).filter(|w| !w.is_empty() && *w != "use");
            let code = rest.join("\n");
            assert!(!code.contains("::denavit::__private"), "{name}: a full path in the body of fn {fn_name}:\n{code}");
            for n in names {
                let used = code.split(|c: char| !c.is_alphanumeric() && c != '_').any(|w| w == n);
                assert!(used, "{name}: fn {fn_name} imports `{n}` and does not use it");
            }
        }
    }
}

/// The closed-form IK names its constants after the table's cells and what a derived one
/// is (the PUMA's a2 = d4 = 0.4318 as `a2_d4`, the elbow's ρ² as `rho_sq`), no `k1`.
#[test]
fn the_ik_names_its_constants() {
    let puma = expansion("puma560");
    let ik = function(&puma, "ik_all");
    for line in ["let a2_d4: T = convert(0.4318);", "let rho_sq: T = convert(", "let neg_d3: T = convert(-0.15005);", "let d3_sq: T = convert("] {
        assert!(ik.contains(line), "{line} in {ik}");
    }
    for name in ["scara", "puma560", "stanford", "ur5", "planar2r", "planar3r"] {
        let text = expansion(name);
        let ik = function(&text, "ik_all");
        assert!(!ik.lines().any(|l| l.trim_start().starts_with("let k") && l.contains(": T = convert(")), "{name}: {ik}");
    }
}
