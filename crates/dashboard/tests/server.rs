//! The server on a bound ephemeral port of 127.0.0.1: the embedded page and its assets
//! (nothing loaded from elsewhere), the event stream's first events, a client that goes
//! away mid-stream (the stream's task ends, the server serves on), and a replay file with
//! bad lines (named in the header event, the sound samples played).

mod support;

use std::io::{BufRead, BufReader, Read};
use std::net::SocketAddr;
use std::sync::mpsc;
use std::thread;
use std::time::{Duration, Instant};

use rtdas_dashboard::server::run;
use rtdas_dashboard::{
    header_line, parse_replay, sample_line, Dashboard, DashboardSettings, ParsedReplay,
};
use serde_json::Value;

/// Starts `dashboard` on a free port of 127.0.0.1; returns its address.
fn start(dashboard: Dashboard) -> SocketAddr {
    let (sender, receiver) = mpsc::channel();
    thread::spawn(move || {
        let address = "127.0.0.1:0".parse().expect("address");
        run(address, dashboard, move |bound| {
            sender.send(bound).expect("test waits")
        })
        .expect("the server runs");
    });
    receiver
        .recv_timeout(Duration::from_secs(10))
        .expect("the server bound a port")
}

fn agent() -> ureq::Agent {
    ureq::AgentBuilder::new()
        .timeout_connect(Duration::from_secs(5))
        .timeout_read(Duration::from_secs(10))
        .build()
}

/// A server-sent event: its name and data.
#[derive(Debug)]
struct Received {
    event: String,
    data: Value,
}

/// Reads events from an SSE body.
struct Events {
    reader: BufReader<Box<dyn Read + Send + Sync + 'static>>,
}

impl Events {
    fn open(address: SocketAddr) -> Self {
        let response = agent()
            .get(&format!("http://{address}/events"))
            .call()
            .expect("GET /events");
        assert_eq!(response.status(), 200);
        assert_eq!(response.content_type(), "text/event-stream");
        Events {
            reader: BufReader::new(response.into_reader()),
        }
    }

    /// The next event (comments, the keep-alives, are skipped); `None` at the stream's end.
    fn next(&mut self) -> Option<Received> {
        let (mut event, mut data) = (String::new(), String::new());
        loop {
            let mut line = String::new();
            if self.reader.read_line(&mut line).expect("read the stream") == 0 {
                return None;
            }
            let line = line.trim_end_matches(['\r', '\n']);
            if line.is_empty() {
                if !event.is_empty() {
                    let data = serde_json::from_str(&data).expect("JSON data");
                    return Some(Received { event, data });
                }
            } else if let Some(name) = line.strip_prefix("event: ") {
                event = name.to_owned();
            } else if let Some(text) = line.strip_prefix("data: ") {
                data.push_str(text);
            }
        }
    }
}

fn get(address: SocketAddr, path: &str) -> (u16, String, String) {
    match agent().get(&format!("http://{address}{path}")).call() {
        Ok(response) => {
            let status = response.status();
            let content_type = response.content_type().to_owned();
            (
                status,
                content_type,
                response.into_string().expect("a text body"),
            )
        }
        Err(ureq::Error::Status(status, response)) => {
            (status, response.content_type().to_owned(), String::new())
        }
        Err(error) => panic!("GET {path}: {error}"),
    }
}

fn mountain_dashboard(speedup: f64) -> Dashboard {
    let replay = ParsedReplay::from(support::mountain_road_replay());
    let settings = DashboardSettings {
        speedup,
        ..DashboardSettings::default()
    };
    Dashboard::new("mountain road", replay, settings).expect("dashboard")
}

#[test]
fn the_page_and_its_assets_are_served_from_the_binary() {
    let address = start(mountain_dashboard(1.0));
    let (status, content_type, page) = get(address, "/");
    assert_eq!((status, content_type.as_str()), (200, "text/html"));
    assert!(page.contains(r#"<script src="/dashboard.js"></script>"#));
    let (status, content_type, script) = get(address, "/dashboard.js");
    assert_eq!((status, content_type.as_str()), (200, "text/javascript"));
    assert!(script.contains(r#"new EventSource("/events")"#));
    let (status, content_type, style) = get(address, "/dashboard.css");
    assert_eq!((status, content_type.as_str()), (200, "text/css"));
    // Nothing comes from elsewhere: the only absolute URL is the SVG namespace's name.
    for (name, text) in [("page", &page), ("script", &script), ("style", &style)] {
        let outside = text.replace("http://www.w3.org/2000/svg", "");
        assert!(
            !outside.contains("http://")
                && !outside.contains("https://")
                && !outside.contains("//cdn"),
            "{name} refers to another site"
        );
    }
    assert_eq!(get(address, "/missing").0, 404);
}

#[test]
fn the_stream_plays_the_replay_and_survives_a_client_that_goes_away() {
    let replay = support::mountain_road_replay();
    let samples = replay.samples.len();
    let dashboard = mountain_dashboard(200.0);
    let address = start(dashboard.clone());

    // A client reads the header and three frames, then goes away.
    let mut events = Events::open(address);
    let header = events.next().expect("a header event");
    assert_eq!(header.event, "header");
    assert_eq!(header.data["sample_count"], samples);
    assert_eq!(header.data["label"], replay.header.label.as_str());
    assert_eq!(header.data["problem_count"], 0);
    let mut indices = Vec::new();
    while indices.len() < 3 {
        let frame = events.next().expect("a frame event");
        assert_eq!(frame.event, "frame");
        indices.push(frame.data["index"].as_u64().expect("an index"));
    }
    assert_eq!(indices[0], 0);
    assert!(
        indices.windows(2).all(|pair| pair[0] < pair[1]),
        "{indices:?}"
    );
    assert_eq!(dashboard.active_streams(), 1);
    drop(events);

    // Its stream's task notices at its next frame and ends.
    let since = Instant::now();
    while dashboard.active_streams() > 0 {
        assert!(
            since.elapsed() < Duration::from_secs(10),
            "the stream of a closed connection still plays"
        );
        thread::sleep(Duration::from_millis(20));
    }

    // The server serves on: a new client gets the whole replay, to its last sample.
    let mut events = Events::open(address);
    assert_eq!(events.next().expect("header").event, "header");
    let mut states = std::collections::BTreeSet::new();
    let mut last_index = None;
    loop {
        let event = events.next().expect("the stream ends with an end event");
        match event.event.as_str() {
            "frame" => {
                let index = event.data["index"].as_u64().expect("index");
                assert!(last_index.map_or(true, |last| index > last));
                last_index = Some(index);
                let cue = &event.data["cue"];
                let state = cue["state"].as_str().expect("state").to_owned();
                if state == "release" {
                    assert!(cue["distance_m"].as_f64().expect("distance") >= 0.0);
                    assert!(cue["target_speed_kmh"].as_f64().expect("target") >= 0.0);
                    assert!(
                        event.data["ahead"]["profile"]
                            .as_array()
                            .expect("strip")
                            .len()
                            >= 2
                    );
                }
                states.insert(state);
            }
            "end" => break,
            other => panic!("unexpected event {other}"),
        }
    }
    assert_eq!(last_index, Some(samples as u64 - 1));
    for state in ["no_advice", "clear", "release"] {
        assert!(states.contains(state), "no {state} cue in {states:?}");
    }
    assert!(events.next().is_none(), "the stream closes after end");
}

#[test]
fn a_replay_with_bad_lines_is_played_and_its_problems_named() {
    let replay = support::mountain_road_replay();
    let mut lines = vec![header_line(&replay.header)];
    lines.extend(replay.samples[..50].iter().map(sample_line));
    lines[3] = "{\"time_s\": oops}".into();
    lines[7] = "[]".into();
    let parsed = parse_replay(&lines.join("\n"));
    let settings = DashboardSettings {
        speedup: 100.0,
        ..DashboardSettings::default()
    };
    let address = start(Dashboard::new("drive.jsonl", parsed, settings).expect("dashboard"));
    let mut events = Events::open(address);
    let header = events.next().expect("header");
    assert_eq!(header.data["problem_count"], 2);
    let problems: Vec<&str> = header.data["problems"]
        .as_array()
        .expect("problems")
        .iter()
        .map(|p| p.as_str().expect("text"))
        .collect();
    assert!(
        problems[0].starts_with("drive.jsonl: line 4: not JSON"),
        "{problems:?}"
    );
    assert_eq!(
        problems[1],
        "drive.jsonl: line 8: expected a JSON object, found an array"
    );
    let mut frames = 0;
    while let Some(event) = events.next() {
        if event.event == "end" {
            break;
        }
        frames += 1;
        assert!(event.data["index"].as_u64().expect("index") < 48);
    }
    assert!(frames >= 2, "{frames} frames");
}
