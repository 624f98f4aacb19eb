"""A small fcgd client for the tests (PyPI lcm + bindings generated from
lcmtypes/), and the test corpus of meshes. Run as a script it is one load
client: python fcgd_client.py URL SUFFIX NAME COUNT WINDOW MESH_PATH
prints a JSON summary of what came back."""
import json
import os
import sys
import time

if __name__ == "__main__":  # as a script: the generated bindings come from the environment
    sys.path.insert(0, os.environ["FCGMSG_PYTHON"])
import lcm  # noqa: E402
from fcgmsg import grasp_request_t, grasp_response_t

WAIT_S = 120

# name -> (vertices, triangles counter-clockwise seen from outside)
TETRA = ([(1, 1, 1), (1, -1, -1), (-1, 1, -1), (-1, -1, 1)], [(0, 1, 2), (0, 3, 1), (0, 2, 3), (1, 3, 2)])
CUBE = ([(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)],
        [(0, 2, 1), (0, 3, 2), (4, 5, 6), (4, 6, 7), (0, 1, 5), (0, 5, 4), (1, 2, 6), (1, 6, 5), (2, 3, 7),
         (2, 7, 6), (3, 0, 4), (3, 4, 7)])


def box(sx, sy, sz, offset=(0, 0, 0)):
    v = [(x * sx + offset[0], y * sy + offset[1], z * sz + offset[2]) for x, y, z in CUBE[0]]
    return v, CUBE[1]


def octahedron():
    v = [(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1)]
    t = []
    for sx in (0, 1):
        for sy in (2, 3):
            for sz in (4, 5):
                # (+x, +y, +z) is counter-clockwise from outside; each minus flips it
                negatives = (sx == 1) + (sy == 3) + (sz == 5)
                t.append((sx, sy, sz) if negatives % 2 == 0 else (sx, sz, sy))
    return v, t


def triangular_prism():
    v = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (0, 1, 1)]
    t = [(0, 2, 1), (3, 4, 5), (0, 1, 4), (0, 4, 3), (1, 2, 5), (1, 5, 4), (2, 0, 3), (2, 3, 5)]
    return v, t


def write_obj(path, mesh):
    v, t = mesh
    with open(path, "w") as f:
        f.writelines(f"v {x!r} {y!r} {z!r}\n" for x, y, z in v)
        f.writelines(f"f {a + 1} {b + 1} {c + 1}\n" for a, b, c in t)
    return path


def make_request(request_id, client_id, reply_channel, mesh=None, mesh_path="", mu=0.5, **fields):
    r = grasp_request_t()
    r.request_id = request_id
    r.utime = int(time.time() * 1e6)
    r.client_id = client_id
    r.reply_channel = reply_channel
    r.mesh_path = mesh_path
    if mesh is not None:
        r.vertices = [list(map(float, p)) for p in mesh[0]]
        r.triangles = [list(t) for t in mesh[1]]
    r.num_vertices = len(r.vertices)
    r.num_triangles = len(r.triangles)
    r.mu = mu
    r.edge_margin = -1.0
    for k, val in fields.items():
        setattr(r, k, val)
    return r


class Client:
    def __init__(self, url, suffix, name, extra_channels=()):
        self.lc = lcm.LCM(url)
        self.name = name
        self.suffix = suffix
        self.reply_channel = f"R_{name}{suffix}"[:63]
        self.replies = []
        for ch in (self.reply_channel, *extra_channels):
            # LCM keeps 30 unhandled messages per subscription by default and
            # drops the rest: a client that sends a burst must keep more.
            self.lc.subscribe(ch, self._on_reply).set_queue_capacity(100000)

    def _on_reply(self, channel, data):
        self.replies.append((channel, grasp_response_t.decode(data)))

    def publish(self, data):
        self.lc.publish("FCG_GRASP_REQUEST" + self.suffix, data)

    def send(self, req):
        self.publish(req.encode())

    def wait_for(self, pred):
        deadline = time.monotonic() + WAIT_S
        while not pred():
            if time.monotonic() > deadline:
                raise AssertionError(f"{self.name}: no answer in {WAIT_S} s ({len(self.replies)} so far)")
            self.lc.handle_timeout(50)

    def ask(self, req):
        """Send one request, return its response (first answer with its id)."""
        self.send(req)
        self.wait_for(lambda: any(r.request_id == req.request_id for _, r in self.replies))
        return next(r for _, r in self.replies if r.request_id == req.request_id)

    def run_load(self, count, window, mesh_path):
        """count requests with at most window outstanding: tetrahedra inline
        and, every third, a cube by path."""
        sent = 0
        while sent < count or len(self.replies) < sent:
            while sent < count and sent - len(self.replies) < window:
                if sent % 3 == 2:
                    req = make_request(sent, self.name, self.reply_channel, mesh_path=mesh_path)
                else:
                    req = make_request(sent, self.name, self.reply_channel, mesh=TETRA)
                self.send(req)
                sent += 1
            before = len(self.replies)
            self.wait_for(lambda: len(self.replies) > before)
        # Late duplicates would come right after: listen a little longer.
        end = time.monotonic() + 0.5
        while time.monotonic() < end:
            self.lc.handle_timeout(50)
        ids = [r.request_id for _, r in self.replies]
        statuses = {}
        for _, r in self.replies:
            statuses[r.status] = statuses.get(r.status, 0) + 1
        wrong_client = sum(1 for _, r in self.replies if r.client_id != self.name)
        return {"sent": sent, "answers": len(ids), "distinct": len(set(ids)),
                "missing": sorted(set(range(count)) - set(ids)), "statuses": statuses,
                "wrong_client": wrong_client}


if __name__ == "__main__":
    url, suffix, name, count, window, mesh_path = sys.argv[1:7]
    print(json.dumps(Client(url, suffix, name).run_load(int(count), int(window), mesh_path)))
