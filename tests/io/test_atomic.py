import pytest

from modalmotion import InputError
from modalmotion.io import atomic_path, refuse_overwrite, save_json


def test_failed_write_leaves_old_file_and_no_temp(tmp_path):
    target = tmp_path / "out.json"
    save_json(target, {"a": 1})

    def interrupted_write():
        with atomic_path(target) as tmp:
            tmp.write_text("partial")
            raise RuntimeError("interrupted")

    with pytest.raises(RuntimeError, match="interrupted"):
        interrupted_write()
    assert target.read_text().strip().replace(" ", "").replace("\n", "") == '{"a":1}'
    assert [p.name for p in tmp_path.iterdir()] == ["out.json"]


def test_missing_folder(tmp_path):
    with pytest.raises(InputError, match="does not exist; create it first"):
        save_json(tmp_path / "no" / "out.json", {})


def test_a_symlinked_output_is_written_through_and_the_link_stays(tmp_path):
    real = tmp_path / "real.json"
    save_json(real, {"a": 1})
    link = tmp_path / "link.json"
    link.symlink_to(real)
    save_json(link, {"a": 2})
    assert link.is_symlink()
    assert '"a": 2' in real.read_text()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["link.json", "real.json"]


def test_special_files_are_never_replaced(tmp_path):
    import os

    fifo = tmp_path / "pipe"
    os.mkfifo(fifo)
    with pytest.raises(InputError, match=r"not a regular file \(a FIFO\)"):
        save_json(fifo, {})
    assert fifo.exists()
    assert not fifo.is_file()
    with pytest.raises(InputError, match="not a regular file"):
        refuse_overwrite([fifo], [])
    # refuse_overwrite writes nothing: safe to ask about the system's /dev/null
    with pytest.raises(InputError, match="character device"):
        refuse_overwrite(["/dev/null"], [])


def test_outputs_that_are_inputs_through_links_are_refused(tmp_path):
    source = tmp_path / "in.json"
    save_json(source, {})
    hard = tmp_path / "hard.json"
    hard.hardlink_to(source)
    soft = tmp_path / "soft.json"
    soft.symlink_to(source)
    for out in (source, hard, soft):
        with pytest.raises(InputError, match="is also an input"):
            refuse_overwrite([out], [source])
    refuse_overwrite([tmp_path / "new.json"], [source])  # a new name is fine


def test_a_file_below_a_file_or_in_a_refusing_folder_is_one_line(
    tmp_path, monkeypatch, refusing_folder
):
    import os

    from modalmotion.io.atomic import atomic_folder

    blocker = tmp_path / "afile"
    blocker.write_text("kept")
    with pytest.raises(InputError, match="which is not a folder"):
        save_json(blocker / "out.json", {})
    real_open = os.open

    def refusing(path, *args, **kwargs):
        if str(path).startswith(str(tmp_path / "ro")):
            raise OSError(30, "Read-only file system", str(path))
        return real_open(path, *args, **kwargs)

    (tmp_path / "ro").mkdir()
    monkeypatch.setattr(os, "open", refusing)
    with pytest.raises(InputError, match=r"cannot write .*Read-only file system"):
        save_json(tmp_path / "ro" / "out.json", {})
    monkeypatch.undo()
    refusing_folder(tmp_path, OSError(30, "Read-only file system"))
    with pytest.raises(InputError, match=r"cannot create the output folder"):
        with atomic_folder(tmp_path / "run"):
            pass
    assert blocker.read_text() == "kept"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["afile", "ro"]


def test_output_beyond_the_free_disk_is_refused(tmp_path):
    import shutil

    from modalmotion.io.atomic import check_fits_on_disk

    free = shutil.disk_usage(tmp_path).free
    deep = tmp_path / "not" / "yet" / "made"  # the nearest existing folder counts
    check_fits_on_disk(1024, deep, "a test", "give less")
    with pytest.raises(InputError, match=r"a test would need .* of disk, more than"):
        check_fits_on_disk(free + 2**40, deep, "a test", "give less")
    assert not (tmp_path / "not").exists()
