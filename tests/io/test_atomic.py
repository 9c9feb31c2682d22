import pytest

from modalmotion import InputError
from modalmotion.io import atomic_path, save_json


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
