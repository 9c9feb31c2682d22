"""The view command: a self-contained page, and the local server on 127.0.0.1."""

import shutil
import socket
import urllib.error
import urllib.request

import numpy as np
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


def test_screenshot_needs_a_browser(tmp_path, capsys):
    out = str(tmp_path / "s.png")
    code, _, err = run(
        capsys, "view", str(FIXTURE), "--screenshot", out, "--browser", "/no/chromium"
    )
    assert code == 2
    assert "no browser '/no/chromium' for --screenshot" in err
    assert not (tmp_path / "s.png").exists()


@pytest.mark.skipif(
    shutil.which("chromium") is None, reason="Chromium is not installed"
)
def test_screenshot_is_a_rendered_png(tmp_path, capsys):
    from PIL import Image

    code, _, _ = run(
        capsys, "view", str(FIXTURE), "--screenshot", str(tmp_path / "s.png")
    )
    assert code == 0
    with Image.open(tmp_path / "s.png") as im:
        rgb = np.asarray(im.convert("RGB"))[20:480, 20:640].reshape(-1, 3)
    background = np.array([0x1D, 0x22, 0x30])
    covered = np.abs(rgb.astype(int) - background).sum(axis=1) > 30
    assert covered.mean() > 0.1  # the mesh covers the canvas, not a blank one


def test_view_never_writes_over_its_scene(tmp_path, capsys):
    scene = tmp_path / "s.mmscene"
    shutil.copy(FIXTURE, scene)
    before = scene.read_bytes()
    link = tmp_path / "page.html"
    link.symlink_to(scene)
    for flag, out in (("--html", scene), ("--html", link), ("--screenshot", scene)):
        code, _, err = run(capsys, "view", str(scene), flag, str(out))
        assert code == 2
        assert "is also an input" in err
    assert scene.read_bytes() == before


@pytest.mark.parametrize(
    ("flag", "name"),
    [("--html", "summary.json"), ("--screenshot", "track.npz"), ("--screenshot", "s")],
)
def test_outputs_named_for_other_files_are_refused(tmp_path, capsys, flag, name):
    # a run's own files, which view does not read: a PNG or a page over them
    # destroyed the run's summary
    target = tmp_path / name
    target.write_text("{}")
    code, _, err = run(capsys, "view", str(FIXTURE), flag, str(target))
    assert code == 2
    assert f"{flag} {str(target)!r} must be a" in err
    assert len(err.strip().splitlines()) == 1
    assert target.read_text() == "{}"


def _get(url, host=None, method="GET"):
    request = urllib.request.Request(url, method=method)
    if host is not None:
        request.add_header("Host", host)
    try:
        with urllib.request.urlopen(request, timeout=10) as r:
            return r.status, r.headers, r.read()
    except urllib.error.HTTPError as exc:
        return exc.code, exc.headers, b""


def test_server_answers_head_and_checks_the_host():
    data = FIXTURE.read_bytes()
    with serve(data, "t") as url:
        status, headers, body = _get(url + "scene.mmscene", method="HEAD")
        assert status == 200
        assert int(headers["Content-Length"]) == len(data)
        assert body == b""
        port = url.rsplit(":", 1)[1].strip("/")
        assert _get(url, host=f"localhost:{port}")[0] == 200
        assert _get(url, host=f"evil.example:{port}")[0] == 403  # DNS rebinding


def test_server_survives_idle_connections_and_aborted_downloads(capfd):
    import threading

    data = FIXTURE.read_bytes() * 200  # a large body, to abort mid-download
    with serve(data, "t") as url:
        port = int(url.rsplit(":", 1)[1].strip("/"))
        before = threading.active_count()
        idle = []
        for _ in range(1000):  # connections that never send a request
            s = socket.create_connection(("127.0.0.1", port), timeout=5)
            idle.append(s)
        peak = threading.active_count()
        for _ in range(20):  # downloads cut off after the first bytes
            s = socket.create_connection(("127.0.0.1", port), timeout=5)
            request = f"GET /scene.mmscene HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\n\r\n"
            s.sendall(request.encode())
            s.recv(100)
            s.close()
        for s in idle:
            s.close()
        status, _, body = _get(url + "scene.mmscene")  # still serving
        assert status == 200
        assert len(body) == len(data)
    assert peak - before <= 10  # a bounded pool, not a thread per connection
    captured = capfd.readouterr()
    assert "Traceback" not in captured.err
    assert "BrokenPipe" not in captured.err


@pytest.mark.parametrize("port", [-1, 70000, 1.5])
def test_bad_ports_are_refused(port):
    with pytest.raises(InputError, match=r"0\.\.65535"), serve(b"", "t", port=port):
        pass


def test_view_names_what_it_reads_and_takes_a_track_file_for_its_folder(
    tmp_path, capsys
):
    """An image or a table given as RESULT: what RESULT may be, not "bad magic"."""
    from modalmotion.io.images import save_sequence

    save_sequence(
        tmp_path / "seq.nii.gz", np.zeros((3, 3, 3, 2)), np.eye(4), frame_duration=1.0
    )
    code, _, err = run(capsys, "view", str(tmp_path / "seq.nii.gz"))
    assert code == 2
    assert "is neither a .mmscene file, a track folder nor a mesh" in err
    assert "modalmotion track" in err
    renamed = tmp_path / "scene.bin"  # a scene under another name: read by its bytes
    shutil.copy(FIXTURE, renamed)
    out = tmp_path / "v.html"
    assert run(capsys, "view", str(renamed), "--html", str(out))[0] == 0
    assert out.is_file()
    run_dir = tmp_path / "run"
    run_dir.mkdir()
    (run_dir / "track.npz").write_bytes(b"not a track")
    code, _, err = run(capsys, "view", str(run_dir / "track.npz"))
    assert code == 2
    assert "track.npz" in err
    assert "neither" not in err  # read as the track folder's file
