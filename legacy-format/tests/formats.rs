//! The gfortran edit descriptors (E16.8, ES13.7) and list-directed output that SPHysics' `poute`
//! and the generator write through, table-driven, plus property
//! tests, plus round trips of every golden legacy file through its reader and writer.

use legacy_format::fortran::*;
use legacy_format::indat::Indat;
use legacy_format::part;
use legacy_format::sidefiles::*;

mod common;
use common::golden;

/// `·` in the tables below is a blank (so that leading blanks stay visible).
fn b(s: &str) -> String {
    s.replace('·', " ")
}

/// How gfortran prints one value: list REAL(4), list REAL(8), E16.8 of f32, E16.8 of f64, ES13.7 of
/// f32, for the values that choose between its F and E forms, signed zeros and extreme exponents.
/// The list columns include the record's leading blank.
#[allow(clippy::type_complexity)]
const TABLE: &[(f64, &str, &str, &str, &str, &str)] = &[
    (
        0.0,
        "···0.00000000····",
        "···0.0000000000000000·····",
        "··0.00000000E+00",
        "··0.00000000E+00",
        "0.0000000E+00",
    ),
    (
        1.0,
        "···1.00000000····",
        "···1.0000000000000000·····",
        "··0.10000000E+01",
        "··0.10000000E+01",
        "1.0000000E+00",
    ),
    (
        -1.0,
        "··-1.00000000····",
        "··-1.0000000000000000·····",
        "·-0.10000000E+01",
        "·-0.10000000E+01",
        "*************",
    ),
    (
        0.03,
        "···2.99999993E-02",
        "···2.9999999999999999E-002",
        "··0.29999999E-01",
        "··0.30000000E-01",
        "2.9999999E-02",
    ),
    (
        1000.0,
        "···1000.00000····",
        "···1000.0000000000000·····",
        "··0.10000000E+04",
        "··0.10000000E+04",
        "1.0000000E+03",
    ),
    (
        280285.719,
        "···280285.719····",
        "···280285.71899999998·····",
        "··0.28028572E+06",
        "··0.28028572E+06",
        "2.8028572E+05",
    ),
    (
        1e-4,
        "···9.99999975E-05",
        "···1.0000000000000000E-004",
        "··0.99999997E-04",
        "··0.10000000E-03",
        "9.9999997E-05",
    ),
    (
        1e-7,
        "···1.00000001E-07",
        "···9.9999999999999995E-008",
        "··0.10000000E-06",
        "··0.10000000E-06",
        "1.0000000E-07",
    ),
    (
        123456789.0,
        "···123456792.····",
        "···123456789.00000000·····",
        "··0.12345679E+09",
        "··0.12345679E+09",
        "1.2345679E+08",
    ),
    (
        0.5,
        "··0.500000000····",
        "··0.50000000000000000·····",
        "··0.50000000E+00",
        "··0.50000000E+00",
        "5.0000000E-01",
    ),
    (
        3.0,
        "···3.00000000····",
        "···3.0000000000000000·····",
        "··0.30000000E+01",
        "··0.30000000E+01",
        "3.0000000E+00",
    ),
    (
        0.1,
        "··0.100000001····",
        "··0.10000000000000001·····",
        "··0.10000000E+00",
        "··0.10000000E+00",
        "1.0000000E-01",
    ),
    (
        0.099999994,
        "···9.99999940E-02",
        "···9.9999993999999995E-002",
        "··0.99999994E-01",
        "··0.99999994E-01",
        "9.9999994E-02",
    ),
    (
        999999936.0,
        "···999999936.····",
        "···999999936.00000000·····",
        "··0.99999994E+09",
        "··0.99999994E+09",
        "9.9999994E+08",
    ),
    (
        1e9,
        "···1.00000000E+09",
        "···1000000000.0000000·····",
        "··0.10000000E+10",
        "··0.10000000E+10",
        "1.0000000E+09",
    ),
    (
        2097152.25,
        "···2097152.25····",
        "···2097152.2500000000·····",
        "··0.20971522E+07",
        "··0.20971522E+07",
        "2.0971522E+06",
    ),
    (
        1e17,
        "···9.99999984E+16",
        "···1.0000000000000000E+017",
        "··0.99999998E+17",
        "··0.10000000E+18",
        "9.9999998E+16",
    ),
];

#[test]
fn spec_table() {
    for &(v, l4, l8, e4, e8, es) in TABLE {
        let x4 = v as f32;
        assert_eq!(list_record(&[Item::R4(x4)]), b(l4), "list REAL(4) of {v}");
        assert_eq!(list_record(&[Item::R8(v)]), b(l8), "list REAL(8) of {v}");
        assert_eq!(e16_8_f32(x4), b(e4), "E16.8 f32 of {v}");
        assert_eq!(e16_8_f64(v), b(e8), "E16.8 f64 of {v}");
        assert_eq!(es13_7(x4 as f64), es, "ES13.7 of {v}");
    }
}

#[test]
#[allow(clippy::excessive_precision)] // a tie needs every digit
fn huge_negative_zero_and_three_digit_exponents() {
    assert_eq!(list_record(&[Item::R4(f32::MAX)]), "   3.40282347E+38");
    assert_eq!(
        list_record(&[Item::R8(f64::MAX)]),
        "   1.7976931348623157E+308"
    );
    assert_eq!(e16_8_f32(f32::MAX), "  0.34028235E+39");
    assert_eq!(e16_8_f64(f64::MAX), "  0.17976931+309");
    assert_eq!(es13_7(f32::MAX as f64), "3.4028235E+38");
    assert_eq!(e16_8_f64(1e100), "  0.10000000+101");
    assert_eq!(
        list_record(&[Item::R8(1e100)]),
        "   1.0000000000000000E+100"
    );
    // negative zero keeps its sign; ES13.7 of any negative value overflows
    assert_eq!(list_record(&[Item::R4(-0.0)]), "  -0.00000000    ");
    assert_eq!(list_record(&[Item::R8(-0.0)]), "  -0.0000000000000000     ");
    assert_eq!(e16_8_f32(-0.0), " -0.00000000E+00");
    assert_eq!(e16_8_f64(-0.0), " -0.00000000E+00");
    assert_eq!(es13_7(-0.0), "*************");
    // subnormals; an f64 exponent past 99 drops the E
    let sub = f32::from_bits(1); // 1.4e-45
    assert_eq!(e16_8_f32(sub), "  0.14012985E-44");
    assert_eq!(list_record(&[Item::R4(sub)]), "   1.40129846E-45");
    assert_eq!(e16_8_f64(5e-324), "  0.49406565-323");
    // carries propagate into the exponent
    assert_eq!(e16_8_f64(0.999999999), "  0.10000000E+01");
    // ties to even on the exact binary value
    assert_eq!(e16_8_f64(2097152.75), "  0.20971528E+07");
    assert_eq!(list_record(&[Item::R4(1048576.125)]), "   1048576.12    ");
}

#[test]
fn f_and_e_switch_of_list_reals() {
    // F form for 0.1 <= |x| < 1e9 after rounding to 9 digits; E form outside
    assert_eq!(list_record(&[Item::R4(0.099_999_994)]), "   9.99999940E-02");
    assert_eq!(list_record(&[Item::R4(0.1)]), "  0.100000001    ");
    assert_eq!(list_record(&[Item::R4(999_999_940.0)]), "   999999936.    ");
    assert_eq!(list_record(&[Item::R4(1e9)]), "   1.00000000E+09");
    assert_eq!(list_record(&[Item::R4(-0.5)]), " -0.500000000    ");
    assert_eq!(list_record(&[Item::R8(1e16)]), "   10000000000000000.     ");
    assert_eq!(list_record(&[Item::R8(1e17)]), "   1.0000000000000000E+017");
}

#[test]
fn integers_and_records() {
    for (n, s) in [
        (0, "···········0"),
        (1, "···········1"),
        (-1, "··········-1"),
        (5123, "········5123"),
        (123456789, "···123456789"),
        (i32::MIN, "·-2147483648"),
    ] {
        assert_eq!(list_record(&[Item::I(n)]), b(s));
    }
    assert_eq!(
        list_record(&[Item::I(1), Item::I(2)]),
        b("···········1···········2")
    );
    assert_eq!(
        list_record(&[
            Item::S("np, nb "),
            Item::I(5123),
            Item::I(801),
            Item::R4(2.0),
            Item::R8(3.0),
            Item::S("x"),
            Item::S("y")
        ]),
        b("·np,·nb·········5123·········801···2.00000000·······3.0000000000000000······xy")
    );
    assert_eq!(list_record(&[Item::S(" ")]), "  ");
    assert_eq!(i_w_zero(1, 4), "0001");
    assert_eq!(i_w_zero(10000, 4), "****");
    assert_eq!(i_w(473, 8), "     473");
    assert_eq!(f_w_d(0.0, 5, 2), " 0.00");
    assert_eq!(f_w_d(123.0, 5, 2), "*****");
}

/// A small deterministic generator (xorshift) for the property tests.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }
}

#[test]
fn e16_8_round_trips_within_printed_digits() {
    let mut r = Rng(0x9E37_79B9_7F4A_7C15);
    for _ in 0..200_000 {
        let x = f32::from_bits(r.next() as u32);
        if !x.is_finite() {
            continue;
        }
        let s = e16_8_f32(x);
        assert_eq!(s.len(), 16, "{x:e} -> {s:?}");
        let back: f64 = legacy_format::FortranReal::parse_field(&s).unwrap();
        let err = (back - x as f64).abs();
        // 8 significant digits: half a unit in the 8th digit
        let ulp8 = if x == 0.0 {
            0.0
        } else {
            10f64.powi((x.abs() as f64).log10().floor() as i32 - 7)
        };
        assert!(
            err <= 0.5 * ulp8 * 1.000001 + f64::MIN_POSITIVE,
            "{x:e} -> {s} -> {back:e}"
        );
        // list-directed REAL(4) (9 digits) is exact for every f32
        let l = list_r4(x);
        let lb: f32 = legacy_format::FortranReal::parse_field(&l).unwrap();
        assert_eq!(lb.to_bits(), x.to_bits(), "{x:e} -> {l:?}");
    }
}

const CASES: [&str; 7] = [
    "Case1", "Case2", "Case3", "Case4", "Case6", "Case7", "Case8",
];

#[test]
fn golden_files_round_trip_through_readers_and_writers() {
    let Some(g) = golden() else { return };
    for c in CASES {
        let d = g.join(c).join("short");
        let rd = |n: &str| std::fs::read_to_string(d.join(n)).unwrap();
        let indat = rd("INDAT");
        let i = Indat::parse("INDAT", &indat).unwrap();
        assert_eq!(i.to_text(), indat, "{c} INDAT");
        let full = std::fs::read_to_string(g.join(c).join("full/INDAT")).unwrap();
        assert_eq!(
            Indat::parse("INDAT", &full).unwrap().to_text(),
            full,
            "{c} full INDAT"
        );
        let ipart = rd("IPART");
        let recs = part::parse::<f64>("IPART", &ipart, i.np as usize).unwrap();
        assert_eq!(part::to_text(&recs), ipart, "{c} IPART");
        // each side file read and written back, byte for byte
        let trip = |name: &str, back: &dyn Fn(&str) -> String| {
            let t = rd(name);
            assert_eq!(back(&t), t, "{c} {name}");
        };
        trip("matlabin", &|t| {
            Matlabin::parse("matlabin", t).unwrap().to_text()
        });
        trip("gate", &|t| GateFile::parse("gate", t).unwrap().to_text());
        trip("obstacle", &|t| {
            ObstacleFile::parse("obstacle", t).unwrap().to_text()
        });
        trip("wavemaker", &|t| {
            WavemakerFile::parse("wavemaker", t).unwrap().to_text()
        });
        trip("Tsunami_Landslide.txt", &|t| {
            TsunamiFile::parse("T", t).unwrap().to_text()
        });
        trip("Floating_Bodies.txt", &|t| {
            FloatingBodiesFile::<f32>::parse("FB", t).unwrap().to_text()
        });
        trip("RESTART", &|t| {
            RestartRecord::parse("RESTART", t).unwrap().to_text()
        });
        if let Ok(t) = std::fs::read_to_string(d.join("NORMALS.init")) {
            let n = parse_normals("NORMALS.init", &t, i.nb as usize).unwrap();
            assert_eq!(normals_to_text(&n), t, "{c} NORMALS.init");
        }
        // the solver's PART files carry positions of the run's kind
        let p1 = rd("PART_0001");
        let f32_kind = matches!(c, "Case1" | "Case2" | "Case8");
        let back = if f32_kind {
            part::to_text(&part::parse::<f32>("PART_0001", &p1, i.np as usize).unwrap())
        } else {
            part::to_text(&part::parse::<f64>("PART_0001", &p1, i.np as usize).unwrap())
        };
        assert_eq!(back, p1, "{c} PART_0001");
        let fb = rd("Floating_Bodies.RESTART");
        let back = if f32_kind {
            FloatingBodiesFile::<f32>::parse("FB", &fb)
                .unwrap()
                .to_text()
        } else {
            FloatingBodiesFile::<f64>::parse("FB", &fb)
                .unwrap()
                .to_text()
        };
        assert_eq!(back, fb, "{c} Floating_Bodies.RESTART");
    }
}

#[test]
fn bad_part_field_names_file_line_and_columns() {
    let e = part::parse::<f32>("PART_0001", "  0.1000000xE+01", 1).unwrap_err();
    let s = e.to_string();
    assert!(s.starts_with("PART_0001:1: "), "{s}");
    assert!(s.contains("columns 1-16"), "{s}");
}
