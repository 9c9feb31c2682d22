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
import socketserver
import threading
from collections.abc import Iterator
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


class _Quiet(http.server.BaseHTTPRequestHandler):
    files: ClassVar[dict[str, tuple[bytes, str]]] = {}

    def do_GET(self) -> None:
        name = self.path.split("?", 1)[0].lstrip("/") or "index.html"
        if name not in self.files:
            self.send_error(404)
            return
        body, kind = self.files[name]
        self.send_response(200)
        self.send_header("Content-Type", kind)
        self.send_header("Content-Length", str(len(body)))
        self.end_headers()
        self.wfile.write(body)

    def log_message(self, format: str, *args: object) -> None:
        return


@contextlib.contextmanager
def serve(scene: bytes, title: str, *, port: int = 0) -> Iterator[str]:
    """Serve the viewer on ``127.0.0.1`` (a free port when ``port`` is 0).

    A context manager yielding the URL; the server runs in a thread until the
    block ends.
    """
    files = {
        "index.html": (page(title, scene_url="scene.mmscene").encode(), "text/html"),
        "viewer.js": (bundle().encode(), "text/javascript"),
        "scene.mmscene": (scene, "application/octet-stream"),
    }
    handler = type("Handler", (_Quiet,), {"files": files})
    try:
        server = socketserver.ThreadingTCPServer(("127.0.0.1", port), handler)
    except OSError as exc:
        if exc.errno == errno.EADDRINUSE:
            raise InputError(
                f"port {port} on 127.0.0.1 is in use; give another --port or 0 for a "
                "free one"
            ) from None
        raise
    server.daemon_threads = True
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    try:
        yield f"http://127.0.0.1:{server.server_address[1]}/"
    finally:
        server.shutdown()
        server.server_close()
