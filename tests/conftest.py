import os

import pytest
from hypothesis import settings

settings.register_profile("ci", derandomize=True, deadline=None, max_examples=200)
settings.register_profile("dev", deadline=None, max_examples=50)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "dev"))


@pytest.fixture
def refusing_folder(monkeypatch):
    """``refuse(folder, error)``: ``Path.mkdir`` in ``folder`` raises ``error``.

    A read-only or special file system (``/proc``) without needing one.
    """

    def refuse(folder, error):
        real_mkdir = type(folder).mkdir

        def mkdir(self, *args, **kwargs):
            if self.parent == folder:
                raise error
            return real_mkdir(self, *args, **kwargs)

        monkeypatch.setattr(type(folder), "mkdir", mkdir)

    return refuse
