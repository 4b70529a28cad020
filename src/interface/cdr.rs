//! CDR, the bytes a ROS 2 message travels and is recorded in: the 4-byte
//! encapsulation header (representation id: CDR big or little endian) and
//! the payload (OMG DDS-XTypes 1.3, §7.4.3; cdr-encoding).

/// Decode CDR bytes (with their encapsulation header) into `M`.
pub fn decode_cdr<M: serde::de::DeserializeOwned>(data: &[u8]) -> Result<M, String> {
    if data.len() < 4 {
        return Err(format!("{} bytes: shorter than the CDR header", data.len()));
    }
    let r = match data[1] {
        0x01 => cdr_encoding::from_bytes::<M, byteorder::LittleEndian>(&data[4..]),
        0x00 => cdr_encoding::from_bytes::<M, byteorder::BigEndian>(&data[4..]),
        k => return Err(format!("unknown CDR encapsulation kind {k:#04x}")),
    };
    r.map(|(m, _)| m).map_err(|e| e.to_string())
}

/// The CDR bytes of a message as ROS 2 sends them: the 4-byte
/// encapsulation header (CDR, little endian) and the payload.
pub fn encode_cdr<M: serde::Serialize>(msg: &M) -> Result<Vec<u8>, String> {
    let mut out = vec![0x00, 0x01, 0x00, 0x00];
    out.extend(cdr_encoding::to_vec::<M, byteorder::LittleEndian>(msg).map_err(|e| e.to_string())?);
    Ok(out)
}
