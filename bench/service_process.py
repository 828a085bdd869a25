"""A real ``stickslip serve`` (uvicorn) subprocess for the benchmarks: start it on a data
folder and a port, find its pool workers, kill it hard, start it again on the same folder.
The one copy of the server start every benchmark uses (load, soak, case study)."""

from __future__ import annotations

import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import httpx

STICKSLIP = str(Path(sys.executable).parent / "stickslip")


class ServiceProcess:
    """One server at a time on ``data_dir`` and ``port``; ``log`` collects its output
    across restarts (``None``: discarded)."""

    def __init__(
        self,
        data_dir: Path,
        port: int,
        *,
        log: Path | None = None,
        **env: str,
    ) -> None:
        self.data_dir = data_dir
        self.port = port
        self.log = log
        self.env = {**os.environ, "STICKSLIP_WORKERS": "1", **env}
        self.proc: subprocess.Popen[bytes] | None = None

    @property
    def url(self) -> str:
        return f"http://127.0.0.1:{self.port}"

    @property
    def pid(self) -> int:
        if self.proc is None:
            raise RuntimeError("the server is not running")
        return self.proc.pid

    def migrate(self) -> None:
        subprocess.run([STICKSLIP, "migrate", "--data-dir", str(self.data_dir)], check=True,
                       env=self.env, capture_output=True)  # fmt: skip

    def start(self, timeout_s: float = 180.0) -> float:
        """Start and wait for ``/readyz`` 200 (after the pool's warm-up). Returns the seconds
        that took."""
        t0 = time.monotonic()
        out = open(self.log, "ab") if self.log else subprocess.DEVNULL  # noqa: SIM115
        # its own session: a stop takes the whole group; kill_hard takes the API alone
        self.proc = subprocess.Popen(
            [STICKSLIP, "serve", "--host", "127.0.0.1", "--port", str(self.port),
             "--data-dir", str(self.data_dir), "--log-level", "warning"],
            env=self.env, stdout=out, stderr=subprocess.STDOUT, start_new_session=True,
        )  # fmt: skip
        if self.log:
            out.close()  # type: ignore[union-attr]
        while time.monotonic() - t0 < timeout_s:
            if self.proc.poll() is not None:
                tail = self.log.read_text()[-2000:] if self.log else ""
                raise RuntimeError(f"the server exited ({self.proc.returncode}): {tail}")
            try:
                if httpx.get(f"{self.url}/readyz", timeout=1.0).status_code == 200:
                    return time.monotonic() - t0
            except httpx.HTTPError:
                pass
            time.sleep(0.05)
        self.stop()
        raise TimeoutError(f"the server was not ready within {timeout_s:.0f} s")

    def workers(self) -> list[int]:
        """The pool's worker processes (children running multiprocessing's spawn entry,
        not its resource tracker)."""
        found = []
        for pid in _children(self.pid):
            try:
                cmd = Path(f"/proc/{pid}/cmdline").read_bytes().replace(b"\0", b" ")
            except OSError:
                continue
            if b"spawn_main" in cmd:
                found.append(pid)
        return found

    def kill_hard(self) -> list[int]:
        """SIGKILL the API process only (as the OOM killer would), not its group. Returns
        the pool workers it had, for the caller to check that they died with it."""
        workers = self.workers()
        os.kill(self.pid, signal.SIGKILL)
        assert self.proc is not None
        self.proc.wait(timeout=10)
        self.proc = None
        return workers

    def stop(self, timeout_s: float = 30.0) -> None:
        if self.proc is None:
            return
        os.killpg(self.proc.pid, signal.SIGTERM)
        try:
            self.proc.wait(timeout=timeout_s)
        except subprocess.TimeoutExpired:
            os.killpg(self.proc.pid, signal.SIGKILL)
            self.proc.wait(timeout=10)
        self.proc = None


def free_port() -> int:
    """A free port the system picks (several engineers bench on one machine)."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def _children(pid: int) -> list[int]:
    """Live (not zombie) processes whose parent is ``pid`` (Linux ``/proc``)."""
    found = []
    for entry in Path("/proc").iterdir():
        fields = _stat(int(entry.name)) if entry.name.isdigit() else ()
        if len(fields) > 1 and fields[0] != "Z" and int(fields[1]) == pid:
            found.append(int(entry.name))
    return found


def _stat(pid: int) -> tuple[str, ...]:
    """The fields of ``/proc/<pid>/stat`` after the command name (state, ppid, ...)."""
    try:
        return tuple(Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split())
    except OSError:
        return ()


def alive(pid: int) -> bool:
    fields = _stat(pid)
    return bool(fields) and fields[0] != "Z"


def cpu_ticks(pid: int) -> int:
    """User + system clock ticks ``pid`` has used (0 once it is gone)."""
    fields = _stat(pid)
    return int(fields[11]) + int(fields[12]) if len(fields) > 12 else 0


def tree_cpu_s(pid: int) -> float:
    """User + system CPU seconds of ``pid`` and its live descendants (the pool's workers)."""
    todo, ticks = [pid], 0
    while todo:
        p = todo.pop()
        ticks += cpu_ticks(p)
        todo += _children(p)
    return ticks / os.sysconf("SC_CLK_TCK")
