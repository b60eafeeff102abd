//! `rtdas dashboard` as a user runs it: a replay built from a bundled route and saved
//! (read back without a bad line), and a saved replay with a bad line served on a free
//! port of 127.0.0.1 (the line named on standard error, the page served).

use std::io::{BufRead, BufReader, Read, Write};
use std::net::TcpStream;
use std::path::PathBuf;
use std::process::{Command, Stdio};
use std::time::Duration;

use rtdas_dashboard::parse_replay;

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("rtdas-cli-dashboard-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("scratch folder");
    dir.join(name)
}

#[test]
fn a_route_replay_is_saved_then_served_with_its_bad_line_named() {
    let saved = scratch("sant-julia.jsonl");
    let output = Command::new(env!("CARGO_BIN_EXE_rtdas"))
        .current_dir(repo())
        .args([
            "dashboard",
            "--route",
            "andorra-la-vella--sant-julia-de-loria",
            "--no-serve",
            "--save-replay",
        ])
        .arg(&saved)
        .output()
        .expect("rtdas runs");
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(output.status.success(), "{stderr}");
    assert!(
        stderr.contains("Map data © OpenStreetMap contributors"),
        "{stderr}"
    );
    let text = std::fs::read_to_string(&saved).expect("the saved replay");
    let parsed = parse_replay(&text);
    assert!(parsed.problems.is_empty(), "{:?}", parsed.problems);
    let header = parsed.header.expect("a header");
    assert!(header.attribution.is_some_and(|text| text.contains("ODbL")));
    assert!(
        parsed.samples.len() > 1000,
        "{} samples",
        parsed.samples.len()
    );

    // The first 100 lines with line 7 broken, served on a free port.
    let mut lines: Vec<&str> = text.lines().take(100).collect();
    lines[6] = "{\"time_s\": 0.5,";
    let broken = scratch("broken.jsonl");
    std::fs::write(&broken, lines.join("\n")).expect("write");
    let mut child = Command::new(env!("CARGO_BIN_EXE_rtdas"))
        .current_dir(repo())
        .args(["dashboard", "--port", "0", "--speedup", "50", "--replay"])
        .arg(&broken)
        .stderr(Stdio::piped())
        .spawn()
        .expect("rtdas dashboard starts");
    let mut stderr = BufReader::new(child.stderr.take().expect("stderr"));
    let mut told = String::new();
    let address = loop {
        let mut line = String::new();
        assert!(
            stderr.read_line(&mut line).expect("stderr") > 0,
            "no URL printed: {told}"
        );
        told.push_str(&line);
        if let Some(rest) = line.strip_prefix("rtdas dashboard: http://") {
            break rest.split('/').next().expect("host:port").to_owned();
        }
    };
    assert!(
        told.contains("broken.jsonl: line 7: not JSON: EOF while parsing"),
        "{told}"
    );
    assert!(address.starts_with("127.0.0.1:"), "{address}");
    let mut stream = TcpStream::connect(&address).expect("connect");
    stream
        .set_read_timeout(Some(Duration::from_secs(10)))
        .expect("timeout");
    stream
        .write_all(b"GET / HTTP/1.1\r\nHost: localhost\r\nConnection: close\r\n\r\n")
        .expect("request");
    let mut response = String::new();
    stream.read_to_string(&mut response).expect("response");
    child.kill().expect("stop the dashboard");
    child.wait().expect("wait");
    assert!(response.starts_with("HTTP/1.1 200 OK"), "{response}");
    assert!(response.contains("<title>rtdas driver display</title>"));
    let _ = std::fs::remove_dir_all(saved.parent().expect("folder"));
}
