//! The network side: a single-threaded tokio runtime serving Modbus TCP connections (at most
//! [`MAX_CONNECTIONS`] at once) until the plant stops; SIGINT/SIGTERM ask the plant to stop.

use crate::bank::Bank;
use crate::service::Service;
use serde::Serialize;
use std::net::SocketAddr;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicU64, AtomicUsize, Ordering};
use tokio::sync::Notify;
use tokio_modbus::server::tcp::{Server, accept_tcp_connection};

/// Connections served at once; more are closed on accept.
pub const MAX_CONNECTIONS: usize = 32;

/// What the network side counted.
#[derive(Debug, Default)]
pub struct Counters {
    pub active: AtomicUsize,
    pub accepted: AtomicU64,
    pub rejected: AtomicU64,
    pub requests: AtomicU64,
    pub exceptions: AtomicU64,
    /// Connections closed for a frame that could not be decoded, or a failed send.
    pub protocol_errors: AtomicU64,
}

/// [`Counters`] as numbers, for the summary.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct NetSummary {
    pub connections_accepted: u64,
    pub connections_rejected: u64,
    pub requests: u64,
    pub exceptions: u64,
    pub protocol_errors: u64,
}

impl Counters {
    pub fn summary(&self) -> NetSummary {
        let r = |c: &AtomicU64| c.load(Ordering::SeqCst);
        NetSummary {
            connections_accepted: r(&self.accepted),
            connections_rejected: r(&self.rejected),
            requests: r(&self.requests),
            exceptions: r(&self.exceptions),
            protocol_errors: r(&self.protocol_errors),
        }
    }
}

/// Resolves on SIGINT or SIGTERM (never, when the handlers cannot be installed).
async fn signal() {
    #[cfg(unix)]
    {
        use tokio::signal::unix::{SignalKind, signal};
        match (
            signal(SignalKind::interrupt()),
            signal(SignalKind::terminate()),
        ) {
            (Ok(mut int), Ok(mut term)) => {
                tokio::select! {
                    _ = int.recv() => {}
                    _ = term.recv() => {}
                }
            }
            _ => std::future::pending().await,
        }
    }
    #[cfg(not(unix))]
    {
        if tokio::signal::ctrl_c().await.is_err() {
            std::future::pending::<()>().await;
        }
    }
}

/// Everything the network thread needs.
pub struct Net {
    pub listener: std::net::TcpListener,
    pub bank: Arc<Bank>,
    pub counters: Arc<Counters>,
    /// Set to ask the plant to stop (on a signal).
    pub stop: Arc<AtomicBool>,
    /// Notified when the plant has stopped: the server closes.
    pub done: Arc<Notify>,
    pub signals: bool,
}

/// Serve until the plant has stopped. Runs on its own thread.
pub fn run(net: Net) -> std::io::Result<()> {
    let rt = tokio::runtime::Builder::new_current_thread()
        .enable_io()
        .enable_time()
        .build()?;
    rt.block_on(serve(net))
}

async fn serve(net: Net) -> std::io::Result<()> {
    let Net {
        listener,
        bank,
        counters,
        stop,
        done,
        signals,
    } = net;
    let server = Server::new(tokio::net::TcpListener::from_std(listener)?);
    let on_connected = |stream, addr: SocketAddr| {
        let (bank, counters) = (bank.clone(), counters.clone());
        async move {
            if counters.active.fetch_add(1, Ordering::SeqCst) >= MAX_CONNECTIONS {
                counters.active.fetch_sub(1, Ordering::SeqCst);
                counters.rejected.fetch_add(1, Ordering::Relaxed);
                return Ok(None);
            }
            counters.accepted.fetch_add(1, Ordering::Relaxed);
            accept_tcp_connection(stream, addr, |_| {
                Ok(Some(Service {
                    bank: bank.clone(),
                    counters: counters.clone(),
                }))
            })
        }
    };
    let errors = counters.clone();
    let on_error = move |_e: std::io::Error| {
        errors.protocol_errors.fetch_add(1, Ordering::Relaxed);
    };
    let serving = server.serve(&on_connected, on_error);
    tokio::pin!(serving);
    let sig = signal();
    tokio::pin!(sig);
    let mut signalled = !signals;
    loop {
        tokio::select! {
            r = &mut serving => return r,
            () = &mut sig, if !signalled => {
                signalled = true;
                stop.store(true, Ordering::SeqCst);
            }
            () = done.notified() => return Ok(()),
        }
    }
}
