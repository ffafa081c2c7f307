"""The setuptools side of pyproject.toml: the compiled module polycone._polycone comes from
the project's CMake build (python/CMakeLists.txt, target _polycone), the Python files from
python/polycone/.

Environment:
  POLYCONE_BUILD_DIR   a CMake build directory of this project to reuse (CI: the build/ that
                       scripts/test.sh made). It must have been configured for this
                       interpreter's ABI; only the target _polycone is brought up to date there,
                       and setuptools' own files go to DIR/python/setuptools. Unset: a fresh
                       Release build of the library and the module alone under build-python/.
  POLYCONE_CMAKE_ARGS  extra arguments for that fresh configure step (space-separated).
  CMAKE_BUILD_PARALLEL_LEVEL  jobs of the CMake build (default: the number of cores).

Nothing is downloaded: the backend and the build's dependencies are Debian's packages
(scripts/bootstrap.sh).
"""
from __future__ import annotations

import os
import re
import shlex
import shutil
import subprocess
import sys
import sysconfig
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = Path(__file__).resolve().parent


def project_version() -> str:
    text = (ROOT / "CMakeLists.txt").read_text(encoding="utf-8")
    m = re.search(r"project\(\s*polycone\s+VERSION\s+([0-9][0-9.]*)", text)
    if not m:
        sys.exit("setup.py: no `project(polycone VERSION x.y.z ...)` in CMakeLists.txt")
    return m.group(1)


def reused_build_dir() -> Path | None:
    d = os.environ.get("POLYCONE_BUILD_DIR")
    return Path(d).resolve() if d else None


def build_base() -> str:
    # Everything setuptools writes stays out of the source tree's python/ (several builds may
    # run at once from one checkout): under the reused build directory, else build-python/.
    reused = reused_build_dir()
    return str(reused / "python" / "setuptools") if reused else str(ROOT / "build-python")


def run(cmd: list[str]) -> None:
    print("setup.py:", " ".join(shlex.quote(str(c)) for c in cmd), flush=True)
    subprocess.run([str(c) for c in cmd], check=True)


class CMakeBuild(build_ext):
    """Builds the target _polycone with CMake and copies the module where setuptools wants it."""

    def build_extension(self, ext: Extension) -> None:
        cmake = shutil.which("cmake")
        if cmake is None:
            sys.exit("setup.py: cmake is not on PATH (Debian: apt-get install cmake; scripts/bootstrap.sh)")
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", str(os.cpu_count() or 2))
        reused = reused_build_dir()
        if reused is not None:
            if not (reused / "CMakeCache.txt").exists():
                sys.exit(f"setup.py: POLYCONE_BUILD_DIR={reused} is not a configured CMake build directory")
            build_dir = reused
        else:
            build_dir = Path(self.build_temp).resolve() / "cmake"
            run([cmake, "-S", ROOT, "-B", build_dir,
                 "-DCMAKE_BUILD_TYPE=Release",
                 "-DPOLYCONE_BUILD_PYTHON=ON",
                 "-DPOLYCONE_BUILD_TESTS=OFF",
                 "-DPOLYCONE_BUILD_BENCH=OFF",
                 "-DPOLYCONE_BUILD_EXAMPLES=OFF",
                 f"-DPython3_EXECUTABLE={sys.executable}",
                 *shlex.split(os.environ.get("POLYCONE_CMAKE_ARGS", ""))])
        run([cmake, "--build", build_dir, "--target", "_polycone", "-j", jobs])

        suffix = sysconfig.get_config_var("EXT_SUFFIX")
        package = build_dir / "python" / "polycone"
        built = package / ("_polycone" + suffix)
        if not built.exists():
            found = sorted(p.name for p in package.glob("_polycone*"))
            sys.exit(
                f"setup.py: {built} was not built: {build_dir} builds {found or 'no module'} for "
                f"another interpreter than {sys.executable} (its suffix {suffix}); unset "
                "POLYCONE_BUILD_DIR for a fresh build, or configure that directory with "
                f"-DPython3_EXECUTABLE={sys.executable}")
        target = Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built, target)
        shutil.copymode(built, target)


os.makedirs(build_base(), exist_ok=True)
setup(
    version=project_version(),
    ext_modules=[Extension("polycone._polycone", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    options={
        "build": {"build_base": build_base()},
        "egg_info": {"egg_base": build_base()},
    },
    zip_safe=False,
)
