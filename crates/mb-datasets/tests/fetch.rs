//! The whole fetch path, offline: a bounded HTTP server on 127.0.0.1 serves an archive built
//! here; success and failure (checksum mismatch, connection dropped mid-body, 404) cases.

#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::io::{Read, Write};
use std::net::TcpListener;
use std::path::Path;
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use mb_datasets::manifest::{ArchiveKind, Manifest, ReadSettings, Source};
use mb_datasets::registry::{self, DatasetState};
use mb_datasets::{fetch, resolve, DatasetError, ProvenanceKind, Registry};

#[derive(Clone, Copy, PartialEq)]
enum Mode {
    Full,
    /// Announce the full length, send half, close.
    DropMidBody,
    NotFound,
}

/// Serve `body` to at most `max_requests` connections, then stop (or after 20 s).
fn serve(body: Vec<u8>, mode: Mode, max_requests: usize) -> (String, JoinHandle<usize>) {
    let listener = TcpListener::bind("127.0.0.1:0").unwrap();
    let addr = listener.local_addr().unwrap();
    listener.set_nonblocking(true).unwrap();
    let handle = std::thread::spawn(move || {
        let deadline = Instant::now() + Duration::from_secs(20);
        let mut served = 0;
        while served < max_requests && Instant::now() < deadline {
            match listener.accept() {
                Ok((mut stream, _)) => {
                    served += 1;
                    stream.set_nonblocking(false).unwrap();
                    stream
                        .set_read_timeout(Some(Duration::from_secs(5)))
                        .unwrap();
                    let mut req = Vec::new();
                    let mut buf = [0u8; 1024];
                    while !req.windows(4).any(|w| w == b"\r\n\r\n") {
                        match stream.read(&mut buf) {
                            Ok(0) | Err(_) => break,
                            Ok(n) => req.extend_from_slice(&buf[..n]),
                        }
                    }
                    let _ = match mode {
                        Mode::NotFound => stream.write_all(b"HTTP/1.1 404 Not Found\r\nContent-Length: 0\r\nConnection: close\r\n\r\n"),
                        Mode::Full | Mode::DropMidBody => {
                            let head = format!(
                                "HTTP/1.1 200 OK\r\nContent-Type: application/octet-stream\r\nContent-Length: {}\r\nConnection: close\r\n\r\n",
                                body.len()
                            );
                            let send = if mode == Mode::Full { &body[..] } else { &body[..body.len() / 2] };
                            stream.write_all(head.as_bytes()).and_then(|_| stream.write_all(send))
                        }
                    };
                    let _ = stream.flush();
                    let _ = stream.shutdown(std::net::Shutdown::Both);
                }
                Err(e) if e.kind() == std::io::ErrorKind::WouldBlock => {
                    std::thread::sleep(Duration::from_millis(5))
                }
                Err(_) => break,
            }
        }
        served
    });
    (format!("http://{addr}"), handle)
}

/// Three scans of a small uosr set (temperature in the 4th column), 300 points each.
fn scan_files() -> Vec<(String, Vec<u8>)> {
    let mut files = Vec::new();
    for s in 0..3 {
        let mut text = String::new();
        for i in 0..300 {
            let a = i as f64 * 0.05;
            text.push_str(&format!(
                "{:.3} {:.3} {:.3} {:.2}\n",
                100.0 * a.cos(),
                -150.0 + i as f64,
                400.0 + 50.0 * a.sin(),
                15.0 + s as f64
            ));
        }
        files.push((format!("set/scan{s:03}.3d"), text.into_bytes()));
        files.push((
            format!("set/scan{s:03}.pose"),
            format!("{}.0 0 0\n0 {} 0\n", s * 100, s * 10).into_bytes(),
        ));
    }
    files
}

fn tar_gz() -> Vec<u8> {
    let enc = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::fast());
    let mut b = tar::Builder::new(enc);
    for (name, data) in scan_files() {
        let mut h = tar::Header::new_gnu();
        h.set_size(data.len() as u64);
        h.set_mode(0o644);
        h.set_cksum();
        b.append_data(&mut h, name, &data[..]).unwrap();
    }
    b.into_inner().unwrap().finish().unwrap()
}

fn zip_bytes() -> Vec<u8> {
    let mut w = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
    let opts = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated);
    for (name, data) in scan_files() {
        w.start_file(name, opts).unwrap();
        w.write_all(&data).unwrap();
    }
    w.finish().unwrap().into_inner()
}

fn manifest(url: String, sha256: Option<String>, archive: ArchiveKind) -> Manifest {
    Manifest {
        name: "testset".into(),
        description: "test".into(),
        provenance: "built by the test".into(),
        format: "3dtk uosr, 4th column temperature".into(),
        units: "cm".into(),
        scan_count: 3,
        voxel_sizes: vec![0.1, 0.2],
        quick_voxel_sizes: vec![0.2],
        method_voxel_sizes: Default::default(),
        read: ReadSettings {
            reflectance_is_temperature: true,
        },
        source: Some(Source {
            url,
            mirrors: vec![],
            sha256,
            archive: Some(archive),
            verified: false,
            note: None,
        }),
        simulation: None,
        calibration: Vec::new(),
    }
}

fn sha(bytes: &[u8]) -> String {
    use sha2::Digest;
    mb_datasets::fetch::hex(&sha2::Sha256::digest(bytes))
}

/// Nothing in the final location and no work folder left.
fn assert_nothing_kept(cache: &Path) {
    assert!(
        !registry::real_dir(cache, "testset").exists(),
        "final location must stay empty"
    );
    let partial = registry::partial_dir(cache);
    if partial.exists() {
        let left: Vec<_> = std::fs::read_dir(&partial).unwrap().collect();
        assert!(left.is_empty(), "work folders left behind: {left:?}");
    }
}

#[test]
fn fetch_verifies_unpacks_reads_and_resolves_as_real() {
    let body = tar_gz();
    let (base, server) = serve(body.clone(), Mode::Full, 1);
    let m = manifest(
        format!("{base}/set.tar.gz"),
        Some(sha(&body)),
        ArchiveKind::TarGz,
    );
    let cache = tempfile::tempdir().unwrap();
    let seen = std::sync::Mutex::new(Vec::new());
    let scans = fetch(&m, cache.path(), &|got, total| {
        seen.lock().unwrap().push((got, total))
    })
    .unwrap();
    assert_eq!(server.join().unwrap(), 1);
    assert!(scans.ends_with("real/testset/set"), "{}", scans.display());
    assert!(scans.join("scan002.3d").is_file());
    let seen = seen.into_inner().unwrap();
    assert_eq!(
        seen.last(),
        Some(&(body.len() as u64, Some(body.len() as u64)))
    );
    assert!(registry::partial_dir(cache.path())
        .read_dir()
        .unwrap()
        .next()
        .is_none());
    // The cache ignores itself in git.
    assert_eq!(
        std::fs::read_to_string(cache.path().join(".gitignore"))
            .unwrap()
            .lines()
            .last(),
        Some("*")
    );

    // A second fetch is a no-op (the server is gone).
    assert_eq!(fetch(&m, cache.path(), &|_, _| {}).unwrap(), scans);

    let reg = Registry::from_manifests(vec![m], cache.path());
    assert_eq!(reg.list()[0].state, DatasetState::Present);
    let r = resolve("testset", &reg, cache.path(), false).unwrap();
    assert_eq!(r.provenance.kind, ProvenanceKind::Real);
    assert!(r.notice.is_none() && r.ground_truth.is_none());
    assert_eq!(r.ensemble.scans.len(), 3);
    assert_eq!(r.ensemble.point_count(), 900);
    let t = r.ensemble.scans[1]
        .cloud
        .temperature
        .as_ref()
        .expect("temperature column");
    assert!(t.iter().all(|&v| (v - 16.0).abs() < 1e-4));
    assert_eq!(r.voxel_sizes, vec![0.1, 0.2]);
    let q = resolve("testset", &reg, cache.path(), true).unwrap();
    assert_eq!(q.voxel_sizes, vec![0.2]);
}

#[test]
fn fetch_zip_without_checksum() {
    let body = zip_bytes();
    let (base, server) = serve(body, Mode::Full, 1);
    let m = manifest(format!("{base}/set.zip"), None, ArchiveKind::Zip);
    let cache = tempfile::tempdir().unwrap();
    let scans = fetch(&m, cache.path(), &|_, _| {}).unwrap();
    server.join().unwrap();
    assert!(scans.join("scan000.3d").is_file());
    let marker = std::fs::read_to_string(
        registry::real_dir(cache.path(), "testset").join(registry::FETCH_MARKER),
    )
    .unwrap();
    assert!(marker.contains("\"sha256_verified\":false"), "{marker}");
}

#[test]
fn checksum_mismatch_keeps_nothing() {
    let body = tar_gz();
    let (base, server) = serve(body, Mode::Full, 1);
    let m = manifest(
        format!("{base}/set.tar.gz"),
        Some("0".repeat(64)),
        ArchiveKind::TarGz,
    );
    let cache = tempfile::tempdir().unwrap();
    let e = fetch(&m, cache.path(), &|_, _| {}).unwrap_err();
    server.join().unwrap();
    assert!(matches!(e, DatasetError::ChecksumMismatch { .. }), "{e}");
    assert!(e.to_string().contains("nothing was kept"));
    assert_nothing_kept(cache.path());
}

#[test]
fn connection_dropped_mid_body_keeps_nothing() {
    let body = tar_gz();
    let (base, server) = serve(body.clone(), Mode::DropMidBody, 3);
    // No checksum recorded: the length check alone must catch the truncation.
    let m = manifest(format!("{base}/set.tar.gz"), None, ArchiveKind::TarGz);
    let cache = tempfile::tempdir().unwrap();
    let e = fetch(&m, cache.path(), &|_, _| {}).unwrap_err();
    drop(server);
    assert!(
        matches!(
            e,
            DatasetError::Truncated { .. } | DatasetError::Download { .. }
        ),
        "unexpected error: {e}"
    );
    assert_nothing_kept(cache.path());
}

#[test]
fn http_404_and_dead_mirror_fall_through_and_report_both() {
    let (base, server) = serve(Vec::new(), Mode::NotFound, 1);
    let mut m = manifest(format!("{base}/missing.tar.gz"), None, ArchiveKind::TarGz);
    // A closed port as mirror.
    let closed = TcpListener::bind("127.0.0.1:0")
        .unwrap()
        .local_addr()
        .unwrap();
    m.source.as_mut().unwrap().mirrors = vec![format!("http://{closed}/x.tar.gz")];
    let cache = tempfile::tempdir().unwrap();
    let e = fetch(&m, cache.path(), &|_, _| {}).unwrap_err();
    server.join().unwrap();
    let text = e.to_string();
    assert!(matches!(e, DatasetError::AllSourcesFailed { .. }), "{text}");
    assert!(
        text.contains("404") && text.contains("missing.tar.gz") && text.contains("x.tar.gz"),
        "{text}"
    );
    assert_nothing_kept(cache.path());
}

#[test]
fn archive_without_scans_is_rejected() {
    let enc = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::fast());
    let mut b = tar::Builder::new(enc);
    let mut h = tar::Header::new_gnu();
    h.set_size(5);
    h.set_mode(0o644);
    h.set_cksum();
    b.append_data(&mut h, "readme.txt", &b"hello"[..]).unwrap();
    let body = b.into_inner().unwrap().finish().unwrap();
    let (base, server) = serve(body, Mode::Full, 1);
    let m = manifest(format!("{base}/set.tar.gz"), None, ArchiveKind::TarGz);
    let cache = tempfile::tempdir().unwrap();
    let e = fetch(&m, cache.path(), &|_, _| {}).unwrap_err();
    server.join().unwrap();
    assert!(matches!(e, DatasetError::ArchiveLayout { .. }), "{e}");
    assert_nothing_kept(cache.path());
}

/// A download without a manifest checksum is trusted on first use: its digest is recorded
/// (with a warning), a later download of the same bytes passes silently, and one of other
/// bytes is refused, keeping nothing.
#[test]
fn first_unverified_download_is_recorded_and_checked_afterwards() {
    use mb_datasets::{fetch_with, trust};
    let body = tar_gz();
    let cache = tempfile::tempdir().unwrap();
    let warnings = std::sync::Mutex::new(Vec::<String>::new());
    let warn = |w: &str| warnings.lock().unwrap().push(w.to_string());
    let record = trust::record_path(cache.path(), "testset");

    // A failed first download records nothing.
    let (base, server) = serve(body.clone(), Mode::DropMidBody, 3);
    let m = manifest(format!("{base}/set.tar.gz"), None, ArchiveKind::TarGz);
    fetch_with(&m, cache.path(), &|_, _| {}, &warn).unwrap_err();
    drop(server);
    assert!(!record.exists(), "a failed download must not be trusted");

    let (base, server) = serve(body.clone(), Mode::Full, 1);
    let m = manifest(format!("{base}/set.tar.gz"), None, ArchiveKind::TarGz);
    fetch_with(&m, cache.path(), &|_, _| {}, &warn).unwrap();
    server.join().unwrap();
    let text = std::fs::read_to_string(&record).unwrap();
    assert_eq!(text, format!("{}  {base}/set.tar.gz\n", sha(&body)));
    {
        let w = warnings.lock().unwrap();
        assert_eq!(w.len(), 1, "{w:?}");
        assert!(w[0].contains("trusting it on first use"), "{}", w[0]);
        assert!(w[0].contains(&sha(&body)), "{}", w[0]);
    }

    // The same bytes again (the data removed from the cache): accepted, no warning.
    std::fs::remove_dir_all(registry::real_dir(cache.path(), "testset")).unwrap();
    let (base, server) = serve(body.clone(), Mode::Full, 1);
    let m = manifest(format!("{base}/set.tar.gz"), None, ArchiveKind::TarGz);
    fetch_with(&m, cache.path(), &|_, _| {}, &warn).unwrap();
    server.join().unwrap();
    assert_eq!(warnings.lock().unwrap().len(), 1);

    // Other bytes: refused against the record, nothing kept, the record unchanged.
    std::fs::remove_dir_all(registry::real_dir(cache.path(), "testset")).unwrap();
    let other = zip_bytes();
    let (base, server) = serve(other.clone(), Mode::Full, 1);
    let m = manifest(format!("{base}/set.zip"), None, ArchiveKind::Zip);
    let e = fetch_with(&m, cache.path(), &|_, _| {}, &warn).unwrap_err();
    server.join().unwrap();
    let msg = e.to_string();
    assert!(
        matches!(e, DatasetError::TrustedChecksumMismatch { .. }),
        "{msg}"
    );
    assert!(
        msg.contains(&sha(&body)) && msg.contains(&sha(&other)) && msg.contains("first use"),
        "{msg}"
    );
    assert!(msg.contains(&record.display().to_string()), "{msg}");
    assert_nothing_kept(cache.path());
    assert_eq!(std::fs::read_to_string(&record).unwrap(), text);

    // A damaged record is reported with its path and line.
    std::fs::write(&record, "not-a-digest\n").unwrap();
    let e = trust::check(cache.path(), "testset", "u", &sha(&body)).unwrap_err();
    assert!(e.to_string().contains("line 1"), "{e}");
}
