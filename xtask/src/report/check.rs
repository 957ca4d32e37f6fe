//! `xtask report --check`: the committed document against a fresh render, piece by piece — words
//! and numbers as printed — so that a difference is reported as the number or sentence it is.
//!
//! Exact, because the document is the same on every x86-64 CPU: its numbers come from our code on
//! rustfft's scalar kernels (built without its run-time SIMD dispatch) and on glibc's baseline
//! libm kernels (the report re-runs itself with them: `BASELINE_LIBM`). On FMA builds of libm, 60 s
//! of switching control laws were measured to move published digits (m9 2.81 against 2.83 g), so
//! no tolerance of a last digit would make the check CPU-proof without that.

/// One piece of a document: text, or a number as printed.
#[derive(Debug, PartialEq)]
enum Token<'a> {
    Text(&'a str),
    Number(&'a str),
}

fn is_sign(c: char) -> bool {
    matches!(c, '−' | '-' | '+')
}

/// Where the number starting at byte `i` ends, if one starts there: an optional sign (not after
/// a letter, digit or point, so `m1–m6` and `x-y` stay text), digits, and decimals after a point.
fn number_end(s: &str, i: usize) -> Option<usize> {
    let rest = &s[i..];
    let mut chars = rest.char_indices().peekable();
    let (_, first) = *chars.peek()?;
    let mut end = 0;
    if is_sign(first) {
        let after_word =
            s[..i].chars().next_back().is_some_and(|p| p.is_alphanumeric() || p == '.');
        chars.next();
        match chars.peek() {
            Some((_, d)) if d.is_ascii_digit() && !after_word => {}
            _ => return None,
        }
    } else if !first.is_ascii_digit() {
        return None;
    }
    let mut seen_point = false;
    while let Some(&(k, c)) = chars.peek() {
        if c.is_ascii_digit() {
            end = k + 1;
        } else if c == '.' && !seen_point {
            // A point counts only with a digit after it ("5." ends a sentence).
            if !rest[k + 1..].starts_with(|d: char| d.is_ascii_digit()) {
                break;
            }
            seen_point = true;
        } else {
            break;
        }
        chars.next();
    }
    Some(i + end)
}

fn tokens(s: &str) -> Vec<Token<'_>> {
    let mut out = Vec::new();
    let (mut text_start, mut i) = (0, 0);
    while i < s.len() {
        match number_end(s, i) {
            Some(end) => {
                if text_start < i {
                    out.push(Token::Text(&s[text_start..i]));
                }
                out.push(Token::Number(&s[i..end]));
                (text_start, i) = (end, end);
            }
            None => i += s[i..].chars().next().map_or(1, char::len_utf8),
        }
    }
    if text_start < s.len() {
        out.push(Token::Text(&s[text_start..]));
    }
    out
}

/// The first piece where `old` (the committed document) differs from `new` (the fresh render):
/// its line in `old` and what differs.
pub fn first_difference<'a>(old: &'a str, new: &'a str) -> Option<(usize, String)> {
    let (a, b) = (tokens(old), tokens(new));
    let mut line = 1;
    for k in 0..a.len().max(b.len()) {
        let (x, y) = (a.get(k), b.get(k));
        if x != y {
            // Two texts: point at their first differing line, not at where the texts begin.
            if let (Some(Token::Text(p)), Some(Token::Text(q))) = (x, y) {
                let same = p.split_inclusive('\n').zip(q.split_inclusive('\n'));
                let skipped = same.take_while(|(l, m)| l == m).count();
                let nth = |t: &'a str| t.split_inclusive('\n').nth(skipped).unwrap_or("").trim();
                let what = format!("the file has `{}`, the code computes `{}`", nth(p), nth(q));
                return Some((line + skipped, what));
            }
            let shown = |t: Option<&Token>| match t {
                Some(Token::Number(n)) => format!("the number {n}"),
                Some(Token::Text(s)) => format!("`{}`", s.lines().next().unwrap_or("").trim()),
                None => "the end".into(),
            };
            return Some((
                line,
                format!("the file has {}, the code computes {}", shown(x), shown(y)),
            ));
        }
        if let Some(Token::Text(s)) = x {
            line += s.matches('\n').count();
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Numbers are split from text with their sign, but a dash between words stays text.
    #[test]
    fn numbers_are_tokens_with_their_sign() {
        assert_eq!(
            tokens("m1–m6: −0.25 g, 12 events, x-y 3."),
            vec![
                Token::Text("m"),
                Token::Number("1"),
                Token::Text("–m"),
                Token::Number("6"),
                Token::Text(": "),
                Token::Number("−0.25"),
                Token::Text(" g, "),
                Token::Number("12"),
                Token::Text(" events, x-y "),
                Token::Number("3"),
                Token::Text("."),
            ]
        );
    }

    /// Any difference is found, and named as the number or text it is, with its line.
    #[test]
    fn every_difference_is_named_with_its_line() {
        let doc = "| m8 | 0.412 g | 3 events | reproduced |\n| m9 | −0.001 |";
        assert_eq!(first_difference(doc, doc), None);
        for changed in [
            doc.replace("0.412", "0.413"),
            doc.replace("3 events", "4 events"),
            doc.replace("reproduced", "not reproduced"),
            doc.replace("−0.001", "0.001"),
            format!("{doc}\n"),
        ] {
            assert!(first_difference(doc, &changed).is_some(), "{changed}");
        }
        let (line, what) = first_difference(doc, &doc.replace("−0.001", "0.002")).unwrap();
        assert_eq!(line, 2, "{what}");
        assert!(what.contains("number −0.001") && what.contains("number 0.002"), "{what}");
        // A changed line deep inside a text piece is named by its own line and content.
        let prose = "# Title\nfirst line\nsecond line\n";
        let (line, what) =
            first_difference(prose, &prose.replace("second line", "other line")).unwrap();
        assert_eq!(line, 3, "{what}");
        assert!(what.contains("`second line`") && what.contains("`other line`"), "{what}");
    }
}
