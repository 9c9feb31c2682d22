"""DICOM as users have it: multi-frame clips and cine series, through pydicom.

Read here (SimpleITK keeps reading single-phase series folders as volumes):

- **multi-frame files**: ultrasound clips (2D+time), enhanced MR / CT
  (per-frame functional groups: slices and phases) and 3D+time ultrasound
  (Enhanced US Volume: planes placed in its volume frame, phases by their
  temporal offsets; Philips QLAB's Cartesian export, the layout 3D Slicer's
  SlicerHeart reads); 3D ultrasound in other vendors' private fields (GE
  Kretz, a Philips Affinity volume) is refused by name, never read as its
  screenshot or as slices taken for frames;
- **cine series**: a folder of single-frame files, one per phase (2D+time)
  or per slice and phase (3D+time), grouped by position and trigger time.

Geometry. Images with a patient frame (``ImagePositionPatient``,
``ImageOrientationPatient``, ``PixelSpacing``) get the usual affine, LPS+
converted to RAS+ as everywhere in modalmotion. An ultrasound image has no
patient frame: a 3D ultrasound volume's planes are placed in its volume
frame (``ImagePositionVolume``, ``ImageOrientationVolume``: mm from the
transducer, converted as if they were LPS+, so that a file that gives both
frames reads the same), and a 2D clip's pixel size comes from
``SequenceOfUltrasoundRegions`` (``PhysicalDeltaX`` / ``Y`` in cm) and the
world is the image plane scaled to mm, ``x = column * dx``, ``y = row * dy``
(down the image), ``z = 0``, so pixel ``(row, column)`` is voxel
``(column, row, 0)``. A file with neither calibration is refused unless
``pixel_size`` is given.

Pixels. Colour (RGB, YBR) is converted to luminance (ITU-R BT.601 weights);
frames that are exact copies of the one before (scanners repeat frames when
the acquisition is slower than the display rate) are dropped, keeping the
others' own times, so a repeated frame never reads as a heart standing
still. In ultrasound the sector (the region's fan of real data) becomes the
sequence's ``valid`` mask: image statistics and forces ignore everything
outside it (black background, burned-in text and icons).

Frames are decoded one at a time (:meth:`ImageSequence.frame`), so a long
clip is never held whole.
"""

from __future__ import annotations

import hashlib
import math
import os
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from modalmotion._typing import FloatArray
from modalmotion.errors import InputError
from modalmotion.io.sequence import ImageSequence

__all__ = [
    "is_dicom_file",
    "luminance",
    "open_dicom_sequence",
]

_LPS_TO_RAS = np.diag([-1.0, -1.0, 1.0, 1.0])
_LUMA = np.array([0.299, 0.587, 0.114])
_CM = 3  # PhysicalUnits: 3 = cm
_ULTRASOUND = "1.2.840.10008.5.1.4.1.1.3.1"
_MAX_FRAME_VOXELS = 2**30  # 8 GiB of float64 a frame: beyond, a damaged header
_SEGMENTATION = "1.2.840.10008.5.1.4.1.1.66.4"
_SPATIAL_STEPS = frozenset(
    {"GridFrameOffsetVector", "SliceVector", "SliceLocationVector", "AngularViewVector"}
)
"""``FrameIncrementPointer`` targets that step the frames through space (an RT
dose grid, nuclear-medicine slices or views): frames of a volume, not times."""


def _pydicom() -> Any:
    try:
        import pydicom
    except ImportError:  # pragma: no cover - a dependency
        raise InputError("reading DICOM needs pydicom: pip install pydicom") from None
    return pydicom


def is_dicom_file(path: str | os.PathLike[str]) -> bool:
    """Whether ``path`` is a DICOM Part 10 file (the ``DICM`` marker at byte 128)."""
    p = Path(path)
    try:
        with p.open("rb") as f:
            f.seek(128)
            return f.read(4) == b"DICM"
    except OSError:
        return False


def luminance(pixels: Any) -> FloatArray:
    """Luminance of ``(..., 3)`` RGB pixels (BT.601: 0.299 R + 0.587 G + 0.114 B)."""
    return np.asarray(np.asarray(pixels, dtype=np.float64) @ _LUMA)


def _read(path: Path, *, stop_before_pixels: bool = False) -> Any:
    pydicom = _pydicom()
    try:
        return pydicom.dcmread(str(path), stop_before_pixels=stop_before_pixels)
    except Exception as exc:  # pydicom raises many unrelated types here
        raise InputError(
            f"DICOM file {str(path)!r} cannot be read ({type(exc).__name__}: {exc}); "
            "it may be truncated or not DICOM"
        ) from None


def _ultrasound_calibration(
    ds: Any, path: Path, *, trust_region: bool = True
) -> tuple[tuple[float, float], Any] | None:
    """``((dx, dy) mm, region)`` of the largest 2D tissue region, or None.

    A region is a box of the frame's pixels (``RegionLocation``), so its
    physical deltas hold only for frames of the size it was written for. A
    region reaching past the frames (a clip resized after the scanner
    calibrated it: pydicom's ``examples_ybr_color.dcm`` is the real clip
    halved, its region left at 84-595 x 31-414 for 320 x 240 frames, so its
    0.51 mm would be 1.02) is refused, unless ``trust_region`` is False (an
    explicit ``--pixel-size``), where None is returned.
    """
    cols, rows = int(ds.get("Columns", 0) or 0), int(ds.get("Rows", 0) or 0)
    best = None
    outside = None
    for region in ds.get("SequenceOfUltrasoundRegions", []):
        if int(region.get("RegionSpatialFormat", 0)) != 1:  # 1: 2D
            continue
        units = (
            int(region.get("PhysicalUnitsXDirection", 0)),
            int(region.get("PhysicalUnitsYDirection", 0)),
        )
        dx = float(region.get("PhysicalDeltaX", 0.0))
        dy = float(region.get("PhysicalDeltaY", 0.0))
        if units != (_CM, _CM) or not (dx > 0 and dy > 0):
            continue
        box = [
            int(region.get(k, 0))
            for k in (
                "RegionLocationMinX0",
                "RegionLocationMinY0",
                "RegionLocationMaxX1",
                "RegionLocationMaxY1",
            )
        ]
        # a region ending one past the last pixel (800 for 800 columns) is
        # a common writer's off-by-one (pydicom's OBXXXX1A_2frame.dcm): kept,
        # cut to the frame
        stored, box = box, [*box[:2], min(box[2], cols - 1), min(box[3], rows - 1)]
        if not (0 <= box[0] <= box[2] <= stored[2] <= cols) or not (
            0 <= box[1] <= box[3] <= stored[3] <= rows
        ):
            outside = stored
            continue
        area = (box[2] - box[0]) * (box[3] - box[1])
        if best is None or area > best[0]:
            best = (area, (10.0 * abs(dx), 10.0 * abs(dy)), box)
    if best is None and outside is not None and trust_region:
        x0, y0, x1, y1 = outside
        raise InputError(
            f"DICOM file {str(path)!r}: its ultrasound region (pixels {x0}-{x1} x "
            f"{y0}-{y1}) does not fit its {cols} x {rows} frames, so its pixel size "
            "is not theirs (resized after calibration?); give --pixel-size MM if "
            "you know it"
        )
    return None if best is None else (best[1], best[2])


def _check_frame_size(path: Path, shape: tuple[int, ...]) -> None:
    """Refuse, before any frame is decoded, frames a damaged header makes huge."""
    voxels = math.prod(int(d) for d in shape)  # Python ints: no overflow
    if voxels > _MAX_FRAME_VOXELS:
        raise InputError(
            f"DICOM {str(path)!r} claims frames of {shape} voxels "
            f"({voxels:.3g}, over {_MAX_FRAME_VOXELS:.3g}); the header is damaged"
        )


def _check_steps_in_time(ds: Any, path: Path) -> None:
    """Refuse a multi-frame file whose frames step through space, not time."""
    from pydicom.datadict import keyword_for_tag

    pointer = ds.get("FrameIncrementPointer")
    if pointer is None:
        return
    tags = pointer if isinstance(pointer, (list, tuple)) else [pointer]
    try:
        names = {keyword_for_tag(t) for t in tags}
    except Exception:  # a damaged pointer says nothing either way
        return
    spatial = sorted(names & _SPATIAL_STEPS)
    if spatial and not names & {"FrameTime", "FrameTimeVector", "TimeSlotVector"}:
        raise InputError(
            f"DICOM file {str(path)!r} holds one volume: its frames step along "
            f"{spatial[0]} (FrameIncrementPointer), not time; open it with "
            "load_volume, or give a series with two or more phases"
        )


def _frame_times(
    ds: Any, path: Path, n: int, frame_duration: float | None
) -> FloatArray:
    """Seconds at each frame: ``FrameTimeVector``, ``FrameTime``, or the given step."""
    if frame_duration is not None:
        return np.arange(n, dtype=np.float64) * float(frame_duration)
    vector = ds.get("FrameTimeVector")
    if vector is not None and len(vector) == n:
        steps = np.asarray([float(v) for v in vector]) / 1e3
        steps[0] = 0.0  # the first entry is the time since the start, 0
        if np.all(np.isfinite(steps)) and np.all(steps[1:] > 0):
            return np.asarray(np.cumsum(steps), dtype=np.float64)
    frame_time = ds.get("FrameTime")
    if frame_time is not None and float(frame_time) > 0:
        return np.arange(n, dtype=np.float64) * (float(frame_time) / 1e3)
    rate = ds.get("CineRate") or ds.get("RecommendedDisplayFrameRate")
    if rate is not None and float(rate) > 0:
        return np.arange(n, dtype=np.float64) / float(rate)
    found = [
        f"{name} {value}"
        for name, value in (
            ("FrameTimeVector of", None if vector is None else f"{len(vector)} values"),
            ("FrameTime", None if frame_time is None else f"{frame_time} ms"),
            ("CineRate", rate),
        )
        if value is not None
    ]
    what = (
        "unusable frame times ("
        + ", ".join(found)
        + f" for {n} frames: steps must be positive, one a frame)"
        if found
        else "no frame times (no FrameTime, FrameTimeVector or CineRate)"
    )
    raise InputError(
        f"DICOM file {str(path)!r} has {what}; give --frame-duration SECONDS"
    )


def _frame_digests(ds: Any, n: int) -> list[bytes]:
    """A digest of each frame's stored bytes (compressed or native)."""
    if ds.file_meta.TransferSyntaxUID.is_encapsulated:
        from pydicom.encaps import generate_frames

        frames = generate_frames(ds.PixelData, number_of_frames=n)
        return [hashlib.sha1(f).digest() for f in frames]
    raw = memoryview(ds.PixelData)
    size = len(raw) // n
    return [hashlib.sha1(raw[i * size : (i + 1) * size]).digest() for i in range(n)]


_FULL_RANGE_YBR = ("YBR_FULL", "YBR_FULL_422", "YBR_ICT")
"""Photometric interpretations whose first sample is BT.601 luminance."""


def _decoder(ds: Any, path: Path) -> Callable[[int], FloatArray]:
    """Frame ``i`` of a multi-frame dataset as float64 luminance ``(rows, cols)``."""
    from pydicom.pixels import pixel_array  # type: ignore[attr-defined]

    samples = int(ds.get("SamplesPerPixel", 1))
    slope = float(ds.get("RescaleSlope", 1.0))
    intercept = float(ds.get("RescaleIntercept", 0.0))
    photometric = str(ds.get("PhotometricInterpretation", ""))
    invert = photometric == "MONOCHROME1"
    # full-range YCbCr (JPEG's own colour space) carries the BT.601 luminance
    # as Y: decoded as stored, with no trip through RGB (half the time, and no
    # clipping of saturated colours)
    as_luma = samples == 3 and photometric in _FULL_RANGE_YBR
    palette = samples == 1 and photometric == "PALETTE COLOR"
    syntax = getattr(getattr(ds, "file_meta", None), "TransferSyntaxUID", None)
    compressed = bool(getattr(syntax, "is_compressed", True))  # unknown: say so

    def decode(i: int) -> FloatArray:
        try:
            arr = pixel_array(ds, index=i, as_rgb=not as_luma)
        except Exception as exc:  # decoders raise many unrelated types
            raise InputError(
                f"DICOM file {str(path)!r}: frame {i} cannot be decoded "
                f"({type(exc).__name__}: {exc})"
                + (
                    "; compressed DICOM needs pylibjpeg and pylibjpeg-libjpeg "
                    "(installed with modalmotion)"
                    if compressed
                    else ""
                )
            ) from None
        if palette:  # indices into a colour table: its colours' luminance
            from pydicom.pixels import apply_color_lut  # type: ignore[attr-defined]

            out = luminance(apply_color_lut(arr, ds))
        elif as_luma:
            out = np.asarray(arr[..., 0], dtype=np.float64)
        elif samples == 3:
            out = luminance(arr)
        else:
            out = np.asarray(arr, dtype=np.float64)
        if invert:
            out = out.max() - out
        return np.asarray(out * slope + intercept)

    return decode


def _sector_mask(
    frames: Sequence[FloatArray], box: Sequence[int] | None
) -> np.ndarray[Any, np.dtype[np.bool_]]:
    """The ultrasound fan: where some frame has signal, inside the region box.

    The largest connected component of the frames' maximum above 5 % of its
    99th percentile, holes filled, then its convex hull (a sector is convex),
    so burned-in text outside the fan is left out.
    """
    import scipy.ndimage as ndi
    from skimage.morphology import convex_hull_image

    peak = np.max(np.stack(frames), axis=0)
    inside = np.zeros(peak.shape, bool)
    if box is None:
        inside[:] = True
    else:
        x0, y0, x1, y1 = box
        inside[max(y0, 0) : y1 + 1, max(x0, 0) : x1 + 1] = True
    level = 0.05 * float(np.percentile(peak[inside], 99)) if inside.any() else 0.0
    signal = ndi.binary_opening(peak > level, iterations=1)  # specks of noise out
    labels, count = ndi.label(signal & inside)
    if count == 0:
        return inside
    sizes = np.bincount(labels.ravel())[1:]
    fan = ndi.binary_fill_holes(labels == 1 + int(np.argmax(sizes)))
    return np.asarray(convex_hull_image(fan) & inside)  # type: ignore[no-untyped-call]


_PHILIPS_CARTESIAN = "1.2.840.113543.6.6.1.3.10002"
"""The SOP class of Philips QLAB's "Cartesian DICOM" export of 3D+time echo."""


def _private_number(ds: Any, tag: tuple[int, int], path: Path, what: str) -> float:
    """A private element's number (as written, or raw bytes under implicit VR)."""
    element = ds.get(tag)
    value = None if element is None else element.value
    if isinstance(value, bytes):  # no dictionary entry: little-endian bytes
        kinds = {2: "<u2", 4: "<u4" if "slices" in what else "<f4", 8: "<f8"}
        kind = kinds.get(len(value))
        value = None if kind is None else np.frombuffer(value, kind)[0]
    try:
        number = float(value)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        number = math.nan
    if not (math.isfinite(number) and number > 0):
        raise InputError(
            f"DICOM file {str(path)!r} is a Philips 3D ultrasound export whose "
            f"{what} ({tag[0]:04X},{tag[1]:04X}) is {value!r}; the file is damaged"
        )
    return number


def _open_philips_cartesian(
    ds: Any, path: Path, frame_duration: float | None
) -> ImageSequence:
    """Philips QLAB's Cartesian export of 3D+time echo (not quite DICOM).

    The layout 3D Slicer's SlicerHeart reads: ``NumberOfFrames`` volumes of
    ``(3001,1001)`` slices of ``Rows x Columns`` unsigned bytes in its
    ``PixelData``, frame by frame and slice by slice; the pixel size
    ``PhysicalDeltaX`` / ``Y`` and the slice step ``(3001,1003)`` in cm, the
    frames ``FrameTime`` apart. Voxel ``(column, row, slice)`` lies at
    ``(column dx, row dy, slice dz)`` mm (the ultrasound world of a 2D clip,
    with depth slices), as Slicer places it. Frames are read from the file
    one at a time (a memory map), never held whole.
    """
    n = int(ds.get("NumberOfFrames", 1) or 1)
    cols, rows = int(ds.get("Columns", 0) or 0), int(ds.get("Rows", 0) or 0)
    slices = int(_private_number(ds, (0x3001, 0x1001), path, "number of slices"))
    dz = 10.0 * _private_number(ds, (0x3001, 0x1003), path, "slice step (cm)")
    deltas = [ds.get(k) for k in ("PhysicalDeltaX", "PhysicalDeltaY")]
    if any(d is None or not float(d) > 0 for d in deltas) or min(cols, rows) < 1:
        raise InputError(
            f"DICOM file {str(path)!r} is a Philips 3D ultrasound export without "
            f"its pixel size (PhysicalDeltaX / Y: {deltas}) or frame size "
            f"({cols} x {rows}); the file is damaged"
        )
    dx, dy = (10.0 * float(d) for d in deltas)
    _check_frame_size(path, (cols, rows, slices))
    if int(ds.get("BitsAllocated", 8)) != 8 or int(ds.get("SamplesPerPixel", 1)) != 1:
        raise InputError(
            f"DICOM file {str(path)!r} is a Philips 3D ultrasound export of "
            f"{ds.get('BitsAllocated')} bits x {ds.get('SamplesPerPixel')} samples; "
            "only 8-bit grey volumes are read (export it again, or as NIfTI)"
        )
    need = n * slices * rows * cols
    size = path.stat().st_size  # a memory map needs the bytes it maps
    # the volumes are the PixelData element's bytes, as stored (memory-mapped
    # where they lie: SlicerHeart reads them as the file's last bytes)
    deferred = _pydicom().dcmread(str(path), defer_size=1024)
    raw = deferred.get_item(0x7FE00010, keep_deferred=True)  # where, not what
    length = int(getattr(raw, "length", 0) or 0)
    length = 0 if length == 0xFFFFFFFF else length
    start = int(getattr(raw, "value_tell", 0) or 0)
    if length != need or start + need > size:
        raise InputError(
            f"DICOM file {str(path)!r} is a Philips 3D ultrasound export of {n} "
            f"volumes of {cols} x {rows} x {slices} voxels ({need} bytes) in "
            f"{length} bytes of PixelData; the file is truncated or damaged"
        )
    volumes = np.memmap(
        path, np.uint8, mode="r", offset=start, shape=(n, slices, rows, cols)
    )
    times = _frame_times(ds, path, n, frame_duration)
    step = float(np.median(np.diff(times))) if n > 1 else 1.0
    return ImageSequence(
        path=path,
        shape=(cols, rows, slices),
        n_frames=n,
        affine=np.diag([dx, dy, dz, 1.0]),
        frame_duration=step,
        _read=lambda t: np.asarray(volumes[t], dtype=np.float64).transpose(2, 1, 0),
        times=times,
        info={
            "format": "DICOM Philips 3D ultrasound (QLAB Cartesian export)",
            "modality": str(ds.get("Modality", "US")),
            "pixel_size_mm": [dx, dy, dz],
            "calibration": "PhysicalDeltaX / Y and (3001,1003)",
            "frames_in_file": n,
        },
    )


def _refuse_private_volumes(ds: Any, path: Path) -> None:
    """Refuse 3D ultrasound held in a vendor's private fields, by name.

    Read as they stand, their standard pixels are a screenshot, or a
    volume's slices taken for time frames.
    """
    creator = ds.get((0x7FE1, 0x0011))
    if creator is not None and str(creator.value).strip() == "KRETZ_US":
        raise InputError(
            f"DICOM file {str(path)!r} holds a GE Kretz 3D ultrasound volume in "
            "private fields, which modalmotion cannot decode; export it as NIfTI "
            "or NRRD (3D Slicer's SlicerHeart reads it)"
        )
    try:
        block = ds.private_block(0x200D, "Philips US Imaging DD 036")
    except KeyError:
        return
    if 0x03 in block:  # its voxel size: one volume, slices stored as frames
        raise InputError(
            f"DICOM file {str(path)!r} holds one Philips 3D ultrasound volume (its "
            "slices stored as frames, its voxel size in private fields): not a "
            "sequence in time; export the 3D+time loop (QLAB's Cartesian DICOM, "
            "NIfTI or NRRD)"
        )


def _open_multiframe(
    path: Path, pixel_size: float | None, frame_duration: float | None
) -> Any:
    head = _read(path, stop_before_pixels=True)  # (its pixels are not DICOM's)
    if str(head.get("SOPClassUID", "")) == _PHILIPS_CARTESIAN:
        return _open_philips_cartesian(head, path, frame_duration)
    ds = _read(path)
    _refuse_private_volumes(ds, path)
    if "PixelData" not in ds:
        raise InputError(f"DICOM file {str(path)!r} holds no image (no PixelData)")
    n = int(ds.get("NumberOfFrames", 1) or 1)
    if str(ds.get("Modality", "")) == "SEG" or str(ds.SOPClassUID) == _SEGMENTATION:
        raise InputError(
            f"DICOM file {str(path)!r} is a segmentation (labels, not an image); "
            "track the images it was drawn on, with the label as --mask (NIfTI)"
        )
    _check_steps_in_time(ds, path)
    if "PerFrameFunctionalGroupsSequence" in ds:
        return _open_enhanced(ds, path, n, frame_duration)
    if n < 2:
        raise InputError(
            f"DICOM file {str(path)!r} has one frame; a sequence needs two or more "
            "(a multi-frame clip, or a folder of cine frames)"
        )
    calibration = (
        None
        if "PixelSpacing" in ds
        else _ultrasound_calibration(ds, path, trust_region=pixel_size is None)
    )
    box = None
    if "PixelSpacing" in ds:
        row, col = (float(v) for v in ds.PixelSpacing)
        spacing, source = (col, row), "PixelSpacing"
    elif calibration is not None:
        spacing, box = calibration
        source = "SequenceOfUltrasoundRegions"
    elif pixel_size is not None:
        spacing, source = (float(pixel_size), float(pixel_size)), "--pixel-size"
    else:
        raise InputError(
            f"DICOM file {str(path)!r} has no pixel calibration (no PixelSpacing, "
            "no ultrasound region in cm); give --pixel-size MM if you know it"
        )
    if not all(np.isfinite(s) and s > 0 for s in spacing):
        raise InputError(
            f"DICOM file {str(path)!r} has pixel size {spacing}; it must be positive"
        )
    cols, rows = int(ds.Columns), int(ds.Rows)
    _check_frame_size(path, (cols, rows, 1))
    times = _frame_times(ds, path, n, frame_duration)
    digests = _frame_digests(ds, n)
    keep = [0] + [i for i in range(1, n) if digests[i] != digests[i - 1]]
    decode = _decoder(ds, path)
    affine = np.diag([spacing[0], spacing[1], 1.0, 1.0])
    valid = None
    if str(ds.get("Modality", "")) == "US" or str(ds.SOPClassUID) == _ULTRASOUND:
        sample = [
            decode(keep[i]) for i in np.linspace(0, len(keep) - 1, 12).astype(int)
        ]
        valid = _sector_mask(sample, box).T[:, :, None]
    frame_times = times[keep]
    step = float(np.median(np.diff(frame_times))) if len(keep) > 1 else 1.0
    return ImageSequence(
        path=path,
        shape=(cols, rows, 1),
        n_frames=len(keep),
        affine=affine,
        frame_duration=step,
        _read=lambda t: decode(keep[t]).T[:, :, None],
        times=frame_times,
        valid=valid,
        info={
            "format": "DICOM multi-frame",
            "modality": str(ds.get("Modality", "")),
            "pixel_size_mm": [float(s) for s in spacing],
            "calibration": source,
            "frames_in_file": n,
            "duplicate_frames_dropped": [i for i in range(n) if i not in set(keep)],
        },
    )


def _geometry(
    orientation: Any, spacing: Any, positions: FloatArray
) -> tuple[FloatArray, Any]:
    """RAS affine of slices at ``positions (Z, 3)`` (LPS, sorted), and the order."""
    o = np.asarray([float(v) for v in orientation]).reshape(2, 3)
    normal = np.cross(o[0], o[1])
    depth = positions @ normal
    order = np.argsort(depth, kind="stable")
    row, col = (float(v) for v in spacing)
    lps = np.eye(4)
    lps[:3, 0] = o[0] * col  # along a row: increasing column index
    lps[:3, 1] = o[1] * row  # down a column: increasing row index
    sorted_pos = positions[order]
    if len(order) > 1:
        steps = np.diff(depth[order])
        if np.any(steps <= 1e-6 * max(1.0, float(np.abs(steps).max()))):
            raise InputError(
                "the DICOM slices have repeated positions within one phase; give one "
                "series (one stack per phase)"
            )
        if np.ptp(steps) > 1e-3 * float(np.mean(steps)) + 1e-4:
            raise InputError(
                "the DICOM slices are unevenly spaced (steps "
                f"{np.round(steps, 3).tolist()} mm); resample them to a regular grid"
            )
        lps[:3, 2] = (sorted_pos[-1] - sorted_pos[0]) / (len(order) - 1)
    else:
        lps[:3, 2] = normal
    lps[:3, 3] = sorted_pos[0]
    return _LPS_TO_RAS @ lps, order


def _phases(
    keys: list[tuple[float, tuple[float, float, float]]],
) -> tuple[list[float], list[tuple[float, float, float]]]:
    """Distinct times and positions of (time, position) keys, each complete."""
    times = sorted({k[0] for k in keys})
    positions = sorted({k[1] for k in keys})
    if len(keys) != len(times) * len(positions) or len(set(keys)) != len(keys):
        raise InputError(
            f"the DICOM frames are not a full grid of {len(positions)} positions x "
            f"{len(times)} times ({len(keys)} frames, some missing or repeated)"
        )
    return times, positions


def _build(
    path: Path,
    keys: list[tuple[float, tuple[float, float, float]]],
    timed: bool,
    orientation: Any,
    spacing: Any,
    shape: tuple[int, int],
    decode: Callable[[int], FloatArray],
    info: dict[str, Any],
    frame_duration: float | None,
    exact: dict[tuple[float, float, float], Any],
) -> Any:
    """The sequence of a grid of frames keyed by (time, rounded position).

    The times are seconds where ``timed``, else the phases' ranks (then
    ``frame_duration`` is needed). ``exact`` maps a rounded position to the
    position as stored (mm, LPS).
    """
    times, positions = _phases(keys)
    if len(times) < 2:
        raise InputError(
            f"DICOM {str(path)!r} has one phase; a sequence needs two or more "
            "(read a single volume with load_volume)"
        )
    if not timed and frame_duration is None:
        raise InputError(
            f"DICOM {str(path)!r} has {len(times)} phases but no times (no trigger "
            "delay, trigger time or frame date-time); give --frame-duration SECONDS"
        )
    stored = np.asarray([[float(v) for v in exact[p]] for p in positions])
    affine, order = _geometry(orientation, spacing, stored)
    index = {k: i for i, k in enumerate(keys)}
    slices = [positions[i] for i in order]
    rows, cols = shape
    _check_frame_size(path, (cols, rows, len(slices)))

    def read(t: int) -> FloatArray:
        out = np.empty((cols, rows, len(slices)))
        for z, pos in enumerate(slices):
            out[:, :, z] = decode(index[(times[t], pos)]).T
        return out

    stamps: FloatArray = np.asarray(times, dtype=np.float64) - times[0]
    if frame_duration is not None:
        stamps = np.arange(len(times), dtype=np.float64) * float(frame_duration)
    return ImageSequence(
        path=path,
        shape=(cols, rows, len(slices)),
        n_frames=len(times),
        affine=affine,
        frame_duration=float(np.median(np.diff(stamps))),
        _read=read,
        times=stamps,
        info=info | {"slices": len(slices), "phases": len(times)},
    )


def _position_key(position: Any) -> tuple[float, float, float]:
    """A slice position rounded to 1 um, for grouping frames of one slice."""
    x, y, z = (round(float(v), 3) for v in position)
    return (x, y, z)


def _frame_time(group: Any) -> tuple[float | None, float | None, float | None]:
    """A frame's trigger delay (s), date-time (s) and temporal index, where given.

    The delay is the cardiac trigger delay, else (a 3D ultrasound volume)
    the frame's temporal position offset.

    The index (``TemporalPositionIndex``) orders phases but is no time; the
    date-time (``FrameReferenceDateTime``, else ``FrameAcquisitionDateTime``)
    is when the frame itself was taken (slices of one phase differ by their
    acquisition).
    """
    sync = group.get("CardiacSynchronizationSequence")
    delay = None
    if sync and "NominalCardiacTriggerDelayTime" in sync[0]:
        delay = float(sync[0].NominalCardiacTriggerDelayTime) / 1e3
    content = group.get("FrameContentSequence")
    item = content[0] if content else {}
    taken = None
    for key in ("FrameReferenceDateTime", "FrameAcquisitionDateTime"):
        if key in item:
            from pydicom.valuerep import DT

            taken = DT(str(item.get(key))).timestamp()
            break
    if delay is None:  # Enhanced US Volume: seconds from the first frame
        temporal = group.get("TemporalPositionSequence")
        if temporal and "TemporalPositionTimeOffset" in temporal[0]:
            delay = float(temporal[0].TemporalPositionTimeOffset)
    index = item.get("TemporalPositionIndex")
    return delay, taken, None if index is None else float(index)


def _enhanced_keys(
    times: Sequence[tuple[float | None, float | None, float | None]],
    where: Sequence[tuple[float, float, float]],
) -> tuple[list[tuple[float, tuple[float, float, float]]], bool]:
    """(time, position) keys of enhanced frames, and whether the times are seconds.

    By trigger delay where every frame has one; else by temporal index, each
    phase timed by its first frame's date-time where every frame has one;
    else by date-time where the frames of each phase share it; else the
    phases' order alone (:func:`_phase_keys`).
    """
    delay, taken, index = (list(column) for column in zip(*times, strict=True))
    if all(t is not None for t in delay):
        return _phase_keys(delay, index, where)
    if all(i is not None for i in index) and all(t is not None for t in taken):
        start: dict[float, float] = {}
        for i, t in zip(index, taken, strict=True):
            start[i] = min(t, start.get(i, math.inf))
        return _phase_keys([start[i] for i in index], index, where)
    if all(t is not None for t in taken):
        keys, timed = _phase_keys(taken, index, where)
        full = (
            len(set(keys)) == len(keys) == len({k[0] for k in keys}) * len(set(where))
        )
        if full:  # each phase's slices share their date-time
            return keys, timed
    return _phase_keys([None] * len(where), index, where)


def _phase_keys(
    stamps: Sequence[float | None],
    order: Sequence[float | None],
    where: Sequence[tuple[float, float, float]],
) -> tuple[list[tuple[float, tuple[float, float, float]]], bool]:
    """(time, position) keys of frames, and whether the times are seconds.

    ``stamps`` are the frames' seconds where known, ``order`` what orders
    them otherwise (a temporal index, an instance number). Seconds where
    every frame has them; else each frame's rank among the frames at its
    position (by ``order`` where every frame has one, else as stored): the
    phases' order without their times.
    """
    if all(t is not None for t in stamps):
        keys = [(round(float(t), 6), w) for t, w in zip(stamps, where, strict=True)]  # type: ignore[arg-type]
        return keys, True
    ordered = all(o is not None for o in order)
    at: dict[tuple[float, float, float], list[int]] = {}
    for i, w in enumerate(where):
        at.setdefault(w, []).append(i)
    phase = [0.0] * len(where)
    for frames in at.values():
        frames.sort(key=lambda i: (float(order[i]) if ordered else 0.0, i))  # type: ignore[arg-type]
        for k, i in enumerate(frames):
            phase[i] = float(k)
    return [(phase[i], w) for i, w in enumerate(where)], False


_VOLUME_FRAME = {
    ("PlanePositionSequence", "ImagePositionPatient"): [
        ("PlanePositionVolumeSequence", "ImagePositionVolume")
    ],
    ("PlaneOrientationSequence", "ImageOrientationPatient"): [
        ("PlaneOrientationVolumeSequence", "ImageOrientationVolume")
    ],
}
"""Where an Enhanced US Volume without a patient frame places its planes."""


def _open_enhanced(ds: Any, path: Path, n: int, frame_duration: float | None) -> Any:
    """Enhanced MR / CT / US volume: frames keyed by plane position and time.

    Planes placed in the patient frame, else (an Enhanced US Volume without
    one) in the volume frame.
    """
    shared = ds.get("SharedFunctionalGroupsSequence", [None])[0]

    def attr(group: Any, seq: str, key: str) -> Any:
        places = [(seq, key), *_VOLUME_FRAME.get((seq, key), [])]
        for s, k in places:
            for g in (group, shared):
                items = g.get(s) if g is not None else None
                if items and k in items[0]:
                    return items[0].get(k)
        named = " nor ".join(f"{s} > {k}" for s, k in places)
        raise InputError(
            f"DICOM file {str(path)!r} has no {named}; it cannot be placed in space"
        )

    groups = ds.PerFrameFunctionalGroupsSequence
    if len(groups) != n:
        raise InputError(
            f"DICOM file {str(path)!r} has {len(groups)} frame descriptions for "
            f"{n} frames"
        )
    orientation = attr(groups[0], "PlaneOrientationSequence", "ImageOrientationPatient")
    spacing = attr(groups[0], "PixelMeasuresSequence", "PixelSpacing")
    exact = {}
    where = []
    for g in groups:
        pos = attr(g, "PlanePositionSequence", "ImagePositionPatient")
        where.append(_position_key(pos))
        exact[where[-1]] = pos
    keys, timed = _enhanced_keys([_frame_time(g) for g in groups], where)
    return _build(
        path,
        keys,
        timed,
        orientation,
        spacing,
        (int(ds.Rows), int(ds.Columns)),
        _decoder(ds, path),
        {"format": "DICOM enhanced multi-frame", "modality": str(ds.get("Modality"))},
        frame_duration,
        exact,
    )


def _one_series(folder: Path, headers: Sequence[Any]) -> None:
    """Refuse a folder whose files belong to several series, naming them."""
    series: dict[str, list[Any]] = {}
    for h in headers:
        series.setdefault(str(h.get("SeriesInstanceUID", "")), []).append(h)
    if len(series) < 2:
        return
    listed = sorted(series.values(), key=len, reverse=True)
    names = ", ".join(
        f"{str(group[0].get('SeriesDescription', '') or 'no description')!r} "
        f"({len(group)} file{'' if len(group) == 1 else 's'}, series "
        f"{group[0].get('SeriesNumber', '?')})"
        for group in listed[:4]
    )
    more = f" and {len(listed) - 4} more" if len(listed) > 4 else ""
    raise InputError(
        f"folder {str(folder)!r} holds {len(series)} DICOM series: {names}{more}; "
        "give a folder of one series (a cine: one file per slice and phase)"
    )


def _open_cine_folder(folder: Path, frame_duration: float | None) -> Any:
    """A folder of single-frame files: one per phase, or per slice and phase."""
    files = sorted(
        f
        for f in folder.iterdir()
        if f.is_file() and not f.name.startswith(".") and is_dicom_file(f)
    )
    if not files:
        raise InputError(f"folder {str(folder)!r} holds no DICOM Part 10 files")
    headers = [_read(f, stop_before_pixels=True) for f in files]
    # the images alone: a DICOMDIR, a report, a presentation state or a key
    # object beside them in an export has no pixels (nor rows and columns)
    images = [(f, h) for f, h in zip(files, headers, strict=True) if "Rows" in h]
    if not images:
        raise InputError(
            f"folder {str(folder)!r} holds {len(files)} DICOM file"
            f"{'' if len(files) == 1 else 's'} but no image (a DICOMDIR or reports "
            "alone); give the folder of the series' images"
        )
    files, headers = [f for f, _ in images], [h for _, h in images]
    _one_series(folder, headers)
    exact = {}
    where, stamps, order = [], [], []
    for f, h in zip(files, headers, strict=True):
        missing = [
            k
            for k in ("ImagePositionPatient", "ImageOrientationPatient", "PixelSpacing")
            if k not in h
        ]
        if missing:
            raise InputError(
                f"DICOM file {str(f)!r} lacks {', '.join(missing)}; it cannot be "
                "placed in space"
            )
        when, number = h.get("TriggerTime"), h.get("InstanceNumber")
        stamps.append(float(when) / 1e3 if when is not None else None)
        order.append(float(number) if number is not None else None)
        where.append(_position_key(h.ImagePositionPatient))
        exact[where[-1]] = h.ImagePositionPatient
    keys, timed = _phase_keys(stamps, order, where)
    first = headers[0]
    for f, h in zip(files, headers, strict=True):
        if (int(h.Rows), int(h.Columns)) != (int(first.Rows), int(first.Columns)):
            raise InputError(
                f"DICOM file {str(f)!r} is {h.Rows}x{h.Columns}, not "
                f"{first.Rows}x{first.Columns} as {str(files[0])!r}"
            )

    def decode(i: int) -> FloatArray:
        ds = _read(files[i])
        return _decoder(ds, files[i])(0)

    return _build(
        folder,
        keys,
        timed,
        first.ImageOrientationPatient,
        first.PixelSpacing,
        (int(first.Rows), int(first.Columns)),
        decode,
        {
            "format": "DICOM cine series",
            "modality": str(first.get("Modality", "")),
            "files": len(files),
        },
        frame_duration,
        exact,
    )


def open_dicom_sequence(
    source: str | os.PathLike[str],
    *,
    pixel_size: float | None = None,
    frame_duration: float | None = None,
) -> Any:
    """Open a DICOM clip or cine series as an image sequence.

    Parameters
    ----------
    source : path
        A multi-frame DICOM file (ultrasound clips, 3D+time ultrasound as an
        Enhanced US Volume or Philips QLAB's Cartesian export, enhanced MR /
        CT), or a folder of single-frame DICOM files holding two or more
        trigger times.
    pixel_size : float, optional
        mm per pixel, used only when the file has no calibration.
    frame_duration : float, optional
        Seconds between frames, overriding the file's frame times.

    Returns
    -------
    ImageSequence
        Frames ``(X, Y, Z)`` float64 (``Z = 1`` for 2D clips), with
        ``times`` (s), ``valid`` (the ultrasound sector) and ``info`` (what
        was read: calibration source, dropped duplicates).
    """
    path = Path(source)
    if not path.exists():
        raise InputError(f"DICOM {str(path)!r} does not exist")
    try:
        if path.is_dir():
            seq = _open_cine_folder(path, frame_duration)
        else:
            seq = _open_multiframe(path, pixel_size, frame_duration)
    except InputError:
        raise
    except Exception as exc:  # a damaged header: pydicom parses lazily, any type
        raise InputError(
            f"DICOM {str(path)!r} has a damaged or unsupported header "
            f"({type(exc).__name__}: {exc})"
        ) from None
    return seq
