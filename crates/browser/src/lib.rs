//! Test support: Debian's headless Chromium driven by chromedriver (W3C WebDriver over
//! HTTP on 127.0.0.1), for the browser tests of the driver display and the validation
//! report. Needs /usr/bin/chromium and /usr/bin/chromedriver (`apt-get install -y chromium
//! chromium-driver`); the tests that use it are ignored by default and `.ci/run` runs them
//! with `-- --ignored`.

use std::fs;
use std::io::Cursor;
use std::net::TcpListener;
use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::thread;
use std::time::{Duration, Instant};

use serde_json::{json, Value};

/// Debian's Chromium.
pub const CHROMIUM: &str = "/usr/bin/chromium";
/// Debian's chromedriver.
pub const CHROMEDRIVER: &str = "/usr/bin/chromedriver";

/// chromedriver on a free port, ended when dropped.
pub struct Driver {
    child: Child,
    base: String,
    agent: ureq::Agent,
}

impl Driver {
    /// Starts chromedriver on a free port and waits until it is ready (panics if the
    /// programs are missing or it does not get ready in 20 s).
    pub fn start() -> Self {
        for program in [CHROMIUM, CHROMEDRIVER] {
            assert!(
                Path::new(program).exists(),
                "{program} is missing: apt-get install -y chromium chromium-driver"
            );
        }
        let port = TcpListener::bind("127.0.0.1:0")
            .expect("a free port")
            .local_addr()
            .expect("addr")
            .port();
        let child = Command::new(CHROMEDRIVER)
            .arg(format!("--port={port}"))
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .expect("chromedriver starts");
        let agent = ureq::AgentBuilder::new()
            .timeout(Duration::from_secs(60))
            .build();
        let driver = Driver {
            child,
            base: format!("http://127.0.0.1:{port}"),
            agent,
        };
        let since = Instant::now();
        loop {
            let ready = driver
                .agent
                .get(&format!("{}/status", driver.base))
                .call()
                .ok()
                .and_then(|response| response.into_string().ok())
                .and_then(|text| serde_json::from_str::<Value>(&text).ok())
                .is_some_and(|status| status["value"]["ready"] == true);
            if ready {
                return driver;
            }
            assert!(
                since.elapsed() < Duration::from_secs(20),
                "chromedriver did not get ready"
            );
            thread::sleep(Duration::from_millis(100));
        }
    }

    /// A WebDriver command; its `value` (panics on an error reply).
    pub fn request(&self, method: &str, path: &str, body: Option<Value>) -> Value {
        let request = self.agent.request(method, &format!("{}{path}", self.base));
        let response = match body {
            Some(body) => request
                .set("Content-Type", "application/json")
                .send_string(&body.to_string()),
            None => request.call(),
        };
        match response {
            Ok(response) => {
                let text = response.into_string().expect("a reply from chromedriver");
                serde_json::from_str::<Value>(&text).expect("JSON from chromedriver")["value"]
                    .take()
            }
            Err(ureq::Error::Status(status, response)) => {
                panic!(
                    "{method} {path}: {status} {}",
                    response.into_string().unwrap_or_default()
                )
            }
            Err(error) => panic!("{method} {path}: {error}"),
        }
    }

    /// A headless Chromium session with a fresh profile.
    pub fn session(&self, profile: &Path) -> Session<'_> {
        let args = [
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-quic",
            "--no-first-run",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            "--window-size=1280,800",
            "--hide-scrollbars",
        ];
        let mut args: Vec<String> = args.iter().map(|arg| arg.to_string()).collect();
        args.push(format!("--user-data-dir={}", profile.display()));
        let capabilities = json!({"capabilities": {"alwaysMatch": {
            "browserName": "chrome",
            "goog:chromeOptions": {"binary": CHROMIUM, "args": args},
        }}});
        let value = self.request("POST", "/session", Some(capabilities));
        let id = value["sessionId"]
            .as_str()
            .expect("a session id")
            .to_owned();
        Session { driver: self, id }
    }
}

impl Drop for Driver {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// A browser session, deleted when dropped.
pub struct Session<'a> {
    driver: &'a Driver,
    id: String,
}

impl Session<'_> {
    /// Loads `url` (returns when the page has loaded).
    pub fn open(&self, url: &str) {
        self.driver.request(
            "POST",
            &format!("/session/{}/url", self.id),
            Some(json!({"url": url})),
        );
    }

    /// Runs `script` (a function body) in the page and returns its value.
    pub fn script(&self, script: &str) -> Value {
        self.driver.request(
            "POST",
            &format!("/session/{}/execute/sync", self.id),
            Some(json!({"script": script, "args": []})),
        )
    }

    /// Takes a screenshot of the window, writes it to `path` and returns the PNG.
    pub fn screenshot(&self, path: &Path) -> Vec<u8> {
        let value = self
            .driver
            .request("GET", &format!("/session/{}/screenshot", self.id), None);
        let png = base64_decode(value.as_str().expect("base64 text"));
        assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n", "a PNG");
        fs::write(path, &png).expect("write the screenshot");
        eprintln!("screenshot: {}", path.display());
        png
    }
}

impl Drop for Session<'_> {
    fn drop(&mut self) {
        let _ = self
            .driver
            .agent
            .delete(&format!("{}/session/{}", self.driver.base, self.id))
            .call();
    }
}

/// Standard base64 (RFC 4648, with padding), as WebDriver sends screenshots.
pub fn base64_decode(text: &str) -> Vec<u8> {
    let value = |byte: u8| match byte {
        b'A'..=b'Z' => byte - b'A',
        b'a'..=b'z' => byte - b'a' + 26,
        b'0'..=b'9' => byte - b'0' + 52,
        b'+' => 62,
        b'/' => 63,
        other => panic!("not base64: {other}"),
    };
    let bytes: Vec<u8> = text
        .bytes()
        .filter(|byte| !byte.is_ascii_whitespace())
        .collect();
    let mut out = Vec::with_capacity(bytes.len() / 4 * 3);
    for quad in bytes.chunks(4) {
        let data: Vec<u8> = quad
            .iter()
            .copied()
            .filter(|&byte| byte != b'=')
            .map(value)
            .collect();
        let word = data
            .iter()
            .fold(0u32, |word, &six| (word << 6) | u32::from(six))
            << (6 * (4 - data.len()));
        out.extend_from_slice(&word.to_be_bytes()[1..data.len()]);
    }
    out
}

/// What a screenshot holds, to tell a drawn page from a blank one.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PixelStatistics {
    /// Width, px.
    pub width: u32,
    /// Height, px.
    pub height: u32,
    /// Mean luma (Rec. 601: 0.299 R + 0.587 G + 0.114 B), 0 to 255.
    pub mean_luma: f64,
    /// Variance of the luma over the pixels, 255².
    pub luma_variance: f64,
    /// Share of pixels that are not the most common colour, 0 to 1.
    pub non_background_share: f64,
}

/// The pixel statistics of an 8-bit RGB or RGBA PNG (as WebDriver screenshots are).
pub fn pixel_statistics(png_bytes: &[u8]) -> Result<PixelStatistics, String> {
    let mut decoder = png::Decoder::new(Cursor::new(png_bytes));
    decoder.set_transformations(png::Transformations::EXPAND);
    let mut reader = decoder.read_info().map_err(|error| error.to_string())?;
    let mut buffer = vec![0; reader.output_buffer_size()];
    let frame = reader
        .next_frame(&mut buffer)
        .map_err(|error| error.to_string())?;
    let channels = match (frame.color_type, frame.bit_depth) {
        (png::ColorType::Rgb, png::BitDepth::Eight) => 3,
        (png::ColorType::Rgba, png::BitDepth::Eight) => 4,
        other => return Err(format!("not an 8-bit RGB(A) PNG: {other:?}")),
    };
    let pixels: Vec<&[u8]> = buffer[..frame.buffer_size()]
        .chunks_exact(channels)
        .collect();
    if pixels.is_empty() {
        return Err("a PNG without pixels".to_owned());
    }
    let luma = |pixel: &[u8]| {
        0.299 * f64::from(pixel[0]) + 0.587 * f64::from(pixel[1]) + 0.114 * f64::from(pixel[2])
    };
    let count = pixels.len() as f64;
    let mean_luma = pixels.iter().map(|pixel| luma(pixel)).sum::<f64>() / count;
    let luma_variance = pixels
        .iter()
        .map(|pixel| (luma(pixel) - mean_luma).powi(2))
        .sum::<f64>()
        / count;
    let mut colours = std::collections::HashMap::new();
    for pixel in &pixels {
        *colours.entry(&pixel[..3]).or_insert(0_usize) += 1;
    }
    let background = colours.values().copied().max().unwrap_or(0);
    Ok(PixelStatistics {
        width: frame.width,
        height: frame.height,
        mean_luma,
        luma_variance,
        non_background_share: 1.0 - background as f64 / count,
    })
}

#[cfg(test)]
mod tests {
    use super::{base64_decode, pixel_statistics};

    #[test]
    fn base64_decodes_the_rfc_4648_vectors() {
        for (text, plain) in [
            ("", ""),
            ("Zg==", "f"),
            ("Zm8=", "fo"),
            ("Zm9v", "foo"),
            ("Zm9vYg==", "foob"),
            ("Zm9vYmE=", "fooba"),
            ("Zm9vYmFy", "foobar"),
        ] {
            assert_eq!(base64_decode(text), plain.as_bytes(), "{text}");
        }
    }

    /// A PNG of `width` x `height` RGB pixels from `colour(x, y)`.
    fn png_of(width: u32, height: u32, colour: impl Fn(u32, u32) -> [u8; 3]) -> Vec<u8> {
        let mut bytes = Vec::new();
        let mut encoder = png::Encoder::new(&mut bytes, width, height);
        encoder.set_color(png::ColorType::Rgb);
        encoder.set_depth(png::BitDepth::Eight);
        let mut writer = encoder.write_header().expect("header");
        let mut data = Vec::with_capacity((3 * width * height) as usize);
        for y in 0..height {
            for x in 0..width {
                data.extend(colour(x, y));
            }
        }
        writer.write_image_data(&data).expect("data");
        drop(writer);
        bytes
    }

    #[test]
    fn a_blank_page_has_no_variance_and_a_half_black_one_the_closed_form() {
        let white = pixel_statistics(&png_of(40, 30, |_, _| [255, 255, 255])).expect("png");
        assert_eq!((white.width, white.height), (40, 30));
        assert!((white.mean_luma - 255.0).abs() < 1e-9);
        assert!(white.luma_variance.abs() < 1e-9);
        assert_eq!(white.non_background_share, 0.0);
        // Half black, half white: mean 127.5, variance 127.5².
        let half = pixel_statistics(&png_of(40, 30, |x, _| {
            if x < 20 {
                [0, 0, 0]
            } else {
                [255, 255, 255]
            }
        }))
        .expect("png");
        assert!((half.mean_luma - 127.5).abs() < 1e-9);
        assert!((half.luma_variance - 127.5 * 127.5).abs() < 1e-6);
        assert!((half.non_background_share - 0.5).abs() < 1e-12);
        assert!(pixel_statistics(b"not a png").is_err());
    }
}
