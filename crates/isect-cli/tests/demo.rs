//! `isect demo`: its table on a small run, and a closed stdout pipe (`isect demo | head`),
//! which must end the program quietly with success, not a panic.

use std::process::{Command, Stdio};

#[test]
fn demo_prints_every_family() {
    let out = Command::new(env!("CARGO_BIN_EXE_isect"))
        .args(["demo", "--n", "200"])
        .output()
        .expect("run the isect binary");
    assert!(
        out.status.success(),
        "stderr: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8_lossy(&out.stdout);
    for family in ["ray/sphere", "ray/AABB", "triangle/triangle", "frustum/OBB"] {
        assert!(text.contains(family), "no {family} row in:\n{text}");
    }
}

#[test]
fn demo_into_a_closed_pipe_exits_quietly() {
    let mut child = Command::new(env!("CARGO_BIN_EXE_isect"))
        .args(["demo", "--n", "200"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("run the isect binary");
    // Close the read end before the program writes its table (it writes once, at the end).
    drop(child.stdout.take());
    let out = child.wait_with_output().expect("wait for isect");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!err.contains("panicked"), "panic on a closed pipe: {err}");
    assert!(out.status.success(), "exit {:?}, stderr: {err}", out.status);
}
