use super::*;
use crate::ssp::tests::{invalid, parse_err, CAR_SSV, SSD, SYSTEM_SSV};
use std::fs;
use std::io::Write;
use std::path::Path;

/// Lays out an SSP directory: SystemStructure.ssd, the two .ssv files, two dummy FMUs.
fn write_ssp_dir(dir: &Path) {
    fs::create_dir_all(dir.join("resources")).unwrap();
    fs::create_dir_all(dir.join("params")).unwrap();
    fs::write(dir.join(SYSTEM_STRUCTURE), SSD).unwrap();
    fs::write(dir.join("system.ssv"), SYSTEM_SSV).unwrap();
    fs::write(dir.join("params/car.ssv"), CAR_SSV).unwrap();
    fs::write(dir.join("resources/QuarterCar.fmu"), "not really an fmu").unwrap();
    fs::write(dir.join("resources/Road.fmu"), "nor this").unwrap();
}

fn check_loaded(package: &SspPackage) {
    assert!(package.root.is_absolute());
    let sys = &package.structure.system;
    let system_set = sys.parameter_bindings[0].values.as_ref().unwrap();
    assert_eq!(system_set.name.as_deref(), Some("sys"));
    assert_eq!(system_set.parameters[0].name, "car.kt");
    let car = sys.component("car").unwrap();
    assert_eq!(
        car.parameter_bindings[0]
            .values
            .as_ref()
            .unwrap()
            .name
            .as_deref(),
        Some("inline")
    );
    let external = car.parameter_bindings[1].values.as_ref().unwrap();
    assert_eq!(external.name.as_deref(), Some("car"));
    assert_eq!(
        external.parameters[1].value,
        ParameterValue::Real {
            value: 1.5,
            unit: Some("kN.s/m".into())
        }
    );
    let fmu = package.source_path(car).unwrap();
    assert_eq!(fmu, package.root.join("resources/QuarterCar.fmu"));
    assert_eq!(fs::read_to_string(&fmu).unwrap(), "not really an fmu");
}

#[test]
fn opens_a_directory_and_a_bare_ssd() {
    let temp = tempfile::tempdir().unwrap();
    write_ssp_dir(temp.path());
    let package = SspPackage::open(temp.path()).unwrap();
    check_loaded(&package);
    assert_eq!(package.root, temp.path().canonicalize().unwrap());
    let package = SspPackage::open(&temp.path().join(SYSTEM_STRUCTURE)).unwrap();
    check_loaded(&package);

    // other spellings of a component source
    let mut car = package.structure.system.component("car").unwrap().clone();
    let expected = package.root.join("resources/QuarterCar.fmu");
    for source in [
        "./resources/QuarterCar.fmu".to_string(),
        "resources/./QuarterCar.fmu".to_string(),
        "res%6Furces/QuarterCar.fmu".to_string(),
        format!("file://{}", expected.display()),
        format!("file:{}", expected.display()),
        format!("file://localhost{}", expected.display()),
        "file:resources/QuarterCar.fmu".to_string(),
        expected.display().to_string(),
    ] {
        car.source = source.clone();
        assert_eq!(package.source_path(&car).unwrap(), expected, "{source}");
    }
    car.source = "http://example.com/QuarterCar.fmu".into();
    let message = invalid(package.source_path(&car));
    assert!(
        message.contains("the scheme \"http:\" is not supported"),
        "{message}"
    );
    car.source = "file://server/share/x.fmu".into();
    assert!(invalid(package.source_path(&car)).contains("host \"server\""));
    car.source = "resources/Missing.fmu".into();
    let message = invalid(package.source_path(&car));
    assert!(
        message.starts_with(
            "component \"car\" (line 23): source \"resources/Missing.fmu\" not found (looked for /"
        ),
        "{message}"
    );

    // a missing FMU or .ssv is reported by open
    fs::remove_file(temp.path().join("resources/Road.fmu")).unwrap();
    let message = invalid(SspPackage::open(temp.path()));
    assert!(message.contains("component \"road\""), "{message}");
    fs::write(temp.path().join("resources/Road.fmu"), "").unwrap();
    fs::remove_file(temp.path().join("params/car.ssv")).unwrap();
    let message = invalid(SspPackage::open(temp.path()));
    assert!(
        message.contains(":50: parameter binding source \"./params/car.ssv\" not found"),
        "{message}"
    );
    // errors in an .ssv name that file
    fs::write(
        temp.path().join("params/car.ssv"),
        "<ssv:ParameterSet>\n<oops></ssv:ParameterSet>",
    )
    .unwrap();
    let (file, line, column, _) = parse_err(SspPackage::open(temp.path()));
    assert_eq!(
        file,
        temp.path().join("params/car.ssv").display().to_string()
    );
    assert_eq!((line, column), (2, 7));

    // a directory without SystemStructure.ssd
    let empty = tempfile::tempdir().unwrap();
    let message = invalid(SspPackage::open(empty.path()));
    assert!(
        message.ends_with(
            "has no SystemStructure.ssd (a directory SSP needs it at the top level) and no OspSystemStructure.xml"
        ),
        "{message}"
    );
    // a path that does not exist
    assert!(matches!(
        SspPackage::open(&empty.path().join("nope.ssp")),
        Err(Error::Io { .. })
    ));
}

fn write_zip(path: &Path, entries: &[(&str, &[u8])]) {
    let mut zip = zip::ZipWriter::new(fs::File::create(path).unwrap());
    let options = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated);
    for (name, data) in entries {
        if name.ends_with('/') {
            zip.add_directory(*name, options).unwrap();
        } else {
            zip.start_file(*name, options).unwrap();
            zip.write_all(data).unwrap();
        }
    }
    zip.finish().unwrap();
}

#[test]
fn opens_an_ssp_archive() {
    let temp = tempfile::tempdir().unwrap();
    let ssp = temp.path().join("QuarterCar.ssp");
    write_zip(
        &ssp,
        &[
            (SYSTEM_STRUCTURE, SSD.as_bytes()),
            ("system.ssv", SYSTEM_SSV.as_bytes()),
            ("params/", b""),
            ("params/car.ssv", CAR_SSV.as_bytes()),
            ("resources/QuarterCar.fmu", b"not really an fmu"),
            ("resources/Road.fmu", b"nor this"),
        ],
    );
    let package = SspPackage::open(&ssp).unwrap();
    check_loaded(&package);
    let root = package.root.clone();
    assert!(
        !root.starts_with(temp.path()),
        "extracted to a private directory"
    );
    assert!(root.join("params/car.ssv").is_file());
    drop(package);
    assert!(
        !root.exists(),
        "the extracted files are removed with the package"
    );

    // errors inside the archive name archive/entry
    let bad = temp.path().join("Bad.ssp");
    write_zip(&bad, &[(SYSTEM_STRUCTURE, b"<ssd:SystemStructureDescription version=\"1.0\" name=\"x\">\n <ssd:System/></ssd:SystemStructureDescription>")]);
    let (file, line, column, message) = parse_err(SspPackage::open(&bad));
    assert_eq!(file, format!("{}/SystemStructure.ssd", bad.display()));
    assert_eq!((line, column), (2, 2));
    assert!(message.contains("\"name\""), "{message}");
}

#[test]
fn refuses_bad_archives() {
    let temp = tempfile::tempdir().unwrap();
    let not_zip = temp.path().join("text.ssp");
    fs::write(
        &not_zip,
        "just some text, long enough to look like something\n".repeat(20),
    )
    .unwrap();
    assert_eq!(
        invalid(SspPackage::open(&not_zip)),
        format!(
            "{} is not an SSP archive (not a zip file)",
            not_zip.display()
        )
    );
    let empty_file = temp.path().join("empty.ssp");
    fs::write(&empty_file, "").unwrap();
    assert!(
        invalid(SspPackage::open(&empty_file)).ends_with("is not an SSP archive (not a zip file)")
    );

    let no_ssd = temp.path().join("NoSsd.ssp");
    write_zip(
        &no_ssd,
        &[("Other.ssd", SSD.as_bytes()), ("resources/", b"")],
    );
    assert_eq!(
        invalid(SspPackage::open(&no_ssd)),
        format!(
            "{} has no SystemStructure.ssd (an SSP archive needs it at the top level); its variants: Other.ssd (system \"QuarterCarTest\", \"Root\"); choose one with --variant",
            no_ssd.display()
        )
    );

    for evil in [
        "../evil.txt",
        "resources/../../evil.txt",
        "/tmp/evil-absolute.txt",
        "..\\evil.txt",
    ] {
        let slip = temp.path().join("inner/Slip.ssp");
        fs::create_dir_all(slip.parent().unwrap()).unwrap();
        write_zip(
            &slip,
            &[(SYSTEM_STRUCTURE, SSD.as_bytes()), (evil, b"gotcha")],
        );
        let message = invalid(SspPackage::open(&slip));
        assert_eq!(
            message,
            format!(
                "{}: entry \"{evil}\" points outside the archive; refusing to extract it",
                slip.display()
            )
        );
        assert!(!temp.path().join("evil.txt").exists());
        assert!(!temp.path().join("inner/evil.txt").exists());
    }
    assert!(!Path::new("/tmp/evil-absolute.txt").exists());
}

#[test]
fn archive_references_stay_inside_the_archive() {
    let temp = tempfile::tempdir().unwrap();
    // a real file outside the archive that each reference below would reach
    let outside = temp.path().join("outside.fmu");
    fs::write(&outside, "outside").unwrap();
    let outside_ssv = temp.path().join("outside.ssv");
    fs::write(&outside_ssv, CAR_SSV).unwrap();
    let up = "../".repeat(40);
    let rel = |p: &Path| format!("{up}{}", p.display().to_string().trim_start_matches('/'));
    let cases = [
        ("resources/QuarterCar.fmu", outside.display().to_string()),
        (
            "resources/QuarterCar.fmu",
            format!("file://{}", outside.display()),
        ),
        ("resources/QuarterCar.fmu", rel(&outside)),
        (
            "resources/QuarterCar.fmu",
            "resources/../../QuarterCar.fmu".into(),
        ),
        ("./params/car.ssv", outside_ssv.display().to_string()),
        ("./params/car.ssv", rel(&outside_ssv)),
    ];
    for (reference, evil) in cases {
        let ssd = SSD.replace(&format!("\"{reference}\""), &format!("\"{evil}\""));
        assert_ne!(ssd, SSD);
        let ssp = temp.path().join("Reach.ssp");
        write_zip(
            &ssp,
            &[
                (SYSTEM_STRUCTURE, ssd.as_bytes()),
                ("system.ssv", SYSTEM_SSV.as_bytes()),
                ("params/car.ssv", CAR_SSV.as_bytes()),
                ("resources/QuarterCar.fmu", b"fmu"),
                ("resources/Road.fmu", b"fmu"),
            ],
        );
        let message = invalid(SspPackage::open(&ssp));
        assert!(
            message.contains(&format!(
                "source \"{evil}\": it points outside the SSP archive"
            )),
            "{message}"
        );
        // the same SSD as a directory is the user's own tree: outside files may be named
        let dir = temp.path().join("dir");
        let _ = fs::remove_dir_all(&dir);
        fs::create_dir_all(dir.join("params")).unwrap();
        fs::create_dir_all(dir.join("resources")).unwrap();
        fs::write(dir.join(SYSTEM_STRUCTURE), &ssd).unwrap();
        fs::write(dir.join("system.ssv"), SYSTEM_SSV).unwrap();
        fs::write(dir.join("params/car.ssv"), CAR_SSV).unwrap();
        fs::write(dir.join("resources/Road.fmu"), "fmu").unwrap();
        fs::write(dir.join("resources/QuarterCar.fmu"), "fmu").unwrap();
        if !evil.starts_with("resources/..") {
            SspPackage::open(&dir).unwrap();
        }
    }
}
