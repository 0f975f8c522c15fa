//! The node processes of a graph as children of this process: started with their output
//! in one log file each and `PR_SET_PDEATHSIG`, polled for exits, started again, stopped
//! with SIGTERM and then SIGKILL after a grace time.
use std::fs::File;
use std::os::unix::process::CommandExt;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, ExitStatus, Stdio};
use std::time::{Duration, Instant};

use crate::cli::CliError;

/// A child's program, arguments and environment.
#[derive(Debug, Clone)]
struct ChildCommand {
    name: String,
    program: PathBuf,
    args: Vec<String>,
    env: Vec<(String, String)>,
}

/// Child processes, named, stopped on drop (SIGTERM, then SIGKILL after the grace time).
pub struct Supervisor {
    children: Vec<(String, Child)>,
    /// How each child was started, to start it again.
    commands: Vec<ChildCommand>,
    log_dir: PathBuf,
    grace: Duration,
}

impl Supervisor {
    pub fn new(log_dir: PathBuf, grace: Duration) -> Result<Self, CliError> {
        std::fs::create_dir_all(&log_dir).map_err(|e| CliError(format!("cannot create log directory {}: {e}", log_dir.display())))?;
        Ok(Self { children: vec![], commands: vec![], log_dir, grace })
    }

    pub fn log_dir(&self) -> &Path {
        &self.log_dir
    }

    pub fn log_path(&self, name: &str) -> PathBuf {
        self.log_dir.join(format!("{name}.log"))
    }

    /// Start `program args` as child `name` with `env`, its output to `<log_dir>/<name>.log`.
    pub fn spawn(&mut self, name: &str, program: &Path, args: &[String], env: &[(&str, String)]) -> Result<(), CliError> {
        self.commands.retain(|c| c.name != name);
        self.commands.push(ChildCommand {
            name: name.to_string(),
            program: program.to_path_buf(),
            args: args.to_vec(),
            env: env.iter().map(|(k, v)| (k.to_string(), v.clone())).collect(),
        });
        // Appended to, so a restarted child's log follows its predecessor's.
        let log = File::options()
            .create(true)
            .append(true)
            .open(self.log_path(name))
            .map_err(|e| CliError(format!("cannot create {}: {e}", self.log_path(name).display())))?;
        let log2 = log.try_clone().map_err(|e| CliError(e.to_string()))?;
        let mut cmd = Command::new(program);
        cmd.args(args).stdin(Stdio::null()).stdout(log).stderr(log2);
        for (k, v) in env {
            cmd.env(k, v);
        }
        // SAFETY: prctl is async-signal-safe; it only sets a flag of the new process.
        unsafe {
            cmd.pre_exec(|| {
                libc::prctl(libc::PR_SET_PDEATHSIG, libc::SIGTERM);
                Ok(())
            });
        }
        let child = cmd.spawn().map_err(|e| {
            CliError(format!(
                "cannot start {name} ({}): {e} (the node binaries come from `cargo build --release --bins`)",
                program.display()
            ))
        })?;
        self.children.push((name.to_string(), child));
        Ok(())
    }

    /// Start child `name` again as it was first started (its log goes on in the same file).
    pub fn respawn(&mut self, name: &str) -> Result<(), CliError> {
        let c = self
            .commands
            .iter()
            .find(|c| c.name == name)
            .cloned()
            .ok_or_else(|| CliError(format!("no child named {name} was ever started")))?;
        let env: Vec<(&str, String)> = c.env.iter().map(|(k, v)| (k.as_str(), v.clone())).collect();
        self.spawn(name, &c.program, &c.args, &env)
    }

    /// The first child that has exited, with its status (and it is forgotten).
    pub fn poll_exited(&mut self) -> Option<(String, ExitStatus)> {
        for i in 0..self.children.len() {
            if let Ok(Some(status)) = self.children[i].1.try_wait() {
                let (name, _) = self.children.remove(i);
                return Some((name, status));
            }
        }
        None
    }

    /// The last non-empty line of a child's log, for fault messages.
    pub fn last_log_line(&self, name: &str) -> Option<String> {
        let text = std::fs::read_to_string(self.log_path(name)).ok()?;
        text.lines().rev().find(|l| !l.trim().is_empty()).map(|l| l.trim().to_string())
    }

    /// Stop every child whose name `which` accepts, together: SIGTERM to each, wait up to
    /// the grace time for all of them, SIGKILL the rest.
    pub fn stop_where(&mut self, which: impl Fn(&str) -> bool) {
        let (mut stopping, keep): (Vec<_>, Vec<_>) = std::mem::take(&mut self.children).into_iter().partition(|(n, _)| which(n));
        self.children = keep;
        for (_, c) in &stopping {
            // SAFETY: kill(2) on our own child's pid.
            unsafe {
                libc::kill(c.id() as libc::pid_t, libc::SIGTERM);
            }
        }
        let deadline = Instant::now() + self.grace;
        while Instant::now() < deadline && stopping.iter_mut().any(|(_, c)| matches!(c.try_wait(), Ok(None))) {
            std::thread::sleep(Duration::from_millis(5));
        }
        for (_, c) in &mut stopping {
            if matches!(c.try_wait(), Ok(None)) {
                let _ = c.kill();
            }
            let _ = c.wait();
        }
    }

    /// Stop every child.
    pub fn stop_all(&mut self) {
        self.stop_where(|_| true);
    }
}

impl Drop for Supervisor {
    fn drop(&mut self) {
        self.stop_all();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Names of the children still running.
    fn running(sup: &Supervisor) -> Vec<&str> {
        sup.children.iter().map(|(n, _)| n.as_str()).collect()
    }

    #[test]
    fn supervisor_names_the_child_that_exits_and_stops_the_rest() {
        let dir = std::env::temp_dir().join(format!("cricket-sup-test-{}", std::process::id()));
        let mut sup = Supervisor::new(dir.clone(), Duration::from_millis(500)).unwrap();
        let sh = Path::new("/bin/sh");
        sup.spawn("long", sh, &["-c".into(), "sleep 30".into()], &[]).unwrap();
        sup.spawn("ignores_term", sh, &["-c".into(), "trap '' TERM; sleep 30".into()], &[]).unwrap();
        sup.spawn("dies", sh, &["-c".into(), "echo 'fatal: it broke' >&2; exit 7".into()], &[("X", "1".into())]).unwrap();
        let pids: Vec<u32> = sup.children.iter().map(|(_, c)| c.id()).collect();
        let t0 = Instant::now();
        let (name, status) = loop {
            if let Some(x) = sup.poll_exited() {
                break x;
            }
            assert!(t0.elapsed() < Duration::from_secs(5));
            std::thread::sleep(Duration::from_millis(10));
        };
        assert_eq!(name, "dies");
        assert_eq!(status.code(), Some(7));
        assert_eq!(sup.last_log_line("dies").as_deref(), Some("fatal: it broke"));
        assert_eq!(running(&sup), ["long", "ignores_term"]);
        sup.stop_all();
        assert!(running(&sup).is_empty());
        // No child is left: each pid is gone (kill(pid, 0) fails once reaped).
        for pid in pids {
            let alive = unsafe { libc::kill(pid as libc::pid_t, 0) } == 0;
            assert!(!alive, "pid {pid} still alive");
        }
        assert!(sup.spawn("missing", Path::new("/nonexistent/bin"), &[], &[]).unwrap_err().0.contains("cannot start missing"));
        let _ = std::fs::remove_dir_all(dir);
    }
}
