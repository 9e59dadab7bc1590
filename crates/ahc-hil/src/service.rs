//! One Modbus connection's request handler: unit id check, then the register bank. Every
//! request gets a response or an exception; none can panic or reach the plant other than
//! through [`Bank`].

use crate::bank::Bank;
use crate::map::Table;
use crate::net::Counters;
use std::future::{Ready, ready};
use std::sync::Arc;
use std::sync::atomic::Ordering;
use tokio_modbus::{ExceptionCode, Request, Response, SlaveRequest};

/// Unit ids the server answers: 1, and 0 and 255 which Modbus TCP devices use for "this one".
pub const UNIT_IDS: [u8; 3] = [0, 1, 255];

/// The handler of one connection; dropping it (the connection closed) frees its slot.
pub struct Service {
    pub bank: Arc<Bank>,
    pub counters: Arc<Counters>,
}

impl Drop for Service {
    fn drop(&mut self) {
        self.counters.active.fetch_sub(1, Ordering::SeqCst);
    }
}

impl Service {
    fn handle(&self, req: SlaveRequest<'static>) -> Result<Response, ExceptionCode> {
        if !UNIT_IDS.contains(&req.slave) {
            return Err(ExceptionCode::GatewayTargetDevice);
        }
        let b = &self.bank;
        match req.request {
            Request::ReadCoils(a, n) => b.read_bits(Table::Coil, a, n).map(Response::ReadCoils),
            Request::ReadDiscreteInputs(a, n) => b
                .read_bits(Table::DiscreteInput, a, n)
                .map(Response::ReadDiscreteInputs),
            Request::ReadInputRegisters(a, n) => b
                .read_registers(Table::InputRegister, a, n)
                .map(Response::ReadInputRegisters),
            Request::ReadHoldingRegisters(a, n) => b
                .read_registers(Table::HoldingRegister, a, n)
                .map(Response::ReadHoldingRegisters),
            Request::WriteSingleRegister(a, w) => b
                .write_registers(a, &[w])
                .map(|()| Response::WriteSingleRegister(a, w)),
            Request::WriteMultipleRegisters(a, ws) => {
                let n = u16::try_from(ws.len()).map_err(|_| ExceptionCode::IllegalDataValue)?;
                b.write_registers(a, &ws)
                    .map(|()| Response::WriteMultipleRegisters(a, n))
            }
            Request::WriteSingleCoil(a, on) => b
                .write_coils(a, &[on])
                .map(|()| Response::WriteSingleCoil(a, on)),
            Request::WriteMultipleCoils(a, bits) => {
                let n = u16::try_from(bits.len()).map_err(|_| ExceptionCode::IllegalDataValue)?;
                b.write_coils(a, &bits)
                    .map(|()| Response::WriteMultipleCoils(a, n))
            }
            _ => Err(ExceptionCode::IllegalFunction),
        }
    }
}

impl tokio_modbus::server::Service for Service {
    type Request = SlaveRequest<'static>;
    type Response = Response;
    type Exception = ExceptionCode;
    type Future = Ready<Result<Response, ExceptionCode>>;

    fn call(&self, req: Self::Request) -> Self::Future {
        self.counters.requests.fetch_add(1, Ordering::Relaxed);
        let res = self.handle(req);
        if res.is_err() {
            self.counters.exceptions.fetch_add(1, Ordering::Relaxed);
        }
        ready(res)
    }
}
