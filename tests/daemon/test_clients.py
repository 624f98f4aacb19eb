"""The clients against a running fcgd (inside this test's network
namespace): fcg-tool request prints `fcg-tool grasp`'s output for the same
mesh, error answers and silence get their exit codes, retries reach a daemon
that starts late, garbage on the reply channel is reported and ignored; the
README's C client gets grasps."""
import json
import os
import random
import struct
import subprocess
import threading
import time

import lcm
from conftest import URL, WAIT_S, Daemon
from fcgd_client import CUBE, TETRA, box, write_obj
from fcgmsg import daemon_status_t, grasp_request_t, grasp_response_t, grasp_t


def tool():
    path = os.environ.get("FCG_TOOL")
    assert path and os.access(path, os.X_OK), "FCG_TOOL must name fcg-tool (run through ctest)"
    return path


def run(*args, timeout=120):
    return subprocess.run([tool(), *args], capture_output=True, text=True, timeout=timeout)


def without_times(doc):
    """The document without its times, and without what only a plan made in
    the tool's own process knows (fcgd's answer has no such fields): the
    load options and the cone edge count. The load's warnings stay: fcgd
    sends them."""
    doc["search"].pop("time_s")
    for key in ("load", "cone_edges"):
        doc.pop(key, None)
    return doc


def request(daemon, *args):
    return run("request", *args, "--lcm-url", URL, "--channel-suffix", daemon.suffix, "--timeout", "60")


def box_and_speck():
    """A box and a small tetrahedron 50 sizes away: fcgd plans on the box
    alone, rebuilt from the kept body."""
    v, t = box(1, 0.7, 0.4)
    n = len(v)
    return (list(v) + [(x * 0.01 + 50, y * 0.01, z * 0.01) for x, y, z in TETRA[0]],
            list(t) + [(a + n, b + n, c + n) for a, b, c in TETRA[1]])


def test_request_prints_what_grasp_prints(daemon, tmp_path):
    cube = write_obj(str(tmp_path / "cube.obj"), CUBE)
    # Two bodies: the box's tolerances were the whole file's size in the tool
    # and the box's own in fcgd, and contacts differed by 1e-8.
    two = write_obj(str(tmp_path / "box_and_speck.obj"), box_and_speck())
    for mesh in (cube, two):
        local = run("grasp", mesh, "--mu", "0.4", "--json")
        assert local.returncode == 0, local.stderr
        for extra in ([], ["--inline"]):
            remote = request(daemon, mesh, "--mu", "0.4", "--json", *extra)
            assert remote.returncode == 0, remote.stderr
            assert without_times(json.loads(remote.stdout)) == without_times(json.loads(local.stdout)), (mesh, extra)
    # The file's warning reached the answer: by path from fcgd's loader, inline
    # from this side's load; the human output shows it too.
    assert "2 disconnected bodies" in " ".join(json.loads(local.stdout)["warnings"])
    for extra in ([], ["--inline"]):
        human = request(daemon, two, "--mu", "0.4", *extra)
        assert human.returncode == 0 and "warning:     the mesh holds 2 disconnected bodies" in human.stdout, extra
    # A centre of mass of the request's own reaches fcgd's plan.
    com = ["--center-of-mass", "0.6,0.45,0.5"]
    local_com = run("grasp", cube, "--mu", "0.4", "--json", *com)
    remote_com = request(daemon, cube, "--mu", "0.4", "--json", *com)
    assert remote_com.returncode == 0, remote_com.stderr
    assert json.loads(remote_com.stdout)["center_of_mass"] == [0.6, 0.45, 0.5]
    assert without_times(json.loads(remote_com.stdout)) == without_times(json.loads(local_com.stdout))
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


def fake_answer(request_id, client_id, grasps=2):
    """A well-formed grasp_response_t that fcgd did not send."""
    r = grasp_response_t()
    r.request_id = request_id
    r.client_id = client_id
    r.daemon_id = "impostor"
    r.status = grasp_response_t.OK
    r.num_faces = 6
    r.grasps = []
    for i in range(grasps):
        g = grasp_t()
        g.type = grasp_t.CONCURRENT
        g.faces = [i, i + 1, i + 2, i + 3]
        r.grasps.append(g)
    r.num_grasps = len(r.grasps)
    r.no_grasp_reason = "not from fcgd"
    return r


def malformed_answers(request_id, client_id):
    """(bytes, carries request_id) pairs, none a well-formed grasp_response_t."""
    r = fake_answer(request_id, client_id)
    good = r.encode()
    client_at = 8 + 8 + 8  # fingerprint, request_id, utime, then client_id's length
    status_message_at = client_at + 4 + len(client_id.encode()) + 1 + 4 + len(r.daemon_id) + 1 + 4
    num_grasps_at = status_message_at + 4 + 1 + 4 + 24 + 8 + 8

    def patched(at, value, base=good):
        return base[:at] + struct.pack(">i", value) + base[at + 4:]

    assert struct.unpack(">i", good[num_grasps_at:num_grasps_at + 4])[0] == 2  # the map above is right
    unterminated = bytearray(good)
    unterminated[client_at + 4 + len(client_id.encode())] = ord("x")
    ours = [good[:len(good) // 2], good + b"\0", patched(num_grasps_at, 2**31 - 1), patched(num_grasps_at, -1),
            patched(num_grasps_at, 3), bytes(unterminated), patched(status_message_at, 2**31 - 1),
            patched(client_at, 0)]
    status = daemon_status_t()
    rng = random.Random(7)
    others = [status.encode(), good[:12], bytes(rng.randrange(256) for _ in range(300))]
    # more than fcg-tool shows: the rest are only counted
    cuts = [good[:rng.randrange(16, len(good))] for _ in range(14)]
    return [(m, True) for m in ours] + [(m, False) for m in others] + [(m, True) for m in cuts]


def test_request_ignores_garbage_on_its_reply_channel(tmp_path):
    """A fake publisher answers on fcg-tool request's reply channel before fcgd
    does: truncated and damaged answers (most with the request's own id), other
    types, random bytes, and well-formed answers for another request id and for
    another client. fcgd starts only once the tool has said what it ignored;
    the tool then prints fcgd's answer, the one `fcg-tool grasp` prints."""
    cube = write_obj(str(tmp_path / "cube.obj"), CUBE)
    local = run("grasp", cube, "--mu", "0.4", "--json")
    assert local.returncode == 0, local.stderr
    suffix = f"_G{os.getpid()}"
    lc = lcm.LCM(URL)
    asked = []
    lc.subscribe("FCG_GRASP_REQUEST" + suffix, lambda ch, data: asked.append(grasp_request_t.decode(data)))
    client = subprocess.Popen([tool(), "request", cube, "--mu", "0.4", "--json", "--lcm-url", URL,
                               "--channel-suffix", suffix, "--timeout", "120", "--retry", "0.2"],
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    err_lines = []
    reader = threading.Thread(target=lambda: err_lines.extend(client.stderr), daemon=True)
    reader.start()
    d = None
    try:
        deadline = time.monotonic() + WAIT_S
        while not asked and time.monotonic() < deadline:
            lc.handle_timeout(50)
        assert asked, "fcg-tool request sent nothing"
        q = asked[0]
        reply = q.reply_channel
        garbage = malformed_answers(q.request_id, q.client_id)
        for data, _ in garbage:
            lc.publish(reply, data)
            time.sleep(0.005)  # within LCM's 30-message queue of the tool's subscription
        lc.publish(reply, fake_answer(q.request_id + 1, q.client_id).encode())  # another request's
        lc.publish(reply, fake_answer(q.request_id, "someone else").encode())   # another client's
        deadline = time.monotonic() + WAIT_S
        while not any("only counted" in line for line in err_lines) and time.monotonic() < deadline:
            time.sleep(0.05)
        assert client.poll() is None, "fcg-tool request stopped on garbage: " + "".join(err_lines)
        time.sleep(0.5)  # the last, unreported ones
        d = Daemon(suffix)
        client.wait(timeout=150)  # its few kB of JSON fit the pipe
        out = client.stdout.read()
    finally:
        if client.poll() is None:
            client.kill()
        if d is not None:
            rc, derr = d.stop()
            assert rc == 0, derr
    reader.join(10)
    err = "".join(err_lines)
    assert client.returncode == 0, err
    assert without_times(json.loads(out)) == without_times(json.loads(local.stdout))
    shown = [line for line in err_lines if line.startswith(f"fcg-tool request: ignored a message on {reply}")]
    assert len(shown) == 10, err
    assert sum("with this request's id" in line for line in shown) == sum(ours for _, ours in garbage[:10]), err
    assert all("grasp_response_t" in line for line in shown), err
    for what in ("does not fit the message at num_grasps", "bytes left over", "not terminated where its length says",
                 "is not fcgmsg.grasp_response_t's", "message ends"):
        assert what in err, (what, err)
    assert f"ignored {len(garbage)} messages on {reply} that did not decode as grasp_response_t" in err, err
    assert "impostor" not in err and "someone else" not in err


def test_c_example_client_gets_grasps(daemon, tmp_path):
    exe = os.environ.get("FCG_EXAMPLE_CLIENT")
    assert exe and os.access(exe, os.X_OK), "FCG_EXAMPLE_CLIENT must name the example (run through ctest)"
    for mesh in ([], [write_obj(str(tmp_path / "tetra.obj"), TETRA)]):
        r = subprocess.run([exe, "--lcm-url", URL, "--channel-suffix", daemon.suffix, "--cycles", "2", *mesh],
                           capture_output=True, text=True, timeout=120)
        assert r.returncode == 0, r.stdout + r.stderr
        assert r.stdout.count("grasps; best") == 2 and r.stdout.count("finger 3 at") == 2
