//! Results folders: every file atomic and listed in a manifest written last, one run at a time,
//! no silent overwrite, no symlink followed.

use std::fs;
use std::path::PathBuf;

use wheelrail_results::{MANIFEST, OutputDir, OutputError, Program, read_manifest};

/// A fresh, empty directory under the system temp dir, removed on drop.
struct Temp(PathBuf);

impl Temp {
    fn new(name: &str) -> Self {
        let p = std::env::temp_dir().join(format!(
            "wheelrail-outputs-{name}-{}-{:?}",
            std::process::id(),
            std::thread::current().id()
        ));
        let _ = fs::remove_dir_all(&p);
        Temp(p)
    }
}

impl Drop for Temp {
    fn drop(&mut self) {
        let _ = fs::remove_dir_all(&self.0);
    }
}

fn program() -> Program {
    Program::new("test")
}

#[test]
fn the_manifest_lists_every_file_and_is_written_last() {
    let t = Temp::new("manifest");
    let mut d = OutputDir::create(&t.0, false, program(), "abc").unwrap();
    d.write("a.csv", b"x,y\n1,2\n").unwrap();
    d.write("b.json", b"{}\n").unwrap();
    assert!(!t.0.join(MANIFEST).exists(), "no manifest before finish");
    assert!(
        read_manifest(&t.0).is_err(),
        "an unfinished folder is incomplete"
    );
    let paths = d.finish().unwrap();
    assert_eq!(paths.len(), 3);
    let m = read_manifest(&t.0).unwrap();
    assert_eq!(m.scenario_hash, "abc");
    assert_eq!(m.program.git_revision, "test");
    let names: Vec<&str> = m.files.iter().map(|f| f.name.as_str()).collect();
    assert_eq!(names, ["a.csv", "b.json"]);
    assert_eq!(m.files[0].bytes, 8);
    // SHA-256 of "x,y\n1,2\n", computed independently with sha256sum
    assert_eq!(
        m.files[0].sha256,
        "81bf9fa83c6f7f151bd491a98cd7d933de3965289e3ebd77c6c425f7eaa16392"
    );
    // no temporary file is left behind
    let leftovers: Vec<String> = fs::read_dir(&t.0)
        .unwrap()
        .filter_map(|e| e.ok())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.contains("tmp"))
        .collect();
    assert!(leftovers.is_empty(), "{leftovers:?}");
}

#[test]
fn an_altered_or_truncated_file_makes_the_folder_incomplete() {
    let t = Temp::new("altered");
    let mut d = OutputDir::create(&t.0, false, program(), "h").unwrap();
    d.write("results.json", b"{\"a\": 1}\n").unwrap();
    d.finish().unwrap();
    fs::write(t.0.join("results.json"), b"{\"a\": 2}\n").unwrap();
    let e = read_manifest(&t.0).unwrap_err().to_string();
    assert!(e.contains("results.json differs"), "{e}");
    fs::remove_file(t.0.join("results.json")).unwrap();
    let e = read_manifest(&t.0).unwrap_err().to_string();
    assert!(e.contains("results.json is missing"), "{e}");
}

#[test]
fn a_non_empty_folder_needs_force_and_force_removes_only_the_listed_files() {
    let t = Temp::new("force");
    let mut d = OutputDir::create(&t.0, false, program(), "first").unwrap();
    d.write("old.csv", b"1\n").unwrap();
    d.finish().unwrap();
    fs::write(t.0.join("notes.txt"), b"mine\n").unwrap();
    match OutputDir::create(&t.0, false, program(), "second") {
        Err(OutputError::NotEmpty { .. }) => {}
        other => panic!("expected NotEmpty, got {other:?}"),
    }
    let mut d = OutputDir::create(&t.0, true, program(), "second").unwrap();
    assert!(
        !t.0.join("old.csv").exists(),
        "the previous run's file is removed"
    );
    assert!(
        !t.0.join(MANIFEST).exists(),
        "the folder is incomplete while writing"
    );
    assert!(
        t.0.join("notes.txt").exists(),
        "a file the manifest does not list stays"
    );
    d.write("new.csv", b"2\n").unwrap();
    d.finish().unwrap();
    let m = read_manifest(&t.0).unwrap();
    assert_eq!(m.scenario_hash, "second");
    assert_eq!(m.files.len(), 1);
}

#[test]
fn a_second_run_into_a_locked_folder_fails_at_once() {
    let t = Temp::new("lock");
    let first = OutputDir::create(&t.0, false, program(), "a").unwrap();
    match OutputDir::create(&t.0, true, program(), "b") {
        Err(OutputError::Locked { .. }) => {}
        other => panic!("expected Locked, got {other:?}"),
    }
    drop(first);
    // the lock dies with its run (a killed run releases it too)
    assert!(OutputDir::create(&t.0, true, program(), "b").is_ok());
}

#[cfg(unix)]
#[test]
fn a_symlink_in_the_folder_is_replaced_not_followed() {
    let t = Temp::new("symlink");
    fs::create_dir_all(&t.0).unwrap();
    let outside = t.0.with_extension("outside");
    fs::write(&outside, b"precious\n").unwrap();
    let mut d = OutputDir::create(&t.0, true, program(), "s").unwrap();
    std::os::unix::fs::symlink(&outside, t.0.join("frc.csv")).unwrap();
    d.write("frc.csv", b"new\n").unwrap();
    d.finish().unwrap();
    assert_eq!(fs::read(&outside).unwrap(), b"precious\n");
    assert!(
        !fs::symlink_metadata(t.0.join("frc.csv"))
            .unwrap()
            .is_symlink()
    );
    let _ = fs::remove_file(&outside);
}

#[test]
fn names_are_plain_file_names() {
    let t = Temp::new("names");
    let mut d = OutputDir::create(&t.0, false, program(), "n").unwrap();
    for bad in ["../escape.csv", "a/b.csv", ".hidden", "", MANIFEST] {
        assert!(
            matches!(d.write(bad, b"x"), Err(OutputError::BadName { .. })),
            "{bad}"
        );
    }
}
