use super::*;

fn parse(s: &str) -> Result<Spec> {
    Spec::parse(s, Path::new("/d"), "s")
}

#[test]
fn ranges_are_linspace_and_geomspace() {
    let s = parse("[grid]\n\"a.x\" = \"0:1:5\"\na.y = { start = 1, stop = 100, count = 3, scale = \"log\" }\n").unwrap();
    let Block::Rows { names, rows } = &s.blocks[0] else {
        panic!()
    };
    assert_eq!(names, &["a.x"]);
    let xs: Vec<Param> = rows.iter().map(|r| r[0].clone()).collect();
    assert_eq!(xs, [0.0, 0.25, 0.5, 0.75, 1.0].map(Param::Real).to_vec());
    // the nested (unquoted) name reads back as a.y
    let Block::Rows { names, rows } = &s.blocks[1] else {
        panic!()
    };
    assert_eq!(names, &["a.y"]);
    let Param::Real(mid) = rows[1][0] else {
        panic!()
    };
    assert!((mid - 10.0).abs() < 1e-12);
    assert_eq!(rows[2][0], Param::Real(100.0));
}

#[test]
fn bad_specs_name_the_key() {
    for (text, want) in [
        ("[grid]\n\"a.x\" = \"0:1:0\"\n", "empty range"),
        (
            "[grid]\n\"a.x\" = { start = 0, stop = 1, count = -3 }\n",
            "negative",
        ),
        ("[grid]\n\"a.x\" = []\n", "empty list"),
        ("[seeds]\n\"r.seed\" = -2\n", "negative"),
        (
            "[montecarlo]\nn = 3\n\"a.x\" = { dist = \"uniform\", low = 1, high = 0 }\n",
            "low < high",
        ),
        (
            "[[zip]]\n\"a.x\" = [1, 2]\n\"a.y\" = [1]\n",
            "equal lengths",
        ),
        (
            "[grid]\n\"a.x\" = [1]\n[seeds]\n\"a.x\" = 2\n",
            "two factors",
        ),
        ("colour = 1\n", "unknown key"),
        (
            "[metrics]\np = { of = \"a.x\", stat = \"median\" }\n",
            "median",
        ),
        ("[grid\n", "TOML syntax"),
    ] {
        let e = parse(text).unwrap_err().to_string();
        assert!(e.contains(want), "{text:?}: {e}");
        assert!(!e.contains('\n'), "{e}");
    }
}

#[test]
fn zip_list_and_seeds() {
    let s = parse(
        "[[zip]]\n\"a.x\" = [1, 2]\n\"a.y\" = \"10:20:2\"\n[[list]]\n\"b.s\" = \"Snow\"\n[[list]]\n\"b.s\" = \"Ice\"\n[seeds]\n\"r.seed\" = { first = 5, count = 2 }\n",
    )
    .unwrap();
    assert_eq!(
        s.blocks[0],
        Block::Rows {
            names: vec!["a.x".into(), "a.y".into()],
            rows: vec![
                vec![Param::Int(1), Param::Real(10.0)],
                vec![Param::Int(2), Param::Real(20.0)]
            ]
        }
    );
    assert_eq!(s.blocks[1].len(), 2);
    assert_eq!(
        s.blocks[2],
        Block::Rows {
            names: vec!["r.seed".into()],
            rows: vec![vec![Param::Int(5)], vec![Param::Int(6)]]
        }
    );
}
