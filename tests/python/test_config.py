"""grangas.Config: dicts, keyword tables, TOML files, and the CLI's checks and messages."""
import pytest

import grangas
from conftest import cli


def test_defaults_match_cli_dry_run(exe):
    assert grangas.Config().to_toml() == cli(exe, "run", "--dry-run").stdout


def test_dict_keywords_and_dotted_keys_agree(exe):
    a = grangas.Config(system={"restitution": 0.3, "n_particles": 500})
    b = grangas.Config({"system": {"restitution": 0.3, "n_particles": 500}})
    c = grangas.Config({"system.restitution": 0.3, "system.n_particles": 500})
    assert a == b == c
    want = cli(exe, "run", "--dry-run", "--set", "system.restitution=0.3",
               "--set", "system.n_particles=500").stdout
    assert a.to_toml() == want
    assert a["system"]["restitution"] == 0.3 and a["system.n_particles"] == 500
    assert a.to_dict()["forcing"]["strength"] is None
    assert set(a) >= {"system", "forcing", "run", "engine", "measure", "output"}


def test_toml_file_with_keywords_on_top(tmp_path):
    f = tmp_path / "c.toml"
    f.write_text("[system]\nrestitution = 0.8\n[measure]\ntail_window = [2.5, 4]\n")
    c = grangas.Config(f, run={"seed": 7})
    assert c["system.restitution"] == 0.8 and c["run.seed"] == 7
    assert c["measure.tail_window"] == [2.5, 4.0]
    assert grangas.Config(c) == c and grangas.Config.from_toml(c.to_toml()) == c
    assert c.replace(system={"restitution": 0.2})["system.restitution"] == 0.2
    assert c["system.restitution"] == 0.8  # replace makes a new Config


def test_value_types_round_trip():
    c = grangas.Config(output={"snapshots": True, "snapshot_format": "all"},
                       forcing={"strength": 0.25}, measure={"power_law_window": (2, 10)})
    assert c["output.snapshots"] is True and c["output.snapshot_format"] == "all"
    assert c["forcing.strength"] == 0.25 and c["measure.power_law_window"] == [2.0, 10.0]


@pytest.mark.parametrize("tables,flags", [
    ({"system": {"restitution": 2}}, ["--set", "system.restitution=2"]),
    ({"system": {"restitutoin": 0.5}}, ["--set", "system.restitutoin=0.5"]),
    ({"run": {"data_sets": 1}}, ["--set", "run.data_sets=1"]),
    ({"forcing": {"kind": "shaking"}}, ["--set", "forcing.kind=shaking"]),
    ({"system": {"restitution": "high"}}, ["--set", 'system.restitution="high"']),
])
def test_bad_config_raises_the_cli_message(exe, tables, flags):
    with pytest.raises(grangas.InputError) as err:
        grangas.Config(tables)
    assert isinstance(err.value, ValueError)
    p = cli(exe, "run", "--dry-run", *flags, check=False)
    assert p.returncode == 2
    assert p.stderr == f"grangas: error: {err.value}\n"


def test_bad_file_raises_the_cli_message(exe, tmp_path):
    f = tmp_path / "bad.toml"
    f.write_text("[system]\nrestitution = \n")
    with pytest.raises(grangas.InputError) as err:
        grangas.Config(f)
    p = cli(exe, "run", f, "--dry-run", check=False)
    assert p.returncode == 2 and p.stderr == f"grangas: error: {err.value}\n"
    with pytest.raises(grangas.InputError):
        grangas.Config(tmp_path / "missing.toml")


def test_plan_gives_the_time_unit(tiny):
    plan = tiny.plan()
    tau = grangas.theory.mean_collision_time(plan["volume_fraction"], 1.0, plan["a2_hs"])
    assert plan["collision_time"] == pytest.approx(tau, rel=1e-14)
    assert plan["n_particles"] == 256 and plan["forced"]
