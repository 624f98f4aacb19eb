"""fcg-tool grasp during a long search: progress reports on stderr, the hint
on how to stop, and Ctrl-C (SIGINT) stopping the search with the best grasps
of the sets examined so far, each checked independently."""
import json
import queue
import re
import signal
import subprocess
import threading

from conftest import run
from fcg_meshes import prism_obj
from test_fcg_tool_grasp import check_grasps

# A 60-gon prism: 62 faces, C(62, 4) = 557,845 face sets, minutes of search
# (about a millisecond a set: most early sets hold a 60-gon cap) when every
# set is evaluated (--no-symmetry: its 120 rotations would spare all but one
# set in about 120). The default margin would leave no room on its narrow sides.
SETS = 557845
PROGRESS = re.compile(r"^fcg-tool grasp: (\d+) of (\d+) face sets \((\d+\.\d)%\)(?:, capped \((\d+) in all\))?, "
                      r"(\d+) valid, [0-9.]+ (s|min|h|days)(, about [0-9.]+ (s|min|h|days) left)?$")


def prism(tmp_path):
    path = tmp_path / "prism60.obj"
    path.write_text(prism_obj(60))
    return str(path)


# Face sets a capped search examines: the first 4,000 take over a second
# (about 0.3 ms a set: the sets of the first faces, of which about a quarter
# hold the 60-gon cap that leads the order; 600 took 0.3 s, too few for a
# report after half a second on an idle machine).
CAP = 4000


def test_progress_reports_on_request_and_silence_otherwise(tool, tmp_path):
    mesh = prism(tmp_path)
    args = ["grasp", mesh, "--edge-margin", "0.002", "--threads", "1", "--max-face-sets", str(CAP), "--no-symmetry"]
    quiet = run(tool, *args)
    assert quiet.returncode == 0, quiet.stderr
    assert quiet.stderr == ""  # stderr is not a terminal: no reports unless asked
    loud = run(tool, *args, "--progress")
    assert loud.returncode == 0, loud.stderr
    lines = loud.stderr.splitlines()
    assert lines, "no progress report in a search of half a second or more"
    seen = [0, 0]
    for line in lines:
        m = PROGRESS.match(line)
        assert m, line  # no hint either: the search has a cap
        examined, end, valid = int(m.group(1)), int(m.group(2)), int(m.group(5))
        # Counted against the cap (the percentage was of all sets, the time left of the cap).
        assert end == CAP and int(m.group(4)) == SETS and valid <= examined < CAP
        assert abs(float(m.group(3)) - 100 * examined / CAP) <= 0.05 + 1e-9  # one decimal, rounded
        assert examined >= seen[0] and valid >= seen[1]
        seen = [examined, valid]
    drop_time = lambda text: [l for l in text.splitlines() if not l.startswith("time:")]  # noqa: E731
    assert drop_time(loud.stdout) == drop_time(quiet.stdout)


def first_stderr_line(p, timeout=60):
    """p's first line on stderr, or None after timeout seconds."""
    lines = queue.Queue()
    threading.Thread(target=lambda: lines.put(p.stderr.readline()), daemon=True).start()
    try:
        return lines.get(timeout=timeout)
    except queue.Empty:
        return None


def start_long_search(tool, mesh, preexec_fn=None):
    return subprocess.Popen([tool, "grasp", mesh, "--edge-margin", "0.002", "--json", "--threads", "2", "--no-symmetry"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, preexec_fn=preexec_fn)


def test_ctrl_c_stops_the_search_and_prints_the_best_grasps_so_far(tool, tmp_path):
    mesh = prism(tmp_path)
    p = start_long_search(tool, mesh)
    try:
        # Without a cap or budget, a long search says once how to stop it.
        hint = first_stderr_line(p)
        assert hint and re.match(rf"^fcg-tool grasp: {SETS} face sets to examine, about .* left at this pace; "
                                 r"Ctrl-C stops the search", hint), hint
        p.send_signal(signal.SIGINT)
        out, err = p.communicate(timeout=120)
    finally:
        if p.poll() is None:
            p.kill()
    assert p.returncode == 0, err
    m = re.search(r"interrupted after (\d+) of (\d+) face sets; the grasps rank only the sets examined", err)
    assert m, err
    doc = json.loads(out)
    s = doc["search"]
    assert s["complete"] is False
    assert s["face_sets"] == int(m.group(1)) and int(m.group(2)) == SETS and 0 < s["face_sets"] < SETS
    check_grasps(tool, mesh, doc)


def test_an_ignored_sigint_stays_ignored(tool, tmp_path):
    # A background job of a script starts with SIGINT ignored: Ctrl-C at the
    # terminal must not stop it, and neither does a SIGINT sent to it.
    mesh = prism(tmp_path)
    p = start_long_search(tool, mesh, preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_IGN))
    try:
        hint = first_stderr_line(p)
        assert hint and "face sets to examine" in hint and "Ctrl-C" not in hint, hint
        p.send_signal(signal.SIGINT)
        try:
            p.wait(timeout=2)
        except subprocess.TimeoutExpired:
            pass
        assert p.poll() is None, "an ignored SIGINT stopped the search"
    finally:
        p.kill()
        p.communicate()
