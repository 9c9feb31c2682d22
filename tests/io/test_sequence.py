"""``ImageSequence.from_frame``: a sequence from a later frame on, nothing read."""

import numpy as np
import pytest
from numpy.testing import assert_array_equal

from modalmotion.errors import InputError
from modalmotion.io.sequence import ImageSequence

FRAMES = np.random.default_rng(0).random((6, 4, 3, 2))  # (T, X, Y, Z)


def _sequence(reads=None):
    def read(t):
        if reads is not None:
            reads.append(t)
        if t == 4:
            raise OSError("truncated")
        return FRAMES[t]

    return ImageSequence(
        path="clip.nii.gz",
        shape=(4, 3, 2),
        n_frames=6,
        affine=np.eye(4),
        frame_duration=0.5,
        _read=read,
        times=np.array([0.0, 0.5, 1.0, 1.6, 2.0, 2.5]),
    )


def test_a_view_from_frame_k_is_the_sequence_from_k_read_lazily():
    reads = []
    seq = _sequence(reads)
    view = seq.from_frame(2)
    assert reads == []  # nothing read
    assert (view.n_frames, view.first_frame) == (4, 2)
    np.testing.assert_allclose(view.times, [1.0, 1.6, 2.0, 2.5])
    assert_array_equal(view.frame(1), FRAMES[3])
    assert reads == [3]
    twice = view.from_frame(1)  # from a view: counted from the file
    assert twice.first_frame == 3
    assert_array_equal(twice.frame(0), FRAMES[3])
    assert seq.from_frame(0) is seq
    # a message names the file's frame number, not the view's
    with pytest.raises(InputError, match="frame 4 cannot be read"):
        view.frame(2)


@pytest.mark.parametrize("first", [-1, 6, 2.0, True, "2"])
def test_a_first_frame_outside_the_sequence_is_refused(first):
    with pytest.raises(InputError, match="first frame"):
        _sequence().from_frame(first)


def test_non_finite_voxels_are_refused_by_count_and_place_with_the_fix(tmp_path):
    """A volume or a frame with NaN / inf: how many, where the first is, the fix."""
    import nibabel as nib

    from modalmotion.io.images import load_volume, open_sequence

    volume = np.zeros((4, 5, 6))
    volume[2, 3, 4] = np.inf
    volume[3, 0, 1] = np.nan
    nib.save(nib.Nifti1Image(volume, np.eye(4)), tmp_path / "v.nii.gz")
    with pytest.raises(InputError) as err:
        load_volume(tmp_path / "v.nii.gz")
    said = str(err.value)
    assert "has NaN or infinite voxels (2 of 120; the first at voxel (2, 3, 4))" in said
    assert said.endswith("numpy.nan_to_num, for one)")
    frames = np.zeros((4, 5, 6, 3))
    frames[..., 1] = 1.0
    frames[1, 1, 1, 2] = np.nan
    nib.save(nib.Nifti1Image(frames, np.eye(4)), tmp_path / "s.nii.gz")
    seq = open_sequence(tmp_path / "s.nii.gz", frame_duration=0.1)
    seq.frame(1)  # the frames before it are read as they are
    with pytest.raises(InputError, match=r"frame 2 has NaN .* \(1 of 120; the first"):
        seq.frame(2)
