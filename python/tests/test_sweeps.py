"""impctl.sweep_scenarios: the C++ sweep engine from Python, on threads and on a Dask cluster
(a LocalCluster of two worker processes), gives exactly the rows of ``impctl sweep``."""
import os
import subprocess

import numpy as np

import impctl

SRC = os.environ.get("IMPCTL_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
GRID = {"controller_model.end_mass": (2.0, 6.0, 3), "wall.stiffness": (5e4, 2e5, 2)}
SET = {"simulation.duration": 1.5}


def cli_rows(tmp_path, jobs):
    out = tmp_path / f"cli-{jobs}.csv"
    cmd = [os.environ["IMPCTL_CLI"], "sweep", "configs/paper-2d-nominal.yaml",
           "--grid", "controller_model.end_mass=2:6:3", "--grid", "wall.stiffness=5e4:2e5:2",
           "--set", "simulation.duration=1.5", "--csv", str(out), "--jobs", str(jobs)]
    subprocess.run(cmd, check=True, cwd=SRC, capture_output=True)
    return out.read_text().splitlines()


def test_threads_and_a_dask_cluster_give_the_cli_rows(tmp_path, monkeypatch):
    from dask.distributed import Client, LocalCluster
    monkeypatch.chdir(SRC)
    lines = cli_rows(tmp_path, 2)
    threaded = impctl.sweep_scenarios("configs/paper-2d-nominal.yaml", GRID, set=SET, jobs=2)
    assert threaded.header == lines[1]
    assert threaded.rows == lines[2:]
    assert len(threaded.rows) == 6 * 3
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
            Client(cluster) as client:
        distributed = impctl.sweep_scenarios("configs/paper-2d-nominal.yaml", GRID, set=SET, client=client,
                                             points_per_task=2)
    assert distributed.rows == lines[2:]
    # the table's columns: the swept values and the metrics, per method
    mass = distributed.column("controller_model.end_mass")
    assert sorted(set(mass.tolist())) == [2.0, 4.0, 6.0]
    losses = distributed.column("contact_losses")
    assert np.all(losses >= 0)
    assert set(distributed.column("method").tolist()) == {"db", "pb", "im"}


def test_a_bad_grid_names_the_key():
    try:
        impctl.sweep_scenarios(os.path.join(SRC, "configs/paper-2d-nominal.yaml"), ["wall.stiffnes=1:2:2"])
    except impctl.ConfigError as e:
        assert "wall.stiffnes" in str(e)
    else:
        raise AssertionError("no error")
