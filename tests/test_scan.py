"""Scans: grids and lists of scene overrides with seeds, the constant-J_sh and constant-J_sq
conventions, local processes and a local Dask cluster giving the same table."""

import csv

import pytest
from conftest import scan_base_text

from squirmers import cli, runfile, scan


def scan_text(grid="Sq = [0.5, 1.0, 2.0, 4.0]", hold="J_sh", seeds="[1, 2]", base="tiny.toml"):
    return (f'base = "{base}"\nseeds = {seeds}\nhold = "{hold}"\n[grid]\n{grid}\n')


@pytest.fixture
def scan_file(tmp_path):
    def make(**kw):
        (tmp_path / "tiny.toml").write_text(scan_base_text())
        p = tmp_path / "scan.toml"
        p.write_text(scan_text(**kw))
        return p
    return make


def test_constant_J_sh_and_constant_J_sq_conventions(scan_file):
    # model.md §1: constant J_sh keeps alpha1 = J_sh; constant J_sq sets alpha1 = J_sq * Sq,
    # J_sq from the base scene: J_sh / Sq = 1e-2 / 1 (baseline).
    specs = scan.load(scan_file(hold="J_sh")).specs()
    assert [(i, s) for i, s, _ in specs] == [(i, s) for i in range(4) for s in (1, 2)]
    assert all(sp.scene.J_sh == 1e-2 and sp.scene.J_sq is None for _, _, sp in specs)
    specs = scan.load(scan_file(hold="J_sq")).specs()
    for _, _, sp in specs:
        assert sp.scene.J_sh is None and sp.scene.J_sq == 1e-2
        assert sp.scene.to_core().alpha1 == pytest.approx(1e-2 * sp.scene.Sq, rel=1e-15)
    assert [sp.scene.seed for _, _, sp in specs] == [1, 2] * 4


def test_base_scene_database_goes_to_every_run(scan_file, tmp_path):
    base = tmp_path / "with_db.toml"
    base.write_text('database = "dbs/other.h5"\n[scene]\nn = 8\nr_lub = 3.0\n')
    p = tmp_path / "db_scan.toml"
    p.write_text('base = "with_db.toml"\n[grid]\nSq = [1.0, 2.0]\n')
    specs = scan.load(p).specs()
    # Relative to the base scene file, as scene_file.load resolves it.
    assert [sp.database for _, _, sp in specs] == [str(tmp_path / "dbs" / "other.h5")] * 2


def test_points_list_and_bad_scans(scan_file, tmp_path):
    p = tmp_path / "list.toml"
    p.write_text('base = "tiny.toml"\n[[points]]\nbeta = 1.0\n[[points]]\nbeta = -1.0\nSq = 2.0\n')
    scan_file()
    s = scan.load(p)
    assert s.parameters == ["beta", "Sq"] and s.seeds == [3]
    for text, message in (
            ('base = "tiny.toml"\nfoo = 1\n[grid]\nSq = [1.0]\n', "unknown scan keys: foo"),
            ('base = "tiny.toml"\n', "exactly one of [grid] and [[points]]"),
            ('base = "tiny.toml"\nhold = "alpha"\n[grid]\nSq = [1.0]\n', 'hold must be "J_sh"'),
            ('base = "tiny.toml"\nseeds = [-1]\n[grid]\nSq = [1.0]\n', "seeds must be"),
            ('base = "tiny.toml"\n[grid]\nSq = [1.0, -2.0]\n', "scan point 1 {'Sq': -2.0} seed 3: "
                                                               "scene.Sq must be >= 0"),
            ('base = "tiny.toml"\n[grid]\nfoo = [1.0]\n', "unknown scene keys: scene.foo"),
            ('base = "none.toml"\n[grid]\nSq = [1.0]\n', "base scene file"),
    ):
        p.write_text(text)
        with pytest.raises(ValueError, match=None) as err:
            scan.load(p)
        assert message in str(err.value)


def test_local_processes_and_dask_give_the_same_table(scan_file, tmp_path, capsys):
    distributed = pytest.importorskip("distributed")
    path = scan_file()
    rc = cli.main(["scan", str(path), "-o", str(tmp_path / "local"), "--workers", "2"])
    out, err = capsys.readouterr()
    assert rc == 0, err
    local = (tmp_path / "local" / "scan.csv").read_text()
    rows = list(csv.DictReader(local.splitlines()))
    assert len(rows) == 8
    assert [float(r["Sq"]) for r in rows] == [0.5, 0.5, 1.0, 1.0, 2.0, 2.0, 4.0, 4.0]
    assert all(int(r["frames"]) == 6 for r in rows)
    # Different seeds give different runs; the same (point, seed) is reproducible (below).
    assert rows[0]["polar_order_mean"] != rows[1]["polar_order_mean"]
    assert (tmp_path / "local" / "scan_Sq.png").exists()
    with runfile.RunFile(tmp_path / "local" / rows[0]["run_file"]) as f:
        assert f.spec.scene.Sq == 0.5 and f.spec.scene.seed == 1
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster:
        rc = cli.main(["scan", str(path), "-o", str(tmp_path / "dask"), "--dask",
                       cluster.scheduler_address, "--no-plots"])
    capsys.readouterr()
    assert rc == 0
    assert (tmp_path / "dask" / "scan.csv").read_text() == local
