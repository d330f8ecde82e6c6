"""Builds the `nusselt` extension module with the project's CMake build (see pyproject.toml
and docs/python.md): configures a build of its own under setuptools' build_temp with only
what the module needs (the core, the renderer and the report; no tests, no benchmarks) and
builds the target nusselt_py, then installs that module.

NUSSELT_CMAKE_BUILD_DIR=<dir> instead takes the module from an existing, configured CMake
build of this checkout (just `cmake --build <dir> --target nusselt_py` there): CI reuses
its main build so. CMAKE_BUILD_PARALLEL_LEVEL sets the build jobs (default: all cores).
"""
import os
import re
import shutil
import subprocess
import sys
import sysconfig
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = Path(__file__).resolve().parent


def cmake_version():
    """The CMake project's version: one version for the library, the CLI and the module."""
    text = (ROOT / "CMakeLists.txt").read_text()
    return re.search(r"project\(nusselt VERSION ([0-9.]+)", text).group(1)


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        if not shutil.which("cmake"):
            raise RuntimeError("nusselt: cmake not found (bash ci/install-deps.sh installs it)")
        reuse = os.environ.get("NUSSELT_CMAKE_BUILD_DIR")
        if reuse:
            build = Path(reuse).resolve()
            if not (build / "CMakeCache.txt").is_file():
                raise RuntimeError(f"NUSSELT_CMAKE_BUILD_DIR={reuse}: not a configured CMake "
                                   "build folder (no CMakeCache.txt)")
        else:
            build = Path(self.build_temp).resolve() / "cmake"
            self.configure(build)
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL") or str(os.cpu_count() or 1)
        subprocess.run(["cmake", "--build", str(build), "--target", "nusselt_py", "-j", jobs],
                       check=True)
        suffix = sysconfig.get_config_var("EXT_SUFFIX")
        built = build / "python" / ("nusselt" + suffix)
        if not built.is_file():
            found = sorted(p.name for p in (build / "python").glob("nusselt*"))
            raise RuntimeError(f"nusselt: {built} was not built (found {found}): the CMake "
                               f"build is for another Python than {sys.executable}")
        dest = Path(self.get_ext_fullpath(ext.name))
        dest.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built, dest)

    @staticmethod
    def configure(build):
        args = ["cmake", "-S", str(ROOT), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release",
                f"-DPython_EXECUTABLE={sys.executable}", "-DNUSSELT_BUILD_PYTHON=ON",
                "-DNUSSELT_BUILD_TESTS=OFF", "-DNUSSELT_BUILD_BENCH=OFF"]
        if not (build / "CMakeCache.txt").exists() and shutil.which("ninja"):
            args += ["-G", "Ninja"]
        subprocess.run(args, check=True)


setup(version=cmake_version(),
      ext_modules=[Extension("nusselt", sources=[])],
      cmdclass={"build_ext": CMakeBuild})
