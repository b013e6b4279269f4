"""Helpers of the pytest suites that run ROS phases (a live run, a bag played back), each under
a ROS master of its own on a free port."""
import os
import signal
import socket
import subprocess


def ros_available():
    try:
        subprocess.run(["rospack", "find", "landmark_anchoring"], check=True, capture_output=True, timeout=30)
        subprocess.run(["rospack", "find", "ode_humanoid_sim"], check=True, capture_output=True, timeout=30)
        return True
    except (OSError, subprocess.SubprocessError):
        return False


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Ros:
    """A ROS master of our own and the processes started under it (stopped by their ids)."""

    def __init__(self, log_dir):
        self.port = free_port()
        self.env = dict(os.environ, ROS_MASTER_URI="http://127.0.0.1:%d" % self.port, ROS_LOG_DIR=str(log_dir))
        self.procs = []
        self.log_dir = log_dir

    def start(self, name, args):
        log = open(self.log_dir / (name + ".log"), "w")
        p = subprocess.Popen(args, env=self.env, stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
        self.procs.append(p)
        return p

    def run(self, name, args, timeout):
        log = self.log_dir / (name + ".log")
        with open(log, "w") as f:
            try:
                r = subprocess.run(args, env=self.env, stdout=f, stderr=subprocess.STDOUT, timeout=timeout)
            except subprocess.TimeoutExpired:
                raise AssertionError("%s did not end within %d s:\n%s" % (name, timeout, self.logs(log)))
        assert r.returncode == 0, "%s failed:\n%s" % (name, self.logs(log))

    def logs(self, log, chars=3000):
        """The tail of `log` and of every ROS node's log under this master (where a phase stood)."""
        out = [log.read_text()[-chars:]]
        runs = [d for d in sorted(self.log_dir.iterdir()) if d.is_dir() and not d.is_symlink()]
        for node_log in [f for d in runs for f in sorted(d.glob("*-stdout.log")) + [d / "rosout.log"] if f.exists()]:
            text = node_log.read_text(errors="replace")[-chars // 3:]
            if text.strip():
                out.append("--- %s:\n%s" % (node_log.name, text))
        return "\n".join(out)

    @staticmethod
    def stop(p, timeout=20):
        if p.poll() is None:
            os.killpg(p.pid, signal.SIGINT)  # its own process group: the launch and its nodes
            try:
                p.wait(timeout)
            except subprocess.TimeoutExpired:
                os.killpg(p.pid, signal.SIGKILL)
                p.wait()

    def close(self):
        for p in reversed(self.procs):
            self.stop(p)
