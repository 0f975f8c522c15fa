//! The real `cricket_sim` binary stops on SIGTERM also when it runs behind its real-time
//! rate: then it never waits for the wall clock, and it once never saw the signal (it kept
//! stepping until SIGKILL).
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

#[test]
fn a_sim_behind_its_real_time_rate_stops_on_sigterm() {
    // 1000 x real time: far more than one core steps (about 20 x), so it is always behind.
    let mut sim = Command::new(env!("CARGO_BIN_EXE_cricket_sim"))
        .args(["--ros-args", "-p", "real_time_rate:=1000.0"])
        .env("ROS_DOMAIN_ID", "173")
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    std::thread::sleep(Duration::from_millis(1500));
    assert!(sim.try_wait().unwrap().is_none(), "the sim exited before it was asked to");
    // SAFETY: kill(2) on our own child's pid.
    unsafe {
        libc::kill(sim.id() as libc::pid_t, libc::SIGTERM);
    }
    let asked = Instant::now();
    let status = loop {
        if let Some(s) = sim.try_wait().unwrap() {
            break Some(s);
        }
        if asked.elapsed() > Duration::from_secs(10) {
            let _ = sim.kill();
            let _ = sim.wait();
            break None;
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    let mut log = String::new();
    std::io::Read::read_to_string(sim.stderr.as_mut().unwrap(), &mut log).unwrap();
    let status = status.unwrap_or_else(|| panic!("still running 10 s after SIGTERM; its log:\n{log}"));
    assert!(status.success(), "exit {status} after SIGTERM; its log:\n{log}");
    assert!(log.contains("behind real_time_rate"), "no warning about running behind; its log:\n{log}");
    assert!(log.contains("SIGTERM: shutting down"), "{log}");
}
