//! What the fuzz targets (`fuzz/`, `cargo +nightly fuzz run NAME`) check on one input, shared
//! with the test that replays their saved corpora on stable (`tests/all/fuzz_corpus.rs`). Each one
//! panics only on a defect: an input may be rejected, never crash or break an invariant.

use ridelab::scenario::Scenario;
use ridelab::table_file::Table;
use ridelab_hil::protocol::{auth, Key, Message, Payload, MAX_LEN};
use ridelab_hil::rig::{SimRig, SimRigConfig};
use ridelab_hil::udp::{Emulator, ReplyFilter, ServeOptions};
use std::net::SocketAddr;
use std::sync::OnceLock;
use std::time::{Duration, Instant};

/// A check of one input.
pub type Check = fn(&[u8]);

/// The fuzz targets by name, as `fuzz/Cargo.toml` names them.
pub const TARGETS: &[(&str, Check)] = &[
    ("scenario_toml", scenario_toml),
    ("csv_table", csv_table),
    ("protocol_decode", protocol_decode),
    ("emulator_datagram", emulator_datagram),
    ("client_reply", client_reply),
    ("merge_manifest", merge_manifest),
];

/// The scenario loader on any text: an error or a scenario that prints back into the same one.
pub fn scenario_toml(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else { return };
    if let Ok(s) = Scenario::from_toml_str(text, "fuzz") {
        let again =
            Scenario::from_toml_str(&s.to_commented_toml(), "fuzz").expect("a printed scenario loads");
        assert_eq!(again, s, "a printed scenario loads as itself");
    }
}

/// The CSV reader of measured data on any bytes, then the look-ups the commands make.
pub fn csv_table(data: &[u8]) {
    if let Ok(t) = Table::from_reader("fuzz.csv", data) {
        for (i, c) in t.columns.iter().enumerate() {
            assert!(c.iter().all(|v| v.is_finite()), "only finite numbers are read");
            assert_eq!(c.len(), t.columns[0].len(), "columns of equal length");
            let _ = t.line_of(i);
        }
        let _ = t.uniform_rate("time_s");
        let _ = t.column("distance_m");
    }
}

/// `data` with its last four bytes replaced by the CRC-32 of the rest (so that a fuzzer reaches
/// what lies behind the check).
fn with_crc(data: &[u8]) -> Vec<u8> {
    let mut d = data.to_vec();
    if let Some(n) = d.len().checked_sub(auth::CRC_LEN) {
        let (body, trailer) = d.split_at_mut(n);
        auth::seal(None, body, trailer);
    }
    d
}

/// Chunks of `[flags, length, bytes…]`.
fn chunks(mut rest: &[u8]) -> impl Iterator<Item = (u8, &[u8])> {
    std::iter::from_fn(move || {
        let [flags, len, tail @ ..] = rest else { return None };
        let (bytes, next) = tail.split_at(usize::from(*len).min(tail.len()));
        rest = next;
        Some((*flags, bytes))
    })
}

fn round_trip(data: &[u8], key: Option<&Key>) {
    if let Ok(m) = Message::decode(data, key) {
        let mut buf = [0u8; MAX_LEN];
        let n = m.encode(key, &mut buf);
        assert_eq!(&buf[..n], data, "decode and encode agree");
    }
}

/// The rig protocol's decoder on any datagram, with and without a key, as it is and with its
/// CRC fixed up: a message that decodes encodes back to the same bytes.
pub fn protocol_decode(data: &[u8]) {
    let key = Key::new(b"fuzzing key, sixteen bytes or more".to_vec()).ok();
    round_trip(data, None);
    round_trip(data, key.as_ref());
    round_trip(&with_crc(data), None);
}

static SYSTEM: OnceLock<ridelab::System> = OnceLock::new();

/// The emulator's datagram handler on chunks `[flags, length, datagram…]`: bit 0 of the flags
/// picks one of two senders, bit 1 fixes up the CRC, the rest advance the clock (ms). Session ids
/// are 1, 2, 3, 4, 1, … so that an input can address a session. Nothing panics, the rig's
/// samples stay finite.
pub fn emulator_datagram(data: &[u8]) {
    thread_local!(static ID: std::cell::Cell<u64> = const { std::cell::Cell::new(0) });
    fn next_id() -> u64 {
        ID.with(|c| {
            c.set(c.get() % 4 + 1);
            c.get()
        })
    }
    ID.with(|c| c.set(0));
    let system = SYSTEM.get_or_init(ridelab::System::default);
    let mut new_rig = || SimRig::new(SimRigConfig::ideal(), system.er_seat(), 1e-3);
    let mut emu = Emulator::new(&mut new_rig, &ServeOptions::default()).with_session_ids(next_id);
    let peers: [SocketAddr; 2] =
        [SocketAddr::from(([127, 0, 0, 1], 4000)), SocketAddr::from(([127, 0, 0, 1], 4001))];
    let mut t = Instant::now();
    for (flags, bytes) in chunks(data) {
        t += Duration::from_millis(u64::from(flags >> 2));
        emu.expire(t, &mut |_| {});
        let datagram = if flags & 2 != 0 { with_crc(bytes) } else { bytes.to_vec() };
        let mut send = |b: &[u8], _: SocketAddr, _: Duration| {
            if let Ok(Message { payload: Payload::Sample(s), .. }) = Message::decode(b, None) {
                assert!(s.lvdt_m.is_finite() && s.accel_m_s2.is_finite() && s.platform_m.is_finite());
            }
        };
        emu.handle(&datagram, peers[usize::from(flags & 1)], t, &mut send, &mut |_| {})
            .expect("building a rig does not fail");
    }
}

/// The host's handling of the rig's replies on chunks `[flags, length, datagram…]`: bit 0 fixes
/// up the CRC, the rest advance the awaited sequence number as the loop's ticks do. Every reply
/// is either used or counted, never both, never neither.
pub fn client_reply(data: &[u8]) {
    let mut f = ReplyFilter::new(0x0123_4567_89ab_cdef, None);
    let mut awaited = 0u32;
    for (flags, bytes) in chunks(data) {
        let datagram = if flags & 1 != 0 { with_crc(bytes) } else { bytes.to_vec() };
        awaited = awaited.wrapping_add(u32::from(flags >> 1));
        let before = f.faults;
        let took = f.take(&datagram, awaited).is_some();
        assert!(took != (f.faults != before), "a reply is either used or counted");
    }
}

/// `merge` of any shard manifest (as the first of two shards, the second its copy as shard 2):
/// an error or a merge, never a panic or an allocation the manifest's numbers ask for.
pub fn merge_manifest(data: &[u8]) {
    use ridelab_app::commands::merge::{Merge, ShardManifest, ShardPart};
    let Ok(m) = serde_json::from_slice::<ShardManifest>(data) else { return };
    let second = ShardManifest { index: m.index.saturating_add(1), ..m.clone() };
    let part =
        |manifest| ShardPart { manifest, keys: Vec::new().into(), rows: Vec::new(), files: Vec::new() };
    let _ = Merge { parts: vec![part(m), part(second)] }.run();
}
