"""Shared by the Python tests: the rbfnav program they compare with (ctest sets RBFNAV_CLI) and
the team's benchmark maps (skipped where missing)."""
import os
import shutil
import subprocess

import pytest


@pytest.fixture(scope="session")
def cli_path():
    path = os.environ.get("RBFNAV_CLI") or shutil.which("rbfnav")
    if not path or not os.path.exists(path):
        pytest.skip("the rbfnav program is not at hand (ctest sets RBFNAV_CLI)")
    return path


@pytest.fixture(scope="session")
def cli(cli_path):
    path = cli_path

    def run(*args):
        return subprocess.run([path, *args], check=True, capture_output=True, text=True).stdout

    return run


@pytest.fixture(scope="session")
def shared_maps():
    import rbfnav
    folder = rbfnav.map_search_path()[1]
    if not os.path.isdir(os.path.join(folder, "movingai")):
        pytest.skip(f"no shared maps at {folder} (set RBFNAV_SHARED_MAPS_DIR)")
    return folder
