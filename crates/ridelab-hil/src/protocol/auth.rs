//! The datagram's trailer: a CRC-32 (IEEE 802.3, as zlib's `crc32`) against line errors, or, with a
//! shared key, an HMAC-SHA256 (RFC 2104) against spoofed datagrams as well.

use hmac::{Hmac, Mac};
use sha2::Sha256;
use std::io::Read;
use std::path::Path;

type HmacSha256 = Hmac<Sha256>;

/// Bytes of the CRC-32 trailer.
pub const CRC_LEN: usize = 4;
/// Bytes of the HMAC-SHA256 trailer.
pub const MAC_LEN: usize = 32;
/// The shortest key accepted, bytes (the 128 bits of the RFC 2104 guidance).
pub const KEY_MIN: usize = 16;
/// The longest key accepted, bytes (read with this cap).
pub const KEY_MAX: usize = 1024;
/// The environment variable a key is read from when no key file is given.
pub const KEY_ENV: &str = "RIDELAB_RIG_KEY";

/// A shared key of host and rig: never on a command line (other users see it in `ps`), from a
/// file or an environment variable.
#[derive(Clone)]
pub struct Key(Vec<u8>);

impl std::fmt::Debug for Key {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Key({} bytes)", self.0.len())
    }
}

impl Key {
    /// A key of these bytes: KEY_MIN..=KEY_MAX of them.
    pub fn new(bytes: Vec<u8>) -> Result<Self, String> {
        if bytes.len() < KEY_MIN || bytes.len() > KEY_MAX {
            return Err(format!("a key must have {KEY_MIN} to {KEY_MAX} bytes, got {}", bytes.len()));
        }
        Ok(Self(bytes))
    }

    /// The contents of `path` (one trailing newline removed), read with the size cap.
    pub fn from_file(path: &Path) -> Result<Self, String> {
        let f =
            std::fs::File::open(path).map_err(|e| format!("cannot read key file {}: {e}", path.display()))?;
        let mut bytes = Vec::new();
        f.take(KEY_MAX as u64 + 2)
            .read_to_end(&mut bytes)
            .map_err(|e| format!("cannot read key file {}: {e}", path.display()))?;
        if bytes.ends_with(b"\n") {
            bytes.pop();
            if bytes.ends_with(b"\r") {
                bytes.pop();
            }
        }
        Self::new(bytes).map_err(|e| format!("key file {}: {e}", path.display()))
    }

    /// The key in the environment variable [`KEY_ENV`], if it is set.
    pub fn from_env() -> Result<Option<Self>, String> {
        match std::env::var_os(KEY_ENV) {
            None => Ok(None),
            Some(v) => {
                let bytes = v.into_encoded_bytes();
                Self::new(bytes).map(Some).map_err(|e| format!("{KEY_ENV}: {e}"))
            }
        }
    }

    fn mac(&self, bytes: &[u8]) -> HmacSha256 {
        // HMAC takes a key of any length: `new_from_slice` cannot fail for it.
        let mut m = <HmacSha256 as Mac>::new_from_slice(&self.0).unwrap_or_else(|_| unreachable!());
        m.update(bytes);
        m
    }
}

/// How a datagram is sealed: the code in the header's auth byte.
pub fn auth_code(key: Option<&Key>) -> u8 {
    u8::from(key.is_some())
}

/// Trailer bytes for `auth_code`.
pub fn trailer_len(code: u8) -> usize {
    if code == 0 {
        CRC_LEN
    } else {
        MAC_LEN
    }
}

/// Writes the trailer of `bytes` into `out` (trailer_len bytes).
pub fn seal(key: Option<&Key>, bytes: &[u8], out: &mut [u8]) {
    match key {
        None => out[..CRC_LEN].copy_from_slice(&crc32fast::hash(bytes).to_le_bytes()),
        Some(k) => out[..MAC_LEN].copy_from_slice(&k.mac(bytes).finalize().into_bytes()),
    }
}

/// Whether `trailer` seals `bytes` (the MAC compared in constant time).
pub fn verify(key: Option<&Key>, bytes: &[u8], trailer: &[u8]) -> bool {
    match key {
        None => trailer.len() == CRC_LEN && trailer == crc32fast::hash(bytes).to_le_bytes(),
        Some(k) => k.mac(bytes).verify_slice(trailer).is_ok(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hmac_sha256_matches_rfc_4231_test_case_2() {
        // RFC 4231 §4.3: key "Jefe" (padded here to the minimum is not allowed, so use the raw MAC).
        let mut m = <HmacSha256 as Mac>::new_from_slice(b"Jefe").unwrap();
        m.update(b"what do ya want for nothing?");
        let tag = m.finalize().into_bytes();
        let hex: String = tag.iter().map(|b| format!("{b:02x}")).collect();
        assert_eq!(hex, "5bdcc146bf60754e6a042426089575c75a003f089d2739839dec58b964ec3843");
    }

    #[test]
    fn keys_are_bounded_and_read_without_the_newline() {
        assert!(Key::new(vec![1; 15]).is_err());
        assert!(Key::new(vec![1; KEY_MAX + 1]).is_err());
        let p = std::env::temp_dir().join(format!("ridelab-key-{}", std::process::id()));
        std::fs::write(&p, "0123456789abcdef\n").unwrap();
        let k = Key::from_file(&p).unwrap();
        assert_eq!(k.0, b"0123456789abcdef");
        std::fs::write(&p, vec![b'x'; 10_000]).unwrap();
        assert!(Key::from_file(&p).unwrap_err().contains("1024"), "a long file is refused, not read whole");
        let _ = std::fs::remove_file(p);
    }

    #[test]
    fn a_mac_under_another_key_or_other_bytes_fails() {
        let a = Key::new(vec![7; 32]).unwrap();
        let b = Key::new(vec![8; 32]).unwrap();
        let mut t = [0u8; MAC_LEN];
        seal(Some(&a), b"datagram", &mut t);
        assert!(verify(Some(&a), b"datagram", &t));
        assert!(!verify(Some(&b), b"datagram", &t));
        assert!(!verify(Some(&a), b"datagran", &t));
    }
}
