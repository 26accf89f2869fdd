//! Generated items as text: prettyplease's formatting with a `// …` comment where each
//! section of a body starts (`denavit expand`, `#[robot(listing = true)]`).

use crate::emit::Section;

/// Generated items as text: formatted with prettyplease, a `// …` line where each of
/// `sections` starts. The text of `denavit expand` and of `#[robot(listing = true)]`.
///
/// # Errors
/// The parse error, as text, when `tokens` are not Rust items (a bug of the generator).
pub(crate) fn formatted(tokens: proc_macro2::TokenStream, sections: &[Section]) -> Result<String, String> {
    let file: syn::File = syn::parse2(tokens).map_err(|e| e.to_string())?;
    Ok(commented(&prettyplease::unparse(&file), sections))
}

/// The formatted source with `// label` before the first statement of each section,
/// indented as that statement; a section applies inside its function only.
pub(crate) fn commented(text: &str, sections: &[Section]) -> String {
    let mut out = String::with_capacity(text.len() + 64 * sections.len());
    let mut pending: Vec<&Section> = Vec::new();
    for line in text.lines() {
        let code = line.trim_start();
        if let Some(name) = code.strip_prefix("fn ").and_then(|r| r.split(['(', '<']).next()) {
            pending = sections.iter().filter(|s| s.function == name).collect();
        }
        if code.starts_with("let ") {
            if let Some(i) = pending.iter().position(|s| code.contains(s.binding.as_str())) {
                let indent = &line[..line.len() - code.len()];
                out.push_str(&format!("{indent}// {}\n", pending.remove(i).label));
            }
        }
        out.push_str(line);
        out.push('\n');
    }
    out
}
