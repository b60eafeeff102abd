//! The page in a real browser (issue 6, point 3): Debian's headless Chromium driven by
//! chromedriver (W3C WebDriver over HTTP on 127.0.0.1, the client in `rtdas-browser`)
//! loads the dashboard served in-process, waits for the advisor's cues and checks what the
//! DOM shows against the replay: the no-advice state, a release countdown (distance,
//! seconds, target speed and reason), the release being due, and a replay file's bad
//! lines. Screenshots are kept in `target/dashboard-browser/`.
//!
//! Needs /usr/bin/chromium and /usr/bin/chromedriver (`apt-get install -y chromium
//! chromium-driver`), hence ignored by default; CI runs it with
//! `cargo test -p rtdas-dashboard --test browser -- --ignored`.

mod support;

use std::fs;
use std::net::SocketAddr;
use std::path::PathBuf;
use std::sync::mpsc;
use std::thread;
use std::time::{Duration, Instant};

use rtdas_advisor::Advisory;
use rtdas_browser::{Driver, Session};
use rtdas_dashboard::server::run;
use rtdas_dashboard::{
    header_line, parse_replay, sample_line, Dashboard, DashboardSettings, ParsedReplay, Replay,
};
use serde_json::Value;

const ROUTE: &str = "andorra-la-vella--sant-julia-de-loria";

/// Longest wait for one state of the page.
const PATIENCE: Duration = Duration::from_secs(60);

/// Starts a dashboard on a free port of 127.0.0.1.
fn serve(source: &str, replay: ParsedReplay, speedup: f64) -> SocketAddr {
    let settings = DashboardSettings {
        speedup,
        ..DashboardSettings::default()
    };
    let dashboard = Dashboard::new(source, replay, settings).expect("dashboard");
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
        .expect("the dashboard bound a port")
}

/// What the page shows: the cue's state and texts, the frame drawn, the banner.
fn shown(session: &Session<'_>) -> Value {
    session.script(
            "const text = (id) => document.getElementById(id).textContent;
             if (!window.dashboard) return null;
             return {state: document.getElementById('cue').dataset.state,
                     index: dashboard.drawn ? dashboard.drawn.index : null,
                     headline: text('cue-headline'), distance: text('cue-distance'),
                     time: text('cue-time'), target: text('cue-target'),
                     reason: text('cue-reason'), detail: text('cue-detail'),
                     speed: text('speed'), advised: text('advised'),
                     attribution: text('attribution'),
                     problems: document.getElementById('problems').hidden ? '' : text('problems'),
                     critical_marks: document.querySelectorAll('#strip .critical-line').length,
                     profile_lines: document.querySelectorAll('#strip line[class^=profile-]').length};",
    )
}

/// Waits until the page shows a state accepted by `wanted`, then pauses its drawing.
fn pause_at(session: &Session<'_>, what: &str, wanted: impl Fn(&Value) -> bool) -> Value {
    let since = Instant::now();
    loop {
        let shown = shown(session);
        if !shown.is_null() && wanted(&shown) {
            session.script("dashboard.pause();");
            // What is drawn now (a frame may have come between the two scripts).
            return self::shown(session);
        }
        assert!(
            since.elapsed() < PATIENCE,
            "the page never showed {what}; last: {shown}"
        );
        thread::sleep(Duration::from_millis(15));
    }
}

fn screenshots_dir() -> PathBuf {
    let dir = support::root().join("target/dashboard-browser");
    fs::create_dir_all(&dir).expect("target/dashboard-browser");
    dir
}

/// The replay file of the first `count` samples of `replay`, lines 4 and 9 broken.
fn broken_file(replay: &Replay, count: usize) -> String {
    let mut lines = vec![header_line(&replay.header)];
    lines.extend(replay.samples[..count].iter().map(sample_line));
    lines[3] = "{\"time_s\": 0.3, \"offset_m\": }".into();
    lines[8] = lines[8].replace("\"speed_mps\"", "\"speed_kmh\"");
    lines.join("\n")
}

#[test]
#[ignore = "needs Debian's chromium and chromium-driver; CI runs it with --ignored"]
fn the_page_shows_the_advisors_cues_in_headless_chromium() {
    let replay = support::andorra_replay(ROUTE);
    let dir = screenshots_dir();
    let driver = Driver::start();
    let profile =
        std::env::temp_dir().join(format!("rtdas-dashboard-browser-{}", std::process::id()));
    let _ = fs::remove_dir_all(&profile);

    // The drive at five times real time: the first release countdown comes at 3.4 s of
    // driving, its release is due at 5.6 s.
    let fast = serve(ROUTE, ParsedReplay::from(replay.clone()), 5.0);
    {
        let session = driver.session(&profile.join("fast"));
        session.open(&format!("http://{fast}/"));
        let shown = pause_at(&session, "a release countdown", |shown| {
            shown["state"] == "release"
                && shown["distance"]
                    .as_str()
                    .is_some_and(|d| d.starts_with("in ") && d.ends_with(" m"))
        });
        eprintln!("release countdown: {shown}");
        assert_eq!(shown["state"], "release");
        assert_eq!(shown["headline"], "Release the gas");
        // The texts are those of the sample drawn.
        let index = shown["index"].as_u64().expect("a frame index") as usize;
        let Advisory::ReleaseGas(release) = &replay.samples[index].advisory else {
            panic!(
                "sample {index} is not a release cue: {:?}",
                replay.samples[index].advisory
            );
        };
        let distance_m: f64 = shown["distance"]
            .as_str()
            .expect("text")
            .trim_start_matches("in ")
            .trim_end_matches(" m")
            .parse()
            .expect("metres");
        assert!(
            (distance_m - release.distance_to_release_m).abs() <= 5.0,
            "{distance_m} m shown, {release:?}"
        );
        let time_s: f64 = shown["time"]
            .as_str()
            .expect("text")
            .trim_end_matches(" s")
            .parse()
            .expect("seconds");
        assert!(
            (time_s - release.time_to_release_s).abs() <= 0.5,
            "{time_s} s shown, {release:?}"
        );
        let target_kmh: f64 = shown["target"]
            .as_str()
            .expect("text")
            .parse()
            .expect("km/h");
        assert_eq!(target_kmh, (release.critical_speed_mps * 3.6).round());
        assert_eq!(
            shown["reason"],
            rtdas_dashboard::kind_label(release.critical_kind)
        );
        assert!(shown["detail"]
            .as_str()
            .is_some_and(|detail| !detail.is_empty()));
        assert!(shown["attribution"]
            .as_str()
            .is_some_and(|text| text.contains("OpenStreetMap contributors")));
        assert!(
            shown["profile_lines"]
                .as_u64()
                .is_some_and(|lines| lines >= 2),
            "{shown}"
        );
        assert!(
            shown["critical_marks"]
                .as_u64()
                .is_some_and(|marks| marks >= 1),
            "{shown}"
        );
        session.screenshot(&dir.join("release-countdown.png"));
        session.script("dashboard.resume();");

        let shown = pause_at(&session, "the release due", |shown| {
            shown["state"] == "release_due"
        });
        eprintln!("release due: {shown}");
        assert_eq!(shown["headline"], "Release the gas");
        assert_eq!(shown["distance"], "now");
        assert!(shown["time"]
            .as_str()
            .is_some_and(|text| text.starts_with("coast to ")));
        session.screenshot(&dir.join("release-due.png"));
    }

    // Twenty times slower than real time: the advisor's first 0.2 s without a horizon
    // last 4 s on the page.
    let slow = serve(ROUTE, ParsedReplay::from(replay.clone()), 0.05);
    {
        let session = driver.session(&profile.join("slow"));
        session.open(&format!("http://{slow}/"));
        let shown = pause_at(&session, "no advice", |shown| {
            shown["state"] == "no_advice" && !shown["index"].is_null()
        });
        eprintln!("no advice: {shown}");
        let Advisory::NoAdvice(no_advice) = &replay.samples[0].advisory else {
            panic!(
                "the drive starts with advice: {:?}",
                replay.samples[0].advisory
            );
        };
        assert_eq!(shown["headline"], "No advice");
        assert_eq!(
            shown["time"],
            rtdas_dashboard::no_advice_title(no_advice.reason)
        );
        assert_eq!(shown["detail"], no_advice.detail.as_str());
        session.screenshot(&dir.join("no-advice.png"));
    }

    // A replay file with two bad lines: the page names them, and plays the rest.
    let parsed = parse_replay(&broken_file(&replay, 200));
    assert_eq!(parsed.problems.len(), 2);
    let broken = serve("broken.jsonl", parsed, 5.0);
    {
        let session = driver.session(&profile.join("broken"));
        session.open(&format!("http://{broken}/"));
        let shown = pause_at(&session, "the bad lines", |shown| {
            shown["problems"]
                .as_str()
                .is_some_and(|text| !text.is_empty())
                && !shown["index"].is_null()
        });
        eprintln!("bad lines: {shown}");
        let problems = shown["problems"].as_str().expect("text");
        assert!(problems.contains("2 bad lines"), "{problems}");
        assert!(
            problems.contains("broken.jsonl: line 4: not JSON"),
            "{problems}"
        );
        assert!(
            problems.contains("broken.jsonl: line 9: speed_kmh: unknown field `speed_kmh`"),
            "{problems}"
        );
        session.screenshot(&dir.join("bad-lines.png"));
    }
    let _ = fs::remove_dir_all(&profile);
}
