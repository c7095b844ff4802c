"""Videos from Python: an environment's next episode, and a suite's trial, through the CLI's recorder."""
import json
import os
import subprocess

import pytest

import rummage
from conftest import MUJOCO, SHELF, run_with_policy


def is_mp4(path):
    """An MP4 file: its first box is 'ftyp', and it holds more than a header."""
    with open(path, "rb") as f:
        head = f.read(12)
    return head[4:8] == b"ftyp" and os.path.getsize(path) > 2000


@pytest.mark.parametrize("task", [SHELF, MUJOCO], ids=["shelf-replayed", "mujoco"])
def test_record_films_the_next_episode_of_an_environment(task, tmp_path):
    env = rummage.make(task, trial=0)
    path = tmp_path / "episode.mp4"
    rummage.record(env, path, width=320, height=240, fps=10)
    env.reset()
    run_with_policy(env)
    assert is_mp4(path)
    env.reset()  # the next episode is not filmed
    env.close()
    assert [p.name for p in tmp_path.iterdir()] == ["episode.mp4"]


def test_record_a_suite_trial_as_bench_run_runs_it(tmp_path, rummage_bin):
    path = tmp_path / "trial.mp4"
    filmed = rummage.record(SHELF, path, trial=2, width=320, height=240, fps=10)
    assert filmed["status"] == "found" and filmed["path"] == str(path) and filmed["frames"] > 10
    assert is_mp4(path)
    cli = subprocess.run([rummage_bin, "episode", SHELF, "--trial", "2", "-o", str(tmp_path / "cli.mp4"),
                          "--video-width", "320", "--video-height", "240", "--video-fps", "10", "--json"],
                         capture_output=True, text=True)
    assert cli.returncode == 0, cli.stderr
    summary = json.loads(cli.stdout)
    assert (summary["frames"], summary["status"]) == (filmed["frames"], filmed["status"])  # one episode, one recorder


def test_bad_record_arguments(tmp_path):
    env = rummage.make(SHELF, trial=0)
    with pytest.raises(rummage.InputError, match="width"):
        rummage.record(env, tmp_path / "x.mp4", width=15)
    with pytest.raises(ValueError, match="trial"):
        rummage.record(SHELF, tmp_path / "x.mp4")
    with pytest.raises(rummage.InputError, match="--trial"):
        rummage.record(SHELF, tmp_path / "x.mp4", trial=10**6)
    with pytest.raises(TypeError):
        rummage.record(3, tmp_path / "x.mp4")
    env.close()
