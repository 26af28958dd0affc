//! The serialized FMU state: a versioned, portable little-endian byte format.
//!
//! Layout (all integers and floats little-endian):
//!
//! | bytes | content |
//! |---|---|
//! | 5 | magic `BSFMU` |
//! | 2 | format version (u16) = [`FORMAT_VERSION`] |
//! | 4 | total length in bytes, this header and the CRC included (u32) |
//! | 38 | the GUID, ASCII `{8-4-4-4-12}` |
//! | 1 | phase code |
//! | … | every parameter in variable-table order: Real f64, Integer i32, Boolean u8 |
//! | 80 | inputs and input derivatives as set (5 + 5 f64) |
//! | 17 | start time f64, stop time defined u8, stop time f64 |
//! | 17 | steps u64, uniform step defined u8, uniform step f64 |
//! | 1 | p_max warning given u8 |
//! | 1 | simulation present u8, then if 1: time, state (10), phase, inputs (5), input rates (5), input times (5), next step, last error error norm (all f64) |
//! | 4 | CRC-32 (IEEE) of everything before it |
//!
//! The model itself is not stored: it is rebuilt from the parameters, which is deterministic,
//! so a restored run continues bit for bit, in any process on any platform.

use super::instance::{Core, Phase};
use super::variables::{Access, Causality, VARIABLES};
use crate::model::{Model, Params, N_STATE};
use crate::simulation::{Simulation, Snapshot};
use thiserror::Error;

/// Magic bytes at the start of every serialized state.
pub const MAGIC: &[u8; 5] = b"BSFMU";
/// Version of the byte layout; bumped on any change.
pub const FORMAT_VERSION: u16 = 1;

const HEADER: usize = 5 + 2 + 4 + 38;

/// Why a buffer is not a valid serialized state.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum StateError {
    /// Shorter than its header or its declared length.
    #[error("serialized FMU state is truncated: {got} bytes, expected {expected}")]
    Truncated {
        /// Bytes given.
        got: usize,
        /// Bytes needed.
        expected: usize,
    },
    /// Not a BallScrew state.
    #[error("serialized FMU state does not start with the magic bytes BSFMU")]
    Magic,
    /// Written by another format version.
    #[error(
        "serialized FMU state has format version {0}, this FMU reads version {FORMAT_VERSION}"
    )]
    Version(u16),
    /// The length field disagrees with the buffer size.
    #[error("serialized FMU state declares {declared} bytes but {got} were given")]
    Length {
        /// Declared length.
        declared: usize,
        /// Bytes given.
        got: usize,
    },
    /// The checksum does not match: the buffer was corrupted.
    #[error(
        "serialized FMU state is corrupted: CRC-32 {stored:08x} stored, {computed:08x} computed"
    )]
    Crc {
        /// Stored checksum.
        stored: u32,
        /// Checksum of the content.
        computed: u32,
    },
    /// Saved by an FMU with another variable table.
    #[error("serialized FMU state belongs to GUID {0}, not to this FMU")]
    Guid(String),
    /// A field holds an impossible value.
    #[error("serialized FMU state is invalid: {0}")]
    Content(String),
}

/// CRC-32 (IEEE 802.3, reflected, polynomial 0xEDB88320), as zlib computes it.
pub fn crc32(bytes: &[u8]) -> u32 {
    const TABLE: [u32; 256] = {
        let mut table = [0u32; 256];
        let mut n = 0;
        while n < 256 {
            let mut c = n as u32;
            let mut k = 0;
            while k < 8 {
                c = if c & 1 != 0 {
                    0xEDB8_8320 ^ (c >> 1)
                } else {
                    c >> 1
                };
                k += 1;
            }
            table[n] = c;
            n += 1;
        }
        table
    };
    !bytes.iter().fold(!0u32, |c, &b| {
        TABLE[((c ^ b as u32) & 0xFF) as usize] ^ (c >> 8)
    })
}

struct Writer(Vec<u8>);

impl Writer {
    fn f64(&mut self, v: f64) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    fn f64s(&mut self, v: &[f64]) {
        v.iter().for_each(|&x| self.f64(x));
    }
    fn u8(&mut self, v: u8) {
        self.0.push(v);
    }
    fn flag_f64(&mut self, v: Option<f64>) {
        self.u8(v.is_some() as u8);
        self.f64(v.unwrap_or(0.0));
    }
}

/// The bytes of a saved state.
pub fn serialize(core: &Core) -> Vec<u8> {
    let mut w = Writer(Vec::with_capacity(1024));
    w.0.extend_from_slice(MAGIC);
    w.0.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    w.0.extend_from_slice(&[0; 4]); // length, filled in below
    w.0.extend_from_slice(super::guid().as_bytes());
    w.u8(core.phase.code());
    for var in VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Parameter)
    {
        match var.access {
            Access::RealParam(get, _) => w.f64(get(&core.params)),
            Access::IntParam(get, _) => w.0.extend_from_slice(&get(&core.params).to_le_bytes()),
            Access::BoolParam(get, _) => w.u8(get(&core.params) as u8),
            _ => unreachable!("parameters are stored in Params"),
        }
    }
    w.f64s(&core.inputs);
    w.f64s(&core.input_rates);
    w.f64(core.start_time);
    w.flag_f64(core.stop_time);
    w.0.extend_from_slice(&core.steps.to_le_bytes());
    w.flag_f64(core.uniform_step);
    w.u8(core.pressure_warned as u8);
    match &core.sim {
        None => w.u8(0),
        Some(sim) => {
            w.u8(1);
            let s = sim.snapshot();
            w.f64(s.time);
            w.f64s(&s.state);
            w.f64(s.phase);
            w.f64s(&s.inputs);
            w.f64s(&s.input_rates);
            w.f64s(&s.input_times);
            w.f64(s.next_step);
            w.f64(s.last_error);
        }
    }
    let len = (w.0.len() + 4) as u32;
    w.0[7..11].copy_from_slice(&len.to_le_bytes());
    let crc = crc32(&w.0);
    w.0.extend_from_slice(&crc.to_le_bytes());
    w.0
}

struct Reader<'a> {
    bytes: &'a [u8],
    pos: usize,
}

impl Reader<'_> {
    fn take<const N: usize>(&mut self) -> Result<[u8; N], StateError> {
        let end = self.pos + N;
        let chunk = self.bytes.get(self.pos..end).ok_or(StateError::Truncated {
            got: self.bytes.len(),
            expected: end,
        })?;
        self.pos = end;
        Ok(chunk.try_into().expect("length checked"))
    }
    fn u8(&mut self) -> Result<u8, StateError> {
        Ok(self.take::<1>()?[0])
    }
    fn flag(&mut self, what: &str) -> Result<bool, StateError> {
        match self.u8()? {
            0 => Ok(false),
            1 => Ok(true),
            b => Err(StateError::Content(format!(
                "{what} flag is {b}, not 0 or 1"
            ))),
        }
    }
    fn f64(&mut self) -> Result<f64, StateError> {
        Ok(f64::from_le_bytes(self.take()?))
    }
    fn finite(&mut self, what: &str) -> Result<f64, StateError> {
        let v = self.f64()?;
        if v.is_finite() {
            Ok(v)
        } else {
            Err(StateError::Content(format!("{what} = {v} is not finite")))
        }
    }
    fn finites<const N: usize>(&mut self, what: &str) -> Result<[f64; N], StateError> {
        let mut out = [0.0; N];
        for v in &mut out {
            *v = self.finite(what)?;
        }
        Ok(out)
    }
    fn flag_f64(&mut self, what: &str) -> Result<Option<f64>, StateError> {
        let defined = self.flag(what)?;
        let v = self.finite(what)?;
        Ok(defined.then_some(v))
    }
}

/// Validates a buffer (magic, version, length, CRC, GUID, every field) and rebuilds the state.
pub fn deserialize(bytes: &[u8]) -> Result<Core, StateError> {
    if bytes.len() < HEADER + 4 {
        if bytes.len() >= MAGIC.len() && &bytes[..MAGIC.len()] != MAGIC {
            return Err(StateError::Magic);
        }
        return Err(StateError::Truncated {
            got: bytes.len(),
            expected: HEADER + 4,
        });
    }
    if &bytes[..5] != MAGIC {
        return Err(StateError::Magic);
    }
    let version = u16::from_le_bytes([bytes[5], bytes[6]]);
    if version != FORMAT_VERSION {
        return Err(StateError::Version(version));
    }
    let declared = u32::from_le_bytes(bytes[7..11].try_into().expect("4 bytes")) as usize;
    if declared > bytes.len() {
        return Err(StateError::Truncated {
            got: bytes.len(),
            expected: declared,
        });
    }
    if declared != bytes.len() {
        return Err(StateError::Length {
            declared,
            got: bytes.len(),
        });
    }
    let (body, tail) = bytes.split_at(bytes.len() - 4);
    let stored = u32::from_le_bytes(tail.try_into().expect("4 bytes"));
    let computed = crc32(body);
    if stored != computed {
        return Err(StateError::Crc { stored, computed });
    }
    let guid = &body[11..HEADER];
    if guid != super::guid().as_bytes() {
        return Err(StateError::Guid(String::from_utf8_lossy(guid).into_owned()));
    }
    let mut r = Reader {
        bytes: body,
        pos: HEADER,
    };
    let code = r.u8()?;
    let phase =
        Phase::from_code(code).ok_or_else(|| StateError::Content(format!("phase code {code}")))?;
    let mut params = Params::default();
    for var in VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Parameter)
    {
        match var.access {
            Access::RealParam(_, set) => set(&mut params, r.finite(var.name)?),
            Access::IntParam(_, set) => set(&mut params, i32::from_le_bytes(r.take()?))
                .map_err(|e| StateError::Content(e.to_string()))?,
            Access::BoolParam(_, set) => set(&mut params, r.flag(var.name)?),
            _ => unreachable!("parameters are stored in Params"),
        }
    }
    params
        .validate()
        .map_err(|e| StateError::Content(e.to_string()))?;
    let inputs = r.finites::<5>("input")?;
    let input_rates = r.finites::<5>("input derivative")?;
    let start_time = r.finite("start time")?;
    let stop_time = r.flag_f64("stop time")?;
    let steps = u64::from_le_bytes(r.take()?);
    let uniform_step = r.flag_f64("uniform step")?;
    let pressure_warned = r.flag("p_max warning")?;
    let sim = if r.flag("simulation")? {
        let snap = Snapshot {
            time: r.finite("time")?,
            state: r.finites::<N_STATE>("state")?,
            phase: r.finite("excitation phase")?,
            inputs: r.finites::<5>("simulation input")?,
            input_rates: r.finites::<5>("simulation input derivative")?,
            input_times: r.finites::<5>("input time")?,
            next_step: r.finite("next step")?,
            last_error: r.finite("last error norm")?,
        };
        let model = Model::new(params.clone()).map_err(|e| StateError::Content(e.to_string()))?;
        Some(Simulation::restore(model, snap))
    } else {
        None
    };
    if r.pos != body.len() {
        return Err(StateError::Content(format!(
            "{} unexpected bytes after the last field",
            body.len() - r.pos
        )));
    }
    let needs_sim = matches!(
        phase,
        Phase::StepComplete | Phase::StepFailed | Phase::Terminated
    );
    if needs_sim && sim.is_none() {
        return Err(StateError::Content(format!(
            "phase {phase} without a simulation"
        )));
    }
    if phase == Phase::Instantiated && sim.is_some() {
        return Err(StateError::Content(
            "phase Instantiated with a simulation".into(),
        ));
    }
    Ok(Core {
        phase,
        params,
        inputs,
        input_rates,
        start_time,
        stop_time,
        steps,
        uniform_step,
        sim,
        pressure_warned,
        outputs: None,
    })
}
