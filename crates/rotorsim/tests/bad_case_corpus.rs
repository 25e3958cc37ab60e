//! The corpus of broken case files in `tests/bad_cases/`, each with the message it must give
//! (listed in `tests/bad_cases/expected.txt`).

use rotorsim::case::{load_case_file, Case};
use std::path::Path;

#[test]
fn every_bad_case_file_gets_its_expected_message() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/bad_cases");
    let expected = std::fs::read_to_string(dir.join("expected.txt")).expect("expected.txt");
    let mut checked = 0;
    for line in expected
        .lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
    {
        let (file, needles) = line.split_once(": ").expect("<file>: <substrings>");
        let path = dir.join(file);
        let message = match load_case_file(&path) {
            Err(e) => e.to_string(),
            Ok(cf) => match Case::from_file(&cf, &path.display().to_string()) {
                Err(e) => e.to_string(),
                Ok(_) => panic!("{file} was accepted"),
            },
        };
        assert_eq!(
            message.lines().count(),
            1,
            "{file}: message is not one line: {message:?}"
        );
        for needle in needles.split(" | ") {
            assert!(
                message.contains(needle),
                "{file}: {message:?} lacks {needle:?}"
            );
        }
        checked += 1;
    }
    // Every file in the folder is listed, and there are at least 25 distinct faults.
    let files = std::fs::read_dir(&dir)
        .expect("dir")
        .filter(|e| {
            e.as_ref()
                .is_ok_and(|e| e.path().extension().is_some_and(|x| x == "toml"))
        })
        .count();
    assert_eq!(checked, files, "expected.txt must list every case file");
    assert!(checked >= 25);
}
