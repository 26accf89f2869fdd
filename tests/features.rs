//! `docs/features.md` names, for each formula of the lecture, the function of the
//! runtime and of the generator that computes it: each named `fn` (or `struct`) exists in
//! the file the table gives.

use std::path::Path;

#[test]
fn every_function_the_names_table_gives_exists_in_its_file() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let doc = std::fs::read_to_string(root.join("docs/features.md")).unwrap();
    let table = doc.split("<!-- names:begin -->").nth(1).and_then(|t| t.split("<!-- names:end -->").next()).expect("names markers");
    let mut checked = 0;
    for cell in table.split('`').skip(1).step_by(2) {
        let Some((file, name)) = cell.split_once(": ") else { continue };
        let text = std::fs::read_to_string(root.join(file)).unwrap_or_else(|e| panic!("{file}: {e}"));
        let defined = [format!("fn {name}("), format!("fn {name}<"), format!("struct {name}<"), format!("struct {name} ")];
        assert!(defined.iter().any(|d| text.contains(d.as_str())), "docs/features.md names `{name}` in {file}, which does not define it");
        checked += 1;
    }
    assert_eq!(checked, 28, "two per quantity");
}
