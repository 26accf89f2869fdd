//! Nothing but tests: `golden.rs` (the expansion pinned as files in the repository's
//! `tests/golden/`), `ui.rs` (the compile errors of `ui/`) and `urdf.rs` (the URDF
//! form's tables against `denavit urdf`'s).
