//! What the FMU carries besides its binary: `resources/config.toml`, the resolved configuration
//! of the exported design, and the GUID derived from it (so a binary never runs a model
//! description that is not its own).

use std::path::PathBuf;

/// File name of the configuration in `resources/`.
pub const CONFIG_FILE: &str = "config.toml";

/// 64-bit FNV-1a of `bytes` from `offset`.
fn fnv1a(bytes: &[u8], offset: u64) -> u64 {
    bytes.iter().fold(offset, |h, b| {
        (h ^ u64::from(*b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

/// The FMU's GUID: a hash of the ahc version and the exported configuration, written as a UUID.
pub fn guid(config_text: &str) -> String {
    let text = format!("ahc {} {config_text}", env!("CARGO_PKG_VERSION"));
    let a = fnv1a(text.as_bytes(), 0xcbf2_9ce4_8422_2325);
    let b = fnv1a(text.as_bytes(), a ^ 0x9e37_79b9_7f4a_7c15);
    let h = format!("{a:016x}{b:016x}");
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &h[..8],
        &h[8..12],
        &h[12..16],
        &h[16..20],
        &h[20..]
    )
}

/// The directory a `file:` URI names (`file:///tmp/x/resources`, `file:/tmp/x`,
/// `file://localhost/tmp/x`), percent-decoded; a plain path is taken as it is.
pub fn path_of_uri(uri: &str) -> Option<PathBuf> {
    let rest = match uri.strip_prefix("file:") {
        Some(r) => r,
        None => return Some(PathBuf::from(uri)),
    };
    let path = match rest.strip_prefix("//") {
        Some(authority_path) => {
            let slash = authority_path.find('/')?;
            let host = &authority_path[..slash];
            if !(host.is_empty() || host == "localhost") {
                return None;
            }
            &authority_path[slash..]
        }
        None => rest,
    };
    let bytes = path.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' && i + 2 < bytes.len() {
            let hex = std::str::from_utf8(&bytes[i + 1..i + 3]).ok()?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    Some(PathBuf::from(String::from_utf8(out).ok()?))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn uris_become_paths() {
        for uri in [
            "file:///tmp/a%20b/resources",
            "file:/tmp/a b/resources",
            "file://localhost/tmp/a%20b/resources",
        ] {
            assert_eq!(
                path_of_uri(uri),
                Some(PathBuf::from("/tmp/a b/resources")),
                "{uri}"
            );
        }
        assert_eq!(path_of_uri("file://elsewhere/x"), None);
    }

    #[test]
    fn guid_depends_on_the_config() {
        assert_ne!(guid("a = 1"), guid("a = 2"));
        assert_eq!(guid("a").len(), 38);
    }
}
