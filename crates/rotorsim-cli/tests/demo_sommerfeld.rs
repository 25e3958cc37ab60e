//! `rotorsim demo sommerfeld`: the weak motor is captured below the critical speed
//! omega_L = sqrt(k / (M + m_u)), the stronger motor and the ideal drive pass it.

use std::process::Command;

#[test]
fn demo_shows_the_weak_motor_captured_below_the_critical_speed() {
    let dir = std::env::temp_dir().join(format!("rotorsim-demo-{}", std::process::id()));
    let status = Command::new(env!("CARGO_BIN_EXE_rotorsim"))
        .args(["demo", "sommerfeld", "-o"])
        .arg(&dir)
        .output()
        .expect("runs");
    assert!(status.status.success(), "{status:?}");
    let final_speed = |run: &str| {
        let text = std::fs::read_to_string(dir.join(run).join("summary.json")).expect("summary");
        let s: serde_json::Value = serde_json::from_str(&text).expect("json");
        s["final_speed_rpm"].as_f64().expect("speed")
    };
    // M + m_u = 16.47 + 0.05 kg on k = 5e5 N/m.
    let critical_rpm = (5e5f64 / 16.52).sqrt() * 30.0 / std::f64::consts::PI;
    let weak = final_speed("motor-4-nm-captured");
    assert!(
        weak < critical_rpm,
        "{weak} rpm vs critical {critical_rpm} rpm"
    );
    assert!(
        weak > 0.95 * critical_rpm,
        "captured near, not far below: {weak} rpm"
    );
    for run in ["motor-20-nm-passes", "ideal-ramp"] {
        assert!(final_speed(run) > 1.3 * critical_rpm, "{run} did not pass");
    }
    assert!(dir.join("overlay").join("speed.png").exists());
    let _ = std::fs::remove_dir_all(&dir);
}
