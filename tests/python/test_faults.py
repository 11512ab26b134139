"""Nothing lost, nothing escapes: full disks, kills, damaged results, hostile scenes, oversized scenes."""
import hashlib
import json
import os
import pathlib
import random
import shutil
import subprocess
import sys
import time
import xml.etree.ElementTree as ET

import pytest

from conftest import ROOT

sys.path.insert(0, str(ROOT))
from analysis.schema import check_directory  # noqa: E402

# A small plan: aos_serial at 1 thread, aos_omp/static at 1 and 2 threads.
def plan(steps=6):
    return ["--scene", "hydrostatic", "--steps", str(steps), "--variants", "aos_serial,aos_omp",
            "--tunings", "static", "--threads", "1,2"]


PLAN = plan()
CONFIGURATIONS = 3


def env(**extra):
    return dict(os.environ, MPS_NO_PROGRESS="1", **extra)


def lines(path):
    text = path.read_text()
    assert text == "" or text.endswith("\n"), "runs.jsonl does not end with a whole line"
    return [json.loads(line) for line in text.splitlines() if line]


def keys(records):
    return [(r["variant"], r["tuning"], r["threads"], r["repeat"]) for r in records]


def snapshot(directory):
    return {p.name: hashlib.sha256(p.read_bytes()).hexdigest() for p in sorted(directory.iterdir()) if p.is_file()}


def temporaries(directory):
    return [p for p in directory.rglob("*") if ".tmp." in p.name or p.name.endswith(".part")]


@pytest.fixture
def small_disk(tmp_path):
    """A 1 MB tmpfs, or None where this machine does not let us mount one."""
    mnt = tmp_path / "disk"
    mnt.mkdir()
    r = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=1m", "tmpfs", str(mnt)], capture_output=True)
    if r.returncode != 0:
        yield None
        return
    try:
        yield mnt
    finally:
        subprocess.run(["umount", "-l", str(mnt)], capture_output=True)


def fill(directory):
    """Writes a file until the file system is full; returns it."""
    filler = directory / "filler"
    with open(filler, "wb", buffering=0) as f:
        try:
            while True:
                f.write(b"\0" * 4096)
        except OSError:
            pass
    return filler


def completed_plan(run_mps, out, *extra):
    r = run_mps("bench", *PLAN, *extra, "--out", out)
    assert r.returncode == 0, r.stdout + r.stderr
    return lines(out / "runs.jsonl")


# --- a full disk -----------------------------------------------------------------------------

@pytest.mark.parametrize("how", ["tmpfs", "injected"])
def test_full_disk_in_bench_stops_with_code_4_and_keeps_whole_records(mps_bin, run_mps, tmp_path, small_disk, how):
    planned = CONFIGURATIONS * 8
    if how == "tmpfs":
        if small_disk is None:
            pytest.skip("cannot mount a tmpfs here (not root?): the injected case covers the same path")
        out = small_disk / "r"
        proc = subprocess.Popen([str(mps_bin), "bench", *plan(30), "--repeat", "8", "--out", str(out)],
                                env=env(), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        deadline = time.time() + 120
        while time.time() < deadline and proc.poll() is None:
            if (out / "runs.jsonl").exists() and len((out / "runs.jsonl").read_text().splitlines()) >= 2:
                break
            time.sleep(0.01)
        filler = fill(small_disk)
        stdout, stderr = proc.communicate(timeout=300)
        code = proc.returncode
    else:
        ref = tmp_path / "ref"
        full = completed_plan(run_mps, ref)
        raw = (ref / "runs.jsonl").read_text().splitlines(keepends=True)
        # plan.json and context.json, two records and half of the third fit.
        limit = sum(len((ref / f).read_bytes()) for f in ("plan.json", "context.json")) + len(raw[0]) + len(raw[1]) + len(raw[2]) // 2
        assert len(full) == CONFIGURATIONS
        out = tmp_path / "r"
        r = subprocess.run([str(mps_bin), "bench", *PLAN, "--repeat", "8", "--out", str(out)], capture_output=True,
                           text=True, env=env(MPS_IO_FAIL_AFTER_BYTES=str(limit)), timeout=300)
        stdout, stderr, code = r.stdout, r.stderr, r.returncode
    assert code == 4, stdout + stderr
    assert "runs.jsonl" in stderr and "No space left" in stderr and "--resume" in stderr, stderr
    kept = lines(out / "runs.jsonl")  # whole lines only, every one a record
    assert 2 <= len(kept) < planned
    if how == "injected":
        assert len(kept) == 2
    assert json.loads((out / "context.json").read_text())["git"]["commit"]
    assert json.loads((out / "plan.json").read_text())["records"] == planned
    assert temporaries(out) == []
    # Space again: --resume alone finishes the plan, nothing lost, nothing twice.
    if how == "tmpfs":
        filler.unlink()
    r = run_mps("bench", "--resume", out)
    assert r.returncode == 0, r.stdout + r.stderr
    final = lines(out / "runs.jsonl")
    assert len(final) == planned and len(set(keys(final))) == planned
    assert keys(final)[:len(kept)] == keys(kept)
    assert check_directory(out) == []


@pytest.mark.parametrize("how", ["tmpfs", "injected"])
def test_full_disk_in_output_keeps_a_valid_series(mps_bin, tmp_path, small_disk, how):
    if how == "tmpfs":
        if small_disk is None:
            pytest.skip("cannot mount a tmpfs here (not root?): the injected case covers the same path")
        out, extra = small_disk / "out", {}
    else:
        out, extra = tmp_path / "out", {"MPS_IO_FAIL_AFTER_BYTES": "2000000"}  # about two and a half frames
    r = subprocess.run([str(mps_bin), "run", "--scene", "hydrostatic", "--steps", "40", "--output", str(out),
                        "--every", "5"], capture_output=True, text=True, env=env(**extra), timeout=300)
    assert r.returncode == 4, r.stdout + r.stderr
    assert "No space left" in r.stderr and str(out) in r.stderr
    assert temporaries(out) == []
    listed = [d.get("file") for d in ET.parse(out / "hydrostatic.pvd").getroot().iter("DataSet")]
    assert listed and listed == sorted(listed)
    for name in listed:  # every frame the series lists is whole
        data = (out / name).read_bytes()
        assert data.startswith(b"<?xml") and data.endswith(b"</VTKFile>\n")
    assert len(listed) < 9  # 0, 5, ..., 40 would be nine frames


# --- output paths ----------------------------------------------------------------------------

def test_unwritable_output_and_json_are_refused_before_the_run(run_mps, tmp_path):
    long_run = ["run", "--scene", "hydrostatic", "--steps", "100000"]
    for extra, named in ((["--json", tmp_path / "no" / "such" / "dir" / "x.json"], "does not exist"),
                         (["--json", tmp_path], "is a directory"),
                         (["--output", "/proc/no_such_output"], "/proc/no_such_output")):
        t0 = time.time()
        r = run_mps(*long_run, *extra)
        assert r.returncode == 2, r.stdout + r.stderr
        assert named in r.stderr and "Traceback" not in r.stderr
        assert time.time() - t0 < 10  # refused at once, not after 100,000 steps


def test_output_into_a_used_directory_needs_overwrite(run_mps, tmp_path):
    out = tmp_path / "out"
    assert run_mps("run", "--scene", "hydrostatic", "--steps", "20", "--output", out, "--every", "5").returncode == 0
    first = sorted(p.name for p in out.iterdir())
    (out / "mine.txt").write_text("kept")
    r = run_mps("run", "--scene", "hydrostatic", "--steps", "10", "--output", out, "--every", "5")
    assert r.returncode == 2 and "already holds" in r.stderr and "--overwrite" in r.stderr
    assert sorted(p.name for p in out.iterdir()) == sorted(first + ["mine.txt"])
    r = run_mps("run", "--scene", "hydrostatic", "--steps", "10", "--output", out, "--every", "5", "--overwrite")
    assert r.returncode == 0, r.stderr
    frames = sorted(p.name for p in out.glob("hydrostatic_*.vtu"))
    assert frames == ["hydrostatic_000000.vtu", "hydrostatic_000005.vtu", "hydrostatic_000010.vtu"]
    assert (out / "mine.txt").read_text() == "kept"  # only the series' own files are removed


def test_an_unstable_run_writes_only_where_told(run_mps, scene_file, tmp_path):
    cwd = tmp_path / "cwd"
    cwd.mkdir()
    scene = scene_file(edit=lambda d: d["time"].update(dt=0.005, output_interval=0.005, end=1.0))
    r = run_mps("run", "--scene", scene, "--steps", "50", cwd=cwd)
    assert r.returncode == 3 and "not written" in r.stderr
    assert list(cwd.iterdir()) == []
    out = tmp_path / "bench"
    r = run_mps("bench", "--scene", scene, "--steps", "50", "--variants", "aos_serial", "--out", out, cwd=cwd)
    assert r.returncode == 0, r.stdout + r.stderr
    assert list(cwd.iterdir()) == []
    rec = lines(out / "runs.jsonl")[0]
    assert rec["status"] == "unstable"
    dumped = pathlib.Path(rec["unstable_state"])
    assert dumped.parent == out / "unstable" and dumped.exists()


# --- resume ----------------------------------------------------------------------------------

@pytest.mark.parametrize("damage", ["cut_short_last_line", "junk_line_in_the_middle"])
def test_resume_sets_damaged_lines_aside_and_completes_the_plan(run_mps, tmp_path, damage):
    out = tmp_path / "r"
    r = run_mps("bench", *PLAN, "--repeat", "2", "--out", out)
    assert r.returncode == 0, r.stderr
    runs = out / "runs.jsonl"
    text = runs.read_text().splitlines(keepends=True)
    if damage == "cut_short_last_line":
        bad = text[-1][:len(text[-1]) // 2]
        runs.write_text("".join(text[:-1]) + bad)
        survivors = 2 * CONFIGURATIONS - 1
    else:
        bad = '{"schema": 1, "scene": "hydro'
        runs.write_text("".join(text[:2]) + bad + "\n" + "".join(text[2:]))
        survivors = 2 * CONFIGURATIONS
    r = run_mps("bench", "--resume", out)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "moved to runs.damaged-" in r.stdout
    aside = list(out.glob("runs.damaged-*.jsonl"))
    assert len(aside) == 1 and aside[0].read_text() == bad.rstrip("\n") + "\n"
    final = lines(runs)
    assert len(final) == len(set(keys(final))) == 2 * CONFIGURATIONS
    assert "0 to do" in r.stdout if survivors == 2 * CONFIGURATIONS else "1 to do" in r.stdout
    assert check_directory(out) == []


def test_resume_alone_continues_the_stored_plan(run_mps, tmp_path):
    out = tmp_path / "r"
    completed_plan(run_mps, out, "--repeat", "2")
    runs = out / "runs.jsonl"
    runs.write_text("".join(runs.read_text().splitlines(keepends=True)[:2]))
    r = run_mps("bench", "--resume", out)  # no scene, steps or variants given: the plan's
    assert r.returncode == 0, r.stdout + r.stderr
    final = lines(runs)
    assert len(final) == 2 * CONFIGURATIONS
    assert {(x["scene"], x["steps"]) for x in final} == {("hydrostatic", 6)}
    r = run_mps("bench", *PLAN, "--repeat", "2", "--resume", out)  # the same arguments agree
    assert r.returncode == 0 and "0 to do" in r.stdout, r.stdout + r.stderr


def test_resume_refuses_what_contradicts_the_plan_and_changes_nothing(run_mps, tmp_path):
    out = tmp_path / "r"
    completed_plan(run_mps, out)
    (out / "runs.jsonl").write_text("".join((out / "runs.jsonl").read_text().splitlines(keepends=True)[:1]))
    before = snapshot(out)
    for extra, said in ((["--steps", "7"], "--steps 7 (the plan has 6)"),
                        (["--scene", "textbook_19136"], "--scene"),
                        (["--threads", "1"], "--threads"),
                        (["--repeat", "3"], "--repeat")):
        r = run_mps("bench", *extra, "--resume", out)
        assert r.returncode == 2 and said in r.stderr and "contradicts" in r.stderr, r.stderr
        assert snapshot(out) == before
    plan = json.loads((out / "plan.json").read_text())
    plan["binary"]["commit"] = "0" * 40
    (out / "plan.json").write_text(json.dumps(plan))
    before = snapshot(out)
    r = run_mps("bench", "--resume", out)
    assert r.returncode == 2 and "commit" in r.stderr and "contradicts" in r.stderr, r.stderr
    assert snapshot(out) == before


@pytest.mark.parametrize("file", ["context.json", "plan.json"])
def test_a_damaged_context_or_plan_is_refused_never_overwritten(run_mps, tmp_path, file):
    out = tmp_path / "r"
    completed_plan(run_mps, out)
    damaged = (out / file).read_bytes()[:100]
    (out / file).write_bytes(damaged)
    r = run_mps("bench", "--resume", out)
    assert r.returncode == 2 and file in r.stderr and "damaged" in r.stderr, r.stderr
    assert (out / file).read_bytes() == damaged


def test_resume_needs_a_plan_and_bench_needs_a_measured_step(run_mps, tmp_path):
    out = tmp_path / "r"
    out.mkdir()
    (out / "runs.jsonl").write_text("")
    r = run_mps("bench", "--resume", out)
    assert r.returncode == 2 and "no plan.json" in r.stderr
    r = run_mps("bench", *plan(1), "--out", tmp_path / "one")
    assert r.returncode == 2 and "at least 2" in r.stderr
    assert not (tmp_path / "one").exists()


def test_a_second_bench_on_the_same_directory_is_refused(mps_bin, run_mps, tmp_path):
    out = tmp_path / "r"
    completed_plan(run_mps, out)
    (out / "runs.jsonl").write_text("")
    proc = subprocess.Popen([str(mps_bin), "bench", "--resume", str(out)], env=env(),
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        deadline = time.time() + 60
        while time.time() < deadline and "to do" not in (out / "runs.jsonl").read_text() and proc.poll() is None:
            if json.loads((out / "context.json").read_text()).get("resumed"):
                break
            time.sleep(0.01)
        r = run_mps("bench", "--resume", out)
        if proc.poll() is None:  # the first still holds the directory
            assert r.returncode == 2 and "another mps bench" in r.stderr, r.stderr
    finally:
        proc.communicate(timeout=120)
    assert proc.returncode == 0
    final = lines(out / "runs.jsonl")
    assert len(final) == len(set(keys(final))) == CONFIGURATIONS


# --- the whole pipeline under SIGKILL -------------------------------------------------------

def record_count(runs: pathlib.Path) -> int:
    """Complete records in runs.jsonl so far (0 before the directory exists)."""
    try:
        return runs.read_text().count("\n")
    except FileNotFoundError:
        return 0


def test_bench_killed_at_20_random_points_then_resumed_holds_every_record_once(mps_bin, tmp_path):
    rng = random.Random(20261220)  # fixed: the same kill points every time
    out = tmp_path / "r"
    args = [*plan(20), "--repeat", "24"]  # long enough that 20 kills land before it ends, even on a fast host
    planned = CONFIGURATIONS * 24
    phases = []  # where each kill landed: before the directory, before any record, after n records
    for kill in range(20):
        cmd = ["bench", "--resume", str(out)] if out.exists() else ["bench", *args, "--out", str(out)]
        proc = subprocess.Popen([str(mps_bin), *cmd], env=env(), stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
        # Start-up (machine context, calibration) takes about a second: the first kills land
        # while the directory is being made; the others after 0-2 more records than the last
        # kill left, and a random moment after that, so the kill points spread over the run
        # however fast or loaded the host is.
        runs = out / "runs.jsonl"
        try:
            if kill < 3:
                proc.wait(timeout=rng.uniform(0.01, 0.5))
            else:
                target = record_count(runs) + rng.randint(0, 2)
                deadline = time.time() + 120
                while record_count(runs) < target and proc.poll() is None and time.time() < deadline:
                    time.sleep(0.01)
                proc.wait(timeout=rng.uniform(0.0, 0.5))
            _, err = proc.communicate()
            pytest.fail(f"the plan finished after {kill} kills (make it longer): {err}")
        except subprocess.TimeoutExpired:
            proc.kill()  # SIGKILL: no handler, no clean-up
            proc.communicate()
        if out.exists():  # it appears whole or not at all
            assert {"plan.json", "context.json", "runs.jsonl"} <= {p.name for p in out.iterdir()}
        phases.append("no directory" if not out.exists() else f"{len(runs.read_text().splitlines())} records")
    assert "no directory" in phases and len(set(phases)) >= 5, phases
    r = subprocess.run([str(mps_bin), "bench", "--resume", str(out)], env=env(), capture_output=True, text=True,
                       timeout=600)
    assert r.returncode == 0, r.stdout + r.stderr
    final = lines(out / "runs.jsonl")
    assert len(final) == planned and len(set(keys(final))) == planned
    assert check_directory(out) == []
    assert temporaries(out) == [] and not list(tmp_path.glob(".*.creating"))
    rep = subprocess.run([sys.executable, "-m", "analysis", "report", str(out)], cwd=ROOT, capture_output=True,
                         text=True)
    assert rep.returncode == 0, rep.stderr
    assert (out / "REPORT.md").exists() and list((out / "figures").glob("*.png"))


# --- scenes ----------------------------------------------------------------------------------

@pytest.mark.parametrize("name", ["a/b", "../escape", "/tmp/mps_absolute_name", "x" * 200, 'a<b&"c', ".hidden", "a b"])
def test_scene_names_that_are_not_safe_file_names_are_refused(run_mps, scene_file, tmp_path, name):
    cwd = tmp_path / "cwd"
    cwd.mkdir()
    scene = scene_file(edit=lambda d: d.update(name=name))
    r = run_mps("run", "--scene", scene, "--steps", "1", "--output", tmp_path / "out", cwd=cwd)
    assert r.returncode == 2, r.stdout + r.stderr
    assert "key 'name'" in r.stderr and str(scene) in r.stderr
    assert list(cwd.iterdir()) == [] and not (tmp_path / "out").exists()
    assert not list(pathlib.Path("/tmp").glob("mps_absolute_name*"))


# A child's ru_maxrss starts from the resident size of the process it was forked from (pytest
# holds ~200 MB), so mps is started from a fresh, small interpreter that forks it and reports
# its peak.
_MEASURE = """
import os, sys
pid = os.fork()
if pid == 0:
    os.execv(sys.argv[1], sys.argv[1:])
_, status, usage = os.wait4(pid, 0)
sys.stderr.write(f"\\npeak_rss_kib={usage.ru_maxrss}\\n")
sys.exit(os.waitstatus_to_exitcode(status))
"""


def peak_memory(mps_bin, *args, extra_env=None):
    """(return code, stderr, seconds, peak resident bytes) of one mps process."""
    t0 = time.time()
    r = subprocess.run([sys.executable, "-c", _MEASURE, str(mps_bin), *map(str, args)], env=env(**(extra_env or {})),
                       stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, timeout=600)
    seconds = time.time() - t0
    stderr, _, peak = r.stderr.rpartition("peak_rss_kib=")
    return r.returncode, stderr, seconds, int(peak) * 1024


def big_dambreak(edit):
    data = json.loads((ROOT / "scenes" / "dambreak_41352.json").read_text())
    edit(data)
    return data


@pytest.mark.parametrize("command", ["info", "run", "check", "bench"])
def test_an_oversized_scene_is_refused_within_a_second_in_under_100_mb(mps_bin, tmp_path, command):
    scene = tmp_path / "huge.json"
    scene.write_text(json.dumps(big_dambreak(lambda d: d.update(spacing=d["spacing"] / 40, expect={}))))  # ~9e8 particles
    args = {"info": ["info", "--scene", scene], "run": ["run", "--scene", scene, "--steps", "1"],
            "check": ["check", "--scene", scene, "--variants", "aos_serial"],
            "bench": ["bench", "--scene", scene, "--variants", "aos_serial", "--out", tmp_path / "b"]}[command]
    code, stderr, seconds, peak = peak_memory(mps_bin, *args)
    assert code == 2, stderr
    assert "would make" in stderr and "particles" in stderr and "Traceback" not in stderr
    assert seconds < 1.0 and peak < 100e6, (seconds, peak)


def test_the_memory_bound_and_expect_are_checked_before_building(mps_bin, tmp_path):
    # l0 / 10: about 15 million particles, above the default limit.
    data = big_dambreak(lambda d: d.update(spacing=d["spacing"] / 10))
    del data["expect"]
    scene = tmp_path / "big.json"
    scene.write_text(json.dumps(data))
    code, stderr, seconds, peak = peak_memory(mps_bin, "info", "--scene", scene)
    assert code == 2 and "limit of 10000000" in stderr and "--max-particles" in stderr, stderr
    assert seconds < 1.0 and peak < 100e6, (seconds, peak)
    # A wrong expect is refused by the count, not after generating the lattice.
    data["expect"] = {"fluid": 1, "wall": 1}
    scene.write_text(json.dumps(data))
    code, stderr, seconds, peak = peak_memory(mps_bin, "info", "--scene", scene, "--max-particles", "100000000")
    assert code == 2 and "expect.fluid" in stderr and "the geometry makes" in stderr, stderr
    assert seconds < 1.0 and peak < 100e6, (seconds, peak)
    # A limit far above the machine (l0 / 40: about 9e8 particles): the memory estimate refuses it.
    huge = tmp_path / "huge.json"
    huge.write_text(json.dumps(big_dambreak(lambda d: d.update(spacing=d["spacing"] / 40, expect={}))))
    code, stderr, seconds, peak = peak_memory(mps_bin, "info", "--scene", huge, extra_env={"MPS_MAX_PARTICLES": "2000000000"})
    assert code == 2 and "of memory" in stderr and "available" in stderr, stderr
    assert seconds < 1.0 and peak < 100e6, (seconds, peak)


def test_the_memory_bound_holds_every_variant(mps_bin, run_mps, tmp_path):
    names = run_mps("list", "--names", "available").stdout.split()
    tall = tmp_path / "tall.json"  # most buckets empty: the per-bucket part of the bound
    data = json.loads((ROOT / "scenes" / "hydrostatic.json").read_text())
    data["name"], data["headroom_layers"] = "tall", 600
    data["tank"]["closed_top"] = False
    tall.write_text(json.dumps(data))
    for scene in ("dambreak_41352", tall):
        bound = json.loads(run_mps("info", "--scene", scene, "--json").stdout)["memory_bound_bytes"]
        for v in names:
            code, stderr, _, peak = peak_memory(mps_bin, "run", "--scene", scene, "--variant", v, "--steps", "3",
                                                *([] if v == "aos_serial" else ["--threads", "2"]))
            assert code == 0, (v, stderr)
            assert peak < bound, f"{v} on {scene}: peak {peak / 1e6:.0f} MB above the bound {bound / 1e6:.0f} MB"


@pytest.mark.parametrize("edit,key", [
    (lambda d: d["tank"].update(width=1e5), "tank.width"),                       # 1e7 spacings on one axis
    (lambda d: d.update(tank={"length": 5000.0, "width": 5000.0, "height": 0.1}, headroom_layers=0, expect={},
                        columns=[{"min": [0, 0, 0], "max": [1, 1, 0.05]}]), "2^31"),  # 6e11 lattice points
    (lambda d: d.update(wall_layers=3000000000), "wall_layers"),
    (lambda d: d["physics"].update(sound_speed=1e200), "physics.sound_speed"),   # its square overflows
    (lambda d: d["time"].update(dt=1e-300), "time.dt"),
])
def test_numbers_out_of_range_are_bad_input_naming_the_key(run_mps, scene_file, edit, key):
    path = scene_file(base="dambreak_41352", edit=edit)
    r = run_mps("info", "--scene", path)
    assert r.returncode == 2, r.stdout + r.stderr
    assert key in r.stderr and str(path) in r.stderr, r.stderr


def test_a_number_a_double_cannot_hold_is_bad_input_naming_the_key(run_mps, tmp_path):
    text = (ROOT / "scenes" / "hydrostatic.json").read_text().replace('"spacing": 0.02', '"spacing": 1e400')
    path = tmp_path / "overflow.json"
    path.write_text(text)
    r = run_mps("info", "--scene", path)
    assert r.returncode == 2, r.stdout + r.stderr
    assert "'spacing'" in r.stderr and "out of range" in r.stderr and str(path) in r.stderr
