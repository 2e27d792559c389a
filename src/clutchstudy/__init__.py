"""clutchstudy: an open reproduction of Akkurt, Anlas & Bedir (2018), clutch energy and life of a heavy truck."""
import hashlib
import os
import sys
import tempfile
from pathlib import Path

# The model's linear algebra is tiny (matrices of at most 7 x 7, thousands of
# times per book build), where BLAS threads cost far more than they save:
# building one vehicle's model took 24 ms with two OpenBLAS threads on a busy
# 2-core machine and 0.55 ms with one.  Only a default; set the variable to
# override it.  It takes effect when clutchstudy is imported before numpy.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")


def numba_cache_dir(package_dir=Path(__file__).resolve().parent, cache_home=None) -> Path:
    """Where numba caches the compiled kernels: a directory named for the package's source.

    numba discards a cached function when the file that defines it changes,
    not when a function it calls, defined in another file, does: after an
    edit of ``integrator.py`` the batch's ``_integrate_members`` (in
    ``batch.py``) would go on running the old kernel.  A directory per
    version of the whole package's source cannot hold a stale kernel.

    Parameters
    ----------
    package_dir : path
        The package's source directory (its ``*.py`` files are hashed).
    cache_home : path, optional
        Default :func:`user_cache_home`.

    Returns
    -------
    pathlib.Path
        ``cache_home/clutchstudy/numba/<16 hex digits of the source's SHA-256>``.
    """
    digest = hashlib.sha256()
    for path in sorted(Path(package_dir).glob("*.py")):
        digest.update(path.name.encode())
        digest.update(path.read_bytes())
    home = Path(cache_home) if cache_home else user_cache_home()
    return home / "clutchstudy" / "numba" / digest.hexdigest()[:16]


def user_cache_home() -> Path:
    """``$XDG_CACHE_HOME`` if it is an absolute path (the XDG specification ignores a relative one),
    else ``~/.cache``; a relative path when there is no home at all (never used: see :func:`_writable`)."""
    configured = os.environ.get("XDG_CACHE_HOME", "")
    if os.path.isabs(configured):
        return Path(configured)
    try:
        return Path.home() / ".cache"
    except (RuntimeError, KeyError, OSError):  # no HOME and no password entry (a service user)
        return Path("no-home")


def _writable(directory: Path) -> bool:
    """Make ``directory`` (absolute paths only) and try a file in it."""
    if not directory.is_absolute():
        return False
    try:
        directory.mkdir(parents=True, exist_ok=True)
        with tempfile.TemporaryFile(dir=directory):
            return True
    except OSError:
        return False


def _fallback_cache_dir() -> Path:
    """The cache directory in the temporary folder, one per user (a read-only install with no usable home)."""
    return numba_cache_dir(cache_home=Path(tempfile.gettempdir()) / f"clutchstudy-{os.getuid()}")


def _use_numba_cache_dir() -> bool:
    """Point numba at a writable cache directory; return False if there is none (compile without a cache).

    The user's ``NUMBA_CACHE_DIR`` if set, else :func:`numba_cache_dir`,
    else a directory in the temporary folder: a read-only install with a
    read-only or missing home would otherwise fail at import ("no locator
    available"), numba's own fallback beside the source being read-only too.
    Without any, every process compiles the kernels afresh: a drive-off from
    the command line took 35 s of processor time instead of 3 s (2-core
    machine, 2026-12-17).
    """
    candidates = [Path(os.environ["NUMBA_CACHE_DIR"])] if os.environ.get("NUMBA_CACHE_DIR") else []
    try:
        candidates += [numba_cache_dir(), _fallback_cache_dir()]
    except (OSError, RuntimeError):  # no temporary folder at all
        pass
    directory = next((c for c in candidates if _writable(c)), None)
    if directory is None:
        return False
    os.environ["NUMBA_CACHE_DIR"] = str(directory)
    if "numba" in sys.modules:  # imported before us: its configuration has already read the environment
        sys.modules["numba"].config.CACHE_DIR = str(directory)
    return True


#: Whether the compiled kernels are cached on disk (``cache=`` of every ``njit``): see :func:`_use_numba_cache_dir`.
NUMBA_CACHE = _use_numba_cache_dir()
