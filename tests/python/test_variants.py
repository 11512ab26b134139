"""The variant matrix from the command line: list, check, tunings, the unavailable path."""
import json
import os
import subprocess


def test_list_json_describes_every_variant(run_mps):
    r = run_mps("list", "--json")
    assert r.returncode == 0, r.stderr
    j = json.loads(r.stdout)
    names = {v["name"] for v in j["variants"]}
    assert {"aos_serial", "aos_omp", "soa_avx512", "aosoa_avx512"} <= names
    kernels = [k["name"] for k in j["kernels"]]
    assert kernels[:2] == ["bucket", "relocate"] and "pressure_gradient" in kernels
    omp = next(v for v in j["variants"] if v["name"] == "aos_omp")
    assert omp["default_tuning"] == "dynamic,64"
    assert omp["tunings"] == ["static"] + [f"dynamic,{n}" for n in (1, 8, 16, 32, 64, 128, 256, 512)] + ["guided"]
    assert "serial" in omp["kernels"]["bucket"]
    serial = next(v for v in j["variants"] if v["name"] == "aos_serial")
    assert serial["tunings"] == ["none"] and serial["precision"] == "fp64"


def test_check_small_scene_every_variant_one_and_two_threads(run_mps):
    r = run_mps("check", "--scene", "hydrostatic", "--steps", "20", "--threads", "1,2",
                "--tunings", "dynamic,64", "static")
    assert r.returncode == 0, r.stdout + r.stderr
    rows = [line for line in r.stdout.splitlines() if "/threads:" in line]
    assert len(rows) == 1 + 3 * 2 * 2  # serial + 3 variants x 2 tunings x 2 thread counts
    assert all(line.rstrip().endswith("PASS") for line in rows), r.stdout
    assert "13 passed, 0 failed" in r.stdout


def test_unavailable_variant_is_reported_and_refused(mps_bin):
    env = dict(os.environ, MPS_NO_PROGRESS="1", MPS_FORCE_NO_AVX512="1")
    def run(*args):
        return subprocess.run([str(mps_bin), *args], capture_output=True, text=True, env=env, timeout=300)
    r = run("run", "--scene", "hydrostatic", "--steps", "2", "--variant", "aosoa_avx512")
    assert r.returncode == 2
    assert "cannot run on this machine" in r.stderr and "MPS_FORCE_NO_AVX512" in r.stderr
    listed = {v["name"]: v for v in json.loads(run("list", "--json").stdout)["variants"]}
    assert not listed["soa_avx512"]["available"] and "MPS_FORCE_NO_AVX512" in listed["soa_avx512"]["reason"]
    assert listed["aos_omp"]["available"]
    r = run("check", "--scene", "hydrostatic", "--steps", "5", "--tunings", "dynamic,64")
    assert r.returncode == 0, r.stdout
    assert "aosoa_avx512" in r.stdout and "unavailable" in r.stdout


def test_tuning_and_thread_rules(run_mps):
    r = run_mps("run", "--scene", "hydrostatic", "--steps", "1", "--variant", "aos_omp", "--tuning", "dynamic,3")
    assert r.returncode == 2 and "has no tuning 'dynamic,3'" in r.stderr
    r = run_mps("run", "--scene", "hydrostatic", "--steps", "1", "--variant", "aos_serial", "--threads", "2")
    assert r.returncode == 2 and "serial" in r.stderr
    r = run_mps("run", "--scene", "hydrostatic", "--steps", "3", "--variant", "aos_omp",
                "--tuning", "guided", "--threads", "2", "--json", "/dev/stdout")
    assert r.returncode == 0, r.stderr
    assert "aos_omp/guided/threads:2" in r.stdout
