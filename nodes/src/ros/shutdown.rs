//! Clean shutdown: SIGINT and SIGTERM set the node's shutdown flag; the node's loop sees
//! it, returns, and dropping the node tells the DDS peers it is gone. A second signal
//! while shutting down exits at once.
use tokio::signal::unix::{SignalKind, signal};
use tokio::sync::watch;

use super::log::Logger;

pub async fn wait_for_signals(tx: watch::Sender<bool>, log: Logger) {
    let (Ok(mut int), Ok(mut term)) = (signal(SignalKind::interrupt()), signal(SignalKind::terminate())) else {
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
