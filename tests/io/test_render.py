"""The z-buffer renderer: coverage, occlusion, shading; GIF and MP4 read back."""

import numpy as np
import pytest
from PIL import Image

from modalmotion.errors import InputError
from modalmotion.io.render import render_images, save_gif, save_mp4


def _sphere(n=40, r=10.0):
    th = np.linspace(0, np.pi, n)
    ps = np.linspace(0, 2 * np.pi, 2 * n, endpoint=False)
    t, p = np.meshgrid(th, ps, indexing="ij")
    x = np.stack(
        [r * np.sin(t) * np.cos(p), r * np.sin(t) * np.sin(p), r * np.cos(t)], -1
    )
    x = x.reshape(-1, 3)
    faces = []
    for i in range(n - 1):
        for j in range(2 * n):
            a, b = i * 2 * n + j, i * 2 * n + (j + 1) % (2 * n)
            c, d = a + 2 * n, b + 2 * n
            faces += [[a, c, b], [b, c, d]]
    return x, np.array(faces)


def _square(z, half=10.0):
    x = np.array(
        [[-half, -half, z], [half, -half, z], [half, half, z], [-half, half, z]]
    )
    return x, np.array([[0, 1, 2], [0, 2, 3]])


def test_a_sphere_covers_a_disc_and_is_lit_on_the_lights_side():
    x, f = _sphere()
    im = render_images(
        x[None], f, view=(0.0, 0.0), size=(160, 160), color=(1, 1, 1), margin=0.0
    )[0]
    surface = (im != 255).any(axis=2)
    assert surface.mean() == pytest.approx(np.pi / 4, rel=0.03)
    lum = im.astype(float).mean(axis=2)
    # lights are up and to the right of the camera: the upper right is brighter
    assert lum[30:60, 100:130].mean() > lum[100:130, 30:60].mean() + 20


def test_the_nearer_of_two_overlapping_squares_wins_every_pixel():
    near, fn = _square(5.0, half=6.0)
    far, ff = _square(-5.0)
    x = np.vstack([near, far])
    f = np.vstack([fn, ff + 4])
    colour = np.zeros((1, 8))
    colour[0, :4] = 1.0  # near: the vermilion end of the ramp; far: blue-grey
    im = render_images(x[None], f, view=(90.0, -90.0), size=(100, 100), color=colour)[0]
    centre = im[40:60, 40:60].reshape(-1, 3).astype(float)
    assert np.all(centre[:, 0] > centre[:, 2] + 40)  # red over blue: the near one
    corner = im[8:14, 8:14].reshape(-1, 3).astype(float)
    assert np.all(corner[:, 2] > corner[:, 0])  # the far square where the near is not
    again = render_images(x[None], f, view=(90.0, -90.0), size=(100, 100), color=colour)
    np.testing.assert_array_equal(again[0], im)


def test_gif_and_mp4_hold_the_frames(tmp_path):
    x, f = _sphere(20)
    frames = np.stack([x * s for s in (1.0, 1.1, 1.2, 1.1)])
    images = render_images(frames, f, size=(64, 48))
    assert images.shape == (4, 48, 64, 3)
    save_gif(tmp_path / "a.gif", images, fps=8)
    with Image.open(tmp_path / "a.gif") as gif:
        assert gif.n_frames == 4
        assert gif.size == (64, 48)
    save_mp4(tmp_path / "a.mp4", images, fps=8)
    import subprocess

    import imageio_ffmpeg

    raw = subprocess.run(
        [imageio_ffmpeg.get_ffmpeg_exe(), "-v", "error", "-i", str(tmp_path / "a.mp4"),
         "-f", "rawvideo", "-pix_fmt", "rgb24", "-"],
        capture_output=True, check=True,
    ).stdout  # fmt: skip
    back = np.frombuffer(raw, np.uint8).reshape(-1, 48, 64, 3)
    assert len(back) == 4
    assert back[0].shape == (48, 64, 3)
    assert np.abs(back[2].astype(int) - images[2]).mean() < 12  # lossy, close
    with pytest.raises(InputError, match="multiples of 16"):
        save_mp4(tmp_path / "b.mp4", images[:, :47], fps=8)
    with pytest.raises(InputError, match="finite"):
        render_images(np.full((1, 3, 3), np.nan), [[0, 1, 2]])
