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


def test_inputs_are_guarded_against_every_later_write(tmp_path):
    """A write named after refuse_overwrite (one per frame) still spares the inputs."""
    from modalmotion.io.atomic import guarding_inputs

    source = tmp_path / "in.json"
    save_json(source, {"kept": True})
    (tmp_path / "hard.json").hardlink_to(source)
    (tmp_path / "soft.json").symlink_to(source)
    with guarding_inputs():
        refuse_overwrite([tmp_path / "out.json"], [source])
        for name in ("in.json", "hard.json", "soft.json"):
            with pytest.raises(InputError, match=rf"'.*{name}' is also an input"):
                save_json(tmp_path / name, {})
        save_json(tmp_path / "out.json", {})  # another file is written
    assert '"kept": true' in source.read_text()
    save_json(tmp_path / "soft.json", {"a": 3})  # outside the guard: as before
    assert '"a": 3' in source.read_text()


def test_a_glob_input_guards_the_files_it_matches(tmp_path):
    from modalmotion.io.atomic import guarding_inputs

    for t in range(2):
        save_json(tmp_path / f"frame_{t}.json", {"t": t})
    (tmp_path / "out_1.json").symlink_to(tmp_path / "frame_1.json")
    with guarding_inputs():
        refuse_overwrite([], [str(tmp_path / "frame_*.json")])
        with pytest.raises(InputError, match="a link to"):
            save_json(tmp_path / "out_1.json", {})


def test_an_existing_folder_gets_all_files_or_none(tmp_path):
    """A refused place leaves the user's folder as it was: no file moved in."""
    from modalmotion.io.atomic import guarding_inputs, output_folder

    source = tmp_path / "image.json"
    save_json(source, {"kept": True})
    out = tmp_path / "run"
    out.mkdir()
    (out / "notes.txt").write_text("mine")
    (out / "b.json").symlink_to(source)
    with guarding_inputs():
        refuse_overwrite([out / "a.json"], [source])
        written = []

        def write_both():
            with output_folder(out) as folder:
                written.append(folder)
                save_json(folder / "a.json", {})
                save_json(folder / "b.json", {})

        with pytest.raises(InputError, match=r"'.*b\.json' is also an input"):
            write_both()
    assert written[0].parent == out  # staged inside the user's folder, then gone
    assert sorted(p.name for p in out.iterdir()) == ["b.json", "notes.txt"]
    assert '"kept": true' in source.read_text()
    with output_folder(out) as folder:  # unguarded: written, the link followed
        save_json(folder / "a.json", {"a": 1})
        (folder / "sub").mkdir()
        save_json(folder / "sub" / "c.json", {})
        save_json(folder / "b.json", {"b": 2})
    assert sorted(p.name for p in out.iterdir()) == [
        "a.json",
        "b.json",
        "notes.txt",
        "sub",
    ]
    assert (out / "b.json").is_symlink()
    assert '"b": 2' in source.read_text()
    assert (out / "sub" / "c.json").is_file()
