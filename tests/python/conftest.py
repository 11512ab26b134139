"""Shared fixtures for the command-line and output tests: the built mps binary and scenes."""
import json
import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
BUILD = pathlib.Path(os.environ.get("MPS_BUILD_DIR", ROOT / "build"))


@pytest.fixture(scope="session")
def mps_bin():
    path = BUILD / "mps"
    if not path.exists():
        pytest.fail(f"{path} not built; run `make test`")
    return path


@pytest.fixture
def run_mps(mps_bin):
    def run(*args, cwd=None, timeout=600):
        env = dict(os.environ, MPS_NO_PROGRESS="1")
        return subprocess.run([str(mps_bin), *map(str, args)], capture_output=True, text=True,
                              cwd=cwd, timeout=timeout, env=env)
    return run


@pytest.fixture
def scene_file(tmp_path):
    """Writes a variant of a reference scene; edit(dict) changes it before writing."""
    def make(base="hydrostatic", edit=None, name="edited.json"):
        data = json.loads((ROOT / "scenes" / f"{base}.json").read_text())
        if edit:
            edit(data)
        path = tmp_path / name
        path.write_text(json.dumps(data))
        return path
    return make
