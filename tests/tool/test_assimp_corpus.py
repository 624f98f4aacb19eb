"""Every file of Debian's assimp-testmodels either loads into a polyhedron or is
rejected with a clear message: never a crash, a hang, or a sanitizer report."""
import json
import os
import signal
import subprocess
from concurrent.futures import ThreadPoolExecutor

CORPUS = "/usr/share/assimp/models"
PER_FILE_TIMEOUT_S = 120


def corpus_files():
    files = []
    for root, _, names in os.walk(CORPUS):
        files += [os.path.join(root, n) for n in names]
    return sorted(files)


def outcome(tool, path):
    try:
        r = subprocess.run([tool, "faces", "--json", path], capture_output=True, text=True,
                           timeout=PER_FILE_TIMEOUT_S, errors="replace")
    except subprocess.TimeoutExpired:
        return path, "hang", ""
    if r.returncode == 0:
        try:
            doc = json.loads(r.stdout)
        except ValueError as e:
            return path, "bad-json", str(e)
        if doc["faces"] < 4 or not doc["volume"] > 0:
            return path, "bad-object", r.stdout[:200]
        return path, "loaded", ""
    if r.returncode == 2:
        lines = r.stderr.strip().splitlines()
        # Our message is one line naming the file and what is wrong with it.
        # (assimp's bundled OpenDDL parser prints lines of its own to stderr
        # for some OpenGEX files; those come before ours and are tolerated.)
        # The path before the message, or in it (most name the file).
        if not lines or not lines[-1].startswith("fcg-tool: ") or path not in lines[-1]:
            return path, "unclear-error", r.stderr[:300]
        return path, "rejected", lines[-1]
    if r.returncode < 0:
        return path, "crash", f"signal {signal.Signals(-r.returncode).name}: {r.stderr[-500:]}"
    return path, "crash", f"exit {r.returncode}: {r.stderr[-800:]}"


def test_every_corpus_file_loads_or_is_rejected_clearly(tool):
    files = corpus_files()
    assert len(files) > 500, f"assimp-testmodels not installed? found {len(files)} files under {CORPUS}"
    with ThreadPoolExecutor(max_workers=2) as pool:
        results = list(pool.map(lambda p: outcome(tool, p), files))
    counts = {}
    for _, kind, _ in results:
        counts[kind] = counts.get(kind, 0) + 1
    print(f"\nassimp corpus: {len(files)} files: " + ", ".join(f"{k} {v}" for k, v in sorted(counts.items())))
    bad = [(p, k, m) for p, k, m in results if k not in ("loaded", "rejected")]
    for p, k, m in bad:
        print(f"  {k}: {p}: {m}")
    assert not bad, f"{len(bad)} corpus files crashed, hung or gave unclear output"
    # The corpus holds real closed models: some must load, or the test proves nothing.
    assert counts.get("loaded", 0) >= 20
