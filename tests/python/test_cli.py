"""Exit codes and messages of build/mps: 0 ok, 1 failed check, 2 bad input, 3 unstable."""
import json

import meshio


def test_info_reports_exact_counts(run_mps):
    r = run_mps("info", "--scene", "dambreak_41352", "--json")
    assert r.returncode == 0, r.stderr
    info = json.loads(r.stdout)
    assert info["particles"] == {"total": 41352, "fluid": 14256, "wall": 27096}
    assert abs(info["constants"]["n0"] - 14.418575) < 1e-6
    assert abs(info["constants"]["lambda_over_l0_squared"] - 1.701738) < 1e-6
    text = run_mps("info", "--scene", "dambreak_41352")
    assert "41352 total: 14256 fluid, 27096 wall" in text.stdout


def test_unknown_key_is_bad_input_naming_file_and_key(run_mps, scene_file):
    path = scene_file(edit=lambda d: d["time"].update(dtt=0.1))
    r = run_mps("run", "--scene", path, "--steps", "1")
    assert r.returncode == 2
    assert str(path) in r.stderr and "time.dtt" in r.stderr and "unknown key" in r.stderr


def test_invalid_value_is_bad_input(run_mps, scene_file):
    path = scene_file(edit=lambda d: d.update(spacing=-0.02))
    r = run_mps("info", "--scene", path)
    assert r.returncode == 2
    assert "'spacing'" in r.stderr and "> 0" in r.stderr


def test_unknown_scene_variant_and_arguments_are_bad_input(run_mps):
    r = run_mps("info", "--scene", "no_such_scene")
    assert r.returncode == 2 and "no scene named" in r.stderr and "textbook_19136" in r.stderr
    r = run_mps("run", "--scene", "hydrostatic", "--variant", "aos_magic", "--steps", "1")
    assert r.returncode == 2 and "unknown variant" in r.stderr
    r = run_mps("run", "--scene", "hydrostatic", "--steps", "2", "--time", "0.001")
    assert r.returncode == 2
    r = run_mps("run", "--scene", "hydrostatic", "--time", "0.00075")
    assert r.returncode == 2 and "whole number of steps" in r.stderr
    r = run_mps("frobnicate")
    assert r.returncode == 2


def test_run_summary_and_json(run_mps, tmp_path):
    out = tmp_path / "run.json"
    r = run_mps("run", "--scene", "textbook_19136", "--steps", "5", "--json", out)
    assert r.returncode == 0, r.stderr
    for kernel in ["bucket", "viscosity", "update1", "collision", "pressure",
                   "pressure_gradient", "update2"]:
        assert kernel in r.stdout
    assert "particle-steps/s" in r.stdout and "ghosts" in r.stdout
    j = json.loads(out.read_text())
    assert j["status"] == "ok" and j["steps"] == 5 and j["particles"] == 19136
    assert j["kernel_calls"]["viscosity"] == 5 and j["kernel_calls"]["pressure_output"] == 0
    assert sum(j["kernel_seconds"].values()) <= j["wall_seconds"]
    assert "-O3" in j["build"]["cxx_flags"] and "fast-math" not in j["build"]["cxx_flags"]
    # --time gives the same number of steps
    r2 = run_mps("run", "--scene", "textbook_19136", "--time", "0.0025", "--json", out)
    assert json.loads(out.read_text())["checksum"] == j["checksum"]


def test_absurd_time_step_exits_3_with_reason_and_last_state(run_mps, scene_file, tmp_path):
    def absurd(d):
        d["time"].update(dt=0.005, end=0.5, output_interval=0.05)
    path = scene_file(edit=absurd)
    out = tmp_path / "out"
    r = run_mps("run", "--scene", path, "--output", out, "--json", tmp_path / "r.json")
    assert r.returncode == 3, r.stdout + r.stderr
    assert "UNSTABLE at step" in r.stderr and "particle" in r.stderr
    assert "exceeds the sound speed" in r.stderr
    j = json.loads((tmp_path / "r.json").read_text())
    assert j["status"] == "unstable" and j["instability"]["step"] < 10
    last = meshio.read(j["instability"]["state_file"])
    assert len(last.points) == 8136
    assert str(out) in j["instability"]["state_file"]


def test_absurd_sound_speed_exits_3_early(run_mps, scene_file, tmp_path):
    def absurd(d):
        d["physics"]["sound_speed"] = 2200.0  # 100x: the pressure term explodes at once
    r = run_mps("run", "--scene", scene_file(edit=absurd), "--output", tmp_path / "o", "--json", tmp_path / "r.json")
    assert r.returncode == 3, r.stdout + r.stderr
    j = json.loads((tmp_path / "r.json").read_text())
    assert j["status"] == "unstable" and 1 <= j["instability"]["step"] <= 20, j["instability"]
    assert "UNSTABLE at step %d" % j["instability"]["step"] in r.stderr and j["instability"]["reason"]


def test_terms_switched_off_are_listed_and_not_run(run_mps, scene_file, tmp_path):
    def dry(d):
        d["physics"]["terms"] = {"viscosity": False, "collision": False}
    path = scene_file(edit=dry)
    r = run_mps("info", "--scene", path)
    assert r.returncode == 0 and "viscosity off (not run), collision off (not run)" in r.stdout
    r = run_mps("run", "--scene", path, "--steps", "4", "--json", tmp_path / "r.json")
    assert r.returncode == 0, r.stderr
    calls = json.loads((tmp_path / "r.json").read_text())["kernel_calls"]
    assert calls["viscosity"] == 0 and calls["collision"] == 0 and calls["pressure"] == 4


def test_failed_check_exits_1(run_mps, tmp_path, mps_bin):
    """A planted experiment (the surge twice as far) must make the front check fail."""
    from conftest import ROOT
    import os
    import subprocess
    src = (ROOT / "scenes" / "data" / "martin_moyce_1952_a2.25in.csv").read_text().splitlines()
    planted = [line if line.startswith("#") or line.startswith("T,") else
               f"{line.split(',')[0]},{2 * float(line.split(',')[1]):.3f}" for line in src]
    (tmp_path / "martin_moyce_1952_a2.25in.csv").write_text("\n".join(planted) + "\n")
    env = dict(os.environ, MPS_NO_PROGRESS="1", MPS_DATA_DIR=str(tmp_path))
    r = subprocess.run([str(mps_bin), "validate", "--quick", "--only", "textbook_19136"],
                       capture_output=True, text=True, env=env, timeout=600)
    assert r.returncode == 1, r.stdout + r.stderr
    assert "FAIL  surge front of textbook_19136" in r.stdout
    assert "0 passed, 1 failed" in r.stdout
    ok = run_mps("validate", "--only", "constants", "kernels")
    assert ok.returncode == 0 and "2 passed, 0 failed" in ok.stdout


def test_option_rules(run_mps):
    r = run_mps("run", "--scene", "hydrostatic", "--every", "3")
    assert r.returncode == 2 and "--every requires --output" in r.stderr
    r = run_mps("run", "--scene", "hydrostatic", "--steps", "-3")
    assert r.returncode == 2 and "must be > 0" in r.stderr
    r = run_mps("run", "--scene", "hydrostatic", "--steps", "2", "--output", "/proc/no/such")
    assert r.returncode == 2


def test_list_names_each_variants_family_folder(run_mps):
    """`mps list --json` gives every variant its family, a variants/ folder; the text names it."""
    from conftest import ROOT

    r = run_mps("list", "--json")
    assert r.returncode == 0, r.stderr
    catalogue = json.loads(r.stdout)
    for v in catalogue["variants"]:
        assert (ROOT / "variants" / v["family"] / "variant.cpp").is_file(), v
    text = run_mps("list").stdout
    families = {v["family"] for v in catalogue["variants"]}
    assert all(f"family: {f} (docs/variants/{f}.md)" in text for f in families)
