//! Clean shutdown: SIGINT and SIGTERM set the node's shutdown flag; the node's loop sees
//! it, returns, and dropping the node tells the DDS peers it is gone. A second signal
//! while shutting down exits at once.
use tokio::signal::unix::{Signal, SignalKind, signal};
use tokio::sync::watch;

use super::log::Logger;

/// SIGINT and SIGTERM listeners: once made, a signal is kept for them to read, so a node
/// makes them before anything that takes time (joining DDS waits, `super::node`) and a
/// Ctrl-C then is not lost. `None` if they cannot be installed.
pub struct Signals {
    int: Signal,
    term: Signal,
}

impl Signals {
    pub fn listen() -> Option<Self> {
        match (signal(SignalKind::interrupt()), signal(SignalKind::terminate())) {
            (Ok(int), Ok(term)) => Some(Signals { int, term }),
            _ => None,
        }
    }
}

pub async fn wait_for_signals(signals: Option<Signals>, tx: watch::Sender<bool>, log: Logger) {
    let Some(Signals { mut int, mut term }) = signals else {
        log.error("cannot install SIGINT/SIGTERM handlers; signals will kill the node uncleanly");
        return;
    };
    let name = tokio::select! {
        _ = int.recv() => "SIGINT",
        _ = term.recv() => "SIGTERM",
    };
    log.info(&format!("{name}: shutting down"));
    let _ = tx.send(true);
    tokio::select! {
        _ = int.recv() => {},
        _ = term.recv() => {},
    }
    log.warn("second signal: exiting now");
    std::process::exit(130);
}
