//! Writes `$OUT_DIR/floors.rs`, the two `sin_cos` floors of the generated `fk` and
//! `jacobian` of each benchmarked robot (see `floor.rs`), for
//! `benches/generated.rs` to `include!`: `fn <robot>_fk_libm_floor<T>(q) -> T`,
//! `fn <robot>_fk_sin_cos_all_floor<T>(q) -> T`, ….

use std::path::Path;

#[path = "floor.rs"]
mod floor;

use floor::{sin_cos_all_floor, sin_cos_floor};
use denavit_runtime::DhTable;
use proc_macro2::{Ident, Span, TokenStream};

/// The robots of `benches/generated.rs`, by file stem in `robots/`.
const ROBOTS: [&str; 6] = ["scara", "puma560", "ur5", "panda", "iiwa7", "stanford"];
/// A floor's writer (`floor.rs`).
type Floor = fn(&DhTable, &str, &Ident) -> Option<TokenStream>;
/// The generated functions that have a floor.
const FUNCTIONS: [&str; 2] = ["fk", "jacobian"];

fn main() {
    let manifest = std::env::var("CARGO_MANIFEST_DIR").unwrap_or_else(|e| panic!("CARGO_MANIFEST_DIR: {e}"));
    let out = std::env::var("OUT_DIR").unwrap_or_else(|e| panic!("OUT_DIR: {e}"));
    println!("cargo:rerun-if-changed=build.rs");
    let mut floors = TokenStream::new();
    for robot in ROBOTS {
        let path = Path::new(&manifest).join("../robots").join(format!("{robot}.toml"));
        println!("cargo:rerun-if-changed={}", path.display());
        let table = DhTable::from_path(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        for function in FUNCTIONS {
            for (kind, floor) in [("libm", sin_cos_floor as Floor), ("sin_cos_all", sin_cos_all_floor)] {
                let name = Ident::new(&format!("{robot}_{function}_{kind}_floor"), Span::call_site());
                floors.extend(floor(&table, function, &name).unwrap_or_else(|| panic!("no floor of `{function}`")));
            }
        }
    }
    let file = Path::new(&out).join("floors.rs");
    std::fs::write(&file, floors.to_string()).unwrap_or_else(|e| panic!("{}: {e}", file.display()));
}
