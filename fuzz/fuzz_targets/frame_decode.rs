//! Any 8 bytes, either byte order: decoding never panics, and whatever decodes encodes back
//! to a payload that decodes to the same message (reserved bits aside).
#![no_main]

use libfuzzer_sys::fuzz_target;
use rtdas_adasis::{decode, encode, ByteOrder};

fuzz_target!(|data: &[u8]| {
    let Some(bytes) = data.get(..8) else {
        return;
    };
    let payload: [u8; 8] = bytes.try_into().expect("eight bytes");
    for order in [ByteOrder::Motorola, ByteOrder::Intel] {
        if let Ok(message) = decode(&payload, order) {
            let again = encode(&message, order).expect("a decoded message encodes");
            assert_eq!(decode(&again, order), Ok(message), "{order:?} {payload:02X?}");
        }
    }
});
