"""fcg-tool grasp during a long search: progress reports on stderr, the hint
on how to stop, and Ctrl-C (SIGINT) stopping the search with the best grasps
of the sets examined so far, each checked independently."""
import json
import re
import signal
import subprocess

from conftest import run
from fcg_meshes import prism_obj
from test_fcg_tool_grasp import check_grasps

# A 60-gon prism: 62 faces, C(62, 4) = 557,845 face sets, minutes of search
# (about a millisecond a set: most early sets hold a 60-gon cap). The default
# margin would leave no room on its narrow sides.
SETS = 557845
PROGRESS = re.compile(r"^fcg-tool grasp: (\d+) of (\d+) face sets \(\d+\.\d%\), (\d+) valid, [0-9.]+ (s|min|h|days)"
                      r"(, about [0-9.]+ (s|min|h|days) left)?$")


def prism(tmp_path):
    path = tmp_path / "prism60.obj"
    path.write_text(prism_obj(60))
    return str(path)


def test_progress_reports_on_request_and_silence_otherwise(tool, tmp_path):
    mesh = prism(tmp_path)
    args = ["grasp", mesh, "--edge-margin", "0.002", "--threads", "1", "--max-face-sets", "3000"]
    quiet = run(tool, *args)
    assert quiet.returncode == 0, quiet.stderr
    assert quiet.stderr == ""  # stderr is not a terminal: no reports unless asked
    loud = run(tool, *args, "--progress")
    assert loud.returncode == 0, loud.stderr
    lines = loud.stderr.splitlines()
    assert lines, "no progress report in a search of about a second"
    seen = [0, 0]
    for line in lines:
        m = PROGRESS.match(line)
        assert m, line  # no hint either: the search has a cap
        examined, total, valid = int(m.group(1)), int(m.group(2)), int(m.group(3))
        assert total == SETS and valid <= examined < 3000
        assert examined >= seen[0] and valid >= seen[1]
        seen = [examined, valid]
    drop_time = lambda text: [l for l in text.splitlines() if not l.startswith("time:")]  # noqa: E731
    assert drop_time(loud.stdout) == drop_time(quiet.stdout)


def test_ctrl_c_stops_the_search_and_prints_the_best_grasps_so_far(tool, tmp_path):
    mesh = prism(tmp_path)
    p = subprocess.Popen([tool, "grasp", mesh, "--edge-margin", "0.002", "--json", "--threads", "2"],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        # Without a cap or budget, a long search says once how to stop it.
        hint = p.stderr.readline()
        assert re.match(rf"^fcg-tool grasp: {SETS} face sets to examine, about .* left at this pace; "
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
