//! HTML escaping: every text that comes from a file (route names and descriptions, vehicle
//! names, error messages) goes through [`escape_html`] before it reaches the page.

/// `text` with `&`, `<`, `>`, `"` and `'` replaced by character references, safe in element
/// content and in quoted attribute values.
pub fn escape_html(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for character in text.chars() {
        match character {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            other => out.push(other),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::escape_html;

    #[test]
    fn markup_in_names_becomes_text() {
        assert_eq!(
            escape_html(r#"<script>alert("x")</script> & 'y'"#),
            "&lt;script&gt;alert(&quot;x&quot;)&lt;/script&gt; &amp; &#39;y&#39;"
        );
    }

    #[test]
    fn plain_and_accented_text_is_kept() {
        let text = "Andorra la Vella to Sant Julià de Lòria (CG-1), 2408 m";
        assert_eq!(escape_html(text), text);
    }

    #[test]
    fn escaping_is_undone_by_the_five_references() {
        let text = "a<b>&c\"d'e&amp;";
        let escaped = escape_html(text);
        assert!(!escaped.contains(['<', '>', '"', '\'']));
        let undone = escaped
            .replace("&lt;", "<")
            .replace("&gt;", ">")
            .replace("&quot;", "\"")
            .replace("&#39;", "'")
            .replace("&amp;", "&");
        assert_eq!(undone, text);
    }
}
