"""Keep numba's on-disk cache honest across edits of the kernel's source.

numba checks a cached function against the modification time of the file that defines
it, not of the files it calls: after an edit of ``dopri.py`` or ``extremes.py`` alone, a
cached ``hybrid.run_hybrid`` (the loop of ``loop.py``) would still run the old inlined code. So the cache is tied to
a fingerprint of every source file of this package, and dropped when it changes.
"""

from __future__ import annotations

import hashlib
import os
from pathlib import Path

HERE = Path(__file__).resolve().parent
STAMP = "stickslip-kernel-source.sha256"


def source_fingerprint(package: Path = HERE) -> str:
    digest = hashlib.sha256()
    for path in sorted(package.glob("*.py")):
        digest.update(path.name.encode())
        digest.update(path.read_bytes())
    return digest.hexdigest()


def drop_stale_cache(package: Path = HERE) -> None:
    """Remove this package's numba cache files if the sources changed since they were made.

    Only the default cache location (``__pycache__`` beside the sources) is managed; with
    ``NUMBA_CACHE_DIR`` set, the caller owns that folder.
    """
    if os.environ.get("NUMBA_CACHE_DIR"):
        return
    cache = package / "__pycache__"
    stamp = cache / STAMP
    current = source_fingerprint(package)
    try:
        if stamp.read_text() == current:
            return
    except OSError:
        pass
    try:
        cache.mkdir(exist_ok=True)
        for stale in (*cache.glob("*.nbi"), *cache.glob("*.nbc")):
            stale.unlink(missing_ok=True)
        tmp = cache / f".{STAMP}.{os.getpid()}"
        tmp.write_text(current)
        os.replace(tmp, stamp)
    except OSError:  # a read-only install: numba then compiles in memory
        pass
