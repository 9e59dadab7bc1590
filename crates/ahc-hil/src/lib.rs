//! `ahc serve`: the plant as a real-time Modbus TCP server for hardware-in-the-loop tests
//! (docs/interfaces.md §4). A plant thread advances an [`ahc::cosim::Session`] by
//! a fixed step at absolute deadlines; a network thread answers Modbus TCP clients from a
//! shared register bank laid out by one table ([`map::MAP`]).

pub mod allow;
pub mod bank;
pub mod codec;
pub mod map;
mod mbap;
mod net;
mod pacing;
pub mod plant_loop;
pub mod render;
pub mod report;
mod server;
mod service;
pub mod snapshot;
pub mod stats;
pub mod watchdog;

pub use net::{MAX_CONNECTIONS, NetSummary};
pub use server::{Options, Outcome, Server};
pub use service::UNIT_IDS;

/// Why the server could not start or run.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    #[error(
        "{addr} is not loopback and no networks are allowed: Modbus has no authentication, so \
         every host that reaches the port could enable the drive and move the valve"
    )]
    Exposed { addr: std::net::SocketAddr },
    #[error("cannot listen on {addr}: {source}")]
    Bind {
        addr: std::net::SocketAddr,
        source: std::io::Error,
    },
    #[error(transparent)]
    Plant(ahc::Error),
    #[error("i/o: {0}")]
    Io(std::io::Error),
    #[error("internal: {0}")]
    Thread(&'static str),
}
