"""Ctrl-C during a run: the step in flight finishes, the series stays valid, exit code 130;
on a terminal the run shows a progress bar."""
import os
import pty
import select
import signal
import subprocess
import time
import xml.etree.ElementTree as ET

import meshio


def test_sigint_keeps_the_series_valid(mps_bin, tmp_path):
    out = tmp_path / "out"
    env = dict(os.environ, MPS_NO_PROGRESS="1")
    proc = subprocess.Popen([mps_bin, "run", "--scene", "textbook_19136", "--steps", "400",
                             "--every", "5", "--output", out], env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    pvd = out / "textbook_19136.pvd"
    deadline = time.time() + 120
    while time.time() < deadline and not (out / "textbook_19136_000010.vtu").exists():
        time.sleep(0.05)
    proc.send_signal(signal.SIGINT)
    stdout, stderr = proc.communicate(timeout=120)
    assert proc.returncode == 130, stdout + stderr
    assert "interrupted after step" in stderr
    files = [d.get("file") for d in ET.parse(pvd).getroot().iter("DataSet")]
    assert 3 <= len(files) < 81
    for f in files:  # every listed file is complete
        assert len(meshio.read(out / f).points) == 19136
    assert not list(out.glob("*.part"))


def test_progress_bar_on_a_terminal(mps_bin):
    pid, fd = pty.fork()
    if pid == 0:  # child: stdout and stderr are the terminal
        os.environ.pop("MPS_NO_PROGRESS", None)
        os.execv(str(mps_bin), [str(mps_bin), "run", "--scene", "textbook_19136", "--steps", "40"])
    output = b""
    while True:
        ready, _, _ = select.select([fd], [], [], 120)
        if not ready:
            break
        try:
            chunk = os.read(fd, 4096)
        except OSError:
            break
        if not chunk:
            break
        output += chunk
    _, status = os.waitpid(pid, 0)
    text = output.decode(errors="replace")
    assert os.WEXITSTATUS(status) == 0, text
    assert "step 40/40" in text and "in domain 19136" in text and "ETA" in text
