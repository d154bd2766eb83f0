//! What `ridelab hil` and `ridelab rig` share: the link's shared key and the stop signal.

use anyhow::{anyhow, Result};
use ridelab_hil::protocol::Key;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;

/// Ctrl-C, SIGTERM and SIGHUP set the flag once for the process: the loop then goes fail-safe,
/// sends Stop and closes its log as after any fault.
pub fn interrupt_flag() -> Arc<AtomicBool> {
    let flag = Arc::new(AtomicBool::new(false));
    let f = flag.clone();
    let _ = ctrlc::set_handler(move || f.store(true, Ordering::Relaxed));
    flag
}

/// The link's shared key: from a file, or from the environment, never from a flag's value.
#[derive(clap::Args, Debug)]
pub struct KeyArgs {
    /// Seal every datagram with HMAC-SHA256 under the key in this file (16–1024 bytes; one
    /// trailing newline is ignored). Without it, the key in $RIDELAB_RIG_KEY if set, else none
    /// (CRC-32 only: any process that learns the session id can then inject datagrams).
    #[arg(long, value_name = "FILE")]
    key_file: Option<std::path::PathBuf>,
}

impl KeyArgs {
    /// The key from --key-file, else from $RIDELAB_RIG_KEY, else none.
    pub fn load(&self) -> Result<Option<Key>> {
        match &self.key_file {
            Some(p) => Key::from_file(p).map(Some).map_err(|e| anyhow!("--key-file: {e}")),
            None => Key::from_env().map_err(|e| anyhow!("{e}")),
        }
    }
}
