//! Any text as one candump line: parsing never panics, and a line that parses writes back
//! (as `candump -L`) to a line that parses to the same frame.
#![no_main]

use libfuzzer_sys::fuzz_target;
use rtdas_adasis::candump::{parse_line, write_log_line};

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    for (number, line) in text.lines().enumerate() {
        if let Ok(frame) = parse_line(number + 1, line) {
            let written = write_log_line(&frame);
            assert_eq!(parse_line(1, &written), Ok(frame), "{line:?} -> {written:?}");
        }
    }
});
