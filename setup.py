"""pip install of the rbfnav Python package: setuptools driving the project's CMake build (only
the module's target: the engine, the experiments library and rbfnav._core), offline:

    /usr/bin/python3 -m venv --system-site-packages .venv   # Debian's numpy and setuptools, seen from it
    .venv/bin/pip install --no-build-isolation .

(--no-build-isolation: pip would otherwise fetch setuptools from PyPI; Debian's python3 refuses
`pip install` outside a virtual environment, PEP 668.) The shipped maps go into the package.
"""
import glob
import os
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext
from setuptools.command.build_py import build_py

ROOT = os.path.dirname(os.path.abspath(__file__))


class CMakeModule(Extension):
    def __init__(self, name):
        super().__init__(name, sources=[])


class BuildWithCMake(build_ext):
    def build_extension(self, ext):
        build = os.path.abspath(os.path.join(self.build_temp, "cmake"))
        subprocess.check_call(["cmake", "-S", ROOT, "-B", build, "-DCMAKE_BUILD_TYPE=Release",
                               "-DRBFNAV_WITH_PYTHON=ON", f"-DRBFNAV_PYTHON={sys.executable}",
                               "-DRBFNAV_BUILD_TESTS=OFF", "-DRBFNAV_BUILD_BENCH=OFF", "-DRBFNAV_BUILD_APPS=OFF"])
        subprocess.check_call(["cmake", "--build", build, "--target", "rbfnav_python", "-j", str(os.cpu_count() or 1)])
        built = glob.glob(os.path.join(build, "python", "rbfnav", "_core*.so"))
        if len(built) != 1:
            raise RuntimeError(f"expected one rbfnav/_core module in {build}, found {built}")
        target = self.get_ext_fullpath(ext.name)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        shutil.copyfile(built[0], target)


class BuildWithMaps(build_py):
    def run(self):
        super().run()
        maps = os.path.join(self.build_lib, "rbfnav", "maps")
        os.makedirs(maps, exist_ok=True)
        for f in glob.glob(os.path.join(ROOT, "maps", "*")):
            if os.path.isfile(f):
                shutil.copy(f, maps)


setup(
    name="rbfnav",
    version="0.1.0",
    description="Reinforcement learning of robot navigation with truncated RBF value functions",
    packages=["rbfnav"],
    package_dir={"rbfnav": "python/rbfnav"},
    ext_modules=[CMakeModule("rbfnav._core")],
    cmdclass={"build_ext": BuildWithCMake, "build_py": BuildWithMaps},
    python_requires=">=3.9",
    install_requires=["numpy"],
    zip_safe=False,
    options={"build": {"build_base": "build-pip"}},  # beside the CMake build/, not in it
)
