//! Nothing but tests: `golden.rs` (the expansion pinned as files in the repository's
//! `tests/golden/`) and `ui.rs` (the compile errors of `ui/`).
