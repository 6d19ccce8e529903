"""Training, evaluation and sweeps from Python give what the program gives for the same seed."""
import json

import numpy as np
import pytest

import rbfnav


def test_train_writes_the_programs_metrics_csv(cli, tmp_path):
    args = dict(preset="model-free", epochs=30, seed=7)
    run = rbfnav.train("env2", out=tmp_path / "py", learner__eta=0.3, **args)
    cli("train", "--map", "env2", "--preset", "model-free", "--epochs", "30", "--seed", "7", "--set",
        "learner.eta=0.3", "--quiet", "--no-figures", "--out", str(tmp_path / "cli"))
    for name in ("metrics.csv", "trajectories.csv", "value_after.csv", "model.bin"):
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes(), name
    # The arrays are metrics.csv's columns.
    rows = (tmp_path / "cli" / "metrics.csv").read_text().splitlines()[1:]
    assert run.epochs == 30 == len(rows)
    steps = [int(r.split(",")[1]) for r in rows]
    assert run.metrics["learning_steps"].tolist() == steps
    assert run.metrics["start"].shape == (30, 2)
    assert [e for e, _ in run.trajectories][:3] == [0, 10, 20]


def test_train_without_out_leaves_no_folder_and_keeps_the_model():
    run = rbfnav.train("env1", preset="mapping", epochs=20, seed=2)
    assert run.out is None
    assert run.metrics["reached"].dtype == bool
    assert (run.model.y != rbfnav.network("env1", preset="mapping").y).any()  # the model is the trained one
    e = rbfnav.evaluate(run.model, starts=20, seed=5)
    assert e["starts"] == 20 and e["successes"] == sum(r["success"] for r in e["rollouts"])
    assert len(e["rollouts"]) == 20 and e["rollouts"][0]["path"].shape[1] == 2


def test_evaluate_matches_the_program(cli, tmp_path):
    out = tmp_path / "run"
    cli("train", "--map", "env3", "--preset", "mapping", "--epochs", "20", "--seed", "3", "--quiet",
        "--no-figures", "--out", str(out))
    program = json.loads(cli("eval", "--model", str(out), "--starts", "25", "--seed", "11"))
    ours = rbfnav.evaluate(str(out), starts=25, seed=11)
    for key in ("successes", "success_rate", "mean_path_ratio", "worst_path_ratio", "mean_reflexes",
                "min_clearance", "mean_learning_steps"):
        assert ours[key] == program[key], key
    pf = rbfnav.evaluate(str(out), starts=25, seed=11, policy="potential_field")
    program_pf = json.loads(cli("eval", "--model", str(out), "--policy", "potential_field", "--starts", "25",
                                "--seed", "11"))
    assert pf["success_rate"] == program_pf["success_rate"]
    with pytest.raises(rbfnav.OptionError, match="learner.eta"):
        rbfnav.evaluate(str(out), learner__eta=0.5)


def test_sweep_is_the_programs_whatever_the_threads(cli, tmp_path):
    grid = {"learner.eta": [0.1, 0.5]}
    rbfnav.sweep("env1", tmp_path / "one", preset="model-free", epochs=10, seeds=(1, 2), grid=grid, threads=1)
    rbfnav.sweep("env1", tmp_path / "two", preset="model-free", epochs=10, seeds=(1, 2), grid=grid, threads=2)
    cli("sweep", "--map", "env1", "--preset", "model-free", "--epochs", "10", "--seeds", "1-2", "--grid",
        "learner.eta=0.1,0.5", "--threads", "2", "--quiet", "--out", str(tmp_path / "cli"))
    for name in ("summary.csv", "final.json"):
        one = (tmp_path / "one" / name).read_bytes()
        assert one == (tmp_path / "two" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes(), name


def test_bad_parameters_raise_before_anything_runs(tmp_path):
    with pytest.raises(rbfnav.OptionError, match="epochs"):
        rbfnav.train("env1", epochs=0, out=tmp_path / "x")
    assert not (tmp_path / "x" / "metrics.csv").exists()
    with pytest.raises(rbfnav.InputError):
        rbfnav.train("no-such-map", epochs=1)
    with pytest.raises(rbfnav.OptionError, match="policy"):
        rbfnav.evaluate(rbfnav.network("env1"), policy="teleport")


def test_errors_carry_the_programs_one_line_message(cli_path, tmp_path):
    import subprocess
    cases = [(lambda: rbfnav.train("no-such-map", epochs=1), ["--map", "no-such-map"]),
             (lambda: rbfnav.train("env1", epochs=1, learner__eta=-1), ["--set", "learner.eta=-1"]),
             (lambda: rbfnav.train("env1", epochs=1, **{"learner.etta": 1}), ["--set", "learner.etta=1"])]
    for k, (call, flags) in enumerate(cases):
        with pytest.raises(ValueError) as e:
            call()
        p = subprocess.run([cli_path, "train", "--epochs", "1", "--out", str(tmp_path / f"r{k}"), *flags],
                           capture_output=True, text=True)
        assert p.returncode == 1
        assert p.stderr.strip() == f"rbfnav: error: {e.value}"


def test_metrics_as_a_dataframe():
    pd = pytest.importorskip("pandas")
    run = rbfnav.train("env1", epochs=5, seed=1)
    df = run.dataframe()
    assert isinstance(df, pd.DataFrame) and len(df) == 5
    assert df["learning_steps"].tolist() == run.metrics["learning_steps"].tolist()


def test_a_map_object_keeps_its_target():
    m = rbfnav.load_map("env1", target="3,3")
    run = rbfnav.train(m, preset="mapping", epochs=3, seed=1)
    assert run.model.map.target == (3.0, 3.0)
    assert rbfnav.train("env1", epochs=1).model.map.target == (17.0, 10.0)
