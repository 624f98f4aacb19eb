"""The clients against a running fcgd (inside this test's network
namespace): fcg-tool request prints `fcg-tool grasp`'s output for the same
mesh, error answers and silence get their exit codes, retries reach a daemon
that starts late; the README's C client gets grasps."""
import json
import os
import subprocess

from conftest import URL, Daemon
from fcgd_client import CUBE, TETRA, write_obj


def tool():
    path = os.environ.get("FCG_TOOL")
    assert path and os.access(path, os.X_OK), "FCG_TOOL must name fcg-tool (run through ctest)"
    return path


def run(*args, timeout=120):
    return subprocess.run([tool(), *args], capture_output=True, text=True, timeout=timeout)


def without_times(doc):
    doc["search"].pop("time_s")
    return doc


def request(daemon, *args):
    return run("request", *args, "--lcm-url", URL, "--channel-suffix", daemon.suffix, "--timeout", "60")


def test_request_prints_what_grasp_prints(daemon, tmp_path):
    cube = write_obj(str(tmp_path / "cube.obj"), CUBE)
    local = run("grasp", cube, "--mu", "0.4", "--json")
    assert local.returncode == 0, local.stderr
    for extra in ([], ["--inline"]):
        remote = request(daemon, cube, "--mu", "0.4", "--json", *extra)
        assert remote.returncode == 0, remote.stderr
        assert without_times(json.loads(remote.stdout)) == without_times(json.loads(local.stdout)), extra
    human_local = run("grasp", cube, "--mu", "0.4")
    human_remote = request(daemon, cube, "--mu", "0.4")
    assert human_remote.returncode == 0, human_remote.stderr
    strip = lambda out: [line for line in out.splitlines() if not line.startswith("time:")]  # noqa: E731
    assert strip(human_remote.stdout) == strip(human_local.stdout)
    assert len(strip(human_remote.stdout)) > 5
    # --svg: the same picture as fcg-tool grasp draws (no timings in it).
    local_svg, remote_svg = tmp_path / "local.svg", tmp_path / "remote.svg"
    assert run("grasp", cube, "--mu", "0.4", "--svg", str(local_svg)).returncode == 0
    r = request(daemon, cube, "--mu", "0.4", "--svg", str(remote_svg))
    assert r.returncode == 0, r.stderr
    assert remote_svg.read_bytes() == local_svg.read_bytes() and b'class="contact' in local_svg.read_bytes()
    r = request(daemon, cube, "--svg", str(tmp_path / "no-such-dir" / "x.svg"))
    assert r.returncode == 2 and "cannot write" in r.stderr and r.stdout == ""  # refused before asking


def test_request_no_grasp_and_error_answers(daemon, tmp_path):
    cube = write_obj(str(tmp_path / "cube.obj"), CUBE)
    r = request(daemon, cube, "--mu", "0", "--json")
    assert r.returncode == 3 and "no force-closure grasp" in r.stderr
    assert json.loads(r.stdout)["grasps"] == []
    r = request(daemon, str(tmp_path / "missing.stl"))
    assert r.returncode == 2 and "MESH_ERROR" in r.stderr and "missing.stl" in r.stderr
    r = request(daemon, cube, "--max-grasps", "2", "--json")
    assert r.returncode == 0 and len(json.loads(r.stdout)["grasps"]) == 2
    r = run("request", cube, "--top", "2")
    assert r.returncode == 2 and "unknown option '--top'" in r.stderr


def test_request_without_a_daemon_times_out():
    r = run("request", "--lcm-url", URL, "--channel-suffix", "_nobody", "--timeout", "0.5", "--retry", "0.1")
    assert r.returncode == 4 and "no answer" in r.stderr


def test_retries_reach_a_daemon_that_starts_later(tmp_path):
    tetra = write_obj(str(tmp_path / "tetra.obj"), TETRA)
    suffix = f"_L{os.getpid()}"
    client = subprocess.Popen([tool(), "request", tetra, "--lcm-url", URL, "--channel-suffix", suffix,
                               "--timeout", "120", "--retry", "0.2", "--json"],
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    d = Daemon(suffix)
    try:
        out, err = client.communicate(timeout=150)
    finally:
        rc, derr = d.stop()
    assert client.returncode == 0, err
    assert json.loads(out)["faces"] == 4
    assert rc == 0, derr


def test_c_example_client_gets_grasps(daemon, tmp_path):
    exe = os.environ.get("FCG_EXAMPLE_CLIENT")
    assert exe and os.access(exe, os.X_OK), "FCG_EXAMPLE_CLIENT must name the example (run through ctest)"
    for mesh in ([], [write_obj(str(tmp_path / "tetra.obj"), TETRA)]):
        r = subprocess.run([exe, "--lcm-url", URL, "--channel-suffix", daemon.suffix, "--cycles", "2", *mesh],
                           capture_output=True, text=True, timeout=120)
        assert r.returncode == 0, r.stdout + r.stderr
        assert r.stdout.count("grasps; best") == 2 and r.stdout.count("finger 3 at") == 2
