"""Fixtures of the fcgd cross-process tests: an fcgd process started inside
this test's network namespace (see tools/in_netns.sh), awaited by its heartbeat."""
import os
import signal
import subprocess
import sys
import time

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "python"))  # fcg_checks
_gen = os.environ.get("FCGMSG_PYTHON")
assert _gen and os.path.isdir(_gen), "FCGMSG_PYTHON must name the generated bindings (run through ctest)"
sys.path.insert(0, _gen)

import lcm  # noqa: E402
from fcgmsg import daemon_status_t  # noqa: E402

URL = "udpm://239.255.76.67:7667?ttl=0"
WAIT_S = 120  # turns a hang into a failure; nothing depends on its length


def in_namespace():
    # The wrapper gives this process a namespace with only loopback.
    with open("/proc/net/dev") as f:
        names = [line.split(":")[0].strip() for line in f.readlines()[2:]]
    return names == ["lo"]


def fcgd_path():
    path = os.environ.get("FCGD")
    assert path and os.access(path, os.X_OK), "FCGD must name the fcgd binary (run through ctest)"
    return path


def rss_kb(pid):
    with open(f"/proc/{pid}/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    raise AssertionError("no VmRSS")


class Daemon:
    def __init__(self, suffix, *args):
        assert in_namespace(), "LCM tests must run inside their own network namespace (tools/in_netns.sh)"
        self.suffix = suffix
        env = dict(os.environ)
        # ASan keeps up to 256 MB of freed memory in quarantine by default; a
        # small quarantine keeps the memory-bound check about the daemon.
        if "ASAN_OPTIONS" in env or os.environ.get("FCG_ASAN"):
            env["ASAN_OPTIONS"] = env.get("ASAN_OPTIONS", "") + ":quarantine_size_mb=8"
        self.proc = subprocess.Popen(
            [fcgd_path(), "--lcm-url", URL, "--channel-suffix", suffix, "--daemon-id", "fcgd" + suffix,
             "--heartbeat", "0.2", *args],
            stderr=subprocess.PIPE, text=True)
        self.lc = lcm.LCM(URL)
        self.statuses = []
        self.lc.subscribe("FCG_DAEMON_STATUS" + suffix, self._on_status).set_queue_capacity(100000)
        self.wait_status(lambda s: True)

    def _on_status(self, channel, data):
        self.statuses.append(daemon_status_t.decode(data))

    def wait_status(self, pred, lc=None):
        """The first heartbeat from now on for which pred holds."""
        start = len(self.statuses)
        deadline = time.monotonic() + WAIT_S
        while time.monotonic() < deadline:
            for s in self.statuses[start:]:
                if pred(s):
                    return s
            start = len(self.statuses)
            assert self.proc.poll() is None, "fcgd exited: " + self.proc.stderr.read()
            self.lc.handle_timeout(100)
        raise AssertionError("no matching heartbeat from fcgd")

    def stop(self):
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGTERM)
        try:
            rc = self.proc.wait(WAIT_S)
        finally:
            if self.proc.poll() is None:
                self.proc.kill()
        err = self.proc.stderr.read()
        return rc, err


@pytest.fixture(scope="module")
def daemon():
    d = Daemon(f"_T{os.getpid()}", "--workers", "2", "--queue", "64", "--cache", "8")
    yield d
    rc, err = d.stop()
    assert rc == 0, err
