"""fcg-tool grasp --svg and faces --svg: the picture parses, holds one panel
per grasp of the same run's JSON, draws each contact where the documented
projection (recomputed here from the panel's data-view attributes) puts its
data-point, draws exactly the faces turned to the viewer, is the same bytes on
every run and under a locale with a decimal comma, and is written whole or
not at all."""
import json
import os
import re
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from conftest import run
from test_fcg_tool_grasp import CUBE_OBJ, TETRA_OBJ

SVG = "{http://www.w3.org/2000/svg}"


def vec(text):
    return np.array([float(x) for x in text.split()])


def panels(root, kind):
    return [g for g in root.iter(SVG + "g") if g.get("class") == "panel" and g.get("data-kind") == kind]


def items(panel, tag, cls):
    return [e for e in panel.iter(SVG + tag) if e.get("class", "").split()[:1] == [cls]]


def project(panel, p):
    """svg x = ox + s (p . right), svg y = oy - s (p . up), as svg_writer.h documents."""
    right, up = vec(panel.get("data-view-right")), vec(panel.get("data-view-up"))
    s = float(panel.get("data-scale"))
    ox, oy = vec(panel.get("data-origin"))
    return ox + s * np.dot(p, right), oy - s * np.dot(p, up)


def check_view(panel):
    right, up = vec(panel.get("data-view-right")), vec(panel.get("data-view-up"))
    assert abs(np.linalg.norm(right) - 1) < 1e-12 and abs(np.linalg.norm(up) - 1) < 1e-12
    assert abs(np.dot(right, up)) < 1e-12
    toward = np.cross(right, up)
    # One of the documented views: +z up (right horizontal), elevation +-30 degrees.
    assert abs(right[2]) < 1e-12 and abs(abs(toward[2]) - 0.5) < 1e-12
    return toward


def seen_faces(face_table, toward):
    """Faces whose outward normal (minus the inward one) points to the viewer,
    and those too close to edge-on for the test to call."""
    seen, unsure = set(), set()
    for f in face_table:
        c = -np.dot(f["normal"], toward)
        if abs(c) < 1e-6:
            unsure.add(f["id"])
        elif c > 0:
            seen.add(f["id"])
    return seen, unsure


def face_table(tool, mesh):
    args = ["faces", "--json"] + ([mesh] if mesh else [])
    return json.loads(run(tool, *args).stdout)["face_table"]


def write_mesh(tmp_path, name):
    path = tmp_path / name
    path.write_text({"cube.obj": CUBE_OBJ, "tetra.obj": TETRA_OBJ}[name])
    return str(path)


def without_times(text):
    return re.sub(r"time:.*\n", "", text)


@pytest.mark.parametrize("mesh,extra", [("cube.obj", []), ("tetra.obj", []),
                                        (None, ["--max-face-sets", "400", "--top", "2"])])
def test_grasp_svg_matches_json(tool, tmp_path, mesh, extra):
    mesh = write_mesh(tmp_path, mesh) if mesh else None
    margs = [mesh] if mesh else []
    out = tmp_path / "g.svg"
    r = run(tool, "grasp", *margs, *extra, "--json", "--svg", str(out))
    assert r.returncode == 0, r.stderr
    doc = json.loads(r.stdout)
    # The JSON is what it is without --svg (but for the timings).
    plain = json.loads(run(tool, "grasp", *margs, *extra, "--json").stdout)
    doc["search"].pop("time_s"), plain["search"].pop("time_s")
    assert doc == plain
    table = face_table(tool, mesh)
    root = ET.parse(out).getroot()
    assert root.tag == SVG + "svg"
    grasp_panels = panels(root, "grasp")
    assert len(grasp_panels) == len(doc["grasps"]) >= 1
    assert not panels(root, "object") and not panels(root, "faces")
    for i, (panel, g) in enumerate(zip(grasp_panels, doc["grasps"])):
        assert panel.get("data-grasp") == str(i) and panel.get("data-type") == g["type"]
        toward = check_view(panel)
        # Exactly the faces turned to the viewer are drawn, each once.
        drawn = [int(e.get("data-face")) for e in items(panel, "path", "face")]
        assert len(drawn) == len(set(drawn))
        seen, unsure = seen_faces(table, toward)
        assert set(drawn) - unsure == seen
        assert 1 <= len(drawn) < doc["faces"]
        dots = items(panel, "circle", "contact")
        assert sorted(int(d.get("data-contact")) for d in dots) == [1, 2, 3, 4]
        for d in dots:
            k = int(d.get("data-contact")) - 1
            c = g["contacts"][k]
            point = vec(d.get("data-point"))
            assert np.allclose(point, c["point"], rtol=1e-12, atol=0)
            assert int(d.get("data-face")) == c["face"]
            x, y = project(panel, np.array(c["point"]))
            assert abs(float(d.get("cx")) - x) < 1e-2 and abs(float(d.get("cy")) - y) < 1e-2
            # Hidden (drawn hollow) exactly when its face is not drawn.
            assert ("hidden" in d.get("class").split()) == (c["face"] not in drawn)
        # Each arrow ends at its contact and points along the force direction.
        arrows = {int(a.get("data-contact")): a for a in items(panel, "path", "force")}
        for k, a in arrows.items():
            c = g["contacts"][k - 1]
            nums = [float(v) for v in re.findall(r"-?[0-9.]+", a.get("d"))]
            tail, tip = np.array(nums[0:2]), np.array(nums[4:6])
            p = np.array(c["point"])
            assert np.allclose(tip, project(panel, p), atol=1e-2)
            ahead = np.array(project(panel, p + np.array(c["force_direction"]))) - np.array(project(panel, p))
            drawn_dir = tip - tail
            assert np.dot(drawn_dir, ahead) > 0
            cross = drawn_dir[0] * ahead[1] - drawn_dir[1] * ahead[0]
            assert abs(cross) < 1e-2 * np.linalg.norm(drawn_dir) * np.linalg.norm(ahead)
        caption = " ".join(t.text for t in items(panel, "text", "caption"))
        assert g["type"] in caption and "faces " + " ".join(map(str, g["faces"])) in caption
        assert "Q %.4f" % g["quality"] in caption and "mu 0.25" in caption
        assert os.path.basename(doc["mesh"]) in caption


def test_faces_on_one_face_set_share_the_view(tool, tmp_path):
    out = tmp_path / "g.svg"
    assert run(tool, "grasp", write_mesh(tmp_path, "cube.obj"), "--svg", str(out)).returncode == 0
    views = {(p.get("data-view-right"), p.get("data-view-up")) for p in panels(ET.parse(out).getroot(), "grasp")}
    assert len(views) == 1


def test_human_output_unchanged(tool, tmp_path):
    mesh = write_mesh(tmp_path, "cube.obj")
    with_svg = run(tool, "grasp", mesh, "--svg", str(tmp_path / "g.svg"))
    plain = run(tool, "grasp", mesh)
    assert with_svg.returncode == plain.returncode == 0
    assert without_times(with_svg.stdout) == without_times(plain.stdout) and with_svg.stderr == ""


def comma_locale(tmp_path_factory):
    """An environment whose LC_ALL has a decimal comma: an installed one, else
    one built with localedef into a temporary folder (LOCPATH). None when
    neither is possible."""
    def decimal_point(env):
        code = "import locale; locale.setlocale(locale.LC_ALL, ''); print(locale.localeconv()['decimal_point'])"
        r = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True)
        return r.stdout.strip() if r.returncode == 0 else None

    names = subprocess.run(["locale", "-a"], capture_output=True, text=True).stdout.split()
    for name in names:
        if re.match(r"(de_DE|fr_FR|it_IT|es_ES|nl_NL|pt_BR|ru_RU)", name):
            env = dict(os.environ, LC_ALL=name)
            if decimal_point(env) == ",":
                return env
    if not shutil.which("localedef"):
        return None
    folder = tmp_path_factory.mktemp("locale")
    r = subprocess.run(["localedef", "-i", "de_DE", "-f", "UTF-8", str(folder / "de_DE.UTF-8")],
                       capture_output=True, text=True)
    env = dict(os.environ, LOCPATH=str(folder), LC_ALL="de_DE.UTF-8")
    if r.returncode in (0, 1) and decimal_point(env) == ",":  # 1: built, with warnings
        return env
    return None


def test_svg_is_deterministic_and_locale_free(tool, tmp_path, tmp_path_factory):
    mesh = write_mesh(tmp_path, "cube.obj")
    outs = [tmp_path / n for n in ("a.svg", "b.svg", "c.svg", "d.svg")]
    assert run(tool, "grasp", mesh, "--svg", str(outs[0])).returncode == 0
    assert run(tool, "grasp", mesh, "--svg", str(outs[1])).returncode == 0
    env = comma_locale(tmp_path_factory)
    if env is None:  # no locale with a decimal comma can be had: set one anyway (glibc falls back to C)
        env = dict(os.environ, LC_ALL="de_DE.UTF-8", LC_NUMERIC="de_DE.UTF-8")
    r = subprocess.run([tool, "grasp", mesh, "--svg", str(outs[2])], env=env, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    r = subprocess.run([tool, "faces", mesh, "--svg", str(outs[3])], env=env, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    data = [o.read_bytes() for o in outs[:3]]
    assert data[0] == data[1] == data[2]
    # The example, planned on several threads, the same way.
    example = [tmp_path / "x1.svg", tmp_path / "x2.svg"]
    for path, threads in zip(example, ("1", "2")):
        assert run(tool, "grasp", "--max-face-sets", "300", "--threads", threads, "--svg", str(path)).returncode == 0
    assert example[0].read_bytes() == example[1].read_bytes()
    assert run(tool, "faces", mesh, "--svg", str(tmp_path / "e.svg")).returncode == 0
    assert outs[3].read_bytes() == (tmp_path / "e.svg").read_bytes()
    # Whatever the locale: every number is a plain C number (float() refuses "0,5").
    for path in (outs[2], outs[3]):
        for e in ET.parse(path).getroot().iter():
            for name, value in e.attrib.items():
                if name in ("cx", "cy", "x", "y", "x1", "y1", "x2", "y2", "data-scale"):
                    float(value)
                elif name in ("data-point", "data-view-right", "data-view-up", "data-origin"):
                    assert len(vec(value)) in (2, 3)
                elif name == "d":  # "x,y" pairs: one comma between two C numbers
                    for pair in re.findall(r"[-0-9.,]+", value):
                        assert re.fullmatch(r"-?[0-9]+(\.[0-9]+)?,-?[0-9]+(\.[0-9]+)?", pair), pair


def test_no_grasp_writes_the_object_and_the_reason(tool, tmp_path):
    mesh = write_mesh(tmp_path, "cube.obj")
    out = tmp_path / "none.svg"
    r = run(tool, "grasp", mesh, "--mu", "0", "--svg", str(out))
    assert r.returncode == 3 and "no face set passed orientation" in r.stdout
    root = ET.parse(out).getroot()
    assert not panels(root, "grasp")
    (panel,) = panels(root, "object")
    toward = check_view(panel)
    seen, unsure = seen_faces(face_table(tool, mesh), toward)
    assert not unsure and {int(e.get("data-face")) for e in items(panel, "path", "face")} == seen
    assert not items(panel, "circle", "contact")
    caption = " ".join(t.text for t in items(panel, "text", "caption"))
    assert "no force-closure grasp: no face set passed orientation" in caption


def test_a_long_reason_is_wrapped_inside_the_picture(tool, tmp_path):
    # A plate 1e-7 thick: the default margin excludes its sides and the
    # reason ends with the margin that would do. It was one 205-character
    # line in a 380-unit panel, its hint cut off (an audit).
    mesh = tmp_path / "plate.obj"
    t = 1e-7
    mesh.write_text("".join(f"v {x} {y} {z}\n" for z in (0, t) for y in (0, 1) for x in (0, 1)) +
                    "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n")
    out = tmp_path / "plate.svg"
    r = run(tool, "grasp", str(mesh), "--svg", str(out))
    assert r.returncode == 3, r.stderr
    reason = next(l for l in r.stdout.splitlines() if l.startswith("no force-closure grasp:"))
    assert "leaves four faces room for a finger" in reason and len(reason) > 150
    root = ET.parse(out).getroot()
    (panel,) = panels(root, "object")
    lines = items(panel, "text", "caption")
    assert " ".join(t.text for t in lines).startswith(reason)  # all of it, in order
    assert all(len(t.text) <= 52 for t in lines), [t.text for t in lines]
    height = float(root.get("height"))
    assert float(root.get("viewBox").split()[3]) == height
    assert max(float(t.get("y")) for t in lines) + 8 <= height  # the last line inside the picture


def test_unwritable_svg_path(tool, tmp_path):
    mesh = write_mesh(tmp_path, "cube.obj")
    r = run(tool, "grasp", mesh, "--svg", "/nonexistent-dir/x.svg")
    assert r.returncode == 2 and r.stdout == ""
    assert "/nonexistent-dir/x.svg" in r.stderr and "No such file or directory" in r.stderr
    assert not os.path.exists("/nonexistent-dir/x.svg") and not os.path.exists("/nonexistent-dir/x.svg.tmp")
    # The path is checked before planning: a search that would find nothing
    # (exit 3, "no force-closure grasp") is not reached.
    r = run(tool, "grasp", mesh, "--mu", "0", "--svg", "/nonexistent-dir/x.svg")
    assert r.returncode == 2 and "/nonexistent-dir/x.svg" in r.stderr and r.stdout == ""
    assert "force-closure" not in r.stderr, r.stderr
    # A directory is refused before planning too, and nothing is left behind.
    target = tmp_path / "adir"
    target.mkdir()
    for cmd in ("grasp", "faces"):
        r = run(tool, cmd, mesh, "--svg", str(target))
        assert r.returncode == 2 and r.stdout == "" and str(target) in r.stderr and "Is a directory" in r.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["adir", "cube.obj"]
    # The next option is not taken as the file name.
    r = run(tool, "grasp", mesh, "--svg", "--json")
    assert r.returncode == 2 and r.stdout == "" and "needs a file name, got '--json'" in r.stderr
    # '-' is refused, as is a missing value.
    for cmd in ("grasp", "faces"):
        r = run(tool, cmd, mesh, "--svg", "-")
        assert r.returncode == 2 and r.stdout == "" and "refused" in r.stderr
        r = run(tool, cmd, mesh, "--svg")
        assert r.returncode == 2 and "needs a value" in r.stderr


def test_svg_target_that_is_no_file_is_refused_and_kept(tool, tmp_path):
    # Renaming the picture over a FIFO or a socket (or, as root, over a
    # device such as /dev/null) would remove it: refused before planning.
    import socket
    import stat
    mesh = write_mesh(tmp_path, "cube.obj")
    fifo = tmp_path / "fifo"
    os.mkfifo(fifo)
    sock_path = tmp_path / "sock"
    sock = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    sock.bind(str(sock_path))
    try:
        for target, is_kind in ((fifo, stat.S_ISFIFO), (sock_path, stat.S_ISSOCK)):
            for cmd in ("grasp", "faces"):
                r = run(tool, cmd, mesh, "--svg", str(target))
                assert r.returncode == 2 and r.stdout == "", (cmd, target, r.stderr)
                assert str(target) in r.stderr and "not a regular file" in r.stderr, r.stderr
                assert is_kind(os.lstat(target).st_mode), (cmd, target)
    finally:
        sock.close()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["cube.obj", "fifo", "sock"]
    # A link to nothing is refused too, and left as it was.
    dangling = tmp_path / "dangling.svg"
    os.symlink(tmp_path / "nowhere" / "x.svg", dangling)
    r = run(tool, "grasp", mesh, "--svg", str(dangling))
    assert r.returncode == 2 and "symbolic link to nothing" in r.stderr, r.stderr
    assert os.path.islink(dangling)


def test_svg_replaces_the_file_a_link_names_and_keeps_its_mode(tool, tmp_path):
    mesh = write_mesh(tmp_path, "cube.obj")
    private = tmp_path / "private.svg"
    private.write_text("old")
    os.chmod(private, 0o600)
    link = tmp_path / "link.svg"
    os.symlink(private, link)
    r = run(tool, "grasp", mesh, "--svg", str(link))
    assert r.returncode == 0, r.stderr
    assert os.path.islink(link) and os.readlink(link) == str(private)
    ET.parse(private)  # the picture, whole
    assert os.stat(private).st_mode & 0o7777 == 0o600
    shared = tmp_path / "shared.svg"
    shared.write_text("old")
    os.chmod(shared, 0o640)
    r = run(tool, "faces", mesh, "--svg", str(shared))
    assert r.returncode == 0 and os.stat(shared).st_mode & 0o7777 == 0o640
    assert sorted(p.name for p in tmp_path.iterdir()) == ["cube.obj", "link.svg", "private.svg", "shared.svg"]


def test_another_users_link_in_a_shared_directory_is_not_followed(tool, tmp_path):
    # fcg-tool follows a link itself (realpath), so the kernel's rule for
    # links in sticky world-writable directories (fs.protected_symlinks) is
    # its to apply: otherwise a link planted in /tmp by another user sends
    # root's picture over any file (a review). Needs root to give the link
    # another owner; the suite runs as root (tools/test.sh).
    if os.geteuid() != 0:
        pytest.skip("needs root to make a link owned by another user")
    mesh = write_mesh(tmp_path, "cube.obj")
    shared = tmp_path / "shared"
    shared.mkdir()
    os.chmod(shared, 0o1777)
    victim = tmp_path / "victim"
    victim.write_text("secret")
    os.chmod(victim, 0o600)
    planted = shared / "pic.svg"
    os.symlink(victim, planted)
    os.lchown(planted, 65534, 65534)
    r = run(tool, "faces", mesh, "--svg", str(planted))
    assert r.returncode == 2 and "symbolic link of another user in a shared directory" in r.stderr, r.stderr
    assert victim.read_text() == "secret" and os.path.islink(planted)
    # The caller's own link there is followed, as the kernel would.
    own = shared / "own.svg"
    os.symlink(victim, own)
    r = run(tool, "faces", mesh, "--svg", str(own))
    assert r.returncode == 0, r.stderr
    ET.parse(victim)
    assert os.stat(victim).st_mode & 0o7777 == 0o600


def test_a_picture_that_cannot_be_written_keeps_the_report(tool, tmp_path):
    # A full disk (here: a 4 KiB file size limit) after the search: the
    # report is printed all the same, and the exit code says the picture failed.
    import resource
    import signal
    mesh = write_mesh(tmp_path, "cube.obj")
    out = tmp_path / "big.svg"

    def limit():
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (4096, 4096))

    r = subprocess.run([tool, "grasp", mesh, "--json", "--svg", str(out)], capture_output=True, text=True,
                       timeout=120, preexec_fn=limit)
    assert r.returncode == 2, r.stderr
    assert "cannot write" in r.stderr and "File too large" in r.stderr, r.stderr
    assert json.loads(r.stdout)["grasps"], r.stdout[:200]
    assert not out.exists() and os.listdir(tmp_path) == ["cube.obj"]


def test_bad_input_writes_nothing(tool, tmp_path):
    out = tmp_path / "x.svg"
    missing = str(tmp_path / "missing.obj")
    for args in (["grasp", missing], ["grasp", "--mu", "-1"], ["faces", missing]):
        r = run(tool, *args, "--svg", str(out))
        assert r.returncode == 2, (args, r.stderr)
        assert os.listdir(tmp_path) == [], args


def test_faces_svg_labels_the_faces_seen(tool, tmp_path):
    mesh = write_mesh(tmp_path, "cube.obj")
    out = tmp_path / "f.svg"
    r = run(tool, "faces", mesh, "--json", "--svg", str(out))
    assert r.returncode == 0, r.stderr
    assert r.stdout == run(tool, "faces", mesh, "--json").stdout
    table = json.loads(r.stdout)["face_table"]
    front, back = panels(ET.parse(out).getroot(), "faces")
    labelled = []
    for panel in (front, back):
        toward = check_view(panel)
        seen, unsure = seen_faces(table, toward)
        labels = items(panel, "text", "face-id")
        ids = [int(t.get("data-face")) for t in labels]
        assert len(ids) == 3 and not unsure and set(ids) == seen  # a cube from a generic view: three faces
        assert [t.text for t in labels] == [str(i) for i in ids]
        for t, i in zip(labels, ids):  # at the face's centre
            centre = np.mean(table[i]["polygon"], axis=0)
            x, y = project(panel, centre)
            assert abs(float(t.get("x")) - x) < 1e-2 and abs(float(t.get("y")) - y) < 1e-2
        labelled += ids
    # The two views are opposite: together they show every face once.
    assert sorted(labelled) == list(range(6))
    assert np.allclose(check_view(front), -check_view(back), atol=1e-12)


def test_faces_svg_of_the_example(tool, tmp_path):
    out = tmp_path / "f.svg"
    assert run(tool, "faces", "--svg", str(out)).returncode == 0
    table = face_table(tool, None)
    labelled = []
    for panel in panels(ET.parse(out).getroot(), "faces"):
        seen, unsure = seen_faces(table, check_view(panel))
        ids = {int(t.get("data-face")) for t in items(panel, "text", "face-id")}
        assert ids - unsure == seen
        labelled += ids
    assert sorted(labelled) == list(range(26))


def test_temporary_files_are_private_and_cleaned_up(tool, tmp_path):
    # The picture goes through a new temporary file (mkstemp): a file of the
    # user's named like the old fixed temporary name, or a link there, is
    # never touched, and only the picture is left.
    mesh = write_mesh(tmp_path, "cube.obj")
    keep = tmp_path / "keep.txt"
    keep.write_text("mine")
    (tmp_path / "out.svg.tmp").symlink_to(keep)
    for cmd in ("grasp", "faces"):
        r = run(tool, cmd, mesh, "--svg", str(tmp_path / "out.svg"))
        assert r.returncode == 0, r.stderr
        assert keep.read_text() == "mine"
        assert sorted(p.name for p in tmp_path.iterdir()) == ["cube.obj", "keep.txt", "out.svg", "out.svg.tmp"]
        ET.parse(tmp_path / "out.svg")
        assert oct((tmp_path / "out.svg").stat().st_mode & 0o777) == oct(0o666 & ~current_umask())


def current_umask():
    mask = os.umask(0)
    os.umask(mask)
    return mask


def test_mesh_names_are_escaped_in_the_picture_and_the_json(tool, tmp_path):
    # Markup characters escaped; bytes that start no well-formed UTF-8
    # sequence (a surrogate, an overlong form) and U+FFFE replaced by U+FFFD:
    # both documents parse as strict UTF-8, whatever the file is called.
    r4 = "\ufffd"
    for raw, shown in ((b"a&b<c>\"d'.obj", "a&b<c>\"d'.obj"), (b"sur\xed\xa0\x80.obj", "sur" + 3 * r4 + ".obj"),
                       (b"ov\xc0\xaf.obj", "ov" + 2 * r4 + ".obj"), (b"nc\xef\xbf\xbe.obj", "nc" + r4 + ".obj"),
                       ("é✓😀.obj".encode(), "é✓😀.obj")):
        mesh = os.path.join(os.fsencode(tmp_path), raw)
        with open(mesh, "w") as f:
            f.write(CUBE_OBJ)
        svg = tmp_path / "named.svg"
        r = subprocess.run([tool, "grasp", mesh, "--json", "--svg", str(svg)], capture_output=True, timeout=120)
        assert r.returncode == 0, r.stderr
        root = ET.fromstring(svg.read_bytes().decode("utf-8"))  # strict UTF-8, well-formed XML
        assert root.get("data-mesh").endswith("/" + shown), (raw, root.get("data-mesh"))
        captions = " ".join(t.text or "" for t in root.iter(SVG + "text"))
        assert shown in captions, (raw, captions)
        if raw != b"nc\xef\xbf\xbe.obj":  # U+FFFE is fine in JSON text
            assert json.loads(r.stdout.decode("utf-8"))["mesh"].endswith("/" + shown), raw
