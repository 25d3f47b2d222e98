//! XYZ / CSV text: default layouts, header lines, column specs, located errors.

use nalgebra::Point3;

use super::*;

// ---------------------------------------------------------------------------------------------
// XYZ / CSV
// ---------------------------------------------------------------------------------------------

#[test]
fn xyz_default_specs_by_column_count() {
    let d = tmp();
    let p = write(d.path(), "a.xyz", "1 2 3\n4 5 6\n");
    let l = read(&p).unwrap();
    assert_eq!(l.format, "xyz (x,y,z)");
    assert_eq!(
        l.ensemble.scans[0].cloud.positions[1],
        Point3::new(4.0, 5.0, 6.0)
    );
    let p = write(d.path(), "b.txt", "1 2 3 0.5\n");
    assert_eq!(
        read(&p).unwrap().ensemble.scans[0].cloud.intensity,
        Some(vec![0.5])
    );
    let p = write(d.path(), "c.xyz", "1 2 3 10 20 30\n");
    assert_eq!(
        read(&p).unwrap().ensemble.scans[0].cloud.color,
        Some(vec![[10, 20, 30]])
    );
    let p = write(d.path(), "d.pts", "1\t2\t3\t7\t300\t-5\t254.6\n");
    let c = read(&p).unwrap().ensemble.scans[0].cloud.clone();
    assert_eq!(c.intensity, Some(vec![7.0]));
    assert_eq!(c.color, Some(vec![[255, 0, 255]]));
    let p = write(d.path(), "e.xyz", "1 2 3 4 5\n");
    let e = err(&p);
    assert!(
        e.contains("line 1 has 5 fields") && e.contains("column spec"),
        "{e}"
    );
}

#[test]
fn xyz_header_csv_comments_and_spec() {
    let d = tmp();
    let p = write(
        d.path(),
        "h.csv",
        "# exported\nX,Y,Z,Temperature,label\n1, 2, 3, 20.5, wall\n\n4,5,6,21,roof\r\n",
    );
    let l = read(&p).unwrap();
    let c = &l.ensemble.scans[0].cloud;
    assert_eq!(l.format, "xyz (x,y,z,temperature,_)");
    assert_eq!(c.temperature, Some(vec![20.5, 21.0]));
    assert_eq!(c.positions[1], Point3::new(4.0, 5.0, 6.0));
    let opts = ReadOptions {
        columns: Some("x,y,z,intensity,_,temperature".into()),
        ..ReadOptions::default()
    };
    let p = write(d.path(), "s.txt", "1 2 3 4 skip 6\n7 8 9 10 skip 12\n");
    let l = read_input(&p, &opts).unwrap();
    let c = &l.ensemble.scans[0].cloud;
    assert_eq!(c.intensity, Some(vec![4.0, 10.0]));
    assert_eq!(c.temperature, Some(vec![6.0, 12.0]));
    let bad = ReadOptions {
        columns: Some("x,y,q".into()),
        ..ReadOptions::default()
    };
    let e = read_input(&p, &bad).unwrap_err().to_string();
    assert!(
        e.contains("s.txt: invalid option: unknown column 'q'"),
        "{e}"
    );
    let bad = ReadOptions {
        columns: Some("x,y,_".into()),
        ..ReadOptions::default()
    };
    let e = read_input(&p, &bad).unwrap_err().to_string();
    assert!(e.contains("must name column 'z' exactly once"), "{e}");
}

#[test]
fn xyz_errors_are_located() {
    let d = tmp();
    let p = write(d.path(), "n.xyz", "1 2 3\n4 5 6\n7 8 abc\n");
    assert!(err(&p).ends_with("n.xyz line 3: field 3 'abc' is not a number"));
    let p = write(d.path(), "w.xyz", "1 2 3\n4 5\n");
    assert!(err(&p).contains("w.xyz line 2: expected 3 fields (columns x,y,z) but found 2"));
    let p = write(d.path(), "c.csv", "x,y,z\n1,2,3\n1,,3\n");
    assert!(err(&p).contains("c.csv line 3: field 2 '' is not a number"));
    let p = write(d.path(), "empty.xyz", "# nothing\n\n");
    assert!(err(&p).contains("empty.xyz: empty cloud"));
    let p = write(d.path(), "hdr.xyz", "x y z\n");
    assert!(err(&p).ends_with("hdr.xyz: empty cloud: no points"));
}
