//! The content GUID of a model description: the first 128 bits of SHA-256 of the document with
//! the `guid` attribute's value removed, written like a GUID.

use sha2::{Digest, Sha256};

/// The `guid` attribute's value and the document with that value removed (`guid=""`), or None
/// when the document has no guid attribute.
///
/// The root element's attribute is the first ` guid="` of the text: only the XML prolog and
/// comments precede the root element, and the project's descriptions have none containing it.
pub fn blank_guid(xml: &str) -> Option<(String, String)> {
    let key = " guid=\"";
    let start = xml.find(key)? + key.len();
    let len = xml[start..].find('"')?;
    let declared = xml[start..start + len].to_string();
    let blanked = format!("{}{}", &xml[..start], &xml[start + len..]);
    Some((declared, blanked))
}

/// `{8-4-4-4-12}` hex digits of the first 16 bytes of SHA-256 of `text`.
pub fn content_guid(text: &str) -> String {
    let hash = Sha256::digest(text.as_bytes());
    let hex: String = hash[..16].iter().map(|b| format!("{b:02x}")).collect();
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &hex[0..8],
        &hex[8..12],
        &hex[12..16],
        &hex[16..20],
        &hex[20..32]
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn blanks_only_the_value() {
        let (declared, blanked) = blank_guid(r#"<a fmiVersion="2.0" guid="{x}" b="1"/>"#).unwrap();
        assert_eq!(declared, "{x}");
        assert_eq!(blanked, r#"<a fmiVersion="2.0" guid="" b="1"/>"#);
        assert!(blank_guid("<a/>").is_none());
    }

    #[test]
    fn the_guid_is_sha256_shaped_and_content_dependent() {
        // SHA-256("") begins e3b0c442 98fc1c14 9afbf4c8 996fb924.
        assert_eq!(content_guid(""), "{e3b0c442-98fc-1c14-9afb-f4c8996fb924}");
        assert_ne!(content_guid("a"), content_guid("b"));
    }
}
