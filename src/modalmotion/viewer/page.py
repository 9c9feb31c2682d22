"""The viewer page: a self-contained HTML file, or a local server on 127.0.0.1.

The bundled script (``static/viewer.js``: the viewer and three.js, built from
``viewer/`` by esbuild, never loaded from a CDN) and the scene are either
inlined (``--html``: one file that opens without a server, the scene as
base64) or served from memory by :func:`serve` on a free port of 127.0.0.1.
"""

from __future__ import annotations

import base64
import contextlib
import errno
import html
import http.server
import os
import selectors
import socket
import threading
import time
from collections.abc import Iterator
from concurrent.futures import ThreadPoolExecutor
from importlib import resources
from pathlib import Path
from typing import ClassVar

from modalmotion.errors import InputError
from modalmotion.io.atomic import atomic_path

__all__ = ["bundle", "page", "serve", "write_html"]

_STYLE = """
body { margin: 0; background: #141821; color: #dde; font: 13px system-ui, sans-serif;
       display: flex; gap: 12px; padding: 10px; }
#view { border: 1px solid #334; }
#controls { min-width: 260px; }
#controls .row { display: flex; align-items: center; gap: 6px; margin: 4px 0; }
#controls label { width: 110px; }
#fps { margin-top: 10px; font-family: monospace; }
h1 { font-size: 15px; margin: 0 0 8px; }
"""


def bundle() -> str:
    """The bundled viewer script (three.js included)."""
    path = resources.files("modalmotion.viewer") / "static" / "viewer.js"
    try:
        return path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise InputError(
            "the viewer bundle is missing: run 'make viewer' (npm ci && npm run build "
            "in viewer/)"
        ) from None


def page(
    title: str, *, scene: bytes | None = None, scene_url: str | None = None
) -> str:
    """The viewer's HTML: inline script and scene, or script and scene by URL."""
    if (scene is None) == (scene_url is None):
        raise ValueError("give exactly one of scene (inline) or scene_url")
    if scene is not None:
        script = bundle().replace("</script", "<\\/script")
        data = base64.b64encode(scene).decode("ascii")
        loader = (
            f"<script>{script}</script>\n<script>\n"
            f'const b64 = "{data}";\n'
            "const raw = Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));\n"
            "window.modalmotionStart(raw.buffer);\n</script>"
        )
    else:
        loader = (
            '<script src="viewer.js"></script>\n'
            f"<script>window.modalmotionStart({scene_url!r});</script>"
        )
    return (
        '<!doctype html>\n<html lang="en">\n<head>\n<meta charset="utf-8">\n'
        f"<title>{html.escape(title)}</title>\n<style>{_STYLE}</style>\n</head>\n<body>\n"
        '<canvas id="view" width="640" height="480"></canvas>\n'
        f'<div id="controls"><h1>{html.escape(title)}</h1></div>\n{loader}\n'
        "</body>\n</html>\n"
    )


def write_html(path: str | os.PathLike[str], scene: bytes, title: str) -> Path:
    """Write the self-contained viewer page atomically."""
    target = Path(path)
    with atomic_path(target) as tmp:
        tmp.write_text(page(title, scene=scene), encoding="utf-8")
    return target


_POOL_THREADS = 8  # requests served at once; the others wait in the queue
_SOCKET_TIMEOUT_S = 5.0  # an idle or stalled connection is dropped after this


class _Quiet(http.server.BaseHTTPRequestHandler):
    """GET and HEAD of the in-memory files, for a Host of this server only."""

    files: ClassVar[dict[str, tuple[bytes, str]]] = {}
    hosts: ClassVar[frozenset[str]] = frozenset()
    timeout = _SOCKET_TIMEOUT_S  # socket timeout of every connection

    def _resolve(self) -> tuple[bytes, str] | None:
        host = (self.headers.get("Host") or "").strip().lower()
        if host not in self.hosts:  # DNS rebinding: another name for 127.0.0.1
            self.send_error(403, "unexpected Host header")
            return None
        name = self.path.split("?", 1)[0].lstrip("/") or "index.html"
        if name not in self.files:
            self.send_error(404)
            return None
        body, kind = self.files[name]
        self.send_response(200)
        self.send_header("Content-Type", kind)
        self.send_header("Content-Length", str(len(body)))
        self.send_header("Cache-Control", "no-store")
        self.end_headers()
        return body, kind

    def do_GET(self) -> None:
        found = self._resolve()
        if found is not None:
            self.wfile.write(found[0])

    def do_HEAD(self) -> None:
        self._resolve()

    def log_message(self, format: str, *args: object) -> None:
        return


class _PooledServer:
    """An HTTP server on a listening socket, its requests on a bounded pool.

    Connections wait in a selector until their request arrives (an idle
    connection holds no thread, and is closed after ``_SOCKET_TIMEOUT_S``);
    a readable one is handed to a pool of ``_POOL_THREADS`` threads, so a
    flood of connections never starts a thread per connection. A client that
    disconnects mid-download (a tab closed) ends its request quietly.
    """

    def __init__(self, address: tuple[str, int], handler: type) -> None:
        self.RequestHandlerClass = handler
        self.socket = socket.create_server(address)
        self.socket.setblocking(False)
        self.server_address = self.socket.getsockname()[:2]
        self.pool = ThreadPoolExecutor(
            max_workers=_POOL_THREADS, thread_name_prefix="modalmotion-view"
        )
        self._selector = selectors.DefaultSelector()
        self._selector.register(self.socket, selectors.EVENT_READ, None)
        self._stop = threading.Event()

    def serve_forever(self) -> None:
        """Accept, wait for requests, dispatch them, until :meth:`shutdown`."""
        while not self._stop.is_set():
            for key, _ in self._selector.select(timeout=0.25):
                if key.fileobj is self.socket:
                    self._accept()
                else:
                    conn = key.fileobj
                    self._selector.unregister(conn)
                    self.pool.submit(self._work, conn, key.data[1])  # type: ignore[arg-type]
            self._sweep()

    def _accept(self) -> None:
        for _ in range(64):
            try:
                conn, addr = self.socket.accept()
            except (BlockingIOError, InterruptedError):
                return
            except OSError:  # out of descriptors: the idle sweep will free some
                return
            conn.setblocking(True)
            self._selector.register(
                conn, selectors.EVENT_READ, (time.monotonic(), addr)
            )

    def _sweep(self) -> None:
        now = time.monotonic()
        for key in list(self._selector.get_map().values()):
            if key.data is not None and now - key.data[0] > _SOCKET_TIMEOUT_S:
                self._selector.unregister(key.fileobj)
                with contextlib.suppress(OSError):
                    key.fileobj.close()  # type: ignore[union-attr]

    def _work(self, conn: socket.socket, addr: object) -> None:
        try:
            conn.settimeout(_SOCKET_TIMEOUT_S)
            self.RequestHandlerClass(conn, addr, self)
        except (ConnectionError, TimeoutError, OSError):
            pass  # the client went away, or stalled past the timeout
        finally:
            with contextlib.suppress(OSError):
                conn.close()

    def shutdown(self) -> None:
        """Stop :meth:`serve_forever` (within a quarter second)."""
        self._stop.set()

    def server_close(self) -> None:
        """Close every connection and the listening socket, stop the pool."""
        for key in list(self._selector.get_map().values()):
            with contextlib.suppress(OSError):
                key.fileobj.close()  # type: ignore[union-attr]
        self._selector.close()
        self.pool.shutdown(wait=False, cancel_futures=True)


@contextlib.contextmanager
def serve(scene: bytes, title: str, *, port: int = 0) -> Iterator[str]:
    """Serve the viewer on ``127.0.0.1`` (a free port when ``port`` is 0).

    A context manager yielding the URL; the server runs in a thread until the
    block ends. Requests run on a pool of 8 threads, connections time out
    after 5 s, only ``Host: 127.0.0.1:PORT`` or ``localhost:PORT`` is served
    (403 otherwise: DNS rebinding), ``HEAD`` is answered, and an aborted
    download ends without a traceback.
    """
    if isinstance(port, bool) or not isinstance(port, int) or not 0 <= port <= 65535:
        raise InputError(
            f"port {port!r} must be an integer in 0..65535 (0: a free one)"
        )
    files = {
        "index.html": (page(title, scene_url="scene.mmscene").encode(), "text/html"),
        "viewer.js": (bundle().encode(), "text/javascript"),
        "scene.mmscene": (scene, "application/octet-stream"),
    }
    try:
        server = _PooledServer(("127.0.0.1", port), _Quiet)
    except OSError as exc:
        if exc.errno == errno.EADDRINUSE:
            raise InputError(
                f"port {port} on 127.0.0.1 is in use; give another --port or 0 for a "
                "free one"
            ) from None
        raise
    bound = server.server_address[1]
    hosts = frozenset({f"127.0.0.1:{bound}", f"localhost:{bound}"})
    server.RequestHandlerClass = type(
        "Handler", (_Quiet,), {"files": files, "hosts": hosts}
    )
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    try:
        yield f"http://127.0.0.1:{bound}/"
    finally:
        server.shutdown()
        thread.join(timeout=5)
        server.server_close()
