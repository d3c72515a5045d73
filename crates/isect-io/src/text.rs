//! Small helpers for the text formats: tokens and numbers from raw bytes (files need not be
//! UTF-8 outside the numbers themselves).

/// Splits `s` at ASCII whitespace, skipping empty pieces.
pub(crate) fn tokens(s: &[u8]) -> impl Iterator<Item = &[u8]> {
    s.split(|b| b.is_ascii_whitespace())
        .filter(|t| !t.is_empty())
}

/// A short, printable rendering of a token for error messages.
pub(crate) fn show(tok: &[u8]) -> String {
    let mut s: String = String::from_utf8_lossy(&tok[..tok.len().min(40)]).into_owned();
    if tok.len() > 40 {
        s.push('…');
    }
    s.escape_debug().to_string()
}

/// A finite `f32`, correctly rounded from the decimal text. An error for text that is not a
/// number, and for a NaN, an infinity, or a value beyond the `f32` range.
pub(crate) fn f32_token(tok: &[u8]) -> Result<f32, String> {
    let s = std::str::from_utf8(tok).map_err(|_| format!("'{}' is not a number", show(tok)))?;
    let v: f32 = s
        .parse()
        .map_err(|_| format!("'{}' is not a number", show(tok)))?;
    if v.is_finite() {
        Ok(v)
    } else {
        Err(format!(
            "coordinate '{}' is NaN, infinite or beyond the f32 range",
            show(tok)
        ))
    }
}

/// A decimal integer with an optional sign.
pub(crate) fn i64_token(tok: &[u8]) -> Option<i64> {
    let (neg, digits) = match tok.first()? {
        b'-' => (true, &tok[1..]),
        b'+' => (false, &tok[1..]),
        _ => (false, tok),
    };
    if digits.is_empty() {
        return None;
    }
    let mut v: i64 = 0;
    for &d in digits {
        if !d.is_ascii_digit() {
            return None;
        }
        v = v.checked_mul(10)?.checked_sub(i64::from(d - b'0'))?;
    }
    // Accumulated negatively so that i64::MIN parses.
    if neg {
        Some(v)
    } else {
        v.checked_neg()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers() {
        assert_eq!(i64_token(b"-12"), Some(-12));
        assert_eq!(i64_token(b"+7"), Some(7));
        assert_eq!(i64_token(b"-9223372036854775808"), Some(i64::MIN));
        assert_eq!(i64_token(b"9223372036854775808"), None);
        assert_eq!(i64_token(b"-"), None);
        assert_eq!(i64_token(b"1.0"), None);
        assert_eq!(f32_token(b"1e3"), Ok(1000.0));
        assert!(f32_token(b"nan").is_err());
        assert!(f32_token(b"1e39").is_err());
        assert!(f32_token(b"\xff").is_err());
    }
}
