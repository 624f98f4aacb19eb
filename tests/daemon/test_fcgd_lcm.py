"""fcgd as a process, over UDP multicast inside this test's own network
namespace: a corpus of meshes (by path and inline) whose grasps are checked
here independently, garbage on the request channel, several clients under
load with bounded memory, SIGTERM under load, and the command line."""
import json
import os
import random
import signal
import subprocess
import sys
import time

import numpy as np

from conftest import URL, WAIT_S, Daemon, fcgd_path, rss_kb
from fcg_checks import wrench_hull_margin
from fcgd_client import (CUBE, TETRA, Client, box, make_request, octahedron, triangular_prism, write_obj)
from fcgmsg import daemon_status_t, grasp_response_t

OK, BAD_REQUEST, MESH_ERROR, NO_GRASP, BUSY, SHUTTING_DOWN = 0, 1, 2, 3, 4, 7

CORPUS = {
    "tetrahedron": TETRA,
    "cube": CUBE,
    "box": box(2.0, 1.0, 0.5, offset=(3, -1, 2)),
    "octahedron": octahedron(),
    "triangular_prism": triangular_prism(),
}


def volume_centroid(v, t):
    vol, c = 0.0, np.zeros(3)
    for a, b, d in t:
        w = np.dot(v[a], np.cross(v[b], v[d])) / 6
        vol += w
        c += w * (v[a] + v[b] + v[d]) / 4
    return c / vol


def on_surface_face(p, n, v, t):
    """True when p lies inside a mesh triangle whose inward normal is n."""
    for a, b, d in t:
        out = np.cross(v[b] - v[a], v[d] - v[a])
        out /= np.linalg.norm(out)
        if np.linalg.norm(-out - n) > 1e-9 or abs(np.dot(out, p - v[a])) > 1e-9:
            continue
        m = np.array([v[b] - v[a], v[d] - v[a], out]).T
        l1, l2, _ = np.linalg.solve(m, p - v[a])
        if l1 >= -1e-9 and l2 >= -1e-9 and l1 + l2 <= 1 + 1e-9:
            return True
    return False


def check_response_independently(resp, mesh, mu):
    v = np.array(mesh[0], dtype=float)
    t = mesh[1]
    com = volume_centroid(v, t)
    scale = max(np.linalg.norm(x - com) for x in v)
    assert np.allclose(resp.center_of_mass, com, atol=1e-9)
    assert abs(resp.torque_scale - scale) < 1e-9
    assert resp.num_grasps == len(resp.grasps) > 0
    for g in resp.grasps:
        assert len(set(g.faces)) == 4
        assert [c.face for c in g.contacts] == list(g.faces)
        assert g.epsilon > 0 and 0 <= g.quality <= 1
        contacts = []
        for c in g.contacts:
            p, n = np.array(c.point), np.array(c.normal)
            assert abs(np.linalg.norm(n) - 1) < 1e-12
            assert on_surface_face(p, n, v, t), "contact not on a face with that normal"
            contacts.append({"point": p, "normal": n})
        assert wrench_hull_margin(contacts, mu, com, scale) > 0, "not force closure by the independent check"


def test_corpus_by_path_and_inline_verified_independently(daemon, tmp_path):
    client = Client(URL, daemon.suffix, "corpus")
    requests = {}
    rid = 1000
    for name, mesh in CORPUS.items():
        for how in ("path", "inline"):
            rid += 1
            if how == "path":
                req = make_request(rid, "corpus", client.reply_channel,
                                   mesh_path=write_obj(str(tmp_path / f"{name}.obj"), mesh), max_grasps=3)
            else:
                req = make_request(rid, "corpus", client.reply_channel, mesh=mesh, max_grasps=3)
            requests[rid] = (name, mesh, req)
            client.send(req)
    client.wait_for(lambda: len(client.replies) >= len(requests))
    ids = [r.request_id for _, r in client.replies]
    assert sorted(ids) == sorted(requests), "every request answered once, with its own id"
    by_name = {}
    for channel, resp in client.replies:
        name, mesh, req = requests[resp.request_id]
        assert channel == client.reply_channel and resp.client_id == "corpus"
        assert resp.status == OK, (name, resp.status_message)
        assert resp.daemon_id == "fcgd" + daemon.suffix
        check_response_independently(resp, mesh, req.mu)
        by_name.setdefault(name, []).append(resp)
    for name, (a, b) in by_name.items():
        # The same mesh by path (loaded in the child process) and inline: the same grasps.
        assert [g.encode() for g in a.grasps] == [g.encode() for g in b.grasps], name


def test_garbage_is_counted_and_the_daemon_keeps_serving(daemon):
    default_channel = "FCG_GRASP_RESPONSE" + daemon.suffix
    client = Client(URL, daemon.suffix, "garbage", extra_channels=(default_channel,))
    before = daemon.wait_status(lambda s: True)
    rng = random.Random(4)
    undecodable = 0
    for _ in range(50):
        client.publish(bytes(rng.randrange(256) for _ in range(rng.randrange(300))))
        undecodable += 1
    good = make_request(7, "garbage", client.reply_channel, mesh=TETRA).encode()
    for cut in (0, 5, 12):  # too short for a request id
        client.publish(good[:cut])
        undecodable += 1
    cuts = (16, 30, 60, len(good) - 1)  # request id readable: answered BAD_REQUEST
    for cut in cuts:
        client.publish(good[:cut])
    for other in (daemon_status_t(), grasp_response_t()):  # the wrong type
        client.publish(other.encode())
        undecodable += 1
    s = daemon.wait_status(lambda s: s.dropped_undecodable - before.dropped_undecodable >= undecodable and
                           s.malformed_requests - before.malformed_requests >= len(cuts))
    assert s.dropped_undecodable - before.dropped_undecodable == undecodable
    assert s.malformed_requests - before.malformed_requests == len(cuts)
    client.wait_for(lambda: len(client.replies) >= len(cuts))
    assert all(r.status == BAD_REQUEST and r.request_id == 7 for _, r in client.replies)
    assert "malformed" in client.replies[0][1].status_message
    client.replies.clear()
    resp = client.ask(make_request(8, "garbage", client.reply_channel, mesh=TETRA))
    assert resp.status == OK


def test_several_clients_under_load_every_request_answered_once_memory_bounded(daemon, tmp_path):
    cube = write_obj(str(tmp_path / "cube.obj"), CUBE)
    here = os.path.dirname(os.path.abspath(__file__))
    rss = []
    for rnd in range(4):
        procs = [subprocess.Popen([sys.executable, os.path.join(here, "fcgd_client.py"), URL, daemon.suffix,
                                   f"load{rnd}c{i}", "100", "8", cube], stdout=subprocess.PIPE, text=True)
                 for i in range(4)]
        for p in procs:
            out, _ = p.communicate(timeout=600)
            assert p.returncode == 0
            summary = json.loads(out)
            assert summary["answers"] == 100 and summary["distinct"] == 100 and summary["missing"] == [], summary
            assert summary["wrong_client"] == 0
            assert set(summary["statuses"]) <= {str(OK), str(BUSY)}, summary
        rss.append(rss_kb(daemon.proc.pid))
        s = daemon.wait_status(lambda s: True)
        assert s.queue_depth <= s.queue_capacity and s.mesh_cache_entries <= s.mesh_cache_capacity
    # After two rounds have warmed caches and allocator pools, more rounds of
    # the same work must not keep growing the daemon. (One round was enough
    # until the cube's plans got 4x faster with its symmetry: under ASan the
    # first round then ends before the allocator reaches its steady state,
    # about 360 MB, which it reaches in the second and keeps within ~1 MB a
    # round over seven; with every set evaluated it is ~385 MB after one.)
    assert rss[3] - rss[1] < 16 * 1024, f"RSS grew from {rss[1]} kB to {rss[3]} kB"


def test_sigterm_under_load_exits_zero_within_the_bound(tmp_path):
    grace = 1.0
    d = Daemon(f"_S{os.getpid()}", "--workers", "2", "--queue", "16", "--shutdown-grace", str(grace))
    client = Client(URL, d.suffix, "term")
    n = 60
    for i in range(n):
        if i % 4 == 0:  # a long search, cut by its time budget (below the grace period)
            req = make_request(i, "term", client.reply_channel, mesh=octahedron(), time_budget_s=0.5,
                               mu=0.3, max_face_sets=0)
        else:
            req = make_request(i, "term", client.reply_channel, mesh=TETRA)
        client.send(req)
    d.wait_status(lambda s: s.requests_received == n)
    t0 = time.monotonic()
    d.proc.send_signal(signal.SIGTERM)
    rc = d.proc.wait(WAIT_S)
    elapsed = time.monotonic() - t0
    err = d.proc.stderr.read()
    assert rc == 0, err
    # The stated bound (daemon/README.md): --shutdown-grace plus one second.
    assert elapsed < grace + 1.0, f"took {elapsed:.2f} s"
    end = time.monotonic() + 0.5
    while time.monotonic() < end:
        client.lc.handle_timeout(50)
    ids = [r.request_id for _, r in client.replies]
    assert sorted(ids) == list(range(n)), "every request answered exactly once"
    statuses = {r.status for _, r in client.replies}
    assert statuses <= {OK, NO_GRASP, BUSY, SHUTTING_DOWN}
    assert "stopping" in err and "stopped" in err


def test_command_line():
    exe = fcgd_path()
    r = subprocess.run([exe, "--help"], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0 and "--channel-suffix" in r.stdout and "--max-request-triangles" in r.stdout
    r = subprocess.run([exe, "--version"], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0 and r.stdout.startswith("fcgd ")
    for args, part in ((["--workers", "0"], "--workers"), (["--queue", "x"], "--queue"),
                       (["--frobnicate", "1"], "unknown option"), (["--cache"], "needs a value"),
                       (["--cache-mb", "-1"], "--cache-mb"), (["--cache-mb", "1048577"], "--cache-mb"),
                       (["--verbose"], "unknown option '--verbose'"),  # last, and still named unknown
                       (["--log-level", "loud"], "--log-level"), (["--channel-suffix", "x" * 60], "63"),
                       # FCG_GRASP_RESPONSE + 46 characters is 64, one over LCM's limit.
                       (["--channel-suffix", "x" * 46], "63"),
                       # 45 fit: the suffix passes and the bad URL is what fails.
                       (["--channel-suffix", "x" * 45, "--lcm-url", "bogus://nowhere"], "lcm_create"),
                       (["--lcm-url", "bogus://nowhere"], "lcm_create"),
                       (["--loader", "/nonexistent/fcgd-load"], "loader")):
        r = subprocess.run([exe, *args], capture_output=True, text=True, timeout=60)
        assert r.returncode == 2, (args, r.stderr)
        assert part in r.stderr, (args, r.stderr)
