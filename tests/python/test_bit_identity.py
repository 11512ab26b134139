"""tests/bit_identity.py, the checksum check behind `make test-bits`: it fails on a changed
checksum, lists a configuration its table lacks (an error only with --strict) and records one."""
import subprocess
import sys

from conftest import ROOT

SCRIPT = ROOT / "tests" / "bit_identity.py"
HEADER = "scene\tsteps\tvariant\ttarget\tthreads\tchecksum\tsource\n"


def check(mps_bin, table, *extra):
    return subprocess.run([sys.executable, str(SCRIPT), "--mps", str(mps_bin), "--scene", "hydrostatic",
                           "--steps", "3", "--variants", "aos_serial", "--table", str(table), *extra],
                          capture_output=True, text=True, timeout=600)


def test_records_then_holds_the_checksum_and_fails_when_it_changes(mps_bin, tmp_path):
    table = tmp_path / "checksums.tsv"
    table.write_text(HEADER)
    unrecorded = check(mps_bin, table)
    assert unrecorded.returncode == 0 and "unrecorded" in unrecorded.stdout, unrecorded.stdout
    assert check(mps_bin, table, "--strict").returncode == 1
    recorded = check(mps_bin, table, "--record", "--source", "test")
    assert recorded.returncode == 0 and "recorded" in recorded.stdout
    row = [line for line in table.read_text().splitlines() if line.startswith("hydrostatic\t3\taos_serial")]
    assert len(row) == 1, table.read_text()
    same = check(mps_bin, table, "--strict")
    assert same.returncode == 0 and "1 of 1 configurations equal the table" in same.stdout, same.stdout
    fields = row[0].split("\t")
    fields[5] = "%016x" % (int(fields[5], 16) ^ 1)  # one bit off
    table.write_text(HEADER + "\t".join(fields) + "\n")
    changed = check(mps_bin, table)
    assert changed.returncode == 1 and "DIFFERS" in changed.stdout, changed.stdout
