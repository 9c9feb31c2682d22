"""The view command: a self-contained page, and the local server on 127.0.0.1."""

import socket
import urllib.request

import pytest
from clitools import run
from test_scene import FIXTURE

from modalmotion import InputError
from modalmotion.viewer.page import serve


def test_html_is_self_contained(tmp_path, capsys):
    code, out, _ = run(capsys, "view", str(FIXTURE), "--html", str(tmp_path / "v.html"))
    assert code == 0
    text = (tmp_path / "v.html").read_text()
    assert "http://" not in text.split("<script>")[0]  # nothing loaded from a network
    assert "src=" not in text  # no external script
    assert "window.modalmotionStart(raw.buffer)" in text
    assert "three" in text.lower()  # the bundle is inlined
    assert "wrote" in out


def test_server_serves_page_bundle_and_scene():
    data = FIXTURE.read_bytes()
    with serve(data, "tiny") as url:
        assert url.startswith("http://127.0.0.1:")
        page = urllib.request.urlopen(url, timeout=5).read().decode()
        assert 'src="viewer.js"' in page
        assert urllib.request.urlopen(url + "scene.mmscene", timeout=5).read() == data
        assert len(urllib.request.urlopen(url + "viewer.js", timeout=5).read()) > 1e5
        with pytest.raises(urllib.error.HTTPError):
            urllib.request.urlopen(url + "../etc/passwd", timeout=5)


def test_port_in_use_is_a_clear_error(capsys):
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        s.listen()
        port = s.getsockname()[1]
        with pytest.raises(InputError, match=rf"port {port} on 127.0.0.1 is in use"):
            with serve(b"", "x", port=port):
                pass
        code, _, err = run(
            capsys, "view", str(FIXTURE), "--port", str(port), "--seconds", "0"
        )
        assert code == 2
        assert "in use" in err


def test_view_of_a_track_folder_and_bad_results(tmp_path, capsys):
    code, _, err = run(capsys, "view", str(tmp_path))
    assert code == 2
    assert "no track.npz" in err
    (tmp_path / "bad.mmscene").write_bytes(b"MMSCENE\x00\x04\x00\x00\x00{}  ")
    out = str(tmp_path / "o.html")
    code, _, err = run(capsys, "view", str(tmp_path / "bad.mmscene"), "--html", out)
    assert code == 2
    assert "version" in err
    assert not (tmp_path / "o.html").exists()
