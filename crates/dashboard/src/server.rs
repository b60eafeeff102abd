//! The IO edge: an axum server with the page (embedded in the binary) and one server-sent
//! event stream per connection that plays the replay from its start.
//!
//! Routes: `/` (the page), `/dashboard.css`, `/dashboard.js`, `/events` (the stream:
//! one `header` event, then `frame` events with [`crate::DisplayFrame`]s, then `end`).
//! Each stream is a task writing into a bounded channel; when the page goes away the
//! channel closes and the task ends at its next frame, so a disconnect costs nothing and
//! the server serves on.

use std::convert::Infallible;
use std::io;
use std::net::SocketAddr;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};

use axum::extract::State;
use axum::http::header::{CACHE_CONTROL, CONTENT_TYPE};
use axum::response::sse::{Event, KeepAlive, Sse};
use axum::response::IntoResponse;
use axum::routing::get;
use axum::Router;
use futures_util::stream::{self, Stream};
use tokio::net::TcpListener;
use tokio::sync::mpsc;

use crate::page_header::page_header;
use crate::parse::ParsedReplay;
use crate::playback::{Playback, SpeedupError};
use crate::view::{display_frame, ViewSettings};

/// The page.
const INDEX_HTML: &str = include_str!("../assets/index.html");
/// Its style sheet.
const DASHBOARD_CSS: &str = include_str!("../assets/dashboard.css");
/// Its script.
const DASHBOARD_JS: &str = include_str!("../assets/dashboard.js");

/// Shortest wall time between two sends of one stream, s (at most 30 batches a second).
const MIN_SEND_INTERVAL_S: f64 = 1.0 / 30.0;

/// Events waiting for a slow page, per stream.
const CHANNEL_CAPACITY: usize = 64;

/// How the dashboard plays.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DashboardSettings {
    /// Replay speed over real time.
    pub speedup: f64,
    /// The strip's window.
    pub view: ViewSettings,
}

impl Default for DashboardSettings {
    /// Real time, the default window.
    fn default() -> Self {
        DashboardSettings {
            speedup: 1.0,
            view: ViewSettings::default(),
        }
    }
}

struct Shared {
    source: String,
    replay: ParsedReplay,
    settings: DashboardSettings,
    active_streams: AtomicUsize,
}

/// A dashboard: a replay to play and how.
#[derive(Clone)]
pub struct Dashboard {
    shared: Arc<Shared>,
}

impl Dashboard {
    /// A dashboard playing `replay` (read from `source`, a name for people).
    pub fn new(
        source: impl Into<String>,
        replay: ParsedReplay,
        settings: DashboardSettings,
    ) -> Result<Self, SpeedupError> {
        if !(settings.speedup.is_finite() && settings.speedup > 0.0) {
            return Err(SpeedupError(settings.speedup));
        }
        Ok(Dashboard {
            shared: Arc::new(Shared {
                source: source.into(),
                replay,
                settings,
                active_streams: AtomicUsize::new(0),
            }),
        })
    }

    /// Event streams being played now.
    pub fn active_streams(&self) -> usize {
        self.shared.active_streams.load(Ordering::SeqCst)
    }

    /// The routes.
    pub fn router(&self) -> Router {
        Router::new()
            .route(
                "/",
                get(|| async { asset("text/html; charset=utf-8", INDEX_HTML) }),
            )
            .route(
                "/dashboard.css",
                get(|| async { asset("text/css; charset=utf-8", DASHBOARD_CSS) }),
            )
            .route(
                "/dashboard.js",
                get(|| async { asset("text/javascript; charset=utf-8", DASHBOARD_JS) }),
            )
            .route("/events", get(events))
            .with_state(self.clone())
    }
}

fn asset(content_type: &'static str, body: &'static str) -> impl IntoResponse {
    (
        [(CONTENT_TYPE, content_type), (CACHE_CONTROL, "no-store")],
        body,
    )
}

/// Serves the dashboard on `listener` until the process ends.
pub async fn serve(listener: TcpListener, dashboard: Dashboard) -> io::Result<()> {
    axum::serve(listener, dashboard.router()).await
}

/// Binds `address` (port 0: any free port), tells `on_bound` the address bound, and
/// serves until the process ends, on a runtime of its own (this blocks).
pub fn run(
    address: SocketAddr,
    dashboard: Dashboard,
    on_bound: impl FnOnce(SocketAddr),
) -> io::Result<()> {
    let runtime = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()?;
    runtime.block_on(async move {
        let listener = TcpListener::bind(address).await?;
        on_bound(listener.local_addr()?);
        serve(listener, dashboard).await
    })
}

/// `/events`: a new playback for this connection.
async fn events(
    State(dashboard): State<Dashboard>,
) -> Sse<impl Stream<Item = Result<Event, Infallible>>> {
    let (sender, receiver) = mpsc::channel(CHANNEL_CAPACITY);
    tokio::spawn(play(dashboard.shared.clone(), sender));
    let stream = stream::unfold(receiver, |mut receiver| async move {
        let event = receiver.recv().await?;
        Some((Ok(event), receiver))
    });
    Sse::new(stream).keep_alive(KeepAlive::default())
}

/// Counts a stream while it plays.
struct StreamCount<'a>(&'a AtomicUsize);

impl<'a> StreamCount<'a> {
    fn start(count: &'a AtomicUsize) -> Self {
        count.fetch_add(1, Ordering::SeqCst);
        StreamCount(count)
    }
}

impl Drop for StreamCount<'_> {
    fn drop(&mut self) {
        self.0.fetch_sub(1, Ordering::SeqCst);
    }
}

/// Plays the replay into `sender` until it ends or the page goes away.
async fn play(shared: Arc<Shared>, sender: mpsc::Sender<Event>) {
    let _count = StreamCount::start(&shared.active_streams);
    let replay = &shared.replay;
    let header = page_header(&shared.source, replay, shared.settings.speedup);
    let header = serde_json::to_string(&header).expect("the page header serialises");
    if sender
        .send(Event::default().event("header").data(header))
        .await
        .is_err()
    {
        return;
    }
    let Ok(mut playback) = Playback::new(&replay.samples, shared.settings.speedup) else {
        return; // checked in Dashboard::new
    };
    let start = Instant::now();
    while let Some(wait_s) = playback.wait_s(start.elapsed().as_secs_f64()) {
        tokio::time::sleep(Duration::from_secs_f64(wait_s.max(MIN_SEND_INTERVAL_S))).await;
        for index in playback.due(start.elapsed().as_secs_f64()) {
            let frame = display_frame(
                replay.header.as_ref(),
                index,
                &replay.samples[index],
                &shared.settings.view,
            );
            let data = serde_json::to_string(&frame).expect("a display frame serialises");
            if sender
                .send(Event::default().event("frame").data(data))
                .await
                .is_err()
            {
                return; // the page went away
            }
        }
    }
    let _ = sender.send(Event::default().event("end").data("{}")).await;
}
