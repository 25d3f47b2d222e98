//! No panic on any input: random and mutated bytes through every reader.

use std::path::PathBuf;

use super::las_read::write_las;
use super::pcd_read::{small_cloud, write_pcd};
use super::ply_read::{attr_cloud, big_endian_ply, sample_mesh};
use super::*;
use crate::bytes::{ByteSource, BLOCK_BYTES};

// ---------------------------------------------------------------------------------------------
// No panics on any input
// ---------------------------------------------------------------------------------------------

/// Feed bytes to every byte-level parser; returns how many accepted them.
fn all_readers(bytes: &[u8]) -> usize {
    let p = PathBuf::from("fuzz.bin");
    let mut ok = 0;
    let default = ReadOptions::default();
    let strict = ReadOptions {
        strict_nonfinite: true,
        ..ReadOptions::default()
    };
    let spec = |columns: &str, strict_nonfinite| ReadOptions {
        columns: Some(columns.into()),
        strict_nonfinite,
        ..ReadOptions::default()
    };
    let cases = [
        (InputFormat::Ply, default.clone()),
        (InputFormat::Pcd, default.clone()),
        (InputFormat::Pcd, strict.clone()),
        (InputFormat::Xyz, default.clone()),
        (InputFormat::Xyz, spec("x,y,z,_,intensity", true)),
        (InputFormat::Dtk, default.clone()),
        (InputFormat::Las, default.clone()),
        (InputFormat::Raw, spec("x,y,z,intensity", false)),
        (InputFormat::Raw, spec("x,y,z,r,g,b", true)),
    ];
    for (format, options) in &cases {
        let whole = read_bytes("fuzz.bin", *format, bytes, options);
        // The same bytes streamed in small chunks through tiny blocks give the same result.
        let streamed = PointStream::from_bytes(&p, *format, bytes.to_vec(), options, 7, 13)
            .and_then(|s| {
                let mut c = StreamCollector::new(&p, *format);
                for item in s {
                    c.push(item?);
                }
                c.finish()
            });
        match (&whole, &streamed) {
            (Ok(a), Ok(b)) => super::stream_chunks::assert_same(a, b, &format!("{format:?}")),
            (Err(a), Err(b)) => assert_eq!(a.to_string(), b.to_string(), "{format:?}"),
            _ => panic!(
                "{format:?}: whole {:?} but streamed {:?}",
                whole.as_ref().map(|l| l.ensemble.point_count()),
                streamed.as_ref().map(|l| l.ensemble.point_count())
            ),
        }
        ok += usize::from(whole.is_ok());
    }
    let mesh_src = ByteSource::new(
        &p,
        Box::new(std::io::Cursor::new(bytes.to_vec())),
        bytes.len() as u64,
        BLOCK_BYTES,
    );
    ok += usize::from(crate::ply::mesh::read_mesh(mesh_src).is_ok());
    ok += usize::from(dtk::parse_pose(&p, bytes).is_ok());
    ok += usize::from(dtk::parse_frames(&p, bytes).is_ok());
    ok
}

fn seed_files() -> Vec<Vec<u8>> {
    let d = tmp();
    let mut out = vec![big_endian_ply()];
    for f in [MeshFormat::PlyBinary, MeshFormat::PlyAscii] {
        let p = d.path().join("m.ply");
        write_mesh(&p, &sample_mesh(), f).unwrap();
        out.push(std::fs::read(&p).unwrap());
    }
    let p = d.path().join("c.ply");
    write_cloud_ply(&p, &attr_cloud(5), true).unwrap();
    out.push(std::fs::read(&p).unwrap());
    for data in [
        crate::pcd::header::Data::Ascii,
        crate::pcd::header::Data::Binary,
        crate::pcd::header::Data::Compressed,
    ] {
        out.push(write_pcd(&small_cloud(300), data, 30, 10));
    }
    out.push(b"1 x 2\n1 2 3 4 5 6 7 8\n9 10 11 12 13 14 15 16\n".to_vec());
    out.push(b"x,y,z,i\n1,2,3,4\n".to_vec());
    out.push(b"1 2 3\n4 5 6\n".to_vec());
    out.push(b"0 0 -1 0 0 1 0 0 1 0 0 0 100 0 0 1 2\n".to_vec());
    let p = d.path().join("g.las");
    write_las(&p, &[(500_000.0, 5_000_000.0, 1.0, 1, [1, 2, 3])]);
    out.push(std::fs::read(&p).unwrap());
    out
}

mod fuzz {
    use super::*;
    use proptest::prelude::*;
    use std::sync::OnceLock;

    fn seeds() -> &'static Vec<Vec<u8>> {
        static S: OnceLock<Vec<Vec<u8>>> = OnceLock::new();
        S.get_or_init(seed_files)
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 256, .. ProptestConfig::default() })]

        #[test]
        fn random_bytes_never_panic(bytes in proptest::collection::vec(any::<u8>(), 0..512)) {
            let _ = all_readers(&bytes);
        }

        #[test]
        fn random_headers_never_panic(prefix in prop::sample::select(vec![
            "ply\nformat ascii 1.0\n", "ply\nformat binary_little_endian 1.0\n",
            "ply\nformat binary_big_endian 1.0\n", "# .PCD v0.7\nVERSION 0.7\n", "1 x 3\n", "LASF",
        ]), tail in "[ -~\n]{0,200}", bin in proptest::collection::vec(any::<u8>(), 0..64)) {
            let mut b = prefix.as_bytes().to_vec();
            b.extend_from_slice(tail.as_bytes());
            b.extend_from_slice(&bin);
            let _ = all_readers(&b);
        }

        #[test]
        fn mutated_valid_files_never_panic(
            which in 0usize..64,
            edits in proptest::collection::vec((any::<prop::sample::Index>(), any::<u8>(), 0u8..4), 1..8),
            cut in any::<prop::sample::Index>(),
        ) {
            let seeds = seeds();
            let mut b = seeds[which % seeds.len()].clone();
            for (at, byte, kind) in edits {
                if b.is_empty() { break; }
                let i = at.index(b.len());
                match kind {
                    0 => b[i] = byte,
                    1 => b.insert(i, byte),
                    2 => { b.remove(i); }
                    _ => b[i] = b"0123456789 \n-.e"[usize::from(byte) % 15],
                }
            }
            let _ = all_readers(&b);
            let n = cut.index(b.len() + 1);
            let _ = all_readers(&b[..n]);
        }
    }

    #[test]
    fn seeds_are_accepted() {
        // The unmutated seeds parse (so mutations start from valid files).
        for (k, s) in seeds().iter().enumerate() {
            assert!(all_readers(s) > 0, "seed {k}");
        }
    }
}
