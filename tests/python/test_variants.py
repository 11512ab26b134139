"""The variant matrix from the command line: list, check, tunings, the unavailable path."""
import json
import os
import re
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


def available_variants(run_mps):
    listed = json.loads(run_mps("list", "--json").stdout)["variants"]
    return [v for v in listed if v["available"]]


def check_rows(stdout):
    return [line for line in stdout.splitlines()
            if "/threads:" in line and not line.rstrip().endswith("reference")]


def test_check_small_scene_every_variant_one_and_two_threads(run_mps):
    r = run_mps("check", "--scene", "hydrostatic", "--steps", "20", "--threads", "1,2",
                "--tunings", "dynamic,64", "static")
    assert r.returncode == 0, r.stdout + r.stderr
    rows = check_rows(r.stdout)
    # a Highway variant runs once per target this CPU runs (nlist_hwy@AVX2/...); a single process
    # leaves the hybrid MPI variants out unless named (one rank is their inner variant)
    variants = available_variants(run_mps)
    hybrid = [v["name"] for v in variants if "MPI" in v["parallelism"]]
    want = sum((1 if not v["tunings"] or v["tunings"] == ["none"] else 2 * 2) * len(v.get("targets", [""]))
               for v in variants if v["name"] not in hybrid)
    assert len(rows) == want
    for name in hybrid:
        assert re.search(rf"^{name} +unavailable: a hybrid MPI variant", r.stdout, re.M), r.stdout
    assert all(line.rstrip().endswith("PASS") for line in rows), r.stdout
    assert f"{want} passed, 0 failed" in r.stdout


def test_check_fails_on_an_injected_dropped_lane(mps_bin, run_mps):
    simd = [v["name"] for v in available_variants(run_mps) if v["isa"] != "scalar"]
    if not simd:
        import pytest
        pytest.skip("no SIMD variant can run here")
    env = dict(os.environ, MPS_NO_PROGRESS="1", MPS_INJECT_FAULT="drop_lane")
    r = subprocess.run([str(mps_bin), "check", "--scene", "hydrostatic", "--steps", "20",
                        "--threads", "2", "--tunings", "dynamic,64"],
                       capture_output=True, text=True, env=env, timeout=300)
    assert r.returncode == 1, r.stdout
    assert "deliberately broken" in r.stderr
    for line in check_rows(r.stdout):
        name = line.split("/")[0].split("@")[0]
        assert line.rstrip().endswith("FAIL" if name in simd else "PASS"), line


def test_output_frames_agree_in_every_variant(run_mps, tmp_path):
    """Frames 0 and 2 (written after the output pressure pass) match across layouts."""
    import meshio
    import numpy as np
    frames = {}
    for v in available_variants(run_mps):
        out = tmp_path / v["name"]
        r = run_mps("run", "--scene", "hydrostatic", "--steps", "2", "--every", "2", "--output", out,
                    "--variant", v["name"])
        assert r.returncode == 0, r.stderr
        frames[v["name"]] = [meshio.read(out / f"hydrostatic_00000{k}.vtu").point_data["pressure"]
                             for k in (0, 2)]
    precision = {v["name"]: v["precision"] for v in available_variants(run_mps)}
    ref = frames["aos_serial"]
    assert ref[1].max() > 1.0  # gravity has compressed the water by step 2
    # P = rho A2 (n - n0) cancels numbers of size n0: round-off scales with rho c^2.
    # Float pair arithmetic (fp32, mixed) rounds 2^29 times more coarsely (harness/check.hpp).
    scale = 1000.0 * 22.0 ** 2
    for name, p in frames.items():
        rounding = 1.0 if precision[name] == "fp64" else 2.0 ** 29
        for k in (0, 1):
            np.testing.assert_allclose(p[k], ref[k], rtol=0, atol=1e-12 * rounding * scale, err_msg=name)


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
    r = run("check", "--scene", "hydrostatic", "--steps", "5", "--variants", "soa_avx512")
    assert r.returncode == 2 and "cannot run on this machine" in r.stderr


def test_tuning_and_thread_rules(run_mps):
    r = run_mps("check", "--scene", "hydrostatic", "--steps", "1", "--tunings", "dynamic,65")
    assert r.returncode == 2 and "unknown tuning" in r.stderr
    r = run_mps("run", "--scene", "hydrostatic", "--steps", "1", "--variant", "aos_omp", "--tuning", "dynamic,3")
    assert r.returncode == 2 and "has no tuning 'dynamic,3'" in r.stderr
    r = run_mps("run", "--scene", "hydrostatic", "--steps", "1", "--variant", "aos_serial", "--threads", "2")
    assert r.returncode == 2 and "serial" in r.stderr
    r = run_mps("run", "--scene", "hydrostatic", "--steps", "3", "--variant", "aos_omp",
                "--tuning", "guided", "--threads", "2", "--json", "/dev/stdout")
    assert r.returncode == 0, r.stderr
    assert "aos_omp/guided/threads:2" in r.stdout
