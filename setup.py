"""setuptools glue for `pip install --no-build-isolation .` (metadata in pyproject.toml).

The extension rotkit._rotkit is the CMake target _rotkit (python/CMakeLists.txt): it links
the batch engine (src/batch/, one translation unit per instruction set with its own flags),
which only the project's CMake build knows how to compile. So build_ext configures the
project in the build directory (library and module only: no tests, tools, examples or
benchmarks), builds that one target for the interpreter running pip, and copies the module
where setuptools expects it.
"""
import os
import shutil
import subprocess
import sys
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = Path(__file__).resolve().parent


class CMakeExtension(Extension):
    def __init__(self, name):
        super().__init__(name, sources=[])


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        import pybind11

        build_dir = Path(self.build_temp).resolve() / "cmake"
        build_dir.mkdir(parents=True, exist_ok=True)
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", "2")
        configure = [
            "cmake", "-S", str(ROOT), "-B", str(build_dir),
            "-DCMAKE_BUILD_TYPE=Release",
            "-DROTKIT_BUILD_TESTS=OFF", "-DROTKIT_BUILD_TOOLS=OFF", "-DROTKIT_BUILD_EXAMPLES=OFF",
            "-DROTKIT_BUILD_BENCH=OFF", "-DROTKIT_BUILD_PYTHON=ON",
            f"-DPython3_EXECUTABLE={sys.executable}",
            f"-Dpybind11_DIR={pybind11.get_cmake_dir()}",
        ]
        subprocess.run(configure, check=True)
        subprocess.run(["cmake", "--build", str(build_dir), "--target", "_rotkit", "-j", jobs], check=True)
        built = list((build_dir / "python" / "rotkit").glob("_rotkit*.so")) + \
            list((build_dir / "python" / "rotkit").glob("_rotkit*.pyd"))
        if not built:
            raise RuntimeError(f"the CMake build produced no _rotkit module in {build_dir / 'python' / 'rotkit'}")
        target = Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(built[0], target)


setup(ext_modules=[CMakeExtension("rotkit._rotkit")], cmdclass={"build_ext": CMakeBuild})
