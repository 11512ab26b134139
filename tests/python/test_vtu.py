"""ParaView output read back with meshio: the .pvd series, counts and values."""
import xml.etree.ElementTree as ET

import meshio
import numpy as np


def test_series_round_trip(run_mps, tmp_path):
    out = tmp_path / "out"
    r = run_mps("run", "--scene", "textbook_19136", "--steps", "20", "--every", "10",
                "--output", out)
    assert r.returncode == 0, r.stderr
    pvd = out / "textbook_19136.pvd"
    datasets = ET.parse(pvd).getroot().find("Collection").findall("DataSet")
    assert [float(d.get("timestep")) for d in datasets] == [0.0, 0.005, 0.01]
    meshes = [meshio.read(out / d.get("file")) for d in datasets]
    for m in meshes:
        assert m.points.shape == (19136, 3)
        assert set(m.point_data) >= {"id", "type", "velocity", "pressure"}
        assert m.point_data["velocity"].shape == (19136, 3)
        np.testing.assert_array_equal(m.point_data["id"], np.arange(19136))
        t = m.point_data["type"]
        assert (t == 0).sum() == 3380 and (t == 1).sum() == 15756
        assert np.isfinite(m.points).all() and (m.point_data["pressure"] >= 0).all()
        assert np.all(m.point_data["velocity"][t == 1] == 0)

    first, last = meshes[0], meshes[-1]
    # The initial state is the lattice: first particle at (-3 l0, -3 l0, -3 l0), at rest.
    np.testing.assert_allclose(first.points[0], [-0.06, -0.06, -0.06])
    assert np.all(first.point_data["velocity"] == 0)
    # After 20 steps the fluid has fallen, walls have not moved, and output steps carry
    # the pressure of the second MkPrs pass (water under its own weight is compressed).
    fluid = last.point_data["type"] == 0
    assert last.point_data["velocity"][fluid, 2].mean() < 0
    np.testing.assert_array_equal(last.points[~fluid], first.points[~fluid])
    assert last.point_data["pressure"][fluid].max() > 0
