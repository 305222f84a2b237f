"""setuptools glue for `pip install .`: the extension adrc._adrc is built by
the project's CMake (src/python/CMakeLists.txt, target adrc_python) in
build/pip-<python>; the pure-Python package is python/adrc/.

Offline, with Debian's setuptools (no download of a build backend):
    python3 -m pip install --no-build-isolation .
CMAKE_ARGS in the environment is passed on to CMake; ADRC_CMAKE_BUILD_DIR
reuses a build folder (e.g. build/release) instead of build/pip-<python>.
The version is CMakeLists.txt's (project(adrc VERSION ...)): pyproject.toml
declares it dynamic, so pip's metadata, adrc.__version__ and `adrc --version`
agree (tests/release/version_test.py).
"""

import os
import pathlib
import re
import shlex
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = pathlib.Path(__file__).resolve().parent


def project_version():
    """The VERSION of CMakeLists.txt's project(adrc VERSION x.y.z ...) line."""
    cmake = ROOT / "CMakeLists.txt"
    m = re.search(r"^project\(\s*adrc\s+VERSION\s+([0-9][0-9A-Za-z.]*)", cmake.read_text(), re.MULTILINE)
    if not m:
        raise RuntimeError(f"{cmake}: no 'project(adrc VERSION x.y.z' line to take the version from")
    return m.group(1)


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        tag = f"{sys.implementation.name}{sys.version_info.major}{sys.version_info.minor}"
        build = pathlib.Path(os.environ.get("ADRC_CMAKE_BUILD_DIR") or ROOT / "build" / f"pip-{tag}").resolve()
        cfg = [
            "cmake", "-S", str(ROOT), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release",
            "-DADRC_BUILD_TESTS=OFF", "-DADRC_EMBEDDED_CHECKS=OFF", "-DADRC_SANITIZE=OFF",
            f"-DADRC_PYTHON={sys.executable}",
        ]
        if shutil.which("ninja"):
            cfg += ["-G", "Ninja"]
        cfg += shlex.split(os.environ.get("CMAKE_ARGS", ""))
        subprocess.check_call(cfg)
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", str(os.cpu_count() or 2))
        subprocess.check_call(["cmake", "--build", str(build), "--target", "adrc_python", "-j", jobs])
        built = sorted((build / "python" / "adrc").glob("_adrc*.so"))
        if not built:
            raise RuntimeError(f"the CMake build made no extension in {build / 'python' / 'adrc'}")
        target = pathlib.Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built[-1], target)


setup(
    version=project_version(),
    packages=["adrc"],
    package_dir={"": "python"},
    ext_modules=[Extension("adrc._adrc", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    zip_safe=False,
)
